"""Scoring cell forecasts against observed reflectivity (the nowcast benchmark).

A forecast is a boolean mask on the observation grid: cell polygons are
rasterised by pixel centre (a centre on the boundary counts as covered).
Hit rate = covered observed pixels / observed pixels (pixels >= threshold);
false-alarm area = covered pixels that are not observed, km^2. The two-scan
forecast is the project's Alg. 7 (wxavoid.spec.core.forecast.forecast) in the project's
AEQD frame, as wxavoid.spec.ingest.forecast_cells does for GeoJSON."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely

from wxavoid.spec.ingest.cells_from_grid import RadarCell
from wxavoid.spec.ingest.forecast_cells import frame_for, to_lonlat, to_metres


@dataclass(frozen=True)
class Score:
    hit_rate: float           # fraction of the observed area covered (nan when nothing was observed)
    false_alarm_km2: float
    observed_km2: float


def rasterize(polygons: Sequence[shapely.Polygon], lon: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """Pixels (centres lon, lat) covered by any polygon."""
    mask = np.zeros(lon.shape, dtype=bool)
    for p in polygons:
        x0, y0, x1, y1 = p.bounds
        sel = (lon >= x0) & (lon <= x1) & (lat >= y0) & (lat <= y1)
        if sel.any():
            mask[sel] |= shapely.intersects_xy(p, lon[sel], lat[sel])
    return mask


def score(forecast: np.ndarray, observed: np.ndarray, pixel_km2: float | np.ndarray) -> Score:
    """Hit rate and false-alarm area of a forecast mask against an observed mask."""
    area = np.broadcast_to(np.asarray(pixel_km2, dtype=np.float64), observed.shape)
    obs = float(area[observed].sum())
    hit = float(area[forecast & observed].sum())
    return Score(hit / obs if obs > 0.0 else float("nan"), float(area[forecast & ~observed].sum()), obs)


def polygons(cells: Sequence[RadarCell]) -> list[shapely.Polygon]:
    return [c.polygon() for c in cells]


def alg7_forecast(scan1: Sequence[RadarCell], scan2: Sequence[RadarCell], t_s: float, dt_s: float,
                  n: int = 3) -> list[list[shapely.Polygon]]:
    """Alg. 7 forecast sets 1..n (t2 + k*dt_s) of lon/lat cells, as polygons."""
    from wxavoid.spec.core.forecast import forecast

    aeqd = frame_for(scan1, scan2)
    sets = forecast(to_metres(aeqd, scan1), to_metres(aeqd, scan2), t_s, dt_s, n=n, gate_mps=40.0)
    out = []
    for cells in sets:
        rings = [to_lonlat(aeqd, r) for r in cells]
        out.append([shapely.Polygon(np.column_stack(r)) for r in rings])
    return out
