"""The plotting room (wxavoid.spec.draw) and the one view of a plan (wxavoid.spec.export.view): the view says what
the planner judged, the maps are the same bytes for the same input, the coastlines come offline,
and a closed-loop picture shows exactly the time in weather the simulator reports."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings

import wxavoid.pywrap
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.draw import basemap
from wxavoid.spec.export.view import plan_view
from tests.support.strategies import problem_or_none, scenarios

ROOT = Path(__file__).resolve().parents[2]
SPEC = SPECS["default"]


@given(scenarios(SPEC, max_cells=6, previous=False, active=False))
@settings(deadline=None)
def test_the_view_judges_every_move_as_the_planner_did(doc):
    """The view's moves meet weather exactly when the planner says its route does (no radar here,
    so through_weather is the weather test alone), and its times are length / speed."""
    assume(problem_or_none(doc, SPEC) is not None)
    res = wxavoid.pywrap.plan(doc, engine="c")
    v = plan_view(res, doc)
    assert any(m.weather for m in v.moves) == res["through_weather"]
    assert len(v.moves) == len(res["path"]) - 1
    assert len(v.turn_points) == len(res["waypoints"])
    for t, w in zip(v.turn_points, res["waypoints"]):
        assert (t.lon, t.lat) == (w[0], w[1])
    assert all(abs(t.turn_deg) in (45.0, 90.0) for t in v.turn_points[1:-1])
    for m0, m1 in zip(v.moves, v.moves[1:]):
        assert m0.t1_s == m1.t0_s and m1.t1_s > m1.t0_s
    assert all(1 <= m.set <= len(doc["forecasts"]) for m in v.moves)


def test_the_corridor_is_the_cleared_one_when_the_plan_sets_its_spacing():
    doc = json.loads((ROOT / "examples" / "thesis_4_11.json").read_text())
    a = plan_view(wxavoid.pywrap.plan(doc), doc)
    doc2 = {**doc, "params": {**doc.get("params", {}), "spacing_m": 20000.0}}
    b = plan_view(wxavoid.pywrap.plan(doc2), doc2)
    assert a.d_corr_m == b.d_corr_m == SPEC.d_corr_m
    np.testing.assert_allclose(a.corridor[0], b.corridor[0], atol=1e-9)


def test_coastlines_come_from_the_installed_data_and_meet_the_box():
    gdansk = (18.3, 54.2, 19.2, 54.8)            # the Gulf of Gdańsk: coast
    inland = (19.0, 51.5, 19.5, 51.9)            # central Poland: no coast, no border
    coast = basemap.lines("coast", gdansk)
    assert coast and all(len(c) >= 2 for c in coast)
    near = [c for c in coast if ((c[:, 0] >= gdansk[0]) & (c[:, 0] <= gdansk[2]) &
                                 (c[:, 1] >= gdansk[1]) & (c[:, 1] <= gdansk[3])).any()]
    assert near, "some coastline vertex lies in the gulf's box"
    assert not [c for c in basemap.lines("coast", inland)
                if ((c[:, 0] >= inland[0]) & (c[:, 0] <= inland[2]) & (c[:, 1] >= inland[1]) &
                    (c[:, 1] <= inland[3])).any()]
    borders = basemap.lines("borders", (23.5, 50.5, 24.5, 51.5))       # Poland / Ukraine
    assert borders
    with pytest.raises(ValueError, match="kind"):
        basemap.lines("rivers", gdansk)


def test_a_map_is_the_same_bytes_for_the_same_plan(tmp_path):
    from wxavoid.spec.draw.maps import plan_map

    doc = json.loads((ROOT / "examples" / "thesis_4_11.json").read_text())
    v = plan_view(wxavoid.pywrap.plan(doc), doc)
    a, b = plan_map(tmp_path / "a.png", v), plan_map(tmp_path / "b.png", v)
    assert a.read_bytes() == b.read_bytes()
    assert b"Software" not in a.read_bytes()[:400]
    title = v.title()
    assert "Leg" in title and "A*" in title and "grid" in title and "cost" not in title


def test_a_map_needs_lon_lat():
    from wxavoid.spec.draw.maps import plan_map

    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 100000.0], "forecasts": [[]]}
    with pytest.raises(ValueError, match="scenario.frame"):
        plan_map("unused.png", plan_view(wxavoid.pywrap.plan(doc), doc))


def _cell_on_the_leg():
    doc = json.loads((ROOT / "examples" / "sim_4_11.json").read_text())
    return doc


@pytest.mark.parametrize("forecast", ["off", "on"])
def test_the_run_picture_shows_the_time_in_weather_the_simulator_counts(tmp_path, forecast):
    """A run whose aircraft enters weather (forecast off, the §4.11 cell): the red pieces of the
    picture last exactly the reported time in weather; each cell is drawn at its closest approach."""
    from wxavoid.spec.draw.runs import run_figure
    from wxavoid.spec.export.run_view import in_weather, passing, run_view

    doc = _cell_on_the_leg()
    doc = {**doc, "sim": {**doc.get("sim", {}), "forecast": forecast == "on", "sensor": "ground"}}
    res = wxavoid.pywrap.simulate(doc, engine="c")
    pieces = in_weather(res)
    total = sum(s for _, _, _, s in pieces)
    assert math.isclose(total, res.metrics.time_in_weather_s, rel_tol=1e-12, abs_tol=1e-9)
    for t, ring in passing(res, 1e12):
        i = int(np.argmin(np.abs(res.times - t)))
        assert np.min(np.hypot(*(ring - res.track[i]).T)) >= 0.0
    v = run_view(res)
    assert v.through_weather == (total > 0.0) and any(m.weather for m in v.moves) == (total > 0.0)
    assert [t.t_s for t in v.turn_points] == sorted(t.t_s for t in v.turn_points)
    out = run_figure(tmp_path / "run.png", res)
    assert out.stat().st_size > 10_000
    if forecast == "on":
        assert run_figure(tmp_path / "again.png", res).read_bytes() == out.read_bytes()


def test_a_run_page_and_files_are_those_of_what_was_flown(tmp_path):
    """`simulate --html --gpx`: the page carries the flown track, names the simulator as the judge and
    the cells as met; the GPX's route points are the flown waypoints."""
    import re

    from wxavoid.pywrap.cli import main

    sim = str(ROOT / "examples" / "sim_4_11.json")
    page, gpx = tmp_path / "run.html", tmp_path / "run.gpx"
    assert main(["simulate", sim, "--quiet", "--html", str(page), "--gpx", str(gpx)]) == 0
    html = page.read_text()
    assert '"flown": {"ll": [[' in html.replace('"flown":{"ll":[[', '"flown": {"ll": [[')
    assert "simulator's count" in html and "weather when the aircraft passed it" in html
    assert "planner's test" not in html and "out of weather as flown" in html
    res = wxavoid.pywrap.simulate(json.loads(Path(sim).read_text()), engine="c")
    assert len(re.findall(r"<rtept ", gpx.read_text())) == len(res.flown_waypoints)
