"""Issue 12: the turn check on paper (wxavoid.spec.sim.turns) and the fly-by guidance geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wxavoid.spec.sim.autopilot import FlyBy, Gains
from wxavoid.spec.sim.turns import G0, anticipation, check_turns, turn_radius

KT = 1852.0 / 3600.0


def test_radius_is_v_squared_over_g_tan_bank() -> None:
    v = 180.0 * KT
    for bank in (15.0, 25.0, 30.0):
        r = turn_radius(v, bank)
        # centripetal acceleration of the turn equals the lift's horizontal share
        assert math.isclose(v * v / r, G0 * math.tan(math.radians(bank)), rel_tol=1e-12)
    assert turn_radius(2.0 * v, 25.0) == pytest.approx(4.0 * turn_radius(v, 25.0))


def test_anticipation_is_the_tangent_length_of_the_arc() -> None:
    v, bank = 180.0 * KT, 25.0
    r = turn_radius(v, bank)
    assert anticipation(v, bank, 0.0) == 0.0
    assert anticipation(v, bank, 90.0) == pytest.approx(r)          # a quarter circle: tangent = radius
    a45 = anticipation(v, bank, 45.0)
    # the arc of 45° between the two tangent points is shorter than the two tangent legs
    assert r * math.radians(45.0) < 2.0 * a45


def test_flyable_threshold_is_half_the_spacing() -> None:
    v, bank = 180.0 * KT, 25.0
    need = 2.0 * anticipation(v, bank, 45.0)
    assert not check_turns(v, bank, need * 0.999).flyable_45
    assert check_turns(v, bank, need * 1.001).flyable_45
    c = check_turns(v, bank, 17276.0)
    assert c.min_spacing_45_m == pytest.approx(need) and c.min_spacing_90_m > c.min_spacing_45_m
    assert c.flyable_45 == (c.anticipation_45_m < c.spacing_m / 2.0)
    assert "flyable" in c.text()


@pytest.mark.parametrize("call,field", [(lambda: turn_radius(0.0, 25.0), "speed_mps"),
                                        (lambda: turn_radius(90.0, 90.0), "bank_deg"),
                                        (lambda: anticipation(90.0, 25.0, 180.0), "turn_deg"),
                                        (lambda: check_turns(90.0, 25.0, -1.0), "spacing_m"),
                                        (lambda: Gains(nominal_bank_deg=30.0), "bank_limit_deg")])
def test_bad_values_name_the_field(call, field) -> None:
    with pytest.raises(ValueError, match=field):
        call()


def test_fly_by_switches_at_the_anticipation_distance() -> None:
    wp = np.array([[0.0, 0.0], [0.0, 10000.0], [10000.0, 20000.0]])      # north, then a 45° turn right
    g = Gains()
    route = FlyBy(wp, 50.0, g)
    a = anticipation(50.0, g.nominal_bank_deg, 45.0)
    xte, done = route.update((0.0, 10000.0 - a - 1.0))
    assert route.i == 0 and xte == pytest.approx(0.0) and not done
    route.update((0.0, 10000.0 - a + 1.0))
    assert route.i == 1
    # right of the route -> steer left (bank < 0), left of it -> right; never past the bank limit
    on_course = route.bearing[1]
    assert route.bank_command(+500.0, on_course) < 0.0 < route.bank_command(-500.0, on_course)
    assert abs(route.bank_command(0.0, on_course + 1.0)) == pytest.approx(math.radians(g.bank_limit_deg))
    assert route.update((20000.0, 30000.0))[1]                             # beyond the last waypoint: done


def test_corner_cut_is_the_arcs_distance_from_the_route() -> None:
    from wxavoid.spec.sim.flight_metrics import cross_track
    from wxavoid.spec.sim.turns import corner_cut

    v, bank = 100.0 * KT, 20.0
    r = turn_radius(v, bank)
    for turn in (45.0, 90.0):
        a = anticipation(v, bank, turn)
        t = math.radians(turn)
        route = np.array([[0.0, -10000.0], [0.0, 0.0], [10000.0 * math.sin(t), 10000.0 * math.cos(t)]])
        # the fly-by arc: tangent to the first leg at (0, -a), centre to its right
        ang = np.linspace(0.0, t, 2001)
        arc = np.column_stack([r - r * np.cos(ang), -a + r * np.sin(ang)])
        assert cross_track(arc, route).max() == pytest.approx(corner_cut(v, bank, turn), rel=1e-5)
