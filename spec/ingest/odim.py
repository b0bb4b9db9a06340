"""ODIM_H5 composites (EUMETNET OPERA and national services) -> ReflectivityGrid.

Reads `dataset1/data1/data` (or the first dataN whose quantity is DBZH/DBZ/
TH/RATE), scales it with `what` gain/offset (data-level `what` first, then the
dataset's, then the root's), masks `nodata` and `undetect`, converts RATE
(mm/h) with Marshall-Palmer, and georeferences it from the root `where`:
`projdef` (PROJ string), `xsize`, `ysize`, `xscale`, `yscale` and the
upper-left corner `UL_lon`/`UL_lat` (the outer corner of the first pixel;
`LR_lon`/`LR_lat` is checked against it). Time: root `what/date` + `time`."""

from __future__ import annotations

from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from spec.ingest.errors import CorruptFileError
from spec.ingest.grid import ReflectivityGrid, centres_from_edges, corners_from_edges, rain_rate_to_dbz

DBZ_QUANTITIES = ("DBZH", "DBZ", "TH", "DBZV")
RATE_QUANTITIES = ("RATE",)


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


def _values(g: Any, whats: list[Any], q: str, path: str) -> np.ndarray:
    try:
        raw = np.asarray(g["data"][()], dtype=np.float64)
    except (OSError, KeyError) as exc:
        raise CorruptFileError(f"{path}:{g.name}/data", f"cannot be read ({exc})") from None
    if raw.ndim != 2:
        raise CorruptFileError(f"{path}:{g.name}/data", f"must be 2-D, has shape {raw.shape}")
    gain = float(_attr(whats, "gain", f"{path}:{g.name}/what"))
    offset = float(_attr(whats, "offset", f"{path}:{g.name}/what"))
    bad = np.zeros(raw.shape, dtype=bool)
    for name in ("nodata", "undetect"):
        for w in whats:
            if w is not None and name in w.attrs:
                bad |= raw == float(w.attrs[name])
                break
    val = raw * gain + offset
    val[bad] = np.nan
    return rain_rate_to_dbz(val) if q in RATE_QUANTITIES else val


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
    fwd = Transformer.from_crs(crs.geodetic_crs, crs, always_xy=True)
    inv = Transformer.from_crs(crs, crs.geodetic_crs, always_xy=True)
    x0, y0 = fwd.transform(float(_attr([where], "UL_lon", w)), float(_attr([where], "UL_lat", w)))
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
    """An ODIM_H5 Cartesian composite or image as a dBZ grid."""
    import h5py

    p = str(path)
    try:
        f = h5py.File(p, "r")
    except OSError as exc:
        raise CorruptFileError(p, f"not a readable HDF5 file ({exc})") from None
    with f:
        g, whats, q = _find_data(f, p)
        dbz = _values(g, whats, q, p)
        if "where" not in f:
            raise CorruptFileError(f"{p}:/where", "missing (no georeferencing)")
        em = _edge_map(f["where"], dbz.shape, p)
        src = f"ODIM {_text(f['what'].attrs.get('source', b'?'))} {q} {Path(p).name}"
        return ReflectivityGrid(dbz, corners_from_edges(em), centres_from_edges(em), _time(f, p), src)
