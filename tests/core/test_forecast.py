"""wxavoid.spec.core.forecast (Alg. 7): centroid, matching, velocities, extrapolation."""

from __future__ import annotations

import inspect
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import Polygon

import wxavoid.spec.core.forecast as fc
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.forecast import centroid, forecast, match, velocities
from wxavoid.spec.core.params import SPECS
from tests.support.strategies import convex_cells
from wxavoid.spec.geometry import circle_ring

def test_centroid_of_known_shapes() -> None:
    sq = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]])
    assert centroid(sq) == (2.0, 1.0)
    tri = np.array([[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]])
    assert centroid(tri) == pytest.approx((1.0, 1.0), abs=1e-12)
    # area centroid, not the vertex mean: a square with one extra vertex on an edge
    pent = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [2.0, 2.0], [0.0, 2.0]])
    assert centroid(pent) == pytest.approx((1.0, 1.0), abs=1e-12)
    assert np.mean(pent, axis=0)[0] != pytest.approx(1.0)


def test_centroid_of_a_degenerate_ring_is_the_vertex_mean() -> None:
    line = np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 3.0]])
    assert centroid(line) == pytest.approx((4.0 / 3.0, 4.0 / 3.0))


@given(convex_cells())
def test_centroid_matches_shapely_and_ignores_orientation(ring: np.ndarray) -> None:
    c = centroid(ring)
    ref = Polygon(ring).centroid
    scale = float(np.ptp(ring, axis=0).max())
    assert c[0] == pytest.approx(ref.x, abs=1e-9 * scale + 1e-6)
    assert c[1] == pytest.approx(ref.y, abs=1e-9 * scale + 1e-6)
    r = centroid(ring[::-1].copy())
    assert r[0] == pytest.approx(c[0], abs=1e-6) and r[1] == pytest.approx(c[1], abs=1e-6)


@given(st.lists(convex_cells(), min_size=1, max_size=6), st.floats(-40.0, 40.0), st.floats(-40.0, 40.0),
       st.floats(1.0, 300.0), st.floats(30.0, 600.0), st.floats(0.0, 900.0), st.integers(1, 3))
def test_rigid_motion_is_extrapolated(cells: list[np.ndarray], vx: float, vy: float, T: float, dT: float,
                                      lead: float, n: int) -> None:
    """Cells moving rigidly at constant velocity are forecast where they will be."""
    scan1 = cells
    scan2 = [c + np.array([vx * T, vy * T]) for c in cells]
    out = forecast(scan1, scan2, T, dT, n=n, lead_s=lead, gate_mps=math.inf)
    assert len(out) == n
    # distinct cells may share a centroid-nearest partner only when they overlap; skip those
    if len(set(match(scan1, scan2, T, math.inf))) < len(cells):
        return
    for k, cells_k in enumerate(out, start=1):
        h = lead + k * dT
        for c, got in zip(scan2, cells_k):
            want = c + np.array([vx * h, vy * h])
            assert got.shape == c.shape
            assert np.allclose(got, want, rtol=0.0, atol=1e-6 * (1.0 + abs(h)) * (1.0 + np.abs(c).max() / T))


@given(st.lists(convex_cells(), min_size=0, max_size=5), st.lists(convex_cells(), min_size=1, max_size=5),
       st.floats(1.0, 120.0), st.floats(60.0, 400.0))
def test_every_vertex_moves_by_h_times_its_cells_velocity(scan1: list[np.ndarray], scan2: list[np.ndarray],
                                                          T: float, dT: float) -> None:
    """Rule 4 bit for bit: x' = x + h*vx with h = lead + N_t*dT, in Python floats."""
    vel = velocities(scan1, scan2, T)
    out = forecast(scan1, scan2, T, dT)
    for k, cells in enumerate(out, start=1):
        h = 0.0 + float(k) * dT
        for ring, (vx, vy), got in zip(scan2, vel, cells):
            for i in range(len(ring)):
                assert got[i, 0] == float(ring[i, 0]) + h * vx
                assert got[i, 1] == float(ring[i, 1]) + h * vy


def test_nearest_centroid_matching_rules() -> None:
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    b = circle_ring(10000.0, 0.0, 5000.0, 8)
    mid = circle_ring(5000.0, 0.0, 5000.0, 8)
    assert match([a, b], [b + 100.0, a + 100.0], 60.0, math.inf) == [1, 0]          # nearest
    assert match([a, b], [mid], 60.0, math.inf) == [0]                              # tie: lowest index
    assert match([b, a], [mid], 60.0, math.inf) == [0]
    assert match([a], [a + 50.0, a - 50.0], 60.0, math.inf) == [0, 0]               # not one-to-one
    assert match([], [a], 60.0) == [-1]                                              # no partner
    # the gate: 40 m/s for 60 s allows 2400 m
    assert match([a], [a + np.array([2300.0, 0.0])], 60.0, 40.0) == [0]
    assert match([a], [a + np.array([2500.0, 0.0])], 60.0, 40.0) == [-1]


def test_a_cell_without_partner_is_kept_where_it_is() -> None:
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    far = circle_ring(4.0e5, 0.0, 5000.0, 8)
    for scan1 in ([], [far]):
        out = forecast(scan1, [a], 60.0, 225.0)
        assert len(out) == 3
        for cells in out:
            assert len(cells) == 1 and np.array_equal(cells[0], a)


def test_scan1_cells_that_vanished_are_dropped() -> None:
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    b = circle_ring(1.0e5, 0.0, 5000.0, 8)
    out = forecast([a, b], [a + 10.0], 60.0, 225.0, n=2)
    assert [len(c) for c in out] == [1, 1]


@pytest.mark.parametrize("kw, field", [
    ({"T_s": 0.0}, "T_s"), ({"T_s": math.nan}, "T_s"), ({"dT_s": -1.0}, "dT_s"), ({"n": 0}, "n"),
    ({"n": 4}, "n"), ({"n": True}, "n"), ({"lead_s": -300.0}, "lead_s"), ({"gate_mps": 0.0}, "gate_mps"),
])
def test_bad_arguments_name_the_field(kw: dict, field: str) -> None:
    args = {"T_s": 60.0, "dT_s": 225.0}
    args.update(kw)
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    with pytest.raises(ValueError, match=f"^{field}:"):
        forecast([a], [a], **args)


def test_bad_cells_name_the_scan() -> None:
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    with pytest.raises(WxaError, match=r"^scan2\[1\]: 2 vertices, at least 3 needed$") as info:
        forecast([a], [a, a[:2]], 60.0, 225.0)
    assert info.value.code == "cell_degenerate"
    bad = a.copy()
    bad[3, 1] = math.inf
    with pytest.raises(WxaError, match=r"^scan1\[0\]\.vertex\[3\]\[1\]: must be finite, got inf$") as info:
        forecast([bad], [a], 60.0, 225.0)
    assert info.value.code == "nonfinite"
    small = SPECS["small"]
    with pytest.raises(WxaError, match=rf"^scan2: 9 cells, allowed {small.max_cells}$"):
        forecast([a], [a] * 9, 60.0, 225.0, spec=small)
    assert len(forecast([a], [a] * 9, 60.0, 225.0)[0]) == 9          # no spec: no capacity limit


def test_the_spec_uses_plain_float_arithmetic() -> None:
    """The C mirror needs `math` and Python floats: no shapely, no numpy maths in the rules."""
    src = inspect.getsource(fc)
    assert "shapely" not in src.split('"""', 2)[2]
    for fn in (fc.centroid, fc.match, fc.velocities):
        body = inspect.getsource(fn).split('"""', 2)[2]     # past the signature and docstring
        assert "np." not in body, fn.__name__


@pytest.mark.req("WXA-REQ-031")
@pytest.mark.parametrize("T, dT, lead, gate, what", [
    (5e-324, 225.0, 0.0, math.inf, r"scan2\[0\]\.velocity\[0\]"),      # subnormal T, gate off: v = inf
    (5e-324, 225.0, -225.0, math.inf, r"scan2\[0\]\.velocity\[0\]"),   # lead = -dT: h = 0, 0 * inf = NaN
    (60.0, 1e308, 0.0, 40.0, r"out\[0\]\[0\]\.vertex\[0\]\[0\]"),   # finite v, huge horizon: the vertex overflows
])
def test_overflowing_outputs_are_refused(T: float, dT: float, lead: float, gate: float, what: str) -> None:
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    b = a + np.array([600.0, 0.0])
    with pytest.raises(WxaError, match=rf"^{what}: is not finite \(overflow\)"):
        forecast([a], [b], T, dT, lead_s=lead, gate_mps=gate)


@pytest.mark.req("WXA-REQ-031")
def test_lead_minus_dt_with_a_finite_velocity_is_fine() -> None:
    a = circle_ring(0.0, 0.0, 5000.0, 8)
    b = a + np.array([600.0, 0.0])
    out = forecast([a], [b], 60.0, 225.0, n=3, lead_s=-225.0)
    assert out[0][0].tobytes() == b.tobytes()
    assert all(np.all(np.isfinite(r)) for fs in out for r in fs)
