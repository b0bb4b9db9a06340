"""One campaign run: a pure function of its parameters (wxavoid.spec.sim.campaign), so any
executor (in-process, Dask) gives the same record.

record = run id and index, campaign, scenario name and digest, the varied
parameters, engine, algorithm, every metric of wxavoid.spec.sim.loop.summarize (scalars),
`corridor_use` (largest |lateral offset| / d_corr), the optional JSBSim
flight metrics (`fly = true`), the spec digest and the package version, and
the timing fields of TIMING_FIELDS (the only fields that differ between
repeated runs).
"""

from __future__ import annotations

import copy
import math
import time
from importlib import metadata
from typing import Any

from wxavoid.spec.core.params import SPECS
from wxavoid.spec.sim.campaign import METRICS

TIMING_FIELDS: tuple[str, ...] = ("plan_time_mean_s", "plan_time_max_s", "wall_s")


def _velocity(fld: str, cell: dict[str, Any], towards: float | None, speed: float | None) -> list[float]:
    ve, vn = cell.get("velocity_kmh", [0.0, 0.0])
    s = math.hypot(ve, vn) if speed is None else speed
    if towards is None:
        if s > 0.0 and math.hypot(ve, vn) == 0.0:
            raise ValueError(f"cell_speed_kmh: {fld} has no direction of motion; vary direction_deg too")
        a = math.atan2(ve, vn)
    else:
        a = math.radians(towards)
    return [s * math.sin(a), s * math.cos(a)]


def scenario_doc(params: dict[str, Any]) -> dict[str, Any]:
    """The sim scenario document of one run: the base (or storm `seed`) with the varied settings applied."""
    from wxavoid.spec.sim.storms import random_storms

    vary = params["vary"]
    doc = copy.deepcopy(params["base"]) if params.get("base") is not None else random_storms(vary["seed"], params["storms"])
    towards, speed = vary.get("direction_deg"), vary.get("cell_speed_kmh")
    if towards is not None or speed is not None:
        cells = [("weather", c) for c in doc.get("weather", [])]
        cells += [("forecasts[0]", c) for c in (doc.get("forecasts") or [[]])[0]]
        for i, (where, c) in enumerate(cells):
            c["velocity_kmh"] = _velocity(f"{where} cell {i}", c, towards, speed)
    sim = dict(doc.get("sim", {}))
    sim.update({k: vary[k] for k in ("forecast", "n_intent", "sensor") if k in vary})
    doc["sim"] = sim
    return doc


def _corridor_use(res: Any) -> float:
    d_corr = float(res.scenario.params.get("d_corr_m", SPECS[res.scenario.config.spec].d_corr_m))
    return max(abs(res.leg.to_leg(float(p[0]), float(p[1]))[0]) for p in res.track) / d_corr


def _metrics(res: Any) -> dict[str, Any]:
    s = res.summary
    out = {k: s[k] for k in METRICS if k in s}
    out["plan_time_mean_s"], out["plan_time_max_s"] = s["plan_time_s"]["mean"], s["plan_time_s"]["max"]
    out["corridor_use"] = _corridor_use(res)
    return out


def _version() -> str:
    try:
        return metadata.version("wxavoid")
    except metadata.PackageNotFoundError:
        return "unknown"


def run(params: dict[str, Any]) -> dict[str, Any]:
    """Simulate one run and return its record (see the module docstring)."""
    from wxavoid.pywrap.api import simulate
    from wxavoid.spec.sim.scenario import parse_sim_scenario

    t0 = time.perf_counter()
    st = params["settings"]
    doc = scenario_doc(params)
    scn = parse_sim_scenario(doc)
    res = simulate(scn, engine=st["engine"], algorithm=st["algorithm"])
    metrics = _metrics(res)
    if st.get("fly"):
        from wxavoid.spec.sim.flight_metrics import fly_sim_result

        metrics.update(fly_sim_result(res, aircraft=st["aircraft"]))
    if params.get("metrics") is not None:
        metrics = {k: v for k, v in metrics.items() if k in params["metrics"] or k == "status"}
    rec: dict[str, Any] = {"run_id": params["run_id"], "run_index": params["run_index"],
                           "campaign": params["campaign"], "scenario": scn.name,
                           "scenario_digest": params["scenario_digest"]}
    rec.update(params["vary"])
    rec.update({"engine": st["engine"], "algorithm": st["algorithm"]})
    rec.update(metrics)
    rec.update({"spec_digest": SPECS[scn.config.spec].digest(), "version": _version(),
                "wall_s": time.perf_counter() - t0})
    return rec
