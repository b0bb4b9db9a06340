"""Issue 12: the §4.11 route flown by a JSBSim aircraft (c172x at 100 kt, the
whole 346 km leg: about 15 s of CPU) stays near the plan and out of the cell."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("jsbsim")

from wxavoid.spec.sim.flight_metrics import fly_context                      # noqa: E402
from wxavoid.pywrap.flight_routes import route_context                     # noqa: E402
from wxavoid.spec.sim.autopilot import Gains, wrap_pi                         # noqa: E402
from wxavoid.spec.sim.turns import check_turns, corner_cut                   # noqa: E402

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "thesis_4_11.json"
LAG_MARGIN_M = 100.0       # beyond the fly-by arc's own corner cut: roll-in/roll-out lag
BANK_BOUND_DEG = 30.0      # commanded limit 25°, a few degrees of overshoot allowed


def xte_bound(waypoints, speed_mps: float) -> float:
    """The stated cross-track bound: the corner cut of the route's largest turn at the nominal bank + margin."""
    import numpy as np

    d = np.diff(waypoints, axis=0)
    b = np.arctan2(d[:, 0], d[:, 1])
    worst = max((abs(wrap_pi(float(y - x))) for x, y in zip(b, b[1:])), default=0.0)
    return corner_cut(speed_mps, Gains().nominal_bank_deg, np.degrees(worst)) + LAG_MARGIN_M


@pytest.fixture(scope="module")
def flown():
    ctx = route_context(json.loads(EXAMPLE.read_text()), EXAMPLE.parent)
    flight, m = fly_context(ctx, "c172x")
    return ctx, flight, m


def test_the_4_11_route_is_flown_to_its_end_within_the_bound(flown) -> None:
    ctx, flight, m = flown
    assert m["fly_finished"]
    assert m["fly_max_xte_m"] < xte_bound(ctx.waypoints, flight.speed_mps)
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


def test_fly_cli_on_a_short_local_plan(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """`wxavoid fly` plans a local_m scenario, flies it and writes its metrics (a 60 km leg: a few seconds)."""
    from wxavoid.pywrap.cli import main

    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 60000.0], "speed_kt": 180,
           "forecasts": [[{"x": [-4000.0, 4000.0, 4000.0, -4000.0], "y": [26000.0, 26000.0, 34000.0, 34000.0]}]]}
    src, out = tmp_path / "plan.json", tmp_path / "fly.json"
    src.write_text(json.dumps(doc))
    assert main(["fly", str(src), "--json", str(out)]) == 0
    m = json.loads(out.read_text())
    assert m["fly_finished"] and m["plan_cell_entries"] == 0 and m["fly_cell_entries"] == 0
    assert m["fly_max_xte_m"] < LAG_MARGIN_M + corner_cut(m["fly_speed_kt"] * 1852.0 / 3600.0,
                                                         Gains().nominal_bank_deg, 90.0)
    assert "turns on paper" in capsys.readouterr().out
    src.write_text(json.dumps({"source": [0, 0]}))
    assert main(["fly", str(src)]) == 2
    assert "input" in capsys.readouterr().err
