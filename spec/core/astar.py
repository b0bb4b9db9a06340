"""The reference A* planner (thesis Alg. 13 with the decisions and errata of docs/design.md).

State = (node, incoming heading); heading 0/1/2 = arrived by row change
-1/0/+1, heading 3 = the start state. Edge costs follow WXA-REQ-013..019, the
search WXA-REQ-020/021."""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

from wxavoid.spec.core.constants import SQRT2, TWIST
from wxavoid.spec.core.cells import point_in_cell, segment_touches_cell
from wxavoid.spec.core.problem import Problem, in_target_cone

START = 3


@dataclass(frozen=True)
class Plan:
    nodes: tuple[tuple[int, int], ...]   # (col, row) from active to target
    cost: float
    through_weather: bool
    expanded: int


def state_id(p: Problem, col: int, row: int, heading: int) -> int:
    return (col * p.n + row) * 4 + heading


def twist(ix: float, iy: float, mx: float, my: float) -> float:
    """sin(θ/2), θ the turn from direction (ix, iy) to the move (mx, my), via cos θ (docs/design.md, Cost).
    The one twist formula: A*'s first move and every off-grid planner use it."""
    c = (ix * mx + iy * my) / (math.sqrt(ix * ix + iy * iy) * math.sqrt(mx * mx + my * my))
    c = min(1.0, max(-1.0, c))
    return math.sqrt((1.0 - c) * 0.5)


def first_move_twist(p: Problem, dr: int) -> float:
    """Twist between previous->active and the move (dr, 1); 0 without a previous waypoint.
    (sqrt(dr² + 1) is 1 or exactly SQRT2, as the C computes it.)"""
    if p.vh is None:
        return 0.0
    return twist(p.vh[0], p.vh[1], float(dr), 1.0)


def weather_set(p: Problem, k: int) -> tuple:
    """The weather set in force k columns after the active node: forecast min(k, F), 1-based (docs/design.md, Time and forecasts)."""
    return p.forecasts[min(k, len(p.forecasts)) - 1]


def in_radar_shadow(p: Problem, x: float, y: float) -> bool:
    """Node in the non-feasible half-plane behind the radar limit (WXA-REQ-017)."""
    if not p.radar:
        return False
    assert p.vh is not None and p.q is not None        # radar on implies a previous waypoint
    return (x - p.q[0]) * p.vh[0] + (y - p.q[1]) * p.vh[1] < 0.0


def weather_on_move(p: Problem, col: int, row: int, dr: int) -> bool:
    """Does the move from (col, row) by dr meet weather in force for its end node?"""
    ax, ay = p.node_xy(col, row)
    bx, by = p.node_xy(col + 1, row + dr)
    return weather_between(p, col + 1 - p.col0, ax, ay, bx, by)


def weather_between(p: Problem, k: int, ax: float, ay: float, bx: float, by: float) -> bool:
    """Obstacle test of the move a -> b against weather set min(k, F) (WXA-REQ-015, -016, -018)."""
    for cell in weather_set(p, k):
        if cell.area < p.params.a_wmin_m2:              # WXA-REQ-016
            continue
        if p.params.obstacle_test == "node":
            if point_in_cell(bx, by, cell):
                return True
        elif segment_touches_cell(ax, ay, bx, by, cell):
            return True
    return False


def edge_cost(p: Problem, weather: bool, bx: float, by: float, turn: float, length: float) -> float:
    """WXA-REQ-019, the one edge-cost formula: obst · (1 + ζc·corr + ζt·twist) · length for a move
    ending at b (leg frame, m); obst = W on weather or in the radar shadow, corr = |x_b| / d_corr."""
    obst = p.params.w_obstacle if weather or in_radar_shadow(p, bx, by) else 1.0
    corr = abs(bx) / p.params.d_corr_m
    return obst * (1.0 + p.params.zeta_c * corr + p.params.zeta_t * turn) * length


def move_cost(p: Problem, col: int, row: int, heading: int, dr: int, weather: bool) -> float:
    """Cost of the grid move from (col, row) by dr, arrived with `heading`."""
    bx, by = p.node_xy(col + 1, row + dr)
    turn = first_move_twist(p, dr) if heading == START else TWIST[abs(dr - (heading - 1))]
    length = SQRT2 * p.d if dr != 0 else p.d
    return edge_cost(p, weather, bx, by, turn, length)


def heuristic(p: Problem, col: int, row: int) -> float:
    x, y = p.node_xy(col, row)
    tx, ty = p.node_xy(p.n - 1, p.mid)
    dx, dy = x - tx, y - ty
    return math.sqrt(dx * dx + dy * dy)


def successors(p: Problem, col: int, row: int) -> list[int]:
    """Row changes of the forward moves that stay on the grid and can still reach the target."""
    out = []
    for dr in (-1, 0, 1):
        r, c = row + dr, col + 1
        if in_target_cone(p.n, float(r - p.mid), float(c)):      # c > n - 1 fails the cone test
            out.append(dr)
    return out


def astar(p: Problem) -> Plan:
    """Minimum-cost forward path from the active node to the target."""
    target = (p.n - 1, p.mid)
    start = state_id(p, p.col0, p.row0, START)
    g: dict[int, float] = {start: 0.0}
    parent: dict[int, int] = {}
    where: dict[int, tuple[int, int, int]] = {start: (p.col0, p.row0, START)}
    weather: dict[tuple[int, int, int], bool] = {}
    closed: set[int] = set()
    open_heap: list[tuple[float, int]] = [(heuristic(p, p.col0, p.row0), start)]
    expanded = 0
    goal = None
    while open_heap:
        _, u = heapq.heappop(open_heap)        # smallest (f, state id): WXA-REQ-021
        if u in closed:
            continue                            # an outdated OPEN entry
        col, row, heading = where[u]
        if (col, row) == target:
            goal = u
            break
        closed.add(u)
        expanded += 1
        for dr in successors(p, col, row):
            v = state_id(p, col + 1, row + dr, dr + 1)
            if v in closed:
                continue
            key = (col, row, dr)
            if key not in weather:
                weather[key] = weather_on_move(p, col, row, dr)
            cost = g[u] + move_cost(p, col, row, heading, dr, weather[key])
            if cost < g.get(v, math.inf):       # erratum fixed: replace only when smaller
                g[v] = cost
                parent[v] = u
                where[v] = (col + 1, row + dr, dr + 1)
                heapq.heappush(open_heap, (cost + heuristic(p, col + 1, row + dr), v))
    if goal is None:
        raise AssertionError("A*: OPEN exhausted before the target (the target cone guarantees a path)")
    chain = [goal]
    while chain[-1] != start:
        chain.append(parent[chain[-1]])
    chain.reverse()
    nodes = tuple((where[s][0], where[s][1]) for s in chain)
    through = False
    for s in chain[1:]:
        col, row, heading = where[s]
        pc, pr, _ = where[parent[s]]
        bx, by = p.node_xy(col, row)
        if weather[(pc, pr, heading - 1)] or in_radar_shadow(p, bx, by):
            through = True
    return Plan(nodes, g[goal], through, expanded)
