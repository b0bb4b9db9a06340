"""NEXRAD Level II archive and Level III volumes (via Py-ART) -> ReflectivityGrid.

The lowest sweep that holds reflectivity is used. A gate is the annular
sector between its range edges and its ray's azimuth edges (rays are taken
`median spacing` wide); its polygon has the inner corners at the inner range
and the outer corners at outer range / cos(half width), so that it contains
the sector's outer arc. Slant range -> ground range with the 4/3-Earth beam
model, then a WGS84 geodesic from the site along the azimuth (pyproj.Geod).
Py-ART is imported lazily (slow, prints a banner unless PYART_QUIET is set)."""

from __future__ import annotations

import math
import os
import re
from datetime import datetime, timedelta, timezone
from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.ingest.errors import BadArgumentError, CorruptFileError, IngestError
from wxavoid.spec.ingest.grid import LonLat, ReflectivityGrid
from wxavoid.spec.ingest.sites import clean_icao, site_position, site_table

EARTH_RADIUS_M = 6371008.8
K_EFFECTIVE = 4.0 / 3.0
SITE_TOLERANCE_M = 2000.0     # --site vs the file's own position


def _pyart() -> Any:
    os.environ.setdefault("PYART_QUIET", "1")
    import pyart

    return pyart


def _read(path: str, level: int) -> Any:
    pyart = _pyart()
    site_table()          # copied before Py-ART's get_nexrad_location can alter its table (sites.py)
    reader = pyart.io.read_nexrad_archive if level == 2 else pyart.io.read_nexrad_level3
    try:
        return reader(path)
    except Exception as exc:      # Py-ART raises struct.error, IndexError, ValueError, OSError... on bad input
        raise CorruptFileError(path, f"not a readable NEXRAD Level {'II' if level == 2 else 'III'} file "
                               f"({type(exc).__name__}: {exc})") from None


def _lowest_reflectivity_sweep(radar: Any, path: str) -> tuple[int, np.ndarray]:
    """Index and dBZ array (rays, gates; NaN where masked) of the lowest sweep with reflectivity."""
    if "reflectivity" not in radar.fields:
        raise CorruptFileError(f"{path}:fields", f"no reflectivity field (has {sorted(radar.fields)})")
    field = radar.fields["reflectivity"]["data"]
    best: tuple[float, int, int] | None = None
    for i in range(radar.nsweeps):
        count = int(np.ma.count(field[radar.get_slice(i)]))
        if count > 0:
            key = (float(radar.fixed_angle["data"][i]), -count, i)
            best = key if best is None or key < best else best
    if best is None:
        raise CorruptFileError(f"{path}:reflectivity", "no sweep holds reflectivity data")
    i = best[2]
    z = np.ma.filled(np.ma.asarray(field[radar.get_slice(i)], dtype=np.float64), np.nan)
    return i, z


def _site_name(radar: Any, path: str) -> str | None:
    """The radar's ICAO: the volume header's (Py-ART's instrument_name), else an NCEI file name's ("KLBB20160601_...")."""
    icao = clean_icao(radar.metadata.get("instrument_name"))
    if icao is None:
        m = re.match(r"([A-Z]{4})[0-9]{8}_[0-9]{6}", Path(path).name)
        icao = m.group(1) if m else None
    return icao


def _site(radar: Any, site: str | None, path: str) -> tuple[float, float, float]:
    """(lat, lon, alt): --site if given, else the file's position, else its ICAO looked up in the site table."""
    lat, lon = float(radar.latitude["data"][0]), float(radar.longitude["data"][0])
    alt = float(radar.altitude["data"][0])
    in_file = not (lat == 0.0 and lon == 0.0)
    if in_file and not (abs(lat) <= 90.0 and abs(lon) <= 180.0 and math.isfinite(alt)):
        raise CorruptFileError(f"{path}:latitude", f"site position ({lat!r}, {lon!r}, {alt!r} m) is not a position")
    if site is None:
        if in_file:
            return lat, lon, alt
        icao = _site_name(radar, path)
        if icao is None:
            raise BadArgumentError("site", f"{path} carries no site position and no ICAO (volume header or file "
                                   "name): give --site ICAO")
        try:
            return site_position(icao)
        except BadArgumentError as exc:
            raise BadArgumentError("site", f"{path} carries no site position; its ICAO: {exc.detail}; "
                                   "give --site ICAO") from None
    pos = site_position(site)
    if in_file:
        from pyproj import Geod

        dist = Geod(ellps="WGS84").inv(lon, lat, pos[1], pos[0])[2]
        if dist > SITE_TOLERANCE_M:
            raise BadArgumentError("site", f"{site} lies {dist / 1000.0:.1f} km from the position in {path}")
    return pos


def ground_range(slant_m: np.ndarray, elev_deg: np.ndarray, alt_m: float) -> np.ndarray:
    """Great-circle distance of a beam point from the site (4/3-Earth model), metres."""
    ke = K_EFFECTIVE * (EARTH_RADIUS_M + alt_m)
    el = np.radians(elev_deg)
    h = np.sqrt(slant_m ** 2 + ke ** 2 + 2.0 * slant_m * ke * np.sin(el)) - ke
    return ke * np.arcsin(slant_m * np.cos(el) / (ke + h))


def _sweep_time(radar: Any, sweep: int) -> datetime:
    units = str(radar.time["units"])
    base = datetime.fromisoformat(units.split("since", 1)[1].strip().replace("Z", "+00:00"))
    if base.tzinfo is None:
        base = base.replace(tzinfo=timezone.utc)
    t0 = float(radar.time["data"][radar.get_start(sweep)])
    return (base + timedelta(seconds=t0)).astimezone(timezone.utc)


def _wmo_site(path: str) -> str | None:
    """CCCC of a Level III WMO heading ("SDUS54 KBMX ..."), if any."""
    with open(path, "rb") as f:
        m = re.search(rb"[A-Z]{4}[0-9]{2} ([A-Z]{4}) [0-9]{6}", f.read(64))
    return m.group(1).decode() if m else None


def _spacing(v: np.ndarray, default: float, modulo: float | None = None) -> float:
    d = np.diff(np.asarray(v, dtype=np.float64))
    if modulo is not None:
        d = np.mod(d, modulo)
    d = d[d > 0.0]
    return float(np.median(d)) if d.size else default


def polar_maps(az_deg: np.ndarray, elev_deg: np.ndarray, range_m: np.ndarray,
               site: tuple[float, float, float]) -> tuple[Any, Any, bool]:
    """Pixel corner and centre maps of a polar sweep (rows = rays, cols = gates); rows wrap if 360 deg."""
    from pyproj import Geod

    lat0, lon0, alt = site
    geod = Geod(ellps="WGS84")
    daz = _spacing(az_deg, 1.0, modulo=360.0)
    dr = _spacing(range_m, 250.0)
    r_in = np.maximum(range_m - 0.5 * dr, 0.0)
    r_out = range_m + 0.5 * dr
    widen = 1.0 / np.cos(np.radians(0.5 * daz))

    def to_lonlat(az: np.ndarray, s: np.ndarray) -> LonLat:
        lon, lat, _ = geod.fwd(np.full(az.size, lon0), np.full(az.size, lat0), az.ravel(), s.ravel())
        return np.reshape(lon, az.shape), np.reshape(lat, az.shape)

    def corners(rows: np.ndarray, cols: np.ndarray) -> LonLat:
        a0, a1 = az_deg[rows] - 0.5 * daz, az_deg[rows] + 0.5 * daz
        el = elev_deg[rows]
        s_in = ground_range(r_in[cols], el, alt)
        s_out = ground_range(r_out[cols], el, alt) * widen
        return to_lonlat(np.stack([a0, a1, a1, a0], axis=1), np.stack([s_in, s_in, s_out, s_out], axis=1))

    def centres(rows: np.ndarray, cols: np.ndarray) -> LonLat:
        return to_lonlat(np.asarray(az_deg[rows]), ground_range(range_m[cols], elev_deg[rows], alt))

    return corners, centres, azimuth_gap(az_deg) <= 3.0 * daz


def azimuth_gap(az_deg: np.ndarray) -> float:
    """Largest gap (deg) between azimuth-sorted rays, around the circle."""
    a = np.sort(np.mod(np.asarray(az_deg, dtype=np.float64), 360.0))
    if a.size < 2:
        return 360.0
    return float(np.max(np.diff(np.append(a, a[0] + 360.0))))


# What Py-ART's structures raise when a damaged file decoded into nonsense (NaN angles, empty sweeps, bad units).
CONTENT_ERRORS = (ValueError, TypeError, IndexError, KeyError, AttributeError, OverflowError, ZeroDivisionError,
                  MemoryError)


def read_nexrad(path: str | Path, level: int, site: str | None = None) -> ReflectivityGrid:
    """Lowest reflectivity sweep of a NEXRAD Level II (level=2) or Level III (level=3) file."""
    p = str(path)
    radar = _read(p, level)
    try:
        return _grid(radar, p, level, site)
    except IngestError:
        raise
    except CONTENT_ERRORS as exc:
        raise CorruptFileError(p, f"damaged NEXRAD Level {'II' if level == 2 else 'III'} content "
                               f"({type(exc).__name__}: {exc})") from None


def _grid(radar: Any, p: str, level: int, site: str | None) -> ReflectivityGrid:
    sweep, dbz = _lowest_reflectivity_sweep(radar, p)
    pos = _site(radar, site, p)
    sl = radar.get_slice(sweep)
    az = np.asarray(radar.azimuth["data"][sl], dtype=np.float64)
    el = np.asarray(radar.elevation["data"][sl], dtype=np.float64)
    rng = np.asarray(radar.range["data"], dtype=np.float64)
    if not (np.all(np.isfinite(az)) and np.all(np.isfinite(el)) and np.all(np.isfinite(rng)) and rng.size
            and np.all(np.abs(el) <= 90.0) and az.size == dbz.shape[0]):
        raise CorruptFileError(f"{p}:sweep {sweep}", "azimuths, elevations or gate ranges are not finite angles "
                               "and distances")
    corners, centres, periodic = polar_maps(az, el, rng, pos)
    if not periodic:     # WSR-88D sweeps are full circles: fewer rays means a cut-off file
        raise CorruptFileError(p, f"truncated: the lowest sweep has {az.size} rays and a "
                               f"{azimuth_gap(az):.0f} deg gap (a NEXRAD sweep is a full circle)")
    name = _site_name(radar, p) or site or _wmo_site(p) or "?"
    src = f"NEXRAD Level {'II' if level == 2 else 'III'} {name} {Path(p).name} sweep {sweep} " \
          f"({float(radar.fixed_angle['data'][sweep]):.1f} deg)"
    return ReflectivityGrid(dbz, corners, centres, _sweep_time(radar, sweep), src, periodic)
