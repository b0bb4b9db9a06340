"""The exact orientation predicate (WXA-REQ-037, wxavoid.spec.core.orient) and what rests on it: its sign
is the exact sign (fractions.Fraction) on near-collinear, huge, tiny and subnormal inputs; the generated
C's static orient, orient_exact, convex_hull, point_in_cell and segment_touches_cell (through a cffi
probe compiled from the generated default core with the core's flags) give the same answers as the
Python; the hull holds every input point exactly (the conservative-cell promise, issue 24); the node
and segment tests agree with an exact evaluation written independently here."""

from __future__ import annotations

import math
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import event, given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core import orient as orient_mod
from wxavoid.spec.core.cells import Cell, convex_hull, hull_cell, point_in_cell, segment_touches_cell
from wxavoid.spec.core.orient import LIFT_BELOW, MAX, orient, orient_exact
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.problem import problem_of
from tests.support.probe import compile_probe

ROOT = Path(__file__).resolve().parents[2]
NV = SPECS["default"].max_vertices


def exact_sign(ax, ay, bx, by, cx, cy) -> int:
    d = (F(bx) - F(ax)) * (F(cy) - F(ay)) - (F(by) - F(ay)) * (F(cx) - F(ax))
    return (d > 0) - (d < 0)


# ---- strategies -------------------------------------------------------------------------------

TINY = 2.0 ** -1074
SPECIAL = [0.0, -0.0, TINY, -TINY, 3 * TINY, 2.0 ** -1022, -(2.0 ** -1022), 2.0 ** -1022 - TINY, LIFT_BELOW,
           -LIFT_BELOW, math.nextafter(LIFT_BELOW, 0.0), 2.0 ** -537, 2.0 ** -449, 1.0, -1.0, 4.38e-17, 1.56e-291,
           1.0e8, -1.0e8, MAX, -MAX, 18520.0, 0.5, 1.0 - 2.0 ** -53]


@st.composite
def magnitude_coord(draw) -> float:
    """A coordinate of any binary magnitude from the least subnormal to 2^32, or a special value."""
    if draw(st.integers(0, 4)) == 0:
        return draw(st.sampled_from(SPECIAL))
    e = draw(st.integers(-1074, 31))
    m = draw(st.floats(1.0, 2.0, exclude_max=True))
    v = math.ldexp(m, e)                              # rounds to the subnormal grid below 2^-1022
    return -v if draw(st.booleans()) else v


plain = st.floats(-MAX, MAX)


def _nudge(draw, v: float) -> float:
    for _ in range(draw(st.integers(0, 3))):
        v = math.nextafter(v, draw(st.sampled_from([-math.inf, math.inf])))
    return max(-MAX, min(MAX, v))


@st.composite
def near_collinear(draw) -> tuple[float, ...]:
    """c on the line a-b (rounded), then a few ulps off; a and b of any magnitude, the three in any order."""
    coord = draw(st.sampled_from([plain, magnitude_coord(), st.floats(-1.0, 1.0), st.floats(-1e-300, 1e-300)]))
    ax, ay, bx, by = (draw(coord) for _ in range(4))
    t = draw(st.sampled_from([0.5, 2.0, -1.0, 3.0]) | st.floats(-4.0, 4.0))
    cx = _nudge(draw, max(-MAX, min(MAX, ax + t * (bx - ax))))
    cy = _nudge(draw, max(-MAX, min(MAX, ay + t * (by - ay))))
    pts = [(ax, ay), (bx, by), (cx, cy)]
    perm = draw(st.permutations(range(3)))
    return tuple(v for i in perm for v in pts[i])


@st.composite
def mixed_cancellation(draw) -> tuple[float, ...]:
    """Tiny and big coordinates whose big products cancel: the sign is set by products of tiny ones."""
    s1, s2 = (draw(st.integers(1, 2 ** 40)) * TINY for _ in range(2))
    big = draw(plain | st.sampled_from([1.0e8, 1.0, 2.0 ** -400]))
    pts = [(s1, 0.0), (0.0, s2), (big, -big)]
    if draw(st.booleans()):
        pts = [(x, y + draw(st.sampled_from([0.0, TINY, -TINY]))) for x, y in pts]
    perm = draw(st.permutations(range(3)))
    return tuple(v for i in perm for v in pts[i])


triples = st.one_of(st.tuples(*[plain] * 6), st.tuples(*[magnitude_coord()] * 6), near_collinear(), mixed_cancellation())


# ---- the sign is exact --------------------------------------------------------------------------

KNOWN = [
    ((-1.0, 1.0), (0.0, 0.0), (0.0, 4.38e-17)),         # issue 24: rounded to 0, the hull lost (0, 4.38e-17)
    ((-1.0, 0.0), (-1.0, 1.56e-291), (0.0, -1.0)),
    ((0.0, -2.0), (0.0, -1.0), (-1.0, 1.56e-291)),
    ((TINY, 0.0), (0.0, TINY), (1.0e8, -1.0e8)),       # D = 2^-2148: the products of two subnormals decide
    ((TINY, 0.0), (0.0, TINY), (0.0, 0.0)),
    ((0.0, 0.0), (1.0, 1.0), (2.0, 2.0)),
    ((0.1, 0.1), (0.2, 0.2), (0.30000000000000004, 0.30000000000000004)),
]


@pytest.mark.req("WXA-REQ-037")
@pytest.mark.parametrize("a, b, c", KNOWN)
def test_known_cases_have_the_exact_sign(a, b, c):
    args = (*a, *b, *c)
    assert orient(*args) == orient_exact(*args) == exact_sign(*args)


def test_the_known_cases_include_ones_the_rounded_determinant_gets_wrong():
    wrong = [a for a in KNOWN if exact_sign(*a[0], *a[1], *a[2]) != _rounded_sign(*a[0], *a[1], *a[2])]
    assert len(wrong) >= 3


def _rounded_sign(ax, ay, bx, by, cx, cy) -> int:
    d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    return (d > 0.0) - (d < 0.0)


@pytest.mark.req("WXA-REQ-037")
@given(args=triples)
def test_the_sign_is_exact(args):
    want = exact_sign(*args)
    event(f"sign {want}, rounded {'agrees' if _rounded_sign(*args) == want else 'wrong'}")
    assert orient(*args) == want
    assert orient_exact(*args) == want                  # the exact stage alone, also where the filter decides


@pytest.mark.req("WXA-REQ-037")
@given(args=triples)
def test_the_sign_is_antisymmetric_and_invariant_under_rotation_of_the_points(args):
    ax, ay, bx, by, cx, cy = args
    s = orient(*args)
    assert orient(bx, by, cx, cy, ax, ay) == s == orient(cx, cy, ax, ay, bx, by)
    assert orient(bx, by, ax, ay, cx, cy) == -s


@pytest.mark.req("WXA-REQ-037")
def test_the_filter_bound_as_stated():
    """The constants are what the docstring derives (5 eps, 4 least subnormals, the lift's thresholds)."""
    eps = 2.0 ** -53
    assert orient_mod.FILTER_REL == 5 * eps and orient_mod.FILTER_ABS == 4 * TINY
    assert orient_mod.LIFT_BELOW * 2.0 ** -52 == 2.0 ** -537 and orient_mod.LIFT == 2.0 ** 537
    assert 6 * orient_mod.MAX * orient_mod.LIFT_BELOW < orient_mod.SPLIT / 2      # |VH| < 2^-450
    assert orient_mod.MAX * orient_mod.MAX < 2.0 ** 996                          # Dekker's split: no overflow
    # the bound's least value at T = (4 eps + 7 eps^2) T + 2.01 * 2^-1075 is met for T = 1 and T tiny
    for t1, t2 in ((1.0, 0.0), (TINY, TINY), (2.0 ** -1000, -(2.0 ** -1001))):
        bound = (orient_mod.FILTER_REL * (abs(t1) + abs(t2))) + orient_mod.FILTER_ABS
        assert F(bound) >= (4 * F(eps) + 7 * F(eps) ** 2) * (F(abs(t1)) + F(abs(t2))) + F(201, 100) * F(TINY) / 2


# ---- C == Python (cffi probe of the static functions) -------------------------------------------

PROBE_CDEF = """
int32_t probe_orient(double ax, double ay, double bx, double by, double cx, double cy);
int32_t probe_orient_exact(double ax, double ay, double bx, double by, double cx, double cy);
uint32_t probe_hull(double *xs, double *ys, uint32_t n, double *hx, double *hy);
uint32_t probe_point_in_cell(const double *x, const double *y, uint32_t n, double px, double py);
uint32_t probe_segment_touches_cell(const double *x, const double *y, uint32_t n, double ax, double ay, double bx, double by);
"""
PROBE_SRC = """
#include "wxa_planner.c"
int32_t probe_orient(double ax, double ay, double bx, double by, double cx, double cy) { return orient(ax, ay, bx, by, cx, cy); }
int32_t probe_orient_exact(double ax, double ay, double bx, double by, double cx, double cy) { return orient_exact(ax, ay, bx, by, cx, cy); }
uint32_t probe_hull(double *xs, double *ys, uint32_t n, double *hx, double *hy) { return convex_hull(xs, ys, n, hx, hy); }
static void probe_cell(const double *x, const double *y, uint32_t n, wxa_pcell_t *c)
{
    uint32_t i;
    c->n_vertices = n;
    c->xmin = x[0]; c->xmax = x[0]; c->ymin = y[0]; c->ymax = y[0]; c->area_m2 = 0.0;
    for (i = 0u; i < n; i++) {
        c->x[i] = x[i]; c->y[i] = y[i];
        if (x[i] < c->xmin) { c->xmin = x[i]; }
        if (x[i] > c->xmax) { c->xmax = x[i]; }
        if (y[i] < c->ymin) { c->ymin = y[i]; }
        if (y[i] > c->ymax) { c->ymax = y[i]; }
    }
}
uint32_t probe_point_in_cell(const double *x, const double *y, uint32_t n, double px, double py)
{
    wxa_pcell_t c;
    probe_cell(x, y, n, &c);
    return (py < c.ymin) ? 0u : point_in_cell(px, py, &c);     /* the C leaves the y test to index_cells */
}
uint32_t probe_segment_touches_cell(const double *x, const double *y, uint32_t n, double ax, double ay, double bx, double by)
{
    wxa_pcell_t c;
    probe_cell(x, y, n, &c);
    return (((ay > by) ? ay : by) < c.ymin || ((ay < by) ? ay : by) > c.ymax) ? 0u : segment_touches_cell(ax, ay, bx, by, &c);
}
"""


@pytest.fixture(scope="module")
def probe(tmp_path_factory: pytest.TempPathFactory):
    """The generated default core's static orientation and cell functions, compiled with CFLAGS_BASE."""
    return compile_probe("_wxa_orient_probe", PROBE_CDEF, PROBE_SRC, tmp_path_factory.mktemp("orient_probe"))


@pytest.mark.req("WXA-REQ-037")
@given(args=triples)
def test_c_orient_equals_python(probe, args):
    assert probe.lib.probe_orient(*args) == orient(*args)
    assert probe.lib.probe_orient_exact(*args) == orient_exact(*args)


@pytest.mark.req("WXA-REQ-037")
@pytest.mark.parametrize("a, b, c", KNOWN)
def test_c_orient_known_cases(probe, a, b, c):
    assert probe.lib.probe_orient(*a, *b, *c) == exact_sign(*a, *b, *c)


def _c_hull(probe, xs, ys):
    n = len(xs)
    cx, cy = probe.ffi.new("double[]", xs), probe.ffi.new("double[]", ys)
    hx, hy = probe.ffi.new("double[]", 2 * NV), probe.ffi.new("double[]", 2 * NV)
    m = probe.lib.probe_hull(cx, cy, n, hx, hy)
    return list(hx[0:m]), list(hy[0:m])


# ---- the hull holds every point, exactly ----------------------------------------------------------

@st.composite
def degenerate_clouds(draw) -> list[tuple[float, float]]:
    """3..NV points: some on a few lines (rounded, a few ulps off), some anywhere, at one scale or mixed."""
    coord = draw(st.sampled_from([plain, magnitude_coord(), st.floats(-1.0, 1.0), st.floats(-1e-140, 1e-140)]))
    n = draw(st.integers(3, NV))
    pts: list[tuple[float, float]] = []
    while len(pts) < n:
        if draw(st.booleans()):
            ax, ay, bx, by = (draw(coord) for _ in range(4))
            for _ in range(draw(st.integers(1, 4))):
                t = draw(st.floats(-2.0, 2.0))
                pts.append((_nudge(draw, max(-MAX, min(MAX, ax + t * (bx - ax)))),
                            _nudge(draw, max(-MAX, min(MAX, ay + t * (by - ay))))))
        else:
            pts.append((draw(coord), draw(coord)))
    return pts[:n]


KNOWN_CLOUDS = [    # issue 24's, with the hull's vertex count: (0, 4.38e-17) lies on the edge x = 0, exactly
    ([(0.0, 0.0), (0.0, 1.0), (0.0, 4.38e-17), (-1.0, 1.0)], 3),
    ([(0.0, -1.0), (0.0, -2.0), (-1.0, 0.0), (-1.0, 1.56e-291)], 4),
]


def _check_hull(pts, probe=None):
    xs, ys = [x for x, _ in pts], [y for _, y in pts]
    hx, hy = convex_hull(xs, ys)
    m = len(hx)
    assert set(zip(hx, hy)) <= set(pts)                  # hull vertices are input points
    assert (hx[0], hy[0]) == min(pts)
    if m >= 3:
        for i in range(m):                               # strictly convex, counter-clockwise
            assert exact_sign(hx[i], hy[i], hx[(i + 1) % m], hy[(i + 1) % m], hx[(i + 2) % m], hy[(i + 2) % m]) == 1
        for x, y in pts:                                 # every point inside or on the boundary, exactly
            assert all(exact_sign(hx[i], hy[i], hx[(i + 1) % m], hy[(i + 1) % m], x, y) >= 0 for i in range(m))
    else:                                                # fewer than 3: every point lies on one line
        a, b = (hx[0], hy[0]), (hx[-1], hy[-1])
        assert all(exact_sign(*a, *b, x, y) == 0 for x, y in pts)
    if probe is not None:
        assert _c_hull(probe, xs, ys) == (hx, hy)          # bit for bit
    return hx, hy


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-037")
@pytest.mark.parametrize("pts, m", KNOWN_CLOUDS)
def test_known_clouds_keep_every_vertex(probe, pts, m):
    hx, _ = _check_hull(pts, probe)
    assert len(hx) == m
    cell = hull_cell([x for x, _ in pts], [y for _, y in pts])
    assert isinstance(cell, Cell)
    assert (cell.xmin, cell.xmax, cell.ymin, cell.ymax) == (min(x for x, _ in pts), max(x for x, _ in pts),
                                                           min(y for _, y in pts), max(y for _, y in pts))


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-037")
@given(pts=degenerate_clouds())
def test_the_hull_holds_every_point_exactly_and_c_equals_python(probe, pts):
    hx, _ = _check_hull(pts, probe)
    event(f"hull of {min(len(hx), 3)}{'+' if len(hx) > 3 else ''} points")


# ---- node and segment tests against an exact evaluation -----------------------------------------

def _exact_inside(cell: Cell, px, py) -> bool:
    n = len(cell.xs)
    return all(exact_sign(cell.xs[i], cell.ys[i], cell.xs[(i + 1) % n], cell.ys[(i + 1) % n], px, py) >= 0 for i in range(n))


def _on_segment(a, b, p) -> bool:
    """p, collinear with a-b, lies within the closed segment (exact comparisons of doubles)."""
    return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def _segments_meet(p1, p2, q1, q2) -> bool:
    d1, d2 = exact_sign(*q1, *q2, *p1), exact_sign(*q1, *q2, *p2)
    d3, d4 = exact_sign(*p1, *p2, *q1), exact_sign(*p1, *p2, *q2)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True
    return ((d1 == 0 and _on_segment(q1, q2, p1)) or (d2 == 0 and _on_segment(q1, q2, p2))
            or (d3 == 0 and _on_segment(p1, p2, q1)) or (d4 == 0 and _on_segment(p1, p2, q2)))


def _exact_touches(cell: Cell, a, b) -> bool:
    """The closed segment meets the closed convex cell: an end inside, or it meets an edge (exact)."""
    if _exact_inside(cell, *a) or _exact_inside(cell, *b):
        return True
    n = len(cell.xs)
    return any(_segments_meet(a, b, (cell.xs[i], cell.ys[i]), (cell.xs[(i + 1) % n], cell.ys[(i + 1) % n]))
               for i in range(n))


@st.composite
def cell_and_queries(draw):
    """A hull cell of a random cloud and query points on, near (a few ulps) and off its edges and vertices."""
    pts = draw(degenerate_clouds())
    cell = hull_cell([x for x, _ in pts], [y for _, y in pts])
    if not isinstance(cell, Cell):
        return None, []
    n = len(cell.xs)
    queries = []
    for _ in range(draw(st.integers(1, 6))):
        i = draw(st.integers(0, n - 1))
        j = (i + 1) % n
        kind = draw(st.integers(0, 2))
        if kind == 0:                                    # on (rounded) or near an edge
            t = draw(st.floats(-0.5, 1.5))
            q = (cell.xs[i] + t * (cell.xs[j] - cell.xs[i]), cell.ys[i] + t * (cell.ys[j] - cell.ys[i]))
        elif kind == 1:                                  # a vertex
            q = (cell.xs[i], cell.ys[i])
        else:                                            # anywhere in the box, a bit beyond
            q = (draw(st.floats(cell.xmin, cell.xmax)), draw(st.floats(cell.ymin, cell.ymax)))
        queries.append((_nudge(draw, max(-MAX, min(MAX, q[0]))), _nudge(draw, max(-MAX, min(MAX, q[1])))))
    return cell, queries


@pytest.mark.req("WXA-REQ-015", "WXA-REQ-037")
@given(cq=cell_and_queries())
def test_point_and_segment_tests_are_exact_and_c_equals_python(probe, cq):
    cell, qs = cq
    if cell is None:
        event("no cell")
        return
    cx, cy = probe.ffi.new("double[]", cell.xs), probe.ffi.new("double[]", cell.ys)
    n = len(cell.xs)
    for q in qs:
        want = _exact_inside(cell, *q)
        event(f"point {'in' if want else 'out'}")
        assert point_in_cell(*q, cell) == want
        assert probe.lib.probe_point_in_cell(cx, cy, n, *q) == want
    for a, b in zip(qs, qs[1:] + qs[:1]):
        want = _exact_touches(cell, a, b)
        event(f"segment {'touches' if want else 'misses'}")
        assert segment_touches_cell(*a, *b, cell) == want
        assert probe.lib.probe_segment_touches_cell(cx, cy, n, *a, *b) == want


# ---- through the planner (both engines; these also reach the exact stage in the instrumented C) -------

def _both(doc, spec="default"):
    out = []
    for engine in ("c", "python"):
        try:
            out.append(wxavoid.pywrap.plan(doc, engine=engine, spec=spec))
        except WxaError as exc:
            out.append({"status": exc.code, "field": exc.field})
    assert out[0] == out[1]
    return out[1]


def _scaled_doc(scale: float, ring: list[tuple[float, float]], leg: float = 1.0e5) -> dict:
    """A leg along +y from the origin (the leg frame is the scenario frame, exactly) and one cell."""
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, leg],
            "forecasts": [[{"x": [scale * x for x, _ in ring], "y": [scale * y for _, y in ring]}]],
            "params": {"obstacle_test": "segment"}}


PLAN_CELLS = {
    # issue 24's cloud as a convex ring (collinear, same direction: accepted), the cell touching the source
    "issue 24": (1.0, [(0.0, 0.0), (0.0, 4.38e-17), (0.0, 1.0), (-1.0, 1.0)]),
    # every coordinate below 2^-485 (lifted), a vertex on an edge
    "tiny, collinear vertex": (1.0e-150, [(-1.0, 1.0), (0.0, 1.0), (1.0, 1.0), (1.0, 3.0), (-1.0, 3.0)]),
    # coordinates about 1e-100 (unlifted, products below the split), a vertex an ulp out of an edge
    "small, near-collinear vertex": (1.0e-100, [(-1.0, 1.0), (0.1, 1.0 - 2.0 ** -53), (1.0, 1.0), (1.0, 3.0), (-1.0, 3.0)]),
    # found by a seeded search: vertices rounded onto a slanted edge, whose exact stage needs more than one
    # component after compression (the exact determinant is no double)
    "slanted edge, rounded vertices": (1.0, [(-24075.643010759617, 20372.75108013887), (-8444.544598545564, 23131.08614416838),
                                             (28830.59796540968, 29708.828158159908), (37785.30336090685, 31289.016397596337),
                                             (38892.24155821924, 31484.351770891317), (38892.24155821924, 74080.0),
                                             (-24075.643010759617, 74080.0)]),
    # a big cell with a vertex an ulp off an edge and one on it, across the leg
    "big, near-collinear vertices": (18520.0, [(-1.0, 1.0), (1.0 / 3.0, 1.0 - 2.0 ** -53), (2.0, 1.0), (2.0, 2.0),
                                              (0.7, 2.0), (-1.0, 2.0)]),
}


@pytest.mark.req("WXA-REQ-006", "WXA-REQ-015", "WXA-REQ-037")
@pytest.mark.parametrize("case", sorted(PLAN_CELLS))
@pytest.mark.parametrize("test", ["segment", "node"])
@pytest.mark.parametrize("spec", ["default", "small", "small_sweep"])
def test_near_degenerate_cells_plan_alike_and_keep_every_vertex(case, test, spec):
    scale, ring = PLAN_CELLS[case]
    doc = _scaled_doc(scale, ring)
    doc["params"]["obstacle_test"] = test
    res = _both(doc, spec)
    assert res["status"] == "ok"
    cell = problem_of(doc, SPECS[spec]).forecasts[0][0]
    for x, y in zip(doc["forecasts"][0][0]["x"], doc["forecasts"][0][0]["y"]):
        assert _exact_inside(cell, x, y)
