"""Weather model of the simulator: convex cells, static or moving with a
constant velocity, in the leg's local metric frame (x east, y north, metres).

A cell's ring is given at a reference time `at_s`; at time t it is the ring
moved by velocity*(t - at_s), and it exists only for t_on_s <= t < t_off_s
(a cell that appears or vanishes between two ground snapshots, §4.4.1).

Also here: the small polygon helpers the sensors and metrics need (convex
clean-up, convex clipping, segment-in-polygon interval, circles)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from wxavoid.spec.core.cells import make_cell

MIN_EDGE_M = 1.0          # vertices closer than this are merged
MIN_TURN_SIN = 1e-6       # a vertex must turn by more than this (sin of the angle)
MIN_AREA_M2 = 1.0         # smaller remnants are not cells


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


def fit_vertices(ring: np.ndarray, max_vertices: int) -> np.ndarray:
    """A convex CCW ring with at most `max_vertices` vertices that contains `ring`:
    repeatedly, the edge whose two neighbouring edges, extended, meet adding the
    least area is replaced by their meeting point (never shrinks the cell)."""
    pts = [tuple(map(float, p)) for p in ring]
    while len(pts) > max_vertices:
        k = len(pts)
        best = None
        for i in range(k):
            a, b, c, d = pts[i - 1], pts[i], pts[(i + 1) % k], pts[(i + 2) % k]
            e = (b[0] - a[0], b[1] - a[1])
            f = (d[0] - c[0], d[1] - c[1])
            den = e[0] * f[1] - e[1] * f[0]
            if den <= 0.0:
                continue                      # the extended edges do not meet ahead
            t = ((c[0] - a[0]) * f[1] - (c[1] - a[1]) * f[0]) / den
            p = (a[0] + t * e[0], a[1] + t * e[1])
            added = 0.5 * abs(_cross(b, p, c))
            if best is None or added < best[0]:
                best = (added, i, p)
        if best is None:
            raise ValueError("cannot reduce the ring's vertex count")
        _, i, p = best
        k = len(pts)
        pts[i] = p
        del pts[(i + 1) % k]
    out = convex_clean(pts)
    if out is None or len(out) > max_vertices:
        raise ValueError("cannot reduce the ring's vertex count")
    return out


def fit_all(rings: Sequence[np.ndarray], max_vertices: int) -> list[np.ndarray]:
    """Every ring within the vertex limit: those above it refitted outward (fit_vertices)."""
    return [r if len(r) <= max_vertices else fit_vertices(r, max_vertices) for r in rings]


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


@dataclass(frozen=True)
class MovingCell:
    """A convex cell; `ring` (CCW, metres) holds at time `at_s`."""

    ring: np.ndarray
    velocity: tuple[float, float] = (0.0, 0.0)   # m/s, local frame
    at_s: float = 0.0
    t_on_s: float = -math.inf
    t_off_s: float = math.inf
    name: str = ""

    def exists(self, t: float) -> bool:
        return self.t_on_s <= t < self.t_off_s

    def at(self, t: float) -> np.ndarray | None:
        """The ring at time t, or None when the cell does not exist then."""
        if not self.exists(t):
            return None
        dt = t - self.at_s
        return self.ring + np.array([self.velocity[0] * dt, self.velocity[1] * dt])

    def centre(self, t: float) -> tuple[float, float]:
        """Vertex mean at time t (existence ignored): for plotting tracks."""
        c = self.ring.mean(axis=0)
        dt = t - self.at_s
        return (float(c[0] + self.velocity[0] * dt), float(c[1] + self.velocity[1] * dt))


def snapshot(cells: Sequence[MovingCell], t: float) -> list[np.ndarray]:
    """The true weather at time t: every existing cell's ring."""
    out = []
    for c in cells:
        r = c.at(t)
        if r is not None:
            out.append(r)
    return out


def make_moving_cell(fld: str, ring: np.ndarray, velocity: tuple[float, float] = (0.0, 0.0),
                     at_s: float = 0.0, t_on_s: float = -math.inf, t_off_s: float = math.inf,
                     name: str = "") -> MovingCell:
    """Check and normalise one cell; ValueError names `fld`."""
    if ring.ndim != 2 or ring.shape[1] != 2 or len(ring) < 3:
        raise ValueError(f"{fld}: needs at least 3 vertices")
    if not np.all(np.isfinite(ring)):
        raise ValueError(f"{fld}: vertices must be finite")
    for v, name_ in ((velocity[0], "velocity"), (velocity[1], "velocity"), (at_s, "at_s")):
        if not math.isfinite(v):
            raise ValueError(f"{fld}.{name_}: must be finite")
    if not t_on_s < t_off_s:
        raise ValueError(f"{fld}: t_on_s ({t_on_s}) must be before t_off_s ({t_off_s})")
    pts = ring[:-1] if len(ring) > 3 and np.array_equal(ring[0], ring[-1]) else ring
    shape = make_cell([float(v) for v in pts[:, 0]], [float(v) for v in pts[:, 1]])
    if isinstance(shape, str):
        raise ValueError(f"{fld}: {'is degenerate' if shape == 'cell_degenerate' else 'is not convex'}")
    clean = convex_clean(pts)
    if clean is None:
        raise ValueError(f"{fld}: is degenerate (area below {MIN_AREA_M2} m^2)")
    return MovingCell(clean, (float(velocity[0]), float(velocity[1])), float(at_s),
                      float(t_on_s), float(t_off_s), name)
