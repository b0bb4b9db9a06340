"""`--html FILE`: the interactive map of a plan (wxavoid.spec.draw.html_map), with the reflectivity of the
newest radar file behind it when the plan was made from radar files (`--scans`)."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from wxavoid.spec.core.errors import WxaError


def add_html_option(p: Any) -> None:
    """--html FILE and --html-tiles URL."""
    p.add_argument("--html", metavar="FILE",
                   help="write an interactive map of the plan: one self-contained HTML page that needs no network")
    p.add_argument("--html-tiles", metavar="URL",
                   help="add a map tile layer to --html from this URL template (loaded from the network), "
                        "e.g. https://tile.openstreetmap.org/{z}/{x}/{y}.png")


def newest_radar_grid(paths: Sequence[str], site: str | None = None) -> Any:
    """The grid of the newest radar file among `paths` (cell GeoJSON skipped; None: no radar file)."""
    from wxavoid.spec.ingest.formats import read_grid
    from wxavoid.spec.ingest.scans import GEOJSON_SUFFIXES

    grids = [read_grid(p, None, site) for p in paths if Path(p).suffix.lower() not in GEOJSON_SUFFIXES]
    return max(grids, key=lambda g: g.time) if grids else None


def radar_field_for(a: argparse.Namespace, view: Any, scan_paths: Sequence[str]) -> Any:
    """The reflectivity field of the newest radar file among `scan_paths`, cropped to the view's box
    (None: no radar file, or a local-frame plan)."""
    from wxavoid.spec.draw.field import field_of_grid
    from wxavoid.spec.ingest import IngestError

    if view.frame != "geo" or not scan_paths:
        return None
    try:
        grid = newest_radar_grid(scan_paths, getattr(a, "site", None))
    except IngestError as exc:
        raise WxaError(exc.code, exc.field, exc.detail) from None
    return None if grid is None else field_of_grid(grid, view.bbox(0.2))


def write_html_for(a: argparse.Namespace, view: Any, field: Any = None, flown: Any = None) -> None:
    """Write `a.html` (nothing without --html); a map that cannot be made names the flag."""
    if not getattr(a, "html", None):
        return
    from wxavoid.spec.draw.html_map import write_html

    try:
        write_html(a.html, view, field, flown=flown, tiles=getattr(a, "html_tiles", None))
    except ValueError as exc:
        raise WxaError("bad_argument", "--html", str(exc)) from None
    except OSError as exc:
        raise WxaError("unwritable_output", "--html", f"{a.html}: {exc.strerror or exc}") from None
