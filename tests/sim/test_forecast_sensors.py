"""Issue 15: forecasts that work with the real sensors (ground service, radar).

The §4.11 cell (27.15 km, 50 km/h NW) flown with sweeping off, so that weather
set k of a plan is the forecast for the moment column k is reached,
t_k = t_plan + ETA(start) + k·ΔT (spec.sim.loop, point 4)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Polygon

from pywrap import simulate
from spec.sim.loop import PlanRecord, SimResult
from spec.sim.scenario import parse_sim_scenario
from spec.sim.weather import snapshot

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
