"""Reflectivity grid -> convex cells in lon/lat (docs/design.md, Frames and units).

Threshold (>= threshold_dbz), 8-connected regions, convex hull in lon/lat of
the region's pixel corners (pixels are areas, so the hull contains every
pixel), area filter on the geodesic area of the hull, vertex reduction outward
to `max_vertices`, then `select_cells`: at most `max_cells`, the nearest to
the leg first when one is given, else the largest, with a report of what was
dropped. Pixels without radar coverage (the grid's `nodata` mask) are unknown
weather: `nodata_cells` gives their connected regions as conservative convex
cells (`unknown`), planned as weather with `nodata="unknown"` and reported as
coverage gaps otherwise. The result does not depend on the file format:
readers supply a `ReflectivityGrid`."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from wxavoid.spec.core.frame import Aeqd
from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.ingest.errors import BadArgumentError, NoCellsError, OutsideBboxError
from wxavoid.spec.ingest.grid import ReflectivityGrid
from wxavoid.spec.geometry import MIN_VERTICES, reduce_outward

Bbox = tuple[float, float, float, float]      # lon0, lat0, lon1, lat1
Leg = tuple[tuple[float, float], tuple[float, float]]   # source, target (lon, lat)
NODATA_MODES = ("gap", "unknown")
_PAD_SAMPLES = 20000          # pixels sampled to bound a pixel's extent for the box test


@dataclass(frozen=True)
class CellOptions:
    """How a grid becomes cells; the limits default to what the default spec's C accepts.

    nodata: "gap" (no-coverage regions are reported, not cells) or "unknown" (they become cells);
    leg: source and target (lon, lat), so that max_cells keeps the cells nearest to the leg."""

    threshold_dbz: float = 40.0
    min_area_km2: float = 0.0
    max_cells: int = DEFAULT_SPEC.max_cells
    max_vertices: int = DEFAULT_SPEC.max_vertices - 1   # distinct vertices: a closing one still fits
    bbox: Bbox | None = None
    nodata: str = "gap"
    leg: Leg | None = None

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
        if self.nodata not in NODATA_MODES:
            raise BadArgumentError("nodata", f"must be one of {NODATA_MODES}, got {self.nodata!r}")
        if self.leg is not None:
            check_leg(self.leg)


def check_leg(leg: Leg) -> None:
    """A leg is two (lon, lat) points of finite degrees in range."""
    for name, p in zip(("source", "target"), leg):
        if len(p) != 2 or not (all(math.isfinite(v) for v in p) and abs(p[0]) <= 180.0 and abs(p[1]) <= 90.0):
            raise BadArgumentError(f"leg.{name}", f"must be (lon, lat) degrees, got {p!r}")


@dataclass(frozen=True)
class RadarCell:
    """One convex cell: CCW ring in lon/lat degrees without a closing vertex.

    unknown: the cell covers pixels without radar coverage (max_dbz NaN), not measured echo."""

    lon: np.ndarray
    lat: np.ndarray
    max_dbz: float
    area_km2: float          # geodesic area of this ring
    unknown: bool = False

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
    np.fmax.at(max_dbz, lab, grid.dbz[rows, cols])       # NaN (no-coverage pixels) ignored
    return np.asarray(hulls), max_dbz


def geodesic_area_km2(polygons: np.ndarray) -> np.ndarray:
    """WGS84 geodesic area of each polygon, km^2."""
    from pyproj import Geod

    geod = Geod(ellps="WGS84")
    return np.array([abs(geod.geometry_area_perimeter(p)[0]) / 1.0e6 for p in polygons])


def _filter(hulls: np.ndarray, area: np.ndarray, opt: CellOptions) -> np.ndarray:
    """Indices kept by the area filter and the bbox, largest first."""
    keep = np.nonzero(area >= opt.min_area_km2)[0]
    if keep.size == 0:
        raise NoCellsError("min_area_km2", f"no cell of at least {opt.min_area_km2} km^2 "
                           f"(largest {area.max():.1f} km^2)")
    if opt.bbox is not None:
        box = shapely.box(*opt.bbox)
        keep = keep[shapely.intersects(hulls[keep], box)]
        if keep.size == 0:
            raise OutsideBboxError("bbox", f"no cell meets {list(opt.bbox)}")
    return keep[np.argsort(-area[keep], kind="stable")]


def _to_cell(hull: shapely.Polygon, max_dbz: float, max_vertices: int, unknown: bool = False) -> RadarCell:
    ring = np.asarray(hull.exterior.coords)[:-1]
    ring = reduce_outward(ring, max_vertices)
    area = float(geodesic_area_km2(np.array([shapely.Polygon(ring)]))[0])
    return RadarCell(ring[:, 0].copy(), ring[:, 1].copy(), float(max_dbz), area, unknown)


def weather_cells(grid: ReflectivityGrid, opt: CellOptions = CellOptions()) -> list[RadarCell]:
    """Every convex cell at or above the threshold that passes the area filter and the bbox, largest first."""
    mask = np.nan_to_num(grid.dbz, nan=-np.inf) >= opt.threshold_dbz
    labels, n = label_regions(mask, grid.periodic_rows)
    if n == 0:
        finite = grid.dbz[np.isfinite(grid.dbz)]
        top = f"{finite.max():.1f} dBZ" if finite.size else "no data"
        raise NoCellsError("threshold_dbz", f"no pixel reaches {opt.threshold_dbz} dBZ in {grid.source} (max {top})")
    hulls, max_dbz = region_hulls(grid, labels, n)
    area = geodesic_area_km2(hulls)
    return [_to_cell(hulls[i], max_dbz[i], opt.max_vertices) for i in _filter(hulls, area, opt)]


def _pixel_pad(grid: ReflectivityGrid, rows: np.ndarray, cols: np.ndarray) -> tuple[float, float]:
    """Twice the largest corner-to-centre extent (lon, lat degrees) over a sample of the pixels."""
    step = max(1, rows.size // _PAD_SAMPLES)
    r, c = rows[::step], cols[::step]
    lon, lat = grid.corners(r, c)
    clon, clat = grid.centres(r, c)
    ext = [np.abs(lon - clon[:, None]), np.abs(lat - clat[:, None])]
    return tuple(2.0 * float(e.max()) if np.all(np.isfinite(e)) else math.inf for e in ext)  # type: ignore[return-value]


def pixels_meeting(grid: ReflectivityGrid, mask: np.ndarray, box: Bbox) -> np.ndarray:
    """The pixels of mask whose polygon's lon/lat bounds meet the box (a superset of those meeting it)."""
    rows, cols = np.nonzero(mask)
    out = np.zeros(mask.shape, dtype=bool)
    if rows.size == 0:
        return out
    plon, plat = _pixel_pad(grid, rows, cols)
    clon, clat = grid.centres(rows, cols)
    near = (clon >= box[0] - plon) & (clon <= box[2] + plon) & (clat >= box[1] - plat) & (clat <= box[3] + plat)
    rows, cols = rows[near], cols[near]
    if rows.size:
        lon, lat = grid.corners(rows, cols)
        hit = ((lon.max(axis=1) >= box[0]) & (lon.min(axis=1) <= box[2]) & (lat.max(axis=1) >= box[1])
               & (lat.min(axis=1) <= box[3]))
        out[rows[hit], cols[hit]] = True
    return out


def _boundary(labels: np.ndarray) -> np.ndarray:
    """Region pixels with a neighbour (8-connected) outside their region; their corners span its hull."""
    from scipy import ndimage

    lo = ndimage.minimum_filter(labels, size=3, mode="constant", cval=0)
    hi = ndimage.maximum_filter(labels, size=3, mode="constant", cval=0)
    return (labels > 0) & ~((lo == labels) & (hi == labels))


def nodata_cells(grid: ReflectivityGrid, opt: CellOptions = CellOptions()) -> list[RadarCell]:
    """Connected regions without radar coverage as conservative convex cells (unknown, largest first).

    With a bbox only the pixels meeting it count, so a composite's outer no-coverage frame becomes a hull
    of its part near the box, not one over the whole composite; regions whose hull misses the box are left
    out. No area filter: an unknown region is never dropped for being small."""
    mask = grid.nodata_mask()
    if opt.bbox is not None:
        mask = pixels_meeting(grid, mask, opt.bbox)
    labels, n = label_regions(mask, grid.periodic_rows)
    if n == 0:
        return []
    hulls, _ = region_hulls(grid, np.where(_boundary(labels), labels, 0), n)
    if opt.bbox is not None:
        hulls = hulls[shapely.intersects(hulls, shapely.box(*opt.bbox))]
    area = geodesic_area_km2(hulls)
    return [_to_cell(hulls[i], math.nan, opt.max_vertices, unknown=True) for i in np.argsort(-area, kind="stable")]


def grid_cells(grid: ReflectivityGrid, opt: CellOptions = CellOptions()) -> list[RadarCell]:
    """Weather cells, and with nodata="unknown" the unknown cells too; nothing at all raises the weather's error."""
    unknown = nodata_cells(grid, opt) if opt.nodata == "unknown" else []
    try:
        weather = weather_cells(grid, opt)
    except (NoCellsError, OutsideBboxError):
        if not unknown:
            raise
        weather = []
    return sorted(weather + unknown, key=lambda c: -c.area_km2)


def leg_distances_km(cells: Sequence[RadarCell], leg: Leg) -> list[float]:
    """Distance (km) of each cell to the leg's great-circle segment, in an AEQD at the leg's midpoint (where
    the great circle is the straight segment), against the convex hull of the projected vertices."""
    check_leg(leg)
    src, dst = leg
    aeqd = Aeqd.at_midpoint(src, dst, DEFAULT_SPEC.earth_radius_m)
    a, b = aeqd.forward(*src), aeqd.forward(*dst)
    seg = shapely.LineString([a, b]) if a != b else shapely.Point(a)
    out = []
    for c in cells:
        pts = np.array([aeqd.forward(float(lo), float(la)) for lo, la in zip(c.lon, c.lat)])
        out.append(float(shapely.convex_hull(shapely.multipoints(pts)).distance(seg)) / 1000.0)
    return out


def select_cells(cells: Sequence[RadarCell], max_cells: int,
                 leg: tuple[tuple[float, float], tuple[float, float]] | None = None
                 ) -> tuple[list[RadarCell], dict[str, float]]:
    """At most max_cells cells: nearest to the leg first (ties: larger first) with a leg, else largest first.

    The report: {"kept", "dropped", "dropped_area_km2", "nearest_dropped_km"} (the last: distance to the
    leg of the nearest dropped cell; None without a leg or when nothing was dropped)."""
    if isinstance(max_cells, bool) or not isinstance(max_cells, (int, np.integer)) or max_cells < 1:
        raise BadArgumentError("max_cells", f"must be an integer >= 1, got {max_cells!r}")
    cells = list(cells)
    dist = leg_distances_km(cells, leg) if leg is not None else None
    key = (lambda i: (dist[i], -cells[i].area_km2)) if dist is not None else (lambda i: -cells[i].area_km2)
    order = sorted(range(len(cells)), key=key)
    kept, dropped = order[:max_cells], order[max_cells:]
    report: dict[str, Any] = {
        "kept": len(kept), "dropped": len(dropped),
        "dropped_area_km2": round(sum(cells[i].area_km2 for i in dropped), 3),
        "nearest_dropped_km": round(min(dist[i] for i in dropped), 3) if dist is not None and dropped else None}
    return [cells[i] for i in kept], report


def cells_from_grid(grid: ReflectivityGrid, opt: CellOptions = CellOptions()) -> list[RadarCell]:
    """Convex cells of a reflectivity grid, at most opt.max_cells by select_cells's rule (opt.leg);
    none found raises NoCellsError."""
    return select_cells(grid_cells(grid, opt), opt.max_cells, opt.leg)[0]

