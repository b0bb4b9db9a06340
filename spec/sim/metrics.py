"""Per-run metrics of the closed loop, accumulated step by step and exactly.

During one guidance step the aircraft flies a straight segment at constant
speed and every cell moves rigidly at constant velocity, so in the cell's own
frame the aircraft's relative path is also a straight segment: the part of
the step spent inside the cell is that segment clipped by the (convex) cell
(Cyrus–Beck), further clipped to the cell's existence window. Nothing is
sampled; grazing a corner between two steps is not missed.

- time / distance in weather: measure of the union over cells of the inside
  intervals (overlapping cells count once).
- cell entries: per cell, an inside interval of positive length that starts
  inside the step, or at its start when the aircraft was not inside that cell
  at the end of the previous step (so being inside at t = 0 is one entry).
- corridor violation: v(s) = max(0, |lateral offset| - d_corr); its maximum
  and its integral over the flown distance (m·m), exact on each segment.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from wxavoid.spec.core.frame import LegFrame
from wxavoid.spec.sim.weather import MovingCell
from wxavoid.spec.geometry import segment_interval

if TYPE_CHECKING:
    import numpy as np


@dataclass
class Entry:
    cell: int
    t_s: float
    pos: tuple[float, float]


@dataclass
class Metrics:
    cells: tuple[MovingCell, ...]
    leg: LegFrame
    d_corr_m: float
    speed_mps: float
    time_in_weather_s: float = 0.0
    entries: list[Entry] = field(default_factory=list)
    max_corridor_violation_m: float = 0.0
    corridor_violation_m2: float = 0.0
    flown_m: float = 0.0
    _inside: list[bool] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._inside = [False] * len(self.cells)

    def inside_intervals(self, t0: float, a: tuple[float, float], b: tuple[float, float], dt: float) -> list[tuple[int, float, float]]:
        """(cell, s0, s1) with 0 <= s0 < s1 <= 1 for a step a->b over [t0, t0+dt]."""
        out = []
        for k, c in enumerate(self.cells):
            ta, tb = t0 - c.at_s, t0 + dt - c.at_s
            ra = (a[0] - c.velocity[0] * ta, a[1] - c.velocity[1] * ta)
            rb = (b[0] - c.velocity[0] * tb, b[1] - c.velocity[1] * tb)
            iv = segment_interval(ra, rb, c.ring)
            if iv is None:
                continue
            s0, s1 = iv
            if math.isfinite(c.t_on_s):
                s0 = max(s0, (c.t_on_s - t0) / dt)
            if math.isfinite(c.t_off_s):
                s1 = min(s1, (c.t_off_s - t0) / dt)
            if s1 > s0:
                out.append((k, s0, s1))
        return out

    def step(self, t0: float, a: tuple[float, float], b: tuple[float, float], dt: float) -> None:
        if dt <= 0.0:
            return
        ivs = self.inside_intervals(t0, a, b, dt)
        now_inside = [False] * len(self.cells)
        for k, s0, s1 in ivs:
            if s0 > 0.0 or not self._inside[k]:
                self.entries.append(Entry(k, t0 + s0 * dt, (a[0] + s0 * (b[0] - a[0]), a[1] + s0 * (b[1] - a[1]))))
            now_inside[k] = s1 >= 1.0
        self._inside = now_inside
        self.time_in_weather_s += _union_length([(s0, s1) for _, s0, s1 in ivs]) * dt
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        self.flown_m += length
        xa, xb = self.leg.to_leg(*a)[0], self.leg.to_leg(*b)[0]
        va, vb = _violation(xa, self.d_corr_m), _violation(xb, self.d_corr_m)
        self.max_corridor_violation_m = max(self.max_corridor_violation_m, va, vb)
        self.corridor_violation_m2 += _violation_integral(xa, xb, self.d_corr_m) * length

    @property
    def distance_in_weather_m(self) -> float:
        return self.time_in_weather_s * self.speed_mps


def _violation(x: float, d: float) -> float:
    return max(0.0, abs(x) - d)


def _violation_integral(xa: float, xb: float, d: float) -> float:
    """∫_0^1 max(0, |xa + s (xb - xa)| - d) ds, exactly (piecewise linear)."""
    cuts = [0.0, 1.0]
    if xb != xa:
        for level in (-d, 0.0, d):
            s = (level - xa) / (xb - xa)
            if 0.0 < s < 1.0:
                cuts.append(s)
    cuts.sort()
    total = 0.0
    for s0, s1 in zip(cuts, cuts[1:]):
        g0 = _violation(xa + s0 * (xb - xa), d)
        g1 = _violation(xa + s1 * (xb - xa), d)
        total += 0.5 * (g0 + g1) * (s1 - s0)
    return total


def merged(ivs: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The union of intervals as disjoint sorted intervals."""
    out: list[tuple[float, float]] = []
    for s0, s1 in sorted(ivs):
        if out and s0 <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], s1))
        else:
            out.append((s0, s1))
    return out


def _union_length(ivs: list[tuple[float, float]]) -> float:
    return sum(s1 - s0 for s0, s1 in merged(ivs))


def heading_changes(nodes: list[tuple[int, int]]) -> int:
    """Turns along a waypoint sequence of grid nodes (row step changes)."""
    steps = [b[1] - a[1] for a, b in zip(nodes, nodes[1:]) if b != a]
    return sum(1 for s, u in zip(steps, steps[1:]) if s != u)


def max_track_error(track: "np.ndarray", waypoints: "np.ndarray") -> float:
    """Largest distance (m) from a flown track point to the polyline of the waypoints:
    how far the guidance strays from the plan (pure pursuit cuts fly-by corners)."""
    import numpy as np

    a, b = waypoints[:-1], waypoints[1:]
    ab = b - a
    L2 = np.maximum(np.sum(ab * ab, axis=1), 1e-300)
    worst = 0.0
    for p in track:
        s = np.clip(np.sum((p - a) * ab, axis=1) / L2, 0.0, 1.0)
        q = a + s[:, None] * ab
        worst = max(worst, float(np.min(np.hypot(q[:, 0] - p[0], q[:, 1] - p[1]))))
    return worst
