"""Where `wxavoid fly` gets its route from (-> wxavoid.spec.sim.flight_metrics.RouteContext).

- a plan scenario (`wxavoid plan` input): planned with wxavoid.pywrap.plan, its
  `waypoints` flown; its weather (the first forecast set) is static;
- a sim scenario (has `weather`, `weather_xml` or `sim`): flown in closed
  loop first (wxavoid.spec.sim.loop), then its flown waypoints;
- a sim result (`wxavoid simulate --json`: has `flown_waypoints`): those
  waypoints; it does not carry the weather, so pass the sim scenario it came
  from (`scenario_doc`) to check cells; without it only the corridor is checked.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.sim.flight_metrics import RouteContext, sim_context
from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import DEFAULT_SPEC, KT_TO_MPS

_PLAN_ONLY = ("active", "previous")
_SIM_KEYS = ("weather", "weather_xml", "sim")


def _static_cells(doc: dict[str, Any], base_dir: Path | None) -> Any:
    """The plan scenario's weather as a sim scenario (first set, static)."""
    from wxavoid.spec.sim.scenario import parse_sim_scenario

    keep = {k: v for k, v in doc.items() if k in ("source", "target", "speed_kt", "frame", "forecasts")}
    keep["params"] = {k: v for k, v in doc.get("params", {}).items() if k not in ("n_intent", "radar_rule")}
    return parse_sim_scenario(keep, base_dir)


def from_plan(doc: dict[str, Any], base_dir: Path | None, engine: str = "c") -> RouteContext:
    from wxavoid.pywrap import api

    res = api.plan(doc, engine=engine)
    scn = _static_cells(doc, base_dir)
    wp = np.array(res["path"], dtype=np.float64) if doc.get("frame") == "local_m" else None
    if wp is None:
        wp = np.array([scn.aeqd.forward(lon, lat) for lon, lat in res["waypoints"]], dtype=np.float64)
    aeqd = scn.aeqd or Aeqd.at_midpoint((0.0, 0.0), (0.0, 0.0), DEFAULT_SPEC.earth_radius_m)
    d_corr = float(scn.params.get("d_corr_m", DEFAULT_SPEC.d_corr_m))
    return RouteContext(wp, aeqd, scn.cells, LegFrame.between(scn.source, scn.target), d_corr, scn.speed_mps,
                        float(res["grid"]["spacing_m"]))


def from_sim_scenario(doc: dict[str, Any], base_dir: Path | None, engine: str = "c") -> RouteContext:
    from wxavoid.pywrap.api import simulate
    from wxavoid.spec.sim.scenario import parse_sim_scenario

    return sim_context(simulate(parse_sim_scenario(doc, base_dir), engine=engine))


def from_sim_result(doc: dict[str, Any], scenario_doc: dict[str, Any] | None, base_dir: Path | None) -> RouteContext:
    """A `simulate --json` result; weather and speed from `scenario_doc` when given."""
    from wxavoid.spec.sim.scenario import parse_sim_scenario

    pts = np.array(doc["flown_waypoints"], dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
        raise ValueError("flown_waypoints: need at least two [x, y] points")
    local = bool(np.any(np.abs(pts) > 360.0))                 # a local_m run (metres), else lon/lat
    src, dst = tuple(pts[0]), tuple(pts[-1])
    aeqd = Aeqd.at_midpoint((0.0, 0.0) if local else src, (0.0, 0.0) if local else dst, DEFAULT_SPEC.earth_radius_m)
    wp = pts if local else np.array([aeqd.forward(*p) for p in pts])
    cells: tuple = ()
    speed = float(doc["path_length_m"]) / float(doc["flight_time_s"])
    d_corr = DEFAULT_SPEC.d_corr_m
    if scenario_doc is not None:
        scn = parse_sim_scenario(scenario_doc, base_dir)
        cells, speed = scn.cells, scn.speed_kt * KT_TO_MPS
        d_corr = float(scn.params.get("d_corr_m", d_corr))
    leg = LegFrame.between((float(wp[0, 0]), float(wp[0, 1])), (float(wp[-1, 0]), float(wp[-1, 1])))
    return RouteContext(wp, aeqd, cells, leg, d_corr, speed, float(doc["grid"]["spacing_m"]))


def route_context(doc: Any, base_dir: Path | None = None, scenario_doc: dict[str, Any] | None = None,
                  engine: str = "c") -> RouteContext:
    """The route of a plan scenario, a sim scenario or a sim result (see the module docstring)."""
    if not isinstance(doc, dict):
        raise ValueError("input: must be a JSON object")
    if "flown_waypoints" in doc:
        return from_sim_result(doc, scenario_doc, base_dir)
    if any(k in doc for k in _SIM_KEYS):
        return from_sim_scenario(doc, base_dir, engine)
    if "forecasts" in doc:
        return from_plan(doc, base_dir, engine)
    raise ValueError("input: neither a plan scenario (forecasts), a sim scenario (weather/sim) "
                     "nor a sim result (flown_waypoints)")
