"""Fly planned turn points with a JSBSim flight-dynamics model.

The aircraft (a model the `jsbsim` wheel ships, e.g. c172x) starts trimmed at
the first waypoint, on the first segment's course, at its cruise airspeed and
altitude (AIRCRAFT), and is flown by wxavoid.spec.sim.autopilot: fly-by waypoint
switching with turn anticipation, bank limit 25°, altitude and airspeed hold.
Guidance works in the leg's local metric frame (wxavoid.spec.core.frame.Aeqd): JSBSim's
geodetic latitude/longitude are projected each control step and its true
track is rotated by the local convergence of the meridians.

Speed: a light aircraft cruises at ~100 kt, not the scenario's 180 kt. The
route is flown at the aircraft's cruise speed (turn radius ~0.6 km at 25°
instead of ~1.9 km: wxavoid.spec.sim.turns gives both); cells are evaluated at scenario
time, i.e. the flown distance divided by the scenario speed, as if the
aircraft kept the plan's timetable (wxavoid.spec.sim.flight_metrics).
Rates: the flight model runs at 30 Hz, the autopilot at 15 Hz (60/20 Hz fly
the §4.11 route alike, twice as slowly); JSBSim then runs some 500 times
faster than real time here, a 350 km leg at 100 kt (~1.9 h) in ~15 s.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from wxavoid.spec.sim.autopilot import FlyBy, Gains, Holds
from wxavoid.spec.core.frame import Aeqd

FT = 0.3048
KT = 1852.0 / 3600.0


@dataclass(frozen=True)
class Aircraft:
    model: str
    cruise_kt: float       # true airspeed flown
    altitude_ft: float     # above mean sea level (JSBSim's default terrain is at sea level)


AIRCRAFT: dict[str, Aircraft] = {
    "c172x": Aircraft("c172x", 100.0, 5000.0),
    "c172p": Aircraft("c172p", 100.0, 5000.0),
}


@dataclass
class Flight:
    aircraft: Aircraft
    speed_mps: float
    times: np.ndarray       # s
    track: np.ndarray       # (N, 2) local metres
    bank_deg: np.ndarray
    altitude_m: np.ndarray
    airspeed_mps: np.ndarray
    finished: bool          # reached the end of the route (else timed out)


def _convergence(aeqd: Aeqd, lon: float, lat: float) -> float:
    """Bearing (rad, clockwise from local +y) of true north at (lon, lat)."""
    x0, y0 = aeqd.forward(lon, lat)
    x1, y1 = aeqd.forward(lon, lat + 1e-4)
    return math.atan2(x1 - x0, y1 - y0)


def _start(ac: Aircraft, aeqd: Aeqd, route: FlyBy, dt: float) -> Any:
    import jsbsim

    jsbsim.FGJSBBase().debug_lvl = 0
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model(ac.model):
        raise ValueError(f"aircraft: JSBSim could not load {ac.model!r}")
    for n in range(8):                                   # c172x asks for a CSV log in the cwd: none
        if not fdm.set_output_filename(n, os.devnull):
            break
    fdm.disable_output()
    fdm.set_dt(dt)
    lon, lat = aeqd.inverse(float(route.wp[0, 0]), float(route.wp[0, 1]))
    psi = route.bearing[0] - _convergence(aeqd, lon, lat)
    for prop, value in (("ic/h-sl-ft", ac.altitude_ft), ("ic/vt-kts", ac.cruise_kt), ("ic/gamma-deg", 0.0),
                        ("ic/psi-true-deg", math.degrees(psi) % 360.0), ("ic/lat-geod-deg", lat),
                        ("ic/long-gc-deg", lon)):
        fdm[prop] = value
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["fcs/mixture-cmd-norm"] = 1.0
    try:
        fdm["simulation/do_simple_trim"] = 1
    except Exception as exc:                             # JSBSim raises a plain RuntimeError
        raise ValueError(f"aircraft: {ac.model} does not trim at {ac.cruise_kt} kt, {ac.altitude_ft} ft: {exc}")
    return fdm


class _State:
    """Node handles of the JSBSim properties the autopilot reads and writes."""

    READ = ("position/lat-geod-deg", "position/long-gc-deg", "velocities/v-north-fps", "velocities/v-east-fps",
            "attitude/phi-rad", "attitude/theta-rad", "velocities/p-rad_sec", "velocities/q-rad_sec",
            "position/h-sl-ft", "velocities/h-dot-fps", "velocities/vt-fps", "simulation/sim-time-sec")
    WRITE = ("fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/throttle-cmd-norm", "fcs/rudder-cmd-norm")

    def __init__(self, fdm: Any) -> None:
        pm = fdm.get_property_manager()
        self.r = [pm.get_node(p) for p in self.READ]
        self.w = [pm.get_node(p) for p in self.WRITE]

    def read(self) -> list[float]:
        return [n.get_double_value() for n in self.r]

    def write(self, aileron: float, elevator: float, throttle: float) -> None:
        for n, v in zip(self.w, (aileron, elevator, throttle, 0.0)):
            n.set_double_value(v)


def fly_route(waypoints: np.ndarray, aeqd: Aeqd, aircraft: str = "c172x", gains: Gains | None = None,
              dt: float = 1.0 / 30.0, control_every: int = 2, max_time_s: float | None = None) -> Flight:
    """Fly the polyline `waypoints` (local metres of `aeqd`) with JSBSim; see the module docstring."""
    if aircraft not in AIRCRAFT:
        raise ValueError(f"aircraft: {aircraft!r} not one of {sorted(AIRCRAFT)}")
    ac, g = AIRCRAFT[aircraft], gains or Gains()
    v = ac.cruise_kt * KT
    route = FlyBy(waypoints, v, g)
    fdm = _start(ac, aeqd, route, dt)
    st = _State(fdm)
    holds = Holds(g, ac.altitude_ft * FT, v, fdm["fcs/elevator-cmd-norm"], fdm["fcs/throttle-cmd-norm"],
                  fdm["attitude/theta-rad"])
    limit = max_time_s if max_time_s is not None else 1.5 * float(route.length.sum()) / v + 600.0
    rows, finished, cdt = [], False, dt * control_every
    while True:
        lat, lon, vn, ve, phi, theta, p, q, h, hdot, vt, t = st.read()
        pos = aeqd.forward(lon, lat)
        rows.append((t, pos[0], pos[1], phi, h * FT, vt * FT))
        xte, finished = route.update(pos)
        if finished or t > limit:
            break
        track = math.atan2(ve, vn) + _convergence(aeqd, lon, lat)
        st.write(holds.aileron(route.bank_command(xte, track), phi, p, cdt),
                 holds.elevator(h * FT, hdot * FT, theta, q, cdt), holds.throttle(vt * FT, cdt))
        for _ in range(control_every):
            fdm.run()
    a = np.array(rows)
    return Flight(ac, v, a[:, 0], a[:, 1:3], np.degrees(a[:, 3]), a[:, 4], a[:, 5], finished)
