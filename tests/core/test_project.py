"""wxa_project / wxa_unproject (C) ≡ wxavoid.spec.core.frame.project (Python), bit for bit (WXA-REQ-034):
the frame an FMS runs wxa_forecast in is the one wxa_plan uses for a geo leg."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.errors import STATUS_CODE
from wxavoid.spec.core.params import LOCAL_COORD_LIMIT_M, SPECS

lon = st.floats(-180.0, 180.0)
lat = st.floats(-90.0, 90.0)
pt = st.tuples(lon, lat)


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("spec", sorted(SPECS))
@given(src=pt, dst=pt, p=pt, m=st.tuples(st.floats(-2e7, 2e7), st.floats(-2e7, 2e7)))
def test_c_projection_equals_python_bit_for_bit(spec, src, dst, p, m):
    for q, inverse in ((p, False), (m, True)):
        a = wxavoid.pywrap.project(src, dst, q, inverse=inverse, engine="c", spec=spec)
        b = wxavoid.pywrap.project(src, dst, q, inverse=inverse, engine="python", spec=spec)
        assert np.array(a).tobytes() == np.array(b).tobytes()


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_forecast_in_the_projected_frame_plans_like_the_geo_plan(spec):
    """Project a lon/lat cell with the leg's frame, plan once with the cell in lon/lat and once in the
    local frame with every point projected: the same grid, path and cost."""
    src, dst = (9.2, 47.5), (12.0, 50.0)
    ring = [(10.4, 48.6), (10.8, 48.6), (10.8, 48.9), (10.4, 48.9)]
    geo = {"source": list(src), "target": list(dst), "forecasts": [[{"lon": [q[0] for q in ring], "lat": [q[1] for q in ring]}]]}
    xy = [wxavoid.pywrap.project(src, dst, q, spec=spec) for q in ring]
    s_xy, t_xy = wxavoid.pywrap.project(src, dst, src, spec=spec), wxavoid.pywrap.project(src, dst, dst, spec=spec)
    local = {"frame": "local_m", "source": list(s_xy), "target": list(t_xy),
             "forecasts": [[{"x": [q[0] for q in xy], "y": [q[1] for q in xy]}]]}
    try:
        a = wxavoid.pywrap.plan(geo, spec=spec)
    except WxaError as exc:
        assert exc.code == "leg_too_long" and SPECS[spec].max_grid_side < 19      # the leg needs 19 nodes
        return
    b = wxavoid.pywrap.plan(local, spec=spec)
    assert a["cost"] == b["cost"] and a["expanded"] == b["expanded"] and a["path_nodes"] == b["path_nodes"]
    back = [wxavoid.pywrap.project(src, dst, q, inverse=True, spec=spec) for q in b["path"]]
    assert np.allclose(back, a["path"], rtol=0, atol=1e-9)


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("args,code", [
    (((math.nan, 0.0), (1.0, 1.0), (0.0, 0.0), False), "nonfinite"),
    (((0.0, 0.0), (1.0, 91.0), (0.0, 0.0), False), "coordinate_range"),
    (((0.0, 0.0), (1.0, 1.0), (181.0, 0.0), False), "coordinate_range"),
    (((0.0, 0.0), (1.0, 1.0), (math.inf, 0.0), True), "nonfinite"),
    (((0.0, 0.0), (1.0, 1.0), (0.0, 2e8), True), "coordinate_range"),
])
def test_bad_points_give_the_same_status(args, code):
    for engine in ("c", "python"):
        with pytest.raises(WxaError) as info:
            wxavoid.pywrap.project(*args[:3], inverse=args[3], engine=engine)
        assert info.value.code == code


_GOOD = ((9.2, 47.5), (12.0, 50.0))


def _limit(which: int, axis: int, inverse: bool) -> float:
    return LOCAL_COORD_LIMIT_M if (which == 2 and inverse) else (180.0, 90.0)[axis]


def _points(which: int, axis: int, v: float, inverse: bool) -> list[list[float]]:
    pts = [list(_GOOD[0]), list(_GOOD[1]), [3.0e5, -2.0e5] if inverse else [10.0, 48.0]]
    pts[which][axis] = v
    return pts


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("inverse", [False, True])
@pytest.mark.parametrize("which", [0, 1, 2], ids=["source", "target", "p"])
@pytest.mark.parametrize("axis", [0, 1])
def test_every_coordinate_is_checked_at_its_limits_by_both_engines(spec, inverse, which, axis):
    """Each of source, target and p, each axis: NaN and ±inf are nonfinite, one ulp beyond ±limit is
    coordinate_range, ±limit itself projects (C ≡ Python bit for bit)."""
    lim = _limit(which, axis, inverse)
    cases = [(math.nan, "nonfinite"), (math.inf, "nonfinite"), (-math.inf, "nonfinite"),
             (math.nextafter(-lim, -math.inf), "coordinate_range"), (math.nextafter(lim, math.inf), "coordinate_range")]
    for v, code in cases:
        for engine in ("c", "python"):
            with pytest.raises(WxaError) as info:
                wxavoid.pywrap.project(*_points(which, axis, v, inverse), inverse=inverse, engine=engine, spec=spec)
            assert info.value.code == code, (engine, v)
        with pytest.raises(WxaError, match=rf"^{('source', 'target', 'p')[which]}\[{axis}\]: "):
            wxavoid.pywrap.project(*_points(which, axis, v, inverse), inverse=inverse, engine="python", spec=spec)
    for v in (-lim, lim):
        a = wxavoid.pywrap.project(*_points(which, axis, v, inverse), inverse=inverse, engine="c", spec=spec)
        b = wxavoid.pywrap.project(*_points(which, axis, v, inverse), inverse=inverse, engine="python", spec=spec)
        assert np.array(a).tobytes() == np.array(b).tobytes()


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("x,y,code", [(math.nan, 200.0, "nonfinite"), (200.0, math.nan, "coordinate_range"),
                                      (0.0, math.nan, "nonfinite"), (0.0, -95.0, "coordinate_range")])
def test_x_is_checked_before_y_and_source_before_target_and_p(spec, x, y, code):
    """The first bad value decides the status: x before y, source before target before p (the target
    and p are bad in another way, which must not win)."""
    for engine in ("c", "python"):
        with pytest.raises(WxaError) as info:
            wxavoid.pywrap.project((x, y), (math.inf, 0.0), (0.0, 1e3), engine=engine, spec=spec)
        assert info.value.code == code
        with pytest.raises(WxaError) as info:
            wxavoid.pywrap.project(_GOOD[0], (x, y), (500.0, 0.0), engine=engine, spec=spec)
        assert info.value.code == code


@pytest.mark.req("WXA-REQ-001")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_c_projection_null_pointers(spec):
    """wxa_project / wxa_unproject answer null_pointer for each of their four pointers and write nothing."""
    eng = wxavoid.pywrap.c_engine(spec)
    ffi, lib = eng.mod.ffi, eng.mod.lib
    pts = ffi.new("wxa_point_t[4]")
    pts[0].x, pts[0].y, pts[1].x, pts[1].y = *_GOOD[0], *_GOOD[1]
    pts[3].x, pts[3].y = 7.0, 8.0
    args = [ffi.addressof(pts[i]) for i in range(4)]
    for fn in (lib.wxa_project, lib.wxa_unproject):
        assert fn(*args) == STATUS_CODE["ok"]
        pts[3].x, pts[3].y = 7.0, 8.0
        for i in range(4):
            bad = list(args)
            bad[i] = ffi.NULL
            assert fn(*bad) == STATUS_CODE["null_pointer"]
            assert (pts[3].x, pts[3].y) == (7.0, 8.0)
