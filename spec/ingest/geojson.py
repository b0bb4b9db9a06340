"""GeoJSON (RFC 7946) for cells, forecasts and routes.

Cells: a FeatureCollection, one Polygon per cell, exterior ring counter-
clockwise, [lon, lat], closed; properties `id`, `time` (ISO 8601 UTC),
`threshold_dbz`, `max_dbz`, `area_km2`, `source`, and for forecasts `set`
(1..n) and `velocity_mps` [east, north]. Reading groups features by `set`
(default 1) into the scenario's `forecasts`: a list of sets, each a list of
`{"lon": [...], "lat": [...]}` without the closing vertex. Cells of regions
without radar coverage (`--nodata unknown`) carry `"unknown": true` and
`max_dbz` null. Features of kind `coverage_gap` (`--nodata gap`) describe
no-coverage regions and are not cells: readers skip them. Files above
MAX_FILE_BYTES, not UTF-8, not JSON or nested too deeply are GeoJSONErrors."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.json_text import loads
from wxavoid.spec.ingest.errors import GeoJSONError
from wxavoid.spec.files import atomic_write_text

MAX_FILE_BYTES = 64 * 1024 * 1024
NOT_CELL_KINDS = ("coverage_gap",)     # features that describe the data, not weather
YEARS = (1900, 2200)                   # plausible data times (later arithmetic must not overflow)


def iso_utc(t: datetime) -> str:
    """ISO 8601 UTC with a Z suffix (seconds, or milliseconds when not whole)."""
    u = t.astimezone(timezone.utc)
    spec = "seconds" if u.microsecond == 0 else "milliseconds"
    return u.replace(tzinfo=None).isoformat(timespec=spec) + "Z"


def parse_time(text: str, field: str) -> datetime:
    """Inverse of iso_utc (any ISO 8601 with an offset; none means UTC)."""
    try:
        t = datetime.fromisoformat(str(text).replace("Z", "+00:00"))
    except (ValueError, OverflowError):
        raise GeoJSONError(field, f"{text!r} is not an ISO 8601 time") from None
    t = t.replace(tzinfo=timezone.utc) if t.tzinfo is None else t.astimezone(timezone.utc)
    if not YEARS[0] <= t.year <= YEARS[1]:
        raise GeoJSONError(field, f"{text!r} is not a time in the years {YEARS[0]}..{YEARS[1]}")
    return t


DEG_DECIMALS = 7          # positions written out: 1e-7 deg (about 1 cm)


def round_deg(v: float) -> float:
    """A coordinate as every export writes it: to 1e-7 deg, no -0.0 (no 49.300000000000004)."""
    return round(float(v), DEG_DECIMALS) + 0.0


def ccw_ring(lon: Any, lat: Any) -> list[list[float]]:
    """Closed counter-clockwise ring [[lon, lat], ...] (a given closing vertex is not repeated)."""
    pts = np.column_stack([np.asarray(lon, dtype=np.float64), np.asarray(lat, dtype=np.float64)])
    if len(pts) >= 2 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    x, y = pts[:, 0], pts[:, 1]
    if float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)) < 0.0:
        pts = np.concatenate([pts[:1], pts[:0:-1]])      # reverse, keeping the first vertex
    return [[float(a), float(b)] for a, b in pts] + [[float(pts[0, 0]), float(pts[0, 1])]]


def polygon_feature(lon: Any, lat: Any, props: dict[str, Any]) -> dict[str, Any]:
    return {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [ccw_ring(lon, lat)]},
            "properties": props}


def collection(features: list[dict[str, Any]]) -> dict[str, Any]:
    return {"type": "FeatureCollection", "features": features}


@dataclass(frozen=True)
class CellFeature:
    """A cell read back: CCW ring without the closing vertex, and its properties."""

    lon: list[float]
    lat: list[float]
    props: dict[str, Any]

    @property
    def set(self) -> int:
        return int(self.props.get("set", 1))


def _position(v: Any, field: str) -> tuple[float, float]:
    if not isinstance(v, list) or len(v) < 2 or any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in v[:2]):
        raise GeoJSONError(field, "must be a position [lon, lat] of numbers")
    lon, lat = float(v[0]), float(v[1])
    if not (math.isfinite(lon) and math.isfinite(lat) and -180.0 <= lon <= 180.0 and -90.0 <= lat <= 90.0):
        raise GeoJSONError(field, f"[{lon!r}, {lat!r}] outside lon [-180, 180], lat [-90, 90]")
    return lon, lat


def _ring(geom: Any, field: str) -> list[tuple[float, float]]:
    if not isinstance(geom, dict) or geom.get("type") != "Polygon":
        raise GeoJSONError(f"{field}.geometry", "must be a Polygon")
    rings = geom.get("coordinates")
    if not isinstance(rings, list) or len(rings) != 1:
        raise GeoJSONError(f"{field}.geometry.coordinates", "must hold exactly one ring (cells have no holes)")
    ring = rings[0]
    if not isinstance(ring, list) or len(ring) < 4:
        raise GeoJSONError(f"{field}.geometry.coordinates[0]", "must be a closed ring of at least 4 positions")
    pts = [_position(p, f"{field}.geometry.coordinates[0][{i}]") for i, p in enumerate(ring)]
    if pts[0] != pts[-1]:
        raise GeoJSONError(f"{field}.geometry.coordinates[0]", "is not closed (last position != first)")
    return pts


def read_features(doc: Any, name: str = "geojson") -> list[CellFeature]:
    """Validate a cell FeatureCollection and return its cells (CCW, open rings)."""
    if not isinstance(doc, dict) or doc.get("type") != "FeatureCollection":
        raise GeoJSONError(f"{name}.type", "must be a FeatureCollection")
    feats = doc.get("features")
    if not isinstance(feats, list):
        raise GeoJSONError(f"{name}.features", "must be a list")
    out = []
    for i, f in enumerate(feats):
        field = f"{name}.features[{i}]"
        if not isinstance(f, dict) or f.get("type") != "Feature":
            raise GeoJSONError(field, "must be a Feature")
        props = f.get("properties") or {}
        if not isinstance(props, dict):
            raise GeoJSONError(f"{field}.properties", "must be an object or null")
        if props.get("kind") in NOT_CELL_KINDS:
            continue
        s = props.get("set", 1)
        if isinstance(s, bool) or not isinstance(s, int) or s < 1:
            raise GeoJSONError(f"{field}.properties.set", f"must be an integer >= 1, got {s!r}")
        pts = _ring(f.get("geometry"), field)
        ring = ccw_ring([p[0] for p in pts], [p[1] for p in pts])
        out.append(CellFeature([p[0] for p in ring[:-1]], [p[1] for p in ring[:-1]], props))
    return out


def weather_sets(cells: list[CellFeature], name: str = "geojson") -> list[list[dict[str, list[float]]]]:
    """Cells grouped by `set` (1..n, none missing) -> the scenario's `forecasts`."""
    if not cells:
        raise GeoJSONError(f"{name}.features", "holds no cell")
    n = max(c.set for c in cells)
    if n > len(cells):      # some set is empty: name the first ones without allocating n sets
        present, top = {c.set for c in cells}, len(cells) + 1
        missing = [k for k in range(1, top + 1) if k not in present]
        raise GeoJSONError(f"{name}.features", f"sets {missing}{' ...' if n > top else ''} are empty "
                           f"(sets must run 1..{n})")
    sets: list[list[dict[str, list[float]]]] = [[] for _ in range(n)]
    for c in cells:
        sets[c.set - 1].append({"lon": list(c.lon), "lat": list(c.lat)})
    empty = [k + 1 for k, s in enumerate(sets) if not s]
    if empty:
        raise GeoJSONError(f"{name}.features", f"sets {empty} are empty (sets must run 1..{n})")
    return sets


def load(path: str | Path) -> list[CellFeature]:
    """Read a cell GeoJSON file (coverage gaps skipped)."""
    return read_features(read_json(path), str(path))


def read_json(path: str | Path) -> Any:
    """A JSON document from a file; anything unreadable, too large, not UTF-8 or too deep is a GeoJSONError."""
    p = str(path)
    try:
        size = Path(p).stat().st_size
        if size > MAX_FILE_BYTES:
            raise GeoJSONError(p, f"is {size} bytes, more than {MAX_FILE_BYTES}")
        return loads(Path(p).read_bytes(), p)
    except OSError as exc:
        raise GeoJSONError(p, f"cannot be read ({exc.strerror})") from None
    except WxaError as exc:
        raise GeoJSONError(p, f"not JSON that can be read: {exc.detail}") from None


def dump(doc: dict[str, Any], path: str | Path) -> None:
    """Write a GeoJSON document (through a temporary file, wxavoid.spec.files)."""
    atomic_write_text(path, json.dumps(doc) + "\n")


def cells_collection(cells: list[Any], time: datetime, threshold_dbz: float, source: str) -> dict[str, Any]:
    """FeatureCollection of RadarCells (ids 1.. in the given order)."""
    return collection([cell_feature(c, i, time, threshold_dbz, source) for i, c in enumerate(cells, start=1)])


def cell_feature(c: Any, i: int, time: datetime, threshold_dbz: float, source: str) -> dict[str, Any]:
    """One RadarCell as a Feature; an unknown (no-coverage) cell has `unknown` true and `max_dbz` null."""
    props: dict[str, Any] = {"id": i, "time": iso_utc(time), "threshold_dbz": float(threshold_dbz),
                             "max_dbz": round(float(c.max_dbz), 2) if math.isfinite(c.max_dbz) else None,
                             "area_km2": round(float(c.area_km2), 3), "source": source}
    if getattr(c, "unknown", False):
        props["unknown"] = True
    return polygon_feature(c.lon, c.lat, props)


def gap_feature(c: Any, i: int, time: datetime, source: str) -> dict[str, Any]:
    """A no-coverage region (its convex hull) as a `coverage_gap` Feature: not a cell, readers skip it."""
    return polygon_feature(c.lon, c.lat, {"kind": "coverage_gap", "id": i, "time": iso_utc(time),
                                          "area_km2": round(float(c.area_km2), 3), "source": source})


def route_geojson(result: dict[str, Any], scenario: dict[str, Any]) -> dict[str, Any]:
    """The planned route (LineString), its turn points (Points) and the cells it was planned against."""
    if scenario.get("frame", "geo") != "geo":
        raise GeoJSONError("scenario.frame", "route GeoJSON needs lon/lat (frame geo)")
    props = {"kind": "route", "status": result["status"], "cost": result["cost"],
             "through_weather": result["through_weather"], "grid": result["grid"],
             "source": list(scenario["source"]), "target": list(scenario["target"])}
    def pos(p: Any) -> list[float]:
        return [round_deg(p[0]), round_deg(p[1])]

    feats = [{"type": "Feature", "properties": props,
              "geometry": {"type": "LineString", "coordinates": [pos(p) for p in result["path"]]}}]
    for i, p in enumerate(result["waypoints"]):
        feats.append({"type": "Feature", "properties": {"kind": "turn_point", "index": i},
                      "geometry": {"type": "Point", "coordinates": pos(p)}})
    for k, ws in enumerate(scenario["forecasts"], start=1):
        for j, c in enumerate(ws, start=1):       # drawn, not planned again: rounded like the route
            ring = ccw_ring(c["lon"], c["lat"])
            feats.append({"type": "Feature", "properties": {"kind": "cell", "set": k, "id": j},
                          "geometry": {"type": "Polygon", "coordinates": [[pos(q) for q in ring]]}})
    return collection(feats)
