"""The one interface every planner implements, and what planners share.

A planner maps a validated Problem (spec.core.problem) to the result dict of
spec.core.result.format_result: `plan(problem) -> result`. Costs are always
those of docs/design.md (Cost), computed by spec.core.astar's functions (through
spec.planners.pathcost for paths found by other means)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Protocol

from spec.core.problem import Problem


class Planner(Protocol):
    """`plan(problem) -> result dict` (spec.core.result.format_result's shape)."""

    def __call__(self, problem: Problem) -> dict[str, Any]: ...


def static_weather(p: Problem) -> Problem:
    """The problem as a planner without forecasts sees it: the first weather set only."""
    return replace(p, forecasts=p.forecasts[:1])
