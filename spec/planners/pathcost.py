"""The path cost (docs/design.md, Cost) of any planner's path, and the result dict for it.

Grid paths (every move 0 deg or +-45 deg between grid nodes) are costed with
A*'s own `move_cost`, so that a path found by another planner costs exactly
what A* would charge for it. Off-grid polylines (NLP without the
standardization constraints) use the same formula generalised to any move:
wxavoid.spec.core.astar.edge_cost with wxavoid.spec.core.astar.twist, with move k
(1-based, counted from the active node) judged against forecast min(k, F)."""

from __future__ import annotations

import math
from typing import Any, Sequence

from wxavoid.spec.core.astar import START, edge_cost, in_radar_shadow, move_cost, twist, weather_between, weather_on_move
from wxavoid.spec.core.problem import Problem
from wxavoid.spec.core.result import column_time, format_result, turn_points


def grid_path_cost(p: Problem, nodes: Sequence[tuple[int, int]]) -> tuple[float, bool]:
    """(cost, through_weather) of a forward grid path from the active node."""
    total, heading, through = 0.0, START, False
    for (c, r), (c2, r2) in zip(nodes, nodes[1:]):
        dr = r2 - r
        if c2 != c + 1 or abs(dr) > 1:
            raise ValueError(f"nodes: move ({c}, {r}) -> ({c2}, {r2}) is not a forward grid move")
        wx = weather_on_move(p, c, r, dr)
        total += move_cost(p, c, r, heading, dr, wx)
        bx, by = p.node_xy(c2, r2)
        through = through or wx or in_radar_shadow(p, bx, by)
        heading = dr + 1
    return total, through


def polyline_hits(p: Problem, k: int, ax: float, ay: float, bx: float, by: float) -> bool:
    """Weather (forecast min(k, F)) or the radar shadow on the move a -> b, leg frame m."""
    return weather_between(p, max(k, 1), ax, ay, bx, by) or in_radar_shadow(p, bx, by)


def polyline_cost(p: Problem, pts: Sequence[tuple[float, float]]) -> tuple[float, bool]:
    """(cost, through_weather) of a polyline in the leg frame (m) from the active node."""
    total, through = 0.0, False
    inc = p.vh
    for k in range(1, len(pts)):
        (ax, ay), (bx, by) = pts[k - 1], pts[k]
        mx, my = bx - ax, by - ay
        hit = polyline_hits(p, k, ax, ay, bx, by)
        turn = twist(inc[0], inc[1], mx, my) if inc is not None else 0.0
        total += edge_cost(p, hit, bx, by, turn, math.hypot(mx, my))
        through = through or hit
        inc = (mx, my)
    return total, through


def grid_result(p: Problem, nodes: Sequence[tuple[int, int]], expanded: int, planner: str) -> dict[str, Any]:
    """format_result for a grid path, costed as A* would cost it."""
    nodes = tuple(nodes)
    cost, through = grid_path_cost(p, nodes)
    path = [list(p.to_scenario_frame(c, r)) for c, r in nodes]
    return format_result(path, [[c, r] for c, r in nodes], p.params.n_intent, turn_points(nodes),
                         cost, through, expanded, p.n, p.d, column_time(p.d, p.params.speed_mps), planner)


def polyline_result(p: Problem, pts: Sequence[tuple[float, float]], expanded: int, planner: str) -> dict[str, Any]:
    """format_result for an off-grid polyline (leg frame, m). `path_nodes` holds
    fractional grid coordinates [y/d, x/d + mid]; `waypoints` every vertex."""
    cost, through = polyline_cost(p, pts)
    path = []
    for x, y in pts:
        px, py = p.leg.from_leg(x, y)
        path.append(list(p.aeqd.inverse(px, py)) if p.aeqd is not None else [px, py])
    frac = [[y / p.d, x / p.d + float(p.mid)] for x, y in pts]
    return format_result(path, frac, p.params.n_intent, list(range(len(pts))), cost, through,
                         expanded, p.n, p.d, column_time(p.d, p.params.speed_mps), planner)


__all__ = ["grid_path_cost", "polyline_cost", "polyline_hits", "grid_result", "polyline_result"]
