"""`make bench`: median time per plan, C core vs Python reference, one process.

Default scenario: the thesis's §4.11 leg [9.2, 47.5] -> [12.0, 50.0] at 180 kt,
10 octagonal cells (8 vertices) near the leg, 3 forecasts (cells drift 50 km/h)."""

from __future__ import annotations

import math
import statistics
import sys
import timeit
from typing import Any

import numpy as np

import pywrap
from spec.core.frame import Aeqd
from spec.core.params import SPECS
from spec.core.scenario import parse_scenario


def bench_scenario(seed: int = 7, n_cells: int = 10, n_vertices: int = 8) -> dict[str, Any]:
    src, dst = (9.2, 47.5), (12.0, 50.0)
    proj = Aeqd.at_midpoint(src, dst, SPECS["default"].earth_radius_m)
    (sx, sy), (tx, ty) = proj.forward(*src), proj.forward(*dst)
    L = math.hypot(tx - sx, ty - sy)
    ux, uy = (tx - sx) / L, (ty - sy) / L
    rng = np.random.default_rng(seed)
    dt = 225.2                           # s, about dT of this leg at 180 kt
    v = 50.0 / 3.6                       # m/s
    sets: list[list[dict[str, list[float]]]] = [[], [], []]
    for _ in range(n_cells):
        along = rng.uniform(0.1, 0.9) * L
        lateral = rng.uniform(-30e3, 30e3)
        r = rng.uniform(8e3, 22e3)
        heading = rng.uniform(0, 2 * math.pi)
        cx, cy = sx + along * ux + lateral * uy, sy + along * uy - lateral * ux
        for k in range(3):
            ox, oy = cx + (k + 1) * dt * v * math.cos(heading), cy + (k + 1) * dt * v * math.sin(heading)
            ring = [proj.inverse(ox + r * math.cos(2 * math.pi * i / n_vertices + 0.1),
                                 oy + r * math.sin(2 * math.pi * i / n_vertices + 0.1)) for i in range(n_vertices)]
            sets[k].append({"lon": [p[0] for p in ring], "lat": [p[1] for p in ring]})
    return {"source": list(src), "target": list(dst), "speed_kt": 180, "forecasts": sets}


def median_time(fn, number: int, repeat: int) -> float:
    return statistics.median(timeit.repeat(fn, number=number, repeat=repeat)) / number


def main() -> int:
    doc = bench_scenario()
    spec = SPECS["default"]
    eng = pywrap.c_engine("default")
    eng.fill(parse_scenario(doc, spec))
    assert eng.run() == 0
    c_res = pywrap.plan(doc, engine="c")
    py_res = pywrap.plan(doc, engine="python")
    same = c_res == py_res
    t_c_raw = median_time(eng.run, number=2000, repeat=15)
    t_c_api = median_time(lambda: pywrap.plan(doc, engine="c"), number=200, repeat=15)
    t_py = median_time(lambda: pywrap.plan(doc, engine="python"), number=10, repeat=15)
    g = c_res["grid"]
    print(f"scenario: §4.11 leg, {len(doc['forecasts'][0])} cells x 8 vertices x 3 forecasts, "
          f"grid {g['n']}x{g['n']} (d = {g['spacing_m'] / 1e3:.2f} km), {c_res['expanded']} states expanded, "
          f"through weather: {c_res['through_weather']}; C == Python: {same}")
    print(f"C core, wxa_plan() call      : median {t_c_raw * 1e6:9.2f} us/plan")
    print(f"C engine via pywrap.plan()   : median {t_c_api * 1e6:9.2f} us/plan (JSON dict -> struct -> dict)")
    print(f"Python reference engine      : median {t_py * 1e6:9.2f} us/plan")
    print(f"ratio Python / C core        : {t_py / t_c_raw:9.1f}x")
    print(f"ratio Python / C via pywrap  : {t_py / t_c_api:9.1f}x")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
