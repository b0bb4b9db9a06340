"""The closed loop flown through a real sequence of scans (`wxavoid replay`).

The scans are the truth: at every moment the weather is the scan nearest in
time (its cells exist from the midpoint with the scan before to the midpoint
with the scan after; a tie goes to the earlier scan), so the loop's own
time in weather is counted as wxavoid.spec.ingest.scans.time_in_observed counts it.
The sensors see that truth as the simulator's sensors do:

- ground: each scan is delivered at its data time plus `latency_s`, every
  scan interval; the forecast runs on the last two delivered scans (Alg. 7).
- radar: the truth (the scan nearest in time) cut to the radar's range and sector.
- radar+ground: both.

Forecast cells are grown by the real-weather margin (wxavoid.spec.core.timing.Margin,
the same as `plan --scans`) unless another is given.

Same loop, planner and forecaster as `wxavoid simulate` (wxavoid.spec.sim.loop), on
either engine. The grid spacing is chosen as for `plan --scans`
(wxavoid.spec.ingest.leg_plan.choose_grid) unless given. Cells are read in the leg's
grid box plus a margin; a scan with more cells than the spec plans with keeps
those nearest the leg (wxavoid.spec.ingest.cells_from_grid.select_cells)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from datetime import datetime
from typing import Any

import numpy as np

from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.timing import Margin
from wxavoid.spec.ingest.geojson import iso_utc, round_deg
from wxavoid.spec.ingest.leg_plan import Leg, cells_near_grid, choose_grid, near_cells
from wxavoid.spec.ingest.scans import Exposure, ObservedScan, nearest_windows, time_in_observed
from wxavoid.spec.sim.loop import SimResult


@dataclass(frozen=True)
class ReplayResult:
    run: SimResult
    start: datetime
    scans: tuple[ObservedScan, ...]
    dropped: tuple[dict[str, Any], ...]

    def flown(self) -> np.ndarray:
        """Rows (lon, lat, t_s after start) of the flown track."""
        scn = self.run.scenario
        pts = [scn.to_output((float(x), float(y))) for x, y in self.run.track]
        return np.array([(p[0], p[1], float(t)) for p, t in zip(pts, self.run.times)])

    def judged(self, truth: Sequence[ObservedScan] | None = None, step_s: float = 20.0) -> Exposure:
        """The flown track against observed scans (default: the replay's own)."""
        return time_in_observed(self.flown(), self.start, truth or self.scans, step_s)

    def json(self) -> dict[str, Any]:
        from wxavoid.pywrap.api import simulation_json

        doc = simulation_json(self.run)
        doc["replay"] = {"start": iso_utc(self.start),
                         "scans": [{"source": s.source, "time": iso_utc(s.time), "cells": len(s.cells)}
                                   for s in self.scans],
                         "dropped": list(self.dropped)}
        doc["flown"] = [[round_deg(a), round_deg(b), round(float(t), 3)] for a, b, t in self.flown()]
        doc["time_in_weather_s"] = self.run.summary["time_in_weather_s"]
        return doc


def replay_scenario(leg_doc: dict[str, Any], scans: Sequence[ObservedScan], start: datetime, sensor: str,
                    latency_s: float, spacing_m: float | None, spec: str = "default",
                    speed_kt: float | None = None,
                    margin: Margin = Margin()) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The simulate scenario JSON of a replay, and what each scan's cell limit dropped."""
    from wxavoid.spec.ingest.errors import BadArgumentError

    ps = SPECS[spec]
    if len(scans) < 2:
        raise BadArgumentError("scans", "a replay needs at least two scans (the ground service's motion)")
    doc = dict(leg_doc)
    if speed_kt is not None:
        doc["speed_kt"] = speed_kt
    leg = Leg.of(doc, ps)
    kept, dropped = [], []
    for s in scans:
        cells, report = near_cells(s, leg, ps.max_cells)
        kept.append(cells)
        dropped.append({"time": iso_utc(s.time), **report})
    grid = choose_grid(leg, any(cells_near_grid(leg, c) for c in kept), spacing_m, ps)
    weather = []
    for s, cells, (t_on, t_off) in zip(scans, kept, nearest_windows(scans, start)):
        for c in cells:
            cell: dict[str, Any] = {"lon": c.lon, "lat": c.lat, "name": iso_utc(s.time)}
            if t_on != float("-inf"):
                cell["t_on_s"] = t_on
            if t_off != float("inf"):
                cell["t_off_s"] = t_off
            weather.append(cell)
    rel = [(s.time - start).total_seconds() for s in scans]
    period = float(np.median(np.diff(rel)))
    params = dict(doc.get("params", {}))
    params["spacing_m"] = grid.request_m
    sim = {"sensor": sensor, "ground_period_s": period, "ground_phase_s": rel[0] % period,
           "ground_latency_s": latency_s, "spec": spec,
           "margin_m": margin.base_m, "margin_growth_mps": margin.growth_mps}
    scn = {k: v for k, v in doc.items() if k in ("source", "target", "speed_kt")}
    scn.update({"params": params, "weather": weather, "sim": sim})
    return scn, dropped


def replay(leg_doc: dict[str, Any], scans: Sequence[ObservedScan], start: datetime, sensor: str = "ground",
           engine: str = "c", latency_s: float = 0.0, spacing_m: float | None = None, spec: str = "default",
           speed_kt: float | None = None, progress: Callable[[float], None] | None = None,
           margin: Margin = Margin()) -> ReplayResult:
    """Fly the leg in closed loop from `start` through the observed scans (module docstring)."""
    from wxavoid.pywrap.api import simulate

    scn, dropped = replay_scenario(leg_doc, scans, start, sensor, latency_s, spacing_m, spec, speed_kt, margin)
    run = simulate(scn, engine=engine, progress=progress)
    return ReplayResult(run, start, tuple(scans), tuple(dropped))
