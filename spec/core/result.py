"""The result JSON of the reference search the spec names (A*, wxavoid.spec.core.astar, or the column sweep,
wxavoid.spec.core.sweep): its path, intent, turn points, cost and grid as the dict both engines return
(WXA-REQ-022, -023), and scenario dict -> result dict."""

from __future__ import annotations

from typing import Any

from wxavoid.spec.core.astar import Plan, astar
from wxavoid.spec.core.constants import SQRT2
from wxavoid.spec.core.params import PlannerSpec
from wxavoid.spec.core.problem import Problem, problem_of
from wxavoid.spec.core.sweep import sweep


def turn_points(nodes: tuple[tuple[int, int], ...]) -> list[int]:
    """Indices of active, every node where the heading changes, and the target."""
    out = [0]
    for i in range(1, len(nodes) - 1):
        if nodes[i][1] - nodes[i - 1][1] != nodes[i + 1][1] - nodes[i][1]:
            out.append(i)
    if len(nodes) > 1:
        out.append(len(nodes) - 1)
    return out


def column_time(d: float, speed_mps: float) -> float:
    """dT = (sqrt(2)*d + d) / (2 v), seconds (WXA-REQ-023)."""
    return (SQRT2 * d + d) / (2.0 * speed_mps)


RESULT_FIELDS: dict[str, str] = {
    "status": "\"ok\" (an error raises instead: wxavoid.spec.core.errors.WxaError, the C's status code)",
    "path": "every node of the route, active node to target: [lon, lat] degrees (frame geo) or [x, y] m (local_m)",
    "path_nodes": "the same nodes as [column, row] of the grid (column 0 at the source, row (n-1)/2 on the track)",
    "planned": "the intent: the first n_intent nodes after the active one, as in `path` (WXA-REQ-022)",
    "waypoints": "the turn points: the active node, every node where the heading changes, the target, as in `path`",
    "cost": ("the route's cost, m: the sum over its moves of obst · (1 + ζc·|x|/d_corr + ζt·twist) · length, obst = "
             "w_obstacle in weather or the radar shadow, else 1 (WXA-REQ-019)"),
    "through_weather": "true when a move of the route meets a cell of the weather set that judges it (WXA-REQ-018)",
    "expanded": ("work of the search, count (at most 3n²+1, WXA-REQ-033): search astar, the states A* took off OPEN; "
                 "search sweep, the states the sweep evaluated (gave a cost; the start state not counted, WXA-REQ-038)"),
    "search": ("the search that planned the route: \"astar\" or \"sweep\" (the spec's `search`, WXA-REQ-020); "
               "a Python-only planner's name (rrt-astar, nlp, dql) for theirs"),
    "grid": "the grid planned on: n (nodes per side), spacing_m (node spacing d, m), dt_s (column time ΔT, s, WXA-REQ-023)",
}
"""Every field of format_result's dict, with its unit: the API reference (docs/api.md) is made from it."""


def format_result(path: list[list[float]], nodes: list[list[int]], n_planned: int,
                  turns: list[int], cost: float, through: bool, expanded: int,
                  n: int, d: float, dt: float, search: str) -> dict[str, Any]:
    """The result JSON shared by both engines."""
    return {
        "status": "ok",
        "path": path,
        "path_nodes": nodes,
        "planned": path[1:1 + n_planned],
        "waypoints": [path[i] for i in turns],
        "cost": cost,
        "through_weather": through,
        "expanded": expanded,
        "search": search,
        "grid": {"n": n, "spacing_m": d, "dt_s": dt},
    }


SEARCH_FUNCTIONS = {"astar": astar, "sweep": sweep}
"""The reference of each search a spec may name (wxavoid.spec.core.params.SEARCHES)."""


def plan_problem(p: Problem, search: str) -> dict[str, Any]:
    """The result of the spec's search (`search`: its PlannerSpec.search) on a prepared problem."""
    plan: Plan = SEARCH_FUNCTIONS[search](p)
    path = [list(p.to_scenario_frame(c, r)) for c, r in plan.nodes]
    return format_result(path, [[c, r] for c, r in plan.nodes], p.params.n_intent,
                         turn_points(plan.nodes), plan.cost, plan.through_weather,
                         plan.expanded, p.n, p.d, column_time(p.d, p.params.speed_mps), search)


def plan(doc: Any, spec: PlannerSpec) -> dict[str, Any]:
    """Plan one scenario with the reference of the spec's search; bad input raises WxaError."""
    return plan_problem(problem_of(doc, spec), spec.search)


__all__ = ["plan", "plan_problem", "format_result", "turn_points", "column_time", "RESULT_FIELDS"]
