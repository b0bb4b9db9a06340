"""A georeferenced reflectivity grid, independent of the file format.

Pixel (r, c) is an area. `corners(rows, cols)` gives, for pixel index arrays
of length m, the lon/lat of a polygon (m, 4) that contains each pixel (a ring,
in order); `centres(rows, cols)` the pixel centres (m,). Readers build these
from the file's georeferencing.

`dbz` is NaN where nothing was measured above the noise (ODIM `undetect`:
clear air) and where there was no measurement at all; `nodata` (optional, the
dbz array's shape) marks the latter: pixels outside every radar's coverage,
whose weather is unknown (ODIM `nodata`). NEXRAD grids carry none: gates with
no data within the radar's range are measured clear."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime

import numpy as np

LonLat = tuple[np.ndarray, np.ndarray]
PixelMap = Callable[[np.ndarray, np.ndarray], LonLat]
EdgeMap = Callable[[np.ndarray, np.ndarray], LonLat]


@dataclass(frozen=True)
class ReflectivityGrid:
    """2-D reflectivity in dBZ (NaN: no data or nothing detected) and its georeferencing."""

    dbz: np.ndarray
    corners: PixelMap
    centres: PixelMap
    time: datetime                 # data time, timezone-aware UTC
    source: str                    # what the grid came from, for the `source` property
    periodic_rows: bool = False    # rows wrap around (azimuths of a full polar scan)
    nodata: np.ndarray | None = None   # bool, True: no radar coverage (weather unknown); None: none

    def __post_init__(self) -> None:
        if self.nodata is not None and np.shape(self.nodata) != np.shape(self.dbz):
            raise ValueError(f"nodata: shape {np.shape(self.nodata)} differs from dbz {np.shape(self.dbz)}")

    def nodata_mask(self) -> np.ndarray:
        """Pixels without radar coverage (all False when the reader marks none)."""
        if self.nodata is None:
            return np.zeros(np.shape(self.dbz), dtype=bool)
        return np.asarray(self.nodata, dtype=bool)


def corners_from_edges(edge_map: EdgeMap) -> PixelMap:
    """Pixel corners from a map of edge coordinates: pixel (r, c) spans [r, r+1] x [c, c+1]."""

    def corners(rows: np.ndarray, cols: np.ndarray) -> LonLat:
        r = np.asarray(rows, dtype=np.float64)[:, None] + np.array([0.0, 0.0, 1.0, 1.0])
        c = np.asarray(cols, dtype=np.float64)[:, None] + np.array([0.0, 1.0, 1.0, 0.0])
        lon, lat = edge_map(r.ravel(), c.ravel())
        return np.reshape(lon, r.shape), np.reshape(lat, r.shape)

    return corners


def centres_from_edges(edge_map: EdgeMap) -> PixelMap:
    """Pixel centres from the same map of edge coordinates."""

    def centres(rows: np.ndarray, cols: np.ndarray) -> LonLat:
        return edge_map(np.asarray(rows, dtype=np.float64) + 0.5, np.asarray(cols, dtype=np.float64) + 0.5)

    return centres


def rain_rate_to_dbz(rate_mm_h: np.ndarray) -> np.ndarray:
    """Marshall-Palmer Z = 200 R^1.6, dBZ = 10 log10 Z; R <= 0 gives NaN (no echo)."""
    r = np.asarray(rate_mm_h, dtype=np.float64)
    out = np.full(r.shape, np.nan)
    pos = r > 0.0
    out[pos] = 10.0 * np.log10(200.0 * np.power(r[pos], 1.6))
    return out


def dbz_to_rain_rate(dbz: float) -> float:
    """Inverse Marshall-Palmer: the rain rate (mm/h) of a reflectivity (dBZ)."""
    return math.pow(math.pow(10.0, dbz / 10.0) / 200.0, 1.0 / 1.6)
