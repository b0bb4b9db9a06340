"""The Python API: plan, forecast and simulate on the C core or the Python reference.

A layer above the core: it reads scenarios from a path or a dict, parses and
prepares each once, adds the `warnings` of a result (wxavoid.pywrap.plan_warnings: the
same for both engines; never part of the C or of wxavoid.spec.core) and the
`provenance` block of every JSON output."""

from __future__ import annotations

import os
import threading
from importlib import metadata
from pathlib import Path
from typing import Any, Callable, Mapping, Union

import numpy as np

from wxavoid.spec.core.constants import GATE_MPS
from wxavoid.spec.core.json_text import loads
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.problem import Problem, prepare
from wxavoid.spec.core.result import plan_problem
from wxavoid.spec.core.scenario import Scenario, parse_scenario
from wxavoid.spec.planners import registry
from wxavoid.spec.sim.loop import SimResult
from wxavoid.spec.sim.loop import simulate as simulate_loop
from wxavoid.spec.sim.scenario import SimScenario, parse_sim_scenario
from wxavoid.pywrap import plan_warnings
from wxavoid.pywrap.plan_warnings import warning, warnings_of

ENGINES: tuple[str, ...] = ("c", "python")
PACKAGE = "wxavoid"
ScenarioLike = Union[Mapping[str, Any], str, "os.PathLike[str]"]
_local = threading.local()


def _version() -> str:
    try:
        return metadata.version(PACKAGE)
    except metadata.PackageNotFoundError:            # a bare source tree, never installed
        return "0+unknown"


__version__: str = _version()


def c_engine(spec: str = "default", variant: str | None = None) -> Any:
    """This thread's CEngine for a spec (created on first use). The default build
    can be swapped for an instrumented one with WXA_C_VARIANT (e.g. cov, mcdc)."""
    from wxavoid.pywrap.engine_c import CEngine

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


def provenance(spec: str = "default", engine: str = "c", algorithm: str = "astar") -> dict[str, str]:
    """What produced an output: package, version, spec name and digest, engine, algorithm (git-free)."""
    return {"package": PACKAGE, "version": __version__, "spec": spec, "spec_digest": SPECS[spec].digest(),
            "engine": engine if algorithm == "astar" else "python", "algorithm": algorithm}


def load_document(scenario: Any, what: str = "scenario") -> tuple[dict[str, Any], Path | None]:
    """A scenario given as a dict or as a path to a JSON file -> (dict, the file's folder or None)."""
    if isinstance(scenario, Mapping):
        return dict(scenario), None
    if not isinstance(scenario, (str, os.PathLike)):
        raise WxaError("bad_scenario", what, f"must be a dict (the {what} JSON) or a path to a JSON file, "
                                             f"got {type(scenario).__name__}")
    path = Path(scenario)
    try:
        text = path.read_text()
    except OSError as exc:
        raise WxaError("no_file", str(path), exc.strerror or "cannot be read") from None
    doc = loads(text, str(path))
    if not isinstance(doc, dict):
        raise WxaError("bad_scenario", str(path), f"must hold a JSON object, got {type(doc).__name__}")
    return doc, path.parent


def _check_choice(fld: str, value: str, choices: Any) -> None:
    """A bad engine, spec or algorithm: a WxaError with its code (bad_argument) naming the argument."""
    if value not in choices:
        raise WxaError("bad_argument", fld, f"{value!r} not one of {tuple(sorted(choices))}")


def _check_policy(policy: str | None, algorithm: str) -> None:
    """A DQL policy file is for algorithm dql, and must exist."""
    if policy is None:
        return
    if algorithm != "dql":
        raise WxaError("bad_argument", "policy", f"applies to algorithm 'dql' only, not {algorithm!r}")
    if not Path(policy).is_file():
        raise WxaError("no_file", "policy", f"{policy} not found (make one with `wxavoid train-dql --out FILE`)")


def plan(scenario: ScenarioLike, engine: str = "c", spec: str = "default", algorithm: str = "astar",
         *, with_provenance: bool = False, warnings: bool = True, policy: str | None = None,
         progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    """Plan one scenario.

    `scenario`: the scenario JSON as a dict (points and coordinates may be lists,
    tuples or numpy arrays; a cell an object or a (k, 2) array) or a path to a
    JSON file. `engine` ("c" or "python") runs A*; the other algorithms of
    wxavoid.spec.planners.registry are Python only. Returns the result dict with a
    `warnings` list (dicts with `code`, `field`, `message`; warnings=False leaves
    it out and saves the Python-side check, about 1 ms, when timing the C engine);
    with_provenance adds the `provenance` block; `policy` a DQL policy file for
    algorithm "dql"; `progress(done, max)` is called after each step of a planner that takes seconds
    (NLP). Bad input raises WxaError (a ValueError naming the field)."""
    _check_choice("engine", engine, ENGINES)
    _check_choice("spec", spec, SPECS)
    registry.planner(algorithm)                          # ValueError naming the algorithm
    _check_policy(policy, algorithm)
    doc, _ = load_document(scenario)
    ps = SPECS[spec]
    if algorithm == "astar" and engine == "c":
        eng = _default_engine(spec)
        res = eng.try_plan_doc(doc)                         # dict -> C structs in one pass
        if res is not None:
            if warnings:
                quick = plan_warnings.fast(doc, eng, spec)
                res["warnings"] = quick if quick is not None else warnings_of(parse_scenario(doc, ps), spec)
            if with_provenance:
                res["provenance"] = provenance(spec, engine, algorithm)
            return res
    scn = parse_scenario(doc, ps)                           # once per plan; prepared at most once below
    problem: Problem | None = None
    if algorithm == "astar" and engine == "c":
        res = eng.plan(scn)                                 # the reference way: parse, fill, located errors
    else:
        problem = prepare(scn, ps)
        res = plan_problem(problem, ps.search) if algorithm == "astar" else registry.plan_prepared(problem, algorithm, policy, progress)
    if warnings:
        res["warnings"] = plan_warnings.of_problem(scn, problem if problem is not None else prepare(scn, ps), spec)
    if with_provenance:
        res["provenance"] = provenance(spec, engine, algorithm)
    return res


def plan_many(scenarios: Any, engine: str = "c", spec: str = "default") -> list[dict[str, Any]]:
    """A* over a sequence of scenario dicts, results without `warnings`; on engine "c" one engine
    and its buffers serve them all (the throughput path)."""
    if engine != "c":
        return [plan(s, engine, spec, warnings=False) for s in scenarios]
    if spec not in SPECS:
        raise ValueError(f"spec: {spec!r} not one of {sorted(SPECS)}")
    return _default_engine(spec).plan_many(scenarios)


def plan_arrays(source: Any, target: Any, cells: Any, n_cells: Any, n_vertices: Any, *, frame: str = "geo",
                params: Mapping[str, Any] | None = None, speed_kt: Any = None, n_forecasts: Any = None,
                spec: str = "default") -> dict[str, np.ndarray]:
    """A* on the C core over B legs given as arrays, results as arrays (the batch throughput path).

    In: `source`, `target` (B, 2); `cells` (B, F, C, V, 2) the vertices [x, y] ([lon, lat] for
    frame "geo") of cell c of weather set k of leg b, of which the first n_forecasts[b] sets (all F
    when None), their first n_cells[b, k] cells and these cells' first n_vertices[b, k, c] vertices
    count (`n_forecasts` (B,), `n_cells` (B, F), `n_vertices` (B, F, C) integers; the rest is padding);
    `params` and `speed_kt` as in a scenario, shared by all legs; no active or previous point.
    Out: a dict of arrays over the legs: `status` (the C status code, 0 = ok, name =
    wxavoid.spec.core.errors.STATUS_NAMES[code]; a failed leg raises nothing and its other fields are 0),
    `cost`, `through_weather`, `expanded`, `n`, `spacing_m`, `dt_s`, `n_path`, `n_planned`,
    `n_waypoints`, `path` (B, S, 2) and `path_nodes` (B, S, 2) with S the spec's largest
    grid side (rows from n_path on are 0) and `waypoint_index` (B, S). Leg b's plan is the one
    wxavoid.pywrap.plan gives for the scenario of its arrays (plan's path[i] = path[b, i], waypoints =
    path[b, waypoint_index[b, :n_waypoints[b]]], planned = path[b, 1:1 + n_planned[b]]).
    Bad shapes or counts raise WxaError("bad_argument"); bad params as in plan."""
    _check_choice("spec", spec, SPECS)
    return _default_engine(spec).plan_arrays(source, target, cells, n_cells, n_vertices, frame,
                                             None if params is None else dict(params), speed_kt, n_forecasts)


def forecast(scan1: Any, scan2: Any, T_s: float, dT_s: float, n: int = 3, lead_s: float = 0.0,
             gate_mps: float = GATE_MPS, engine: str = "c", spec: str = "default") -> list[list[Any]]:
    """Thesis Alg. 7: `n` forecast weather sets from two scans `T_s` apart (lists of (k, 2)
    arrays, metres), each `dT_s` further ahead, on the chosen engine (wxavoid.spec.core.forecast rules).
    A bad input raises the same WxaError (code, field, message) on both engines, within the
    capacity of `spec` (its max_forecasts, max_cells, max_vertices)."""
    _check_choice("engine", engine, ENGINES)
    _check_choice("spec", spec, SPECS)
    if engine == "python":
        from wxavoid.spec.core.forecast import forecast as py_forecast

        return py_forecast(scan1, scan2, T_s, dT_s, n=n, lead_s=lead_s, gate_mps=gate_mps, spec=SPECS[spec])
    return c_engine(spec).forecast(scan1, scan2, T_s, dT_s, n, lead_s, gate_mps)


def project(source: Any, target: Any, p: Any, inverse: bool = False, engine: str = "c",
            spec: str = "default") -> tuple[float, float]:
    """The leg's projection (lon/lat -> metres, or back with inverse=True) with the chosen engine."""
    if engine == "python":
        from wxavoid.spec.core.frame import project as py_project

        return py_project(source, target, p, SPECS[spec].earth_radius_m, inverse=inverse)
    if engine != "c":
        raise ValueError(f"engine: {engine!r} not one of {ENGINES}")
    return c_engine(spec).project(source, target, p, inverse)


def load_sim(scenario: SimScenario | ScenarioLike) -> tuple[SimScenario, list[dict[str, str]]]:
    """A simulate scenario (SimScenario, dict or path) and its warnings."""
    if isinstance(scenario, SimScenario):
        return scenario, []
    doc, base = load_document(scenario, "simulate scenario")
    warns = []
    if "forecasts" in doc and not ({"weather", "weather_xml", "sim"} & set(doc)):
        warns.append(warning("plan_scenario", "forecasts", (
            "a plan scenario (no weather, weather_xml or sim): flown with its first weather set as static "
            "true weather")))
    return parse_sim_scenario(doc, base), warns


def simulate(scenario: SimScenario | ScenarioLike, engine: str = "c", algorithm: str = "astar",
             progress: Callable[[float], None] | None = None, policy: str | None = None) -> SimResult:
    """Fly a simulate scenario (a SimScenario, its JSON as a dict, or a path) in closed loop:
    A* (and the forecast) on `engine`, or another planner of wxavoid.spec.planners (Python
    references) by `algorithm`; `progress(fraction)` is called as the flight goes.
    `policy`: a DQL policy file for algorithm "dql". The result's `summary` holds the
    metrics and `warnings`; simulation_json() the JSON output."""
    registry.planner(algorithm)                          # ValueError naming the algorithm
    _check_choice("engine", engine, ENGINES)
    _check_policy(policy, algorithm)
    scn, warns = load_sim(scenario)
    name = scn.config.spec

    def planner(plan_scn: Scenario) -> dict[str, Any]:
        if algorithm == "astar" and engine == "c":
            return c_engine(name).plan(plan_scn)
        problem = prepare(plan_scn, SPECS[name])
        if algorithm == "astar":
            return plan_problem(problem, SPECS[name].search)
        return registry.plan_prepared(problem, algorithm, policy)

    def forecaster(*args: Any, **kw: Any) -> list[list[Any]]:
        return forecast(*args, **{**kw, "engine": engine, "spec": name})

    res = simulate_loop(scn, planner, forecaster, progress, engine=engine, algorithm=algorithm)
    res.summary["warnings"] = warns
    return res


def simulation_json(res: SimResult, timings: bool = False) -> dict[str, Any]:
    """The JSON output of a run: its summary, the flown trajectory (t_s, position in the
    scenario's frame, heading in degrees clockwise from north/+y) and provenance; the wall-clock
    `plan_time_s` only with timings (else the output is the same byte for byte on every run)."""
    out = {k: v for k, v in res.summary.items() if timings or k != "plan_time_s"}
    to_out = res.scenario.to_output
    out["trajectory"] = {
        "t_s": [float(t) for t in res.times],
        "at": [list(to_out((float(x), float(y)))) for x, y in res.track],
        "heading_deg": [float((90.0 - np.degrees(h)) % 360.0) for h in res.headings],
    }
    out["provenance"] = provenance(res.scenario.config.spec, res.engine, res.algorithm)
    return out


__all__ = ["plan", "plan_many", "plan_arrays", "forecast", "simulate", "simulation_json", "provenance", "warnings_of",
           "load_document",
           "c_engine", "ENGINES", "ScenarioLike", "__version__"]
