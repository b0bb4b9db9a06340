"""`wxavoid cells` and `wxavoid forecast`, and the weather options of `wxavoid plan`.

    wxavoid cells INPUT... --out CELLS.geojson [--format odim|nexrad2|nexrad3] [--threshold-dbz 40]
                  [--min-area-km2 X] [--site ICAO] [--bbox lon0,lat0,lon1,lat1 | --leg SCENARIO.json
                  [--margin-km 20]] [--max-cells N] [--max-vertices N]
    wxavoid forecast SCAN1.geojson SCAN2.geojson --lead-s L --dt-s DT [--n 3] [--engine c|python]
                     --out FC.geojson
    wxavoid plan SCENARIO.json --weather FC.geojson|CELLS.geojson [--geojson ROUTE.geojson] [--plot ROUTE.png]

`cells` and `forecast` print a JSON summary. Bad input: the error JSON
{"status", "message"} on stdout, one line on stderr, exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from spec.core.errors import WxaError
from spec.core.params import DEFAULT_SPEC


def _fail(code: str, message: str) -> int:
    print(json.dumps({"status": code, "message": message}))
    print(f"wxavoid: {code}: {message}", file=sys.stderr)
    return 2


def _read_json(path: str, what: str) -> Any:
    from spec.ingest.errors import BadArgumentError

    try:
        return json.loads(Path(path).read_text())
    except OSError as exc:
        raise BadArgumentError(what, f"{path}: {exc.strerror}") from None
    except json.JSONDecodeError as exc:
        raise BadArgumentError(what, f"{path}: not JSON (line {exc.lineno}: {exc.msg})") from None


def _options(a: argparse.Namespace) -> Any:
    from spec.ingest.cells_from_grid import CellOptions
    from spec.ingest.crop import leg_bbox, parse_bbox

    bbox = parse_bbox(a.bbox) if a.bbox else None
    if a.leg:
        bbox = leg_bbox(_read_json(a.leg, "leg"), margin_m=1000.0 * a.margin_km)
    return CellOptions(threshold_dbz=a.threshold_dbz, min_area_km2=a.min_area_km2, max_cells=a.max_cells,
                       max_vertices=a.max_vertices, bbox=bbox)


def _cells(a: argparse.Namespace) -> int:
    from spec.ingest import IngestError, cells_from_grid, read_grid
    from spec.ingest.geojson import cells_collection, dump

    try:
        opt = _options(a)
        feats, times = [], []
        for path in a.inputs:
            grid = read_grid(path, a.format, a.site)
            fc = cells_collection(cells_from_grid(grid, opt), grid.time, opt.threshold_dbz, grid.source)
            feats.extend(fc["features"])
            times.append(fc["features"][0]["properties"]["time"])
    except IngestError as exc:
        return _fail(exc.code, str(exc))
    feats.sort(key=lambda f: -f["properties"]["area_km2"])
    feats = feats[:opt.max_cells]
    for i, f in enumerate(feats, start=1):
        f["properties"]["id"] = i
    dump({"type": "FeatureCollection", "features": feats}, a.out)
    print(json.dumps({"status": "ok", "cells": len(feats), "times": sorted(set(times)), "out": a.out}))
    return 0


def _forecast(a: argparse.Namespace) -> int:
    import pywrap
    from spec.ingest import IngestError
    from spec.ingest.forecast_cells import forecast_collection
    from spec.ingest.geojson import dump, load

    def engine(s1: Any, s2: Any, t_s: float, dt_s: float, n: int = 3, lead_s: float = 0.0) -> Any:
        return pywrap.forecast(s1, s2, t_s, dt_s, n=n, lead_s=lead_s, engine=a.engine)

    try:
        doc = forecast_collection(load(a.scan1), load(a.scan2), a.lead_s, a.dt_s, a.n, engine)
    except IngestError as exc:
        return _fail(exc.code, str(exc))
    except (WxaError, ValueError) as exc:   # the forecaster's own input checks
        return _fail(getattr(exc, "code", "bad_forecast"), str(exc))
    dump(doc, a.out)
    print(json.dumps({"status": "ok", "sets": a.n, "cells": len(doc["features"]) // a.n, "out": a.out}))
    return 0


def apply_weather(doc: Any, path: str | None) -> Any:
    """The scenario with `forecasts` taken from a cell/forecast GeoJSON (grouped by `set`)."""
    if path is None:
        return doc
    from spec.ingest import IngestError
    from spec.ingest.geojson import load, weather_sets

    if not isinstance(doc, dict):
        raise WxaError("bad_scenario", "scenario", "must be a JSON object")
    try:
        return {**doc, "forecasts": weather_sets(load(path), path)}
    except IngestError as exc:
        raise WxaError(exc.code, exc.field, exc.detail) from None


def write_route(a: argparse.Namespace, res: dict[str, Any], doc: Any) -> None:
    """--geojson and --plot outputs of `wxavoid plan`."""
    if getattr(a, "geojson", None):
        from spec.ingest.geojson import dump, route_geojson

        dump(route_geojson(res, doc), a.geojson)
    if getattr(a, "plot", None):
        from spec.ingest.plot_route import plot_route

        plot_route(a.plot, res, doc)


def add_plan_options(p: argparse.ArgumentParser) -> None:
    """The weather options of `wxavoid plan`."""
    p.add_argument("--weather", help="cells or forecast GeoJSON: replaces the scenario's forecasts (sets by `set`)")
    p.add_argument("--geojson", help="write the route, turn points and cells as GeoJSON")
    p.add_argument("--plot", help="write a picture of cells, leg, corridor and route (PNG)")


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `cells` and `forecast` subcommands."""
    from spec.ingest.formats import FORMATS

    c = sub.add_parser("cells", help="radar files (ODIM HDF5, NEXRAD Level II/III) -> convex cells GeoJSON")
    c.add_argument("inputs", nargs="+", metavar="INPUT")
    c.add_argument("--out", required=True)
    c.add_argument("--format", choices=FORMATS, help="skip format detection")
    c.add_argument("--threshold-dbz", type=float, default=40.0)
    c.add_argument("--min-area-km2", type=float, default=0.0)
    c.add_argument("--site", help="NEXRAD ICAO for files without a site position (spec/ingest/sites.py)")
    area = c.add_mutually_exclusive_group()
    area.add_argument("--bbox", help="keep cells meeting lon0,lat0,lon1,lat1")
    area.add_argument("--leg", help="keep cells meeting this scenario leg's grid plus --margin-km")
    c.add_argument("--margin-km", type=float, default=20.0)
    c.add_argument("--max-cells", type=int, default=DEFAULT_SPEC.max_cells, help="keep the largest N")
    c.add_argument("--max-vertices", type=int, default=DEFAULT_SPEC.max_vertices - 1,
                   help="distinct vertices per cell (the default spec's limit counts a closing vertex)")
    c.set_defaults(func=_cells)
    f = sub.add_parser("forecast", help="two cell scans -> forecast sets (Alg. 7) GeoJSON")
    f.add_argument("scan1")
    f.add_argument("scan2")
    f.add_argument("--lead-s", type=float, default=0.0)
    f.add_argument("--dt-s", type=float, required=True)
    f.add_argument("--n", type=int, default=3)
    f.add_argument("--engine", choices=("c", "python"), default="c")
    f.add_argument("--out", required=True)
    f.set_defaults(func=_forecast)
