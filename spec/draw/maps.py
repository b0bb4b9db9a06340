"""Maps of a plan in lon/lat (Cartopy, azimuthal equidistant about the leg's midpoint): coastlines
and borders (offline, wxavoid.spec.draw.basemap), the radar field behind the cells with its dBZ bar, each
forecast set labelled with its valid time, the corridor, the route with its moves coloured by
what the planner judged they meet, ETAs at the turn points, a scale bar and a title that says
what, where and when."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from wxavoid.spec.draw import basemap
from wxavoid.spec.draw.figure import pyplot, save
from wxavoid.spec.draw.style import (BORDER_COLOUR, COAST_COLOUR, CORRIDOR_COLOUR, DBZ_BOUNDS, DBZ_COLOURS,
                             LEG_COLOUR, ROUTE_COLOURS, TRUTH_COLOUR, set_colour)
from wxavoid.spec.export.view import PlanView, WeatherSet

Bbox = tuple[float, float, float, float]


def _crs() -> Any:
    import cartopy.crs as ccrs

    return ccrs


def projection(source: Sequence[float], target: Sequence[float]) -> Any:
    """Azimuthal equidistant about the leg's great-circle midpoint, the centre of the planner's own
    projection (wxavoid.spec.core.frame.Aeqd.at_midpoint): distances from it true, shapes true near it."""
    from wxavoid.spec.core.frame import Aeqd
    from wxavoid.spec.core.params import DEFAULT_SPEC

    ccrs = _crs()
    src, dst = (float(source[0]), float(source[1])), (float(target[0]), float(target[1]))
    lon0, lat0 = Aeqd.at_midpoint(src, dst, DEFAULT_SPEC.earth_radius_m).inverse(0.0, 0.0)
    return ccrs.AzimuthalEquidistant(central_longitude=lon0, central_latitude=lat0)


def base_axes(fig: Any, spec: Any, view: PlanView, bbox: Bbox) -> Any:
    """A map axes on `spec` (subplot position) with coastlines, borders and lon/lat gridlines."""
    ccrs = _crs()
    ax = fig.add_subplot(spec, projection=projection(view.source, view.target))
    ax.set_extent([bbox[0], bbox[2], bbox[1], bbox[3]], crs=ccrs.PlateCarree())
    basemap.draw(ax, bbox, {"coast": COAST_COLOUR, "borders": BORDER_COLOUR}, lw=0.7)
    gl = ax.gridlines(crs=ccrs.PlateCarree(), draw_labels=True, lw=0.4, color="#bbbbbb", alpha=0.8,
                      rotate_labels=False)
    gl.top_labels = gl.right_labels = False
    gl.xlabel_style = gl.ylabel_style = {"size": 7}
    return ax


def draw_field(ax: Any, field: Any) -> Any:
    """The reflectivity field (pixel corners lon/lat, dBZ) behind everything, on the dBZ scale."""
    from matplotlib.colors import BoundaryNorm, ListedColormap

    ccrs = _crs()
    cmap = ListedColormap(list(DBZ_COLOURS))
    norm = BoundaryNorm(list(DBZ_BOUNDS), cmap.N)
    raw = np.asarray(field.dbz, float)
    dbz = np.ma.masked_where(~(raw >= DBZ_BOUNDS[0]), raw)      # below the scale, or none: not drawn
    return ax.pcolormesh(field.lon_corners, field.lat_corners, dbz, cmap=cmap, norm=norm, alpha=0.75,
                         transform=ccrs.PlateCarree(), zorder=0.5, rasterized=True)


def _valid(s: WeatherSet, view: PlanView) -> str:
    """A set's legend entry (wxavoid.spec.export.view.WeatherSet.label)."""
    return s.label


def outlines(cells: Sequence[np.ndarray]) -> list[np.ndarray]:
    """The outer rings of the union of `cells` (lon/lat): a set made of column strips drawn as the
    weather it is, not as its strips."""
    import shapely

    u = shapely.union_all([shapely.Polygon(c) for c in cells if len(c) >= 3])
    geoms = getattr(u, "geoms", [u])
    return [np.asarray(g.exterior.coords) for g in geoms if not g.is_empty and g.geom_type == "Polygon"]


def draw_sets(ax: Any, view: PlanView, over_field: bool = False) -> None:
    """Each forecast set's cells, labelled with the times it is valid for (later sets below earlier);
    over a radar field they are hatched outlines, so the reflectivity stays readable."""
    from matplotlib.patches import Polygon

    ccrs = _crs()
    for s in reversed(view.sets):
        c = set_colour(s.number)
        style = ({"fill": False, "hatch": "////", "ec": c, "lw": 1.3} if over_field
                 else {"fc": c, "ec": c, "alpha": 0.35, "lw": 0.9})
        for j, ring in enumerate(outlines(s.cells)):
            ax.add_patch(Polygon(ring, closed=True, transform=ccrs.PlateCarree(), zorder=2 + 0.01 * (9 - s.number),
                                 label=_valid(s, view) if j == 0 else None, **style))


def draw_truth(ax: Any, cells: Sequence[np.ndarray], label: str) -> None:
    """Cells observed later (the judge's truth), outlined."""
    from matplotlib.patches import Polygon

    ccrs = _crs()
    for j, ring in enumerate(cells):
        ax.add_patch(Polygon(ring, closed=True, transform=ccrs.PlateCarree(), zorder=2.5, fill=False,
                             ec=TRUTH_COLOUR, lw=1.0, ls=":", label=label if j == 0 else None))


def draw_route(ax: Any, view: PlanView, etas: bool = True) -> None:
    """The corridor, the leg and the route: moves coloured by the planner's weather test, ETAs at turns."""
    ccrs = _crs()
    pc = ccrs.PlateCarree()
    for i, edge in enumerate(view.corridor):
        ax.plot(edge[:, 0], edge[:, 1], ls="--", lw=0.8, color=CORRIDOR_COLOUR, transform=pc, zorder=3,
                label=f"corridor ±{view.d_corr_m / 1852.0:.0f} NM" if i == 0 else None)
    ax.plot([view.source[0], view.target[0]], [view.source[1], view.target[1]], lw=0.8, color=LEG_COLOUR,
            transform=ccrs.Geodetic(), zorder=3, label="cleared leg")
    seen: set[str] = set()
    for m in view.moves:
        kind = "weather" if m.weather else "clear"
        name = {"clear": "route, clear of the forecast", "weather": "route through forecast weather"}[kind]
        ax.plot([m.a[0], m.b[0]], [m.a[1], m.b[1]], color=ROUTE_COLOURS[kind], lw=2.0, transform=pc, zorder=4,
                solid_capstyle="round", label=name if kind not in seen else None)
        seen.add(kind)
    tp = np.array([(t.lon, t.lat) for t in view.turn_points])
    ax.plot(tp[:, 0], tp[:, 1], "o", ms=4.5, mfc="white", mec=ROUTE_COLOURS["clear"], mew=1.3, transform=pc,
            zorder=5, label="turn points (ETA)")
    if etas:
        for t in view.turn_points:
            ax.annotate(_short(view, t.t_s), (t.lon, t.lat), xycoords=pc._as_mpl_transform(ax),
                        xytext=(4, 5 if t.index % 2 == 0 else -12), textcoords="offset points",
                        fontsize=7, zorder=6, bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none",
                                                     "alpha": 0.7})


def _short(view: PlanView, t_s: float) -> str:
    """A turn point's ETA as the maps label it (wxavoid.spec.export.view.PlanView.hhmm)."""
    return view.hhmm(t_s)


def nice_length(span_m: float) -> float:
    """A round scale-bar length, m, near a fifth of `span_m`."""
    target = span_m / 5.0
    base = 10.0 ** math.floor(math.log10(target))
    return max(f * base for f in (1.0, 2.0, 5.0) if f * base <= target)


def draw_scale_bar(ax: Any) -> None:
    """A scale bar in km (and NM) at the lower left: the projection's metres are true near the centre."""
    x0, x1, y0, y1 = ax.get_extent()
    length = nice_length(x1 - x0)
    x, y = x0 + 0.05 * (x1 - x0), y0 + 0.05 * (y1 - y0)
    ax.plot([x, x + length], [y, y], color="black", lw=3, solid_capstyle="butt", zorder=7)
    ax.text(x + 0.5 * length, y + 0.015 * (y1 - y0), f"{length / 1000.0:.0f} km ({length / 1852.0:.0f} NM)",
            ha="center", va="bottom", fontsize=7, zorder=7,
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7})


def dbz_bar(fig: Any, ax: Any, mappable: Any) -> None:
    """The dBZ colour bar beside the map."""
    cb = fig.colorbar(mappable, ax=ax, shrink=0.7, pad=0.02, extend="max")
    cb.set_label("reflectivity (dBZ)")


def plan_map(out: str | Path, view: PlanView, field: Any = None, truth: Sequence[np.ndarray] = (),
             truth_label: str = "observed later", dpi: int = 120) -> Path:
    """Write the map of one plan (PNG, PDF or SVG by the suffix of `out`)."""
    if view.frame != "geo":
        raise ValueError("scenario.frame: a map needs lon/lat (frame geo)")
    plt = pyplot()
    bbox = view.bbox(0.2)
    aspect = (bbox[3] - bbox[1]) / max((bbox[2] - bbox[0]) * math.cos(math.radians(0.5 * (bbox[1] + bbox[3]))), 1e-9)
    w = 9.0
    fig = plt.figure(figsize=(w, min(max(w * aspect * 0.85, 4.5), 11.0)))
    ax = base_axes(fig, 111, view, bbox)
    mesh = draw_field(ax, field) if field is not None else None
    draw_sets(ax, view, over_field=mesh is not None)
    if truth:
        draw_truth(ax, truth, truth_label)
    draw_route(ax, view)
    draw_scale_bar(ax)
    if mesh is not None:
        dbz_bar(fig, ax, mesh)
    ax.legend(loc="upper left", fontsize=7, framealpha=0.85).set_zorder(8)
    ax.set_title(view.title(), fontsize=9, loc="left")
    return save(fig, out, dpi=dpi)


__all__ = ["plan_map", "base_axes", "draw_field", "draw_sets", "draw_route", "draw_truth", "draw_scale_bar",
           "projection"]
