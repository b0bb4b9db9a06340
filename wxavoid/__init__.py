"""wxavoid: on-board weather avoidance for remotely piloted aircraft.

A thin facade over the project's parts (`spec`: the executable specification and
the Python planners; `codegen`: the C generator; `pywrap`: the binding to the
generated C core)::

    import wxavoid
    res = wxavoid.plan("examples/thesis_4_11.json")          # or a dict; engine="c" | "python"
    res["waypoints"], res["warnings"]
    run = wxavoid.simulate("examples/sim_4_11.json")          # closed loop; run.summary
    sets = wxavoid.forecast(scan1, scan2, T_s=300.0, dT_s=600.0)

Bad input raises `wxavoid.WxaError` (a ValueError naming the field)."""

from pywrap.api import (ENGINES, ScenarioLike, __version__, forecast, plan, plan_arrays, plan_many, provenance,
                        simulate, simulation_json, warnings_of)
from spec.core.errors import WxaError
from spec.core.params import SPECS, PlannerSpec

__all__ = ["plan", "plan_many", "plan_arrays", "forecast", "simulate", "simulation_json", "provenance", "warnings_of", "ENGINES", "SPECS",
           "PlannerSpec", "ScenarioLike", "WxaError", "__version__"]


def __dir__() -> list[str]:
    return sorted(__all__)
