"""Route files for an FMS, an EFB or a map tool: KML 2.2, GPX 1.1 and a waypoint list (CSV, JSON).

One model, `ExportRoute`: named points (lon, lat, t_s after the start) in route order, the start
time (None: times are relative), the full path of the route with each move's weather flag (KML
draws those moves red) and, for closed-loop runs, the flown track ((k, 3): lon, lat, t_s). Built
from the view of a plan (`ExportRoute.from_plan_view`) or given directly
(`ExportRoute(name, start, points, track)`).

`waypoints(route)` is the one table every writer shows (WAYPOINT_COLUMNS):

    name            WP00, WP01, ... in route order: WP00 is the start (a plan's source), the last the end
    role            start | turn | waypoint | end (waypoint: a point passed straight, its turn rounds to 0)
    eta_utc         ISO 8601 UTC with Z (milliseconds when not whole); empty (JSON null) without a start time
    t_s             s after the start, to 1 ms
    lat_deg         rounded to 1e-7 deg (about 1 cm); distances and tracks are those of the rounded points
    lon_deg         idem, in [-180, 180) (GPX's range: 180 is written -180), in every export
    leg_m           WGS-84 geodesic distance from the previous waypoint (0 at the first), to 1 mm
    cum_m           the legs summed up to here, to 1 mm
    track_deg_true  initial true track of the geodesic to the next waypoint, [0, 360), to 0.01 deg; empty at the end
    turn_deg        change of true track here (arrival -> departure), + right, to 0.01 deg; 0 at the ends

A point at the same rounded position as the one before it is merged into it. Every number is
formatted explicitly (never a float's repr): positions in degrees carry at most 7 decimals. Every
file is written to a temporary file beside it, then renamed into place (os.replace): a reader
never sees half a file; an unwritable path raises OSError."""

from __future__ import annotations

import csv
import io
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.export.view import PlanView
from wxavoid.spec.files import atomic_write
from wxavoid.spec.ingest.geojson import DEG_DECIMALS, round_deg

KML_NS = "http://www.opengis.net/kml/2.2"
GPX_NS = "http://www.topografix.com/GPX/1/1"
GPX_SCHEMA_LOCATION = f"{GPX_NS} http://www.topografix.com/GPX/1/1/gpx.xsd"
XSI_NS = "http://www.w3.org/2001/XMLSchema-instance"
CREATOR = "wxavoid"

M_DECIMALS = 3            # distances: 1 mm
ANGLE_DECIMALS = 2        # tracks and turns: 0.01 deg
S_DECIMALS = 3            # times: 1 ms

WAYPOINT_COLUMNS: tuple[str, ...] = ("name", "role", "eta_utc", "t_s", "lat_deg", "lon_deg", "leg_m", "cum_m",
                                     "track_deg_true", "turn_deg")
COLUMN_MEANING: dict[str, str] = {
    "name": "waypoint name, WP00 = the start",
    "role": "start | turn | waypoint (no turn) | end",
    "eta_utc": "ISO 8601 UTC (null: times relative to the start)",
    "t_s": "s after the start",
    "lat_deg": "latitude, deg WGS-84, 7 decimals",
    "lon_deg": "longitude, deg WGS-84, 7 decimals",
    "leg_m": "WGS-84 geodesic distance from the previous waypoint, m",
    "cum_m": "distance from the start along the route, m",
    "track_deg_true": "initial true track to the next waypoint, deg [0, 360) (null at the end)",
    "turn_deg": "change of true track here, deg, + right",
}

# KML colours are aabbggrr.
_KML_STYLES = {"route": ("ff00a5ff", 3), "weather": ("ff0000ff", 5), "flown": ("ffff7f00", 2)}

Fix = tuple[float, float, float]      # lon, lat, t_s


@dataclass(frozen=True)
class Waypoint:
    """One row of the waypoint list (module docstring)."""

    name: str
    role: str
    lon: float             # rounded to 1e-7 deg
    lat: float
    t_s: float
    eta: datetime | None
    leg_m: float
    cum_m: float
    track_deg: float | None
    turn_deg: float


def _finite(fld: str, v: Any) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ValueError(f"{fld}: {v!r} is not a number") from None
    if not math.isfinite(x):
        raise ValueError(f"{fld}: {v!r} is not finite")
    return x


def _lonlat(fld: str, lon: Any, lat: Any) -> tuple[float, float]:
    x, y = _finite(f"{fld}.lon", lon), _finite(f"{fld}.lat", lat)
    if not -180.0 <= x <= 180.0:
        raise ValueError(f"{fld}.lon: {x!r} outside [-180, 180] deg")
    if not -90.0 <= y <= 90.0:
        raise ValueError(f"{fld}.lat: {y!r} outside [-90, 90] deg")
    return x, y


def _fixes(fld: str, rows: Iterable[Sequence[Any]]) -> tuple[Fix, ...]:
    """Checked (lon, lat, t_s) rows: degrees in range, finite times that never decrease."""
    out: list[Fix] = []
    for i, row in enumerate(rows):
        if len(row) != 3:
            raise ValueError(f"{fld}[{i}]: need (lon, lat, t_s), got {len(row)} values")
        lon, lat = _lonlat(f"{fld}[{i}]", row[0], row[1])
        t = _finite(f"{fld}[{i}].t_s", row[2])
        if out and t < out[-1][2]:
            raise ValueError(f"{fld}[{i}].t_s: {t!r} is before the previous point's {out[-1][2]!r}")
        out.append((lon, lat, t))
    if len(out) < 2:
        raise ValueError(f"{fld}: need at least 2 points, got {len(out)}")
    return tuple(out)


def _utc(fld: str, t: datetime | None) -> datetime | None:
    if t is None:
        return None
    if not isinstance(t, datetime) or t.tzinfo is None:
        raise ValueError(f"{fld}: need a timezone-aware datetime, got {t!r}")
    return t.astimezone(timezone.utc)


@dataclass(frozen=True, eq=False)
class ExportRoute:
    """A route to export: `points` (lon, lat, t_s after `start`) are its waypoints; `path` (lon, lat)
    the full line drawn, with `in_weather[i]` for the move path[i] -> path[i + 1] (default: the
    points, no weather); `track` an optional flown track (k, 3): lon, lat, t_s."""

    name: str
    start: datetime | None
    points: Sequence[Sequence[float]]
    track: Any = None
    path: Sequence[Sequence[float]] | None = None
    in_weather: Sequence[bool] | None = None
    description: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"name: need a non-empty string, got {self.name!r}")
        set_ = object.__setattr__
        set_(self, "start", _utc("start", self.start))
        points = _fixes("points", self.points)
        set_(self, "points", points)
        set_(self, "track", _track(self.track))
        path = tuple(_lonlat(f"path[{i}]", p[0], p[1]) for i, p in enumerate(self.path)) \
            if self.path is not None else tuple((f[0], f[1]) for f in points)
        if len(path) < 2:
            raise ValueError(f"path: need at least 2 points, got {len(path)}")
        wx = tuple(bool(w) for w in self.in_weather) if self.in_weather is not None else (False,) * (len(path) - 1)
        if len(wx) != len(path) - 1:
            raise ValueError(f"in_weather: need one flag per move ({len(path) - 1}), got {len(wx)}")
        set_(self, "path", path)
        set_(self, "in_weather", wx)

    @classmethod
    def from_plan_view(cls, view: PlanView, track: Any = None) -> ExportRoute:
        """The route of one plan: its turn points (with their times), every move with the planner's
        weather judgement of it. Exports are in lon/lat: a local-frame plan raises ValueError."""
        if view.frame != "geo":
            raise ValueError(f"scenario.frame: route exports need the geo frame (lon/lat), got {view.frame!r}")
        if not view.turn_points:
            raise ValueError("path: the plan has no route to export")
        title = view.title().splitlines()
        path = [m.a for m in view.moves] + [view.moves[-1].b] if view.moves else None
        return cls(name=title[0], start=view.start, points=[(t.lon, t.lat, t.t_s) for t in view.turn_points],
                   track=track, path=path, in_weather=[m.weather for m in view.moves] if view.moves else None,
                   description="\n".join(title[1:]))

    def eta(self, t_s: float) -> datetime | None:
        """The UTC time `t_s` s after the start (None without a start time)."""
        return None if self.start is None else self.start + timedelta(seconds=t_s)


def _track(track: Any) -> np.ndarray | None:
    if track is None:
        return None
    try:
        arr = np.array(track, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("track: need a (k, 3) array of lon, lat, t_s") from None
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"track: need a (k, 3) array of lon, lat, t_s, got shape {arr.shape}")
    arr = np.array(_fixes("track", arr.tolist()), dtype=np.float64)
    arr.setflags(write=False)
    return arr


# ---------------------------------------------------------------- the waypoint list

_GEOD: Any = None


def _geod() -> Any:
    global _GEOD
    if _GEOD is None:
        from pyproj import Geod

        _GEOD = Geod(ellps="WGS84")
    return _GEOD


def lon7(lon: float) -> float:
    """A longitude rounded to 1e-7 deg (wxavoid.spec.ingest.geojson.round_deg), in [-180, 180) (GPX's range:
    180 is -180)."""
    r = round_deg(lon)
    return r - 360.0 if r >= 180.0 else r


def lat7(lat: float) -> float:
    """A latitude rounded to 1e-7 deg (wxavoid.spec.ingest.geojson.round_deg)."""
    return round_deg(lat)


def _rounded(fixes: Sequence[Fix]) -> list[Fix]:
    """Positions rounded to 1e-7 deg; a point at the previous one's rounded position is merged into it."""
    out: list[Fix] = []
    for lon, lat, t in fixes:
        p = (lon7(lon), lat7(lat), t)
        if not out or p[:2] != out[-1][:2]:
            out.append(p)
    return out


def _wrap180(a: float) -> float:
    a = math.fmod(a + 180.0, 360.0)
    return (a + 360.0 if a < 0.0 else a) - 180.0


def geodesic_legs(pts: Sequence[Fix]) -> tuple[list[float], list[float], list[float]]:
    """Per leg i -> i+1 of (lon, lat, ...) points: WGS-84 distance (m), initial true track and true
    track on arrival (deg). The one geodesy of every export and of the HTML page's popups."""
    if len(pts) < 2:
        return [], [], []
    lon, lat = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])
    az12, az21, dist = _geod().inv(lon[:-1], lat[:-1], lon[1:], lat[1:])
    arrive = [float(a) + 180.0 for a in np.atleast_1d(az21)]
    return [float(d) for d in np.atleast_1d(dist)], [float(a) for a in np.atleast_1d(az12)], arrive


def waypoints(route: ExportRoute) -> tuple[Waypoint, ...]:
    """The waypoint list of `route` (module docstring: names, rounding, geodesics)."""
    pts = _rounded(route.points)
    dist, depart, arrive = geodesic_legs(pts)
    width = max(2, len(str(len(pts) - 1)))
    out, cum = [], 0.0
    for i, (lon, lat, t) in enumerate(pts):
        leg = dist[i - 1] if i > 0 else 0.0
        cum += leg
        last = i == len(pts) - 1
        track = None if last else depart[i] % 360.0
        turn = _wrap180(depart[i] - arrive[i - 1]) if 0 < i < len(pts) - 1 else 0.0
        role = "start" if i == 0 else "end" if last else "turn" if round(turn, ANGLE_DECIMALS) else "waypoint"
        out.append(Waypoint(f"WP{i:0{width}d}", role, lon, lat, t, route.eta(t), leg, cum, track, turn))
    return tuple(out)


def waypoints_of(view: PlanView) -> tuple[Waypoint, ...]:
    """The waypoint list of one plan (its turn points)."""
    return waypoints(ExportRoute.from_plan_view(view))


# ---------------------------------------------------------------- number and time formats

def fmt(x: float, decimals: int) -> str:
    """`x` with at most `decimals` decimals, trailing zeros dropped (at least one decimal; no -0)."""
    s = f"{x:.{decimals}f}"
    if float(s) == 0.0:
        s = f"{0.0:.{decimals}f}"
    s = s.rstrip("0")
    return s + "0" if s.endswith(".") else s


def deg(x: float) -> str:
    """A position in degrees, to 1e-7."""
    return fmt(x, DEG_DECIMALS)


def angle(x: float) -> str:
    """A track in [0, 360) to 0.01 deg (359.996 is 0.0)."""
    a = float(fmt(x % 360.0, ANGLE_DECIMALS)) % 360.0
    return fmt(a, ANGLE_DECIMALS)


def iso_z(t: datetime) -> str:
    """ISO 8601 UTC with Z, rounded to the millisecond (milliseconds shown when not whole)."""
    u = t.astimezone(timezone.utc)
    us = round(u.microsecond / 1000.0) * 1000
    u = u.replace(microsecond=0) + timedelta(microseconds=us)
    return u.replace(tzinfo=None).isoformat(timespec="seconds" if u.microsecond == 0 else "milliseconds") + "Z"


def _row(w: Waypoint) -> dict[str, str | None]:
    """One waypoint's fields as text (None: no value)."""
    return {
        "name": w.name, "role": w.role, "eta_utc": iso_z(w.eta) if w.eta is not None else None,
        "t_s": fmt(w.t_s, S_DECIMALS), "lat_deg": deg(w.lat), "lon_deg": deg(w.lon),
        "leg_m": fmt(w.leg_m, M_DECIMALS), "cum_m": fmt(w.cum_m, M_DECIMALS),
        "track_deg_true": angle(w.track_deg) if w.track_deg is not None else None,
        "turn_deg": fmt(w.turn_deg, ANGLE_DECIMALS),
    }


def _when(route: ExportRoute, t_s: float) -> str:
    """`t_s` as an ETA, or without a start time as "T+mm:ss" after the start."""
    eta = route.eta(t_s)
    if eta is not None:
        return iso_z(eta)
    m, s = divmod(t_s, 60.0)
    return f"T+{int(m):02d}:{fmt(s, 1).zfill(4)}"


def _summary(route: ExportRoute, w: Waypoint) -> str:
    """A waypoint in words (KML description, GPX desc)."""
    parts = [f"ETA {_when(route, w.t_s)}", f"leg {fmt(w.leg_m / 1000.0, 3)} km",
             f"{fmt(w.cum_m / 1000.0, 3)} km from the start"]
    if w.track_deg is not None:
        parts.append(f"track {angle(w.track_deg)} deg true")
    if w.role == "turn":
        parts.append(f"turn {fmt(abs(w.turn_deg), ANGLE_DECIMALS)} deg {'right' if w.turn_deg >= 0 else 'left'}")
    return "; ".join(parts)


# ---------------------------------------------------------------- writing (wxavoid.spec.files.atomic_write)

def _sub(parent: ET.Element, tag: str, text: str | None = None, **attrib: str) -> ET.Element:
    e = ET.SubElement(parent, tag, attrib)
    if text is not None:
        e.text = text
    return e


def _xml(root: ET.Element) -> bytes:
    ET.indent(root, space=" ")
    buf = io.BytesIO()
    ET.ElementTree(root).write(buf, encoding="UTF-8", xml_declaration=True)
    return buf.getvalue() + b"\n"


def _coords(pts: Iterable[Sequence[float]]) -> str:
    return " ".join(f"{deg(lon7(p[0]))},{deg(lat7(p[1]))}" for p in pts)


def _runs(route: ExportRoute) -> list[list[Sequence[float]]]:
    """The maximal runs of consecutive moves in weather, each as its points."""
    runs: list[list[Sequence[float]]] = []
    path, wx = route.path, route.in_weather
    assert path is not None and wx is not None
    for i, hit in enumerate(wx):
        if not hit:
            continue
        if runs and i > 0 and wx[i - 1]:
            runs[-1].append(path[i + 1])
        else:
            runs.append([path[i], path[i + 1]])
    return runs


def _kml_line(folder: ET.Element, name: str, style: str, pts: Sequence[Sequence[float]],
              span: tuple[datetime, datetime] | None = None, description: str | None = None) -> None:
    pm = _sub(folder, "Placemark")
    _sub(pm, "name", name)
    if description:
        _sub(pm, "description", description)
    if span is not None:
        ts = _sub(pm, "TimeSpan")
        _sub(ts, "begin", iso_z(span[0]))
        _sub(ts, "end", iso_z(span[1]))
    _sub(pm, "styleUrl", f"#{style}")
    ls = _sub(pm, "LineString")
    _sub(ls, "tessellate", "1")
    _sub(ls, "coordinates", _coords(pts))


def _kml_point(folder: ET.Element, route: ExportRoute, w: Waypoint) -> None:
    pm = _sub(folder, "Placemark")
    _sub(pm, "name", w.name)
    _sub(pm, "description", _summary(route, w))
    if w.eta is not None:
        _sub(_sub(pm, "TimeStamp"), "when", iso_z(w.eta))
    _sub(pm, "styleUrl", "#turn")
    data = _sub(pm, "ExtendedData")
    for k, v in _row(w).items():
        if v is not None:
            _sub(_sub(data, "Data", name=k), "value", v)
    _sub(_sub(pm, "Point"), "coordinates", f"{deg(w.lon)},{deg(w.lat)}")


def _span(route: ExportRoute, t0: float, t1: float) -> tuple[datetime, datetime] | None:
    a, b = route.eta(t0), route.eta(t1)
    return (a, b) if a is not None and b is not None else None


def kml_document(route: ExportRoute, track: Any = None) -> bytes:
    """The KML 2.2 text of `route` (and a flown `track`, default route.track)."""
    trk = _track(track) if track is not None else route.track
    wps = waypoints(route)
    root = ET.Element("kml", xmlns=KML_NS)
    doc = _sub(root, "Document")
    _sub(doc, "name", route.name)
    _sub(doc, "open", "1")
    times = "times UTC" if route.start is not None else "times after the start (no start time given)"
    _sub(doc, "description", "; ".join(s for s in (route.description, times) if s))
    for sid, (colour, width) in _KML_STYLES.items():
        ls = _sub(_sub(doc, "Style", id=sid), "LineStyle")
        _sub(ls, "color", colour)
        _sub(ls, "width", str(width))
    _sub(_sub(_sub(doc, "Style", id="turn"), "IconStyle"), "scale", "0.8")
    lines = _sub(doc, "Folder")
    _sub(lines, "name", "Route")
    _kml_line(lines, "route", "route", route.path or (), _span(route, wps[0].t_s, wps[-1].t_s))
    for k, run in enumerate(_runs(route), start=1):
        _kml_line(lines, f"through weather {k}", "weather", run,
                  description="moves the planner judged to meet weather")
    if trk is not None:
        _kml_line(lines, "flown track", "flown", trk.tolist(), _span(route, float(trk[0, 2]), float(trk[-1, 2])))
    pts = _sub(doc, "Folder")
    _sub(pts, "name", "Waypoints")
    for w in wps:
        _kml_point(pts, route, w)
    return _xml(root)


def gpx_document(route: ExportRoute, track: Any = None) -> bytes:
    """The GPX 1.1 text of `route`: <rte> of its waypoints, <trk> of a flown `track` (default route.track)."""
    trk = _track(track) if track is not None else route.track
    wps = waypoints(route)
    root = ET.Element("gpx", {"version": "1.1", "creator": CREATOR, "xmlns": GPX_NS, "xmlns:xsi": XSI_NS,
                              "xsi:schemaLocation": GPX_SCHEMA_LOCATION})
    meta = _sub(root, "metadata")
    _sub(meta, "name", route.name)
    if route.description:
        _sub(meta, "desc", route.description)
    lons = [w.lon for w in wps] + ([] if trk is None else [lon7(float(x)) for x in trk[:, 0]])
    lats = [w.lat for w in wps] + ([] if trk is None else [lat7(float(y)) for y in trk[:, 1]])
    _sub(meta, "bounds", minlat=deg(min(lats)), minlon=deg(min(lons)), maxlat=deg(max(lats)), maxlon=deg(max(lons)))
    rte = _sub(root, "rte")
    _sub(rte, "name", route.name)
    for w in wps:
        pt = _sub(rte, "rtept", lat=deg(w.lat), lon=deg(w.lon))
        if w.eta is not None:
            _sub(pt, "time", iso_z(w.eta))
        _sub(pt, "name", w.name)
        _sub(pt, "desc", _summary(route, w))
        _sub(pt, "type", w.role)
    if trk is not None:
        t = _sub(root, "trk")
        _sub(t, "name", "flown track")
        seg = _sub(t, "trkseg")
        for lon, lat, ts in trk.tolist():
            pt = _sub(seg, "trkpt", lat=deg(lat7(lat)), lon=deg(lon7(lon)))
            eta = route.eta(ts)
            if eta is not None:
                _sub(pt, "time", iso_z(eta))
    return _xml(root)


def waypoints_csv(route: ExportRoute) -> bytes:
    """The waypoint list as CSV: a header row of WAYPOINT_COLUMNS (units in the names), one row each."""
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(WAYPOINT_COLUMNS)
    for w in waypoints(route):
        row = _row(w)
        out.writerow(["" if row[c] is None else row[c] for c in WAYPOINT_COLUMNS])
    return buf.getvalue().encode("utf-8")


def _json_str(s: str | None) -> str:
    import json

    return json.dumps(s, ensure_ascii=False)


_TEXT_COLUMNS = frozenset({"name", "role", "eta_utc"})


def waypoints_json(route: ExportRoute) -> bytes:
    """The waypoint list as JSON: {"name", "start_utc", "columns": {column: meaning}, "waypoints": [...]},
    each waypoint an object of WAYPOINT_COLUMNS (numbers written with the CSV's digits)."""
    def value(col: str, v: str | None) -> str:
        return "null" if v is None else _json_str(v) if col in _TEXT_COLUMNS else v

    rows = []
    for w in waypoints(route):
        r = _row(w)
        rows.append("    {" + ", ".join(f"{_json_str(c)}: {value(c, r[c])}" for c in WAYPOINT_COLUMNS) + "}")
    cols = ",\n".join(f"    {_json_str(c)}: {_json_str(COLUMN_MEANING[c])}" for c in WAYPOINT_COLUMNS)
    start = _json_str(iso_z(route.start)) if route.start is not None else "null"
    text = (f'{{\n  "name": {_json_str(route.name)},\n  "start_utc": {start},\n  "columns": {{\n{cols}\n  }},\n'
            f'  "waypoints": [\n' + ",\n".join(rows) + "\n  ]\n}\n")
    return text.encode("utf-8")


def write_kml(path: str | os.PathLike[str], route: ExportRoute, track: Any = None) -> Path:
    """Write the KML 2.2 file of `route` (kml_document); the path written."""
    return atomic_write(path, kml_document(route, track))


def write_gpx(path: str | os.PathLike[str], route: ExportRoute, track: Any = None) -> Path:
    """Write the GPX 1.1 file of `route` (gpx_document); the path written."""
    return atomic_write(path, gpx_document(route, track))


def write_waypoints_csv(path: str | os.PathLike[str], route: ExportRoute) -> Path:
    """Write the waypoint list as CSV (waypoints_csv); the path written."""
    return atomic_write(path, waypoints_csv(route))


def write_waypoints_json(path: str | os.PathLike[str], route: ExportRoute) -> Path:
    """Write the waypoint list as JSON (waypoints_json); the path written."""
    return atomic_write(path, waypoints_json(route))
