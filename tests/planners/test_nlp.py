"""NLP planner (thesis §3.4, §4.3): the Gaussian weather model, standardized
first moves, and the unstandardized planner's weather and corridor behaviour."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from wxavoid.spec import WxaError
from wxavoid.spec.planners import nlp
from wxavoid.spec.core.cells import make_cell
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.planners.pathcost import grid_path_cost, polyline_cost
from wxavoid.spec.planners.registry import plan as plan_with
from wxavoid.spec.core.problem import prepare
from wxavoid.spec.core.scenario import parse_scenario
from tests.support.strategies import scenarios

SPEC = SPECS["default"]
DEEP = os.environ.get("HYPOTHESIS_PROFILE") == "deep"
D_CORR = 18520.0
FAST = nlp.NlpOptions(solver="slsqp")


def _problem(doc):
    try:
        return prepare(parse_scenario(doc, SPEC), SPEC)
    except WxaError:
        return None


def ellipse(cx, cy, a, b, k=16):
    ang = [2.0 * math.pi * i / k for i in range(k)]
    return {"x": [cx + a * math.cos(t) for t in ang], "y": [cy + b * math.sin(t) for t in ang]}


def corridor_use(points, length):
    """Mean distance from the track along the path (trapezoid in y), metres."""
    return sum(0.5 * (abs(a[0]) + abs(b[0])) * abs(b[1] - a[1]) for a, b in zip(points, points[1:])) / length


# ------------------------------------------------------------ the weather model

@st.composite
def cells(draw):
    """A convex cell (km): a rotated ellipse sampled at k vertices."""
    cx, cy = draw(st.floats(-5.0, 5.0)), draw(st.floats(0.0, 8.0))
    a, b = draw(st.floats(0.2, 3.0)), draw(st.floats(0.2, 3.0))
    rot = draw(st.floats(0.0, math.pi))
    k = draw(st.integers(3, 20))
    xs, ys = [], []
    for i in range(k):
        t = 2.0 * math.pi * i / k
        ex, ey = a * math.cos(t), b * math.sin(t)
        xs.append((cx + ex * math.cos(rot) - ey * math.sin(rot)) * 1000.0)
        ys.append((cy + ex * math.sin(rot) + ey * math.cos(rot)) * 1000.0)
    cell = make_cell(xs, ys)
    assume(not isinstance(cell, str))
    return cell


@given(st.lists(cells(), min_size=1, max_size=4), st.floats(-6.0, 6.0), st.floats(-1.0, 9.0), st.floats(0.0, 2.0))
def test_objective_gradient_matches_finite_differences(cs, px, py, zeta_c):
    m = nlp.Mountains.of(cs, 0.0, 1000.0)
    obj = nlp.Objective(8.0, zeta_c, m)
    x = np.array([px, py])
    assume(abs(px) > 1e-2 and math.hypot(px, py - 8.0) > 1e-2)   # away from the kinks
    v, g = obj(x)
    h = 1e-6
    num = np.array([(obj(x + e)[0] - obj(x - e)[0]) / (2 * h) for e in (np.array([h, 0.0]), np.array([0.0, h]))])
    assert np.allclose(g, num, rtol=1e-4, atol=1e-6 * max(1.0, abs(v)))


@given(cells())
def test_mountain_is_eq14_gaussian_of_the_vertices(cell):
    m = nlp.Mountains.of([cell], 0.0, 1000.0)
    verts = np.column_stack([cell.xs, cell.ys]) / 1000.0
    assert np.allclose(m.mu[0], verts.mean(axis=0))
    assert np.allclose(np.linalg.inv(m.icov[0]), np.cov(verts.T, ddof=1))
    assert math.isclose(m.value_grad(m.mu[0])[0], 1.0)     # the peak of DF is 1 (eq. 13 unnormalised)
    assert nlp.Mountains.of([cell], cell.area * 2.0, 1000.0).value_grad(m.mu[0])[0] == 0.0   # A_Wmin


def test_forecast_per_node_follows_alg16():
    for f in (1, 2, 3):
        for done in range(4):
            for i in range(0, 7):
                assert nlp.forecast_index(done, i, f) == min(max(done + i, 1), f)


# ------------------------------------------------------------ standardized mode

small_legs = scenarios(SPEC, max_cells=4, max_length_m=7.5 * D_CORR)


def _check_standardized(p, plan):
    assert plan.nodes[0] == (p.col0, p.row0) and plan.nodes[-1] == (p.n - 1, p.mid)
    for (c, r), (c2, r2) in zip(plan.nodes, plan.nodes[1:]):
        assert c2 == c + 1 and abs(r2 - r) <= 1
    assert plan.stats.snap_misses == 0
    for step in plan.steps:
        assert step.paths
        for path in step.paths:
            x0 = np.array(path.nodes[0])
            v = np.array(path.first_solved) - x0
            want_len = 1.0 if path.turn == 0.0 else math.sqrt(2.0)
            assert math.isclose(math.hypot(*v), want_len, rel_tol=1e-5)            # spacing d or sqrt(2) d
            ang = math.degrees(math.atan2(-v[0], v[1]))                           # 0 = along track, + = left
            assert min(abs(ang - t) for t in (0.0, 45.0, -45.0)) < 1e-3
            assert math.isclose(ang, math.degrees(path.turn), abs_tol=1e-3)
            for a, b in zip(path.nodes[1:], path.nodes[2:]):                      # eq. 18 on extended nodes
                assert 1.0 - 1e-5 <= math.dist(a, b) <= math.sqrt(2.0) + 1e-5 or b == (0.0, float(p.n - 1))


@settings(max_examples=400 if DEEP else 40)
@given(small_legs)
def test_standardized_first_moves_are_grid_moves_slsqp(doc):
    p = _problem(doc)
    assume(p is not None)
    _check_standardized(p, nlp.search(p, FAST))


@settings(max_examples=80 if DEEP else 8)
@given(small_legs)
def test_standardized_first_moves_are_grid_moves_trust_constr(doc):
    p = _problem(doc)
    assume(p is not None)
    _check_standardized(p, nlp.search(p))


def test_a_ninety_degree_first_turn_weighs_w():
    """Fig. 41: after a +45 deg move, the -45 deg first move (a 90 deg turn) is weighted W."""
    L = 8 * D_CORR
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L], "forecasts": [[]],
           "active": [-D_CORR, D_CORR], "previous": [0.0, 0.0], "params": {"radar_rule": False}}
    p = _problem(doc)
    step = nlp.plan_step(p, np.array([-1.0, 1.0]), np.array([-1.0, 1.0]), 0, nlp.mountains_of(p), FAST, nlp.NlpStats())
    by_turn = {round(math.degrees(x.turn)): x for x in step.paths}
    right = by_turn[-45]
    raw = sum(0.5 * (nlp.Objective(8.0, p.params.zeta_c, nlp.mountains_of(p)[0])(np.array(a))[0]
                     + nlp.Objective(8.0, p.params.zeta_c, nlp.mountains_of(p)[0])(np.array(b))[0]) * math.dist(a, b)
              for a, b in zip(right.nodes, right.nodes[1:]))
    assert math.isclose(right.value, p.params.w_obstacle * raw, rel_tol=1e-12)
    assert step.paths[step.best] is not right
    assert by_turn[0].value < right.value / 1e3 and by_turn[45].value < right.value / 1e3   # the others weigh 1


# ------------------------------------------------------------ unstandardized mode (§4.3)

def _leg(cell, zeta_c):
    L = 10 * D_CORR
    return _problem({"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L], "forecasts": [[cell]],
                     "params": {"zeta_c": zeta_c}})


def test_unstandardized_avoids_the_cell_and_uses_less_corridor_as_zeta_c_grows():
    """The §4.3 experiment on one layout, with the thesis's interior-point solver."""
    d = D_CORR
    cell = ellipse(0.5 * d, 5.0 * d, 1.0 * d, 1.5 * d)
    use = []
    for zc in (0.0, 0.5, 1.0, 1.5):
        p = _leg(cell, zc)
        plan = nlp.search(p, nlp.NlpOptions(standardized=False))
        assert not polyline_cost(p, plan.points)[1]
        for a, b in zip(plan.points, plan.points[1:-1]):
            assert D_CORR * (1 - 1e-5) <= math.dist(a, b) <= math.sqrt(2.0) * D_CORR * (1 + 1e-5)   # eq. 18
        use.append(corridor_use(plan.points, 10 * d))
    assert all(b < a for a, b in zip(use, use[1:])), use


@settings(max_examples=100 if DEEP else 10)
@given(st.floats(0.1, 0.5), st.sampled_from([-1.0, 1.0]), st.floats(3.0, 7.0), st.floats(0.4, 1.0), st.floats(0.4, 1.0))
def test_unstandardized_avoidance_and_corridor_trend_over_layouts(off, side, cy, a, b):
    """Cells of 0.8-2 d across, off the track by 0.1-0.5 d. (A cell centred
    exactly on the track leaves the 0 deg path on the mountain's ridge, where
    the lateral gradient vanishes; the soft obstacle is then crossed once
    zeta_c > 0, the known price of §3.4's Gaussian model, not asserted here.)"""
    d = D_CORR
    cell = ellipse(side * off * d, cy * d, a * d, b * d)
    use = []
    for zc in (0.0, 0.5, 1.0):
        p = _leg(cell, zc)
        plan = nlp.search(p, nlp.NlpOptions(standardized=False, solver="slsqp"))
        if zc == 0.0:
            assert not polyline_cost(p, plan.points)[1]
        use.append(corridor_use(plan.points, 10 * d))
    assert use[1] < use[0] and use[2] < use[1], use


# ------------------------------------------------------------ the registry entry

@settings(max_examples=100 if DEEP else 10)
@given(small_legs)
def test_registry_result_shape_and_one_planned_waypoint(doc):
    p = _problem(doc)
    assume(p is not None)
    res = plan_with(doc, "nlp", SPEC)
    from wxavoid.spec.core.result import plan as astar_plan

    ref = astar_plan(doc, SPEC)
    assert set(res) == set(ref) and res["grid"] == ref["grid"]
    assert res["planned"] == res["path"][1:2]                   # one waypoint per call (none at the target)
    nodes = [tuple(n) for n in res["path_nodes"]]
    assert math.isclose(res["cost"], grid_path_cost(p, nodes)[0], rel_tol=1e-12)
    assert res["cost"] >= ref["cost"] * (1 - 1e-12)            # NLP is not optimal, never better than A*


@pytest.mark.parametrize("cell,target", [
    ({"x": [0.0, 7.486633928293144e-09, 0.0], "y": [0.0, 0.0, 1250.0]}, [4207.354924039482, 2701.511529340699]),
    ({"x": [1096.978202362966, 1250.0, 1250.0], "y": [599.2819232552538, 0.0, 2.941932567102583e-08]}, [0.0, 5000.0]),
])
def test_needle_cells_regression(cell, target):
    """Found by hypothesis: a needle-thin cell made the Gaussian model singular (LinAlgError) or
    pushed the solver off the grid nodes; its spread is now floored at SIGMA_MIN."""
    doc = {"source": [0.0, 0.0], "target": target, "forecasts": [[cell]], "frame": "local_m",
           "params": {"zeta_c": 0.0, "zeta_t": 0.0, "w_obstacle": 1.0e6, "n_intent": 1, "obstacle_test": "segment"}}
    p = _problem(doc)
    _check_standardized(p, nlp.search(p, FAST))


# ---------------------------------------------------------------- a cell centred on the track (known bug)

def _on_track(n: int, r: float, zeta_c: float) -> dict:
    d = 18520.0
    k = 16
    cell = {"x": [r * d * math.cos(2 * math.pi * i / k) for i in range(k)],
            "y": [(n - 1) * d / 2 + r * d * math.sin(2 * math.pi * i / k) for i in range(k)]}
    return {"frame": "local_m", "source": [0, 0], "target": [0, (n - 1) * d], "forecasts": [[cell]],
            "params": {"zeta_c": zeta_c}}


@pytest.mark.parametrize("n, r, zeta_c", [(9, 1.6, 1.0), (11, 1.6, 1.0), (9, 1.2, 0.5), (11, 0.8, 1.5)])
@pytest.mark.parametrize("standardized", [True, False])
def test_a_cell_centred_on_the_track_is_avoided_when_zeta_c_is_positive(n: int, r: float, zeta_c: float,
                                                                        standardized: bool) -> None:
    from wxavoid.spec.core.params import DEFAULT_SPEC
    from wxavoid.spec.core.problem import problem_of
    from wxavoid.spec.planners.nlp import NlpOptions, plan_problem

    p = problem_of(_on_track(n, r, zeta_c), DEFAULT_SPEC)
    res = plan_problem(p, opts=NlpOptions(standardized=standardized, solver="slsqp"))
    assert not res["through_weather"]


def test_progress_is_called_after_every_step() -> None:
    from wxavoid.spec.core.params import DEFAULT_SPEC
    from wxavoid.spec.core.problem import problem_of
    from wxavoid.spec.planners.nlp import NlpOptions, plan_problem

    calls = []
    p = problem_of(_on_track(9, 1.2, 0.5), DEFAULT_SPEC)
    plan_problem(p, opts=NlpOptions(solver="slsqp"), progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1][0] == len(calls) and all(t == 8 for _, t in calls)
