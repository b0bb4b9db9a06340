"""Issue 15: forecasts that work with the real sensors (ground service, radar).

The §4.11 cell (27.15 km, 50 km/h NW) flown with sweeping off, so that weather
set k of a plan is the forecast for the moment column k is reached,
t_k = t_plan + ETA(start) + k·ΔT (wxavoid.spec.sim.loop, point 4)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from wxavoid.pywrap import simulate
from wxavoid.spec.sim.loop import PlanRecord, SimResult
from wxavoid.spec.sim.scenario import parse_sim_scenario
from wxavoid.spec.sim.sensors import Radar
from wxavoid.spec.sim.tracking import boundary_velocity
from wxavoid.spec.sim.weather import snapshot
from wxavoid.spec.geometry import circle_ring, clip_convex

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "sim_4_11.json"
TOL_M = 1.0                  # rigid motion at constant velocity: the forecast is exact up to rounding
MIN_PLANS_SEEING = 3         # the sensor must see the cell at this many plans, or the test proves nothing


def fly(sensor: str, forecast: bool) -> SimResult:
    doc = json.loads(EXAMPLE.read_text())
    doc["sim"] = {**doc["sim"], "sensor": sensor, "forecast": forecast, "sweep": False}
    return simulate(parse_sim_scenario(doc), engine="c")


def hausdorff(a: np.ndarray, b: np.ndarray) -> float:
    return float(Polygon(a).hausdorff_distance(Polygon(b)))


def expected(res: SimResult, p: PlanRecord, k: int) -> list[np.ndarray]:
    """Where the cell really is when column k is reached: the whole cell (truth, ground service,
    radar+ground), or for the radar alone the part it saw, moved with the cell."""
    t_k = p.t_s + p.eta_start_s + k * res.grid["dt_s"]
    if res.scenario.config.sensor != "radar":
        return snapshot(res.scenario.cells, t_k)
    (cell,) = res.scenario.cells
    shift = np.array(cell.velocity) * (t_k - p.scan.data_time_s)
    return [ring + shift for ring in p.scan.cells]


def seeing(res: SimResult) -> list[PlanRecord]:
    """The plans whose scans (both) show the cell."""
    return [p for p in res.plans if p.scan.cells and p.scan1.cells]


@pytest.mark.parametrize("sensor", ["truth", "ground", "radar", "radar+ground"])
def test_forecast_sets_hold_the_cells_true_future_position(sensor: str) -> None:
    """Every plan that sees the cell gets, for each column k: the cell where it will be (or for the
    radar the part it saw, moved with the cell), nothing outside the true cell, and sets that differ
    from the forecast-off ones (the observed cells) by at least the cell's travel until t_k."""
    on = fly(sensor, True)
    (cell,) = on.scenario.cells
    speed = float(np.hypot(*cell.velocity))
    plans = seeing(on)
    assert len(plans) >= MIN_PLANS_SEEING
    for p in plans:
        assert len(p.weather_sets) == 3
        for k, cells in enumerate(p.weather_sets, start=1):
            t_k = p.t_s + p.eta_start_s + k * on.grid["dt_s"]
            true_cell = Polygon(cell.at(t_k)).buffer(TOL_M)
            assert cells and all(true_cell.contains(Polygon(c)) for c in cells), (p.t_s, k)
            for ring in expected(on, p, k):
                assert min(hausdorff(c, ring) for c in cells) <= TOL_M, (p.t_s, k)
                off = min(hausdorff(ring, s) for s in p.scan.all_cells())
                assert off >= speed * (t_k - p.t_s) - TOL_M, (p.t_s, k)
    off = fly(sensor, False)
    for p in seeing(off):
        assert len(p.weather_sets) == 1 and len(p.weather_sets[0]) == len(p.scan.all_cells())
        assert all(np.array_equal(a, b) for a, b in zip(p.weather_sets[0], p.scan.all_cells()))


SMALL_CAMPAIGN = 12          # §4.11 directions (seed 411): about 50 runs in all, well under a minute


@pytest.mark.parametrize("sensor", ["ground", "radar+ground"])
def test_small_4_11_campaign_forecasts_cut_the_entries(sensor: str) -> None:
    from studies import campaign_4_11 as c411

    on = c411.totals(c411.campaign(SMALL_CAMPAIGN, 411, "c", sensor, True))
    off = c411.totals(c411.campaign(SMALL_CAMPAIGN, 411, "c", sensor, False))
    assert on["not_arrived"] == off["not_arrived"] == 0
    assert off["entries"] > 0 and on["entries"] < off["entries"], (on, off)
    assert on["time_in_weather_s"] < off["time_in_weather_s"]


@settings(max_examples=200, deadline=None)
@given(st.floats(-4.0e4, 4.0e4), st.floats(2.0e4, 9.0e4), st.floats(5.0e3, 3.0e4), st.integers(5, 24),
       st.floats(-30.0, 30.0), st.floats(-30.0, 30.0), st.floats(-0.5, 0.5))
def test_boundary_velocity_of_a_cut_cell_is_its_velocity(cx: float, cy: float, r: float, k: int,
                                                         vx: float, vy: float, turn: float) -> None:
    """A rigidly moving convex cell seen in part by a moving, turning radar: the estimate, when the
    seen boundary spans enough directions, is the cell's velocity; half a cell in view always does."""
    radar = Radar(())
    cell = circle_ring(cx, cy, r, k)
    heading = math.pi / 2.0
    views = []
    for t, pos, hd in ((0.0, (0.0, 0.0), heading), (20.0, (0.0, 1852.0), heading + turn)):
        cov = radar.coverage(pos, hd)
        views.append((clip_convex(cell + np.array([vx * t, vy * t]), cov), cov))
    (v1, c1), (v2, c2) = views
    assume(v1 is not None and v2 is not None)
    est = boundary_velocity(v1, c1, v2, c2, 20.0)
    if est is not None:
        assert est == pytest.approx((vx, vy), abs=1e-6)


def test_boundary_velocity_of_half_a_cell_and_of_a_sliver() -> None:
    radar = Radar(())
    cell = circle_ring(0.0, 60000.0, 20000.0, 24)        # the range arc cuts it in half
    v = (-9.8, 9.8)
    c1, c2 = radar.coverage((0.0, 0.0), math.pi / 2.0), radar.coverage((0.0, 1852.0), math.pi / 2.0)
    v1, v2 = clip_convex(cell, c1), clip_convex(cell + np.array(v) * 20.0, c2)
    assert boundary_velocity(v1, c1, v2, c2, 20.0) == pytest.approx(v, abs=1e-6)
    sliver = circle_ring(0.0, 79500.0, 20000.0, 24)      # 500 m inside the range: only coverage edge in view
    s1, s2 = clip_convex(sliver, c1), clip_convex(sliver + np.array(v) * 20.0, c2)
    assert s1 is not None and s2 is not None and boundary_velocity(s1, c1, s2, c2, 20.0) is None


def test_radar_and_ground_drop_a_cell_the_radar_sees_has_gone() -> None:
    """A static cell vanishes at 920 s, just after the 900 s snapshot: the ground service shows it
    until 1800 s; with the radar on board, once the place is wholly in view the cell is dropped."""
    ring = circle_ring(0.0, 150000.0, 10000.0, 24)
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 300000.0], "speed_kt": 180,
           "weather": [{"x": list(ring[:, 0]), "y": list(ring[:, 1]), "t_off_s": 920.0}]}
    runs = {s: simulate(parse_sim_scenario({**doc, "sim": {"sensor": s, "forecast": True}}))
            for s in ("ground", "radar+ground")}
    late = [p for p in runs["radar+ground"].plans if 920.0 < p.t_s < 1800.0]
    in_view = [p for p in late if all(Radar(()).sees(tuple(q), p.aircraft, p.heading) for q in ring)]
    assert in_view and all(not any(p.weather_sets) for p in in_view)
    assert all(any(p.weather_sets) for p in runs["ground"].plans if 920.0 < p.t_s < 1800.0)
    assert runs["radar+ground"].summary["path_ratio"] < runs["ground"].summary["path_ratio"]
