"""wxavoid.spec.core.trig (WXA-REQ-036): its constants are what their derivation gives, it is within 1 ulp of
mpmath over its domain, returns NaN outside it, and the generated C's static trig_* functions (reached
through a cffi probe compiled from the generated default core with the core's flags) give the same bits."""

from __future__ import annotations

import dataclasses
import math
import re
import struct
from pathlib import Path

import mpmath as mp
import pytest
from hypothesis import given, strategies as st

import wxavoid.pywrap
from wxavoid.codegen.generate import render
from wxavoid.spec.core import trig
from wxavoid.spec.core.params import LOCAL_COORD_LIMIT_M, SPECS
from tests.support import trig_accuracy, trig_remez
from tests.support.probe import compile_probe

ROOT = Path(__file__).resolve().parents[2]
BOUND_ULP = 1.0         # measured: <= 0.77 (python -m tests.support.trig_accuracy 200000)

angles = st.floats(-trig.SIN_COS_MAX, trig.SIN_COS_MAX)
small_angles = st.floats(-8.0, 8.0)
coords = st.floats(-1e9, 1e9)
unit = st.floats(-1.0, 1.0)


def _bits(v: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", v))[0]


def _significant_bits(v: float) -> int:
    m, _ = math.frexp(v)
    n = int(m * 2 ** 53)
    return 53 - ((n & -n).bit_length() - 1)


@pytest.mark.req("WXA-REQ-036")
def test_constants_are_their_derivation():
    """Kernels re-derived by the Remez exchange (tests/support/trig_remez.py), split constants of pi."""
    for name, v in trig_remez.derive().items():
        got = getattr(trig, name)
        assert (tuple(map(_bits, got)) if isinstance(v, tuple) else _bits(got)) == \
            (tuple(map(_bits, v)) if isinstance(v, tuple) else _bits(v)), name  # type: ignore[arg-type]


@pytest.mark.req("WXA-REQ-036")
def test_cody_waite_parts_make_every_product_exact():
    with mp.workprec(300):
        rest = mp.pi / 2 - (mp.mpf(trig.PIO2_1) + mp.mpf(trig.PIO2_2) + mp.mpf(trig.PIO2_3))
        assert abs(rest) < mp.mpf(2) ** -120
    kmax = int(trig.SIN_COS_MAX * trig.TWO_OVER_PI + 0.5)
    assert _significant_bits(trig.PIO2_1) + kmax.bit_length() <= 53
    assert _significant_bits(trig.PIO2_2) + kmax.bit_length() <= 53
    for k in range(kmax + 1):                              # exact: the products are their integer multiples
        assert mp.mpf(float(k) * trig.PIO2_1) == k * mp.mpf(trig.PIO2_1)
        assert mp.mpf(float(k) * trig.PIO2_2) == k * mp.mpf(trig.PIO2_2)


@pytest.mark.req("WXA-REQ-036", "WXA-REQ-007")
def test_the_domain_covers_what_the_projection_passes():
    """lon - lon0 within 2 pi; the inverse's c = rho / R with rho <= sqrt(2) * the local coordinate limit."""
    r_min = 6.0e6                                          # the smallest radius a spec accepts
    dataclasses.replace(SPECS["default"], earth_radius_m=r_min)
    with pytest.raises(ValueError):
        dataclasses.replace(SPECS["default"], earth_radius_m=math.nextafter(r_min, 0.0))
    assert math.sqrt(2.0) * LOCAL_COORD_LIMIT_M / r_min < trig.SIN_COS_MAX
    assert 2.0 * math.pi < trig.SIN_COS_MAX
    assert 2.0 * LOCAL_COORD_LIMIT_M < trig.ATAN2_MAX


@pytest.mark.req("WXA-REQ-036")
def test_edge_points_within_the_bound():
    for name, (e, args) in trig_accuracy.worst(trig_accuracy.edge_points()).items():
        assert e <= BOUND_ULP, (name, args)


@pytest.mark.req("WXA-REQ-036")
@given(x=st.one_of(angles, small_angles))
def test_sin_cos_within_the_bound(x):
    assert trig_accuracy.error("sin", x) <= BOUND_ULP
    assert trig_accuracy.error("cos", x) <= BOUND_ULP


@pytest.mark.req("WXA-REQ-036")
@given(y=coords, x=coords)
def test_atan2_within_the_bound(y, x):
    assert trig_accuracy.error("atan2", y, x) <= BOUND_ULP


@pytest.mark.req("WXA-REQ-036")
@given(a=unit)
def test_asin_within_the_bound(a):
    assert trig_accuracy.error("asin", a) <= BOUND_ULP


@pytest.mark.req("WXA-REQ-036")
def test_random_sweep_within_the_bound():
    for name, (e, args) in trig_accuracy.worst(trig_accuracy.random_points(2000, 3)).items():
        assert e <= BOUND_ULP, (name, args)


@pytest.mark.req("WXA-REQ-036")
def test_symmetries_and_zeros():
    for x in (1e-12, 0.3, 1.0, 2.5, 100.0, 1000.0):
        s, c = trig.sin_cos(x)
        assert trig.sin_cos(-x) == (-s, c)
    assert math.copysign(1.0, trig.sin_cos(-0.0)[0]) == -1.0 and trig.sin_cos(0.0) == (0.0, 1.0)
    assert trig.atan2(0.0, 1.0) == 0.0 and math.copysign(1.0, trig.atan2(-0.0, 1.0)) == -1.0
    assert trig.atan2(0.0, -1.0) == trig.atan2(-0.0, -1.0) == float(mp.pi)     # documented: +pi for y = -0
    assert trig.atan2(1.0, 0.0) == float(mp.pi / 2) and trig.atan2(0.0, 0.0) == 0.0
    assert trig.asin(1.0) == float(mp.pi / 2) and trig.asin(-1.0) == -float(mp.pi / 2)


@pytest.mark.req("WXA-REQ-036")
@pytest.mark.parametrize("call", [
    lambda: trig.sin_cos(math.nextafter(trig.SIN_COS_MAX, math.inf))[0], lambda: trig.sin_cos(-2000.0)[1],
    lambda: trig.sin_cos(math.inf)[0], lambda: trig.sin_cos(math.nan)[1], lambda: trig.atan2(1.0, 2.0 ** 513),
    lambda: trig.atan2(math.nan, 1.0), lambda: trig.atan2(1.0, -math.inf), lambda: trig.asin(1.0 + 2 ** -52),
    lambda: trig.asin(-2.0), lambda: trig.asin(math.nan)])
def test_outside_the_domain_is_nan(call):
    assert math.isnan(call())


@pytest.mark.req("WXA-REQ-036")
@pytest.mark.parametrize("name", sorted(SPECS))
def test_generated_c_calls_no_libm_trigonometry(name):
    text = render(SPECS[name])["wxa_planner.c"]
    code = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    assert re.findall(r"(?<![A-Za-z0-9_])(?:a?sinh?|a?cosh?|a?tanh?|atan2|sincos)f?l?\s*\(", code) == []
    assert "trig_sin_cos(" in text and "#error" in text and "FLT_EVAL_METHOD != 0" in text


PROBE_CDEF = """
void probe_sin_cos(double x, double *s, double *c);
double probe_atan2(double y, double x);
double probe_asin(double a);
"""
PROBE_SRC = """
#include "wxa_planner.c"
void probe_sin_cos(double x, double *s, double *c) { trig_sin_cos(x, s, c); }
double probe_atan2(double y, double x) { return trig_atan2(y, x); }
double probe_asin(double a) { return trig_asin(a); }
"""


@pytest.fixture(scope="module")
def probe(tmp_path_factory: pytest.TempPathFactory):
    """The generated default core's trig_* (static) behind three wrappers, compiled with CFLAGS_BASE."""
    return compile_probe("_wxa_trig_probe", PROBE_CDEF, PROBE_SRC, tmp_path_factory.mktemp("probe"))


def _c_sin_cos(probe, x: float) -> tuple[float, float]:
    s, c = probe.ffi.new("double *"), probe.ffi.new("double *")
    probe.lib.probe_sin_cos(x, s, c)
    return s[0], c[0]


def _same(a: float, b: float) -> bool:
    return _bits(a) == _bits(b) or (math.isnan(a) and math.isnan(b))


any_double = st.floats(allow_nan=True, allow_infinity=True)


@pytest.mark.req("WXA-REQ-036")
@given(x=st.one_of(angles, small_angles, any_double))
def test_c_sin_cos_equals_python_bit_for_bit(probe, x):
    got, want = _c_sin_cos(probe, x), trig.sin_cos(x)
    assert _same(got[0], want[0]) and _same(got[1], want[1])


@pytest.mark.req("WXA-REQ-036")
@given(y=st.one_of(coords, any_double), x=st.one_of(coords, any_double))
def test_c_atan2_equals_python_bit_for_bit(probe, y, x):
    assert _same(probe.lib.probe_atan2(y, x), trig.atan2(y, x))


@pytest.mark.req("WXA-REQ-036")
@given(a=st.one_of(unit, any_double))
def test_c_asin_equals_python_bit_for_bit(probe, a):
    assert _same(probe.lib.probe_asin(a), trig.asin(a))


@pytest.mark.req("WXA-REQ-036")
def test_c_equals_python_on_the_edge_points_and_a_sweep(probe):
    pts = list(trig_accuracy.edge_points()) + list(trig_accuracy.random_points(20000, 5))
    for name, args in pts:
        if name == "sin":
            assert all(map(_same, _c_sin_cos(probe, args[0]), trig.sin_cos(args[0]))), args
        elif name == "atan2":
            assert _same(probe.lib.probe_atan2(*args), trig.atan2(*args)), args
        elif name == "asin":
            assert _same(probe.lib.probe_asin(*args), trig.asin(*args)), args


@pytest.mark.req("WXA-REQ-036", "WXA-REQ-034")
@pytest.mark.parametrize("spec", ["default", "small", "small_sweep"])
def test_the_pole_unprojects_to_exactly_90_degrees_on_both_engines(spec):
    """asin(1): about a centre on the equator, the point a quarter of a great circle north has
    sin(c) = 1 and cos(lat0) = 1, so the inverse's argument is exactly 1 and its latitude exactly 90°
    (the branch of trig.asin where sqrt(1 - a^2) = 0), the same bits on both engines."""
    radius = SPECS[spec].earth_radius_m
    p = (0.0, radius * (math.pi / 2.0))
    got = {e: wxavoid.pywrap.project((-1.0, 0.0), (1.0, 0.0), p, inverse=True, engine=e, spec=spec) for e in ("c", "python")}
    assert got["c"] == got["python"]
    assert got["c"][1] == 90.0 and trig.asin(1.0) == math.pi / 2.0
    # and back: the pole projects onto the point it came from, within the projection's rounding
    back = wxavoid.pywrap.project((-1.0, 0.0), (1.0, 0.0), got["c"], engine="c", spec=spec)
    assert back[0] == pytest.approx(0.0, abs=1e-6) and back[1] == pytest.approx(p[1], rel=1e-12)
