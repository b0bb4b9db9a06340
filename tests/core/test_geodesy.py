"""The local frame (spherical AEQD at the leg's midpoint) against WGS84 geodesics.

Stated bound, for legs up to 1000 km with every point at |lat| <= 70°:
- the leg length L (source–target distance in the local frame, which sets the
  grid spacing and the time per column) is within LEG_BOUND = 0.6 % of the
  WGS84 geodesic distance. Source and target lie on one straight line through
  the projection's centre, where AEQD is exact on the sphere, so what remains
  is sphere against ellipsoid: at most R/M(0°) - 1 = 0.56 % (R = 6371008.8 m
  against the meridian radius of curvature M at the equator);
- between any two points of the leg's grid square (side L, centred on the leg)
  the distance is within PAIR_BOUND = 0.8 %: the AEQD's azimuthal scale
  c/sin(c) adds at most 0.21 % at the square's corners (c <= 707 km / R).
geographiclib is used here only, never by the planner."""

from __future__ import annotations

import math

import numpy as np
from geographiclib.geodesic import Geodesic

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import DEFAULT_SPEC

LEG_BOUND = 0.006
PAIR_BOUND = 0.008
R = DEFAULT_SPEC.earth_radius_m
WGS84 = Geodesic.WGS84


def _legs(count: int, seed: int) -> list[tuple[tuple[float, float], tuple[float, float], float]]:
    """Random legs (source, target, geodesic length) up to 1000 km inside |lat| <= 70°."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        lat1, lon1 = rng.uniform(-70.0, 70.0), rng.uniform(-180.0, 180.0)
        length = float(rng.choice([rng.uniform(1.0e3, 5.0e4), rng.uniform(5.0e4, 1.0e6)]))
        g = WGS84.Direct(lat1, lon1, rng.uniform(0.0, 360.0), length)
        if abs(g["lat2"]) <= 70.0:
            out.append(((lon1, lat1), (g["lon2"], g["lat2"]), length))
    return out


def test_the_analytic_parts_of_the_bound() -> None:
    a, f = WGS84.a, WGS84.f
    e2 = f * (2.0 - f)
    m_equator = a * (1.0 - e2)
    assert R / m_equator - 1.0 < LEG_BOUND
    c = (1.0e6 / math.sqrt(2.0)) / R
    assert (R / m_equator) * (c / math.sin(c)) - 1.0 < PAIR_BOUND


def test_leg_length_error_is_within_the_bound() -> None:
    worst = 0.0
    for src, dst, length in _legs(3000, seed=1):
        aeqd = Aeqd.at_midpoint(src, dst, R)
        local = math.dist(aeqd.forward(*src), aeqd.forward(*dst))
        worst = max(worst, abs(local - length) / length)
    assert worst < LEG_BOUND
    assert worst > 0.004          # the sphere really is not the ellipsoid: the bound is not vacuous


def test_distances_inside_the_grid_square_are_within_the_bound() -> None:
    rng = np.random.default_rng(2)
    worst = 0.0
    for src, dst, _ in _legs(600, seed=3):
        aeqd = Aeqd.at_midpoint(src, dst, R)
        p, q = aeqd.forward(*src), aeqd.forward(*dst)
        leg = LegFrame.between(p, q)
        for _ in range(4):
            a = leg.from_leg(rng.uniform(-0.5, 0.5) * leg.length, rng.uniform(0.0, 1.0) * leg.length)
            b = leg.from_leg(rng.uniform(-0.5, 0.5) * leg.length, rng.uniform(0.0, 1.0) * leg.length)
            la, lb = aeqd.inverse(*a), aeqd.inverse(*b)
            if max(abs(la[1]), abs(lb[1])) > 70.0:
                continue
            s = WGS84.Inverse(la[1], la[0], lb[1], lb[0])["s12"]
            if s < 1.0e3:
                continue
            worst = max(worst, abs(math.dist(a, b) - s) / s)
    assert worst < PAIR_BOUND


def test_round_trip_through_the_frame() -> None:
    for src, dst, _ in _legs(300, seed=4):
        aeqd = Aeqd.at_midpoint(src, dst, R)
        for lon, lat in (src, dst):
            back = aeqd.inverse(*aeqd.forward(lon, lat))
            assert abs(back[1] - lat) < 1e-9
            assert abs((back[0] - lon + 180.0) % 360.0 - 180.0) < 1e-9
