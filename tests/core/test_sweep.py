"""The column sweep (spec search = "sweep", WXA-REQ-038): the exact float optimum, checked by brute force;
its tie rule; beside A*; C == Python bit for bit for the shipped sweep specs (small_sweep, large).

"Optimal to the bit": a path's cost is its left-to-right float sum fl(...fl(fl(c1 + c2) + c3)... + ck) of the
move costs (astar.move_cost), the order both searches and both engines sum in. The sweep's cost equals the
minimum of that sum over every forward path (brute force), with ==, not a tolerance: IEEE addition is monotone,
so the column-by-column minimum is the minimum over paths. A* returns the sum of one forward path, so its cost
is never below the sweep's; with its Euclidean heuristic it may end a few ulps above (measured: 3 of 1500
random default-spec plans, 1 or 2 ulps)."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, event, given, strategies as st

import wxavoid.pywrap
from wxavoid.codegen.generate import render
from wxavoid.spec import WxaError
from wxavoid.spec.core.astar import START, astar, in_radar_shadow, move_cost, weather_on_move
from wxavoid.spec.core.params import SPECS, PlannerSpec, spec_from_dict
from wxavoid.spec.core.problem import problem_of
from wxavoid.spec.core.result import plan as reference_plan
from wxavoid.spec.core.sweep import sweep
from tests.support import oracle
from tests.support.strategies import problem_or_none, scenarios

SPEC = SPECS["default"]


def _path_cost(p, nodes):
    """The path's cost summed left to right from 0.0, and whether a move costs W (weather or radar shadow)."""
    total, heading, through = 0.0, START, False
    for (c, r), (c2, r2) in zip(nodes, nodes[1:]):
        dr = r2 - r
        hit = weather_on_move(p, c, r, dr)
        total += move_cost(p, c, r, heading, dr, hit)
        through = through or hit or in_radar_shadow(p, *p.node_xy(c2, r2))
        heading = dr + 1
    return total, through


@st.composite
def small_grid_scenarios(draw):
    """test_optimality's brute-force scenarios: grids of at most 9 nodes per side."""
    doc = draw(scenarios(SPEC, max_cells=5, max_length_m=7.5 * 18520.0))
    p = problem_or_none({**doc, "forecasts": [[]], "params": {}}, SPEC)
    assume(p is not None and p.n <= 9)
    return doc


@pytest.mark.req("WXA-REQ-012", "WXA-REQ-019", "WXA-REQ-020", "WXA-REQ-038")
@given(small_grid_scenarios())
def test_sweep_cost_is_the_brute_force_minimum_to_the_bit(doc):
    p = problem_or_none(doc, SPEC)
    assume(p is not None)
    plan = sweep(p)
    paths = list(oracle.all_forward_paths(p))
    assert paths, "the target cone always holds a forward path"
    costs = [_path_cost(p, nodes)[0] for nodes in paths]
    assert plan.cost == min(costs)                              # exactly: the float minimum over paths
    assert _path_cost(p, list(plan.nodes)) == (plan.cost, plan.through_weather)
    # `expanded` counts the states evaluated: every (node, incoming heading) after the start on a forward path
    states = {(c2, r2, r2 - r + 1) for nodes in paths for (c, r), (c2, r2) in zip(nodes, nodes[1:])}
    assert plan.expanded == len(states)
    # A*'s cost is one path's sum: never below the sweep's, and A* agrees within rounding
    a = astar(p)
    assert a.cost in costs and plan.cost <= a.cost
    assert math.isclose(a.cost, plan.cost, rel_tol=1e-12, abs_tol=0.0)


@pytest.mark.req("WXA-REQ-019", "WXA-REQ-020", "WXA-REQ-038")
@given(st.data())
def test_sweep_never_costs_more_than_astar(data):
    """The C cores on the same problem: default (A*) and large (the sweep; the same grid for any leg the
    default spec accepts). Cost: sweep <= A*, equal but for rounding; the sweep's path costs what it reports."""
    doc = data.draw(scenarios(SPEC))
    try:
        a = wxavoid.pywrap.plan(doc, engine="c", spec="default")
    except WxaError:
        assume(False)
    s = wxavoid.pywrap.plan(doc, engine="c", spec="large")
    assert (a["search"], s["search"]) == ("astar", "sweep")
    assert s["grid"] == a["grid"]
    assert s["cost"] <= a["cost"]
    assert math.isclose(a["cost"], s["cost"], rel_tol=1e-12, abs_tol=0.0)
    ulps = (a["cost"] - s["cost"]) / math.ulp(s["cost"]) if s["cost"] > 0.0 else 0.0
    event(f"A* above the sweep by {ulps:g} ulp")
    event("same path" if a["path_nodes"] == s["path_nodes"] else "another path")
    p = problem_of(doc, SPECS["large"])
    assert _path_cost(p, [tuple(n) for n in s["path_nodes"]]) == (s["cost"], s["through_weather"])


def _assert_c_equals_python(doc, spec):
    try:
        py = reference_plan(doc, SPECS[spec])
    except WxaError as exc:
        with pytest.raises(WxaError) as c_exc:
            wxavoid.pywrap.plan(doc, engine="c", spec=spec)
        assert c_exc.value.code == exc.code
        return
    c = wxavoid.pywrap.plan(doc, engine="c", spec=spec)
    assert c == wxavoid.pywrap.plan(doc, engine="python", spec=spec)     # bit for bit: every field
    c.pop("warnings")
    assert c == py and c["search"] == "sweep"


@pytest.mark.req("WXA-REQ-020", "WXA-REQ-022", "WXA-REQ-038")
@given(st.data())
def test_c_equals_python_small_sweep_spec(data):
    _assert_c_equals_python(data.draw(scenarios(SPECS["small_sweep"], max_cells=8)), "small_sweep")


@pytest.mark.req("WXA-REQ-020", "WXA-REQ-022", "WXA-REQ-038")
@given(st.data())
def test_c_equals_python_large_spec(data):
    _assert_c_equals_python(data.draw(scenarios(SPECS["large"], max_cells=6, max_length_m=30 * 18520.0)), "large")


def _symmetric_doc(n_cols: int = 9) -> dict:
    """A local-frame leg along +y with one square cell astride the track: the detours either side of it
    cost the same to the bit (the corridor term uses |x|, the grid is symmetric about the track)."""
    L = (n_cols - 1) * 18520.0
    a, y0, y1 = 0.6 * 18520.0, 0.35 * L, 0.65 * L
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L],
            "forecasts": [[{"x": [-a, a, a, -a], "y": [y0, y0, y1, y1]}]], "params": {}}


@pytest.mark.req("WXA-REQ-021", "WXA-REQ-038")
@pytest.mark.parametrize("engine", ["python", "c"])
def test_the_tie_rule_keeps_the_lowest_predecessor_heading(engine):
    """Two mirrored routes of equal cost, rejoining the track at one node: the state after it takes the
    predecessor of lowest heading, 0 = arrived by row change -1, from the high-row side (x > 0, right of
    track), so the sweep's route is the high-row detour."""
    doc = _symmetric_doc()
    res = wxavoid.pywrap.plan(doc, engine=engine, spec="small_sweep")
    p = problem_of(doc, SPECS["small_sweep"])
    nodes = [tuple(n) for n in res["path_nodes"]]
    mirror = [(c, 2 * p.mid - r) for c, r in nodes]
    assert mirror != nodes and not res["through_weather"]
    assert _path_cost(p, mirror)[0] == res["cost"]              # a true tie, to the bit
    assert min(r for _, r in nodes) == p.mid and max(r for _, r in nodes) > p.mid
    # A* breaks the same tie by its own rule (WXA-REQ-021), at the same cost
    assert wxavoid.pywrap.plan(doc, engine=engine, spec="small")["cost"] == res["cost"]


@pytest.mark.req("WXA-REQ-020")
def test_the_spec_names_its_search():
    assert SPECS["default"].search == SPECS["small"].search == "astar"
    assert SPECS["large"].search == SPECS["small_sweep"].search == "sweep"
    assert PlannerSpec().search == "astar"
    with pytest.raises(ValueError, match=r"^search: 'dijkstra' not one of \('astar', 'sweep'\)"):
        PlannerSpec(search="dijkstra")
    with pytest.raises(ValueError, match=r"^search: must be a string"):
        spec_from_dict({"name": "x", "search": 1})


@pytest.mark.req("WXA-REQ-020", "WXA-REQ-025", "WXA-REQ-038")
def test_the_generated_core_holds_only_its_search():
    for name, spec in SPECS.items():
        files = render(spec)
        src, cfg = files["wxa_planner.c"], files["wxa_config.h"]
        sweep_fn = "static wxa_status_t sweep(" in src
        astar_fn = "static wxa_status_t astar(" in src
        assert (sweep_fn, astar_fn) == ((True, False) if spec.search == "sweep" else (False, True)), name
        assert ("heap_sift_up" in src) == (spec.search == "astar")
        assert f"#define WXA_SEARCH WXA_SEARCH_{spec.search.upper()}" in cfg
        assert ("heap_f[" in files["wxa_planner.h"]) == (spec.search == "astar")


@pytest.mark.req("WXA-REQ-011", "WXA-REQ-038")
@pytest.mark.parametrize("engine", ["python", "c"])
def test_active_on_the_target_is_a_path_of_one_node(engine):
    """No column left to sweep: the route is the active node itself, cost 0, no state evaluated."""
    doc = {**_symmetric_doc(), "active": [0.0, 8 * 18520.0]}
    res = wxavoid.pywrap.plan(doc, engine=engine, spec="small_sweep")
    assert res["path_nodes"] == [[8, 4]] and res["cost"] == 0.0 and res["expanded"] == 0
    assert res["search"] == "sweep" and not res["through_weather"]
