"""Weather forecast from two scans (thesis Alg. 7, docs/design.md, Time and forecasts): the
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

Input checks (WxaError, a ValueError, with the status code and the field; in
C, the same status and wxa_error_t), in this order, each argument checked in
full before the next: every ring of scan 1, then of scan 2, a (k, 2) array
(bad_argument: structure, which the C types fix); T_s finite and > 0; dT_s finite and > 0; lead_s finite
and lead_s + dT_s >= 0; gate_mps not NaN and > 0 (+inf disables the gate); n
an integer in 1..3 (the spec's max_forecasts when a spec is given); then scan
1, then scan 2: at most max_cells cells (with a spec), then cell by cell: at
most max_vertices vertices (with a spec), at least 3, every coordinate finite
(vertex by vertex, x before y). Convexity is not required: the rules hold for
any ring.

Output check (docs/design.md: every forecast vertex must be finite): finite inputs can
still overflow (a subnormal T_s with the gate off gives an infinite velocity,
and h = 0 times it, at lead_s = -dT_s, is NaN; a huge dT_s moves a vertex to
infinity). Every velocity component and every moved vertex is checked, cell
by cell in scan-2 order, velocity first, then forecast by forecast, vertex by
vertex, x before y: the first non-finite value raises WxaError
forecast_nonfinite naming it (`scan2[c].velocity[axis]` or
`out[k][c].vertex[i][axis]`, k = N_t - 1; in C the same status and location,
and the output is not to be used).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from typing import NoReturn

import numpy as np

from wxavoid.spec.core.constants import GATE_MPS
from wxavoid.spec.core.errors import AXIS_NONE, WxaError, count_message, field_text
from wxavoid.spec.core.params import PlannerSpec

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


def forecast_detail(code: str, field: str, value: object, lo: float = 0.0, hi: float = 0.0) -> str:
    """The message of a located forecast error (both engines word it here): `value` is the
    offending argument as the caller gave it, or the count or coordinate; [lo, hi] the limits."""
    if code == "bad_argument":
        return f"must be a real number, got {value!r}" if field != "scan_cell" else f"must be a (k, 2) array, got {value!r}"
    if field == "gate_mps":
        what = "not be NaN" if code == "nonfinite" else "be > 0"
        return f"must {what} (math.inf disables the gate), got {value!r}"
    if field in ("velocity", "out_vertex"):
        return f"is not finite (overflow), got {value!r}"
    if code == "nonfinite":
        return f"must be finite, got {value!r}"
    if field == "lead_s":
        return f"must be >= -dT_s = {lo!r} (every horizon >= 0), got {value!r}"
    if field == "forecast_n":
        return f"must be an integer in 1..{int(hi)}, got {value!r}"
    if code in ("too_many_cells", "too_many_vertices"):
        return count_message(code, value, int(hi))
    if code == "cell_degenerate":
        return f"{value} vertices, at least 3 needed"
    return f"must be > 0, got {value!r}"


def _fail(code: str, field: str, value: object, k: int = 0, c: int = 0, i: int = 0, axis: int = AXIS_NONE,
          lo: float = 0.0, hi: float = 0.0) -> NoReturn:
    raise WxaError(code, field_text(field, k, c, i, axis), forecast_detail(code, field, value, lo, hi))


def _real(v: object) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def check_arguments(T_s: float, dT_s: float, n: int, lead_s: float, gate_mps: float, max_forecasts: int) -> None:
    """Rule checks of the scalar arguments, field by field in the order T_s, dT_s, lead_s,
    gate_mps, n; each: a real number, then finite, then in range (WxaError naming it)."""
    for field, v in (("t_s", T_s), ("dt_s", dT_s), ("lead_s", lead_s), ("gate_mps", gate_mps)):
        if not _real(v):
            _fail("bad_argument", field, v)
        if math.isnan(v) or (field != "gate_mps" and math.isinf(v)):
            _fail("nonfinite", field, v)
        if field in ("t_s", "dt_s", "gate_mps") and not v > 0.0:
            _fail("param_range", field, v)
        if field == "lead_s" and v + dT_s < 0.0:
            _fail("param_range", field, v, lo=-float(dT_s))
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= max_forecasts:
        _fail("param_range", "forecast_n", n, lo=1.0, hi=float(max_forecasts))


def as_scan(s: int, scan: Sequence[object]) -> list[np.ndarray]:
    """Scan `s` (1 or 2) as float64 (k, 2) rings; another shape raises WxaError("bad_argument")."""
    out = []
    for c, ring in enumerate(scan):
        a = np.asarray(ring, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != 2:
            raise WxaError("bad_argument", field_text("scan_cell", s, c), forecast_detail("bad_argument", "scan_cell", a.shape))
        out.append(a)
    return out


def check_scan(s: int, rings: Sequence[np.ndarray], max_cells: int | None, max_vertices: int | None) -> None:
    """Scan `s`: at most max_cells cells, then cell by cell: at most max_vertices vertices, at least
    3, every coordinate finite (vertex by vertex, x before y); None: no capacity limit."""
    if max_cells is not None and len(rings) > max_cells:
        _fail("too_many_cells", "scan", len(rings), k=s, hi=float(max_cells))
    for c, a in enumerate(rings):
        k = a.shape[0]
        if max_vertices is not None and k > max_vertices:
            _fail("too_many_vertices", "scan_cell", k, k=s, c=c, hi=float(max_vertices))
        if k < 3:
            _fail("cell_degenerate", "scan_cell", k, k=s, c=c, lo=3.0)
        bad = np.flatnonzero(~np.isfinite(a))        # row-major: vertex i, then axis
        if bad.size:
            i, axis = divmod(int(bad[0]), 2)
            _fail("nonfinite", "scan_vertex", float(a[i, axis]), k=s, c=c, i=i, axis=axis)


def _finite_or_raise(field: str, k: int, c: int, i: int, x: float, y: float) -> None:
    for axis, v in enumerate((x, y)):
        if not math.isfinite(v):
            _fail("forecast_nonfinite", field, v, k=k, c=c, i=i, axis=axis)


def forecast(scan1: Sequence[np.ndarray], scan2: Sequence[np.ndarray], T_s: float, dT_s: float,
             n: int = 3, lead_s: float = 0.0, gate_mps: float = GATE_MPS,
             spec: PlannerSpec | None = None) -> list[list[np.ndarray]]:
    """Forecasts for t2 + lead_s + N_t*dT_s, N_t = 1..n, from scans at t2 - T_s and t2.
    `spec`: the capacity of a generated core (its max_forecasts, max_cells, max_vertices), so that
    this refuses what that core refuses; None: n up to 3 and any number of cells and vertices."""
    rings1, rings2 = as_scan(1, scan1), as_scan(2, scan2)
    check_arguments(T_s, dT_s, n, lead_s, gate_mps, MAX_FORECASTS if spec is None else spec.max_forecasts)
    for s, rings in ((1, rings1), (2, rings2)):
        check_scan(s, rings, None if spec is None else spec.max_cells, None if spec is None else spec.max_vertices)
    vel = velocities(rings1, rings2, float(T_s), float(gate_mps))
    out: list[list[np.ndarray]] = [[] for _ in range(n)]
    for c, (ring, (vx, vy)) in enumerate(zip(rings2, vel)):
        _finite_or_raise("velocity", 0, c, 0, vx, vy)
        for nt in range(1, n + 1):
            h = float(lead_s) + float(nt) * float(dT_s)
            moved = np.empty_like(ring)
            for i in range(ring.shape[0]):
                moved[i, 0] = float(ring[i, 0]) + h * vx
                moved[i, 1] = float(ring[i, 1]) + h * vy
                _finite_or_raise("out_vertex", nt - 1, c, i, float(moved[i, 0]), float(moved[i, 1]))
            out[nt - 1].append(moved)
    return out
