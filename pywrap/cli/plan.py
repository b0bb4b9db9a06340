"""`wxavoid plan`: plan one scenario.

    wxavoid plan SCENARIO.json [--algorithm astar|rrt-astar|nlp|dql] [--engine c|python]
                 [--spec default|small] [--waypoints] [--timings] [--quiet]
                 [--kml FILE] [--gpx FILE] [--waypoints-csv FILE] [--waypoints-json FILE]

Prints the result JSON (with `warnings` and `provenance`; the same bytes on every
run unless --timings) or, with --waypoints, one turn point per line. One stderr
line per warning. Bad input or a missing file: the error JSON on stdout, one line
on stderr, exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from wxavoid.pywrap.cli.weather import add_plan_options, plan_from_scans, plan_with_weather, write_route
from wxavoid.pywrap.cli.progress import bar, enabled, finish, print_error, print_warnings
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import SPECS


def _read(name: str) -> dict[str, Any]:
    """The scenario argument: a path, or '-' for a JSON document on stdin."""
    from wxavoid.pywrap.api import load_document

    if name != "-":
        return load_document(name)[0]
    from wxavoid.spec.core.json_text import loads

    return loads(sys.stdin.read(), "-")


def _run(a: argparse.Namespace, scenario: Any) -> dict[str, Any]:
    """wxavoid.pywrap.plan, with a bar over the NLP's planning steps (the one planner that takes seconds),
    fed by the planner's own progress hook."""
    import wxavoid.pywrap

    if a.algorithm != "nlp":
        return wxavoid.pywrap.plan(scenario, engine=a.engine, spec=a.spec, algorithm=a.algorithm, with_provenance=True,
                           policy=a.policy)

    with bar("nlp: planning steps", show=enabled(a.quiet), unit="step") as b:
        def step(done: int, most: int) -> None:
            b.total = most
            b.update(done - b.n)

        res = wxavoid.pywrap.plan(scenario, engine=a.engine, spec=a.spec, algorithm=a.algorithm, with_provenance=True,
                          policy=a.policy, progress=step)
        finish(b)
    return res


def _print_waypoints(res: dict[str, Any], frame: str) -> None:
    g, pv = res["grid"], res["provenance"]
    who = f"{pv['engine']} engine" if pv["algorithm"] == "astar" else pv["algorithm"]
    print(f"# {who}: grid {g['n']}x{g['n']}, spacing {g['spacing_m'] / 1000.0:.3f} km, "
          f"cost {res['cost']:.1f}, through weather: {res['through_weather']}, expanded {res['expanded']}")
    print(f"# {pv['package']} {pv['version']}, spec {pv['spec']} ({pv['spec_digest']}), algorithm {pv['algorithm']}")
    print(f"# waypoint: {'x_m, y_m' if frame == 'local_m' else 'lon_deg, lat_deg'}")
    for i, (x, y) in enumerate(res["waypoints"]):
        print(f"{i:2d}: {x:.6f}, {y:.6f}")


def _plan(a: argparse.Namespace) -> int:
    try:
        if a.scans and a.weather:
            raise WxaError("bad_argument", "--scans", "give --scans or --weather, not both")
        t0 = time.perf_counter()
        if a.scans:
            res, scenario = plan_from_scans(a, _read(a.scenario), lambda doc: _run(a, doc))
        elif a.weather:
            res, scenario = plan_with_weather(a, _read(a.scenario), lambda doc: _run(a, doc))
        else:
            scenario = _read(a.scenario)
            res = _run(a, scenario)
        elapsed = time.perf_counter() - t0
    except WxaError as exc:
        return print_error(exc.code, str(exc))
    print_warnings(res["warnings"], a.quiet)
    try:
        write_route(a, res, scenario)
    except WxaError as exc:       # an export that cannot be made or written: the flag named
        return print_error(exc.code, str(exc))
    if a.timings:
        res["timings"] = {"plan_s": elapsed}
    if a.waypoints:
        _print_waypoints(res, str(scenario.get("frame", "geo")))
    else:
        print(json.dumps(res))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `plan` subcommand."""
    from wxavoid.spec.planners.registry import ALGORITHMS

    p = sub.add_parser("plan", help="plan one scenario", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", help="scenario JSON file, or - for stdin")
    p.add_argument("--policy", default=None, metavar="FILE.npz",
                   help="DQL policy (wxavoid train-dql --out); default: the shipped one (algorithm dql only)")
    p.add_argument("--algorithm", choices=ALGORITHMS, default="astar",
                   help="planner (default astar); all but astar run in Python (--engine applies to astar)")
    p.add_argument("--engine", choices=("c", "python"), default="c",
                   help="engine of A*: the generated C core (default) or the Python reference; bit-identical")
    p.add_argument("--spec", choices=sorted(SPECS), default="default",
                   help="planner spec, i.e. the size limits (default: default; see README 'Limits')")
    p.add_argument("--waypoints", action="store_true", help="print the turn points instead of JSON")
    p.add_argument("--timings", action="store_true", help="add the wall-clock planning time (timings.plan_s)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no warning lines on stderr")
    add_plan_options(p)
    p.set_defaults(func=_plan)
