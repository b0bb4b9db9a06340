"""One time rule from scans to route (wxavoid.spec.core.timing, wxavoid.spec.ingest.leg_plan), `plan --scans`,
`replay`, and the judge that measures a flown track against observed scans."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from datetime import datetime, timedelta, timezone
from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

import wxavoid.pywrap
from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.core.timing import Margin, set_of_column, set_windows
from wxavoid.spec.ingest.geojson import CellFeature, collection, dump, iso_utc, polygon_feature
from wxavoid.spec.ingest.leg_plan import Leg, plan_from_scans, weather_plan
from wxavoid.spec.ingest.scans import ObservedScan, nearest_scan, nearest_windows, read_scans, time_in_observed
from tests.support.ingest_data import FIXTURES

T0 = datetime(2018, 8, 24, 18, 30, tzinfo=timezone.utc)
FIX = [str(FIXTURES / f"opera_20180824{t}_crop.h5") for t in ("183000", "184500", "190000")]  # three of the seven
LEG = {"source": [20.8, 51.1], "target": [23.2, 51.1], "speed_kt": 180}


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "wxavoid.pywrap.cli", *args], capture_output=True, text=True, cwd=cwd)


def _py_forecaster(s1, s2, t_s, dt_s, n=3, lead_s=0.0):
    return wxavoid.pywrap.forecast(s1, s2, t_s, dt_s, n=n, lead_s=lead_s, engine="python")


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 64), st.floats(500.0, 50000.0), st.floats(10.0, 300.0), st.integers(1, 3))
def test_every_column_is_judged_by_a_set_valid_at_all_its_etas(cols, d, v, f):
    """The move into column j is flown within [(j-1)d/v, j√2d/v]; the set that judges it
    (min(j, F), WXA-REQ-018) is valid over that whole interval."""
    w = set_windows(cols, d, v, f)
    assert len(w) == min(f, cols)
    for j in range(1, cols + 1):
        a, b = w[set_of_column(j, len(w)) - 1]
        assert a <= (j - 1) * d / v and b >= j * math.sqrt(2.0) * d / v * (1.0 - 1e-12)


@settings(max_examples=40, deadline=None)
@given(st.floats(2700.0, 18520.0))
def test_spacing_is_planned_identically_by_both_engines(spacing):
    doc = {**LEG, "params": {"spacing_m": spacing},
           "forecasts": [[{"lon": [21.9, 22.1, 22.1, 21.9], "lat": [51.0, 51.0, 51.2, 51.2]}]]}
    c, p = wxavoid.pywrap.plan(doc, engine="c"), wxavoid.pywrap.plan(doc, engine="python")
    assert c["path"] == p["path"] and c["cost"] == p["cost"]
    assert c["grid"]["spacing_m"] <= spacing * (1.0 + 1e-12)


def test_spacing_keeps_the_corridor_term():
    """ζc'·|x|/spacing = ζc·|x|/d_corr: a route that only leaves the line costs the same corridor term."""
    from wxavoid.spec.core.scenario import parse_scenario

    base = parse_scenario({**LEG, "forecasts": [[]]}, DEFAULT_SPEC).params
    fine = parse_scenario({**LEG, "forecasts": [[]], "params": {"spacing_m": 5000.0}}, DEFAULT_SPEC).params
    assert fine.d_corr_m == 5000.0
    assert fine.zeta_c / fine.d_corr_m == pytest.approx(base.zeta_c / base.d_corr_m, rel=1e-15)


def _square(lon0: float, lat0: float, side: float, t: datetime, **props) -> CellFeature:
    lon = [lon0, lon0 + side, lon0 + side, lon0]
    lat = [lat0, lat0, lat0 + side, lat0 + side]
    return CellFeature(lon, lat, {"time": iso_utc(t), "max_dbz": 50.0, "area_km2": 100.0, **props})


def test_each_set_holds_the_moving_cell_at_every_eta_it_judges():
    """A square moving east: every weather set holds the cell (as Alg. 7 extrapolates it) at both ends
    of its window, in the strip of the columns it judges."""
    s1 = ObservedScan(T0, (_square(21.6, 51.0, 0.15, T0),), "s1")
    t2 = T0 + timedelta(minutes=15)
    s2 = ObservedScan(t2, (_square(21.7, 51.0, 0.15, t2),), "s2")
    leg = Leg.of(LEG, DEFAULT_SPEC)
    wp = weather_plan(leg, [s1, s2], t2 + timedelta(minutes=5), 10000.0, _py_forecaster, DEFAULT_SPEC)
    vel = 0.1 / 900.0                                   # deg lon per s (a pure translation in lon)
    d, v = wp.grid.spacing_m, leg.speed_mps
    for k, (a, b) in enumerate(wp.windows, start=1):
        cells = [shapely.Polygon([leg.aeqd.forward(x, y) for x, y in zip(c.lon, c.lat)]) for c in wp.sets[k - 1]]
        union = shapely.union_all(cells)
        cols = [k] if k < len(wp.windows) else list(range(k, wp.grid.n))
        for j in cols:
            t0, t1 = wp.age_s + (j - 1) * d / v, wp.age_s + j * math.sqrt(2.0) * d / v
            band = shapely.Polygon([leg.frame.from_leg(x, y) for x, y in
                                    ((-2e5, (j - 1) * d), (2e5, (j - 1) * d), (2e5, j * d), (-2e5, j * d))])
            for t in (t0, t1):
                sq = _square(21.7 + vel * t, 51.0, 0.15, t2)
                moved = shapely.Polygon([leg.aeqd.forward(x, y) for x, y in zip(sq.lon, sq.lat)])
                need = moved.intersection(band).buffer(-1.0)     # 1 m: the lon/lat round trip at the strip's edges
                assert need.is_empty or union.covers(need), (k, j, t)


def test_sets_are_grown_with_lead():
    assert Margin().at(0.0) < Margin().at(600.0) < Margin().at(3600.0)


def test_start_before_the_newest_scan_is_refused(tmp_path):
    r = _cli("plan", str(_leg(tmp_path)), "--scans", *FIX, "--start", "2018-08-24T18:50:00Z", cwd=tmp_path)
    assert r.returncode == 2 and "start" in r.stderr and "Traceback" not in r.stderr


def _leg(tmp: Path) -> Path:
    p = tmp / "leg.json"
    p.write_text(json.dumps(LEG))
    return p


def test_plan_scans_reports_its_time_rule(tmp_path):
    r = _cli("plan", str(_leg(tmp_path)), "--scans", *FIX[:2], "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout)
    w = res["weather"]
    assert w["start"] == "2018-08-24T18:45:00Z" and w["data_age_s"] == 0.0
    assert w["grid"]["n"] == res["grid"]["n"] and w["grid"]["spacing_m"] == res["grid"]["spacing_m"]
    assert [s["set"] for s in w["sets"]] == [1, 2, 3] and w["sets"][-1]["columns"][1] == res["grid"]["n"] - 1
    start = datetime.fromisoformat(w["start"].replace("Z", "+00:00"))
    d, v = res["grid"]["spacing_m"], 180 * 1852.0 / 3600.0
    last = datetime.fromisoformat(w["sets"][-1]["valid_to"].replace("Z", "+00:00"))
    assert (last - start).total_seconds() == pytest.approx((res["grid"]["n"] - 1) * math.sqrt(2.0) * d / v, abs=1e-3)
    codes = {x["code"] for x in res["warnings"]}
    assert ("route_through_weather" in codes) == res["through_weather"]
    assert res["clear"] == (not res["through_weather"] and "weather_near_route" not in codes)


def test_cell_margins_are_flags_that_change_the_sets(tmp_path):
    """--cell-margin-km / --margin-growth-mps reach the sets (bigger cells with bigger margins); a bad
    value is refused with exit 2, naming its flag."""
    def run(*extra):
        r = _cli("plan", str(_leg(tmp_path)), "--scans", *FIX[:2], "--spacing-km", "10", "--quiet", *extra,
                 "--geojson", str(tmp_path / "r.geojson"), cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        doc = json.loads((tmp_path / "r.geojson").read_text())
        return sum(shapely.geometry.shape(f["geometry"]).area for f in doc["features"]
                   if f["geometry"]["type"] == "Polygon")
    assert run("--cell-margin-km", "0", "--margin-growth-mps", "0") < run() < run("--margin-growth-mps", "10")
    bad = _cli("plan", str(_leg(tmp_path)), "--scans", *FIX[:2], "--margin-growth-mps", "-1", cwd=tmp_path)
    assert bad.returncode == 2 and "--margin-growth-mps" in bad.stderr


def test_plan_scans_c_and_python_agree(tmp_path):
    outs = [_cli("plan", str(_leg(tmp_path)), "--scans", *FIX[:2], "--engine", e, "--spacing-km", "10", "--quiet",
                 cwd=tmp_path) for e in ("c", "python")]
    assert all(o.returncode == 0 for o in outs), [o.stderr for o in outs]
    c, p = (json.loads(o.stdout) for o in outs)
    assert c["path"] == p["path"] and c["cost"] == p["cost"] and c["weather"] == p["weather"]


def test_a_route_through_weather_says_so_and_what_spacing_would_help():
    """A wall of cells across the leg with a gap narrower than the thesis's spacing."""
    t = T0
    wall = [_square(22.0, 50.2 + 0.1 * i, 0.08, t) for i in range(8) if i != 4] + \
           [_square(22.0, 50.2 + 0.1 * i, 0.08, t) for i in range(9, 17)]
    scans = [ObservedScan(t, tuple(wall), "wall")]
    leg = Leg.of(LEG, DEFAULT_SPEC)
    res, wp = plan_from_scans(leg, scans, t, 18520.0, _py_forecaster, lambda d: wxavoid.pywrap.plan(d, engine="python"),
                              DEFAULT_SPEC)
    codes = {w["code"]: w["message"] for w in res["warnings"]}
    assert "no_motion" in codes
    if res["through_weather"]:
        assert "route_through_weather" in codes and "spacing" in codes["route_through_weather"]


def test_judge_counts_seconds_inside_observed_cells():
    """A track at 100 m/s straight through a 0.2° square (about 13.9 km at 51°N in lon) for ~139 s."""
    sq = _square(22.0, 51.0, 0.2, T0)
    scans = [ObservedScan(T0, (sq,), "a")]
    lon = np.linspace(21.5, 22.7, 2)
    leg_m = Leg.of({"source": [21.5, 51.1], "target": [22.7, 51.1]}, DEFAULT_SPEC).frame.length
    track = np.column_stack([lon, [51.1, 51.1], [0.0, leg_m / 100.0]])
    e = time_in_observed(track, T0, scans, step_s=1.0)
    inside = 0.2 / 1.2 * leg_m / 100.0
    assert abs(e.time_in_weather_s - inside) <= 2.0 and len(e.entries) == 1


def test_nearest_windows_agree_with_nearest_scan():
    scans = [ObservedScan(T0 + timedelta(minutes=15 * i), (), str(i)) for i in range(4)]
    start = T0 + timedelta(minutes=20)
    wins = nearest_windows(scans, start)
    for s in np.arange(-3000.0, 3000.0, 37.5):
        when = start + timedelta(seconds=float(s))
        i = next(k for k, (a, b) in enumerate(wins) if a <= s < b)
        assert scans[i] is nearest_scan(scans, when)


def test_replay_flies_through_the_scans_on_both_engines(tmp_path):
    leg = _leg(tmp_path)
    outs = []
    for e in ("c", "python"):
        out = tmp_path / f"r_{e}.json"
        r = _cli("replay", str(leg), "--scans", *FIX, "--start", "2018-08-24T18:45:00Z", "--spacing-km", "12",
                 "--engine", e, "--quiet", "--json", str(out), cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        outs.append(json.loads(out.read_text()))
    c, p = outs
    assert c["flown"] == p["flown"]
    t = [row[2] for row in c["flown"]]
    assert t[0] == 0.0 and all(b > a for a, b in zip(t, t[1:]))
    assert c["time_in_weather_s"] >= 0.0 and c["judged"]["time_in_weather_s"] >= 0.0
    assert c["flown"][-1][:2] == pytest.approx(LEG["target"], abs=1e-6)


def test_read_scans_sorts_by_time_and_refuses_twins():
    scans = read_scans(FIX[::-1], None)
    assert [s.time for s in scans] == sorted(s.time for s in scans)
    with pytest.raises(ValueError, match="same time"):
        read_scans([FIX[0], FIX[0]], None)


def test_geojson_scans_plan_like_radar_scans(tmp_path):
    radar = read_scans(FIX[:2], None)
    paths = []
    for s in radar:
        p = tmp_path / f"{s.time:%H%M}.geojson"
        dump(collection([polygon_feature(c.lon, c.lat, c.props) for c in s.cells]), p)
        paths.append(str(p))
    a = _cli("plan", str(_leg(tmp_path)), "--scans", *FIX[:2], "--quiet", cwd=tmp_path)
    b = _cli("plan", str(_leg(tmp_path)), "--scans", *paths, "--quiet", cwd=tmp_path)
    assert a.returncode == b.returncode == 0, (a.stderr, b.stderr)
    ra, rb = json.loads(a.stdout), json.loads(b.stdout)
    assert ra["grid"] == rb["grid"] and ra["path"] == rb["path"]


def _plan_one_cell(lat: float) -> dict:
    scans = [ObservedScan(T0, (_square(22.0, lat, 0.08, T0),), "one cell")]
    res, _ = plan_from_scans(Leg.of(LEG, DEFAULT_SPEC), scans, T0, None, _py_forecaster,
                             lambda d: wxavoid.pywrap.plan(d, engine="python"), DEFAULT_SPEC)
    return res


def test_a_route_near_forecast_weather_is_not_called_clear():
    """A cell 13 km beside the leg, reached ~15 min after the data: the route misses its grown set, but
    by less than the clearance at that lead (wxavoid.spec.core.timing.clearance_m), so it is not called clear;
    the same cell 67 km away leaves the route clear."""
    near = _plan_one_cell(51.1 + 0.12)
    codes = [w["code"] for w in near["warnings"]]
    assert not near["through_weather"] and "weather_near_route" in codes and near["clear"] is False
    c = near["weather"]["clearance"]
    assert c["distance_m"] < c["clearance_m"] and 0.0 < c["t_s"] < 3600.0
    far = _plan_one_cell(51.1 + 0.6)
    assert far["clear"] is True and far["weather"]["clearance"] is None
    assert "weather_near_route" not in [w["code"] for w in far["warnings"]]


def test_on_the_fixture_sequence_routes_beat_the_straight_leg_and_clear_means_clear():
    """The study's criteria on the cropped OPERA sequence (18:15-19:45, a leg not used to choose any
    constant): judged against the scans observed later, the one-shot plans and the closed loop spend
    at most half the straight legs' time in observed >= 40 dBZ weather, and a one-shot route that says
    clear spends at most 60 s in it in its first 30 min."""
    from studies.real_weather import SPEED_KT, Case, evaluate

    files = sorted(str(p) for p in FIXTURES.glob("opera_20180824*_crop.h5"))
    assert len(files) == 7
    rows = [evaluate(Case(f"fixture {t}", tuple(LEG["source"]), tuple(LEG["target"]), t), files, loop=True)
            for t in ("1830", "1845", "1900")]
    assert LEG["speed_kt"] == SPEED_KT
    straight = sum(r["straight"] for r in rows)
    assert straight > 0.0
    assert sum(r["one_shot"] for r in rows) <= 0.5 * straight
    assert sum(r["closed_loop"] for r in rows) <= 0.5 * straight
    assert all(r["one_shot_30min"] <= 60.0 for r in rows if r["one_shot_says_clear"])
