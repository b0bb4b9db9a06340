"""wxa_forecast (C core) ≡ wxavoid.spec.core.forecast (Python reference), bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.params import SPECS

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
        return ("ok", wxavoid.pywrap.forecast(*args, engine=engine, **kw))
    except WxaError as e:
        return ("error", (e.code, e.field, str(e)))


def _error(engine, *args, **kw):
    """The (code, field, message) a forecast raises on `engine`."""
    with pytest.raises(WxaError) as info:
        wxavoid.pywrap.forecast(*args, engine=engine, **kw)
    return info.value.code, info.value.field, str(info.value)


def _same_error(*args, **kw):
    """Both engines refuse the input with the same code, field and message (WXA-REQ-032)."""
    a, b = _error("c", *args, **kw), _error("python", *args, **kw)
    assert a == b
    return a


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
    b = _outcome("python", s1, s2, T, dT, n=n, lead_s=lead, gate_mps=gate, spec=spec)
    assert a[0] == b[0]
    if a[0] == "error":
        assert a[1] == b[1]            # the same code, field and message
    else:
        assert len(a[1]) == len(b[1]) == n
        for ca, cb in zip(a[1], b[1]):
            assert len(ca) == len(cb) == len(s2)
            for ra, rb in zip(ca, cb):
                assert ra.tobytes() == rb.tobytes()


@pytest.mark.req("WXA-REQ-030", "WXA-REQ-032")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("kw,code,field", [
    (dict(T_s=math.nan), "nonfinite", "T_s"), (dict(dT_s=math.nan), "nonfinite", "dT_s"),
    (dict(T_s=0.0), "param_range", "T_s"), (dict(T_s=0), "param_range", "T_s"), (dict(dT_s=-1.0), "param_range", "dT_s"),
    (dict(T_s=0.0, dT_s=math.nan), "param_range", "T_s"),            # argument by argument, in order
    (dict(T_s="60"), "bad_argument", "T_s"), (dict(gate_mps=None), "bad_argument", "gate_mps"),
    (dict(T_s=-1.0, gate_mps=None), "param_range", "T_s"),
    (dict(lead_s=-200.0), "param_range", "lead_s"), (dict(lead_s=math.inf), "nonfinite", "lead_s"),
    (dict(gate_mps=0.0), "param_range", "gate_mps"), (dict(gate_mps=-math.inf), "param_range", "gate_mps"),
    (dict(gate_mps=math.nan), "nonfinite", "gate_mps"), (dict(n=0), "param_range", "n"), (dict(n=4), "param_range", "n"),
    (dict(n=2.0), "param_range", "n"), (dict(n=True), "param_range", "n"), (dict(n=2**40), "param_range", "n"),
])
def test_c_forecast_rejects_bad_parameters(spec, kw, code, field):
    ring = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    args = dict(T_s=120.0, dT_s=100.0, n=3, lead_s=0.0, gate_mps=40.0) | kw
    got = _same_error([ring], [ring], args["T_s"], args["dT_s"], n=args["n"], lead_s=args["lead_s"],
                      gate_mps=args["gate_mps"], spec=spec)
    assert got[:2] == (code, field)


@pytest.mark.req("WXA-REQ-030", "WXA-REQ-032")
@pytest.mark.parametrize("name", sorted(SPECS))
def test_c_forecast_rejects_bad_cells_and_counts(name):
    """Every bad cell or count of either scan: the same code, field and message on both engines."""
    ok = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    spec = SPECS[name]
    cases = [([ok[:2]], "cell_degenerate"), ([np.array([[0.0, 0.0], [1.0, math.nan], [0.0, 1.0]])], "nonfinite"),
             ([np.array([[0.0, 0.0], [math.inf, 1.0], [0.0, 1.0]])], "nonfinite"),
             ([ok] * (spec.max_cells + 1), "too_many_cells"),
             ([np.array([[math.cos(a), math.sin(a)] for a in np.linspace(0, 6, spec.max_vertices + 1)])], "too_many_vertices")]
    where = {"cell_degenerate": "[0]", "nonfinite": "[0].vertex[1]", "too_many_cells": "", "too_many_vertices": "[0]"}
    for cells, code in cases:
        for first in (True, False):
            s1, s2 = (cells, [ok]) if first else ([ok], cells)
            got = _same_error(s1, s2, 60.0, 100.0, spec=name)
            assert got[0] == code
            assert got[1].startswith(f"scan{1 if first else 2}{where[code]}")
    # the first bad vertex and axis are named: vertex 2's y (its x is fine), not vertex 3's x
    bad = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, math.inf], [math.nan, 1.0]])[: min(4, spec.max_vertices)]
    assert _same_error([ok, ok], [ok, bad], 60.0, 100.0, spec=name)[1] == "scan2[1].vertex[2][1]"
    assert _same_error([ok], [np.zeros((3, 3))], 60.0, 100.0, spec=name)[:2] == ("bad_argument", "scan2[0]")
    assert _same_error([ok], [np.zeros((3, 3))], -1.0, 100.0, spec=name)[:2] == ("bad_argument", "scan2[0]")  # structure first


@pytest.mark.req("WXA-REQ-001")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_c_forecast_null_pointers(spec):
    eng = wxavoid.pywrap.c_engine(spec)
    ffi, lib = eng.mod.ffi, eng.mod.lib
    w = ffi.new("wxa_weather_t[4]")
    fp = ffi.new("wxa_forecast_params_t *")
    err = ffi.new("wxa_error_t *")
    args = [ffi.addressof(w[0]), ffi.addressof(w[1]), fp, ffi.addressof(w[2]), err]
    for i in range(5):
        bad = list(args)
        bad[i] = ffi.NULL
        err.field = 99
        assert lib.wxa_forecast(*bad) == 1
        assert err.field == (99 if i == 4 else 0)      # cleared to "no location" when it can be


@pytest.mark.req("WXA-REQ-027", "WXA-REQ-028")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_c_forecast_degenerate_ring_uses_the_vertex_mean(spec):
    flat1 = np.array([[0.0, 0.0], [1000.0, 0.0], [2000.0, 0.0]])          # zero area: centroid = vertex mean
    flat2 = flat1 + np.array([300.0, 400.0])
    for engine in ("c", "python"):
        out = wxavoid.pywrap.forecast([flat1], [flat2], 100.0, 50.0, n=2, engine=engine, spec=spec)
        # mean moved by (300, 400) in 100 s: 3, 4 m/s; horizon 2 is 100 s ahead
        assert np.allclose(out[1][0], flat2 + np.array([300.0, 400.0]), rtol=0, atol=1e-9)
    a = wxavoid.pywrap.forecast([flat1], [flat2], 100.0, 50.0, engine="c", spec=spec)
    b = wxavoid.pywrap.forecast([flat1], [flat2], 100.0, 50.0, engine="python", spec=spec)
    assert all(x.tobytes() == y.tobytes() for ca, cb in zip(a, b) for x, y in zip(ca, cb))


@pytest.mark.req("WXA-REQ-031")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("T, dT, lead, gate", [
    (5e-324, 100.0, 0.0, math.inf), (5e-324, 100.0, -100.0, math.inf), (60.0, 1e308, 0.0, 40.0),
    (math.ulp(0.0) * 4, 100.0, -100.0, math.inf),
])
def test_c_forecast_refuses_nonfinite_outputs_like_python(spec, T, dT, lead, gate):
    ring = np.array([[0.0, 0.0], [1e3, 0.0], [0.0, 1e3]])
    got = _same_error([ring], [ring + 500.0], T, dT, n=3, lead_s=lead, gate_mps=gate, spec=spec)
    assert got[0] == "forecast_nonfinite" and "is not finite" in got[2]


@pytest.mark.req("WXA-REQ-031")
@pytest.mark.parametrize("spec", sorted(SPECS))
@pytest.mark.parametrize("T, dT, what", [
    (5e-324, 100.0, "scan2[{c}].velocity[1]"),    # vx = 0 / T = 0, vy = 500 / T = inf: the y component alone
    (60.0, 1e308, "out[0][{c}].vertex[0][1]"),   # vx = 0, vy finite; y + h * vy overflows, x stays finite (n = 1: h = dT)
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
    got = _same_error(s1, s2, T, dT, n=1, gate_mps=math.inf, spec=spec)
    assert got[:2] == ("forecast_nonfinite", what.format(c=0 if bad_first else 1))
    ok = wxavoid.pywrap.forecast(s1, [calm], T, dT, n=1, gate_mps=math.inf, spec=spec)   # the calm cell alone is fine
    assert all(np.array_equal(ws[0], calm) for ws in ok)


bad_real = st.sampled_from([math.nan, math.inf, -math.inf, 0.0, -1.0, -0.0, 5e-324, 1e308])


@pytest.mark.req("WXA-REQ-030", "WXA-REQ-031", "WXA-REQ-032")
@pytest.mark.parametrize("spec", sorted(SPECS))
@given(s1=scan(10), s2=scan(10), data=st.data())
def test_c_and_python_refuse_any_bad_input_alike(spec, s1, s2, data):
    """Valid scans with some inputs corrupted (a parameter, a vertex coordinate, a short ring, more
    cells or vertices than the spec holds): the engines agree on ok or on code, field and message."""
    sp = SPECS[spec]
    args = dict(T_s=60.0, dT_s=100.0, n=3, lead_s=0.0, gate_mps=40.0)
    for name in data.draw(st.lists(st.sampled_from(sorted(args)), max_size=2), label="bad args"):
        args[name] = data.draw(st.integers(-1, 5) if name == "n" else bad_real, label=name)
    scans = [list(s1), list(s2)]
    for _ in range(data.draw(st.integers(0, 2), label="bad cells")):
        s = data.draw(st.integers(0, 1), label="scan")
        if not scans[s]:
            continue
        c = data.draw(st.integers(0, len(scans[s]) - 1), label="cell")
        ring = scans[s][c].copy()
        how = data.draw(st.sampled_from(["vertex", "short", "long"]), label="how")
        if not len(ring):                          # shortened to nothing before: nothing left to corrupt
            continue
        if how == "vertex":
            ring[data.draw(st.integers(0, len(ring) - 1)), data.draw(st.integers(0, 1))] = data.draw(bad_real)
        elif how == "short":
            ring = ring[: data.draw(st.integers(0, 2))]
        else:
            ring = np.resize(ring, (sp.max_vertices + 1, 2))
        scans[s][c] = ring
    a = _outcome("c", *scans, spec=spec, **args)
    b = _outcome("python", *scans, spec=spec, **args)
    assert a[0] == b[0]
    if a[0] == "error":
        assert a[1] == b[1]
    else:
        assert all(x.tobytes() == y.tobytes() for ca, cb in zip(a[1], b[1]) for x, y in zip(ca, cb))
