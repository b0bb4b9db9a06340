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


@pytest.mark.parametrize("sensor", [
    "truth",
    pytest.param("ground", marks=pytest.mark.xfail(strict=True, reason="issue 15: one snapshot read twice")),
    pytest.param("radar", marks=pytest.mark.xfail(strict=True, reason="issue 15: cut cells are kept in place")),
])
def test_forecast_sets_hold_the_cells_true_future_position(sensor: str) -> None:
    on = fly(sensor, True)
    plans = seeing(on)
    assert len(plans) >= MIN_PLANS_SEEING
    for p in plans:
        assert len(p.weather_sets) == 3
        for k, cells in enumerate(p.weather_sets, start=1):
            want = expected(on, p, k)
            assert len(cells) == len(want), (p.t_s, k)
            for ring in want:
                assert min(hausdorff(c, ring) for c in cells) <= TOL_M, (p.t_s, k)
            # forecast off would hand the scan's cells: the forecast moved them by the cell's travel
            moved = min(hausdorff(c, s) for c in cells for s in p.scan.cells)
            lead = p.t_s + p.eta_start_s + k * on.grid["dt_s"] - p.scan.data_time_s
            assert moved >= np.hypot(*on.scenario.cells[0].velocity) * lead - TOL_M, (p.t_s, k)
    off = fly(sensor, False)
    for p in seeing(off):
        assert [len(s) for s in p.weather_sets] == [len(p.scan.cells)]
        assert all(np.array_equal(a, b) for a, b in zip(p.weather_sets[0], p.scan.cells))
