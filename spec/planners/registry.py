"""The planner registry: one interface, four algorithms (thesis Table 3).

Each entry maps a validated Problem to the result dict of
wxavoid.spec.core.result.format_result. What each algorithm supports follows Table 3:
- forecasts ("address moving weather"): A*, RRT-A* and NLP use forecast
  min(k, F) for the node k steps ahead; DQL was not trained for moving weather
  and sees only the first weather set (its result is still judged, cost and
  `through_weather`, against every forecast as A* judges it);
- intent reporting: A*, RRT-A* and DQL report the first n_intent waypoints
  (`planned`); NLP plans one waypoint per call, so `planned` holds that one.
Heavy dependencies (scipy, the DQL policy) load on first use."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from wxavoid.spec.core.params import DEFAULT_SPEC, PlannerSpec
from wxavoid.spec.core.problem import Problem, problem_of
from wxavoid.spec.planners.base import Planner


@dataclass(frozen=True)
class PlannerInfo:
    """One row of Table 3 and the function behind it."""

    name: str
    plan: Planner
    optimal: bool
    standardization: str        # "inherent" or "optional"
    moving_weather: bool        # uses the forecasts
    intent_reporting: bool      # reports n_intent waypoints
    complexity: str


def _astar(p: Problem) -> dict[str, Any]:
    from wxavoid.spec.core.result import plan_problem

    return plan_problem(p, "astar")          # the registry's entry is the thesis's A* (a spec's search: its core)


def _rrt_astar(p: Problem) -> dict[str, Any]:
    from wxavoid.spec.planners.rrt_astar import plan_problem

    return plan_problem(p)


def _nlp(p: Problem, progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    from wxavoid.spec.planners.nlp import plan_problem

    res = plan_problem(p, progress=progress)
    res["planned"] = res["path"][1:2]               # one waypoint per call (Table 3)
    return res


def _dql(p: Problem, policy: str | None = None) -> dict[str, Any]:
    from wxavoid.spec.planners.dql import load_policy, plan_problem

    return plan_problem(p, policy=None if policy is None else load_policy(policy))


PLANNERS: dict[str, PlannerInfo] = {
    "astar": PlannerInfo("astar", _astar, True, "inherent", True, True, "less"),
    "rrt-astar": PlannerInfo("rrt-astar", _rrt_astar, True, "inherent", True, True, "moderate"),
    "nlp": PlannerInfo("nlp", _nlp, False, "optional", True, False, "high"),
    "dql": PlannerInfo("dql", _dql, False, "inherent", False, True, "very high"),
}
ALGORITHMS: tuple[str, ...] = tuple(PLANNERS)


def planner(name: str) -> PlannerInfo:
    if name not in PLANNERS:
        raise ValueError(f"algorithm: {name!r} not one of {ALGORITHMS}")
    return PLANNERS[name]


def plan(doc: Any, algorithm: str = "astar", spec: PlannerSpec = DEFAULT_SPEC,
         policy: str | None = None, progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    """Plan one scenario dict; bad input raises WxaError, as wxavoid.spec.core.result.plan.
    `policy`: a DQL policy file (.npz) instead of the shipped one (algorithm dql only).
    `progress(done, max)`: called after each planning step of the planner that takes seconds (NLP);
    the others finish in milliseconds and do not call it."""
    _checked(algorithm, policy)                         # named before the document is parsed
    return plan_prepared(problem_of(doc, spec), algorithm, policy, progress)


def _checked(algorithm: str, policy: str | None) -> PlannerInfo:
    """The planner of `algorithm`; ValueError naming the algorithm, or a policy given to another one."""
    info = planner(algorithm)
    if policy is not None and algorithm != "dql":
        raise ValueError(f"policy: applies to algorithm 'dql' only, not {algorithm!r}")
    return info


def plan_prepared(problem: Problem, algorithm: str = "astar", policy: str | None = None,
                  progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    """plan() for a problem already prepared (wxavoid.spec.core.problem.prepare)."""
    info = _checked(algorithm, policy)
    if policy is not None:
        return _dql(problem, policy)
    if algorithm == "nlp" and progress is not None:
        return _nlp(problem, progress)
    return info.plan(problem)
