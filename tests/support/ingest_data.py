"""Paths and helpers shared by the ingest tests (their fixtures: tests/ingest/fixtures/; the shared data)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "ingest" / "fixtures"
# The project's shared data beside the clone (CI), or where WXA_SHARED_DATA points (e.g. from a worktree).
SHARED = Path(os.environ.get("WXA_SHARED_DATA") or ROOT.parent / "shared" / "data")
KLBB = SHARED / "nexrad" / "KLBB20160601_150025_V06"
OPERA_DIR = SHARED / "opera" / "20180824"


def window_corners(where: Any, r0: int, r1: int, c0: int, c1: int) -> dict[str, float]:
    """ODIM corner attributes of the pixel window rows r0:r1, cols c0:c1 of a composite."""
    from pyproj import CRS, Transformer

    crs = CRS.from_proj4(where.attrs["projdef"].decode())
    fwd = Transformer.from_crs(crs.geodetic_crs, crs, always_xy=True)
    inv = Transformer.from_crs(crs, crs.geodetic_crs, always_xy=True)
    x0, y0 = fwd.transform(float(where.attrs["UL_lon"]), float(where.attrs["UL_lat"]))
    xs, ys = float(where.attrs["xscale"]), float(where.attrs["yscale"])
    out = {}
    for name, r, c in (("UL", r0, c0), ("UR", r0, c1), ("LL", r1, c0), ("LR", r1, c1)):
        lon, lat = inv.transform(x0 + c * xs, y0 - r * ys)
        out[f"{name}_lon"], out[f"{name}_lat"] = float(lon), float(lat)
    return out
