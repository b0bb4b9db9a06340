"""wxavoid: on-board weather avoidance for remotely piloted aircraft.

A thin facade over the project's parts (`wxavoid.spec`: the executable specification
and the Python planners; `wxavoid.codegen`: the C generator; `wxavoid.pywrap`: the
binding to the generated C core; the repository's folders spec/, codegen/, pywrap/)::

    import wxavoid
    res = wxavoid.plan("examples/thesis_4_11.json")          # or a dict; engine="c" | "python"
    res["waypoints"], res["warnings"]
    run = wxavoid.simulate("examples/sim_4_11.json")          # closed loop; run.summary
    sets = wxavoid.forecast(scan1, scan2, T_s=300.0, dT_s=600.0)

Bad input raises `wxavoid.WxaError` (a ValueError naming the field)."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

# Where each exported name lives. The facade resolves them on first use (PEP 562), so importing a room
# (`wxavoid.spec.core`, `wxavoid.codegen`) does not load the binding, numpy or the C engines.
_API, _ERRORS, _PARAMS = "wxavoid.pywrap.api", "wxavoid.spec.core.errors", "wxavoid.spec.core.params"
_HOME = {"plan": _API, "plan_many": _API, "plan_arrays": _API, "forecast": _API, "simulate": _API,
         "simulation_json": _API, "provenance": _API, "warnings_of": _API, "ENGINES": _API, "SPECS": _PARAMS,
         "PlannerSpec": _PARAMS, "ScenarioLike": _API, "WxaError": _ERRORS, "__version__": _API}

__all__ = list(_HOME)

if TYPE_CHECKING:
    from wxavoid.pywrap.api import (ENGINES, ScenarioLike, __version__, forecast, plan, plan_arrays, plan_many,
                                    provenance, simulate, simulation_json, warnings_of)
    from wxavoid.spec.core.errors import WxaError
    from wxavoid.spec.core.params import SPECS, PlannerSpec


def __getattr__(name: str) -> Any:
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module 'wxavoid' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
