"""Hypothesis strategies for planning scenarios (geo and local frames)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from hypothesis import strategies as st

from wxavoid.spec.core.params import PlannerSpec
from wxavoid.spec.core.problem import prepare
from wxavoid.spec.core.scenario import parse_scenario

KM = 1000.0


def convex_hull(pts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Andrew's monotone chain, collinear points dropped, counter-clockwise."""
    pts = sorted(set(pts))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[tuple[float, float]] = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def well_conditioned(hull: list[tuple[float, float]], r: float) -> list[tuple[float, float]]:
    """Drop vertices whose turn is nearly straight or whose edges are tiny, so the
    ring stays strictly convex after projection."""
    out = list(hull)
    changed = True
    while changed and len(out) > 3:
        changed = False
        for i in range(len(out)):
            a, b, c = out[i - 1], out[i], out[(i + 1) % len(out)]
            cr = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
            if abs(cr) < 1e-3 * r * r or math.dist(a, b) < 1e-3 * r:
                del out[i]
                changed = True
                break
    return out


@st.composite
def polygon_local(draw: Any, cx: float, cy: float, max_r: float, max_vertices: int) -> list[tuple[float, float]]:
    """A convex cell around (cx, cy): a hull of random points or a random-angle polygon."""
    r = draw(st.floats(0.05, 1.0)) * max_r
    if draw(st.booleans()):
        k = draw(st.integers(3, max(3, max_vertices - 1)))
        angles = sorted(draw(st.lists(st.floats(0.0, 2 * math.pi, exclude_max=True), min_size=k, max_size=k, unique=True)))
        radii = draw(st.lists(st.floats(0.7, 1.0), min_size=k, max_size=k))
        pts = [(cx + r * q * math.cos(a), cy + r * q * math.sin(a)) for a, q in zip(angles, radii)]
    else:
        k = draw(st.integers(3, 3 * max_vertices))
        pts = [(cx + r * draw(st.floats(-1, 1)), cy + r * draw(st.floats(-1, 1))) for _ in range(k)]
    hull = convex_hull(pts)
    if len(hull) < 3:                                        # a collapsed hull: use a triangle
        hull = [(cx + r * math.cos(a), cy + r * math.sin(a)) for a in (0.3, 2.4, 4.4)]
    if draw(st.integers(0, 4)) > 0:
        hull = well_conditioned(hull, r)                     # mostly: no near-collinear vertices
    if draw(st.booleans()):
        hull = hull[::-1]                                    # clockwise is accepted too
    if len(hull) >= 3 and len(hull) < max_vertices and draw(st.booleans()):
        hull = hull + [hull[0]]                              # GeoJSON-style closed ring
    return hull[: max_vertices]


@st.composite
def scenarios(draw: Any, spec: PlannerSpec, max_cells: int = 12, geo: bool | None = None,
              weather: bool = True, previous: bool | None = None, active: bool | None = None,
              max_length_m: float | None = None) -> dict[str, Any]:
    """A valid-looking scenario: random leg, 0..max_cells cells per set, 1..3 sets."""
    geo = draw(st.booleans()) if geo is None else geo
    d_corr = 18520.0
    max_len = (spec.max_grid_side - 2) * d_corr * 0.98
    length = draw(st.floats(5 * KM, min(max_len, 900 * KM, max_length_m or math.inf)))
    bearing = draw(st.floats(0.0, 2 * math.pi))
    if geo:
        lat0 = draw(st.floats(-65.0, 65.0))
        lon0 = draw(st.floats(-175.0, 175.0))
        kx = 111.32 * KM * math.cos(math.radians(lat0))
        ky = 110.57 * KM

        def to_frame(x: float, y: float) -> list[float]:
            return [lon0 + x / kx, lat0 + y / ky]
    else:
        ox, oy = draw(st.floats(-1e6, 1e6)), draw(st.floats(-1e6, 1e6))

        def to_frame(x: float, y: float) -> list[float]:
            return [ox + x, oy + y]
    ux, uy = math.sin(bearing), math.cos(bearing)
    src, dst = to_frame(0.0, 0.0), to_frame(length * ux, length * uy)
    nsets = draw(st.integers(1, spec.max_forecasts))
    ncells = draw(st.integers(0, min(max_cells, spec.max_cells))) if weather else 0
    centres = [(draw(st.floats(-0.3, 0.3)) * length, draw(st.floats(-0.1, 1.1)) * length) for _ in range(ncells)]
    drift = (draw(st.floats(-0.05, 0.05)) * length, draw(st.floats(-0.05, 0.05)) * length)
    sets = []
    for k in range(nsets):
        cells = []
        for (a, b) in centres:
            # lateral a, along b -> local
            cx = b * ux + a * uy + k * drift[0]
            cy = b * uy - a * ux + k * drift[1]
            ring = draw(polygon_local(cx, cy, 0.25 * length, spec.max_vertices))
            pts = [to_frame(x, y) for x, y in ring]
            keys = ("lon", "lat") if geo else ("x", "y")
            cells.append({keys[0]: [p[0] for p in pts], keys[1]: [p[1] for p in pts]})
        sets.append(cells)
    doc: dict[str, Any] = {"source": src, "target": dst, "forecasts": sets}
    if not geo:
        doc["frame"] = "local_m"
    params: dict[str, Any] = {
        "zeta_c": draw(st.floats(0.0, 2.0)),
        "zeta_t": draw(st.floats(0.0, 2.0)),
        "w_obstacle": draw(st.sampled_from([1.0e6, 1.0e3, 50.0, 1.0e9])),
        "n_intent": draw(st.integers(1, spec.max_intent)),
        "obstacle_test": draw(st.sampled_from(["segment", "node"])),
    }
    doc["params"] = params
    return _with_active_previous(draw, doc, spec, active, previous)


def _with_active_previous(draw: Any, doc: dict[str, Any], spec: PlannerSpec, active: bool | None,
                          previous: bool | None) -> dict[str, Any]:
    """Maybe an active grid node and a previous waypoint behind it (and an explicit radar rule)."""
    params = doc["params"]
    want_active = draw(st.booleans()) if active is None else active
    want_prev = draw(st.booleans()) if previous is None else previous
    if want_active or want_prev:
        base = parse_scenario({**doc, "forecasts": [[]]}, spec)
        try:
            p = prepare(base, spec)
        except ValueError:
            return doc                                       # e.g. leg too long: still a valid test input
        col, row = 0, p.mid
        if want_active:
            col = draw(st.integers(0, p.n - 1))
            span = p.n - 1 - col
            row = draw(st.integers(max(0, p.mid - span), min(p.n - 1, p.mid + span)))
            doc["active"] = list(p.to_scenario_frame(col, row))
        if want_prev:
            # a point behind the active node, as a previous grid waypoint or anywhere
            ang = draw(st.floats(-2.0, 2.0))
            dist = draw(st.floats(0.3, 1.5)) * p.d
            ax, ay = p.node_xy(col, row)
            bx, by = ax - dist * math.sin(ang), ay - dist * math.cos(ang)
            lx, ly = p.leg.from_leg(bx, by)
            doc["previous"] = list(p.aeqd.inverse(lx, ly)) if p.aeqd is not None else [lx, ly]
            if draw(st.booleans()):
                params["radar_rule"] = draw(st.booleans())
    return doc


# Planar convex cells (m), for the forecast tests.
plane_coord = st.floats(-5.0e5, 5.0e5, allow_nan=False)


@st.composite
def convex_cells(draw, max_r: float = 3.0e4) -> np.ndarray:
    """A random convex polygon: points on an ellipse at sorted random angles."""
    cx, cy = draw(plane_coord), draw(plane_coord)
    k = draw(st.integers(3, 12))
    a = draw(st.floats(2.0e3, max_r))
    b = draw(st.floats(2.0e3, max_r))
    rot = draw(st.floats(0.0, math.pi))
    angs = sorted(set(draw(st.lists(st.floats(0.0, 2.0 * math.pi, exclude_max=True), min_size=k, max_size=k))))
    if len(angs) < 3 or max(b2 - a2 for a2, b2 in zip(angs, angs[1:] + [angs[0] + 2 * math.pi])) > math.pi * 0.9:
        angs = [2.0 * math.pi * i / k for i in range(k)]
    pts = [(a * math.cos(t), b * math.sin(t)) for t in angs]
    c, s = math.cos(rot), math.sin(rot)
    ring = np.array([(cx + c * x - s * y, cy + s * x + c * y) for x, y in pts])
    if draw(st.booleans()):
        ring = ring[::-1].copy()          # clockwise is allowed too
    return ring


def problem_or_none(doc: dict[str, Any], spec: PlannerSpec) -> Any:
    """The prepared Problem of a drawn scenario, or None when it is (validly) rejected."""
    from wxavoid.spec.core.errors import WxaError
    from wxavoid.spec.core.problem import problem_of

    try:
        return problem_of(doc, spec)
    except WxaError:
        return None
