"""Observed scans -> the scenario one plan needs, with one time rule (docs/design.md §3, §7).

    scans (radar files or cell GeoJSON) + leg + start time
      -> grid spacing (given, or chosen for the cells at hand)
      -> set windows (wxavoid.spec.core.timing: when each weather set is flown)
      -> Alg. 7 from the newest two scans, each set the cells' hull over its window,
         counted from the newest scan's data time (its age included)
      -> the plan scenario, and a report of what was used and what was not.

The planner is not called here (spec never imports the binding): `plan_fn` is
given by the caller, and `route_warnings` judges its result afterwards.

Spacing (`spacing_m` None): with a cell in the grid's box, the finest grid the
spec allows with a spacing of at least AUTO_MIN_SPACING_M; with none, the
thesis's rule (the corridor half-width). The forecast horizon: a column whose
latest ETA lies more than `horizon_s` after the data was taken is reported,
not called clear."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from typing import Any

import numpy as np
import shapely

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import KT_TO_MPS, PlannerSpec
from wxavoid.spec.core.problem import leg_grid
from wxavoid.spec.core.scenario import SPACING_KEY, spacing_request
from wxavoid.spec.core.timing import HORIZON_S, Margin, clearance_m, move_window, set_of_column, set_windows
from wxavoid.spec.ingest.cells_from_grid import RadarCell, select_cells
from wxavoid.spec.ingest.errors import BadArgumentError
from wxavoid.spec.ingest.geojson import CellFeature, iso_utc
from wxavoid.spec.geometry import reduce_outward
from wxavoid.spec.ingest.scans import ObservedScan, cell_dbz
from wxavoid.spec.sim.sets import Columns, Source, weather_sets

AUTO_MIN_SPACING_M = 5000.0     # m: about 2.5 OPERA pixels; a 45° turn at 180 kt and 3°/s needs ~1.4 km
SCAN_INTERVAL_FALLBACK_S = 900.0

Forecaster = Callable[..., list[list[np.ndarray]]]
PlanFn = Callable[[dict[str, Any]], dict[str, Any]]


@dataclass(frozen=True)
class Leg:
    """The leg of a plan scenario in the planner's own frame."""

    doc: dict[str, Any]
    source: tuple[float, float]
    target: tuple[float, float]
    speed_mps: float
    aeqd: Aeqd
    frame: LegFrame

    @staticmethod
    def of(doc: Any, spec: PlannerSpec) -> "Leg":
        if not isinstance(doc, dict):
            raise BadArgumentError("leg", "must be a JSON object with source and target")
        if doc.get("frame", "geo") != "geo":
            raise BadArgumentError("leg.frame", "radar scans need a lon/lat leg (frame geo)")
        pts = []
        for key in ("source", "target"):
            p = doc.get(key)
            if not (isinstance(p, list) and len(p) == 2 and all(type(v) in (int, float) for v in p)):
                raise BadArgumentError(f"leg.{key}", "must be [lon, lat] degrees")
            pts.append((float(p[0]), float(p[1])))
        kt = doc.get("speed_kt", spec.speed_mps / KT_TO_MPS)
        if type(kt) not in (int, float) or not (math.isfinite(kt) and kt > 0.0):
            raise BadArgumentError("leg.speed_kt", f"must be a number > 0 (knots), got {kt!r}")
        aeqd = Aeqd.at_midpoint(pts[0], pts[1], spec.earth_radius_m)
        frame = LegFrame.between(aeqd.forward(*pts[0]), aeqd.forward(*pts[1]))
        return Leg(doc, pts[0], pts[1], float(kt) * KT_TO_MPS, aeqd, frame)

    def to_leg(self, lon: float, lat: float) -> tuple[float, float]:
        return self.frame.to_leg(*self.aeqd.forward(lon, lat))


@dataclass(frozen=True)
class Grid:
    n: int
    spacing_m: float            # the node spacing d
    request_m: float            # what the grid rule divided the leg by (params.spacing_m)
    rule: str


def grid_for(length_m: float, request_m: float, spec: PlannerSpec, rule: str) -> Grid:
    """The grid at a requested spacing (WXA-REQ-010), or the spec's finest if that needs more nodes."""
    grid = leg_grid(length_m, request_m, spec)
    if grid is None:
        request_m = length_m / float(spec.max_grid_side - 1)
        while (grid := leg_grid(length_m, request_m, spec)) is None:
            request_m = math.nextafter(request_m, math.inf)
        rule += f" (capped: spec {spec.name!r} allows at most {spec.max_grid_side} nodes per side)"
    return Grid(grid[0], grid[1], request_m, rule)


def choose_grid(leg: Leg, cells_near: bool, spacing_m: float | None, spec: PlannerSpec) -> Grid:
    """The given spacing; else auto (module docstring)."""
    length = leg.frame.length
    if spacing_m is not None:
        return grid_for(length, spacing_m, spec, f"given: {spacing_m / 1000.0:g} km")
    if not cells_near:
        return grid_for(length, spacing_request(leg.doc.get("params", {}), spec), spec,
                        "auto: no cell near the leg, the thesis's rule (d_corr)")
    return grid_for(length, AUTO_MIN_SPACING_M, spec,
                    f"auto: cells near the leg, the finest grid at >= {AUTO_MIN_SPACING_M / 1000.0:g} km")


def _radar_cells(cells: Sequence[CellFeature]) -> list[RadarCell]:
    return [RadarCell(np.asarray(c.lon, dtype=np.float64), np.asarray(c.lat, dtype=np.float64),
                      cell_dbz(c), float(c.props.get("area_km2") or 0.0), bool(c.props.get("unknown", False)))
            for c in cells]


def near_cells(scan: ObservedScan, leg: Leg, max_cells: int) -> tuple[list[CellFeature], dict[str, Any]]:
    """The scan's cells nearest the leg, at most max_cells (select_cells's rule), and the report."""
    radar = _radar_cells(scan.cells)
    kept, report = select_cells(radar, max_cells, (leg.source, leg.target))
    index = {id(r): c for r, c in zip(radar, scan.cells)}
    return [index[id(r)] for r in kept], report


def _metres(leg: Leg, cells: Sequence[CellFeature], max_vertices: int) -> list[np.ndarray]:
    out = []
    for c in cells:
        ring = np.column_stack([c.lon, c.lat]).astype(np.float64)
        if len(ring) > max_vertices:
            ring = reduce_outward(ring, max_vertices)
        out.append(np.array([leg.aeqd.forward(float(a), float(b)) for a, b in ring]))
    return out


@dataclass
class WeatherPlan:
    """The scenario for one plan and what went into it."""

    scenario: dict[str, Any]
    leg: Leg
    spec: PlannerSpec
    start: datetime
    data_time: datetime
    grid: Grid
    windows: list[tuple[float, float]]         # s after start, per set
    sets: list[list[CellFeature]]
    scans: list[ObservedScan]
    dropped: dict[str, Any] = field(default_factory=dict)
    motion: bool = True

    @property
    def age_s(self) -> float:
        return (self.start - self.data_time).total_seconds()

    def report(self) -> dict[str, Any]:
        """The `weather` block of a plan's JSON."""
        cols = self.grid.n - 1
        sets = []
        for k, (a, b) in enumerate(self.windows, start=1):
            last = k if k < len(self.windows) else cols
            sets.append({"set": k, "columns": [k, last], "cells": len(self.sets[k - 1]),
                         "valid_from": iso_utc(self.start + timedelta(seconds=a)),
                         "valid_to": iso_utc(self.start + timedelta(seconds=b))})
        return {"start": iso_utc(self.start), "data_time": iso_utc(self.data_time), "data_age_s": self.age_s,
                "scans": [{"source": s.source, "time": iso_utc(s.time), "cells": len(s.cells)} for s in self.scans],
                "motion": "Alg. 7 on the newest two scans" if self.motion else "none (one scan: persistence)",
                "grid": {"n": self.grid.n, "spacing_m": self.grid.spacing_m, "rule": self.grid.rule},
                "sets": sets, "dropped": self.dropped}


def _lonlat_ring(leg: Leg, ring: np.ndarray, max_vertices: int) -> np.ndarray | None:
    """A ring in metres as a convex lon/lat ring holding it: the hull in lon/lat (the frame the core
    judges convexity in), grown outward to the vertex limit; None for less than an area."""
    pts = [leg.aeqd.inverse(float(x), float(y)) for x, y in ring]
    hull = shapely.MultiPoint(pts).convex_hull
    if not isinstance(hull, shapely.Polygon) or hull.area <= 0.0:
        return None
    out = np.asarray(shapely.geometry.polygon.orient(hull, 1.0).exterior.coords)[:-1]
    return reduce_outward(out, max_vertices) if len(out) > max_vertices else out


def weather_plan(leg: Leg, scans: Sequence[ObservedScan], start: datetime | None, spacing_m: float | None,
                 forecaster: Forecaster, spec: PlannerSpec, latency_s: float = 0.0,
                 margin: Margin = Margin()) -> WeatherPlan:
    """The plan scenario for a leg from observed scans (module docstring)."""
    if not scans:
        raise BadArgumentError("scans", "no scan given")
    newest = scans[-1]
    start = start if start is not None else newest.time + timedelta(seconds=latency_s)
    if start < newest.time:
        raise BadArgumentError("start", f"{iso_utc(start)} is before the newest scan ({iso_utc(newest.time)}): "
                               "a plan cannot use weather observed after it starts")
    latest, dropped = near_cells(newest, leg, spec.max_cells)
    earlier: list[CellFeature] = []
    T_s, motion = SCAN_INTERVAL_FALLBACK_S, len(scans) >= 2
    if motion:
        earlier, _ = near_cells(scans[-2], leg, spec.max_cells)
        T_s = (newest.time - scans[-2].time).total_seconds()
    grid = choose_grid(leg, cells_near_grid(leg, latest), spacing_m, spec)
    windows = set_windows(grid.n - 1, grid.spacing_m, leg.speed_mps, spec.max_forecasts)
    lim = spec.max_vertices - 1
    cols = Columns(leg.frame, 0, grid.n, grid.spacing_m, leg.speed_mps, (start - newest.time).total_seconds())
    src = Source(_metres(leg, earlier, lim), _metres(leg, latest, lim), T_s, 0.0)
    rings = [[(i, h) for _, i, piece in s if (h := _lonlat_ring(leg, piece, lim)) is not None]
             for s in weather_sets(cols, [src], len(windows), forecaster, margin, spec.max_cells)]
    sets = [[CellFeature([float(v) for v in h[:, 0]], [float(v) for v in h[:, 1]], {**latest[i].props, "set": k})
             for i, h in hs] for k, hs in enumerate(rings, start=1)]
    params = dict(leg.doc.get("params", {}))
    params[SPACING_KEY] = grid.request_m
    scenario = {key: v for key, v in leg.doc.items() if key in ("source", "target", "speed_kt", "previous")}
    scenario["params"] = params
    scenario["forecasts"] = [[{"lon": c.lon, "lat": c.lat} for c in s] for s in sets]
    return WeatherPlan(scenario, leg, spec, start, newest.time, grid, windows, sets, list(scans), dropped, motion)


def cells_near_grid(leg: Leg, cells: Sequence[CellFeature]) -> bool:
    """Does any cell meet the leg's square (at the thesis's spacing: the grid is ±L/2 wide at any spacing)?"""
    half, length = 0.5 * leg.frame.length, leg.frame.length
    box = shapely.box(-half, 0.0, half, length)
    return any(shapely.Polygon([leg.to_leg(a, b) for a, b in zip(c.lon, c.lat)]).intersects(box) for c in cells)


# --- after the plan: what the route meets, judged as the planner judged it -----------------------


def _set_polygons(wp: WeatherPlan) -> list[list[shapely.Polygon]]:
    """Each set's cells in the plan's metres (the frame the route's segments are straight in)."""
    return [[shapely.Polygon([wp.leg.aeqd.forward(x, y) for x, y in zip(c.lon, c.lat)]) for c in s]
            for s in wp.sets]


def _moves(wp: WeatherPlan, result: dict[str, Any]) -> Iterator[tuple[int, int, shapely.LineString, float]]:
    """Each move of the route: (set in force, column ahead, segment in metres, s after the start it begins)."""
    leg, path, nodes = wp.leg, result["path"], result["path_nodes"]
    t = 0.0
    for i in range(1, len(path)):
        seg = shapely.LineString([leg.aeqd.forward(*path[i - 1]), leg.aeqd.forward(*path[i])])
        column = int(nodes[i][0]) - int(nodes[0][0])
        yield set_of_column(column, len(wp.sets)), column, seg, t
        t += seg.length / leg.speed_mps


def route_exposure(wp: WeatherPlan, result: dict[str, Any]) -> dict[str, Any]:
    """Cells the planned route touches in the set in force for each move: count, time, strongest dBZ."""
    hit: set[tuple[int, int]] = set()
    seconds, top = 0.0, None
    polys = _set_polygons(wp)
    for k, _, seg, _ in _moves(wp, result):
        for j, (c, poly) in enumerate(zip(wp.sets[k - 1], polys[k - 1])):
            inter = seg.intersection(poly)
            if inter.is_empty:
                continue
            hit.add((k, j))
            seconds += inter.length / wp.leg.speed_mps
            d = cell_dbz(c)
            top = d if top is None else float(np.fmax(top, d))
    return {"cells": len(hit), "seconds": seconds, "max_dbz": top}


def route_clearance(wp: WeatherPlan, result: dict[str, Any]) -> dict[str, Any] | None:
    """The first move of the route that passes nearer the cells of the set in force than
    wxavoid.spec.core.timing.clearance_m at the move's latest ETA: its time after the start, its column, the
    distance and the clearance wanted; None when the whole route keeps its clearance."""
    polys = _set_polygons(wp)
    for k, column, seg, t in _moves(wp, result):
        if polys[k - 1]:
            dist = min(seg.distance(q) for q in polys[k - 1])
            want = clearance_m(wp.age_s + t + seg.length / wp.leg.speed_mps)
            if dist < want:
                return {"t_s": t, "column": column, "distance_m": dist, "clearance_m": want}
    return None


def horizon_columns(wp: WeatherPlan, horizon_s: float) -> tuple[int, float] | None:
    """(first column, latest ETA after the data) of the columns whose latest ETA lies beyond the horizon."""
    d, v, cols = wp.grid.spacing_m, wp.leg.speed_mps, wp.grid.n - 1
    late = [j for j in range(1, cols + 1) if wp.age_s + move_window(j, j, d, v)[1] > horizon_s]
    return (late[0], wp.age_s + move_window(cols, cols, d, v)[1]) if late else None


def _warning(code: str, fld: str, message: str) -> dict[str, str]:
    return {"code": code, "field": fld, "message": message}


def weather_warnings(wp: WeatherPlan, result: dict[str, Any], horizon_s: float,
                     needed: Grid | None | str, near: dict[str, Any] | None = None) -> list[dict[str, str]]:
    """What a route planned from scans must say (nothing silent): weather met, horizon, persistence, drops."""
    out = []
    if result["through_weather"]:
        e = route_exposure(wp, result)
        top = "unknown" if e["max_dbz"] is None or math.isnan(e["max_dbz"]) else f"{e['max_dbz']:.1f} dBZ"
        need = ("no spacing the spec allows gives a clear route" if needed is None or isinstance(needed, str)
                else f"a spacing of {needed.spacing_m / 1000.0:.3f} km (grid {needed.n}x{needed.n}) would give one")
        out.append(_warning("route_through_weather", "forecasts", (
            f"the route crosses {e['cells']} forecast cell(s) for {e['seconds']:.0f} s, strongest {top}, at a "
            f"grid spacing of {wp.grid.spacing_m / 1000.0:.3f} km: {need}")))
    if near is not None:
        out.append(_warning("weather_near_route", "forecasts", (
            f"clear of the forecast cells, but not by the clearance that makes that likely to hold: "
            f"{near['t_s'] / 60.0:.0f} min after the start (column {near['column']}) the route passes "
            f"{near['distance_m'] / 1000.0:.1f} km from a forecast cell where Alg. 7 misses by more than "
            f"{near['clearance_m'] / 1000.0:.1f} km in 1 of 10 cases: the route is not called clear")))
    late = horizon_columns(wp, horizon_s)
    if late is not None:
        out.append(_warning("beyond_forecast_horizon", "start", (
            f"columns {late[0]}-{wp.grid.n - 1} are reached up to {late[1]:.0f} s after the data time "
            f"{iso_utc(wp.data_time)}, beyond the {horizon_s:.0f} s forecast horizon: judged against the "
            "extrapolated cells, which may not hold")))
    if not wp.motion:
        out.append(_warning("no_motion", "scans", (
            "one scan only: cells are kept where they were observed (persistence) for every column")))
    if wp.dropped.get("dropped"):
        r = wp.dropped
        out.append(_warning("cells_dropped", "scans", (
            f"{r['dropped']} cell(s) of the newest scan ({r['dropped_area_km2']:.0f} km^2) left out at the spec's "
            f"limit of {wp.spec.max_cells}; the nearest lies {r.get('nearest_dropped_km') or 0.0:.1f} km from the leg")))
    return out


def finer_grids(wp: WeatherPlan) -> list[float]:
    """Spacings to try when the route meets weather: halvings of d, then the spec's finest grid."""
    finest = wp.leg.frame.length / float(wp.spec.max_grid_side - 1)
    if wp.grid.spacing_m <= finest * (1.0 + 1e-9):
        return []
    out, d = [], wp.grid.spacing_m / 2.0
    while d > finest:
        out.append(d)
        d /= 2.0
    return out + [finest]


def plan_from_scans(leg: Leg, scans: Sequence[ObservedScan], start: datetime | None, spacing_m: float | None,
                    forecaster: Forecaster, plan_fn: PlanFn, spec: PlannerSpec, latency_s: float = 0.0,
                    horizon_s: float = HORIZON_S, margin: Margin = Margin()) -> tuple[dict[str, Any], WeatherPlan]:
    """Plan a leg from scans: the result with its `weather` report and warnings (module docstring)."""
    wp = weather_plan(leg, scans, start, spacing_m, forecaster, spec, latency_s, margin)
    res = plan_fn(wp.scenario)
    needed: Grid | None | str = "not searched"
    if res["through_weather"]:
        needed = None
        for d in finer_grids(wp):
            trial = weather_plan(leg, scans, wp.start, d, forecaster, spec, latency_s, margin)
            if not plan_fn(trial.scenario)["through_weather"]:
                needed = trial.grid
                break
    near = None if res["through_weather"] else route_clearance(wp, res)
    res["warnings"] = list(res.get("warnings", [])) + weather_warnings(wp, res, horizon_s, needed, near)
    res["clear"] = not res["through_weather"] and near is None
    res["weather"] = wp.report()
    res["weather"]["clearance"] = near
    return res, wp


def given_sets_warnings(cells: Sequence[CellFeature], result: dict[str, Any], start: datetime | None,
                        speed_mps: float) -> list[dict[str, str]]:
    """`plan --weather`: each given set's `time` against the ETAs of the columns it judges (start: --start,
    else the forecast's `data_time`, else the earliest time given). A set that does not cover its
    columns' ETAs is flagged, not silently used."""
    from wxavoid.spec.ingest.geojson import parse_time

    times: dict[int, list[datetime]] = {}
    for c in cells:
        if "time" in c.props:
            times.setdefault(c.set, []).append(parse_time(str(c.props["time"]), "weather.properties.time"))
    if not times:
        return [_warning("weather_time_unknown", "weather", "the weather sets carry no `time`: no column's ETA "
                         "could be checked against them")]
    n_sets = max(c.set for c in cells)
    data = [parse_time(str(c.props["data_time"]), "weather.properties.data_time") for c in cells if "data_time" in c.props]
    start = start if start is not None else min(data) if data else min(min(t) for t in times.values())
    g = result["grid"]
    cols = int(g["n"]) - 1 - int(result["path_nodes"][0][0])
    out = []
    for k, (a, b) in enumerate(set_windows(cols, float(g["spacing_m"]), speed_mps, n_sets), start=1):
        have = times.get(k)
        if not have:
            continue
        lo, hi = start + timedelta(seconds=a), start + timedelta(seconds=b)
        first, last = min(have), max(have)
        if first > lo + timedelta(seconds=60) or last < hi - timedelta(seconds=60):
            span = iso_utc(first) if first == last else f"{iso_utc(first)}-{iso_utc(last)}"
            end = k if k < min(n_sets, cols) else cols
            out.append(_warning("weather_time_mismatch", f"weather.set {k}", (
                f"set {k} holds weather valid at {span} but judges columns {k}-{end}, flown {iso_utc(lo)}-"
                f"{iso_utc(hi)} (up to {max((first - lo).total_seconds(), (hi - last).total_seconds(), 0.0):.0f} s "
                "from its time): use `plan --scans` for sets made at the planner's own ETAs")))
    return out
