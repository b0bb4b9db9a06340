"""Python API over the generated C core and the Python reference.

    pywrap.plan(scenario_dict, engine="c" | "python", spec="default") -> result dict
    pywrap.forecast(scan1, scan2, T_s, dT_s, ...)                   -> weather sets
    pywrap.simulate(sim_scenario, engine="c", algorithm="astar")    -> SimResult

Bad input raises spec.WxaError (a ValueError) whose `.code` is the status name
and whose message names the field."""

from pywrap.api import ENGINES, c_engine, forecast, plan, plan_many, simulate
from spec.core.errors import WxaError

__all__ = ["plan", "plan_many", "forecast", "simulate", "c_engine", "ENGINES", "WxaError"]
