"""The one interface every planner implements, and what planners share.

A planner maps a validated Problem (wxavoid.spec.core.problem) to the result dict of
wxavoid.spec.core.result.format_result: `plan(problem) -> result`. Costs are always
those of docs/design.md (Cost), computed by wxavoid.spec.core.astar's functions (through
wxavoid.spec.planners.pathcost for paths found by other means)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Protocol

from wxavoid.spec.core.problem import Problem


class Planner(Protocol):
    """`plan(problem) -> result dict` (wxavoid.spec.core.result.format_result's shape)."""

    def __call__(self, problem: Problem) -> dict[str, Any]: ...


def static_weather(p: Problem) -> Problem:
    """The problem as a planner without forecasts sees it: the first weather set only."""
    return replace(p, forecasts=p.forecasts[:1])
