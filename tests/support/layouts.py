"""Seeded closed-loop layouts shared by the sim tests and the §4.6 study."""

from __future__ import annotations

import numpy as np

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import DEFAULT_SPEC, KT_TO_MPS
from wxavoid.spec.geometry import convex_clean

SRC, DST = (9.2, 47.5), (12.0, 50.0)


def layout(seed: int) -> dict:
    """A thesis-like layout (Figs 58–62): four irregular convex cells moving NW at
    50 km/h, each crossing the leg near the time the aircraft passes there.
    examples/sim_4_6_cells.json is layout(7), its vertices rounded to 1e-4°."""
    aeqd = Aeqd.at_midpoint(SRC, DST, DEFAULT_SPEC.earth_radius_m)
    leg = LegFrame.between(aeqd.forward(*SRC), aeqd.forward(*DST))
    v = 180.0 * KT_TO_MPS
    rng = np.random.default_rng(seed)
    cells = []
    for k, frac in enumerate((0.3, 0.45, 0.6, 0.75)):
        y = frac * leg.length + rng.uniform(-10e3, 10e3)
        centre = np.array(leg.from_leg(rng.uniform(-15e3, 15e3), y))
        r = rng.uniform(12e3, 22e3)
        ang = np.sort(rng.uniform(0.0, 2.0 * np.pi, 7))
        rad = r * rng.uniform(0.75, 1.0, 7)
        pts = centre + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
        pts = convex_clean(pts)
        ll = [aeqd.inverse(*p) for p in pts]
        cells.append({"name": f"cell {k + 1}", "lon": [p[0] for p in ll], "lat": [p[1] for p in ll],
                      "velocity_kmh": [-35.3553, 35.3553], "at_s": y / v})
    return {"source": list(SRC), "target": list(DST), "speed_kt": 180, "weather": cells, "sim": {}}
