"""Reflectivity grid -> convex cells in lon/lat (DESIGN.md §2a).

Threshold (>= threshold_dbz), 8-connected regions, convex hull in lon/lat of
the region's pixel corners (pixels are areas, so the hull contains every
pixel), area filter on the geodesic area of the hull, the `max_cells` largest
kept, then vertex reduction outward to `max_vertices`. The result does not
depend on the file format: readers supply a `ReflectivityGrid`."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from spec.ingest.errors import BadArgumentError, NoCellsError, OutsideBboxError
from spec.ingest.grid import ReflectivityGrid
from spec.ingest.reduce import MIN_VERTICES, reduce_outward
from spec.core.params import DEFAULT_SPEC

Bbox = tuple[float, float, float, float]      # lon0, lat0, lon1, lat1


@dataclass(frozen=True)
class CellOptions:
    """How a grid becomes cells; the limits default to what the default spec's C accepts."""

    threshold_dbz: float = 40.0
    min_area_km2: float = 0.0
    max_cells: int = DEFAULT_SPEC.max_cells
    max_vertices: int = DEFAULT_SPEC.max_vertices - 1   # distinct vertices: a closing one still fits
    bbox: Bbox | None = None

    def __post_init__(self) -> None:
        if not math.isfinite(self.threshold_dbz):
            raise BadArgumentError("threshold_dbz", f"must be finite, got {self.threshold_dbz!r}")
        if not (math.isfinite(self.min_area_km2) and self.min_area_km2 >= 0.0):
            raise BadArgumentError("min_area_km2", f"must be a finite number >= 0, got {self.min_area_km2!r}")
        if self.max_cells < 1:
            raise BadArgumentError("max_cells", f"must be >= 1, got {self.max_cells}")
        if self.max_vertices < MIN_VERTICES:
            raise BadArgumentError("max_vertices", f"must be >= {MIN_VERTICES} (outward reduction "
                                   f"cannot always reach a triangle), got {self.max_vertices}")


@dataclass(frozen=True)
class RadarCell:
    """One convex cell: CCW ring in lon/lat degrees without a closing vertex."""

    lon: np.ndarray
    lat: np.ndarray
    max_dbz: float
    area_km2: float          # geodesic area of this ring

    def polygon(self) -> shapely.Polygon:
        return shapely.Polygon(np.column_stack([self.lon, self.lat]))


def label_regions(mask: np.ndarray, periodic_rows: bool = False) -> tuple[np.ndarray, int]:
    """8-connected regions of a boolean mask (labels 1..n); rows wrap when periodic."""
    from scipy import ndimage          # imported here: slow to import, and only needed to make cells

    labels, n = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
    if not periodic_rows or n < 2 or mask.shape[0] < 2:
        return labels, int(n)
    parent = np.arange(n + 1)

    def root(i: int) -> int:
        while parent[i] != i:
            i = int(parent[i])
        return i

    first, last = labels[0], labels[-1]
    for shift in (-1, 0, 1):
        a, b = last, np.roll(first, shift)
        if shift:   # no wrap across the first/last column
            b = b.copy()
            b[0 if shift == 1 else -1] = 0
        for i, j in zip(a[(a > 0) & (b > 0)], b[(a > 0) & (b > 0)]):
            ri, rj = root(int(i)), root(int(j))
            if ri != rj:
                parent[max(ri, rj)] = min(ri, rj)
    roots = np.array([root(i) for i in range(n + 1)])
    uniq, dense = np.unique(roots, return_inverse=True)    # root 0 (background) stays 0
    return dense[labels], int(len(uniq) - 1)


def region_hulls(grid: ReflectivityGrid, labels: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Convex hull (lon/lat) of every region's pixel corners, and the region's max dBZ."""
    rows, cols = np.nonzero(labels)
    lab = labels[rows, cols] - 1
    order = np.argsort(lab, kind="stable")
    rows, cols, lab = rows[order], cols[order], lab[order]
    lon, lat = grid.corners(rows, cols)
    pts = np.column_stack([np.ravel(lon), np.ravel(lat)])
    if not np.all(np.isfinite(pts)):
        raise BadArgumentError("georeferencing", "maps a pixel above the threshold to a non-finite lon/lat")
    mp = shapely.multipoints(pts, indices=np.repeat(lab, lon.shape[1]))
    hulls = shapely.orient_polygons(shapely.convex_hull(mp), exterior_cw=False)
    max_dbz = np.full(n, -np.inf)
    np.maximum.at(max_dbz, lab, grid.dbz[rows, cols])
    return np.asarray(hulls), max_dbz


def geodesic_area_km2(polygons: np.ndarray) -> np.ndarray:
    """WGS84 geodesic area of each polygon, km^2."""
    from pyproj import Geod

    geod = Geod(ellps="WGS84")
    return np.array([abs(geod.geometry_area_perimeter(p)[0]) / 1.0e6 for p in polygons])


def _select(hulls: np.ndarray, area: np.ndarray, opt: CellOptions) -> np.ndarray:
    """Indices kept by the area filter, the bbox and max_cells, largest first."""
    keep = np.nonzero(area >= opt.min_area_km2)[0]
    if keep.size == 0:
        raise NoCellsError("min_area_km2", f"no cell of at least {opt.min_area_km2} km^2 "
                           f"(largest {area.max():.1f} km^2)")
    if opt.bbox is not None:
        box = shapely.box(*opt.bbox)
        keep = keep[shapely.intersects(hulls[keep], box)]
        if keep.size == 0:
            raise OutsideBboxError("bbox", f"no cell meets {list(opt.bbox)}")
    order = keep[np.argsort(-area[keep], kind="stable")]
    return order[:opt.max_cells]


def _to_cell(hull: shapely.Polygon, max_dbz: float, max_vertices: int) -> RadarCell:
    ring = np.asarray(hull.exterior.coords)[:-1]
    ring = reduce_outward(ring, max_vertices)
    area = float(geodesic_area_km2(np.array([shapely.Polygon(ring)]))[0])
    return RadarCell(ring[:, 0].copy(), ring[:, 1].copy(), float(max_dbz), area)


def cells_from_grid(grid: ReflectivityGrid, opt: CellOptions = CellOptions()) -> list[RadarCell]:
    """Convex cells of a reflectivity grid, largest first; none found raises NoCellsError."""
    mask = np.nan_to_num(grid.dbz, nan=-np.inf) >= opt.threshold_dbz
    labels, n = label_regions(mask, grid.periodic_rows)
    if n == 0:
        finite = grid.dbz[np.isfinite(grid.dbz)]
        top = f"{finite.max():.1f} dBZ" if finite.size else "no data"
        raise NoCellsError("threshold_dbz", f"no pixel reaches {opt.threshold_dbz} dBZ in {grid.source} (max {top})")
    hulls, max_dbz = region_hulls(grid, labels, n)
    area = geodesic_area_km2(hulls)
    return [_to_cell(hulls[i], max_dbz[i], opt.max_vertices) for i in _select(hulls, area, opt)]
