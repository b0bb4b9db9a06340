"""The radar reflectivity field behind a map: one radar file's grid cut to a lon/lat box, and that
field as a transparent PNG for a web map (Leaflet's image overlay on Web Mercator).

Any grid wxavoid.spec.ingest reads works (ODIM composites, NEXRAD polar sweeps): the field keeps the
rectangular block of pixels (rows x cols of the file) whose centres fall in the box, with their
centres and the mesh of pixel edges between them (for matplotlib's pcolormesh)."""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import numpy as np

from wxavoid.spec.draw.style import DBZ_BOUNDS, DBZ_COLOURS
from wxavoid.spec.ingest.grid import ReflectivityGrid

Bbox = tuple[float, float, float, float]      # lon_min, lat_min, lon_max, lat_max, degrees
KM_PER_DEG = 111.32
MAX_SIDE_PX = 1200                            # the PNG's longest side at most
_COARSE = 200                                 # pixels per side of the first, coarse search for the box


@dataclass(frozen=True)
class Field:
    """Reflectivity on a block of a radar grid: pixel centres (r, c), the mesh of pixel corners
    between them (r+1, c+1, for pcolormesh), dBZ (r, c; NaN: none)."""

    lon: np.ndarray
    lat: np.ndarray
    lon_corners: np.ndarray
    lat_corners: np.ndarray
    dbz: np.ndarray
    time: datetime
    source: str

    def bbox(self) -> Bbox:
        """Lon/lat bounds of the field's pixel corners."""
        return (float(self.lon_corners.min()), float(self.lat_corners.min()),
                float(self.lon_corners.max()), float(self.lat_corners.max()))


def widen(bbox: Bbox, margin_km: float) -> Bbox:
    """`bbox` widened by `margin_km` on every side (degrees of longitude at its widest latitude)."""
    dlat = margin_km / KM_PER_DEG
    coslat = max(math.cos(math.radians(max(abs(bbox[1]), abs(bbox[3])))), 1e-3)
    dlon = dlat / coslat
    return (bbox[0] - dlon, max(bbox[1] - dlat, -90.0), bbox[2] + dlon, min(bbox[3] + dlat, 90.0))


def _inside(lon: np.ndarray, lat: np.ndarray, box: Bbox) -> np.ndarray:
    return (lon >= box[0]) & (lon <= box[2]) & (lat >= box[1]) & (lat <= box[3])


def _centres(grid: ReflectivityGrid, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixel centres on the mesh rows x cols, each (len(rows), len(cols))."""
    r, c = np.meshgrid(rows, cols, indexing="ij")
    lon, lat = grid.centres(r.ravel(), c.ravel())
    return np.reshape(lon, r.shape), np.reshape(lat, r.shape)


def _span(hit: np.ndarray, idx: np.ndarray, n: int, pad: int, periodic: bool) -> tuple[int, int] | None:
    """[lo, hi) of the indices `idx` where `hit`, padded by `pad`; all of them if a periodic axis wraps."""
    if not hit.any():
        return None
    lo, hi = int(idx[hit].min()), int(idx[hit].max())
    if periodic and hit[0] and hit[-1]:
        return 0, n
    return max(lo - pad, 0), min(hi + pad + 1, n)


def _block(grid: ReflectivityGrid, box: Bbox, coarse: int = _COARSE) -> tuple[slice, slice] | None:
    """Rows and columns of the grid whose pixel centres may fall in `box` (a coarse pass, then padded;
    every pixel when the coarse pass finds none)."""
    nr, nc = np.shape(grid.dbz)
    sr, sc = max(1, nr // coarse), max(1, nc // coarse)
    rows = np.unique(np.append(np.arange(0, nr, sr), nr - 1))
    cols = np.unique(np.append(np.arange(0, nc, sc), nc - 1))
    lon, lat = _centres(grid, rows, cols)
    hit = _inside(lon, lat, box)
    r = _span(hit.any(axis=1), rows, nr, sr + 1, grid.periodic_rows)
    c = _span(hit.any(axis=0), cols, nc, sc + 1, False)
    if r is None or c is None:
        return None if sr == sc == 1 else _block(grid, box, max(nr, nc))
    return slice(*r), slice(*c)


def _edges(a: np.ndarray) -> np.ndarray:
    """The (r+1, c+1) mesh between the (r, c) centres `a`: midpoints inside, extrapolated at the border."""
    def extend(v: np.ndarray, axis: int) -> np.ndarray:
        v = np.moveaxis(v, axis, 0)
        if v.shape[0] == 1:
            out = np.concatenate([v, v, v])
        else:
            out = np.concatenate([2.0 * v[:1] - v[1:2], v, 2.0 * v[-1:] - v[-2:-1]])
        return np.moveaxis(out, 0, axis)

    e = extend(extend(np.asarray(a, dtype=np.float64), 0), 1)
    return 0.25 * (e[:-1, :-1] + e[1:, :-1] + e[:-1, 1:] + e[1:, 1:])


def field_of_grid(grid: ReflectivityGrid, bbox: Bbox, margin_km: float = 20.0) -> Field | None:
    """The block of `grid` whose pixel centres fall in `bbox` widened by `margin_km` (None: no pixel)."""
    box = widen(bbox, margin_km)
    block = _block(grid, box)
    if block is None:
        return None
    rs, cs = block
    lon, lat = _centres(grid, np.arange(rs.start, rs.stop), np.arange(cs.start, cs.stop))
    keep = _inside(lon, lat, box)
    rows, cols = np.flatnonzero(keep.any(axis=1)), np.flatnonzero(keep.any(axis=0))
    if rows.size == 0 or cols.size == 0:
        return None
    r, c = slice(rows[0], rows[-1] + 1), slice(cols[0], cols[-1] + 1)
    lon, lat = lon[r, c], lat[r, c]
    dbz = np.array(np.asarray(grid.dbz, dtype=np.float64)[rs, cs][r, c])
    dbz[~np.isfinite(dbz)] = np.nan
    return Field(lon, lat, _edges(lon), _edges(lat), dbz, grid.time, grid.source)


def radar_field(path: str | Path, bbox: Bbox, site: str | None = None, margin_km: float = 20.0) -> Field | None:
    """The reflectivity of one radar file (any format wxavoid.spec.ingest reads) in `bbox` plus `margin_km`."""
    from wxavoid.spec.ingest.formats import read_grid

    return field_of_grid(read_grid(path, None, site), bbox, margin_km)


def dbz_rgba(dbz: np.ndarray) -> np.ndarray:
    """uint8 RGBA of each value on the style's dBZ scale; transparent below its first step or NaN."""
    table = np.array([[int(c[i:i + 2], 16) for i in (1, 3, 5)] + [255] for c in DBZ_COLOURS], dtype=np.uint8)
    v = np.asarray(dbz, dtype=np.float64)
    ok = np.isfinite(v) & (v >= DBZ_BOUNDS[0])
    k = np.clip(np.digitize(np.where(ok, v, DBZ_BOUNDS[0]), DBZ_BOUNDS) - 1, 0, len(DBZ_COLOURS) - 1)
    out = table[k]
    out[~ok] = 0
    return out


def mercator_y(lat: np.ndarray | float) -> np.ndarray:
    """Web-Mercator northing of a latitude, in units of the earth radius."""
    phi = np.radians(np.clip(lat, -85.05112878, 85.05112878))
    return np.log(np.tan(0.25 * np.pi + 0.5 * phi))


def _pixel_km(f: Field) -> float:
    """The median pixel side of the field, km."""
    dx = np.diff(f.lon_corners, axis=1) * np.cos(np.radians(f.lat_corners[:, 1:]))
    dy = np.diff(f.lat_corners, axis=0)
    side = np.sqrt(np.abs(dx[:-1, :] * dy[:, :-1])) * KM_PER_DEG if dx.size and dy.size else np.array([1.0])
    return float(max(np.median(side), 1e-3))


def _image_shape(f: Field, box: Bbox) -> tuple[int, int]:
    """(rows, cols) of the PNG: about two image pixels per radar pixel, at most MAX_SIDE_PX a side."""
    lat_mid = 0.5 * (box[1] + box[3])
    w_km = (box[2] - box[0]) * KM_PER_DEG * math.cos(math.radians(lat_mid))
    h_km = (box[3] - box[1]) * KM_PER_DEG
    px = _pixel_km(f) / 2.0
    scale = min(1.0, MAX_SIDE_PX / max(w_km / px, h_km / px, 1.0))
    return max(2, round(h_km / px * scale)), max(2, round(w_km / px * scale))


def _nearest(f: Field, lon: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """dBZ of the nearest echo (a pixel at or above the scale's first step) to each point, NaN where
    that is farther than its pixel's half diagonal."""
    from scipy.spatial import cKDTree

    k = math.cos(math.radians(float(np.mean(f.lat))))
    x, y = f.lon_corners * k, f.lat_corners
    diag = np.maximum(np.hypot(x[1:, 1:] - x[:-1, :-1], y[1:, 1:] - y[:-1, :-1]),
                      np.hypot(x[1:, :-1] - x[:-1, 1:], y[1:, :-1] - y[:-1, 1:]))
    echo = np.flatnonzero(np.isfinite(f.dbz) & (f.dbz >= DBZ_BOUNDS[0]))
    out = np.full(lon.size, np.nan)
    if echo.size:
        tree = cKDTree(np.column_stack([f.lon.ravel()[echo] * k, f.lat.ravel()[echo]]))
        reach = 0.55 * diag.ravel()[echo]
        dist, i = tree.query(np.column_stack([lon.ravel() * k, lat.ravel()]), workers=-1,
                             distance_upper_bound=float(reach.max()))
        hit = np.isfinite(dist)
        near = np.zeros(lon.size, dtype=bool)
        near[hit] = dist[hit] <= reach[i[hit]]
        out[near] = f.dbz.ravel()[echo][i[near]]
    return out.reshape(lon.shape)


def field_png(f: Field, bbox: Bbox | None = None) -> tuple[bytes, Bbox]:
    """An RGBA PNG of the field on `bbox` (default: the field's own), rows even in Web-Mercator
    northing and columns even in longitude (what L.imageOverlay stretches), nearest pixel; and the
    box it covers. The same bytes for the same field (no metadata)."""
    from PIL import Image

    box = f.bbox() if bbox is None else bbox
    nr, nc = _image_shape(f, box)
    lon = box[0] + (np.arange(nc) + 0.5) * (box[2] - box[0]) / nc
    y0, y1 = mercator_y(box[3]), mercator_y(box[1])           # north row first
    y = y0 + (np.arange(nr) + 0.5) * (y1 - y0) / nr
    lat = np.degrees(2.0 * np.arctan(np.exp(y)) - 0.5 * np.pi)
    glon, glat = np.meshgrid(lon, lat)
    rgba = dbz_rgba(_nearest(f, glon, glat))
    buf = io.BytesIO()
    Image.fromarray(rgba).save(buf, format="PNG", optimize=False, compress_level=6)
    return buf.getvalue(), box
