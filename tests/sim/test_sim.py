"""The closed loop: guidance, metrics, intent, engines, and the thesis's
qualitative results (§4.4–§4.7, §4.11) asserted on the metrics."""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon
from shapely.ops import unary_union

from wxavoid.spec.core.params import KT_TO_MPS
from wxavoid.spec.core.timing import move_window
from wxavoid.pywrap import simulate
from wxavoid.spec.sim.loop import pursuit_step, wrap_pi
from wxavoid.spec.sim.scenario import load_sim_scenario, parse_sim_scenario
from wxavoid.spec.sim.weather import snapshot
from wxavoid.spec.geometry import circle_ring, segment_interval
from studies import campaign_4_11 as c411
from tests.support.layouts import layout

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
DEEP = os.environ.get("HYPOTHESIS_PROFILE") == "deep"
LOOP_EXAMPLES = 2000 if DEEP else 150      # closed-loop properties: ~20 ms per example and engine
CAMPAIGN_RUNS = 1000 if DEEP else 100


def run(doc: dict, engine: str = "c", **sim) -> dict:
    d = copy.deepcopy(doc)
    d.setdefault("sim", {}).update(sim)
    return simulate(parse_sim_scenario(d), engine=engine).summary


def example(name: str) -> dict:
    return json.loads((EXAMPLES / name).read_text())


# ---------------------------------------------------------------- guidance and metrics


@pytest.mark.parametrize("K", [3.0, 8.0])
def test_pure_pursuit_follows_eq_5(K: float) -> None:
    """sin(δ)/sin(δ0) = (r/r0)^(K-1) (eq. 5), up to the discretisation, for a small step."""
    wp, pos, gamma = (50000.0, 0.0), (0.0, 0.0), math.radians(60.0)
    delta0, r0 = math.radians(60.0), 50000.0
    errs = []
    while math.dist(pos, wp) > 10000.0:
        pos, gamma = pursuit_step(pos, gamma, wp, 92.6, 0.5, K)
        delta = wrap_pi(gamma - math.atan2(wp[1] - pos[1], wp[0] - pos[0]))
        errs.append(abs(delta))
        want = math.sin(delta0) * (math.dist(pos, wp) / r0) ** (K - 1.0)
        assert math.sin(delta) == pytest.approx(want, rel=0.05, abs=2e-3)
    assert all(b <= a for a, b in zip(errs, errs[1:]))


def test_straight_flight_through_a_static_cell_is_measured_exactly() -> None:
    """Time in weather = chord / v, one entry, no corridor violation."""
    r, off = 20000.0, 6000.0
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 300000.0], "speed_kt": 180,
           "params": {"w_obstacle": 2.0, "zeta_c": 100.0},   # cheap weather, dear corridor: fly straight through
           "weather": [{"x": list(circle_ring(off, 150000.0, r, 48)[:, 0]),
                        "y": list(circle_ring(off, 150000.0, r, 48)[:, 1])}]}
    s = run(doc, sensor="truth", forecast=False)
    assert s["heading_changes"] == 0 and s["max_corridor_violation_m"] == 0.0
    ring = circle_ring(off, 150000.0, r, 48)
    lo, hi = segment_interval((0.0, 0.0), (0.0, 300000.0), ring)
    assert s["cell_entries"] == 1
    assert s["time_in_weather_s"] == pytest.approx((hi - lo) * 300000.0 / (180 * KT_TO_MPS), rel=1e-9)
    assert s["path_ratio"] == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("name", ["sim_4_11.json", "thesis_4_11.json", "sim_4_6_cells.json"])
def test_corridor_violation_matches_the_waypoints_offset(name: str) -> None:
    """Waypoints m rows off the leg violate the corridor by m·d - d_corr, give or
    take the guidance's distance from the plan (fly-by corners)."""
    s = run(example(name), forecast=True)
    d, d_corr = s["grid"]["spacing_m"], 10.0 * 1852.0
    mid = (s["grid"]["n"] - 1) // 2
    rows = max(abs(e["node"][1] - mid) for e in s["intent"])
    assert rows >= 1 and s["path_ratio"] > 1.0 and s["heading_changes"] >= 2
    want = max(0.0, rows * d - d_corr)
    assert abs(s["max_corridor_violation_m"] - want) <= s["max_track_error_m"] + 1e-6
    assert (s["corridor_violation_m2"] > 0.0) == (s["max_corridor_violation_m"] > 0.0)


def test_the_planner_gets_forecasts_for_the_times_it_assumes() -> None:
    """Truth data, rigid motion. Sweep on (wxavoid.spec.sim.sets): for every column j ahead of a plan's
    active node, the set that judges it, min(j, F), holds the true cell's part in column j's strip
    at every moment of the window in which the move into column j can be flown. Sweep off: set k
    is the true cell at start + kΔT."""
    doc = example("sim_4_6_cells.json")
    for sweep in (True, False):
        res = simulate(parse_sim_scenario({**doc, "sim": {"sensor": "truth", "forecast": True, "sweep": sweep}}))
        d, dt, n = res.grid["spacing_m"], res.grid["dt_s"], res.grid["n"]
        checked = 0
        for p in res.plans[::3]:
            t0 = p.t_s + p.eta_start_s
            if not sweep:
                assert len(p.weather_sets) == 3
                for k, cells in enumerate(p.weather_sets, start=1):
                    for ring in snapshot(res.scenario.cells, t0 + k * dt):
                        assert any(c.shape == ring.shape and np.allclose(c, ring, atol=1e-6) for c in cells)
                continue
            c0 = p.start.node[0]
            f = len(p.weather_sets)
            assert f == min(3, n - 1 - c0)
            for j in range(1, n - c0):
                held = unary_union([Polygon(c) for c in p.weather_sets[min(j, f) - 1]]).buffer(1.0)
                w0, w1 = move_window(j, j, d, res.scenario.speed_mps)
                band = Polygon([res.leg.from_leg(x, y) for x, y in
                                ((-1e6, (c0 + j - 1) * d), (1e6, (c0 + j - 1) * d), (1e6, (c0 + j) * d), (-1e6, (c0 + j) * d))])
                for frac in (0.0, 0.5, 1.0):
                    for ring in snapshot(res.scenario.cells, t0 + w0 + frac * (w1 - w0)):
                        part = Polygon(ring).intersection(band)
                        if part.area > 1.0:
                            checked += 1
                            assert held.contains(part), (j, frac)
        assert sweep is False or checked >= 10


def test_the_ground_service_forecasts_from_two_distinct_snapshots() -> None:
    """Issue 15: each ground scan carries the snapshot issued one period before it (Alg. 7 needs two
    distinct observations), and the forecast moves the cells (the cell moves at 50 km/h)."""
    res = simulate(parse_sim_scenario(example("sim_4_11.json")).with_config(sensor="ground", forecast=True,
                                                                             sweep=False))
    for p in res.plans:
        assert p.scan.data_time_s == 900.0 * math.floor(p.t_s / 900.0)
        assert p.scan.earlier is not None and p.scan.earlier.data_time_s == p.scan.data_time_s - 900.0
        for cells in p.weather_sets:
            assert len(cells) == len(p.scan.cells) == 1
            assert Polygon(cells[0]).intersection(Polygon(p.scan.cells[0])).area < Polygon(cells[0]).area


# ---------------------------------------------------------------- random closed loops


@st.composite
def scenarios(draw) -> dict:
    length = draw(st.floats(1.2e5, 3.5e5))
    bearing = draw(st.floats(0.0, 2.0 * math.pi))
    ux, uy = math.sin(bearing), math.cos(bearing)
    speed_kt = draw(st.floats(100.0, 300.0))
    v = speed_kt * KT_TO_MPS
    cells = []
    for _ in range(draw(st.integers(0, 4))):
        along = draw(st.floats(0.2, 0.9)) * length
        lateral = draw(st.floats(-3.0e4, 3.0e4))
        r = draw(st.floats(5.0e3, 2.5e4))
        k = draw(st.integers(5, 12))
        speed = draw(st.floats(0.0, 25.0))
        head = draw(st.floats(0.0, 2.0 * math.pi))
        cx, cy = along * ux + lateral * uy, along * uy - lateral * ux
        ring = circle_ring(cx, cy, r, k)
        cell = {"x": list(ring[:, 0]), "y": list(ring[:, 1]),
                "velocity_kmh": [3.6 * speed * math.cos(head), 3.6 * speed * math.sin(head)],
                "at_s": along / v}
        if draw(st.booleans()):
            cell["t_on_s"] = draw(st.floats(-100.0, 0.8 * length / v))
        cells.append(cell)
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [length * ux, length * uy], "speed_kt": speed_kt,
            "weather": cells,
            "sim": {"sensor": draw(st.sampled_from(["truth", "ground", "radar", "radar+ground"])), "forecast": draw(st.booleans()),
                    "n_intent": draw(st.integers(1, 4)), "radar_rule": draw(st.booleans())}}


@settings(max_examples=LOOP_EXAMPLES)
@given(scenarios())
def test_c_and_python_engines_fly_the_same_trajectory(doc: dict) -> None:
    scn = parse_sim_scenario(doc)
    a, b = simulate(scn, engine="c"), simulate(scn, engine="python")
    assert np.array_equal(a.track, b.track) and np.array_equal(a.times, b.times)
    assert [p.path_nodes for p in a.plans] == [p.path_nodes for p in b.plans]
    sa, sb = dict(a.summary), dict(b.summary)
    for s in (sa, sb):
        s.pop("engine"), s.pop("plan_time_s")
    assert sa == sb


@settings(max_examples=LOOP_EXAMPLES)
@given(scenarios())
def test_frozen_waypoints_are_flown_as_reported(doc: dict) -> None:
    """§3.6: a reported waypoint is never changed, and the aircraft flies them in order."""
    res = simulate(parse_sim_scenario(doc), engine="c")
    s = res.summary
    n = doc["sim"]["n_intent"]
    assert s["status"] == "arrived"
    assert [w.node for w in res.flown_waypoints[1:]] == [e.waypoint.node for e in res.intent]
    assert all(e.reached_at_s is not None and e.reached_at_s >= e.frozen_at_s for e in res.intent)
    cols = [w.node[0] for w in res.flown_waypoints]
    assert cols == list(range(len(cols)))
    # after the first plan, each new waypoint is reported with the N_intent - 1 frozen ones before it
    d = res.grid["spacing_m"]
    v = res.scenario.speed_mps
    for e in res.intent:
        if e.frozen_at_s > 0.0:
            assert e.reported_ahead_s >= (n - 1) * d / v + d / v - 2.0 * res.step_s - 1e-6
    assert 0.0 <= s["time_in_weather_s"] <= s["flight_time_s"]
    assert s["path_length_m"] >= s["direct_leg_m"] * (1.0 - 1e-9)


def test_examples_fly_identically_with_both_engines() -> None:
    for name in ("sim_4_11.json", "sim_4_6_cells.json", "sim_4_4_2_radar.json", "sim_4_4_1_ground.json"):
        scn = load_sim_scenario(EXAMPLES / name)
        a, b = simulate(scn, engine="c"), simulate(scn, engine="python")
        assert np.array_equal(a.track, b.track), name


@pytest.mark.parametrize("engine", ["c", "python"])
def test_cells_below_a_wmin_are_flown_through(engine: str) -> None:
    """Weather filtering (§3.1): a cell smaller than A_Wmin is ignored by the planner."""
    doc = example("thesis_4_11.json")
    area = Polygon(parse_sim_scenario(doc).cells[0].ring).area
    kept = run(doc, engine, forecast=False)
    doc["params"] = {"a_wmin_m2": 1.01 * area}
    ignored = run(doc, engine, forecast=False)
    assert kept["cell_entries"] == 0 and kept["path_ratio"] > 1.0
    assert ignored["cell_entries"] == 1 and ignored["path_ratio"] == pytest.approx(1.0, abs=1e-12)


# ---------------------------------------------------------------- §4.4 weather data


def test_4_4_1_a_cell_appearing_between_ground_snapshots_catches_the_aircraft() -> None:
    doc = example("sim_4_4_1_ground.json")
    ground = simulate(parse_sim_scenario(doc))
    (cell,) = ground.scenario.cells
    assert ground.summary["cell_entries"] >= 1
    first = ground.metrics.entries[0].t_s
    issue = 900.0 * math.ceil(cell.t_on_s / 900.0)          # the first snapshot that shows the cell
    assert first < issue                                    # entered before the service could show it ...
    k = int(np.searchsorted(ground.times, issue))
    assert segment_interval(ground.track[k], ground.track[k], cell.ring) is not None   # ... and inside then
    for sensor in ("truth", "radar", "radar+ground"):       # real-time data avoid it
        assert run(doc, sensor=sensor)["cell_entries"] == 0


def test_4_4_2_the_half_plane_rule_keeps_waypoints_where_the_radar_sees() -> None:
    doc = example("sim_4_4_2_radar.json")
    off = run(doc, radar_rule=False)
    on = run(doc, radar_rule=True)
    assert off["blind_waypoints"] >= 1 and off["time_in_weather_s"] > 0.0
    assert on["blind_waypoints"] == 0 and on["time_in_weather_s"] == 0.0


@pytest.mark.parametrize("seed", range(8))
def test_4_4_2_the_rule_prevents_blind_waypoints_on_other_layouts(seed: int) -> None:
    doc = layout(seed)
    assert run(doc, sensor="radar", forecast=False, radar_rule=True)["blind_waypoints"] == 0
    assert run(doc, sensor="radar", forecast=False, radar_rule=False)["blind_waypoints"] >= 1


# ---------------------------------------------------------------- §4.5 forecasting


def test_4_5_one_cell_moving_nw_entered_without_forecast_avoided_with_it() -> None:
    doc = example("sim_4_11.json")          # the §4.11 cell, moving NW at 50 km/h
    assert doc["weather"][0]["velocity_kmh"] == pytest.approx([-50 / math.sqrt(2), 50 / math.sqrt(2)])
    assert run(doc, forecast=False)["cell_entries"] >= 1
    assert run(doc, forecast=True)["cell_entries"] == 0


def test_4_5_several_moving_cells_likewise() -> None:
    doc = example("sim_4_6_cells.json")
    assert len(doc["weather"]) >= 3
    assert run(doc, forecast=False)["cell_entries"] >= 1
    on = run(doc, forecast=True)
    assert on["cell_entries"] == 0 and on["time_in_weather_s"] == 0.0


# ---------------------------------------------------------------- §4.6 / §4.7 intent


def weather_times(doc: dict, forecast: bool) -> list[float]:
    return [run(doc, forecast=forecast, n_intent=n)["time_in_weather_s"] for n in (1, 2, 3, 4)]


def test_4_6_longer_intent_does_not_reduce_weather_time_and_forecasts_reduce_it() -> None:
    doc = example("sim_4_6_cells.json")
    off, on = weather_times(doc, False), weather_times(doc, True)
    assert all(a <= b for a, b in zip(off, off[1:])), off
    assert off[-1] > off[0]
    assert all(f <= o for f, o in zip(on, off)) and sum(on) < sum(off), (on, off)


def test_4_6_over_many_layouts_the_mean_weather_time_grows_with_intent() -> None:
    off = np.array([weather_times(layout(seed), False) for seed in range(100, 120)])
    on = np.array([weather_times(layout(seed), True) for seed in range(100, 120)])
    mean = off.mean(axis=0)
    assert all(a < b for a, b in zip(mean, mean[1:])), mean
    assert np.all(on <= off + 1e-9) and on.sum() < off.sum()


# ---------------------------------------------------------------- §4.11


def test_4_11_example_is_the_campaign_scenario() -> None:
    doc, want = example("sim_4_11.json"), c411.scenario(315.0)
    assert [doc[k] for k in ("source", "target", "speed_kt", "sim")] == [want[k] for k in ("source", "target", "speed_kt", "sim")]
    (got,), (cell,) = doc["weather"], want["weather"]
    assert got["circle"] == cell["circle"]
    assert got["velocity_kmh"] == pytest.approx(cell["velocity_kmh"]) and got["at_s"] == pytest.approx(cell["at_s"])


def test_4_11_forecast_avoids_the_cell_in_every_direction() -> None:
    on = c411.campaign(runs=CAMPAIGN_RUNS, seed=411, engine="c", forecast=True)
    off = c411.campaign(runs=CAMPAIGN_RUNS, seed=411, engine="c", forecast=False)
    assert len(on) == CAMPAIGN_RUNS >= 100 and all(r["status"] == "arrived" for r in on + off)
    assert sum(r["entries"] for r in on) == 0
    hit_off = sum(r["entries"] > 0 for r in off)
    print(f"\n§4.11: runs with a cell entry, forecast on 0/{CAMPAIGN_RUNS}, off {hit_off}/{CAMPAIGN_RUNS}")
    assert hit_off > 0                      # without forecasts the moving cell does catch the aircraft


# ---------------------------------------------------------------- CLI


def test_cli_writes_metrics_and_picture(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from wxavoid.pywrap.cli import simulate as cli_simulate

    ap = argparse.ArgumentParser(prog="wxavoid")
    cli_simulate.register(ap.add_subparsers(dest="cmd", required=True))
    out_png, out_json = tmp_path / "run.png", tmp_path / "run.json"
    a = ap.parse_args(["simulate", str(EXAMPLES / "sim_4_11.json"), "--engine", "python", "--sensor", "truth",
                       "--forecast", "off", "--intent", "2", "--plot", str(out_png), "--json", str(out_json)])
    assert a.func(a) == 0
    s = json.loads(out_json.read_text())
    assert s["engine"] == "python" and s["forecast"] is False and s["n_intent"] == 2
    assert s["cell_entries"] == len(s["entries"]) and len(s["intent"]) == len(s["flown_waypoints"]) - 1
    assert out_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "in weather" in capsys.readouterr().out
    a = ap.parse_args(["simulate", str(EXAMPLES / "sim_4_4_2_radar.json"), "--progress"])
    assert a.func(a) == 0
    io = capsys.readouterr()
    assert "simulating [" in io.err and "100.0%" in io.err and "outside the radar's view" in io.out
    bad = tmp_path / "bad.json"
    bad.write_text('{"source": [9.2, 47.5], "target": [12.0, 50.0], "sim": {"gain_k": 1.0}}')
    a = ap.parse_args(["simulate", str(bad)])
    assert a.func(a) == 2
    assert "sim.gain_k" in capsys.readouterr().err


def test_the_loop_runs_the_other_planners_too():
    """Issue 4: the closed loop accepts any planner of wxavoid.spec.planners.registry (RRT-A* here: fast)."""
    import json as _json
    from pathlib import Path as _Path

    from wxavoid.spec.sim.scenario import parse_sim_scenario as _parse

    doc = _json.loads((_Path(__file__).resolve().parents[2] / "examples" / "sim_4_11.json").read_text())
    scn = _parse(doc)
    a = simulate(scn, engine="c", algorithm="rrt-astar")
    b = simulate(scn, engine="c", algorithm="astar")
    assert a.summary["status"] == "arrived" and b.summary["status"] == "arrived"
    assert a.summary["cell_entries"] == 0
    with pytest.raises(ValueError, match="algorithm"):
        simulate(scn, algorithm="bogus")
