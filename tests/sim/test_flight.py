"""Issue 12: the §4.11 route flown by a JSBSim aircraft (c172x at 100 kt, the
whole 346 km leg: about 15 s of CPU) stays near the plan and out of the cell."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("jsbsim")

from spec.flight_metrics import fly_context                      # noqa: E402
from spec.flight_routes import route_context                     # noqa: E402
from spec.turns import check_turns                               # noqa: E402

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "thesis_4_11.json"
XTE_BOUND_M = 150.0        # fly-by corner cutting at R ≈ 0.7 km is ~60 m; the rest is roll-in lag
BANK_BOUND_DEG = 30.0      # commanded limit 25°, a few degrees of overshoot allowed


@pytest.fixture(scope="module")
def flown():
    ctx = route_context(json.loads(EXAMPLE.read_text()), EXAMPLE.parent)
    flight, m = fly_context(ctx, "c172x")
    return ctx, flight, m


def test_the_4_11_route_is_flown_to_its_end_within_the_bound(flown) -> None:
    ctx, flight, m = flown
    assert m["fly_finished"]
    assert m["fly_max_xte_m"] < XTE_BOUND_M
    assert m["fly_rms_xte_m"] < m["fly_max_xte_m"]
    assert m["fly_max_bank_deg"] < BANK_BOUND_DEG
    assert abs(flight.altitude_m - flight.altitude_m[0]).max() < 50.0


def test_the_flown_4_11_route_never_enters_the_cell_nor_leaves_the_corridor_more(flown) -> None:
    ctx, _, m = flown
    assert len(ctx.cells) == 1
    assert m["plan_cell_entries"] == 0 and m["fly_cell_entries"] == 0 and m["fly_time_in_weather_s"] == 0.0
    assert not m["fly_worse_corridor"]


def test_the_4_11_grid_turns_are_flyable_on_paper(flown) -> None:
    ctx, flight, _ = flown
    for v in (ctx.scenario_speed_mps, flight.speed_mps):
        c = check_turns(v, 25.0, ctx.spacing_m)
        assert c.flyable_45 and c.flyable_90
