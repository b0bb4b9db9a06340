"""Nowcast benchmark on the OPERA sequence (2018-08-24 18:00-19:45 UTC, 15 min).

    .venv/bin/python -m studies.nowcast_opera      # prints a markdown table

For every scan k with a predecessor and three successors, forecasts for
+15/+30/+45 min are scored against the observed >= 40 dBZ pixels
(wxavoid.spec.ingest.nowcast): the project's two-scan cell forecast (Alg. 7, scans
k-1 and k), persistence of the cells of scan k, persistence of the pixels of
scan k, and, when pysteps (with OpenCV) is installed, pysteps' Lucas-Kanade
motion field of scans k-2..k extrapolated semi-Lagrangian from the rain field
of scan k, thresholded at the rain rate of 40 dBZ. Reads ../shared/data (or
WXA_SHARED_DATA); a study, not a test.

It also measures how far Alg. 7 misses: for every observed >= 40 dBZ pixel, the
distance to the nearest forecast cell at each lead (0 when covered), and the
growth rates of its median and 90th percentile with lead (least-squares lines
through 0): the margin growth (median) and the clearance (90th percentile minus
median) of wxavoid.spec.core.timing."""

from __future__ import annotations

import sys
import time
from collections import defaultdict

import numpy as np

from wxavoid.spec.ingest import CellOptions, cells_from_grid, read_grid
from wxavoid.spec.ingest.grid import ReflectivityGrid, dbz_to_rain_rate
from wxavoid.spec.ingest.nowcast import Score, alg7_forecast, polygons, rasterize, score
from tests.support.ingest_data import OPERA_DIR

THRESHOLD_DBZ = 40.0
DT_S = 900.0
LEADS = (1, 2, 3)
PIXEL_KM2 = 4.0               # 2 km x 2 km, equal-area LAEA
MARGIN_PX = 30
OPTIONS = CellOptions(threshold_dbz=THRESHOLD_DBZ, max_cells=512)


def window(grids: list[ReflectivityGrid]) -> tuple[slice, slice]:
    """Rows and columns spanning every pixel at or above the threshold, plus a margin."""
    hot = np.any([np.nan_to_num(g.dbz, nan=-99.0) >= THRESHOLD_DBZ for g in grids], axis=0)
    r, c = np.nonzero(hot)
    n_r, n_c = hot.shape
    return (slice(max(r.min() - MARGIN_PX, 0), min(r.max() + MARGIN_PX + 1, n_r)),
            slice(max(c.min() - MARGIN_PX, 0), min(c.max() + MARGIN_PX + 1, n_c)))


def pysteps_masks(rates: list[np.ndarray], k: int) -> list[np.ndarray] | None:
    """pysteps LK + semi-Lagrangian extrapolation of scan k, thresholded; None without pysteps."""
    try:
        from pysteps import extrapolation, motion
    except ImportError:
        return None
    frames = np.stack([np.nan_to_num(r, nan=0.0) for r in rates[max(k - 2, 0):k + 1]])
    velocity = motion.get_method("LK")(frames)
    fc = extrapolation.get_method("semilagrangian")(frames[-1], velocity, len(LEADS))
    r40 = dbz_to_rain_rate(THRESHOLD_DBZ)
    return [np.nan_to_num(f, nan=0.0) >= r40 for f in fc]


def forecasts(k: int, grids: list, cells: list, rates: list, lon: np.ndarray, lat: np.ndarray,
              observed: list) -> dict[str, list[np.ndarray]]:
    """Forecast masks for leads 1..3 from scan k, by method."""
    t_s = (grids[k].time - grids[k - 1].time).total_seconds()
    alg7 = [rasterize(s, lon, lat) for s in alg7_forecast(cells[k - 1], cells[k], t_s, DT_S, n=len(LEADS))]
    persist = rasterize(polygons(cells[k]), lon, lat)
    out = {"Alg. 7 cells (2 scans)": alg7, "persistence, cells": [persist] * len(LEADS),
           "persistence, pixels": [observed[k]] * len(LEADS)}
    steps = pysteps_masks(rates, k)
    if steps is not None:
        out["pysteps LK, pixels"] = steps
    return out


def miss_distances(alg7: list[np.ndarray], observed: list[np.ndarray], k: int) -> dict[int, np.ndarray]:
    """km from each observed pixel at k + j to the nearest Alg. 7 pixel for lead j (2 km pixels)."""
    from scipy.ndimage import distance_transform_edt

    return {j: distance_transform_edt(~m)[observed[k + j]] * 2.0 for j, m in zip(LEADS, alg7)}


def miss_table(misses: dict[int, list[np.ndarray]]) -> str:
    """Quantiles of the miss distance per lead and the median's growth rate, m/s."""
    lines = ["| lead | median km | 80 % km | 90 % km |", "| ---: | ---: | ---: | ---: |"]
    leads, qs = [], []
    for j in LEADS:
        d = np.concatenate(misses[j])
        q = np.quantile(d, [0.5, 0.8, 0.9])
        lines.append(f"| +{int(j * DT_S / 60)} min | {q[0]:.1f} | {q[1]:.1f} | {q[2]:.1f} |")
        leads.append(j * DT_S)
        qs.append(q * 1000.0)
    t, m = np.array(leads), np.array(qs)
    rate = (t @ m) / (t @ t)             # m/s per quantile, least squares through 0
    lines.append(f"\nmiss distance grows at {rate[0]:.2f} m/s of lead (median), {rate[2]:.2f} m/s (90 %) "
                 "(least squares through 0)")
    return "\n".join(lines)


def run() -> tuple[dict, int]:
    files = sorted(OPERA_DIR.glob("T_PAAH21_C_EUOC_*.hdf"))
    if len(files) < 5:
        raise SystemExit(f"needs the OPERA sequence in {OPERA_DIR} (set WXA_SHARED_DATA)")
    grids = [read_grid(f) for f in files]
    rows, cols = window(grids)
    rr, cc = np.meshgrid(np.arange(rows.start, rows.stop), np.arange(cols.start, cols.stop), indexing="ij")
    lon, lat = (np.reshape(a, rr.shape) for a in grids[0].centres(rr.ravel(), cc.ravel()))
    dbz = [g.dbz[rows, cols] for g in grids]
    observed = [np.nan_to_num(d, nan=-99.0) >= THRESHOLD_DBZ for d in dbz]
    rates = [np.where(np.isfinite(d), np.power(np.power(10.0, d / 10.0) / 200.0, 1.0 / 1.6), 0.0) for d in dbz]
    cells = [cells_from_grid(g, OPTIONS) for g in grids]
    table: dict[tuple[int, str], list[Score]] = defaultdict(list)
    misses: dict[int, list[np.ndarray]] = defaultdict(list)
    bases = range(1, len(grids) - len(LEADS))
    for k in bases:
        made = forecasts(k, grids, cells, rates, lon, lat, observed)
        for method, masks in made.items():
            for j, m in zip(LEADS, masks):
                table[(j, method)].append(score(m, observed[k + j], PIXEL_KM2))
        for j, d in miss_distances(made["Alg. 7 cells (2 scans)"], observed, k).items():
            misses[j].append(d)
    table[("misses", "")] = misses  # type: ignore[assignment]
    return table, len(bases)


def markdown(table: dict, n_bases: int) -> str:
    lines = [f"Nowcast, OPERA 2018-08-24, >= {THRESHOLD_DBZ:.0f} dBZ (Marshall-Palmer), mean over {n_bases} "
             "forecast times", "", "| lead | method | hit rate | false-alarm area km² | observed km² |",
             "| ---: | --- | ---: | ---: | ---: |"]
    for (j, method), scores in sorted((k, v) for k, v in table.items() if k[0] != "misses"):
        hit = np.nanmean([s.hit_rate for s in scores])
        fa = np.mean([s.false_alarm_km2 for s in scores])
        obs = np.mean([s.observed_km2 for s in scores])
        lines.append(f"| +{int(j * DT_S / 60)} min | {method} | {hit:.3f} | {fa:.0f} | {obs:.0f} |")
    return "\n".join(lines)


def main() -> int:
    t0 = time.perf_counter()
    table, n = run()
    misses = table.pop(("misses", ""))
    print(markdown(table, n))
    print("\nHow far Alg. 7 misses: km from an observed >= 40 dBZ pixel to the nearest forecast cell\n")
    print(miss_table(misses))
    if not any(m.startswith("pysteps") for _, m in table):
        print("\n(pysteps not installed: `pip install pysteps opencv-python-headless` adds its column)")
    print(f"\n({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
