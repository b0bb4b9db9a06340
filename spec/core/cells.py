"""Convex weather cells: the shape check in the frame a cell was given in, the
convex hull of its vertices in the leg frame, and the two obstacle predicates
(WXA-REQ-005, -006, -015, -016).

A cell is kept as a counter-clockwise ring with its area and bounding box.
The hull and the predicates compare points with lines by one orientation test,
wxavoid.spec.core.orient.orient, whose sign is exact (WXA-REQ-037); the C core
repeats them operation by operation, so both decide every boundary case the same
way, and the right way."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from wxavoid.spec.core.orient import orient


@dataclass(frozen=True)
class Cell:
    xs: tuple[float, ...]   # counter-clockwise ring, leg frame, m
    ys: tuple[float, ...]
    area: float             # m^2
    xmin: float
    xmax: float
    ymin: float
    ymax: float


def drop_closing_vertex(pts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """GeoJSON-style rings repeat the first vertex at the end: drop it."""
    if len(pts) >= 2 and pts[0] == pts[-1]:
        return pts[:-1]
    return pts


def make_cell(xs: list[float], ys: list[float],
              project: Callable[[float, float], tuple[float, float]] | None = None) -> Cell | str:
    """A ring given in its own frame (lon/lat degrees or metres) -> the planner's Cell, or the
    status name of the flaw (WXA-REQ-005, -006). The shape is judged in the ring's own frame
    (`ring_shape`); the Cell is the convex hull of the vertices mapped by `project` (to the
    leg frame; None: the identity), a superset of the mapped ring (`hull_cell`)."""
    flaw = ring_shape(xs, ys)
    if flaw is not None:
        return flaw
    n = len(xs)
    px = [0.0] * n
    py = [0.0] * n
    for i in range(n):
        px[i], py[i] = project(xs[i], ys[i]) if project is not None else (xs[i], ys[i])
    return hull_cell(px, py)


def ring_shape(xs: list[float], ys: list[float]) -> str | None:
    """None when the ring is a convex cell in its own frame, else the status name of the flaw:
    fewer than 3 vertices, a repeated vertex, a spike (the ring doubles back) or no positive
    area -> cell_degenerate; turns both ways or winds more than once -> cell_nonconvex.
    Either orientation; collinear vertices going on in the same direction are harmless."""
    n = len(xs)
    if n < 3:
        return "cell_degenerate"
    turns_left = turns_right = False
    for i in range(n):
        j, k = (i + 1) % n, (i + 2) % n
        ex, ey = xs[j] - xs[i], ys[j] - ys[i]
        fx, fy = xs[k] - xs[j], ys[k] - ys[j]
        if ex == 0.0 and ey == 0.0:
            return "cell_degenerate"               # repeated vertex
        cross = ex * fy - ey * fx
        if cross > 0.0:
            turns_left = True
        elif cross < 0.0:
            turns_right = True
        elif ex * fx + ey * fy < 0.0:
            return "cell_degenerate"               # spike: the ring doubles back
    # (no turn at all cannot happen here: a closed ring without a turn doubles back, a spike)
    if turns_left and turns_right:
        return "cell_nonconvex"
    if _dx_sign_changes(xs) != 2:
        return "cell_nonconvex"                    # one-way turns, but winds more than once
    twice_area = 0.0
    for i in range(n):                             # counter-clockwise order: reversed when turning right
        a = (n - 1 - i) if turns_right else i
        b = (n - 1 - (i + 1) % n) if turns_right else (i + 1) % n
        twice_area = twice_area + (xs[a] * ys[b] - xs[b] * ys[a])
    if not 0.5 * twice_area > 0.0:
        return "cell_degenerate"
    return None


def convex_hull(xs: list[float], ys: list[float]) -> tuple[list[float], list[float]]:
    """Convex hull of n >= 1 points, counter-clockwise from the smallest point in (x, y) order
    (Andrew's monotone chain). The rule, the C's to the operation:
    1. sort the points by (x, y) lexicographically: insertion sort, a point moves down while
       its predecessor is greater (x greater, or x equal and y greater), so ties keep input order;
    2. lower chain over the sorted points, then upper chain over them from the second-last
       back to the first; before pushing p, pop the top b (below it a) while
       orient(a, b, p) <= 0 (the exact sign), so only strictly convex turns remain (collinear and repeated
       points are dropped); the upper chain never pops the lower chain's last point;
    3. the hull is the chain without its last point (the first point again).
    Fewer than 3 hull points means every point lies on one line."""
    n = len(xs)
    px, py = list(xs), list(ys)
    for i in range(1, n):
        j = i
        while j > 0 and (px[j - 1] > px[j] or (px[j - 1] == px[j] and py[j - 1] > py[j])):
            px[j - 1], px[j] = px[j], px[j - 1]
            py[j - 1], py[j] = py[j], py[j - 1]
            j = j - 1
    hx = [0.0] * (2 * n)                           # the chain: at most n + (n - 1) pushes
    hy = [0.0] * (2 * n)
    k = hull_push(hx, hy, 0, 2, px[0], py[0])     # the chain is never empty: k >= 1, t >= 2
    for i in range(1, n):
        k = hull_push(hx, hy, k, 2, px[i], py[i])
    t = k + 1
    for i in range(n, 1, -1):
        k = hull_push(hx, hy, k, t, px[i - 2], py[i - 2])
    return hx[:k - 1], hy[:k - 1]


def hull_push(hx: list[float], hy: list[float], k: int, floor_k: int, px: float, py: float) -> int:
    """Push p on the chain hx/hy[0 .. k-1] after popping the top while the chain holds at least
    `floor_k` (>= 2) points and its last two points and p make no strictly left turn; the new size."""
    while k >= floor_k and orient(hx[k - 2], hy[k - 2], hx[k - 1], hy[k - 1], px, py) <= 0:
        k = k - 1
    hx[k] = px
    hy[k] = py
    return k + 1


def hull_cell(xs: list[float], ys: list[float]) -> Cell | str:
    """The Cell of the convex hull of the points (CCW, area, bounding box), or
    cell_degenerate when the hull has fewer than 3 vertices or no positive area."""
    hx, hy = convex_hull(xs, ys)
    m = len(hx)
    if m < 3:
        return "cell_degenerate"
    twice_area = 0.0
    for i in range(m):
        j = (i + 1) % m
        twice_area = twice_area + (hx[i] * hy[j] - hx[j] * hy[i])
    area = 0.5 * twice_area
    if not area > 0.0:
        return "cell_degenerate"
    # xmin = hx[0]: the hull starts at the least point in (x, y) order (as the C, which has no xmin update)
    return Cell(tuple(hx), tuple(hy), area, hx[0], max(hx), min(hy), max(hy))


def _dx_sign_changes(xs: list[float]) -> int:
    """Cyclic sign changes of the edges' x-steps (zero steps skipped): 2 per turn."""
    n = len(xs)
    signs = []
    for i in range(n):
        dx = xs[(i + 1) % n] - xs[i]
        if dx != 0.0:
            signs.append(dx > 0.0)
    return sum(1 for i in range(len(signs)) if signs[i] != signs[(i + 1) % len(signs)])


def point_in_cell(px: float, py: float, c: Cell) -> bool:
    """Inside or on the boundary (node test)."""
    if px < c.xmin or px > c.xmax or py < c.ymin or py > c.ymax:
        return False
    n = len(c.xs)
    for i in range(n):
        j = (i + 1) % n
        if orient(c.xs[i], c.ys[i], c.xs[j], c.ys[j], px, py) < 0:
            return False
    return True


def segment_touches_cell(ax: float, ay: float, bx: float, by: float, c: Cell) -> bool:
    """Closed segment a-b meets the closed cell (segment test, separating axes)."""
    if max(ax, bx) < c.xmin or min(ax, bx) > c.xmax or max(ay, by) < c.ymin or min(ay, by) > c.ymax:
        return False
    n = len(c.xs)
    for i in range(n):
        j = (i + 1) % n
        if (orient(c.xs[i], c.ys[i], c.xs[j], c.ys[j], ax, ay) < 0
                and orient(c.xs[i], c.ys[i], c.xs[j], c.ys[j], bx, by) < 0):
            return False                           # an edge line separates
    left = right = False
    for i in range(n):
        o = orient(ax, ay, bx, by, c.xs[i], c.ys[i])
        if o >= 0:
            left = True
        if o <= 0:
            right = True
    return left and right                          # else the segment's line separates
