"""How a JSBSim flight (wxavoid.spec.sim.flight) compares with the planned route.

- cross-track error: distance of each flown sample to the planned polyline;
  its maximum and RMS over time;
- max bank;
- weather: the flown track and the planned route are both scored by
  wxavoid.spec.sim.metrics.Metrics (exact segment/cell clipping), at scenario time
  t = flown distance / scenario speed (the plan's timetable: moving cells are
  where the plan expected them when the aircraft gets there);
- corridor: largest violation of the flown track and of the plan, and whether
  the flight left the corridor by more than the plan did (1 m tolerance;
  `fly_extra_corridor_violation_m` says by how much).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from wxavoid.spec.sim.flight import KT, Flight, fly_route
from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.sim.metrics import Metrics
from wxavoid.spec.sim.weather import MovingCell

CORRIDOR_TOL_M = 1.0


@dataclass(frozen=True)
class RouteContext:
    """What a flight is judged against: the route and its weather, corridor and scenario speed."""

    waypoints: np.ndarray                 # (k, 2) local metres
    aeqd: Aeqd
    cells: tuple[MovingCell, ...]
    leg: LegFrame
    d_corr_m: float
    scenario_speed_mps: float
    spacing_m: float                      # the planner's grid spacing d


def cross_track(track: np.ndarray, route: np.ndarray) -> np.ndarray:
    """Distance (m) of every track point to the polyline `route`."""
    a, ab = route[:-1], np.diff(route, axis=0)
    l2 = np.maximum(np.sum(ab * ab, axis=1), 1e-300)
    best = np.full(len(track), np.inf)
    for k in range(len(a)):
        s = np.clip(((track - a[k]) @ ab[k]) / l2[k], 0.0, 1.0)
        q = a[k] + s[:, None] * ab[k]
        best = np.minimum(best, np.hypot(track[:, 0] - q[:, 0], track[:, 1] - q[:, 1]))
    return best


def score_path(path: np.ndarray, ctx: RouteContext) -> Metrics:
    """Weather and corridor metrics of a polyline flown at the scenario speed."""
    m = Metrics(ctx.cells, ctx.leg, ctx.d_corr_m, ctx.scenario_speed_mps)
    t = 0.0
    for a, b in zip(path[:-1], path[1:]):
        dt = float(np.hypot(*(b - a))) / ctx.scenario_speed_mps
        m.step(t, (float(a[0]), float(a[1])), (float(b[0]), float(b[1])), dt)
        t += dt
    return m


def flight_metrics(f: Flight, ctx: RouteContext) -> dict[str, Any]:
    """The fly_* metrics of one flight (see the module docstring)."""
    xte = cross_track(f.track, ctx.waypoints)
    dt = np.diff(f.times)
    rms = float(np.sqrt(np.sum(0.5 * (xte[1:] ** 2 + xte[:-1] ** 2) * dt) / max(float(np.sum(dt)), 1e-9)))
    flown, plan = score_path(f.track, ctx), score_path(ctx.waypoints, ctx)
    return {
        "fly_max_xte_m": float(xte.max()), "fly_rms_xte_m": rms,
        "fly_max_bank_deg": float(np.abs(f.bank_deg).max()),
        "fly_cell_entries": len(flown.entries), "fly_time_in_weather_s": flown.time_in_weather_s,
        "plan_cell_entries": len(plan.entries),
        "fly_max_corridor_violation_m": flown.max_corridor_violation_m,
        "plan_max_corridor_violation_m": plan.max_corridor_violation_m,
        "fly_extra_corridor_violation_m": flown.max_corridor_violation_m - plan.max_corridor_violation_m,
        "fly_worse_corridor": flown.max_corridor_violation_m > plan.max_corridor_violation_m + CORRIDOR_TOL_M,
        "fly_speed_kt": f.speed_mps / KT, "fly_time_s": float(f.times[-1] - f.times[0]),
        "fly_finished": f.finished,
    }


def fly_context(ctx: RouteContext, aircraft: str = "c172x") -> tuple[Flight, dict[str, Any]]:
    f = fly_route(ctx.waypoints, ctx.aeqd, aircraft)
    return f, flight_metrics(f, ctx)


def sim_context(res: Any) -> RouteContext:
    """The RouteContext of a wxavoid.spec.sim.loop.SimResult: its flown waypoints, weather and corridor."""
    from wxavoid.spec.core.params import DEFAULT_SPEC, SPECS

    scn = res.scenario
    aeqd = scn.aeqd if scn.aeqd is not None else Aeqd.at_midpoint((0.0, 0.0), (0.0, 0.0), DEFAULT_SPEC.earth_radius_m)
    d_corr = float(scn.params.get("d_corr_m", SPECS[scn.config.spec].d_corr_m))
    wp = np.array([w.xy for w in res.flown_waypoints], dtype=np.float64)
    return RouteContext(wp, aeqd, scn.cells, res.leg, d_corr, scn.speed_mps, float(res.grid["spacing_m"]))


def fly_sim_result(res: Any, aircraft: str = "c172x") -> dict[str, Any]:
    """Campaign metric (`fly = true`): fly a closed-loop run's waypoints with JSBSim."""
    return fly_context(sim_context(res), aircraft)[1]
