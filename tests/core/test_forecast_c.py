"""wxa_forecast (C core) ≡ spec.core.forecast (Python reference), bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

import pywrap
from spec import WxaError
from spec.core.params import SPECS

finite = st.floats(-2e5, 2e5, allow_nan=False)


@st.composite
def scan(draw, max_cells):
    cells = []
    for _ in range(draw(st.integers(0, max_cells))):
        k = draw(st.integers(3, 12))
        cx, cy, r = draw(finite), draw(finite), draw(st.floats(1.0, 3e4))
        if draw(st.booleans()):                                   # a regular-ish polygon
            pts = [(cx + r * math.cos(2 * math.pi * i / k + 0.3), cy + r * math.sin(2 * math.pi * i / k + 0.3)) for i in range(k)]
        else:                                                     # any ring, even degenerate (rules hold)
            pts = [(draw(finite), draw(finite)) for _ in range(k)]
        cells.append(np.array(pts, dtype=np.float64))
    return cells


def _outcome(engine, *args, **kw):
    try:
        return ("ok", pywrap.forecast(*args, engine=engine, **kw))
    except ValueError:
        return ("error", None)


@pytest.mark.req("WXA-REQ-027", "WXA-REQ-028", "WXA-REQ-029", "WXA-REQ-030")
@pytest.mark.parametrize("spec", sorted(SPECS))
@given(s1=scan(8), s2=scan(8), T=st.floats(1.0, 900.0), dT=st.floats(1.0, 900.0),
       lead_frac=st.floats(-1.0, 3.0), gate=st.sampled_from([40.0, 5.0, 1e-3, math.inf]), n=st.integers(1, 3))
def test_c_forecast_equals_python_bit_for_bit(spec, s1, s2, T, dT, lead_frac, gate, n):
    lead = lead_frac * dT
    sp = SPECS[spec]                  # within the spec's sizes (a user spec may be smaller than the strategy)
    s1, s2 = ([r[: sp.max_vertices] for r in s[: sp.max_cells]] for s in (s1, s2))
    n = min(n, sp.max_forecasts)
    a = _outcome("c", s1, s2, T, dT, n=n, lead_s=lead, gate_mps=gate, spec=spec)
    b = _outcome("python", s1, s2, T, dT, n=n, lead_s=lead, gate_mps=gate)
    assert a[0] == b[0]
    if a[0] == "ok":
        assert len(a[1]) == len(b[1]) == n
        for ca, cb in zip(a[1], b[1]):
            assert len(ca) == len(cb) == len(s2)
            for ra, rb in zip(ca, cb):
                assert ra.tobytes() == rb.tobytes()


@pytest.mark.req("WXA-REQ-030")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("kw,code", [
    (dict(T_s=math.nan), "nonfinite"), (dict(dT_s=math.nan), "nonfinite"), (dict(T_s=0.0), "param_range"), (dict(dT_s=-1.0), "param_range"),
    (dict(lead_s=-200.0), "param_range"), (dict(lead_s=math.inf), "nonfinite"), (dict(gate_mps=0.0), "param_range"),
    (dict(gate_mps=math.nan), "nonfinite"), (dict(n=0), "param_range"), (dict(n=4), "param_range"),
])
def test_c_forecast_rejects_bad_parameters(spec, kw, code):
    ring = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    args = dict(T_s=120.0, dT_s=100.0, n=3, lead_s=0.0, gate_mps=40.0) | kw
    with pytest.raises(WxaError) as info:
        pywrap.forecast([ring], [ring], args["T_s"], args["dT_s"], n=args["n"], lead_s=args["lead_s"],
                        gate_mps=args["gate_mps"], spec=spec)
    assert info.value.code == code
    with pytest.raises(ValueError):
        pywrap.forecast([ring], [ring], args["T_s"], args["dT_s"], n=args["n"], lead_s=args["lead_s"],
                        gate_mps=args["gate_mps"], engine="python")


@pytest.mark.req("WXA-REQ-030")
@pytest.mark.parametrize("name", sorted(SPECS))
def test_c_forecast_rejects_bad_cells_and_counts(name):
    ok = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    spec = SPECS[name]
    cases = [([ok[:2]], "cell_degenerate"), ([np.array([[0.0, 0.0], [1.0, math.nan], [0.0, 1.0]])], "nonfinite"),
             ([np.array([[0.0, 0.0], [math.inf, 1.0], [0.0, 1.0]])], "nonfinite"),
             ([ok] * (spec.max_cells + 1), "too_many_cells"),
             ([np.array([[math.cos(a), math.sin(a)] for a in np.linspace(0, 6, spec.max_vertices + 1)])], "too_many_vertices")]
    for cells, code in cases:
        for first in (True, False):
            s1, s2 = (cells, [ok]) if first else ([ok], cells)
            with pytest.raises(WxaError) as info:
                pywrap.forecast(s1, s2, 60.0, 100.0, spec=name)
            assert info.value.code == code


@pytest.mark.req("WXA-REQ-001")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_c_forecast_null_pointers(spec):
    eng = pywrap.c_engine(spec)
    ffi, lib = eng.mod.ffi, eng.mod.lib
    w = ffi.new("wxa_weather_t[4]")
    fp = ffi.new("wxa_forecast_params_t *")
    args = [ffi.addressof(w[0]), ffi.addressof(w[1]), fp, ffi.addressof(w[2])]
    for i in range(4):
        bad = list(args)
        bad[i] = ffi.NULL
        assert lib.wxa_forecast(*bad) == 1


@pytest.mark.req("WXA-REQ-027", "WXA-REQ-028")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_c_forecast_degenerate_ring_uses_the_vertex_mean(spec):
    flat1 = np.array([[0.0, 0.0], [1000.0, 0.0], [2000.0, 0.0]])          # zero area: centroid = vertex mean
    flat2 = flat1 + np.array([300.0, 400.0])
    for engine in ("c", "python"):
        out = pywrap.forecast([flat1], [flat2], 100.0, 50.0, n=2, engine=engine, spec=spec)
        # mean moved by (300, 400) in 100 s: 3, 4 m/s; horizon 2 is 100 s ahead
        assert np.allclose(out[1][0], flat2 + np.array([300.0, 400.0]), rtol=0, atol=1e-9)
    a = pywrap.forecast([flat1], [flat2], 100.0, 50.0, engine="c", spec=spec)
    b = pywrap.forecast([flat1], [flat2], 100.0, 50.0, engine="python", spec=spec)
    assert all(x.tobytes() == y.tobytes() for ca, cb in zip(a, b) for x, y in zip(ca, cb))


@pytest.mark.req("WXA-REQ-031")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("T, dT, lead, gate", [
    (5e-324, 100.0, 0.0, math.inf), (5e-324, 100.0, -100.0, math.inf), (60.0, 1e308, 0.0, 40.0),
    (math.ulp(0.0) * 4, 100.0, -100.0, math.inf),
])
def test_c_forecast_refuses_nonfinite_outputs_like_python(spec, T, dT, lead, gate):
    ring = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    with pytest.raises(WxaError) as info:
        pywrap.forecast([ring], [ring + 500.0], T, dT, n=3, lead_s=lead, gate_mps=gate, spec=spec)
    assert info.value.code == "forecast_nonfinite"
    with pytest.raises(ValueError, match="is not finite"):
        pywrap.forecast([ring], [ring + 500.0], T, dT, n=3, lead_s=lead, gate_mps=gate, engine="python")


@pytest.mark.req("WXA-REQ-031")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("T, dT, what", [
    (5e-324, 100.0, "velocity"),            # vx = 0 / T = 0, vy = 500 / T = inf: the y component alone
    (60.0, 1e308, "forecast 1 vertex 0"),   # vx = 0, vy finite; y + h * vy overflows, x stays finite (n = 1: h = dT)
])
@pytest.mark.parametrize("bad_first", [True, False])
def test_c_forecast_checks_each_component_and_stops_at_the_first_bad_cell(spec, T, dT, what, bad_first):
    """A cell moving along y only: a non-finite y with a finite x is refused (velocity, then moved
    vertex); with two scan-2 cells the status is the same whichever holds the overflow, and Python
    names the same cell."""
    ring = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    calm = ring + np.array([5e4, 5e4])          # its own partner: velocity 0, stays put
    moving = ring + np.array([0.0, 500.0])
    s1, s2 = [ring, calm], ([moving, calm] if bad_first else [calm, moving])
    with pytest.raises(WxaError) as info:
        pywrap.forecast(s1, s2, T, dT, n=1, gate_mps=math.inf, spec=spec)
    assert info.value.code == "forecast_nonfinite"
    bad = 0 if bad_first else 1
    with pytest.raises(ValueError, match=rf"^scan2\[{bad}\]: {what} is not finite"):
        pywrap.forecast(s1, s2, T, dT, n=1, gate_mps=math.inf, engine="python")
    ok = pywrap.forecast(s1, [calm], T, dT, n=1, gate_mps=math.inf, spec=spec)   # the calm cell alone is fine
    assert all(np.array_equal(ws[0], calm) for ws in ok)
