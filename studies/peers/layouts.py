"""Peer-benchmark layouts: convex polygons in the unit square, scaled to a 300 km leg.

The leg runs along the grid from (0, 0) to (0, 300 km) (frame local_m); the
unit square maps to x in [-150, 150] km, y in [0, 300] km, which is the whole
N x N grid when d_corr = 300 km / (N - 1)."""

from __future__ import annotations

import math

import numpy as np

LEG_M = 300e3

# Five convex polygons (unit square, u across, v along the leg).
FIVE: list[list[tuple[float, float]]] = [
    [(0.40, 0.18), (0.62, 0.20), (0.66, 0.32), (0.52, 0.38), (0.38, 0.30)],
    [(0.20, 0.40), (0.48, 0.42), (0.50, 0.55), (0.30, 0.58), (0.18, 0.50)],
    [(0.55, 0.45), (0.80, 0.48), (0.82, 0.60), (0.60, 0.62)],
    [(0.35, 0.66), (0.58, 0.64), (0.66, 0.74), (0.56, 0.84), (0.40, 0.82), (0.32, 0.74)],
    [(0.10, 0.70), (0.25, 0.68), (0.28, 0.80), (0.12, 0.82)],
]


def random_cells(n: int, seed: int = 30) -> list[list[tuple[float, float]]]:
    """n seeded convex hexagons (radius 0.025..0.06) in [0.05, 0.95]^2."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        cu, cv, r = rng.uniform(0.1, 0.9), rng.uniform(0.1, 0.9), rng.uniform(0.025, 0.06)
        a0 = rng.uniform(0, math.pi)
        out.append([(cu + r * math.cos(a0 + i * math.pi / 3), cv + r * math.sin(a0 + i * math.pi / 3)) for i in range(6)])
    return out


LAYOUTS = {"five": FIVE, "thirty": random_cells(30)}


def to_metres(poly: list[tuple[float, float]]) -> list[tuple[float, float]]:
    return [((u - 0.5) * LEG_M, v * LEG_M) for u, v in poly]


def scenario(cells: list[list[tuple[float, float]]], n: int) -> dict:
    """The wxavoid scenario: grid side n (d_corr = 300 km / (n - 1)), one weather set."""
    sets = [{"x": [p[0] for p in to_metres(c)], "y": [p[1] for p in to_metres(c)]} for c in cells]
    d = LEG_M / (n - 1)
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, LEG_M], "forecasts": [sets],
            "params": {"d_corr_m": d * (1.0 + 1e-12)}}


def weight_grid(cells: list[list[tuple[float, float]]], n: int, inside: float = 1000.0) -> np.ndarray:
    """The peers' N x N grid (rows along the leg, columns across): 1 free, `inside` in a polygon."""
    d = LEG_M / (n - 1)
    xs = (np.arange(n) - (n - 1) / 2) * d
    ys = np.arange(n) * d
    X, Y = np.meshgrid(xs, ys)
    w = np.ones((n, n), dtype=np.float32)
    for c in cells:
        m = np.ones_like(X, dtype=bool)
        pts = to_metres(c)
        k = len(pts)
        sgn = _orientation(pts)
        for i in range(k):
            (ax, ay), (bx, by) = pts[i], pts[(i + 1) % k]
            m &= sgn * ((bx - ax) * (Y - ay) - (by - ay) * (X - ax)) >= 0.0
        w[m] = inside
    return w


def _orientation(pts: list[tuple[float, float]]) -> float:
    a = sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts)))
    return 1.0 if a > 0 else -1.0
