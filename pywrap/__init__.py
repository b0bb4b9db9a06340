"""Python API over the generated C core and the Python reference (also importable as `wxavoid`).

    plan(scenario, engine="c" | "python", spec="default", algorithm="astar")  -> result dict
    plan_many(scenarios, engine="c", spec="default")                         -> result dicts (batch)
    plan_arrays(source, target, cells, n_cells, n_vertices, ...)             -> result arrays (batch, C)
    forecast(scan1, scan2, T_s, dT_s, n=3, ...)                              -> weather sets
    project(source, target, point, inverse=False)                            -> the leg's frame (m) / lon-lat
    simulate(sim_scenario, engine="c", algorithm="astar")                    -> SimResult
    simulation_json(sim_result, timings=False)                               -> the run's JSON

`scenario` is a dict (lists, tuples or numpy arrays) or a path to a JSON file.
Bad input raises WxaError (a ValueError) whose `.code` is the status name and
whose message names the field."""

from wxavoid.pywrap.api import (ENGINES, ScenarioLike, __version__, c_engine, forecast, plan, plan_arrays, plan_many, project,
                        provenance, simulate, simulation_json, warnings_of)
from wxavoid.spec.core.errors import WxaError

__all__ = ["plan", "plan_many", "plan_arrays", "forecast", "project", "simulate", "simulation_json", "provenance",
           "warnings_of", "c_engine", "ENGINES", "ScenarioLike", "WxaError", "__version__"]


def __dir__() -> list[str]:
    return sorted(__all__)
