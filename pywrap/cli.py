"""wxavoid command line.

    wxavoid plan SCENARIO.json [--algorithm astar|rrt-astar|nlp|dql] [--engine c|python]
                 [--spec default|small] [--waypoints]

Prints the result JSON (or, with --waypoints, one turn point per line). Bad
input: the error JSON on stdout, one line on stderr, exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from pywrap.cli_weather import add_plan_options, apply_weather, write_route
from spec.errors import WxaError
from spec.params import SPECS


def _plan(a: argparse.Namespace) -> int:
    import pywrap

    try:
        text = Path(a.scenario).read_text() if a.scenario != "-" else sys.stdin.read()
    except OSError as exc:
        print(f"wxavoid: {a.scenario}: {exc.strerror}", file=sys.stderr)
        return 2
    try:
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise WxaError("bad_json", a.scenario, f"line {exc.lineno} column {exc.colno}: {exc.msg}") from None
        doc = apply_weather(doc, a.weather)
        if a.algorithm == "astar":
            res = pywrap.plan(doc, engine=a.engine, spec=a.spec)
        else:                                   # the other planners exist in Python only
            from spec.planners import plan as plan_with

            res = plan_with(doc, a.algorithm, SPECS[a.spec])
    except WxaError as exc:
        print(json.dumps({"status": exc.code, "message": str(exc)}))
        print(f"wxavoid: {exc.code}: {exc}", file=sys.stderr)
        return 2
    write_route(a, res, doc)
    if a.waypoints:
        frame = "x_m, y_m" if doc.get("frame") == "local_m" else "lon_deg, lat_deg"
        g = res["grid"]
        who = f"{a.engine} engine" if a.algorithm == "astar" else a.algorithm
        print(f"# {who}: grid {g['n']}x{g['n']}, spacing {g['spacing_m'] / 1000.0:.3f} km, "
              f"cost {res['cost']:.1f}, through weather: {res['through_weather']}, expanded {res['expanded']}")
        print(f"# waypoint: {frame}")
        for i, (x, y) in enumerate(res["waypoints"]):
            print(f"{i:2d}: {x:.6f}, {y:.6f}")
    else:
        print(json.dumps(res))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `plan` subcommand."""
    from spec.planners import ALGORITHMS

    p = sub.add_parser("plan", help="plan one scenario")
    p.add_argument("scenario", help="scenario JSON file, or - for stdin")
    p.add_argument("--algorithm", choices=ALGORITHMS, default="astar",
                   help="planner; all but astar run in Python (--engine applies to astar)")
    p.add_argument("--engine", choices=("c", "python"), default="c")
    p.add_argument("--spec", choices=sorted(SPECS), default="default")
    p.add_argument("--waypoints", action="store_true", help="print the turn points instead of JSON")
    add_plan_options(p)
    p.set_defaults(func=_plan)


# Each subcommand module exposes register(sub) and sets `func` on its parser.
SUBCOMMAND_MODULES: tuple[str, ...] = ("pywrap.cli", "pywrap.cli_planners", "pywrap.cli_simulate",
                                         "pywrap.cli_weather")


def main(argv: list[str] | None = None) -> int:
    import importlib

    ap = argparse.ArgumentParser(prog="wxavoid", description="weather-avoidance planner")
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(name).register(sub)
    a = ap.parse_args(argv)
    return int(a.func(a))


if __name__ == "__main__":
    sys.exit(main())
