"""Random storms from a seed: a sim scenario with k convex cells crossing the leg.

Each cell is an irregular convex polygon (7 vertices at random angles, radii
75–100 % of its size) centred at a random point of the leg's box (along track
`along` fraction of the leg, lateral offset within `lateral_km`), moving at a
random speed in a random direction; its geometry holds (`at_s`) when an
aircraft flying the direct leg at `speed_kt` passes abeam the centre, so
cells really meet the aircraft. The same seed always gives the same storm.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import DEFAULT_SPEC, KT_TO_MPS
from wxavoid.spec.geometry import convex_clean

DEFAULTS: dict[str, Any] = {
    "source": [9.2, 47.5], "target": [12.0, 50.0], "speed_kt": 180.0,
    "cells": [1, 4],                 # k, inclusive range
    "radius_km": [8.0, 25.0],
    "speed_kmh": [0.0, 60.0],
    "along": [0.2, 0.8],
    "lateral_km": 20.0,
    "sim": {},
}


def _pair(fld: str, v: Any, lo: float, hi: float) -> list[float]:
    if (not isinstance(v, list) or len(v) != 2 or not all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                         for x in v) or not lo <= v[0] <= v[1] <= hi):
        raise ValueError(f"{fld}: must be [lo, hi] with {lo:g} <= lo <= hi <= {hi:g}")
    return [v[0], v[1]]


def check_storms(tbl: Any) -> dict[str, Any]:
    """The [storms] table with defaults filled in; ValueError names the bad key."""
    if not isinstance(tbl, dict):
        raise ValueError("storms: must be a table")
    bad = set(tbl) - set(DEFAULTS)
    if bad:
        raise ValueError(f"storms.{sorted(bad)[0]}: unknown key (known: {', '.join(sorted(DEFAULTS))})")
    s = {**DEFAULTS, **tbl}
    for key in ("source", "target"):
        p = s[key]
        if (not isinstance(p, list) or len(p) != 2 or not all(isinstance(x, (int, float)) for x in p)
                or not (-180.0 <= p[0] <= 180.0 and -90.0 <= p[1] <= 90.0)):
            raise ValueError(f"storms.{key}: must be [lon, lat] in degrees")
    k = s["cells"]
    if not isinstance(k, list) or len(k) != 2 or not all(isinstance(x, int) for x in k) or not 1 <= k[0] <= k[1] <= 64:
        raise ValueError("storms.cells: must be integers [kmin, kmax] with 1 <= kmin <= kmax <= 64")
    _pair("storms.radius_km", s["radius_km"], 0.5, 200.0)
    _pair("storms.speed_kmh", s["speed_kmh"], 0.0, 200.0)
    _pair("storms.along", s["along"], 0.0, 1.0)
    if not isinstance(s["lateral_km"], (int, float)) or not 0.0 <= s["lateral_km"] <= 200.0:
        raise ValueError("storms.lateral_km: must be a number in [0, 200]")
    if not isinstance(s["speed_kt"], (int, float)) or not 1.0 <= s["speed_kt"] <= 1200.0:
        raise ValueError("storms.speed_kt: must be a number in [1, 1200]")
    if not isinstance(s["sim"], dict):
        raise ValueError("storms.sim: must be a table of sim settings")
    return s


def _cell(rng: np.random.Generator, leg: LegFrame, aeqd: Aeqd, s: dict[str, Any], v: float, k: int) -> dict[str, Any]:
    y = rng.uniform(*s["along"]) * leg.length
    x = rng.uniform(-1.0, 1.0) * s["lateral_km"] * 1000.0
    centre = np.array(leg.from_leg(x, y))
    r = rng.uniform(*s["radius_km"]) * 1000.0
    ang = np.sort(rng.uniform(0.0, 2.0 * np.pi, 7))
    rad = r * rng.uniform(0.75, 1.0, 7)
    ring = convex_clean(centre + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)]))
    if ring is None or len(ring) < 3:                     # degenerate draw: fall back to a triangle
        ring = centre + r * np.array([[1.0, 0.0], [-0.5, 0.866], [-0.5, -0.866]])
    towards, speed = rng.uniform(0.0, 2.0 * math.pi), rng.uniform(*s["speed_kmh"])
    ll = [aeqd.inverse(float(p[0]), float(p[1])) for p in ring]
    return {"name": f"storm cell {k + 1}", "lon": [p[0] for p in ll], "lat": [p[1] for p in ll],
            "velocity_kmh": [speed * math.sin(towards), speed * math.cos(towards)], "at_s": y / v}


def random_storms(seed: int, settings: dict[str, Any] | None = None) -> dict[str, Any]:
    """The sim scenario document of storm `seed` (see the module docstring)."""
    s = check_storms(settings or {})
    src, dst = tuple(s["source"]), tuple(s["target"])
    aeqd = Aeqd.at_midpoint(src, dst, DEFAULT_SPEC.earth_radius_m)
    leg = LegFrame.between(aeqd.forward(*src), aeqd.forward(*dst))
    rng = np.random.default_rng(seed)
    n = int(rng.integers(s["cells"][0], s["cells"][1] + 1))
    v = s["speed_kt"] * KT_TO_MPS
    cells = [_cell(rng, leg, aeqd, s, v, k) for k in range(n)]
    return {"name": f"random storms, seed {seed}", "source": list(src), "target": list(dst),
            "speed_kt": float(s["speed_kt"]), "weather": cells, "sim": dict(s["sim"])}
