"""Grid -> cells on synthetic grids: every pixel at or above the threshold lies
in a cell (pixels are areas), cells are convex CCW within the vertex limit,
and the area filter, max_cells and bbox select as documented."""

from __future__ import annotations

from datetime import datetime, timezone

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from wxavoid.spec.core.cells import ring_shape
from wxavoid.spec.ingest import CellOptions, NoCellsError, OutsideBboxError, cells_from_grid
from wxavoid.spec.ingest.cells_from_grid import label_regions
from wxavoid.spec.ingest.errors import BadArgumentError
from wxavoid.spec.ingest.grid import ReflectivityGrid, centres_from_edges, corners_from_edges, dbz_to_rain_rate, rain_rate_to_dbz

T0 = datetime(2018, 8, 24, 18, 0, tzinfo=timezone.utc)


def edge_map(r: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A sheared, non-square lon/lat map of pixel edges (rows run south)."""
    return 10.0 + 0.02 * c + 0.003 * r, 50.0 - 0.015 * r


def grid(dbz: np.ndarray) -> ReflectivityGrid:
    return ReflectivityGrid(dbz, corners_from_edges(edge_map), centres_from_edges(edge_map), T0, "synthetic")


def pixel_quads(mask: np.ndarray) -> list[shapely.Polygon]:
    rows, cols = np.nonzero(mask)
    lon, lat = corners_from_edges(edge_map)(rows, cols)
    return [shapely.Polygon(np.column_stack([lo, la])) for lo, la in zip(lon, lat)]


masks = arrays(bool, st.tuples(st.integers(2, 14), st.integers(2, 14)), elements=st.booleans())


@given(masks, st.integers(4, 12))
def test_every_pixel_above_threshold_is_in_a_convex_cell(mask: np.ndarray, max_vertices: int) -> None:
    dbz = np.where(mask, 45.0, 20.0)
    if not mask.any():
        with pytest.raises(NoCellsError, match="threshold_dbz"):
            cells_from_grid(grid(dbz))
        return
    cells = cells_from_grid(grid(dbz), CellOptions(max_cells=1000, max_vertices=max_vertices))
    polys = [c.polygon().buffer(1e-9) for c in cells]
    for q in pixel_quads(mask):
        assert any(p.contains(q) for p in polys)
    for c in cells:
        assert len(c.lon) <= max_vertices
        assert ring_shape(list(c.lon), list(c.lat)) is None             # convex in lon/lat
        ring = shapely.Polygon(list(zip(c.lon, c.lat)))
        assert ring.exterior.is_ccw                                      # RFC 7946: CCW exterior
    areas = [c.area_km2 for c in cells]
    assert areas == sorted(areas, reverse=True)


def test_diagonal_pixels_join_and_rows_wrap_when_periodic() -> None:
    mask = np.zeros((6, 6), dtype=bool)
    mask[1, 1] = mask[2, 2] = True           # diagonal neighbours: one region
    mask[0, 4] = mask[5, 4] = True           # first and last row: one region only if rows wrap
    assert label_regions(mask)[1] == 3
    assert label_regions(mask, periodic_rows=True)[1] == 2


def blobs() -> np.ndarray:
    dbz = np.full((30, 30), np.nan)
    dbz[2:4, 2:4] = 42.0                     # 4 pixels
    dbz[10:20, 10:20] = 50.0                 # 100 pixels
    dbz[15, 15] = 61.5
    dbz[25:27, 20:28] = 41.0                 # 16 pixels
    return dbz


def test_area_filter_max_cells_and_max_dbz() -> None:
    cells = cells_from_grid(grid(blobs()))
    assert len(cells) == 3
    assert cells[0].max_dbz == 61.5
    big = cells_from_grid(grid(blobs()), CellOptions(min_area_km2=cells[1].area_km2 * 0.99))
    assert [c.area_km2 for c in big] == [c.area_km2 for c in cells[:2]]
    assert len(cells_from_grid(grid(blobs()), CellOptions(max_cells=1))) == 1
    with pytest.raises(NoCellsError, match="min_area_km2"):
        cells_from_grid(grid(blobs()), CellOptions(min_area_km2=1e6))


def test_area_is_geodesic() -> None:
    from pyproj import Geod

    cell = cells_from_grid(grid(blobs()))[0]
    expect = abs(Geod(ellps="WGS84").polygon_area_perimeter(cell.lon, cell.lat)[0]) / 1e6
    assert cell.area_km2 == pytest.approx(expect, rel=1e-12)


def test_bbox_keeps_cells_that_meet_it() -> None:
    lon, lat = centres_from_edges(edge_map)(np.array([15]), np.array([15]))
    box = (float(lon[0]) - 0.01, float(lat[0]) - 0.01, float(lon[0]) + 0.01, float(lat[0]) + 0.01)
    cells = cells_from_grid(grid(blobs()), CellOptions(bbox=box))
    assert len(cells) == 1 and cells[0].max_dbz == 61.5
    with pytest.raises(OutsideBboxError, match="bbox"):
        cells_from_grid(grid(blobs()), CellOptions(bbox=(100.0, 0.0, 101.0, 1.0)))


def test_threshold_and_marshall_palmer() -> None:
    assert rain_rate_to_dbz(np.array([dbz_to_rain_rate(40.0)]))[0] == pytest.approx(40.0, abs=1e-12)
    assert dbz_to_rain_rate(40.0) == pytest.approx(11.53, abs=0.01)
    assert np.isnan(rain_rate_to_dbz(np.array([0.0]))[0])
    assert len(cells_from_grid(grid(blobs()), CellOptions(threshold_dbz=45.0))) == 1


@pytest.mark.parametrize("kw, field", [({"max_vertices": 3}, "max_vertices"), ({"max_cells": 0}, "max_cells"),
                                       ({"min_area_km2": -1.0}, "min_area_km2"),
                                       ({"threshold_dbz": float("nan")}, "threshold_dbz")])
def test_bad_options_name_the_field(kw: dict, field: str) -> None:
    with pytest.raises(BadArgumentError, match=field):
        CellOptions(**kw)
