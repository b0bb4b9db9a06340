"""Planner properties: a path always exists, moves are standard, weather is
avoided when it can be, the radar half-plane rule holds, calls are repeatable."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.params import SPECS
from tests.support import oracle
from tests.support.strategies import problem_or_none, scenarios

SPEC = SPECS["default"]


def _problem(doc):
    return problem_or_none(doc, SPEC)


def _plan(doc, engine="c"):
    try:
        return wxavoid.pywrap.plan(doc, engine=engine)
    except WxaError:
        return None


@pytest.mark.req("WXA-REQ-011", "WXA-REQ-012", "WXA-REQ-020", "WXA-REQ-022")
@given(st.data())
def test_a_path_always_exists_and_uses_only_forward_moves(data):
    doc = data.draw(scenarios(SPEC))
    p, res = _problem(doc), _plan(doc)
    assume(p is not None)
    assert res is not None and res["status"] == "ok"
    nodes = res["path_nodes"]
    assert nodes[0] == [p.col0, p.row0] and nodes[-1] == [p.n - 1, p.mid]
    assert len(res["path"]) == len(nodes) == p.n - p.col0
    for (c, r), (c2, r2) in zip(nodes, nodes[1:]):
        assert c2 == c + 1 and abs(r2 - r) <= 1
    # in metres: every move is 0 or ±45 degrees off the leg, of length d or sqrt(2) d
    for (c, r), (c2, r2) in zip(nodes, nodes[1:]):
        ax, ay = p.node_xy(c, r)
        bx, by = p.node_xy(c2, r2)
        ang = math.degrees(math.atan2(bx - ax, by - ay))
        assert min(abs(ang - a) for a in (-45.0, 0.0, 45.0)) < 1e-9
        assert math.isclose(math.hypot(bx - ax, by - ay), p.d * (math.sqrt(2) if r2 != r else 1.0), rel_tol=1e-12)
    assert res["planned"] == res["path"][1:1 + p.params.n_intent]
    assert res["waypoints"][0] == res["path"][0] and res["waypoints"][-1] == res["path"][-1]


@pytest.mark.req("WXA-REQ-015", "WXA-REQ-020")
@given(st.data())
def test_a_path_exists_with_source_and_target_inside_cells(data):
    doc = data.draw(scenarios(SPEC, max_cells=2, active=False, previous=False))
    p = _problem({**doc, "forecasts": [[]]})
    assume(p is not None)
    big = 0.3 * p.leg.length
    cells = []
    for y in (0.0, p.leg.length):                  # a square cell around source and target
        ring = [p.leg.from_leg(x, yy) for x, yy in ((-big, y - big), (big, y - big), (big, y + big), (-big, y + big))]
        if p.aeqd is not None:
            ring = [p.aeqd.inverse(*q) for q in ring]
            lons = [q[0] for q in ring]
            assume(max(lons) - min(lons) < 180.0)   # a square across the antimeridian is no lon/lat cell
        key = ("lon", "lat") if p.aeqd is not None else ("x", "y")
        cells.append({key[0]: [q[0] for q in ring], key[1]: [q[1] for q in ring]})
    doc["forecasts"] = [cells]
    for engine in ("c", "python"):
        res = wxavoid.pywrap.plan(doc, engine=engine)
        assert res["status"] == "ok" and res["through_weather"] is True
        assert res["path_nodes"][-1] == [p.n - 1, p.mid]


@pytest.mark.req("WXA-REQ-015", "WXA-REQ-020")
@given(st.data())
def test_no_weather_edge_when_a_weather_free_forward_path_exists(data):
    doc = data.draw(scenarios(SPEC, max_cells=8))
    doc["params"]["w_obstacle"] = 1.0e6
    p, res = _problem(doc), _plan(doc)
    assume(p is not None)
    # W * d exceeds the cost of any path that avoids W (every factor is bounded)
    worst = (p.n - 1) * math.sqrt(2) * p.d * (1 + p.params.zeta_c * p.n * p.d / p.params.d_corr_m + p.params.zeta_t)
    assume(p.params.w_obstacle * p.d > worst)
    free = _free_path_exists(p)
    if free:
        assert res["through_weather"] is False
    else:
        assert res["through_weather"] is True


def _free_path_exists(p) -> bool:
    """Dynamic programme over columns with the independent (shapely) move test."""
    polys = oracle._polygons(p)
    reach = {(p.row0, None)}   # (row, incoming) – incoming only matters for cost, not W
    rows = {p.row0}
    for col in range(p.col0, p.n - 1):
        nxt = set()
        for r in rows:
            for dr in (-1, 0, 1):
                r2 = r + dr
                if not 0 <= r2 < p.n or abs(r2 - p.mid) > p.n - 2 - col:
                    continue
                _, hit = oracle.move_cost(p, polys, (col, r), (col + 1, r2), None)
                if not hit:
                    nxt.add(r2)
        rows = nxt
    del reach
    return p.mid in rows


@pytest.mark.req("WXA-REQ-012", "WXA-REQ-019")
@given(st.data())
def test_no_weather_gives_the_straight_leg(data):
    doc = data.draw(scenarios(SPEC, weather=False, active=False, previous=False))
    p, res = _problem(doc), _plan(doc)
    assume(p is not None)
    assert all(r == p.mid for _, r in res["path_nodes"])
    assert res["waypoints"] == [res["path"][0], res["path"][-1]]
    assert res["through_weather"] is False
    assert math.isclose(res["cost"], (p.n - 1) * p.d, rel_tol=1e-12)


@pytest.mark.req("WXA-REQ-017", "WXA-REQ-024")
@given(st.data())
def test_radar_rule_keeps_the_path_out_of_the_non_feasible_half_plane(data):
    doc = data.draw(scenarios(SPEC, weather=False, previous=True))
    doc["params"].pop("radar_rule", None)       # default: on, since previous is given
    doc["params"]["w_obstacle"] = 1.0e6
    p, res = _problem(doc), _plan(doc)
    assume(p is not None and p.radar)
    qx, qy = p.q

    def feasible(c, r):
        x, y = p.node_xy(c, r)
        return (x - qx) * p.vh[0] + (y - qy) * p.vh[1] >= 0.0

    rows = {p.row0}                                  # rows reachable through feasible nodes only
    for col in range(p.col0 + 1, p.n):
        rows = {r + dr for r in rows for dr in (-1, 0, 1)
                if 0 <= r + dr < p.n and abs(r + dr - p.mid) <= p.n - 1 - col and feasible(col, r + dr)}
    in_shadow = [not feasible(c, r) for c, r in res["path_nodes"][1:]]
    if p.mid in rows:
        assert not any(in_shadow) and res["through_weather"] is False
    else:
        assert any(in_shadow) and res["through_weather"] is True


@pytest.mark.req("WXA-REQ-013", "WXA-REQ-017")
def test_radar_rule_forbids_a_90_degree_turn_after_a_45_degree_one():
    """Incoming 45 deg to the right; a cell ahead-right pushes the path left.
    Without the rule the first move turns 90 deg left; with it, it goes straight."""
    d = 18520.0
    L = 10 * d
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L], "forecasts": [[
        {"x": [0.5 * d, 3 * d, 3 * d, 0.5 * d], "y": [2.6 * d, 2.6 * d, 5 * d, 5 * d]}]],
        "active": [d, d], "previous": [0.0, 0.0], "params": {"zeta_t": 0.5, "zeta_c": 0.1}}
    on = wxavoid.pywrap.plan(doc, engine="c")
    off = wxavoid.pywrap.plan({**doc, "params": {**doc["params"], "radar_rule": False}}, engine="c")
    assert off["path_nodes"][1][1] - off["path_nodes"][0][1] == -1          # 90 deg turn left
    assert on["path_nodes"][1][1] - on["path_nodes"][0][1] == 0             # straight on
    assert on == wxavoid.pywrap.plan(doc, engine="python")


@pytest.mark.req("WXA-REQ-025")
@given(st.lists(scenarios(SPEC, max_cells=6), min_size=2, max_size=4))
def test_results_are_identical_across_repeated_and_interleaved_calls(docs):
    first = [_plan(d) for d in docs]
    again = [_plan(d) for d in reversed(docs)][::-1]
    assert first == again
    assert [_plan(d, "python") for d in docs] == [_plan(d, "python") for d in docs]
