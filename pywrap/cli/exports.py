"""Route exports of `wxavoid plan`, `replay` and `simulate`: --kml, --gpx, --waypoints-csv, --waypoints-json
(wxavoid.spec.export.route_files). Exports are in lon/lat: a local-frame scenario makes the flag an error."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import TYPE_CHECKING, Union

from wxavoid.spec.core.errors import WxaError

if TYPE_CHECKING:
    from wxavoid.spec.export.route_files import ExportRoute

# (flag, attribute, writer in wxavoid.spec.export.route_files, help); the writers are imported only when used.
_EXPORTS: tuple[tuple[str, str, str, str], ...] = (
    ("--kml", "kml", "write_kml", ("write the route, its turn points (with ETAs) and any flown track as KML 2.2 "
                                   "(moves through weather in red)")),
    ("--gpx", "gpx", "write_gpx", ("write the route as GPX 1.1: <rte> of the turn points (<time> when the start "
                                   "is known), <trk> of a flown track")),
    ("--waypoints-csv", "waypoints_csv", "write_waypoints_csv",
     "write the waypoint list as CSV: name, ETA, lat/lon to 7 decimals of a degree, leg distance (m), true track, turn"),
    ("--waypoints-json", "waypoints_json", "write_waypoints_json", "write the same waypoint list as JSON"),
)

RouteSource = Union["ExportRoute", Callable[[], "ExportRoute"]]


def add_export_options(p: argparse.ArgumentParser) -> None:
    """--kml, --gpx, --waypoints-csv, --waypoints-json FILE (geo scenarios only)."""
    g = p.add_argument_group("route exports (lon/lat scenarios)")
    for flag, dest, _, text in _EXPORTS:
        g.add_argument(flag, dest=dest, metavar="FILE", default=None, help=text)


def requested(a: argparse.Namespace) -> list[str]:
    """The export flags given."""
    return [flag for flag, dest, _, _ in _EXPORTS if getattr(a, dest, None)]


def write_exports(a: argparse.Namespace, route: RouteSource) -> None:
    """Write every export asked for; prints nothing. `route` may be a builder, called only when an
    export is asked for. A route that cannot be exported (local frame) or an unwritable file raises
    WxaError naming the flag."""
    flags = requested(a)
    if not flags:
        return
    from wxavoid.spec.export import route_files

    try:
        r = route() if callable(route) else route
    except ValueError as exc:
        raise WxaError("bad_argument", flags[0], str(exc)) from None
    for flag, dest, writer, _ in _EXPORTS:
        path = getattr(a, dest, None)
        if not path:
            continue
        try:
            getattr(route_files, writer)(path, r)
        except OSError as exc:
            raise WxaError("unwritable_output", flag, f"{path}: {exc.strerror or exc}") from None
