"""`wxavoid fly`: fly planned turn points with a JSBSim aircraft.

    wxavoid fly PLAN_OR_SIM.json [--aircraft c172x|c172p] [--scenario SIM.json] [--engine c|python]
                [--plot FIG.png] [--json OUT.json]

Input: a plan scenario (planned, then flown), a sim scenario (flown in closed
loop, then its waypoints by JSBSim) or a `wxavoid simulate --json` result
(with --scenario, the sim scenario it came from, for the weather). Prints the
turn check on paper (wxavoid.spec.sim.turns) at the scenario speed and at the aircraft's,
and the flight's cross-track error, bank, cells and corridor. Bad input: one
line on stderr, exit status 2."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def _report(m: dict[str, Any], turn_lines: list[str]) -> str:
    lines = turn_lines + [
        f"flown            {m['fly_time_s'] / 60.0:.1f} min at {m['fly_speed_kt']:.0f} kt"
        f"{'' if m['fly_finished'] else ' (TIMED OUT before the end of the route)'}",
        f"cross-track      max {m['fly_max_xte_m']:.0f} m, RMS {m['fly_rms_xte_m']:.1f} m",
        f"bank             max {m['fly_max_bank_deg']:.1f}°",
        f"cells            flown: {m['fly_cell_entries']} entries, {m['fly_time_in_weather_s']:.0f} s in weather; "
        f"plan: {m['plan_cell_entries']} entries",
        f"corridor         max violation flown {m['fly_max_corridor_violation_m']:.0f} m, plan "
        f"{m['plan_max_corridor_violation_m']:.0f} m: "
        f"{'WORSE than the plan by %.0f m' % m['fly_extra_corridor_violation_m'] if m['fly_worse_corridor'] else 'no worse than the plan'}",
    ]
    return "\n".join(lines)


def _fly(a: argparse.Namespace) -> int:
    from wxavoid.spec.core.errors import WxaError
    from wxavoid.spec.sim.flight import AIRCRAFT, KT
    from wxavoid.spec.sim.flight_metrics import fly_context
    from wxavoid.pywrap.flight_routes import route_context
    from wxavoid.spec.sim.turns import check_turns
    from wxavoid.spec.core.json_text import loads

    try:
        doc = loads(Path(a.input).read_text(), a.input)
        scn_doc = loads(Path(a.scenario).read_text(), a.scenario) if a.scenario else None
        ctx = route_context(doc, Path(a.input).parent, scn_doc, a.engine)
        ac = AIRCRAFT[a.aircraft]
        turns = [check_turns(ctx.scenario_speed_mps, 25.0, ctx.spacing_m).text() + "  [scenario speed]",
                 check_turns(ac.cruise_kt * KT, 25.0, ctx.spacing_m).text() + f"  [{ac.model} cruise]"]
        flight, m = fly_context(ctx, a.aircraft)
    except OSError as exc:
        print(f"wxavoid: {exc.filename}: {exc.strerror}", file=sys.stderr)
        return 2
    except WxaError as exc:
        print(f"wxavoid: {exc.code}: {exc}", file=sys.stderr)
        return 2
    except (ValueError, KeyError) as exc:
        print(f"wxavoid: bad_input: {exc}", file=sys.stderr)
        return 2
    print(_report(m, turns))
    if a.json:
        from wxavoid.pywrap.cli.outputs import write_json

        try:
            write_json("--json", a.json, {**m, "turn_check": turns}, indent=1)
        except WxaError as exc:
            print(f"wxavoid: {exc.code}: {exc}", file=sys.stderr)
            return 2
        print(f"metrics          {a.json}")
    if a.plot:
        from wxavoid.spec.draw.charts import plot_flight

        print(f"picture          {plot_flight(ctx, flight, a.plot)}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `fly` subcommand."""
    from wxavoid.spec.sim.flight import AIRCRAFT

    p = sub.add_parser("fly", help="fly a plan or a closed-loop run's waypoints with a JSBSim aircraft")
    p.add_argument("input", help="plan scenario, sim scenario or `simulate --json` result")
    p.add_argument("--aircraft", choices=sorted(AIRCRAFT), default="c172x")
    p.add_argument("--scenario", default=None, metavar="SIM.json", help="for a sim result: its scenario (weather)")
    p.add_argument("--engine", choices=("c", "python"), default="c", help="planner engine (plan/sim inputs)")
    p.add_argument("--plot", default=None, metavar="FIG.png")
    p.add_argument("--json", default=None, metavar="OUT.json")
    p.set_defaults(func=_fly)
