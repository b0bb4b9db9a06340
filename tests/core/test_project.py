"""wxa_project / wxa_unproject (C) ≡ spec.core.frame.project (Python), bit for bit (WXA-REQ-034):
the frame an FMS runs wxa_forecast in is the one wxa_plan uses for a geo leg."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

import pywrap
from spec import WxaError
from spec.core.params import SPECS

lon = st.floats(-180.0, 180.0)
lat = st.floats(-90.0, 90.0)
pt = st.tuples(lon, lat)


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("spec", sorted(SPECS))
@given(src=pt, dst=pt, p=pt, m=st.tuples(st.floats(-2e7, 2e7), st.floats(-2e7, 2e7)))
def test_c_projection_equals_python_bit_for_bit(spec, src, dst, p, m):
    for q, inverse in ((p, False), (m, True)):
        a = pywrap.project(src, dst, q, inverse=inverse, engine="c", spec=spec)
        b = pywrap.project(src, dst, q, inverse=inverse, engine="python", spec=spec)
        assert np.array(a).tobytes() == np.array(b).tobytes()


@pytest.mark.req("WXA-REQ-034")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_forecast_in_the_projected_frame_plans_like_the_geo_plan(spec):
    """Project a lon/lat cell with the leg's frame, plan once with the cell in lon/lat and once in the
    local frame with every point projected: the same grid, path and cost."""
    src, dst = (9.2, 47.5), (12.0, 50.0)
    ring = [(10.4, 48.6), (10.8, 48.6), (10.8, 48.9), (10.4, 48.9)]
    geo = {"source": list(src), "target": list(dst), "forecasts": [[{"lon": [q[0] for q in ring], "lat": [q[1] for q in ring]}]]}
    xy = [pywrap.project(src, dst, q, spec=spec) for q in ring]
    s_xy, t_xy = pywrap.project(src, dst, src, spec=spec), pywrap.project(src, dst, dst, spec=spec)
    local = {"frame": "local_m", "source": list(s_xy), "target": list(t_xy),
             "forecasts": [[{"x": [q[0] for q in xy], "y": [q[1] for q in xy]}]]}
    try:
        a = pywrap.plan(geo, spec=spec)
    except WxaError as exc:
        assert exc.code == "leg_too_long" and spec == "small"
        return
    b = pywrap.plan(local, spec=spec)
    assert a["cost"] == b["cost"] and a["expanded"] == b["expanded"] and a["path_nodes"] == b["path_nodes"]
    back = [pywrap.project(src, dst, q, inverse=True, spec=spec) for q in b["path"]]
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
            pywrap.project(*args[:3], inverse=args[3], engine=engine)
        assert info.value.code == code
