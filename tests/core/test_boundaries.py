"""Boundary cases, one per decision of the core (SQLite-style testcase()):
every parameter's NaN and both range ends, every coordinate limit, the
antimeridian, exact maximum counts, rounding guards. Both engines must agree."""

from __future__ import annotations

import math

import pytest

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.params import PARAM_RANGES, SPECS

SPEC = SPECS["default"]
D = 18520.0
L = 10 * D                     # n = 11, d = D exactly
BASE = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L],
        "forecasts": [[{"x": [-D, D, D, -D], "y": [3 * D, 3 * D, 5 * D, 5 * D]}]]}


@pytest.fixture(params=sorted(SPECS))
def spec_name(request):
    """Every boundary case runs against both generated specs."""
    return request.param


def _both(doc, spec="default"):
    out = []
    for engine in ("c", "python"):
        try:
            out.append(wxavoid.pywrap.plan(doc, engine=engine, spec=spec))
        except WxaError as exc:
            out.append((exc.code, exc.field, str(exc)))    # the same field and message (WXA-REQ-032)
    assert out[0] == out[1]
    return out[0][0] if isinstance(out[0], tuple) else out[0]


def _param_doc(name, value):
    if name == "speed_mps":
        return {**BASE, "speed_kt": value / (1852.0 / 3600.0)}
    return {**BASE, "params": {name: value}}


@pytest.mark.req("WXA-REQ-002", "WXA-REQ-003")
@pytest.mark.parametrize("name", sorted(PARAM_RANGES))
def test_each_parameter_nan_and_both_range_ends(name, spec_name):
    r = PARAM_RANGES[name]
    assert _both(_param_doc(name, math.nan), spec_name) == "nonfinite"
    assert _both(_param_doc(name, math.inf), spec_name) == "nonfinite"
    step = max(abs(r.lo), abs(r.hi), 1.0) * 1e-6
    assert _both(_param_doc(name, r.hi + step), spec_name) == "param_range"
    assert _both(_param_doc(name, r.lo - step), spec_name) == "param_range"
    for bound, is_open in ((r.lo, r.lo_open), (r.hi, r.hi_open)):
        res = _both(_param_doc(name, bound), spec_name)
        if is_open:
            assert res == "param_range"
        else:                                   # a closed bound is a valid value (the plan may still fail later)
            assert res not in ("param_range", "nonfinite"), res


@pytest.mark.req("WXA-REQ-003")
def test_n_intent_bounds(spec_name):
    assert _both({**BASE, "params": {"n_intent": SPECS[spec_name].max_intent + 1}}, spec_name) == "param_range"
    res = _both({**BASE, "params": {"n_intent": SPECS[spec_name].max_intent}}, spec_name)
    assert len(res["planned"]) == SPECS[spec_name].max_intent


GEO = {"source": [9.2, 47.5], "target": [12.0, 50.0], "forecasts": [[]]}


@pytest.mark.req("WXA-REQ-007")
@pytest.mark.parametrize("where", ["source", "target", "active", "previous", "vertex"])
@pytest.mark.parametrize("axis,value", [(0, -180.5), (0, 180.5), (1, -90.5), (1, 90.5)])
def test_geographic_coordinate_limits(where, axis, value, spec_name):
    doc = {**GEO}
    p = [10.0, 48.0]
    p[axis] = value
    if where == "vertex":
        doc["forecasts"] = [[{"lon": [10.0, 10.2, p[0]], "lat": [48.0, 48.0, p[1]]}]]
    else:
        doc[where] = p
    assert _both(doc, spec_name) == "coordinate_range"


@pytest.mark.req("WXA-REQ-007")
@pytest.mark.parametrize("axis,value", [(0, -1.5e8), (0, 1.5e8), (1, -1.5e8), (1, 1.5e8)])
def test_local_coordinate_limits(axis, value, spec_name):
    p = [0.0, 0.0]
    p[axis] = value
    assert _both({**BASE, "source": p}, spec_name) == "coordinate_range"


@pytest.mark.req("WXA-REQ-008")
@pytest.mark.parametrize("src,dst", [([179.5, 10.0], [-179.7, 10.3]), ([179.7, -10.0], [-179.5, -10.3])])
def test_legs_across_the_antimeridian(src, dst, spec_name):
    lat = 0.5 * (src[1] + dst[1])
    doc = {"source": src, "target": dst, "forecasts": [[{"lon": [179.85, 179.95, 179.95, 179.85], "lat": [lat - 0.05, lat - 0.05, lat + 0.05, lat + 0.05]}]]}
    res = _both(doc, spec_name)
    assert isinstance(res, dict)
    lons = [p[0] for p in res["path"]]
    assert all(-180.0 <= x <= 180.0 for x in lons)
    assert any(x > 170 for x in lons) and any(x < -170 for x in lons)
    for got, want in ((res["path"][0], src), (res["path"][-1], dst)):
        assert abs(((got[0] - want[0] + 180.0) % 360.0) - 180.0) < 1e-6 and abs(got[1] - want[1]) < 1e-6


@pytest.mark.req("WXA-REQ-011")
@pytest.mark.parametrize("active", [[0.0, -D], [0.0, L + D], [-7 * D, 5 * D], [7 * D, 5 * D]])
def test_active_outside_the_grid_on_every_side(active, spec_name):
    assert _both({**BASE, "active": active}, spec_name) == "active_off_grid"


@pytest.mark.req("WXA-REQ-006")
@pytest.mark.parametrize("nv", [0, 1])
def test_cells_with_fewer_than_two_vertices(nv, spec_name):
    assert _both({**BASE, "forecasts": [[{"x": [D] * nv, "y": [D] * nv}]]}, spec_name) == "cell_degenerate"


@pytest.mark.req("WXA-REQ-006")
def test_tiny_far_cell_whose_area_rounds_to_zero_is_degenerate(spec_name):
    o, e = 1.0e5, 1.0e-9          # turns left by its edge vectors, but the shoelace sum rounds to <= 0
    assert _both({**BASE, "forecasts": [[{"x": [o, o + e, o], "y": [o, o, o + e]}]]}, spec_name) == "cell_degenerate"


@pytest.mark.req("WXA-REQ-013")
@pytest.mark.parametrize("previous", [[5.0042, 37034.9958], [-5.0042, 37045.0042]])
def test_first_move_twist_cosine_rounding_outside_unit_interval(previous, spec_name):
    """vh exactly diagonal but for rounding: cos(theta) evaluates to 1 + 2^-52 or -1 - 2^-52."""
    res = _both({**BASE, "active": [0.0, 2 * D], "previous": previous, "params": {"radar_rule": False}}, spec_name)
    assert isinstance(res, dict) and res["path_nodes"][0] == [2, 5]


@pytest.mark.req("WXA-REQ-004", "WXA-REQ-025")
def test_exactly_the_maximum_counts_are_accepted(spec_name):
    nv = SPECS[spec_name].max_vertices
    cells = []
    for k in range(SPECS[spec_name].max_cells):
        cx, cy = ((k % 8) - 3.5) * 2.5 * D, (1 + k // 8) * 1.1 * D
        cells.append({"x": [cx + 0.3 * D * math.cos(2 * math.pi * i / nv) for i in range(nv)],
                      "y": [cy + 0.3 * D * math.sin(2 * math.pi * i / nv) for i in range(nv)]})
    doc = {**BASE, "forecasts": [cells] * SPECS[spec_name].max_forecasts}
    res = _both(doc, spec_name)
    assert isinstance(res, dict)
    over = {**BASE, "forecasts": [cells + cells[:1]]}
    assert _both(over, spec_name) == "too_many_cells"


@pytest.mark.req("WXA-REQ-001")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_null_pointers_answer_null_pointer_and_touch_nothing(spec):
    eng = wxavoid.pywrap.c_engine(spec)
    ffi, lib = eng.mod.ffi, eng.mod.lib
    code = lib.WXA_STATUS_COUNT
    assert ffi.string(lib.wxa_status_name(1)).decode() == "null_pointer"
    eng.result.status = 77
    assert lib.wxa_plan(ffi.NULL, eng.workspace, eng.result) == 1
    assert eng.result.status == 77                       # nothing written
    assert lib.wxa_plan(eng.problem, ffi.NULL, eng.result) == 1
    assert lib.wxa_plan(eng.problem, eng.workspace, ffi.NULL) == 1
    assert lib.wxa_params_default(ffi.NULL) == 1 and lib.wxa_problem_init(ffi.NULL) == 1
    assert ffi.string(lib.wxa_status_name(code)).decode() == "unknown"
    assert ffi.string(lib.wxa_status_name(-5)).decode() == "unknown"


@pytest.mark.req("WXA-REQ-024")
@pytest.mark.parametrize("offset", [0.0, 1e-160, 1e-3, 0.999 * SPEC.active_tol_m])
def test_previous_within_tolerance_of_active_is_invalid(offset, spec_name):
    """Fuzzer find (c_core/fuzz/regressions/previous-underflow-nan-cost): a previous waypoint ~1e-154 m
    from active made |vh|^2 underflow and the twist cost NaN; such a previous now gives previous_invalid."""
    doc = {**BASE, "active": [0.0, 2 * D], "previous": [offset * 0.6, 2 * D - offset * 0.8]}   # |vh| = offset
    assert _both(doc, spec_name) == "previous_invalid"
    far = {**BASE, "active": [0.0, 2 * D], "previous": [0.0, 2 * D - 1.01 * SPECS[spec_name].active_tol_m]}
    res = _both(far, spec_name)
    assert isinstance(res, dict) and math.isfinite(res["cost"])


@pytest.mark.req("WXA-REQ-008", "WXA-REQ-011")
def test_an_input_exactly_at_the_projection_centre(spec_name):
    """Leg (0, -1) -> (0, 1): the centre is (0, 0) exactly, where the AEQD distance is 0 (s == 0)."""
    res = _both({"source": [0.0, -1.0], "target": [0.0, 1.0], "active": [0.0, 0.0], "forecasts": [[]]}, spec_name)
    assert isinstance(res, dict) and abs(res["path"][0][1]) < 1e-9


@pytest.mark.req("WXA-REQ-006")
def test_a_pentagram_winds_twice_and_is_not_convex(spec_name):
    star = {"x": [math.cos(4 * math.pi * k / 5) * D for k in range(5)],
            "y": [math.sin(4 * math.pi * k / 5) * D + 4 * D for k in range(5)]}
    assert _both({**BASE, "forecasts": [[star]]}, spec_name) == "cell_nonconvex"
