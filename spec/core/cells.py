"""Convex weather cells in the leg frame: shape check, normalisation and the
two obstacle predicates (WXA-REQ-005, -006, -015, -016).

A cell is kept as a counter-clockwise ring with its area and bounding box.
The predicates use one orientation formula; the C core repeats them operation
by operation, so both decide every boundary case the same way."""

from __future__ import annotations

from dataclasses import dataclass


def orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> float:
    """> 0 when c lies left of a->b, < 0 right, 0 on the line."""
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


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


def make_cell(xs: list[float], ys: list[float]) -> Cell | str:
    """Check a ring's shape and return a CCW Cell, or the status name of the flaw."""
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
    if turns_right:
        xs, ys = xs[::-1], ys[::-1]
    twice_area = 0.0
    for i in range(n):
        j = (i + 1) % n
        twice_area = twice_area + (xs[i] * ys[j] - xs[j] * ys[i])
    area = 0.5 * twice_area
    if not area > 0.0:
        return "cell_degenerate"
    return Cell(tuple(xs), tuple(ys), area, min(xs), max(xs), min(ys), max(ys))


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
        if orient(c.xs[i], c.ys[i], c.xs[j], c.ys[j], px, py) < 0.0:
            return False
    return True


def segment_touches_cell(ax: float, ay: float, bx: float, by: float, c: Cell) -> bool:
    """Closed segment a-b meets the closed cell (segment test, separating axes)."""
    if max(ax, bx) < c.xmin or min(ax, bx) > c.xmax or max(ay, by) < c.ymin or min(ay, by) > c.ymax:
        return False
    n = len(c.xs)
    for i in range(n):
        j = (i + 1) % n
        if (orient(c.xs[i], c.ys[i], c.xs[j], c.ys[j], ax, ay) < 0.0
                and orient(c.xs[i], c.ys[i], c.xs[j], c.ys[j], bx, by) < 0.0):
            return False                           # an edge line separates
    left = right = False
    for i in range(n):
        o = orient(ax, ay, bx, by, c.xs[i], c.ys[i])
        if o >= 0.0:
            left = True
        if o <= 0.0:
            right = True
    return left and right                          # else the segment's line separates
