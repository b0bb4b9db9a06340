"""wxavoid.spec.geometry's outward vertex reduction: the reduced ring contains the original, is convex
and counter-clockwise, and has at most max_vertices vertices; within_vertices (the simulator's and
the ingest's one route to a spec's vertex limit) keeps that promise up to its clean-up."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st

from wxavoid.spec.core.cells import make_cell, ring_shape
from wxavoid.spec.geometry import MIN_EDGE_M, circle_ring, reduce_outward, within_vertices

# containment up to rounding: 1e-9 of the ring's size
REL_TOL = 1e-9


def hull_ring(pts: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull ring of points (empty when the hull is no polygon)."""
    hull = shapely.convex_hull(shapely.multipoints(pts))
    if not isinstance(hull, shapely.Polygon):
        return np.empty((0, 2))
    return np.asarray(shapely.orient_polygons(hull, exterior_cw=False).exterior.coords)[:-1]


# points on a 1e-3 lattice: distinct vertices stay distinct after scaling and offsetting
coords = st.integers(-1000, 1000).map(lambda i: i / 1000.0)
rings = st.lists(st.tuples(coords, coords), min_size=8, max_size=60).map(
    lambda p: hull_ring(np.array(p))).filter(lambda r: r.shape[0] >= 5)
lonlat_offset = st.tuples(st.floats(-170.0, 170.0), st.floats(-80.0, 80.0), st.floats(1e-3, 2.0))


@given(rings, st.integers(4, 40), lonlat_offset)
def test_reduced_ring_contains_original_and_is_convex(ring: np.ndarray, m: int, off: tuple[float, float, float]) -> None:
    ring = ring * off[2] + np.array(off[:2])
    out = reduce_outward(ring, m)
    assert out.shape[0] <= max(m, 3) and out.shape[0] <= ring.shape[0]
    assert ring_shape(list(out[:, 0]), list(out[:, 1])) is None     # convex in its own frame
    assert shapely.Polygon(out).exterior.is_ccw                      # counter-clockwise
    size = float(np.ptp(ring, axis=0).max())
    assert shapely.Polygon(out).buffer(REL_TOL * size).contains(shapely.Polygon(ring))


@given(rings)
def test_no_reduction_needed_returns_the_ring(ring: np.ndarray) -> None:
    assert np.array_equal(reduce_outward(ring, ring.shape[0]), ring)


def test_least_area_edge_goes_first() -> None:
    # a square with one corner cut by a short edge: removing that edge restores the square
    ring = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.9], [0.9, 1.0], [0.0, 1.0]])
    out = reduce_outward(ring, 4)
    assert shapely.Polygon(out).equals(shapely.box(0.0, 0.0, 1.0, 1.0))


def test_too_few_vertices_rejected() -> None:
    with pytest.raises(ValueError, match="max_vertices"):
        reduce_outward(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), 3)


@given(st.floats(2_000.0, 60_000.0), st.integers(41, 120), st.integers(4, 40),
       st.tuples(st.floats(-2e5, 2e5), st.floats(-2e5, 2e5)))
def test_within_vertices_brings_sim_rings_to_the_limit(radius: float, k: int, m: int,
                                                       centre: tuple[float, float]) -> None:
    """A simulator-sized ring (metres) of k vertices, brought to m: within the limit, accepted by the
    planner's cell check, and containing the original up to the clean-up's vertex merging (MIN_EDGE_M)."""
    ring = circle_ring(centre[0], centre[1], radius, k)
    small = circle_ring(0.0, 0.0, 1.0, 8)
    out, kept = within_vertices([ring, small], m)
    assert kept is small or len(small) > m
    assert 3 <= len(out) <= m
    assert not isinstance(make_cell(list(out[:, 0]), list(out[:, 1])), str)
    assert shapely.Polygon(out).buffer(2.0 * MIN_EDGE_M).contains(shapely.Polygon(ring))


def test_within_vertices_names_the_impossible_limit() -> None:
    with pytest.raises(ValueError, match="max_vertices"):
        within_vertices([circle_ring(0.0, 0.0, 1e4, 12)], 3)
