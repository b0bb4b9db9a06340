"""ODIM_H5 composites (EUMETNET OPERA and national services) -> ReflectivityGrid.

Reads `dataset1/data1/data` (or the first dataN whose quantity is DBZH/DBZ/
TH/RATE), scales it with `what` gain/offset (data-level `what` first, then the
dataset's, then the root's), masks `nodata` (no coverage: unknown weather, kept
as the grid's `nodata` mask) and `undetect` (measured, nothing detected: clear
air) as NaN, converts RATE
(mm/h) with Marshall-Palmer, and georeferences it from the root `where`:
`projdef` (PROJ string), `xsize`, `ysize`, `xscale`, `yscale` and the
upper-left corner `UL_lon`/`UL_lat` (the outer corner of the first pixel;
`LR_lon`/`LR_lat` is checked against it). Time: root `what/date` + `time`.
A damaged file (whatever h5py or the attributes raise) is a CorruptFileError
naming the file; a data array above MAX_PIXELS is refused before it is read."""

from __future__ import annotations

import math
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.ingest.errors import CorruptFileError
from wxavoid.spec.ingest.grid import ReflectivityGrid, centres_from_edges, corners_from_edges, rain_rate_to_dbz

DBZ_QUANTITIES = ("DBZH", "DBZ", "TH", "DBZV")
RATE_QUANTITIES = ("RATE",)
MAX_PIXELS = 50_000_000      # an OPERA composite has 4.2 million
# What h5py and numpy raise on damaged HDF5 structures, attributes of the wrong type or absurd sizes.
CONTENT_ERRORS = (OSError, KeyError, ValueError, TypeError, IndexError, AttributeError, OverflowError,
                  RuntimeError, MemoryError)


def _text(v: Any) -> str:
    return v.decode() if isinstance(v, bytes) else str(v)


def _attr(groups: list[Any], name: str, where: str) -> Any:
    for g in groups:
        if g is not None and name in g.attrs:
            return g.attrs[name]
    raise CorruptFileError(where, f"missing ODIM attribute {name!r}")


def _find_data(f: Any, path: str) -> tuple[Any, list[Any], str]:
    """The first reflectivity or rain-rate data group, its `what` chain and its quantity."""
    for ds in sorted(k for k in f if k.startswith("dataset")):
        for dn in sorted(k for k in f[ds] if k.startswith("data")):
            g = f[ds][dn]
            whats = [g.get("what"), f[ds].get("what"), f.get("what")]
            q = _text(_attr(whats, "quantity", f"{path}:/{ds}/{dn}/what"))
            if q in DBZ_QUANTITIES + RATE_QUANTITIES and "data" in g:
                return g, whats, q
    raise CorruptFileError(f"{path}:quantity", f"no dataset with quantity in {DBZ_QUANTITIES + RATE_QUANTITIES}")


def _mask(raw: np.ndarray, whats: list[Any], name: str) -> np.ndarray:
    """Pixels equal to the `nodata` or `undetect` value of the nearest `what` that has one."""
    for w in whats:
        if w is not None and name in w.attrs:
            return raw == float(w.attrs[name])
    return np.zeros(raw.shape, dtype=bool)


def _values(g: Any, whats: list[Any], q: str, path: str) -> tuple[np.ndarray, np.ndarray]:
    """dBZ (NaN: nodata or undetect) and the nodata mask (no coverage)."""
    where = f"{path}:{g.name}/data"
    shape = tuple(int(n) for n in g["data"].shape)
    if len(shape) != 2:
        raise CorruptFileError(where, f"must be 2-D, has shape {shape}")
    if shape[0] * shape[1] > MAX_PIXELS:
        raise CorruptFileError(where, f"{shape[0]} x {shape[1]} pixels, more than {MAX_PIXELS}")
    try:
        raw = np.asarray(g["data"][()], dtype=np.float64)
    except (OSError, KeyError) as exc:
        raise CorruptFileError(where, f"cannot be read ({exc})") from None
    gain = float(_attr(whats, "gain", f"{path}:{g.name}/what"))
    offset = float(_attr(whats, "offset", f"{path}:{g.name}/what"))
    nodata = _mask(raw, whats, "nodata")
    val = raw * gain + offset
    val[nodata | _mask(raw, whats, "undetect")] = np.nan
    return (rain_rate_to_dbz(val) if q in RATE_QUANTITIES else val), nodata


def _edge_map(where: Any, shape: tuple[int, int], path: str) -> Any:
    """(row edge, column edge) -> (lon, lat) from `where`; pixel (r, c) spans [r, r+1] x [c, c+1]."""
    from pyproj import CRS, Transformer

    w = f"{path}:/where"
    try:
        crs = CRS.from_proj4(_text(_attr([where], "projdef", w)))
    except Exception as exc:   # pyproj raises CRSError for a bad PROJ string
        raise CorruptFileError(f"{w}/projdef", f"not a usable projection ({exc})") from None
    xsize, ysize = int(_attr([where], "xsize", w)), int(_attr([where], "ysize", w))
    if (ysize, xsize) != shape:
        raise CorruptFileError(f"{w}/xsize", f"xsize, ysize = {xsize}, {ysize} but data is {shape[1]} x {shape[0]}")
    xs, ys = float(_attr([where], "xscale", w)), float(_attr([where], "yscale", w))
    if not (math.isfinite(xs) and math.isfinite(ys) and xs > 0.0 and ys > 0.0):
        raise CorruptFileError(f"{w}/xscale", f"xscale, yscale = {xs!r}, {ys!r}: must be finite and > 0")
    fwd = Transformer.from_crs(crs.geodetic_crs, crs, always_xy=True)
    inv = Transformer.from_crs(crs, crs.geodetic_crs, always_xy=True)
    x0, y0 = fwd.transform(float(_attr([where], "UL_lon", w)), float(_attr([where], "UL_lat", w)))
    if not (math.isfinite(x0) and math.isfinite(y0)):
        raise CorruptFileError(f"{w}/UL_lon", "the upper-left corner does not project to finite coordinates")
    if "LR_lon" in where.attrs:
        x1, y1 = fwd.transform(float(where.attrs["LR_lon"]), float(where.attrs["LR_lat"]))
        if abs(x1 - (x0 + xsize * xs)) > 0.5 * xs or abs(y1 - (y0 - ysize * ys)) > 0.5 * ys:
            raise CorruptFileError(f"{w}/LR_lon", "corners disagree with xsize*xscale, ysize*yscale by more than half a pixel")

    def edge_map(r: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        lon, lat = inv.transform(x0 + np.asarray(c) * xs, y0 - np.asarray(r) * ys)
        return np.asarray(lon), np.asarray(lat)

    return edge_map


def _time(f: Any, path: str) -> datetime:
    what = f.get("what")
    d = _text(_attr([what], "date", f"{path}:/what"))
    t = _text(_attr([what], "time", f"{path}:/what"))
    try:
        return datetime.strptime(d + t[:6], "%Y%m%d%H%M%S").replace(tzinfo=timezone.utc)
    except ValueError:
        raise CorruptFileError(f"{path}:/what/date", f"date {d!r} time {t!r} not YYYYMMDD HHMMSS") from None


def read_odim(path: str | Path) -> ReflectivityGrid:
    """An ODIM_H5 Cartesian composite or image as a dBZ grid (with its nodata mask)."""
    import h5py

    p = str(path)
    try:
        f = h5py.File(p, "r")
    except OSError as exc:
        raise CorruptFileError(p, f"not a readable HDF5 file ({exc})") from None
    try:
        with f:
            return _grid(f, p)
    except CorruptFileError:
        raise
    except CONTENT_ERRORS as exc:
        raise CorruptFileError(p, f"damaged ODIM content ({type(exc).__name__}: {exc})") from None


def _grid(f: Any, p: str) -> ReflectivityGrid:
    g, whats, q = _find_data(f, p)
    dbz, nodata = _values(g, whats, q, p)
    if "where" not in f:
        raise CorruptFileError(f"{p}:/where", "missing (no georeferencing)")
    em = _edge_map(f["where"], dbz.shape, p)
    what = f.get("what")
    src = f"ODIM {_text(what.attrs.get('source', b'?') if what is not None else '?')} {q} {Path(p).name}"
    return ReflectivityGrid(dbz, corners_from_edges(em), centres_from_edges(em), _time(f, p), src, nodata=nodata)
