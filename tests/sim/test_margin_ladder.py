"""The closed loop's margin ladder (wxavoid.spec.core.timing.Margin.ladder, docs/design.md, Margin): a replan
through weather at the full margin is made again with smaller margins, and takes the first clear route."""

from __future__ import annotations

import copy

import pytest

from wxavoid.pywrap import simulate
from wxavoid.spec.core import timing
from wxavoid.spec.core.timing import Margin
from wxavoid.spec.sim.scenario import parse_sim_scenario

# Two stationary cells that close the whole grid (±L/2 across the track) but for a 0.06° (6.7 km)
# gap on the track, 54 km ahead (~580 s at 180 kt): grown by 0.5 km + 5 m/s x lead the gap is shut
# from the start, at half the growth it is open.
WALL = {
    "source": [10.0, 50.0], "target": [11.4, 50.0], "speed_kt": 180, "params": {"spacing_m": 2000.0},
    "weather": [{"name": "north", "lon": [10.75, 10.95, 10.95, 10.75], "lat": [50.03, 50.03, 50.7, 50.7]},
                {"name": "south", "lon": [10.75, 10.95, 10.95, 10.75], "lat": [49.3, 49.3, 49.97, 49.97]}],
    "sim": {"sensor": "truth", "forecast": True, "sweep": True, "n_intent": 1,
            "margin_m": 500.0, "margin_growth_mps": 5.0},
}


def _run(doc: dict, engine: str = "c"):
    return simulate(parse_sim_scenario(copy.deepcopy(doc)), engine=engine)


@pytest.fixture(scope="module")
def runs():
    """The WALL run on each engine (a few seconds each: the sets are made in numpy)."""
    return {e: _run(WALL, e) for e in ("c", "python")}


def test_ladder_is_widest_first_keeps_the_base_and_leaves_out_repeats():
    m = Margin(2000.0, 5.0)
    assert m.ladder() == (m, Margin(2000.0, 2.5), Margin(2000.0, 0.0))
    assert Margin(2000.0, 0.0).ladder() == (Margin(2000.0, 0.0),)
    assert all(a.at(600.0) > b.at(600.0) for a, b in zip(m.ladder(), m.ladder()[1:]))


@pytest.mark.parametrize("engine", ["c", "python"])
def test_a_replan_shut_out_at_the_full_margin_flies_the_gap_at_a_smaller_one(runs, engine):
    res = runs[engine]
    full = Margin(500.0, 5.0)
    ladder = full.ladder()
    assert res.summary["time_in_weather_s"] == 0.0
    assert res.summary["plans_margin_reduced"] > 0
    for p in res.plans:
        assert p.margin in ladder
        # the ladder stops at the first clear route: a margin before the last was clear
        assert p.margin == ladder[-1] or not p.through_weather
    assert res.summary["plans_margin_reduced"] == sum(1 for p in res.plans if p.margin != full)
    assert res.summary["plans_through_weather"] == sum(1 for p in res.plans if p.through_weather)


def test_without_the_ladder_the_same_run_plans_through_its_weather(runs, monkeypatch):
    """The contrast: the full margin alone shuts the gap, so the early plans cross the grown cells."""
    with_ladder = runs["c"].summary
    monkeypatch.setattr(timing, "MARGIN_LADDER", (1.0,))
    without = _run(WALL).summary
    assert without["plans_margin_reduced"] == 0
    assert without["plans_through_weather"] > with_ladder["plans_through_weather"]


def test_c_and_python_fly_the_same_ladder(runs):
    c, p = runs["c"], runs["python"]
    assert [q.margin for q in c.plans] == [q.margin for q in p.plans]
    assert (c.track == p.track).all()
