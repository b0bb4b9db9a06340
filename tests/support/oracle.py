"""An independent cost model written from docs/design.md (grid, cost, time) with shapely and
atan2 angles (no code shared with spec/core/astar.py), and a brute-force search. Where shapely's
answer is within rounding of the boundary (GEOS's double-double orientation is not exact when
coordinates span more than ~100 bits, e.g. a vertex 1e-41 m from a node), the touch is decided in
exact rational arithmetic instead (fractions), as WXA-REQ-037 promises the core decides it."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

from shapely.geometry import LineString, Point, Polygon

from wxavoid.spec.core.problem import Problem


def _polygons(p: Problem) -> list[list[Polygon]]:
    return [[Polygon(list(zip(c.xs, c.ys))) for c in ws if not c.area < p.params.a_wmin_m2] for ws in p.forecasts]


def _orient(a: tuple[float, float], b: tuple[float, float], q: tuple[float, float]) -> Fraction:
    fa = (Fraction(a[0]), Fraction(a[1]))
    return (Fraction(b[0]) - fa[0]) * (Fraction(q[1]) - fa[1]) - (Fraction(b[1]) - fa[1]) * (Fraction(q[0]) - fa[0])


def _touches_exactly(poly: Polygon, a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Closed segment a-b meets the closed convex polygon, in rationals (separating axes)."""
    pts = list(poly.exterior.coords)[:-1]
    if not poly.exterior.is_ccw:
        pts.reverse()
    for i in range(len(pts)):
        e0, e1 = pts[i], pts[(i + 1) % len(pts)]
        if _orient(e0, e1, a) < 0 and _orient(e0, e1, b) < 0:
            return False
    side = [_orient(a, b, q) for q in pts]
    return any(o >= 0 for o in side) and any(o <= 0 for o in side)


def _touches(poly: Polygon, a: tuple[float, float], b: tuple[float, float]) -> bool:
    """shapely's answer, or the exact one when the segment is within rounding of the polygon."""
    seg = LineString([a, b]) if a != b else Point(a)
    scale = max(1.0, *(abs(v) for v in (*a, *b)), *(abs(v) for v in poly.bounds))
    if poly.distance(seg) > 1e-9 * scale:
        return False
    return _touches_exactly(poly, a, b)


def move_cost(p: Problem, polys: list[list[Polygon]], a: tuple[int, int], b: tuple[int, int],
              incoming: tuple[float, float] | None) -> tuple[float, bool]:
    """Cost of the move a -> b (col, row) and whether it carries W."""
    ax, ay = p.node_xy(*a)
    bx, by = p.node_xy(*b)
    k = min(b[0] - p.col0, len(p.forecasts))
    if p.params.obstacle_test == "node":
        hit = any(_touches(poly, (bx, by), (bx, by)) for poly in polys[k - 1])
    else:
        hit = any(_touches(poly, (ax, ay), (bx, by)) for poly in polys[k - 1])
    if p.radar and p.vh is not None:
        prev = (ax - p.vh[0], ay - p.vh[1]) if a == (p.col0, p.row0) else None
        px, py = p.node_xy(p.col0, p.row0)
        prev = (px - p.vh[0], py - p.vh[1])
        lim = (prev[0] + (1 + p.params.epsilon) * p.vh[0], prev[1] + (1 + p.params.epsilon) * p.vh[1])
        if (bx - lim[0]) * p.vh[0] + (by - lim[1]) * p.vh[1] < 0:
            hit = True
    mx, my = bx - ax, by - ay
    twist = 0.0
    if incoming is not None:
        ang = abs(math.atan2(incoming[0] * my - incoming[1] * mx, incoming[0] * mx + incoming[1] * my))
        twist = math.sin(ang / 2.0)
    obst = p.params.w_obstacle if hit else 1.0
    corr = abs(bx) / p.params.d_corr_m
    return obst * (1.0 + p.params.zeta_c * corr + p.params.zeta_t * twist) * math.hypot(mx, my), hit


def path_cost(p: Problem, nodes: list[tuple[int, int]]) -> tuple[float, bool]:
    """Sum of move costs along a node path; any move carrying W."""
    polys = _polygons(p)
    incoming = p.vh
    total, any_hit = 0.0, False
    for a, b in zip(nodes, nodes[1:]):
        c, hit = move_cost(p, polys, a, b, incoming)
        total += c
        any_hit = any_hit or hit
        incoming = (p.node_xy(*b)[0] - p.node_xy(*a)[0], p.node_xy(*b)[1] - p.node_xy(*a)[1])
    return total, any_hit


def all_forward_paths(p: Problem):
    """Every forward path (0/±45 deg moves, on the grid) from active to the target."""
    steps = p.n - 1 - p.col0
    for moves in itertools.product((-1, 0, 1), repeat=steps):
        row, nodes, ok = p.row0, [(p.col0, p.row0)], True
        for i, dr in enumerate(moves):
            row += dr
            if not 0 <= row < p.n:
                ok = False
                break
            nodes.append((p.col0 + i + 1, row))
        if ok and row == p.mid:
            yield nodes
