"""Scenario -> validated planning problem in the leg frame (WXA-REQ-002..011,
-018, -024, -026). Checks run in one fixed order, the C core's order."""

from __future__ import annotations

import math
from dataclasses import dataclass

from wxavoid.spec.core.cells import Cell, drop_closing_vertex, make_cell
from wxavoid.spec.core.errors import WxaError, count_message
from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import LOCAL_COORD_LIMIT_M, Params, PlannerSpec
from wxavoid.spec.core.scenario import Scenario, parse_scenario


@dataclass(frozen=True)
class Problem:
    """Everything the search needs, in the leg frame (metres)."""

    n: int                   # grid side (odd)
    d: float                 # node spacing, m
    col0: int                # active node
    row0: int
    forecasts: tuple[tuple[Cell, ...], ...]
    params: Params
    radar: bool              # radar half-plane rule in force
    vh: tuple[float, float] | None     # active - previous, leg frame (None: no previous)
    q: tuple[float, float] | None      # previous + (1+eps) vh
    leg: LegFrame
    aeqd: Aeqd | None        # None for the local_m frame

    @property
    def mid(self) -> int:
        return (self.n - 1) // 2

    def node_xy(self, col: int, row: int) -> tuple[float, float]:
        """Leg-frame coordinates of a grid node."""
        return (float(row - self.mid) * self.d, float(col) * self.d)

    def to_scenario_frame(self, col: int, row: int) -> tuple[float, float]:
        x, y = self.node_xy(col, row)
        px, py = self.leg.from_leg(x, y)
        return self.aeqd.inverse(px, py) if self.aeqd is not None else (px, py)


def _check_point(fld: str, p: tuple[float, float], geo: bool) -> None:
    lims = (180.0, 90.0) if geo else (LOCAL_COORD_LIMIT_M, LOCAL_COORD_LIMIT_M)
    for axis, (v, lim) in enumerate(zip(p, lims)):
        if not math.isfinite(v):
            raise WxaError("nonfinite", f"{fld}[{axis}]", f"must be finite, got {v!r}")
        if not -lim <= v <= lim:
            raise WxaError("coordinate_range", f"{fld}[{axis}]", f"{v!r} outside [{-lim!r}, {lim!r}]")


def grid_side(length: float, d_corr: float, spec: PlannerSpec) -> int | None:
    """n = max(ceil(L/d_corr)+1, 3) raised to odd; None when above the spec's maximum."""
    q = math.ceil(length / d_corr)
    if q > spec.max_grid_side - 1:
        return None
    n = max(int(q) + 1, 3)
    if n % 2 == 0:
        n = n + 1            # n even <= max - 1 (the max is odd): stays <= max
    return n


def leg_grid(length: float, d_corr: float, spec: PlannerSpec) -> tuple[int, float] | None:
    """(n, d): the grid side and the node spacing d = L / (n - 1) of a leg of `length` m at the grid
    rule's d_corr (WXA-REQ-010); None when the spec allows no grid that fine. The one place the
    leg's grid is computed (the planner, the binding's warnings, crops, the simulator, plan --scans)."""
    n = grid_side(length, d_corr, spec)
    if n is None:
        return None
    return n, length / float(n - 1)


@dataclass(frozen=True)
class Frames:
    """The projection (None for local_m) and the leg frame of one plan (C: frames_t)."""

    aeqd: Aeqd | None
    leg: LegFrame

    def to_leg(self, p: tuple[float, float]) -> tuple[float, float]:
        """Scenario frame (lon/lat or local m) -> leg frame, m."""
        q = self.aeqd.forward(p[0], p[1]) if self.aeqd is not None else p
        return self.leg.to_leg(*q)


def validate_inputs(scn: Scenario, spec: PlannerSpec) -> Params:
    """Parameters, weather-set count, leg points, cell counts and coordinates, in the C's order."""
    params = scn.params.validated()
    if not 1 <= len(scn.forecasts) <= spec.max_forecasts:
        raise WxaError("forecast_count", "forecasts", count_message("forecast_count", len(scn.forecasts), spec.max_forecasts))
    geo = scn.frame == "geo"
    _check_point("source", scn.source, geo)
    _check_point("target", scn.target, geo)
    if scn.active is not None:
        _check_point("active", scn.active, geo)
    if scn.previous is not None:
        _check_point("previous", scn.previous, geo)
    for k, ws in enumerate(scn.forecasts):
        if len(ws) > spec.max_cells:
            raise WxaError("too_many_cells", f"forecasts[{k}]", count_message("too_many_cells", len(ws), spec.max_cells))
        for c, ring in enumerate(ws):
            if len(ring) > spec.max_vertices:
                raise WxaError("too_many_vertices", f"forecasts[{k}][{c}]",
                               count_message("too_many_vertices", len(ring), spec.max_vertices))
            for i in range(len(ring)):
                _check_point(f"forecasts[{k}][{c}].vertex[{i}]", (float(ring[i, 0]), float(ring[i, 1])), geo)
    return params


def frames_init(scn: Scenario, spec: PlannerSpec) -> Frames:
    """AEQD at the leg's great-circle midpoint (geo frame) and the leg frame (WXA-REQ-008, -009)."""
    aeqd = Aeqd.at_midpoint(scn.source, scn.target, spec.earth_radius_m) if scn.frame == "geo" else None

    def local(p: tuple[float, float]) -> tuple[float, float]:
        return aeqd.forward(p[0], p[1]) if aeqd is not None else p

    return Frames(aeqd, LegFrame.between(local(scn.source), local(scn.target)))


def match_active(scn: Scenario, fr: Frames, n: int, d: float, spec: PlannerSpec) -> tuple[int, int]:
    """(col, row) of the grid node the active point lies on, within active_tol_m (WXA-REQ-011)."""
    mid = (n - 1) // 2
    if scn.active is None:
        return 0, mid
    ax, ay = fr.to_leg(scn.active)
    fc = ay / d
    fr_ = ax / d + float(mid)
    hi = float(n) - 0.5
    if not (-0.5 <= fc < hi and -0.5 <= fr_ < hi):
        raise WxaError("active_off_grid", "active", "lies outside the leg's grid")
    col0 = int(math.floor(fc + 0.5))      # <= n - 1: fc + 0.5 < n cannot round up to n
    row0 = int(math.floor(fr_ + 0.5))
    nx, ny = float(row0 - mid) * d, float(col0) * d
    ex, ey = ax - nx, ay - ny
    if ex * ex + ey * ey > spec.active_tol_m * spec.active_tol_m:
        raise WxaError("active_off_grid", "active", f"no grid node within {spec.active_tol_m} m")
    if not in_target_cone(n, float(row0 - mid), float(col0)):
        raise WxaError("active_unreachable", "active", "the target cannot be reached by forward moves from this node")
    return col0, row0


def in_target_cone(n: int, x: float, y: float, tol: float = 0.0) -> bool:
    """On the leg's square and in the target cone, from which forward moves still reach the
    target (WXA-REQ-012); x = lateral offset, y = column, both in node spacings; `tol`
    for the off-grid planners' real-valued nodes (0 on the grid: exact for integers)."""
    last = float(n - 1)
    return y <= last + tol and abs(x) <= float((n - 1) // 2) + tol and abs(x) <= last - y + tol


def prepare_previous(scn: Scenario, fr: Frames, params: Params, node: tuple[float, float],
                     spec: PlannerSpec) -> tuple[bool, tuple[float, float] | None, tuple[float, float] | None]:
    """(radar rule on, v_h = active - previous, q = previous + (1+ε) v_h), leg frame (WXA-REQ-013, -017, -024)."""
    radar = params.radar_rule if params.radar_rule is not None else scn.previous is not None
    if radar and scn.previous is None:
        raise WxaError("previous_invalid", "params.radar_rule", "needs a previous waypoint")
    if scn.previous is None:
        return radar, None, None
    px, py = fr.to_leg(scn.previous)
    vh = (node[0] - px, node[1] - py)
    if vh[0] * vh[0] + vh[1] * vh[1] <= spec.active_tol_m * spec.active_tol_m:
        raise WxaError("previous_invalid", "previous", f"within {spec.active_tol_m} m of active: no incoming heading")
    s = 1.0 + params.epsilon
    return radar, vh, (px + s * vh[0], py + s * vh[1])


def prepare_cells(scn: Scenario, fr: Frames) -> tuple[tuple[Cell, ...], ...]:
    """Every cell's shape checked in the frame it was given in, then the convex hull of its
    vertices projected to the leg frame (WXA-REQ-005, -006)."""
    sets = []
    for k, ws in enumerate(scn.forecasts):
        cells = []
        for c, ring in enumerate(ws):
            pts = drop_closing_vertex([(float(x), float(y)) for x, y in ring])
            cell = make_cell([x for x, _ in pts], [y for _, y in pts], lambda x, y: fr.to_leg((x, y)))
            if isinstance(cell, str):
                raise WxaError(cell, f"forecasts[{k}][{c}]", "is degenerate" if cell == "cell_degenerate" else "is not convex")
            cells.append(cell)
        sets.append(tuple(cells))
    return tuple(sets)


def prepare(scn: Scenario, spec: PlannerSpec) -> Problem:
    """Validate a scenario (first error wins, WXA-REQ-026) and build the Problem; the steps,
    their names and their order are those of the C's wxa_plan."""
    params = validate_inputs(scn, spec)
    fr = frames_init(scn, spec)
    if fr.leg.length == 0.0:
        raise WxaError("degenerate_leg", "target", "coincides with source")
    grid = leg_grid(fr.leg.length, params.d_corr_m, spec)
    if grid is None:
        raise WxaError("leg_too_long", "target", f"leg of {fr.leg.length:.1f} m needs more than {spec.max_grid_side} "
                       f"nodes per side at d_corr = {params.d_corr_m} m")
    n, d = grid
    col0, row0 = match_active(scn, fr, n, d, spec)
    node = (float(row0 - (n - 1) // 2) * d, float(col0) * d)
    radar, vh, q = prepare_previous(scn, fr, params, node, spec)
    sets = prepare_cells(scn, fr)
    return Problem(n, d, col0, row0, sets, params, radar, vh, q, fr.leg, fr.aeqd)


def problem_of(doc: object, spec: PlannerSpec) -> Problem:
    """Scenario dict -> Problem (parse, then prepare); bad input raises WxaError."""
    return prepare(parse_scenario(doc, spec), spec)
