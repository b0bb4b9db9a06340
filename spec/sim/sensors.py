"""Weather sensors of the simulator (§3.1 "Weather data").

Each sensor answers scan(t, position, heading) with a Scan: the cells it
reports (convex CCW rings, local frame, metres) and `data_time_s`, the time
those cells describe (the forecast measures velocities over data times).

- truth:  every existing cell at t (reference runs).
- ground: the whole area, but only as the latest snapshot, taken every
          `period_s` (15 min, OPERA) and delivered `latency_s` later: the cells
          as they were when it was taken.
- radar:  real time, but only inside the radar's coverage: range `range_m`
          (60 km) and an azimuth sector of ±`half_angle_deg` about the heading.
          Default ±60°: it holds every standard manoeuvre's next waypoint
          (at most 45° off the heading, seen from up to 2Tv before the active
          waypoint) with 15° to spare for pure-pursuit heading error, as
          forward-looking airborne weather radars scan roughly that wide; and
          a sector of at most ±90° keeps the coverage convex, so every clipped
          cell stays convex. The arc is replaced by an inscribed polygon
          (`arc_step_deg` per edge), i.e. the radar sees slightly less than
          the true disc sector, never more. Cells cut by the coverage's edge
          are flagged `partial`: their centroids move with the coverage, not
          with the weather (wxavoid.spec.sim.tracking estimates their velocity from
          the part of the boundary really seen).
- radar+ground: both on board: the radar's scan, with the ground service's
          scan beside it (`Scan.ground`); wxavoid.spec.sim.tracking fuses them.

A ground scan carries the snapshot before it (`Scan.earlier`, `period_s`
older): a receiver keeps the last two snapshots, and Alg. 7 needs two distinct
observations, not two reads of the same snapshot (docs/forecast_sensors.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from wxavoid.spec.sim.weather import MovingCell, snapshot

from wxavoid.spec.geometry import clip_convex, signed_area

SENSORS = ("radar", "ground", "truth", "radar+ground")


@dataclass(frozen=True)
class Scan:
    time_s: float                 # when the scan was taken
    data_time_s: float            # the time the cells describe
    cells: tuple[np.ndarray, ...]
    coverage: np.ndarray | None = None   # CCW ring of what the radar saw; None: everything
    partial: tuple[bool, ...] = ()       # per cell: only part of it was in view (radar)
    earlier: Scan | None = None          # ground service: the previous snapshot
    ground: Scan | None = None           # radar+ground: the ground service's scan at the same time

    def is_partial(self, i: int) -> bool:
        return bool(self.partial) and self.partial[i]

    def all_cells(self) -> list[np.ndarray]:
        """Every cell reported now, as observed (the weather set with forecasts off)."""
        return list(self.cells) + (list(self.ground.cells) if self.ground is not None else [])


class Sensor(Protocol):
    name: str

    def scan(self, t: float, pos: tuple[float, float], heading: float) -> Scan: ...


@dataclass(frozen=True)
class Truth:
    cells: tuple[MovingCell, ...]
    name: str = "truth"

    def scan(self, t: float, pos: tuple[float, float], heading: float) -> Scan:
        return Scan(t, t, tuple(snapshot(self.cells, t)))


@dataclass(frozen=True)
class GroundService:
    cells: tuple[MovingCell, ...]
    period_s: float = 900.0
    phase_s: float = 0.0          # a snapshot is taken at phase_s + k*period_s
    latency_s: float = 0.0        # and delivered latency_s later
    name: str = "ground"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.period_s) and self.period_s > 0.0):
            raise ValueError(f"ground_period_s: must be > 0, got {self.period_s!r}")
        if not (math.isfinite(self.latency_s) and self.latency_s >= 0.0):
            raise ValueError(f"ground_latency_s: must be >= 0, got {self.latency_s!r}")

    def issue_time(self, t: float) -> float:
        """The latest issue time at or before t."""
        return self.phase_s + math.floor((t - self.phase_s) / self.period_s) * self.period_s

    def scan(self, t: float, pos: tuple[float, float], heading: float) -> Scan:
        ti = self.issue_time(t - self.latency_s)
        before = ti - self.period_s
        earlier = Scan(t, before, tuple(snapshot(self.cells, before)))
        return Scan(t, ti, tuple(snapshot(self.cells, ti)), earlier=earlier)


@dataclass(frozen=True)
class Radar:
    cells: tuple[MovingCell, ...]
    range_m: float = 60000.0
    half_angle_deg: float = 60.0
    arc_step_deg: float = 10.0
    name: str = "radar"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.range_m) and self.range_m > 0.0):
            raise ValueError(f"radar_range_km: must be > 0, got {self.range_m / 1000.0!r}")
        if not 0.0 < self.half_angle_deg <= 90.0:
            raise ValueError(f"radar_half_angle_deg: {self.half_angle_deg!r} outside (0, 90] "
                             "(a wider sector is not convex)")
        if not 0.0 < self.arc_step_deg <= 30.0:
            raise ValueError(f"radar_arc_step_deg: {self.arc_step_deg!r} outside (0, 30]")

    def coverage(self, pos: tuple[float, float], heading: float) -> np.ndarray:
        """CCW ring: the aircraft, then the inscribed arc from -half to +half."""
        half = math.radians(self.half_angle_deg)
        steps = max(1, math.ceil(2.0 * self.half_angle_deg / self.arc_step_deg))
        pts = [pos]
        for i in range(steps + 1):
            a = heading - half + 2.0 * half * i / steps
            pts.append((pos[0] + self.range_m * math.cos(a), pos[1] + self.range_m * math.sin(a)))
        return np.array(pts, dtype=np.float64)

    def sees(self, p: tuple[float, float], pos: tuple[float, float], heading: float) -> bool:
        """Is point p inside the coverage (closed)?"""
        cov = self.coverage(pos, heading)
        k = len(cov)
        for i in range(k):
            a, b = cov[i], cov[(i + 1) % k]
            if (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) < 0.0:
                return False
        return True

    def scan(self, t: float, pos: tuple[float, float], heading: float) -> Scan:
        cov = self.coverage(pos, heading)
        seen, partial = [], []
        for ring in snapshot(self.cells, t):
            part = clip_convex(ring, cov)
            if part is not None:
                seen.append(part)
                partial.append(signed_area(part) < (1.0 - 1e-9) * abs(signed_area(ring)))
        return Scan(t, t, tuple(seen), cov, tuple(partial))


@dataclass(frozen=True)
class RadarGround:
    """The radar and the ground service on one aircraft."""

    radar: Radar
    ground: GroundService
    name: str = "radar+ground"

    def sees(self, p: tuple[float, float], pos: tuple[float, float], heading: float) -> bool:
        return self.radar.sees(p, pos, heading)

    def scan(self, t: float, pos: tuple[float, float], heading: float) -> Scan:
        r = self.radar.scan(t, pos, heading)
        return Scan(r.time_s, r.data_time_s, r.cells, r.coverage, r.partial, ground=self.ground.scan(t, pos, heading))


def radar_of(sensor: Sensor) -> Radar | None:
    """The radar of a sensor that has one (its coverage decides what is seen), else None."""
    if isinstance(sensor, Radar):
        return sensor
    return sensor.radar if isinstance(sensor, RadarGround) else None


def make_sensor(name: str, cells: tuple[MovingCell, ...], *, radar_range_m: float = 60000.0,
                radar_half_angle_deg: float = 60.0, ground_period_s: float = 900.0,
                ground_phase_s: float = 0.0, ground_latency_s: float = 0.0) -> Sensor:
    if name == "truth":
        return Truth(cells)
    if name == "ground":
        return GroundService(cells, ground_period_s, ground_phase_s, ground_latency_s)
    if name == "radar":
        return Radar(cells, radar_range_m, radar_half_angle_deg)
    if name == "radar+ground":
        return RadarGround(Radar(cells, radar_range_m, radar_half_angle_deg),
                           GroundService(cells, ground_period_s, ground_phase_s, ground_latency_s))
    raise ValueError(f"sensor: {name!r} not one of {SENSORS}")
