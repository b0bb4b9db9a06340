"""Cells are judged convex in the frame they were given in (lon/lat degrees or
local metres) and planned as the convex hull of their vertices projected to the
leg frame (WXA-REQ-006): lon/lat hulls as GIS tools compute them (shapely 2),
C ≡ Python bit for bit, both specs."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, event, given, strategies as st
from shapely.geometry import MultiPoint

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.cells import Cell, convex_hull, hull_cell, make_cell, point_in_cell, ring_shape
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.problem import frames_init, problem_of
from wxavoid.spec.core.scenario import parse_scenario

D_CORR = 18520.0


@pytest.fixture(params=sorted(SPECS))
def spec_name(request):
    return request.param


def _run(doc, engine, spec):
    try:
        return wxavoid.pywrap.plan(doc, engine=engine, spec=spec)
    except WxaError as exc:
        return {"status": exc.code, "field": exc.field}


def _both(doc, spec):
    a, b = _run(doc, "c", spec), _run(doc, "python", spec)
    assert a == b                             # bit for bit, or the same status and field
    return b


def _projected(doc, spec):
    """Every cell's vertices (closing vertex dropped) projected to the leg frame, per set."""
    scn = parse_scenario(doc, SPECS[spec])
    fr = frames_init(scn, SPECS[spec])
    out = []
    for ws in scn.forecasts:
        cells = []
        for ring in ws:
            pts = [(float(x), float(y)) for x, y in ring]
            if len(pts) >= 2 and pts[0] == pts[-1]:
                pts = pts[:-1]
            cells.append([fr.to_leg(p) for p in pts])
        out.append(cells)
    return out


def _assert_hull_holds_vertices(doc, spec):
    """Every projected vertex is in its cell's hull: by the planner's node test and exactly (Fraction)."""
    p = problem_of(doc, SPECS[spec])
    for cells, rings in zip(p.forecasts, _projected(doc, spec)):
        for cell, ring in zip(cells, rings):
            assert len(cell.xs) <= len(ring)
            for x, y in ring:
                assert point_in_cell(x, y, cell)
                assert _outside_m(cell, x, y) == 0.0


# ---- the hull rule itself -------------------------------------------------------------------

@pytest.mark.req("WXA-REQ-006")
def test_hull_rule_sorted_start_ccw_collinear_and_repeats_dropped():
    xs = [2.0, 0.0, 1.0, 2.0, 0.0, 1.0, 2.0, 0.0, 0.0]
    ys = [0.0, 0.0, 0.0, 2.0, 2.0, 2.0, 1.0, 1.0, 0.0]
    hx, hy = convex_hull(xs, ys)
    assert (hx, hy) == ([0.0, 2.0, 2.0, 0.0], [0.0, 0.0, 2.0, 2.0])      # from min (x, y), CCW, corners only
    assert convex_hull([0.0, 1.0, 2.0], [0.0, 1.0, 2.0])[0] == [0.0, 2.0]  # collinear: 2 points
    assert hull_cell([0.0, 1.0, 2.0], [0.0, 1.0, 2.0]) == "cell_degenerate"
    cell = make_cell([0.0, 0.0, 2.0, 2.0], [0.0, 2.0, 2.0, 0.0])            # clockwise in, CCW out
    assert isinstance(cell, Cell) and cell.xs == (0.0, 2.0, 2.0, 0.0) and cell.area == 4.0


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-037")
@given(pts=st.lists(st.tuples(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6)), min_size=3, max_size=40))
def test_hull_starts_at_the_least_point_so_its_first_x_is_the_bounding_box_xmin(pts):
    """The hull starts at the least point in (x, y) order, which is why hull_cell (C and Python) takes
    xmin from its first vertex with no update in the loop: xmin is min(x) of the points, the box holds the hull."""
    xs, ys = [x for x, _ in pts], [y for _, y in pts]
    hx, hy = convex_hull(xs, ys)
    assert (hx[0], hy[0]) == min(pts)
    assert hx[0] == min(xs) == min(hx)
    cell = hull_cell(xs, ys)
    if isinstance(cell, Cell):
        # issue 24: an orientation rounded to 0 popped a strictly convex point; the exact sign
        # (WXA-REQ-037) keeps every extreme point, so the box is the points' box, and no point is outside
        assert (cell.xmin, cell.xmax, cell.ymin, cell.ymax) == (min(xs), max(xs), min(ys), max(ys))
        assert max(_outside_m(cell, x, y) for x, y in pts) == 0.0


def _outside_m(cell: Cell, px: float, py: float) -> float:
    """How far (exactly, then rounded) the point lies outside the CCW ring of the cell: 0 inside."""
    from fractions import Fraction as F

    worst = 0.0
    n = len(cell.xs)
    for i in range(n):
        ax, ay, bx, by = (F(v) for v in (cell.xs[i], cell.ys[i], cell.xs[(i + 1) % n], cell.ys[(i + 1) % n]))
        det = (bx - ax) * (F(py) - ay) - (by - ay) * (F(px) - ax)
        if det < 0:
            worst = max(worst, float(-det) / math.hypot(float(bx - ax), float(by - ay)), math.ulp(0.0))   # > 0 however small
    return worst


# ---- lon/lat hulls of random point clouds ---------------------------------------------------

def _leg_length_m(src, dst, spec) -> float:
    """The leg's length L as the planner measures it (great circle on the spec's sphere, m)."""
    s = SPECS[spec]
    return frames_init(parse_scenario({"source": src, "target": dst, "forecasts": [[]]}, s), s).leg.length


@st.composite
def geo_hull_scenario(draw, spec: str):
    """A leg at |lat| <= 70 and 1..3 cells, each the shapely convex hull (lon/lat) of a random point
    cloud: a blob anywhere near the leg, or a long thin cloud along the leg's lon/lat line."""
    s = SPECS[spec]
    lat0 = draw(st.floats(-69.0, 69.0))
    lon0 = draw(st.floats(-170.0, 170.0))
    length = draw(st.floats(20.0e3, (s.max_grid_side - 2) * D_CORR * 0.95))
    brg = draw(st.floats(0.0, 2.0 * math.pi))
    dlat = length * math.cos(brg) / 111.0e3
    dlon = length * math.sin(brg) / (111.0e3 * math.cos(math.radians(lat0)))
    src = [lon0, lat0]
    dst = [lon0 + dlon, max(-70.0, min(70.0, lat0 + dlat))]
    assume(abs(dst[0]) <= 180.0)                              # a leg that crosses the antimeridian is out of range
    # the degrees above are a flat-earth estimate: at high latitude the great circle can be longer than the
    # grid allows (leg_too_long, seen in the deep profile); measured as the planner does, shortened to fit
    limit = (s.max_grid_side - 2) * D_CORR * 0.95
    real = _leg_length_m(src, dst, spec)
    if real > limit:
        f = 0.99 * limit / real
        dst = [lon0 + f * dlon, max(-70.0, min(70.0, lat0 + f * dlat))]
        assume(_leg_length_m(src, dst, spec) <= limit)
    ux, uy = dst[0] - src[0], dst[1] - src[1]
    nrm = math.hypot(ux, uy)
    nx, ny = -uy / nrm, ux / nrm
    cells = []
    for _ in range(draw(st.integers(1, 3))):
        k = draw(st.integers(3, 3 * s.max_vertices))
        if draw(st.booleans()):                               # long and thin, along the leg
            s0 = draw(st.floats(-0.1, 0.6))
            s1 = draw(st.floats(s0 + 0.2, 1.1))
            w = 10.0 ** draw(st.floats(-4.0, -1.3))          # half-width, degrees
            pts = [(src[0] + f * ux + o * w * nx, src[1] + f * uy + o * w * ny)
                   for f, o in draw(st.lists(st.tuples(st.floats(s0, s1), st.floats(-1.0, 1.0)), min_size=k, max_size=k))]
        else:                                                 # a blob
            f = draw(st.floats(-0.1, 1.1))
            r = 10.0 ** draw(st.floats(-2.0, 0.5))
            cx, cy = src[0] + f * ux, src[1] + f * uy
            pts = [(cx + a * r, cy + b * r)
                   for a, b in draw(st.lists(st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0)), min_size=k, max_size=k))]
        pts = [(x, max(-70.0, min(70.0, y))) for x, y in pts]
        assume(all(abs(x) <= 180.0 for x, _ in pts))          # as for the leg: lon/lat cells do not wrap
        hull = MultiPoint(pts).convex_hull
        if hull.geom_type != "Polygon":
            continue
        ring = [(float(x), float(y)) for x, y in hull.exterior.coords]    # closed, as shapely gives it
        while len(ring) > s.max_vertices:
            ring = ring[:-1][::2] + [ring[0]]                 # every other vertex: still convex
        if draw(st.booleans()):
            ring = ring[::-1]
        if draw(st.booleans()):
            ring = ring[:-1]
        cells.append({"lon": [x for x, _ in ring], "lat": [y for _, y in ring]})
    return {"source": src, "target": dst, "forecasts": [cells],
            "params": {"obstacle_test": draw(st.sampled_from(["segment", "node"]))}}


def _lonlat_flaw(doc):
    for cell in doc["forecasts"][0]:
        xs, ys = list(cell["lon"]), list(cell["lat"])
        if xs[0] == xs[-1] and ys[0] == ys[-1]:
            xs, ys = xs[:-1], ys[:-1]
        flaw = ring_shape(xs, ys)
        if flaw is not None:
            return flaw
    return None


def _check_geo_hulls(doc, spec):
    res = _both(doc, spec)
    event(f"status {res['status']}")
    flaw = _lonlat_flaw(doc)
    assert res["status"] == ("ok" if flaw is None else flaw)  # judged in lon/lat only
    if res["status"] == "ok":
        legs = [ring_shape([x for x, _ in r], [y for _, y in r]) for r in _projected(doc, spec)[0]]
        event("some cell not convex in the leg frame (rejected before)" if any(legs) else "all convex in the leg frame")
        _assert_hull_holds_vertices(doc, spec)                 # exactly, dropped collinear vertices included


@pytest.mark.req("WXA-REQ-005", "WXA-REQ-006", "WXA-REQ-008")
@given(st.data())
def test_lonlat_hulls_plan_and_c_equals_python_default(data):
    _check_geo_hulls(data.draw(geo_hull_scenario("default")), "default")


@pytest.mark.req("WXA-REQ-005", "WXA-REQ-006", "WXA-REQ-008")
@given(st.data())
def test_lonlat_hulls_plan_and_c_equals_python_small(data):
    _check_geo_hulls(data.draw(geo_hull_scenario("small")), "small")


# ---- pinned: convex in lon/lat, not in the leg frame, and the reverse ------------------------

def _thin_cell_doc(spec, dent_deg):
    """A leg along the 60th parallel and a thin cell north of it spanning 80 % of the leg. Its
    northern edge is the parallel 60.1 with a middle vertex raised by dent_deg (convex in lon/lat
    for dent_deg > 0); projected, a parallel sags towards the equator by kilometres here, so the
    middle vertex is a reflex vertex in the leg frame."""
    lon1 = 8.0 if spec == "default" else 3.5
    lons = [0.1 * lon1, 0.9 * lon1, 0.9 * lon1, 0.5 * lon1, 0.1 * lon1]
    lats = [60.05, 60.05, 60.1, 60.1 + dent_deg, 60.1]
    return {"source": [0.0, 60.0], "target": [lon1, 60.0], "forecasts": [[{"lon": lons, "lat": lats}]]}


@pytest.mark.req("WXA-REQ-006")
def test_a_lonlat_convex_cell_not_convex_in_the_leg_frame_now_plans(spec_name):
    doc = _thin_cell_doc(spec_name, 0.001)
    (ring,), = _projected(doc, spec_name)
    assert ring_shape([x for x, _ in ring], [y for _, y in ring]) == "cell_nonconvex"   # the old rule's verdict
    res = _both(doc, spec_name)
    assert res["status"] == "ok" and not res["through_weather"]
    _assert_hull_holds_vertices(doc, spec_name)
    cell = problem_of(doc, SPECS[spec_name]).forecasts[0][0]
    assert len(cell.xs) == 4                                  # the reflex vertex is inside the hull


@pytest.mark.req("WXA-REQ-006")
def test_a_cell_not_convex_in_lonlat_is_rejected_even_if_convex_in_the_leg_frame(spec_name):
    doc = _thin_cell_doc(spec_name, 0.0)
    lon1 = doc["target"][0]
    doc["forecasts"][0][0] = {"lon": [0.1 * lon1, 0.5 * lon1, 0.9 * lon1, 0.9 * lon1, 0.1 * lon1],
                              "lat": [60.05, 60.05 + 0.001, 60.05, 60.1, 60.1]}   # southern edge dented inwards
    (ring,), = _projected(doc, spec_name)
    assert ring_shape([x for x, _ in ring], [y for _, y in ring]) is None      # the old rule accepted it
    assert _both(doc, spec_name) == {"status": "cell_nonconvex", "field": "forecasts[0][0]"}


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-026")
def test_nonconvex_in_its_own_frame_is_still_rejected(spec_name):
    """A chevron in lon/lat and in local metres, second cell of the second set: same status and field."""
    ok = {"lon": [9.0, 9.5, 9.5, 9.0], "lat": [48.0, 48.0, 48.5, 48.5]}
    chevron = {"lon": [10.0, 10.4, 10.8, 10.8, 10.0], "lat": [48.0, 48.3, 48.0, 48.6, 48.6]}
    geo = {"source": [9.2, 47.5], "target": [11.0, 49.0], "forecasts": [[ok], [ok, chevron]]}
    assert _both(geo, spec_name) == {"status": "cell_nonconvex", "field": "forecasts[1][1]"}
    d = D_CORR
    sq = {"x": [-d, d, d, -d], "y": [3 * d, 3 * d, 5 * d, 5 * d]}
    chev = {"x": [-d, 0.0, d, d, -d], "y": [3 * d, 4 * d, 3 * d, 5 * d, 5 * d]}
    local = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 10 * d], "forecasts": [[sq], [sq, chev]]}
    assert _both(local, spec_name) == {"status": "cell_nonconvex", "field": "forecasts[1][1]"}


@pytest.mark.req("WXA-REQ-006")
def test_collinear_vertices_are_dropped_and_plan_like_the_plain_polygon(spec_name):
    d = D_CORR
    sq = {"x": [-d, d, d, -d], "y": [3 * d, 3 * d, 5 * d, 5 * d]}
    sq8 = {"x": [d, d, d, 0.0, -d, -d, -d, 0.0], "y": [3 * d, 4 * d, 5 * d, 5 * d, 5 * d, 4 * d, 3 * d, 3 * d]}
    base = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 10 * d]}
    a = _both({**base, "forecasts": [[sq]]}, spec_name)
    b = _both({**base, "forecasts": [[sq8]]}, spec_name)
    assert a["status"] == "ok" and a == b
    cell = problem_of({**base, "forecasts": [[sq8]]}, SPECS[spec_name]).forecasts[0][0]
    assert (cell.xs, cell.ys) == ((-d, d, d, -d), (3 * d, 3 * d, 5 * d, 5 * d))


# Found by search (seeded): triangles with one coordinate one ulp off a line, positive area in their own
# frame, whose projection to a diagonal leg brings them within rounding of a line. The first stays a
# (very thin) triangle in the leg frame: the exact orientation (WXA-REQ-037) keeps its three vertices,
# where the rounded one saw a hull of 2 points, and the cell plans. The second is a triangle too, but its
# rounded area is not positive: cell_degenerate, decided after the projection. In the third, two vertices
# one ulp apart are rounded onto one point: a hull of 2 points, cell_degenerate.
_COLLAPSING = {
    "two vertices rounded onto one": ([67662.76889134946, 61939.666023774276],
                                      [-46062.628070012484, -46062.62807001248, 4535.370686061258],
                                      [13396.267846560775, 13396.267846560775, 67524.74920321722]),
    "thin triangle": ([31416.816438270223, 58980.63027663567],
                         [25144.06082161081, -16455.761659007774, -58055.58413962636],
                         [-86894.2281520374, -42569.90182649951, 1754.4244990383595]),
    "hull without area": ([87218.29878524687, 97386.77222900842],
                          [-92971.10154686976, -74594.23461740738, -56217.36768794498],
                          [60590.73313132764, 77846.9608418225, 95103.18855231734]),
}


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-037")
@pytest.mark.parametrize("case", sorted(_COLLAPSING))
def test_a_ring_near_a_line_in_the_leg_frame_keeps_its_vertices(spec_name, case):
    from fractions import Fraction as F

    target, xs, ys = _COLLAPSING[case]
    assert ring_shape(xs, ys) is None
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": target, "forecasts": [[{"x": xs, "y": ys}]]}
    (ring,), = _projected(doc, spec_name)
    if case == "two vertices rounded onto one":
        assert ring[0] == ring[1] and len(convex_hull([x for x, _ in ring], [y for _, y in ring])[0]) == 2
        assert _both(doc, spec_name) == {"status": "cell_degenerate", "field": "forecasts[0][0]"}
        return
    (ax, ay), (bx, by), (cx, cy) = ((F(x), F(y)) for x, y in ring)
    assert (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) != 0          # not on a line, exactly
    hx, _ = convex_hull([x for x, _ in ring], [y for _, y in ring])
    assert len(hx) == 3
    if case == "thin triangle":
        assert _both(doc, spec_name)["status"] == "ok"
        _assert_hull_holds_vertices(doc, spec_name)
    else:
        assert _both(doc, spec_name) == {"status": "cell_degenerate", "field": "forecasts[0][0]"}
