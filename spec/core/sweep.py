"""The reference column sweep: the exact optimum of the layered search graph, column by column (WXA-REQ-038).

Every move advances exactly one column (WXA-REQ-012), so the states (node, incoming heading) of column c
are reached only from column c - 1. The sweep gives each state of column col0 + 1, col0 + 2, ..., n - 1
the minimum over its (up to four) predecessor states, (col - 1, row - dr, ph) for the move's row change
dr = heading - 1 and every predecessor heading ph, of

    g(predecessor) + move_cost(predecessor, dr)

summed in that order, the order A* sums along a path (WXA-REQ-019, -020). No heap; the loops run over
the grid's columns, rows and headings, the same work for every plan of a grid.

Optimal to the bit: IEEE addition is monotone (a <= a' gives fl(a + c) <= fl(a' + c)), so by induction
over the columns g(state) is the smallest left-to-right float sum fl(...fl(fl(c1 + c2) + c3)... + ck)
over every forward path from the active node to that state. The sweep's cost is therefore exactly the
minimum, over all forward paths to the target, of the path cost as both engines sum it; A* (whose
Euclidean heuristic is consistent in real arithmetic, not in floats) may stop an ulp above it.

Tie rule (WXA-REQ-038; A*'s is WXA-REQ-021): a state's predecessors are taken in predecessor heading
order 0, 1, 2, 3 (3 = the start state) and the best is replaced only by a strictly smaller sum, so among
equal sums the lowest predecessor heading wins (the predecessor row is fixed by the state's heading); at
the target the lowest incoming heading of equal cost wins.

The cost formulas are astar.py's (move_cost, weather_on_move, successors, in_radar_shadow, state_id,
START): a formula lives in one function. `Plan.expanded` counts the states the sweep evaluated (gave a
cost), start state excluded."""

from __future__ import annotations

from wxavoid.spec.core.astar import START, Plan, in_radar_shadow, move_cost, state_id, successors, weather_on_move
from wxavoid.spec.core.problem import Problem

HEADINGS = (0, 1, 2)
"""Incoming headings of a moved-to state: arrived by row change heading - 1 = -1, 0, +1."""


def predecessors(p: Problem, g: dict[int, float], col: int, row: int, heading: int) -> list[tuple[int, int]]:
    """(predecessor heading, state id) of the evaluated states of column col - 1 whose move with row change
    heading - 1 leads to (col, row) and is a forward move (successors), in predecessor heading order 0..3."""
    dr = heading - 1
    prow = row - dr
    if not 0 <= prow < p.n or dr not in successors(p, col - 1, prow):
        return []
    out = []
    for ph in (0, 1, 2, START):
        u = state_id(p, col - 1, prow, ph)
        if u in g:
            out.append((ph, u))
    return out


def best_predecessor(p: Problem, g: dict[int, float], weather: dict[tuple[int, int, int], bool],
                     col: int, row: int, heading: int) -> tuple[float, int] | None:
    """(g, predecessor heading) of state (col, row, heading): the smallest g(pred) + move_cost over its
    predecessors, the lowest predecessor heading on equal sums (replaced only when strictly smaller);
    None when it has no predecessor. The move's weather is judged once, into `weather` (as A*'s cache)."""
    preds = predecessors(p, g, col, row, heading)
    if not preds:
        return None
    dr = heading - 1
    prow = row - dr
    key = (col - 1, prow, dr)
    if key not in weather:
        weather[key] = weather_on_move(p, col - 1, prow, dr)
    best: tuple[float, int] | None = None
    for ph, u in preds:
        cost = g[u] + move_cost(p, col - 1, prow, ph, dr, weather[key])
        if best is None or cost < best[0]:
            best = (cost, ph)
    return best


def sweep(p: Problem) -> Plan:
    """Minimum-cost forward path from the active node to the target, column by column (WXA-REQ-038)."""
    start = state_id(p, p.col0, p.row0, START)
    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int] = {}           # state id -> predecessor heading
    weather: dict[tuple[int, int, int], bool] = {}
    evaluated = 0
    for col in range(p.col0 + 1, p.n):
        for row in range(p.n):
            for heading in HEADINGS:
                best = best_predecessor(p, g, weather, col, row, heading)
                if best is not None:
                    v = state_id(p, col, row, heading)
                    g[v], parent[v] = best
                    evaluated += 1
    goal = None
    for heading in HEADINGS:                # the lowest incoming heading of equal cost
        v = state_id(p, p.n - 1, p.mid, heading)
        if v in g and (goal is None or g[v] < g[goal]):
            goal = v
    if goal is None:
        if p.col0 == p.n - 1:
            goal = start                    # active on the target: the path of one node
        else:
            raise AssertionError("sweep: no state at the target (the target cone guarantees a path)")
    nodes: list[tuple[int, int]] = []
    through = False
    col, row, heading = p.n - 1, p.mid, goal % 4
    while True:
        nodes.append((col, row))
        if heading == START:
            break
        dr = heading - 1
        bx, by = p.node_xy(col, row)
        if weather[(col - 1, row - dr, dr)] or in_radar_shadow(p, bx, by):
            through = True
        heading = parent[state_id(p, col, row, heading)]
        col, row = col - 1, row - dr
    nodes.reverse()
    return Plan(tuple(nodes), g[goal], through, evaluated)


__all__ = ["sweep", "best_predecessor", "predecessors", "HEADINGS"]
