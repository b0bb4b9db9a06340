"""Weather forecast from two scans (thesis Alg. 7, DESIGN.md §7): the
executable spec that the generated C forecast mirrors operation by operation.

Input and output are plain float64 arrays in one local metric frame (metres);
the arithmetic uses `math` and Python floats only (no numpy, no shapely), so a
C translation that keeps the evaluation order below agrees bit for bit.

Rules, in the order they are applied:

1. Centroid of every cell of both scans: the polygon's area centroid by the
   shoelace formula, taken relative to the cell's vertex 0 (this keeps the
   products small far from the frame's origin). With (x0, y0) = vertex 0 and
   i = 0..k-1 in index order, j = (i + 1) mod k:
       xi = x[i] - x0;  yi = y[i] - y0;  xj = x[j] - x0;  yj = y[j] - y0
       c  = xi*yj - xj*yi
       a2 = a2 + c;  sx = sx + (xi + xj)*c;  sy = sy + (yi + yj)*c
   (a2, sx, sy start at 0.0). If a2 != 0.0 the centroid is
       (x0 + sx / (3.0*a2),  y0 + sy / (3.0*a2)),
   else (a degenerate ring) the vertex mean relative to vertex 0:
       mx = mx + (x[i] - x0) for i in index order, then (x0 + mx / k, ...).
   Orientation does not matter (sx and a2 change sign together). A repeated
   closing vertex contributes nothing to a2, sx, sy.
2. Matching (not one-to-one): cell i of scan 2 takes as partner the cell j of
   scan 1 whose centroid is nearest, by the squared distance
       dx = c2x - c1x;  dy = c2y - c1y;  d2 = dx*dx + dy*dy,
   among the cells with d2 <= g*g, g = gate_mps * T_s (the farthest a cell
   can move in T_s). Candidates are visited in index order j = 0, 1, ...; the
   first candidate is taken, a later one replaces it only when its d2 is
   strictly smaller, so the lowest index wins a tie. Several scan-2 cells may
   share a partner (a cell that split). Scan-1 cells without a scan-2 cell are
   dropped: the forecast describes the cells of scan 2 only.
3. Velocity of cell i: vx = (c2x - c1x) / T_s, vy = (c2y - c1y) / T_s with its
   partner; a cell without a partner (scan 1 empty, or none within the gate)
   gets vx = vy = 0.0, i.e. it is kept where it is.
4. Forecast N_t = 1..n: every vertex of scan-2 cell i is moved by
       h = lead_s + float(N_t) * dT_s;   x' = x + h*vx;   y' = y + h*vy
   (lead_s = 0 is Alg. 7 exactly: the forecasts hold for t2 + N_t*dT; lead_s
   may be negative down to -dT_s, so that h >= 0 for every forecast). Output
   forecast N_t holds the cells in scan-2 order, each with scan 2's vertices in
   their order.

Input checks (ValueError naming the argument; in C, status codes), in this
order: T_s and dT_s finite and > 0; lead_s finite and lead_s + dT_s >= 0;
gate_mps > 0 (not NaN; +inf disables the gate); n an integer in 1..3; every
cell of scan 1, then of scan 2, a (k, 2) array with k >= 3 and finite vertices.
Convexity is not required: the rules hold for any ring.

Output check (DESIGN: every forecast output is finite): finite inputs can
still overflow (a subnormal T_s with the gate off gives an infinite velocity,
and h = 0 times it, at lead_s = -dT_s, is NaN; a huge dT_s moves a vertex to
infinity). Every velocity component and every moved vertex is checked, cell
by cell in scan-2 order, velocity first, then forecast by forecast, vertex by
vertex: the first non-finite value raises ValueError naming it (in C,
status forecast_nonfinite, and the output is not to be used).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from spec.core.constants import GATE_MPS

MAX_FORECASTS = 3


def centroid(ring: np.ndarray) -> tuple[float, float]:
    """Area centroid of a ring (rule 1)."""
    k = int(ring.shape[0])
    x0, y0 = float(ring[0, 0]), float(ring[0, 1])
    a2 = sx = sy = 0.0
    for i in range(k):
        j = (i + 1) % k
        xi, yi = float(ring[i, 0]) - x0, float(ring[i, 1]) - y0
        xj, yj = float(ring[j, 0]) - x0, float(ring[j, 1]) - y0
        c = xi * yj - xj * yi
        a2 = a2 + c
        sx = sx + (xi + xj) * c
        sy = sy + (yi + yj) * c
    if a2 != 0.0:
        return (x0 + sx / (3.0 * a2), y0 + sy / (3.0 * a2))
    mx = my = 0.0
    for i in range(k):
        mx = mx + (float(ring[i, 0]) - x0)
        my = my + (float(ring[i, 1]) - y0)
    return (x0 + mx / float(k), y0 + my / float(k))


def match(scan1: Sequence[np.ndarray], scan2: Sequence[np.ndarray], T_s: float,
          gate_mps: float = GATE_MPS) -> list[int]:
    """Partner index in scan 1 of every scan-2 cell, -1 for none (rule 2)."""
    g = gate_mps * T_s
    g2 = g * g
    c1 = [centroid(r) for r in scan1]
    out = []
    for ring in scan2:
        c2x, c2y = centroid(ring)
        best, best_d2 = -1, 0.0
        for j, (c1x, c1y) in enumerate(c1):
            dx = c2x - c1x
            dy = c2y - c1y
            d2 = dx * dx + dy * dy
            if d2 <= g2 and (best == -1 or d2 < best_d2):
                best, best_d2 = j, d2
        out.append(best)
    return out


def velocities(scan1: Sequence[np.ndarray], scan2: Sequence[np.ndarray], T_s: float,
               gate_mps: float = GATE_MPS) -> list[tuple[float, float]]:
    """Centroid velocity (m/s) of every scan-2 cell (rules 2 and 3)."""
    partners = match(scan1, scan2, T_s, gate_mps)
    out = []
    for ring, j in zip(scan2, partners):
        if j < 0:
            out.append((0.0, 0.0))
            continue
        c2x, c2y = centroid(ring)
        c1x, c1y = centroid(scan1[j])
        out.append(((c2x - c1x) / T_s, (c2y - c1y) / T_s))
    return out


def _finite_or_raise(i: int, what: str, *values: float) -> None:
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"scan2[{i}]: {what} is not finite (overflow), got {values!r}")


def _check(T_s: float, dT_s: float, n: int, lead_s: float, gate_mps: float,
           scans: tuple[Sequence[np.ndarray], Sequence[np.ndarray]]) -> None:
    for name, v in (("T_s", T_s), ("dT_s", dT_s)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
            raise ValueError(f"{name}: must be a finite number > 0, got {v!r}")
    if not (isinstance(lead_s, (int, float)) and math.isfinite(lead_s) and lead_s + dT_s >= 0.0):
        raise ValueError(f"lead_s: must be a finite number >= -dT_s (every horizon >= 0), got {lead_s!r}")
    if not (isinstance(gate_mps, (int, float)) and not math.isnan(gate_mps) and gate_mps > 0.0):
        raise ValueError(f"gate_mps: must be > 0 (math.inf disables the gate), got {gate_mps!r}")
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_FORECASTS:
        raise ValueError(f"n: must be an integer in 1..{MAX_FORECASTS}, got {n!r}")
    for s, scan in enumerate(scans, start=1):
        for i, ring in enumerate(scan):
            a = np.asarray(ring)
            if a.ndim != 2 or a.shape[1] != 2 or a.shape[0] < 3:
                raise ValueError(f"scan{s}[{i}]: must be a (k, 2) array with k >= 3, got shape {a.shape}")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"scan{s}[{i}]: vertices must be finite")


def forecast(scan1: Sequence[np.ndarray], scan2: Sequence[np.ndarray], T_s: float, dT_s: float,
             n: int = 3, lead_s: float = 0.0, gate_mps: float = GATE_MPS) -> list[list[np.ndarray]]:
    """Forecasts for t2 + lead_s + N_t*dT_s, N_t = 1..n, from scans at t2 - T_s and t2."""
    _check(T_s, dT_s, n, lead_s, gate_mps, (scan1, scan2))
    rings2 = [np.asarray(r, dtype=np.float64) for r in scan2]
    vel = velocities([np.asarray(r, dtype=np.float64) for r in scan1], rings2, float(T_s), float(gate_mps))
    out: list[list[np.ndarray]] = [[] for _ in range(n)]
    for c, (ring, (vx, vy)) in enumerate(zip(rings2, vel)):
        _finite_or_raise(c, "velocity", vx, vy)
        for nt in range(1, n + 1):
            h = float(lead_s) + float(nt) * float(dT_s)
            moved = np.empty_like(ring)
            for i in range(ring.shape[0]):
                moved[i, 0] = float(ring[i, 0]) + h * vx
                moved[i, 1] = float(ring[i, 1]) + h * vy
                _finite_or_raise(c, f"forecast {nt} vertex {i}", float(moved[i, 0]), float(moved[i, 1]))
            out[nt - 1].append(moved)
    return out
