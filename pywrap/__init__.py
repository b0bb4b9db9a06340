"""Python API over the generated C core and the Python reference.

    pywrap.plan(scenario_dict, engine="c" | "python", spec="default") -> result dict

Bad input raises spec.WxaError (a ValueError) whose `.code` is the status name
and whose message names the field."""

from __future__ import annotations

import threading
from typing import Any

from spec.errors import WxaError
from spec.params import SPECS
from spec.problem import prepare
from spec.reference import plan_problem
from spec.scenario import parse_scenario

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


def plan(scenario: dict[str, Any], engine: str = "c", spec: str = "default") -> dict[str, Any]:
    """Plan one scenario (the Scenario JSON as a dict) with the chosen engine."""
    if engine not in ENGINES:
        raise ValueError(f"engine: {engine!r} not one of {ENGINES}")
    if spec not in SPECS:
        raise ValueError(f"spec: {spec!r} not one of {sorted(SPECS)}")
    scn = parse_scenario(scenario, SPECS[spec])
    if engine == "python":
        return plan_problem(prepare(scn, SPECS[spec]))
    return c_engine(spec).plan(scn)


def forecast(scan1: Any, scan2: Any, T_s: float, dT_s: float, n: int = 3, lead_s: float = 0.0,
             gate_mps: float = 40.0, engine: str = "c", spec: str = "default") -> list[list[Any]]:
    """Thesis Alg. 7 forecast (spec.forecast rules) with the chosen engine."""
    if engine == "python":
        from spec.forecast import forecast as py_forecast

        return py_forecast(scan1, scan2, T_s, dT_s, n=n, lead_s=lead_s, gate_mps=gate_mps)
    if engine != "c":
        raise ValueError(f"engine: {engine!r} not one of {ENGINES}")
    return c_engine(spec).forecast(scan1, scan2, T_s, dT_s, n, lead_s, gate_mps)


__all__ = ["plan", "forecast", "c_engine", "ENGINES", "WxaError"]
