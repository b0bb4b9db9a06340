"""Observed scans: radar files or cell GeoJSON as a time series of lon/lat cells, and the judge
that measures a flown track against them.

A scan is the cells seen at one data time. Radar files go through the usual
ingest (threshold, regions, conservative hulls) cropped to a box; a scan with
no cell in the box is clear weather that was measured, not missing data. The
judge (`time_in_observed`) is the check the product is held to: every
`step_s` of a flown track (lon, lat, seconds after a start time), the point is
tested against the cells of the scan nearest in time (a tie goes to the
earlier scan); each step inside a cell counts `step_s`."""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from wxavoid.spec.ingest.cells_from_grid import Bbox, CellOptions, RadarCell, cells_from_grid
from wxavoid.spec.ingest.errors import BadArgumentError, NoCellsError, OutsideBboxError
from wxavoid.spec.ingest.geojson import CellFeature, load, parse_time

GEOJSON_SUFFIXES = (".geojson", ".json")


@dataclass(frozen=True)
class ObservedScan:
    """The cells observed at `time` (CCW open lon/lat rings with their properties)."""

    time: datetime
    cells: tuple[CellFeature, ...]
    source: str
    dropped: dict[str, Any] = field(default_factory=dict)    # what a cell limit left out (select_cells)


def cell_dbz(cell: CellFeature) -> float:
    """A cell's strongest reflectivity, dBZ; NaN when unknown (no coverage, or not given)."""
    v = cell.props.get("max_dbz")
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else math.nan


def _from_radar(cell: RadarCell, time: str, threshold_dbz: float, source: str) -> CellFeature:
    return CellFeature([float(v) for v in cell.lon], [float(v) for v in cell.lat],
                       {"time": time, "threshold_dbz": threshold_dbz, "max_dbz": cell.max_dbz,
                        "area_km2": cell.area_km2, "source": source})


def _geojson_scan(path: str) -> ObservedScan:
    from wxavoid.spec.ingest.forecast_cells import scan_time

    cells = load(path)
    weather = [c for c in cells if c.props.get("kind", "cell") == "cell"]
    return ObservedScan(scan_time(weather or cells, path), tuple(weather), path)


def read_scan(path: str, opt: CellOptions, site: str | None = None) -> ObservedScan:
    """One scan from a radar file (any format wxavoid.spec.ingest reads) or a cell GeoJSON (one `time`)."""
    from wxavoid.spec.ingest.formats import read_grid
    from wxavoid.spec.ingest.geojson import iso_utc

    if Path(path).suffix.lower() in GEOJSON_SUFFIXES:
        return _geojson_scan(path)
    grid = read_grid(path, None, site)
    try:
        cells = cells_from_grid(grid, opt)
    except (NoCellsError, OutsideBboxError):
        cells = []
    when = iso_utc(grid.time)
    return ObservedScan(grid.time, tuple(_from_radar(c, when, opt.threshold_dbz, grid.source) for c in cells),
                        grid.source)


def read_scans(paths: Sequence[str], bbox: Bbox | None, threshold_dbz: float = 40.0,
               site: str | None = None) -> list[ObservedScan]:
    """Scans sorted by time, every cell meeting `bbox` kept (no cell limit: the judge's truth)."""
    opt = CellOptions(threshold_dbz=threshold_dbz, bbox=bbox, max_cells=1_000_000)
    scans = sorted((read_scan(p, opt, site) for p in paths), key=lambda s: s.time)
    for a, b in zip(scans, scans[1:]):
        if a.time == b.time:
            raise BadArgumentError("scans", f"{a.source} and {b.source} hold the same time {a.time.isoformat()}")
    return scans


def nearest_scan(scans: Sequence[ObservedScan], when: datetime) -> ObservedScan:
    """The scan nearest in time to `when` (the earlier one on a tie)."""
    times = [s.time for s in scans]
    i = bisect.bisect_left(times, when)
    if i == 0:
        return scans[0]
    if i == len(scans):
        return scans[-1]
    before, after = scans[i - 1], scans[i]
    return before if (when - before.time) <= (after.time - when) else after


def nearest_windows(scans: Sequence[ObservedScan], start: datetime) -> list[tuple[float, float]]:
    """[t_on, t_off) per scan, seconds after `start`, in which that scan is the nearest. A time on the
    midpoint of two scans belongs to the earlier one, so the later one starts just after it."""
    rel = [(s.time - start).total_seconds() for s in scans]
    cuts = [math.nextafter(0.5 * (a + b), math.inf) for a, b in zip(rel, rel[1:])]
    bounds = [-math.inf] + cuts + [math.inf]
    return list(zip(bounds, bounds[1:]))


def _polygons(scan: ObservedScan) -> list[shapely.Polygon]:
    return [shapely.Polygon(np.column_stack([c.lon, c.lat])) for c in scan.cells]


@dataclass(frozen=True)
class Exposure:
    """What the judge measured along one track."""

    time_in_weather_s: float
    first_30_min_s: float
    entries: tuple[tuple[float, str], ...]     # (t_s, scan time ISO) at each entry into weather
    max_dbz: float | None


def time_in_observed(track: np.ndarray, start: datetime, scans: Sequence[ObservedScan],
                     step_s: float = 20.0) -> Exposure:
    """Seconds of a track (rows lon, lat, t_s after `start`, t increasing) inside observed cells."""
    if len(track) < 2:
        raise ValueError("track: needs at least two samples")
    t = np.arange(float(track[0, 2]), float(track[-1, 2]), step_s)
    lon, lat = np.interp(t, track[:, 2], track[:, 0]), np.interp(t, track[:, 2], track[:, 1])
    polys = {id(s): _polygons(s) for s in scans}
    inside, dbz, entries, was = 0.0, None, [], False
    early = 0.0
    for ti, x, y in zip(t, lon, lat):
        scan = nearest_scan(scans, start + timedelta(seconds=float(ti)))
        p = shapely.Point(float(x), float(y))
        hit = [c for c, poly in zip(scan.cells, polys[id(scan)]) if poly.covers(p)]
        if hit:
            inside += step_s
            early += step_s if ti - t[0] < 1800.0 else 0.0
            top = float(np.fmax.reduce([cell_dbz(c) for c in hit]))
            dbz = top if dbz is None else float(np.fmax(dbz, top))
            if not was:
                entries.append((float(ti), scan.time.isoformat()))
        was = bool(hit)
    return Exposure(inside, early, tuple(entries), dbz)


def parse_start(text: str) -> datetime:
    """--start: an ISO 8601 time (UTC unless it carries an offset)."""
    return parse_time(text, "start")
