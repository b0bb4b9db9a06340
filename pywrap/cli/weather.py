"""`wxavoid cells` and `wxavoid forecast`, and the weather options of `wxavoid plan`.

    wxavoid cells INPUT... --out CELLS.geojson [--format odim|nexrad2|nexrad3] [--threshold-dbz 40]
                  [--min-area-km2 X] [--site ICAO] [--bbox lon0,lat0,lon1,lat1 | --leg SCENARIO.json
                  [--margin-km 20]] [--max-cells N] [--max-vertices N] [--nodata gap|unknown]
    wxavoid forecast SCAN1.geojson SCAN2.geojson --lead-s L --dt-s DT [--n 3] [--engine c|python]
                     --out FC.geojson
    wxavoid plan SCENARIO.json --weather FC.geojson|CELLS.geojson [--geojson ROUTE.geojson] [--plot ROUTE.png]

`cells` and `forecast` print a JSON summary. Bad input: the error JSON
{"status", "message"} on stdout, one line on stderr, exit status 2."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from wxavoid.pywrap.cli.argtypes import non_negative, number, positive
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import DEFAULT_SPEC


def _fail(code: str, message: str) -> int:
    print(json.dumps({"status": code, "message": message}))
    print(f"wxavoid: {code}: {message}", file=sys.stderr)
    return 2


def _read_json(path: str, what: str) -> Any:
    from wxavoid.spec.ingest.errors import BadArgumentError

    from wxavoid.spec.core.json_text import loads

    try:
        return loads(Path(path).read_text(), path)
    except OSError as exc:
        raise BadArgumentError(what, f"{path}: {exc.strerror}") from None
    except WxaError as exc:
        raise BadArgumentError(what, f"{path}: not JSON ({exc.detail})") from None


def _options(a: argparse.Namespace) -> Any:
    from wxavoid.spec.ingest.cells_from_grid import CellOptions
    from wxavoid.spec.ingest.crop import leg_bbox, parse_bbox

    bbox = parse_bbox(a.bbox) if a.bbox else None
    if a.leg:
        bbox = leg_bbox(_read_json(a.leg, "leg"), margin_m=1000.0 * a.margin_km)
    return CellOptions(threshold_dbz=a.threshold_dbz, min_area_km2=a.min_area_km2, max_cells=a.max_cells,
                       max_vertices=a.max_vertices, bbox=bbox)


def _cells(a: argparse.Namespace) -> int:
    import dataclasses

    from wxavoid.spec.ingest import IngestError, read_grid
    from wxavoid.spec.ingest.cells_from_grid import grid_cells, nodata_cells, select_cells
    from wxavoid.spec.ingest.geojson import cell_feature, dump, gap_feature, iso_utc

    try:
        opt = _options(a)             # validates the leg file when given
        leg = None
        if a.leg:
            doc = _read_json(a.leg, "leg")
            leg = (tuple(map(float, doc["source"])), tuple(map(float, doc["target"])))
        opt = dataclasses.replace(opt, nodata=a.nodata, leg=leg)
        found, gaps, times = [], [], []      # (cell, time, source) of every input
        for path in a.inputs:
            grid = read_grid(path, a.format, a.site)
            found += [(c, grid.time, grid.source) for c in grid_cells(grid, opt)]
            if opt.nodata == "gap":
                gaps += [(c, grid.time, grid.source) for c in nodata_cells(grid, opt)]
            times.append(iso_utc(grid.time))
        kept, report = select_cells([c for c, _, _ in found], opt.max_cells, opt.leg)
    except IngestError as exc:
        return _fail(exc.code, str(exc))
    meta = {id(c): (t, src) for c, t, src in found}
    feats = [cell_feature(c, i, meta[id(c)][0], opt.threshold_dbz, meta[id(c)][1]) for i, c in enumerate(kept, 1)]
    feats += [gap_feature(c, i, t, src) for i, (c, t, src) in enumerate(gaps, 1)]
    try:
        dump({"type": "FeatureCollection", "features": feats}, a.out)
    except OSError as exc:
        return _fail("bad_argument", f"out: {a.out}: {exc.strerror}")
    summary: dict[str, Any] = {"status": "ok", "cells": len(kept), "times": sorted(set(times)), "out": a.out,
                               "dropped": report}
    if opt.nodata == "gap":
        summary["coverage_gaps"] = {"count": len(gaps), "area_km2": round(sum(c.area_km2 for c, _, _ in gaps), 3)}
    else:
        summary["unknown_cells"] = sum(1 for c in kept if c.unknown)
    if report["dropped"]:
        near = "" if report["nearest_dropped_km"] is None else \
            f", the nearest {report['nearest_dropped_km']} km from the leg"
        print(f"wxavoid: warning: cells_dropped: max_cells: kept {report['kept']} of "
              f"{report['kept'] + report['dropped']} cells; dropped {report['dropped']} "
              f"({report['dropped_area_km2']} km^2{near})", file=sys.stderr)
    print(json.dumps(summary))
    return 0


def _forecast(a: argparse.Namespace) -> int:
    import wxavoid.pywrap
    from wxavoid.spec.ingest import IngestError
    from wxavoid.spec.ingest.forecast_cells import forecast_collection
    from wxavoid.spec.ingest.geojson import dump, load

    def engine(s1: Any, s2: Any, t_s: float, dt_s: float, n: int = 3, lead_s: float = 0.0) -> Any:
        return wxavoid.pywrap.forecast(s1, s2, t_s, dt_s, n=n, lead_s=lead_s, engine=a.engine)

    try:
        doc = forecast_collection(load(a.scan1), load(a.scan2), a.lead_s, a.dt_s, a.n, engine)
    except IngestError as exc:
        return _fail(exc.code, str(exc))
    except (WxaError, ValueError) as exc:   # the forecaster's own input checks
        return _fail(getattr(exc, "code", "bad_forecast"), str(exc))
    dump(doc, a.out)
    print(json.dumps({"status": "ok", "sets": a.n, "cells": len(doc["features"]) // a.n, "out": a.out}))
    return 0


def plan_with_weather(a: argparse.Namespace, doc: Any, plan_fn: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    """`wxavoid plan SCENARIO --weather FILE`: the scenario with `forecasts` from a cell/forecast GeoJSON
    (grouped by `set`), planned; each set's time checked against its columns' ETAs (read once)."""
    from wxavoid.spec.core.params import KT_TO_MPS, SPECS
    from wxavoid.spec.ingest import IngestError
    from wxavoid.spec.ingest.geojson import load, weather_sets
    from wxavoid.spec.ingest.leg_plan import given_sets_warnings
    from wxavoid.spec.ingest.scans import parse_start

    if not isinstance(doc, dict):
        raise WxaError("bad_scenario", "scenario", "must be a JSON object")
    try:
        cells = load(a.weather)
        scenario = {**doc, "forecasts": weather_sets(cells, a.weather)}
        start = parse_start(a.start) if a.start else None
    except IngestError as exc:
        raise WxaError(exc.code, exc.field, exc.detail) from None
    res = plan_fn(scenario)
    speed = float(scenario.get("speed_kt", SPECS[a.spec].speed_mps / KT_TO_MPS)) * KT_TO_MPS
    try:
        res["warnings"] = res["warnings"] + given_sets_warnings(cells, res, start, speed)
    except IngestError as exc:
        raise WxaError(exc.code, exc.field, exc.detail) from None
    return res, scenario


def write_route(a: argparse.Namespace, res: dict[str, Any], doc: Any) -> None:
    """The outputs of `wxavoid plan` (wxavoid.pywrap.cli.outputs): --geojson, --plot, --html, the exports."""
    from wxavoid.pywrap.cli.outputs import write_plan_outputs

    write_plan_outputs(a, res, doc, getattr(a, "scans", None) or ())


def plan_from_scans(a: argparse.Namespace, leg_doc: Any, plan_fn: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    """`wxavoid plan LEG.json --scans FILE...`: radar files or cell GeoJSON straight to a route
    (wxavoid.spec.ingest.leg_plan: one time rule, the grid chosen for the cells, nothing silent)."""
    import wxavoid.pywrap
    from wxavoid.spec.core.params import SPECS
    from wxavoid.spec.ingest import IngestError
    from wxavoid.spec.ingest.crop import leg_bbox
    from wxavoid.spec.ingest.leg_plan import Leg, plan_from_scans as run
    from wxavoid.spec.ingest.scans import parse_start, read_scans

    spec = SPECS[a.spec]

    def forecaster(s1: Any, s2: Any, t_s: float, dt_s: float, n: int = 3, lead_s: float = 0.0) -> Any:
        return wxavoid.pywrap.forecast(s1, s2, t_s, dt_s, n=n, lead_s=lead_s, engine=a.engine, spec=a.spec)

    try:
        leg = Leg.of(leg_doc, spec)
        scans = read_scans(a.scans, leg_bbox(leg_doc, margin_m=1000.0 * a.margin_km, spec=spec),
                           a.threshold_dbz, a.site)
        start = parse_start(a.start) if a.start else None
        spacing = 1000.0 * a.spacing_km if a.spacing_km is not None else None
        res, wp = run(leg, scans, start, spacing, forecaster, plan_fn, spec, a.latency_s, a.horizon_s,
                      margin_of(a))
        return res, wp.scenario
    except IngestError as exc:
        raise WxaError(exc.code, exc.field, exc.detail) from None


def add_margin_options(p: Any) -> None:
    """--cell-margin-km and --margin-growth-mps: how far forecast cells are grown (wxavoid.spec.core.timing.Margin)."""
    from wxavoid.spec.core.timing import MARGIN_BASE_M, MARGIN_GROWTH_MPS

    p.add_argument("--cell-margin-km", type=non_negative("km"), default=MARGIN_BASE_M / 1000.0,
                   help=f"forecast cells grown by this at lead 0, km (default {MARGIN_BASE_M / 1000.0:g})")
    p.add_argument("--margin-growth-mps", type=non_negative("m/s"), default=MARGIN_GROWTH_MPS,
                   help=f"... plus this per second of lead after the data, m/s (default {MARGIN_GROWTH_MPS:g}: "
                        "Alg. 7's median miss on OPERA composites)")


def margin_of(a: argparse.Namespace) -> Any:
    """The Margin the flags ask for (a bad value names its flag)."""
    from wxavoid.spec.core.timing import Margin

    for flag, v in (("--cell-margin-km", a.cell_margin_km), ("--margin-growth-mps", a.margin_growth_mps)):
        if not (math.isfinite(v) and v >= 0.0):
            raise WxaError("bad_argument", flag, f"must be a finite number >= 0, got {v!r}")
    return Margin(1000.0 * a.cell_margin_km, a.margin_growth_mps)


def add_plan_options(p: argparse.ArgumentParser) -> None:
    """The weather options of `wxavoid plan`."""
    from wxavoid.spec.core.timing import HORIZON_S

    p.add_argument("--weather", help="cells or forecast GeoJSON: replaces the scenario's forecasts (sets by `set`)")
    w = p.add_argument_group("planning from observed scans (--scans)")
    w.add_argument("--scans", nargs="+", metavar="FILE",
                   help="radar files (ODIM, NEXRAD) or cell GeoJSON, any order: the newest two give the motion "
                        "(Alg. 7), every weather set made for the columns it judges")
    w.add_argument("--start", metavar="ISO", help="when the aircraft is at the source (default: newest scan's "
                                                  "time + --latency-s)")
    w.add_argument("--latency-s", type=non_negative("s"), default=0.0, help="s from the newest scan to the start (default 0)")
    w.add_argument("--spacing-km", type=positive("km"), default=None,
                   help="grid spacing, km (default: chosen for the cells at hand, reported in weather.grid)")
    w.add_argument("--horizon-s", type=positive("s"), default=HORIZON_S,
                   help=f"s after the data beyond which a column is reported unjudged (default {HORIZON_S:.0f})")
    w.add_argument("--margin-km", type=non_negative("km"), default=50.0,
                   help="km around the leg's grid in which cells are read (moving cells enter; default 50)")
    add_margin_options(w)
    w.add_argument("--threshold-dbz", type=number("dBZ"), default=40.0, help="weather threshold, dBZ (default 40)")
    w.add_argument("--site", help="NEXRAD ICAO override for files without a site position")
    p.add_argument("--geojson", help="write the route, turn points and cells as GeoJSON")
    from wxavoid.pywrap.cli.outputs import add_output_options

    add_output_options(p, run=False)        # --plot, --html, --kml, --gpx, --waypoints-csv/-json


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `cells` and `forecast` subcommands."""
    from wxavoid.spec.ingest.formats import FORMATS

    c = sub.add_parser("cells", help="radar files (ODIM HDF5, NEXRAD Level II/III) -> convex cells GeoJSON")
    c.add_argument("inputs", nargs="+", metavar="INPUT")
    c.add_argument("--out", required=True)
    c.add_argument("--format", choices=FORMATS, help="skip format detection")
    c.add_argument("--threshold-dbz", type=number("dBZ"), default=40.0)
    c.add_argument("--min-area-km2", type=non_negative("km^2"), default=0.0)
    c.add_argument("--site", help="NEXRAD ICAO for files without a site position (spec/ingest/sites.py)")
    area = c.add_mutually_exclusive_group()
    area.add_argument("--bbox", help="keep cells meeting lon0,lat0,lon1,lat1")
    area.add_argument("--leg", help="keep cells meeting this scenario leg's grid plus --margin-km")
    c.add_argument("--margin-km", type=non_negative("km"), default=20.0)
    c.add_argument("--max-cells", type=int, default=DEFAULT_SPEC.max_cells,
                   help="keep N cells: the nearest to --leg first, else the largest (the rest is reported)")
    c.add_argument("--nodata", choices=("gap", "unknown"), default="gap",
                   help="ODIM pixels without coverage: gap = reported (summary and coverage_gap features), "
                        "unknown = conservative cells planned as weather")
    c.add_argument("--max-vertices", type=int, default=DEFAULT_SPEC.max_vertices - 1,
                   help="distinct vertices per cell (the default spec's limit counts a closing vertex)")
    c.set_defaults(func=_cells)
    f = sub.add_parser("forecast", help="two cell scans -> forecast sets (Alg. 7) GeoJSON")
    f.add_argument("scan1")
    f.add_argument("scan2")
    f.add_argument("--lead-s", type=number("s after the newer scan"), default=0.0)
    f.add_argument("--dt-s", type=positive("s between forecast sets"), required=True)
    f.add_argument("--n", type=int, default=3)
    f.add_argument("--engine", choices=("c", "python"), default="c")
    f.add_argument("--out", required=True)
    f.set_defaults(func=_forecast)
