"""What `wxavoid plan`, `replay` and `simulate` write besides their printout, in one place: the
map (--plot), the animation (--gif, runs), the interactive page (--html), the route exports
(--kml, --gpx, --waypoints-csv, --waypoints-json) and the route GeoJSON (plan). The view of the
plan or run (wxavoid.spec.export.view, wxavoid.spec.export.run_view) and the radar field are made once and every
output is drawn from them; a file that cannot be written is a WxaError naming its flag."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from datetime import datetime
from typing import Any, Sequence

from wxavoid.pywrap.cli.exports import add_export_options, requested, write_exports
from wxavoid.pywrap.cli.html_opt import add_html_option, radar_field_for, write_html_for
from wxavoid.spec.core.errors import WxaError


def add_output_options(p: argparse.ArgumentParser, run: bool) -> None:
    """--plot (and --gif for a run), --html, --html-tiles and the route exports."""
    if run:
        p.add_argument("--plot", default=None, metavar="OUT.png",
                       help="draw the run, true in time: each cell where it was when the aircraft passed it, "
                            "and a map per replan of the weather then and the plan made (png, pdf or svg)")
        p.add_argument("--gif", default=None, metavar="OUT.gif", help="an animation of the run, one frame a minute")
    else:
        p.add_argument("--plot", default=None, metavar="OUT.png",
                       help="map of the plan in lon/lat: coastlines, the radar field (from radar files), each "
                            "forecast set with its valid time, corridor, route coloured by the weather it "
                            "meets, ETAs at the turn points (png, pdf or svg)")
    add_html_option(p)
    add_export_options(p)


def write_json(flag: str, path: str, doc: Any, indent: int | None = None) -> None:
    """A --json output through a temporary file (wxavoid.spec.files); an unwritable path names the flag."""
    import json

    from wxavoid.spec.files import atomic_write_text

    _drawn(flag, path, lambda: atomic_write_text(path, json.dumps(doc, indent=indent) + "\n"))


def _drawn(flag: str, path: str, draw: Callable[[], Any]) -> None:
    """Run one writer; an unwritable path or a picture that cannot be drawn names the flag."""
    try:
        draw()
    except OSError as exc:
        raise WxaError("unwritable_output", flag, f"{path}: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise WxaError("bad_argument", flag, str(exc)) from None


def write_plan_outputs(a: argparse.Namespace, res: dict[str, Any], doc: Any,
                       scan_paths: Sequence[str] = ()) -> None:
    """Every output asked for of one plan (`res` of wxavoid.plan for the scenario `doc` it planned)."""
    if getattr(a, "geojson", None):
        from wxavoid.spec.ingest.geojson import dump, route_geojson

        _drawn("--geojson", a.geojson, lambda: dump(route_geojson(res, doc), a.geojson))
    if not (getattr(a, "plot", None) or getattr(a, "html", None) or requested(a)):
        return
    from wxavoid.spec.export.route_files import ExportRoute
    from wxavoid.spec.export.view import plan_view

    view = plan_view(res, doc)
    field = radar_field_for(a, view, scan_paths) if (a.plot or getattr(a, "html", None)) else None
    if a.plot:
        from wxavoid.spec.draw.maps import plan_map

        _drawn("--plot", a.plot, lambda: plan_map(a.plot, view, field))
    write_html_for(a, view, field)
    write_exports(a, lambda: ExportRoute.from_plan_view(view))


def write_run_outputs(a: argparse.Namespace, run: Any, start: datetime | None, title: str) -> list[str]:
    """Every output asked for of one closed-loop run (wxavoid.spec.sim.loop.SimResult); the lines to print."""
    lines = []
    if getattr(a, "plot", None):
        from wxavoid.spec.draw.runs import run_figure

        _drawn("--plot", a.plot, lambda: run_figure(a.plot, run, start=start, title=title))
        lines.append(f"picture          {a.plot}")
    if getattr(a, "gif", None):
        from wxavoid.spec.draw.runs import run_animation

        _drawn("--gif", a.gif, lambda: run_animation(a.gif, run, start=start, title=title))
        lines.append(f"animation        {a.gif}")
    if getattr(a, "html", None) or requested(a):
        from wxavoid.spec.export.run_view import flown_track, run_view

        if run.scenario.frame != "geo":
            flag = "--html" if getattr(a, "html", None) else requested(a)[0]
            raise WxaError("bad_argument", flag, f"scenario.frame: maps and exports need lon/lat (geo), "
                                                 f"got {run.scenario.frame!r}")
        view, track = run_view(run, start), flown_track(run)
        write_html_for(a, view, None, flown=track)
        write_exports(a, lambda: _run_route(view, track, title))
    return lines


def _run_route(view: Any, track: Any, name: str) -> Any:
    import dataclasses

    from wxavoid.spec.export.route_files import ExportRoute

    return dataclasses.replace(ExportRoute.from_plan_view(view, track=track), name=name)
