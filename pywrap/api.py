"""The Python API: plan, forecast and simulate on the C core or the Python reference."""

from __future__ import annotations

import threading
from typing import Any

from spec.core.constants import GATE_MPS
from spec.core.params import SPECS
from spec.core.problem import prepare
from spec.core.result import plan_problem
from spec.core.scenario import parse_scenario
from spec.planners import registry
from spec.sim.loop import SimResult
from spec.sim.loop import simulate as simulate_loop
from spec.sim.scenario import SimScenario

ENGINES = ("c", "python")
_local = threading.local()


def c_engine(spec: str = "default", variant: str | None = None) -> Any:
    """This thread's CEngine for a spec (created on first use). The default build
    can be swapped for an instrumented one with WXA_C_VARIANT (e.g. cov, mcdc)."""
    import os

    from pywrap.engine_c import CEngine

    if variant is None:
        variant = os.environ.get("WXA_C_VARIANT") or None

    key = (spec, variant)
    cache = getattr(_local, "engines", None)
    if cache is None:
        cache = _local.engines = {}
    if key not in cache:
        cache[key] = CEngine(spec, variant)
    return cache[key]


def _default_engine(spec: str) -> Any:
    """c_engine(spec) with the variant of WXA_C_VARIANT, looked up once per thread and spec."""
    import os

    fast = getattr(_local, "fast", None)
    if fast is None:
        fast = _local.fast = {}
    key = (spec, os.environ.get("WXA_C_VARIANT") or None)
    eng = fast.get(key)
    if eng is None:
        eng = fast[key] = c_engine(spec, key[1])
    return eng


def plan(scenario: dict[str, Any], engine: str = "c", spec: str = "default") -> dict[str, Any]:
    """Plan one scenario (the Scenario JSON as a dict) with the chosen engine."""
    if engine not in ENGINES:
        raise ValueError(f"engine: {engine!r} not one of {ENGINES}")
    if spec not in SPECS:
        raise ValueError(f"spec: {spec!r} not one of {sorted(SPECS)}")
    if engine == "c":
        return _default_engine(spec).plan_doc(scenario)
    scn = parse_scenario(scenario, SPECS[spec])
    return plan_problem(prepare(scn, SPECS[spec]))


def plan_many(scenarios: Any, engine: str = "c", spec: str = "default") -> list[dict[str, Any]]:
    """plan() over a sequence of scenarios; on engine "c" one engine and its buffers serve them all."""
    if engine != "c":
        return [plan(s, engine, spec) for s in scenarios]
    if spec not in SPECS:
        raise ValueError(f"spec: {spec!r} not one of {sorted(SPECS)}")
    return _default_engine(spec).plan_many(scenarios)


def forecast(scan1: Any, scan2: Any, T_s: float, dT_s: float, n: int = 3, lead_s: float = 0.0,
             gate_mps: float = GATE_MPS, engine: str = "c", spec: str = "default") -> list[list[Any]]:
    """Thesis Alg. 7 forecast (spec.core.forecast rules) with the chosen engine."""
    if engine == "python":
        from spec.core.forecast import forecast as py_forecast

        return py_forecast(scan1, scan2, T_s, dT_s, n=n, lead_s=lead_s, gate_mps=gate_mps)
    if engine != "c":
        raise ValueError(f"engine: {engine!r} not one of {ENGINES}")
    return c_engine(spec).forecast(scan1, scan2, T_s, dT_s, n, lead_s, gate_mps)


def simulate(scn: SimScenario, engine: str = "c", algorithm: str = "astar",
             progress: Any = None) -> SimResult:
    """Fly a SimScenario in closed loop: A* (and the forecast) on `engine`, or another
    planner of spec.planners (Python references) by `algorithm`."""
    registry.planner(algorithm)                          # ValueError naming the algorithm
    if engine not in ENGINES:
        raise ValueError(f"engine: {engine!r} not one of {ENGINES}")
    name = scn.config.spec

    def planner(doc: dict[str, Any]) -> dict[str, Any]:
        if algorithm == "astar":
            return plan(doc, engine=engine, spec=name)
        return registry.plan(doc, algorithm, SPECS[name])

    def forecaster(*args: Any, **kw: Any) -> list[list[Any]]:
        return forecast(*args, engine=engine, spec=name, **kw)

    return simulate_loop(scn, planner, forecaster, progress, engine=engine, algorithm=algorithm)

