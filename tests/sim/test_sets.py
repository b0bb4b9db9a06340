"""The one set-making rule (wxavoid.spec.sim.sets): grown cells hold their margin, the strip test that picks
the pieces is exact, and the closed loop and `plan --scans` use it alike."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon

from wxavoid.spec.core.frame import LegFrame
from wxavoid.spec.core.timing import Margin
from wxavoid.spec.sim.sets import Columns, Source, _meeting, _Positions, strip, swept, weather_sets
from wxavoid.spec.geometry import MIN_EDGE_M, circle_ring

coord = st.floats(-50_000.0, 50_000.0, allow_nan=False)
radius = st.floats(200.0, 20_000.0, allow_nan=False)
metres = st.floats(0.0, 10_000.0, allow_nan=False)


def _still(*_args, **kw):
    """A forecaster for cells that do not move (its output is the latest scan, n times)."""
    latest, n = _args[1], kw.get("n", 3)
    return [[np.array(r) for r in latest] for _ in range(n)]


@settings(max_examples=200, deadline=None)
@given(coord, coord, radius, coord, coord, metres, metres)
def test_a_swept_cell_holds_both_positions_buffered_by_their_margins(x, y, r, dx, dy, m0, m1):
    """The swept ring contains each end position grown by its margin (a true buffer: the octagon is
    circumscribed, never inscribed), up to convex_clean's merging of vertices within MIN_EDGE_M."""
    r0 = circle_ring(x, y, r, 12)
    r1 = r0 + np.array([dx, dy])
    ring = swept(r0, r1, m0, m1)
    assert ring is not None
    held = Polygon(ring).buffer(MIN_EDGE_M + 1e-9 * (abs(x) + abs(y) + abs(dx) + abs(dy) + r + m0 + m1))
    assert held.contains(Polygon(r0).buffer(m0, quad_segs=16))
    assert held.contains(Polygon(r1).buffer(m1, quad_segs=16))


@settings(max_examples=300, deadline=None)
@given(st.floats(0.0, 2.0 * math.pi), coord, coord, radius, st.floats(-60_000.0, 60_000.0), metres, metres)
def test_the_strip_test_equals_the_polygon_intersection(heading, x, y, r, y0, m0, m1):
    """_meeting (y-ranges in the leg frame) says a swept cell meets a strip exactly when the swept
    ring intersects the strip polygon (away from touching, where rounding decides)."""
    frame = LegFrame.between((0.0, 0.0), (100_000.0 * math.cos(heading), 100_000.0 * math.sin(heading)))
    y1 = y0 + 5_000.0
    ring = circle_ring(x, y, r, 10)
    src = Source((), (ring,), 900.0, 0.0)
    cols = Columns(frame, 0, 21, 5_000.0, 92.6, 0.0)
    pos = _Positions(_still, src, frame)
    margin = Margin(m0, m1 / 1000.0)
    got = bool(_meeting(cols, pos, 0.0, 1000.0, margin, y0, y1)[0])
    hull = Polygon(swept(ring, ring, margin.at(0.0), margin.at(1000.0)))
    band = Polygon(strip(frame, y0, y1))
    assume(abs(hull.distance(band)) > 1.0 or hull.intersection(band).area > 1.0)
    assert got == hull.intersects(band)


def test_each_column_gets_only_its_strip_and_the_last_set_fits_the_cell_limit():
    """Static cells along the leg: set k < F holds the parts in column k's strip; the last set's
    groups widen until its pieces fit max_cells; every ring lies in the strips of its set."""
    frame = LegFrame.between((0.0, 0.0), (0.0, 100_000.0))
    cells = tuple(circle_ring(0.0, y, 3_000.0, 8) for y in np.arange(5_000.0, 100_000.0, 10_000.0))
    cols = Columns(frame, 2, 21, 5_000.0, 92.6, 0.0)
    src = [Source((), cells, 900.0, 0.0)]
    narrow = weather_sets(cols, src, 3, _still, Margin(0.0, 0.0), max_cells=100)[2]
    assert len(narrow) == 16                     # 8 cells of 6 km in 5 km strips: two pieces each
    sets = weather_sets(cols, src, 3, _still, Margin(0.0, 0.0), max_cells=8)
    assert len(sets) == 3 and len(sets[2]) == 8  # groups of two columns: one piece each
    for k in (1, 2):
        lo, hi = (cols.c0 + k - 1) * 5_000.0, (cols.c0 + k) * 5_000.0
        for _, _, ring in sets[k - 1]:
            assert ring[:, 1].min() >= lo - 1e-6 and ring[:, 1].max() <= hi + 1e-6
    assert min(ring[:, 1].min() for _, _, ring in sets[2]) >= (cols.c0 + 2) * 5_000.0 - 1e-6
