"""Polygon geometry of the simulator and the radar ingest (not mirrored in C): convex clean-up and
hull, convex clipping, the part of a segment inside a ring, circles, and the outward vertex
reduction that brings a ring within a spec's vertex limit. Rings are (k, 2) float64 arrays,
counter-clockwise, without a closing vertex, in a metric frame (metres).

Outward reduction: one step removes edge (b, c) of the ring ... a, b, c, d ... by extending the
neighbouring edges a->b and d->c until they meet at p: b and c are replaced by p, the triangle
(b, p, c) is added. The step taken is the one adding the least area; an edge whose neighbours do
not meet ahead (their turns add up to 180 degrees or more) cannot be removed. The ring stays convex:
every kept edge keeps its line, only its end moves outward along it, so the result contains the input."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

MIN_EDGE_M = 1.0          # vertices closer than this are merged
MIN_TURN_SIN = 1e-6       # a vertex must turn by more than this (sin of the angle)
MIN_AREA_M2 = 1.0         # smaller remnants are not cells
MIN_VERTICES = 4          # a convex ring cannot always be grown into a triangle by extending edges


def _cross(o: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def signed_area(ring: np.ndarray) -> float:
    """Shoelace area, > 0 for a counter-clockwise ring."""
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def convex_clean(points: np.ndarray | Sequence[Sequence[float]]) -> np.ndarray | None:
    """The convex hull of `points` as a counter-clockwise ring, then made robust:
    vertices closer than MIN_EDGE_M are merged and vertices that barely turn
    (|sin| of the turn <= MIN_TURN_SIN: nearly straight, or the tip of a needle)
    are dropped, until none is left. Dropping a vertex of a convex ring keeps it
    convex and inside the hull; the planner's exact convexity check then accepts
    the ring after any rigid motion. None when less than a cell remains."""
    ring = _hull(sorted({(float(p[0]), float(p[1])) for p in points}))
    changed = True
    while changed and len(ring) >= 3:
        changed = False
        k = len(ring)
        for i in range(k):
            o, a, b = ring[i - 1], ring[i], ring[(i + 1) % k]
            if math.hypot(a[0] - o[0], a[1] - o[1]) < MIN_EDGE_M or not _turns_left(o, a, b):
                del ring[i]
                changed = True
                break
    if len(ring) < 3:
        return None
    out = np.array(ring, dtype=np.float64)
    return out if signed_area(out) >= MIN_AREA_M2 else None


def _turns_left(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> bool:
    """o -> a -> b turns left by more than MIN_TURN_SIN (sine of the turn)."""
    ex, ey = a[0] - o[0], a[1] - o[1]
    fx, fy = b[0] - a[0], b[1] - a[1]
    return ex * fy - ey * fx > MIN_TURN_SIN * math.hypot(ex, ey) * math.hypot(fx, fy)


def _hull(pts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Andrew's monotone chain, exact: a CCW ring without collinear vertices."""
    if len(pts) < 3:
        return list(pts)

    def chain(seq: list[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0.0:
                out.pop()
            out.append(p)
        return out

    return chain(pts)[:-1] + chain(pts[::-1])[:-1]


def clip_convex(subject: np.ndarray, region: np.ndarray) -> np.ndarray | None:
    """subject ∩ region for two convex rings (Sutherland–Hodgman), cleaned; region CCW."""
    out = [tuple(p) for p in subject]
    m = len(region)
    for e in range(m):
        a, b = region[e], region[(e + 1) % m]
        src, out = out, []
        if not src:
            break
        for i in range(len(src)):
            p, q = src[i], src[(i + 1) % len(src)]
            fp, fq = _cross(a, b, p), _cross(a, b, q)
            if fp >= 0.0:
                out.append(p)
            if (fp >= 0.0) != (fq >= 0.0):
                s = fp / (fp - fq)
                out.append((p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])))
    return convex_clean(out) if len(out) >= 3 else None


def segment_interval(a: Sequence[float], b: Sequence[float], ring: np.ndarray) -> tuple[float, float] | None:
    """Parameters [s0, s1] ⊆ [0, 1] of the part of segment a→b inside a CCW
    convex ring (closed), or None (Cyrus–Beck)."""
    lo, hi = 0.0, 1.0
    k = len(ring)
    for i in range(k):
        p, q = ring[i], ring[(i + 1) % k]
        f0, f1 = _cross(p, q, a), _cross(p, q, b)
        if f0 < 0.0 and f1 < 0.0:
            return None
        if f0 < 0.0:
            lo = max(lo, f0 / (f0 - f1))
        elif f1 < 0.0:
            hi = min(hi, f0 / (f0 - f1))
        if lo > hi:
            return None
    return (lo, hi)


def circle_ring(cx: float, cy: float, radius: float, vertices: int = 24) -> np.ndarray:
    """A regular polygon inscribed in the circle, counter-clockwise, vertex 0 east."""
    ang = 2.0 * np.pi * np.arange(vertices) / vertices
    return np.column_stack([cx + radius * np.cos(ang), cy + radius * np.sin(ang)])


def _cross_v(ux: np.ndarray, uy: np.ndarray, vx: np.ndarray, vy: np.ndarray) -> np.ndarray:
    return ux * vy - uy * vx


def _removal_costs(ring: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Added area and new vertex p for removing each edge (i, i+1) of a CCW ring."""
    a = np.roll(ring, 1, axis=0)
    b = ring
    c = np.roll(ring, -1, axis=0)
    d = np.roll(ring, -2, axis=0)
    ux, uy = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]
    wx, wy = d[:, 0] - c[:, 0], d[:, 1] - c[:, 1]
    den = _cross_v(ux, uy, wx, wy)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):   # parallel neighbours: t = inf
        t = _cross_v(c[:, 0] - b[:, 0], c[:, 1] - b[:, 1], wx, wy) / den
        px, py = b[:, 0] + t * ux, b[:, 1] + t * uy
        area = 0.5 * _cross_v(px - b[:, 0], py - b[:, 1], c[:, 0] - b[:, 0], c[:, 1] - b[:, 1])
    ok = (den > 0.0) & (t >= 0.0) & np.isfinite(area)
    cost = np.where(ok, np.abs(area), np.inf)
    return cost, np.stack([px, py], axis=1)


def reduce_outward(ring: np.ndarray, max_vertices: int) -> np.ndarray:
    """A convex CCW ring (k, 2), no closing vertex, grown to at most `max_vertices` vertices."""
    if max_vertices < MIN_VERTICES:
        raise ValueError(f"max_vertices: {max_vertices} < {MIN_VERTICES}")
    pts = np.asarray(ring, dtype=np.float64).copy()
    while pts.shape[0] > max_vertices:
        cost, newp = _removal_costs(pts)
        i = int(np.argmin(cost))
        if not np.isfinite(cost[i]):
            raise ValueError("ring: no edge can be removed outward (is it convex and counter-clockwise?)")
        j = (i + 1) % pts.shape[0]
        pts[i] = newp[i]
        pts = np.delete(pts, j, axis=0)
    return pts


def within_vertices(rings: Sequence[np.ndarray], max_vertices: int) -> list[np.ndarray]:
    """Every ring within the vertex limit: those above it reduced outward (reduce_outward), then
    cleaned (convex_clean) so that the planner's exact convexity check accepts them; ValueError when a
    ring cannot be brought within the limit."""
    out = []
    for ring in rings:
        if len(ring) <= max_vertices:
            out.append(ring)
            continue
        fitted = convex_clean(reduce_outward(ring, max_vertices))
        if fitted is None or len(fitted) > max_vertices:
            raise ValueError(f"cannot bring a ring of {len(ring)} vertices within {max_vertices}")
        out.append(fitted)
    return out
