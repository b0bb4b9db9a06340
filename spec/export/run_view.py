"""A closed-loop run (wxavoid.spec.sim.loop.SimResult) as every picture and export shows it, true in time.

- `in_weather`: the pieces of the flown track inside weather exactly as the simulator counts its
  time in weather (wxavoid.spec.sim.metrics: per step, the union over the cells);
- `passing`: every cell where it was when the aircraft passed it (its closest approach);
- `reach_times`: when each flown waypoint was reached;
- `run_view`: the run as a PlanView (wxavoid.spec.export.view) of what was flown: the flown waypoints as
  turn points with their times, each leg between them judged by the simulator's own count, and
  the weather as the aircraft met it, so a map or an export of a run and of a plan are one code."""

from __future__ import annotations

import math
from datetime import datetime
from typing import Any

import numpy as np

from wxavoid.spec.export.view import Move, PlanView, TurnPoint, WeatherSet
from wxavoid.spec.sim.loop import SimResult
from wxavoid.spec.sim.metrics import Metrics, merged

Piece = tuple[np.ndarray, np.ndarray, float, float]      # a, b (local m), t0_s, seconds inside


def in_weather(res: SimResult) -> list[Piece]:
    """The pieces of the flown track inside weather as the simulator counts it: (a, b, t_a, seconds),
    a and b local points, t_a when the aircraft was at a."""
    m = res.metrics
    judge = Metrics(m.cells, m.leg, m.d_corr_m, m.speed_mps)
    out = []
    for i in range(len(res.times) - 1):
        a, b, t0 = res.track[i], res.track[i + 1], float(res.times[i])
        dt = float(res.times[i + 1]) - t0
        if dt <= 0.0:
            continue
        ivs = judge.inside_intervals(t0, (float(a[0]), float(a[1])), (float(b[0]), float(b[1])), dt)
        for s0, s1 in merged([(s0, s1) for _, s0, s1 in ivs]):
            out.append((a + s0 * (b - a), a + s1 * (b - a), t0 + s0 * dt, (s1 - s0) * dt))
    return out


def passing(res: SimResult, reach_m: float, stride: int = 5) -> list[tuple[float, np.ndarray]]:
    """(time, ring) of every cell at its closest approach to the aircraft (sampled every `stride`
    track points), for the cells that come within `reach_m` of the track."""
    out = []
    for cell in res.scenario.cells:
        best: tuple[float, float, np.ndarray] | None = None
        for t, p in zip(res.times[::stride], res.track[::stride]):
            ring = cell.at(float(t))
            if ring is None:
                continue
            d = float(np.min(np.hypot(ring[:, 0] - p[0], ring[:, 1] - p[1])))
            if best is None or d < best[0]:
                best = (d, float(t), ring)
        if best is not None and best[0] <= reach_m:
            out.append((best[1], best[2]))
    return out


def reach_times(res: SimResult) -> list[float]:
    """When each flown waypoint was reached, s after the start: the intent log's reached_at_s, else
    the time of the track point nearest to it (never earlier than the waypoint before)."""
    out = [0.0]
    for w in res.flown_waypoints[1:]:
        seen = [e.reached_at_s for e in res.intent
                if e.waypoint == w and e.reached_at_s is not None and e.reached_at_s >= out[-1]]
        if seen:
            out.append(float(min(seen)))
            continue
        d = np.hypot(res.track[:, 0] - w.xy[0], res.track[:, 1] - w.xy[1])
        out.append(max(out[-1], float(res.times[int(np.argmin(d))])))
    return out


def corridor_local(res: SimResult, samples: int = 33) -> list[np.ndarray]:
    """The corridor's two edges (local m) at the run's cleared d_corr (the simulator's own, metrics.d_corr_m)."""
    ys = np.linspace(0.0, res.leg.length, samples)
    return [np.array([res.leg.from_leg(side * res.metrics.d_corr_m, float(y)) for y in ys]) for side in (-1.0, 1.0)]


def turns_deg(xy: list[tuple[float, float]]) -> list[float]:
    """Heading change at each point of a polyline (local metres), degrees, + right; 0 at the ends."""
    heads = [math.degrees(math.atan2(b[0] - a[0], b[1] - a[1])) for a, b in zip(xy, xy[1:])]
    inner = [(h1 - h0 + 180.0) % 360.0 - 180.0 for h0, h1 in zip(heads, heads[1:])]
    return [0.0] + inner + [0.0] if len(xy) > 1 else [0.0] * len(xy)


def _lonlat(res: SimResult, p: Any) -> tuple[float, float]:
    q = res.scenario.to_output((float(p[0]), float(p[1])))
    return (float(q[0]), float(q[1]))


def _seconds_inside(pieces: list[Piece], t0: float, t1: float) -> float:
    return sum(max(0.0, min(ta + s, t1) - max(ta, t0)) for _, _, ta, s in pieces)


def run_view(res: SimResult, start: datetime | None = None, reach_m: float = 40_000.0) -> PlanView:
    """What was flown, as a PlanView: the flown waypoints (turn points, with the times they were
    reached), each leg between two of them marked `weather` when the simulator counts time in
    weather on it, and one weather set: every cell near the track where it was when passed."""
    scn = res.scenario
    d_corr = res.metrics.d_corr_m
    pieces = in_weather(res)
    pts = [_lonlat(res, w.xy) for w in res.flown_waypoints]
    times = reach_times(res)
    moves = tuple(Move(a, b, i + 1, 1, t0, t1, _seconds_inside(pieces, t0, t1) > 0.0)
                  for i, (a, b, t0, t1) in enumerate(zip(pts, pts[1:], times, times[1:])))
    turns = tuple(TurnPoint(i, p[0], p[1], t, turn) for i, (p, t, turn) in
                  enumerate(zip(pts, times, turns_deg([w.xy for w in res.flown_waypoints]))))
    cells = tuple(np.array([_lonlat(res, q) for q in ring]) for _, ring in passing(res, reach_m))
    corridor = tuple(np.array([_lonlat(res, q) for q in edge]) for edge in corridor_local(res))
    s, g = res.summary, res.grid
    return PlanView(
        frame=scn.frame, source=_lonlat(res, res.leg.from_leg(0.0, 0.0)),
        target=_lonlat(res, res.leg.from_leg(0.0, res.leg.length)), start=start, speed_mps=scn.speed_mps,
        d_corr_m=d_corr, moves=moves, turn_points=turns,
        sets=(WeatherSet(1, cells, None, None, None, name="weather when the aircraft passed it"),) if cells else (),
        corridor=(corridor[0], corridor[1]), through_weather=s["time_in_weather_s"] > 0.0, clear=None,
        planner=f"closed loop, {res.algorithm} ({res.engine} engine), sensor {s['sensor']}, "
                f"forecast {'on' if s['forecast'] else 'off'}, spec {scn.config.spec}",
        weather_source=f"in weather {s['time_in_weather_s']:.0f} s as flown, {len(res.plans)} plans",
        grid=f"grid {g['n']} x {g['n']} nodes at {float(g['spacing_m']) / 1000.0:.2f} km",
        judge="simulator's count")


def flown_track(res: SimResult) -> np.ndarray:
    """(k, 3): lon, lat (or x, y m), t_s of the flown track."""
    return np.array([(*_lonlat(res, p), float(t)) for p, t in zip(res.track, res.times)], dtype=float)
