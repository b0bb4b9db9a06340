"""RRT-A* (thesis §3.3): always a path, never cheaper than A*'s optimum, equal
to it without twist cost; the NodeList's duplicate test; the Alg. 14 erratum."""

from __future__ import annotations

import math
import os
from dataclasses import replace

from hypothesis import assume, given, settings, strategies as st

from wxavoid.spec import WxaError
from wxavoid.spec.core.astar import astar
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.planners.pathcost import grid_path_cost
from wxavoid.spec.planners.registry import plan as plan_with
from wxavoid.spec.core.problem import prepare
from wxavoid.spec.planners.rrt_astar import DUP_TOL, Node, NodeList, search
from wxavoid.spec.core.scenario import parse_scenario
from tests.support.strategies import scenarios

SPEC = SPECS["default"]
DEEP = os.environ.get("HYPOTHESIS_PROFILE") == "deep"
D_CORR = 18520.0


def _problem(doc):
    try:
        return prepare(parse_scenario(doc, SPEC), SPEC)
    except WxaError:
        return None


legs = scenarios(SPEC, max_cells=6, max_length_m=16 * D_CORR)


@given(legs)
def test_always_a_forward_path_never_cheaper_than_the_astar_optimum(doc):
    p = _problem(doc)
    assume(p is not None)
    plan, ref = search(p), astar(p)
    assert plan.nodes[0] == (p.col0, p.row0)
    assert plan.nodes[-1] == (p.n - 1, p.mid)
    for (c, r), (c2, r2) in zip(plan.nodes, plan.nodes[1:]):
        assert c2 == c + 1 and abs(r2 - r) <= 1 and 0 <= r2 < p.n
    assert plan.sampled <= p.n * p.n                       # no node sampled twice
    assert plan.cost == grid_path_cost(p, plan.nodes)[0]   # the reported cost is the path's
    assert plan.cost >= ref.cost * (1.0 - 1e-12)


@given(legs)
def test_without_twist_cost_it_reaches_the_astar_optimum(doc):
    p = _problem(doc)
    assume(p is not None)
    p = replace(p, params=replace(p.params, zeta_t=0.0))
    plan, ref = search(p), astar(p)
    assert math.isclose(plan.cost, ref.cost, rel_tol=1e-9)
    assert math.isclose(plan.g_target, plan.cost, rel_tol=1e-9)   # no stale g without twists
    assert plan.through_weather == ref.through_weather or math.isclose(plan.cost, ref.cost, rel_tol=1e-12)


@given(st.lists(st.tuples(st.integers(-20, 20), st.integers(0, 40)), min_size=1, max_size=60, unique=True),
       st.floats(-0.7, 0.7), st.floats(-0.7, 0.7))
def test_nodelist_finds_duplicates_within_tolerance_only(pts, ex, ey):
    nl = NodeList()
    for x, y in pts:
        nl.add(Node(float(x), float(y)))
    for i, (x, y) in enumerate(pts):
        assert nl.find(x + ex * DUP_TOL, y + ey * DUP_TOL) == i
        assert nl.find(x + 3.0 * DUP_TOL, y) == -1
    # the neighbourhood holds exactly the nodes within the radius
    for x, y in pts[:5]:
        near = set(nl.near(float(x), float(y), (1.05) * math.sqrt(2.0)))
        want = {i for i, (a, b) in enumerate(pts) if math.hypot(a - x, b - y) <= 1.05 * math.sqrt(2.0)}
        assert near == want


def test_literal_alg14_misses_the_optimum_that_relaxing_duplicates_finds():
    """Alg. 14 as printed skips a sampled duplicate; on this layout (found by a
    random search, kept as data) that loses the optimum even without twist
    cost: the printed algorithm flies through the cell, the fixed one around."""
    doc = {"frame": "local_m", "source": [0, 0], "target": [0, 55560.0],
           "forecasts": [[{"x": [16875.3, 11505.7, -1457.6, -14420.9, -19790.5, -14420.9, -1457.6, 11505.7],
                           "y": [37504.5, 41761.8, 43525.3, 41761.8, 37504.5, 33247.2, 31483.7, 33247.2]}]],
           "params": {"zeta_t": 0.0, "zeta_c": 0.5}}
    p = _problem(doc)
    ref = astar(p)
    fixed, literal = search(p), search(p, relax_duplicates=False)
    assert math.isclose(fixed.cost, ref.cost, rel_tol=1e-9) and not fixed.through_weather
    assert literal.cost > 2.0 * ref.cost and literal.through_weather


@settings(max_examples=600 if DEEP else 60)
@given(legs)
def test_registry_result_has_the_astar_shape(doc):
    try:
        res = plan_with(doc, "rrt-astar", SPEC)
    except WxaError:
        return
    from wxavoid.spec.core.result import plan as astar_plan

    ref = astar_plan(doc, SPEC)
    assert set(res) == set(ref)
    assert res["grid"] == ref["grid"]
    assert res["path"][0] == ref["path"][0] and res["path"][-1] == ref["path"][-1]
    assert res["planned"] == res["path"][1:1 + doc["params"]["n_intent"]]


def test_sampling_is_deterministic_with_no_seed() -> None:
    """§3.3.1: fixed sample offsets, FIFO ties: two runs agree node for node (no seed exists)."""
    import math

    from wxavoid.spec.core.params import DEFAULT_SPEC
    from wxavoid.spec.core.problem import problem_of
    from wxavoid.spec.planners import rrt_astar

    d = 18520.0
    cell = {"x": [1.5 * d * math.cos(2 * math.pi * i / 12) for i in range(12)],
            "y": [5 * d + 1.5 * d * math.sin(2 * math.pi * i / 12) for i in range(12)]}
    p = problem_of({"frame": "local_m", "source": [0, 0], "target": [0, 10 * d], "forecasts": [[cell]]}, DEFAULT_SPEC)
    a, b = rrt_astar.search(p), rrt_astar.search(p)
    assert rrt_astar.SEED is None and rrt_astar.SAMPLE_OFFSETS == (0.0, -1.0, 1.0)
    assert (a.nodes, a.cost, a.expanded, a.sampled) == (b.nodes, b.cost, b.expanded, b.sampled)
