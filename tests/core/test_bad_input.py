"""Bad input gives a named error from Python and the same status from C; never a crash."""

from __future__ import annotations

import copy
import json
import math
import subprocess
import sys

import pytest
from hypothesis import given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.params import SPECS
from tests.support.strategies import scenarios

SPEC = SPECS["default"]
D = 18520.0
BASE = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 10 * D],
        "forecasts": [[{"x": [-D, D, D, -D], "y": [3 * D, 3 * D, 5 * D, 5 * D]}]]}


def _codes(doc, spec="default"):
    """Both engines' codes; they must also name the same field with the same message (WXA-REQ-032)."""
    out, located = [], []
    for engine in ("c", "python"):
        with pytest.raises(WxaError) as info:
            wxavoid.pywrap.plan(doc, engine=engine, spec=spec)
        out.append(info.value.code)
        located.append((info.value.field, str(info.value)))
    assert located[0] == located[1]
    return out


def _with(**kw):
    doc = copy.deepcopy(BASE)
    doc.update(kw)
    return doc


def _cell(xs, ys):
    return {"x": list(xs), "y": list(ys)}


CASES = {
    "nan source": (_with(source=[math.nan, 0.0]), "nonfinite"),
    "inf target": (_with(target=[0.0, math.inf]), "nonfinite"),
    "nan vertex": (_with(forecasts=[[_cell([0, D, math.nan], [0, 0, D])]]), "nonfinite"),
    "nan param": (_with(params={"zeta_c": math.nan}), "nonfinite"),
    "source = target": (_with(target=[0.0, 0.0]), "degenerate_leg"),
    "too many cells": (_with(forecasts=[[_cell([0, 1, 0], [0, 0, 1])] * (SPEC.max_cells + 1)]), "too_many_cells"),
    "too many vertices": (_with(forecasts=[[_cell([math.cos(a / 7) for a in range(SPEC.max_vertices + 1)],
                                                  [math.sin(a / 7) for a in range(SPEC.max_vertices + 1)])]]), "too_many_vertices"),
    "non-convex cell": (_with(forecasts=[[_cell([0, 2 * D, D, 2 * D, 0], [0, 0, D, 2 * D, 2 * D])]]), "cell_nonconvex"),
    "pentagram": (_with(forecasts=[[_cell([math.cos(4 * math.pi * k / 5) * D for k in range(5)],
                                          [math.sin(4 * math.pi * k / 5) * D + 4 * D for k in range(5)])]]), "cell_nonconvex"),
    "two vertices": (_with(forecasts=[[_cell([0, D], [0, D])]]), "cell_degenerate"),
    "repeated vertex": (_with(forecasts=[[_cell([0, D, D, 0], [0, 0, 0, D])]]), "cell_degenerate"),
    "collinear cell": (_with(forecasts=[[_cell([0, D, 2 * D], [0, D, 2 * D])]]), "cell_degenerate"),
    "spike": (_with(forecasts=[[_cell([0, 2 * D, D, D], [0, 0, 0, D])]]), "cell_degenerate"),
    "leg too long": (_with(target=[0.0, 70 * D]), "leg_too_long"),
    "active off grid": (_with(active=[0.3 * D, 2 * D]), "active_off_grid"),
    "active outside grid": (_with(active=[0.0, 40 * D]), "active_off_grid"),
    "active unreachable": (_with(active=[-5 * D, 8 * D]), "active_unreachable"),
    "previous = active": (_with(active=[0.0, 2 * D], previous=[0.0, 2 * D]), "previous_invalid"),
    "radar rule without previous": (_with(params={"radar_rule": True}), "previous_invalid"),
    "zeta_c out of range": (_with(params={"zeta_c": -1.0}), "param_range"),
    "epsilon zero": (_with(params={"epsilon": 0.0}), "param_range"),
    "w below 2": (_with(params={"w_obstacle": 1.0}), "param_range"),
    "n_intent zero": (_with(params={"n_intent": 0}), "param_range"),
    "n_intent huge": (_with(params={"n_intent": 10 ** 12}), "param_range"),
    "obstacle test unknown": (_with(params={"obstacle_test": "polygon"}), "param_range"),
    "no weather set": (_with(forecasts=[]), "forecast_count"),
    "four weather sets": (_with(forecasts=[[], [], [], []]), "forecast_count"),
    "speed zero": (_with(speed_kt=0.0), "param_range"),
    "lat out of range": ({"source": [9.0, 91.0], "target": [10.0, 50.0], "forecasts": [[]]}, "coordinate_range"),
    "local coordinate huge": (_with(source=[0.0, 1e9]), "coordinate_range"),
}


@pytest.mark.req("WXA-REQ-002", "WXA-REQ-003", "WXA-REQ-004", "WXA-REQ-006", "WXA-REQ-007", "WXA-REQ-009",
                 "WXA-REQ-010", "WXA-REQ-011", "WXA-REQ-024")
@pytest.mark.parametrize("name", sorted(CASES))
def test_named_error_from_both_engines(name):
    doc, code = CASES[name]
    assert _codes(doc) == [code, code]


SHAPE_CASES = ("two vertices", "repeated vertex", "collinear cell", "spike", "non-convex cell", "pentagram")


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-026", "WXA-REQ-032")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("name", SHAPE_CASES)
def test_bad_cell_shape_is_located_in_a_later_set_and_cell_on_every_spec(spec, name):
    """A bad cell as cell 1 of weather set 1 (after good cells, before set 2): both engines give its status
    and name forecasts[1][1] (the same message); a later cell, bad in another way, does not win."""
    doc, code = CASES[name]
    good = BASE["forecasts"][0][0]
    bad = doc["forecasts"][0][0]
    other = "two vertices" if name != "two vertices" else "non-convex cell"
    later = CASES[other][0]["forecasts"][0][0]
    scn = _with(forecasts=[[good, good], [good, bad, later], [later]])
    assert _codes(scn, spec) == [code, code]
    with pytest.raises(WxaError) as info:
        wxavoid.pywrap.plan(scn, engine="c", spec=spec)
    assert info.value.field == "forecasts[1][1]"
    assert wxavoid.pywrap.plan(_with(forecasts=[[good, good], [good, good]]), engine="c", spec=spec)["status"] == "ok"


@pytest.mark.req("WXA-REQ-005")
def test_closing_vertex_is_dropped_and_orientation_is_free():
    ring = _cell([-D, D, D, -D], [3 * D, 3 * D, 5 * D, 5 * D])
    closed = _cell(ring["x"] + ring["x"][:1], ring["y"] + ring["y"][:1])
    cw = _cell(ring["x"][::-1], ring["y"][::-1])
    results = [wxavoid.pywrap.plan(_with(forecasts=[[c]]), engine=e) for c in (ring, closed, cw) for e in ("c", "python")]
    assert all(r == results[0] for r in results)
    assert results[0]["path_nodes"] != wxavoid.pywrap.plan(_with(forecasts=[[]]))["path_nodes"]


CORRUPTIONS = ("nan", "inf", "huge", "drop_vertex", "dup_vertex", "reflex", "swap_params", "zero_leg")


@st.composite
def corrupted(draw):
    doc = copy.deepcopy(draw(scenarios(SPEC, max_cells=6)))
    how = draw(st.sampled_from(CORRUPTIONS))
    cells = [c for ws in doc["forecasts"] for c in ws]
    keys = ("lon", "lat") if doc.get("frame") != "local_m" else ("x", "y")
    if how in ("nan", "inf", "huge"):
        bad = {"nan": math.nan, "inf": -math.inf, "huge": 1e300}[how]
        spots = ["source", "target"] + (["cell"] if cells else [])
        spot = draw(st.sampled_from(spots))
        if spot == "cell":
            c = draw(st.sampled_from(cells))
            c[keys[draw(st.integers(0, 1))]][draw(st.integers(0, len(c[keys[0]]) - 1))] = bad
        else:
            doc[spot][draw(st.integers(0, 1))] = bad
    elif how in ("drop_vertex", "dup_vertex", "reflex") and cells:
        c = draw(st.sampled_from(cells))
        i = draw(st.integers(0, len(c[keys[0]]) - 1))
        for k in keys:
            if how == "drop_vertex":
                c[k] = c[k][:2]
            elif how == "dup_vertex":
                c[k].insert(i, c[k][i])
            else:   # pull a vertex to the centroid: non-convex (or degenerate)
                m = sum(c[k]) / len(c[k])
                c[k][i] = m
    elif how == "swap_params":
        doc["params"]["zeta_t"] = -draw(st.floats(1e-9, 10.0))
    elif how == "zero_leg":
        doc["target"] = list(doc["source"])
    return doc


@pytest.mark.req("WXA-REQ-002", "WXA-REQ-006", "WXA-REQ-026", "WXA-REQ-032")
@given(corrupted())
def test_both_engines_name_the_same_first_error_for_random_corruptions(doc):
    outcomes = []
    for engine in ("c", "python"):
        try:
            outcomes.append(wxavoid.pywrap.plan(doc, engine=engine))
        except WxaError as exc:
            outcomes.append((exc.code, exc.field, str(exc)))
    assert outcomes[0] == outcomes[1]


@pytest.mark.parametrize("text,code", [
    ("{not json", "bad_json"),
    ('{"source": [0, 0]}', "bad_scenario"),
    ('{"source": [0, 0], "target": [1, 1], "forecasts": [], "params": {"zeta": 1}}', "bad_scenario"),
    ('{"source": [0, 0], "target": [1, 1], "forecasts": [], "colour": 1}', "bad_scenario"),
    ('{"source": "here", "target": [1, 1], "forecasts": []}', "bad_scenario"),
    ('{"source": [0, 0], "target": [1, 1], "forecasts": [[{"lon": [1, 2], "lat": [1]}]]}', "bad_scenario"),
    ('{"source": [0, 0], "target": [0, 0], "forecasts": [[]]}', "degenerate_leg"),
])
def test_cli_bad_input_exits_nonzero_with_one_line(tmp_path, text, code):
    f = tmp_path / "s.json"
    f.write_text(text)
    for engine in ("c", "python"):
        r = subprocess.run([sys.executable, "-m", "wxavoid.pywrap", "plan", str(f), "--engine", engine],
                           capture_output=True, text=True, timeout=60)
        assert r.returncode != 0
        assert len(r.stderr.strip().splitlines()) == 1 and code in r.stderr
        assert json.loads(r.stdout)["status"] == code


def test_cli_plans_the_example():
    r = subprocess.run([sys.executable, "-m", "wxavoid.pywrap", "plan", "examples/thesis_4_11.json"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0
    res = json.loads(r.stdout)
    assert res["status"] == "ok" and res["through_weather"] is False and len(res["waypoints"]) > 2
