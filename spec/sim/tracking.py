"""What the aircraft makes of its scans before forecasting (docs/design.md, Time and forecasts; docs/forecast_sensors.md).

The forecast itself is always the forecaster given to the loop (Alg. 7: C
`wxa_forecast` or wxavoid.spec.core.forecast), called once per `Motion`: cells seen at
one data time with the observations that give their velocities. This module
only decides, per sensor, which observations those are:

- truth:  scan 1 and scan 2 (Alg. 6's 3Tv and 2Tv scans).
- ground: the last two distinct snapshots (`Scan.earlier`, 15 min apart).
- radar:  cells whole in both scans: Alg. 7 on the two scans. A cell cut by the
          coverage: its velocity from the part of its boundary really seen
          (`boundary_velocity`), handed to the forecaster as a partner ring
          moved back by that velocity; none measurable (a sliver in view):
          the velocity it had when last measured (`Tracks`), else kept.
- radar+ground: ground cells with their Alg. 7 velocities; each radar view
          takes the velocity of the ground cell it overlaps; a ground cell that
          lies wholly inside the coverage is replaced by what the radar sees
          there (nothing: it is gone); radar views with no ground cell follow
          the radar rule above.

Decisions (matching, velocity estimates) use the Python spec's arithmetic, so
both engines get identical forecaster inputs and fly identical trajectories.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from wxavoid.spec.core.forecast import match, velocities
from wxavoid.spec.sim.sensors import Scan
from wxavoid.spec.geometry import clip_convex, signed_area

N_DIRECTIONS = 72          # support directions probed, 5° apart
EDGE_MARGIN_M = 100.0      # a support point this close to the coverage's edge may be the edge's, not the cell's
MIN_SPREAD = 0.01          # least eigenvalue per direction of Σ u uᵀ: about a 20° arc of boundary normals
MEMORY_S = 1800.0          # a remembered radar velocity expires after 30 min
REFERENCE_S = 60.0         # a known velocity v is handed to Alg. 7 as a partner ring moved back by v·60 s

Velocity = tuple[float, float]


@dataclass(frozen=True)
class Motion:
    """One forecaster call: `latest` seen at `data_time_s`, `earlier` the observations `T_s` before."""

    earlier: tuple[np.ndarray, ...]
    latest: tuple[np.ndarray, ...]
    T_s: float
    data_time_s: float


@dataclass(frozen=True)
class Observed:
    """A plan's weather before forecasting: what moves (by Motion) and what is kept where it is."""

    motions: tuple[Motion, ...]
    kept: tuple[np.ndarray, ...]


def known_motion(ring: np.ndarray, v: Velocity, data_time_s: float) -> Motion:
    """A cell whose velocity is known, as an Alg. 7 input (centroid displacement v·REFERENCE_S)."""
    back = ring - np.array([v[0] * REFERENCE_S, v[1] * REFERENCE_S])
    return Motion((back,), (ring,), REFERENCE_S, data_time_s)


def inside(p: np.ndarray, ring: np.ndarray | None, margin: float) -> bool:
    """Is p inside the CCW convex ring by at least `margin` (None: the whole plane)?"""
    if ring is None:
        return True
    k = len(ring)
    for i in range(k):
        a, b = ring[i], ring[(i + 1) % k]
        ex, ey = b[0] - a[0], b[1] - a[1]
        if (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) < margin * math.hypot(ex, ey):
            return False
    return True


def boundary_velocity(view1: np.ndarray, cov1: np.ndarray | None, view2: np.ndarray, cov2: np.ndarray | None,
                      gap_s: float) -> Velocity | None:
    """Velocity of a convex cell seen in part, from its support function h(u) = max over the cell of u·x.

    Where the view's support point lies inside the coverage (by EDGE_MARGIN_M), it is the cell's own
    (for a convex cell a local maximum is the maximum), so h_view(u) = h_cell(u); a cell moving
    rigidly at v changes h(u) by u·v·gap. Least squares over the directions valid in both scans;
    None when they span too narrow an arc (MIN_SPREAD) to fix both components."""
    rows, rhs = [], []
    for a in 2.0 * math.pi * np.arange(N_DIRECTIONS) / N_DIRECTIONS:
        u = np.array([math.cos(a), math.sin(a)])
        i1, i2 = int(np.argmax(view1 @ u)), int(np.argmax(view2 @ u))
        if inside(view1[i1], cov1, EDGE_MARGIN_M) and inside(view2[i2], cov2, EDGE_MARGIN_M):
            rows.append(u)
            rhs.append((float(view2[i2] @ u) - float(view1[i1] @ u)) / gap_s)
    if len(rows) < 2:
        return None
    A, b = np.array(rows), np.array(rhs)
    M = A.T @ A
    if float(np.linalg.eigvalsh(M)[0]) < MIN_SPREAD * len(rows):
        return None
    vx, vy = np.linalg.solve(M, A.T @ b)
    return (float(vx), float(vy))


def overlap_partner(ring: np.ndarray, others: Sequence[np.ndarray]) -> int:
    """Index of the ring of `others` that overlaps `ring` most, -1 for none."""
    best, best_area = -1, 0.0
    for j, o in enumerate(others):
        part = clip_convex(ring, o)
        area = signed_area(part) if part is not None else 0.0
        if area > best_area:
            best, best_area = j, area
    return best


def two_scans(s1: Scan, s2: Scan) -> Observed:
    """Truth (or any sensor seeing whole cells): Alg. 7 on the two scans."""
    gap = s2.data_time_s - s1.data_time_s
    if not gap > 0.0:
        return Observed((), tuple(s2.cells))
    return Observed((Motion(tuple(s1.cells), tuple(s2.cells), gap, s2.data_time_s),), ())


def ground_snapshots(s2: Scan) -> Observed:
    """Ground service: Alg. 7 between the last two distinct snapshots."""
    if s2.earlier is None:
        return Observed((), tuple(s2.cells))
    return two_scans(s2.earlier, s2)


@dataclass
class Tracks:
    """Radar velocities remembered from earlier plans: a cell once measured keeps its velocity while
    only a sliver of it is seen (a view overlapping where a remembered cell should be now)."""

    seen: list[tuple[np.ndarray, float, Velocity]] = field(default_factory=list)

    def predicted(self, t: float) -> list[np.ndarray]:
        return [r + np.array([v[0] * (t - t0), v[1] * (t - t0)]) for r, t0, v in self.seen]

    def recall(self, ring: np.ndarray, t: float) -> Velocity | None:
        j = overlap_partner(ring, self.predicted(t))
        return self.seen[j][2] if j >= 0 else None

    def remember(self, measured: list[tuple[np.ndarray, Velocity]], t: float) -> None:
        """This plan's measured cells replace the entries they overlap; older ones expire after MEMORY_S."""
        now = self.predicted(t)
        hit = {overlap_partner(r, now) for r, _ in measured}
        old = [e for j, e in enumerate(self.seen) if j not in hit and t - e[1] <= MEMORY_S]
        self.seen = [(r, t, v) for r, v in measured] + old


def radar_scans(s1: Scan, s2: Scan, gate_mps: float, tracks: Tracks, only: Sequence[int] | None = None) -> Observed:
    """Radar: whole cells by Alg. 7; cut cells by their boundary's motion, else by the remembered
    velocity, else kept. `only`: just these scan-2 cells."""
    gap = s2.data_time_s - s1.data_time_s
    idx = list(range(len(s2.cells)) if only is None else only)
    if not gap > 0.0:
        return Observed((), tuple(s2.cells[i] for i in idx))
    whole1 = [c for j, c in enumerate(s1.cells) if not s1.is_partial(j)]
    whole, motions, kept, measured = [], [], [], []
    for i in idx:
        ring, t = s2.cells[i], s2.data_time_s
        j = overlap_partner(ring, s1.cells)
        if j >= 0 and not s2.is_partial(i) and not s1.is_partial(j):
            whole.append(ring)
            continue
        v = boundary_velocity(s1.cells[j], s1.coverage, ring, s2.coverage, gap) if j >= 0 else None
        if v is not None:
            measured.append((ring, v))
        v = v if v is not None else tracks.recall(ring, t)
        if v is None:
            kept.append(ring)
        else:
            motions.append(known_motion(ring, v, t))
    if whole:
        motions.insert(0, Motion(tuple(whole1), tuple(whole), gap, s2.data_time_s))
        measured += list(zip(whole, velocities(whole1, whole, gap, gate_mps)))
    tracks.remember(measured, s2.data_time_s)
    return Observed(tuple(motions), tuple(kept))


def fused(s1: Scan, s2: Scan, now: float, gate_mps: float, tracks: Tracks) -> Observed:
    """Radar + ground service (module docstring)."""
    g = s2.ground
    if g is None or g.earlier is None or not g.data_time_s > g.earlier.data_time_s:
        return radar_scans(s1, s2, gate_mps, tracks)
    gap = g.data_time_s - g.earlier.data_time_s
    vel = velocities(list(g.earlier.cells), list(g.cells), gap, gate_mps)
    tracked = [j >= 0 for j in match(list(g.earlier.cells), list(g.cells), gap, gate_mps)]
    age = now - g.data_time_s
    ground_now = [c + np.array([vx * age, vy * age]) for c, (vx, vy) in zip(g.cells, vel)]
    partner = [overlap_partner(r, ground_now) for r in s2.cells]
    partner = [j if j >= 0 and tracked[j] else -1 for j in partner]     # a new ground cell gives no velocity
    keep = [i for i, c in enumerate(ground_now)
            if not all(inside(p, s2.coverage, 0.0) for p in c)]     # wholly in view: the radar's word counts
    motions = [Motion(tuple(g.earlier.cells), tuple(g.cells[i] for i in keep), gap, g.data_time_s)] if keep else []
    motions += [known_motion(r, vel[j], s2.data_time_s) for r, j in zip(s2.cells, partner) if j >= 0]
    alone = radar_scans(s1, s2, gate_mps, tracks, [i for i, j in enumerate(partner) if j < 0])
    return Observed(tuple(motions) + alone.motions, alone.kept)


def observe(sensor: str, s1: Scan, s2: Scan, now: float, gate_mps: float, tracks: Tracks) -> Observed:
    """The plan's observations for the forecaster, by sensor name (wxavoid.spec.sim.sensors.SENSORS)."""
    if sensor == "ground":
        return ground_snapshots(s2)
    if sensor == "radar":
        return radar_scans(s1, s2, gate_mps, tracks)
    if sensor == "radar+ground":
        return fused(s1, s2, now, gate_mps, tracks)
    return two_scans(s1, s2)
