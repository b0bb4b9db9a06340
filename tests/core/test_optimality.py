"""A* returns a minimum-cost forward path: brute force on small grids, and an
independent (shapely, atan2) cost model agrees with the reported cost."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given, strategies as st

import wxavoid.pywrap
from wxavoid.spec.core.astar import astar, move_cost, weather_on_move, START
from wxavoid.spec.core.params import SPECS
from tests.support import oracle
from tests.support.strategies import problem_or_none, scenarios

SPEC = SPECS["default"]


def _problem(doc):
    return problem_or_none(doc, SPEC)


def _reference_path_cost(p, nodes):
    total, heading = 0.0, START
    for (c, r), (c2, r2) in zip(nodes, nodes[1:]):
        dr = r2 - r
        total += move_cost(p, c, r, heading, dr, weather_on_move(p, c, r, dr))
        heading = dr + 1
    return total


@st.composite
def small_grid_scenarios(draw):
    doc = draw(scenarios(SPEC, max_cells=5, max_length_m=7.5 * 18520.0))
    p = _problem({**doc, "forecasts": [[]], "params": {}})
    assume(p is not None and p.n <= 9)
    return doc


@pytest.mark.req("WXA-REQ-012", "WXA-REQ-019", "WXA-REQ-020")
@given(small_grid_scenarios())
def test_astar_cost_is_the_brute_force_minimum(doc):
    p = _problem(doc)
    assume(p is not None)
    plan = astar(p)
    paths = list(oracle.all_forward_paths(p))
    assert paths, "the target cone always holds a forward path"
    best = min(_reference_path_cost(p, nodes) for nodes in paths)
    assert math.isclose(plan.cost, best, rel_tol=1e-12)
    # the C engine reports the same optimum
    assert math.isclose(wxavoid.pywrap.plan(doc, engine="c")["cost"], best, rel_tol=1e-12)


@pytest.mark.req("WXA-REQ-013", "WXA-REQ-014", "WXA-REQ-015", "WXA-REQ-017", "WXA-REQ-018", "WXA-REQ-019")
@given(st.data())
def test_reported_cost_matches_independent_cost_model(data):
    doc = data.draw(scenarios(SPEC, max_cells=8))
    p = _problem(doc)
    assume(p is not None)
    res = wxavoid.pywrap.plan(doc, engine="c")
    nodes = [tuple(n) for n in res["path_nodes"]]
    cost, hit = oracle.path_cost(p, nodes)
    assert math.isclose(res["cost"], cost, rel_tol=1e-9, abs_tol=_twist_bound(p, nodes))
    assert res["through_weather"] == hit


def _twist_bound(p, nodes) -> float:
    """How far the core's twist may be from the oracle's sin(θ/2) of atan2: the core takes sin(θ/2) as
    sqrt((1 - c)/2) with c = cos θ from a dot product, two roots and a division (docs/design.md, Cost).
    c carries at most ~4ε of rounding, so near θ = 0 the cancellation in 1 - c leaves sqrt(4ε/2) =
    sqrt(2ε) ≈ 2.1e-8 absolute in the twist (3e-8 used); each move's cost carries it times ζt · W · length."""
    per_move = 3e-8 * p.params.zeta_t * p.params.w_obstacle * math.sqrt(2.0) * p.d
    return per_move * (len(nodes) - 1)
