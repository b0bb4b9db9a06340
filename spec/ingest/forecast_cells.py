"""Forecast of lon/lat cells from two scans (Alg. 7, spec/core/forecast.py).

The cells of both scans are projected with the project's own spherical AEQD
(wxavoid.spec.core.frame.Aeqd) centred on the middle of their lon/lat bounds, forecast in
metres by a forecaster with wxavoid.spec.core.forecast.forecast's signature (the Python
reference by default; the CLI passes the C one), and mapped back. The scan
interval is the difference of the scans' `time` properties."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from datetime import datetime, timedelta
from typing import Any

import numpy as np

from wxavoid.spec.core.frame import Aeqd
from wxavoid.spec.ingest.errors import GeoJSONError
from wxavoid.spec.ingest.geojson import CellFeature, collection, iso_utc, parse_time, polygon_feature
from wxavoid.spec.core.params import DEFAULT_SPEC

Forecaster = Callable[..., list[list[np.ndarray]]]


def scan_time(cells: Sequence[CellFeature], name: str) -> datetime:
    """The one `time` shared by a scan's cells."""
    times = {str(c.props.get("time")) for c in cells}
    if not cells or times == {"None"}:
        raise GeoJSONError(f"{name}.properties.time", "missing: the scan interval comes from the cells' times")
    if len(times) != 1:
        raise GeoJSONError(f"{name}.properties.time", f"cells of one scan must share a time, got {sorted(times)}")
    return parse_time(times.pop(), f"{name}.properties.time")


def frame_for(*scans: Sequence[CellFeature]) -> Aeqd:
    """AEQD centred on the middle of the cells' lon/lat bounds."""
    lon = np.concatenate([c.lon for s in scans for c in s])
    lat = np.concatenate([c.lat for s in scans for c in s])
    mid = (0.5 * float(lon.min() + lon.max()), 0.5 * float(lat.min() + lat.max()))
    return Aeqd.at_midpoint(mid, mid, DEFAULT_SPEC.earth_radius_m)


def to_metres(aeqd: Aeqd, cells: Sequence[CellFeature]) -> list[np.ndarray]:
    return [np.array([aeqd.forward(lo, la) for lo, la in zip(c.lon, c.lat)]) for c in cells]


def to_lonlat(aeqd: Aeqd, ring: np.ndarray) -> tuple[list[float], list[float]]:
    pts = [aeqd.inverse(float(x), float(y)) for x, y in ring]
    return [p[0] for p in pts], [p[1] for p in pts]


def forecast_collection(scan1: Sequence[CellFeature], scan2: Sequence[CellFeature], lead_s: float, dt_s: float,
                        n: int = 3, forecaster: Forecaster | None = None) -> dict[str, Any]:
    """FeatureCollection of forecast sets 1..n for t2 + lead_s + set*dt_s."""
    from wxavoid.spec.core.forecast import forecast as py_forecast
    from wxavoid.spec.core.forecast import velocities

    if not scan2:
        raise GeoJSONError("scan2.features", "holds no cell: nothing to forecast")
    t2 = scan_time(scan2, "scan2")
    t_s = (t2 - scan_time(scan1, "scan1")).total_seconds() if scan1 else dt_s
    if not t_s > 0.0:
        raise GeoJSONError("scan1.properties.time", f"scan 1 must be older than scan 2 (interval {t_s} s)")
    aeqd = frame_for(scan1, scan2)
    m1, m2 = to_metres(aeqd, scan1), to_metres(aeqd, scan2)
    sets = (forecaster or py_forecast)(m1, m2, t_s, dt_s, n=n, lead_s=lead_s)
    vel = velocities(m1, m2, t_s)
    feats = []
    for k, cells in enumerate(sets, start=1):
        when = iso_utc(t2 + timedelta(seconds=lead_s + k * dt_s))
        for c, ring, v in zip(scan2, cells, vel):
            lon, lat = to_lonlat(aeqd, ring)
            props = {key: c.props[key] for key in ("id", "threshold_dbz", "max_dbz", "area_km2", "source") if key in c.props}
            props.update({"time": when, "data_time": iso_utc(t2), "set": k, "velocity_mps": [v[0], v[1]]})
            feats.append(polygon_feature(lon, lat, props))
    return collection(feats)
