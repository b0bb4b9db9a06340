"""`wxavoid simulate`: fly one scenario in closed loop.

    wxavoid simulate SCENARIO.json [--algorithm astar|rrt-astar|nlp|dql] [--engine c|python] [--sensor radar|ground|truth|radar+ground]
                     [--forecast on|off] [--intent N] [--plot OUT.png] [--json OUT.json]
                     [--kml FILE] [--gpx FILE] [--waypoints-csv FILE] [--waypoints-json FILE]

Prints the run's metrics; --json writes them all (intent log, entries, flown
waypoints, the trajectory, warnings, provenance; wall-clock times only with
--timings), --plot the picture. A plan scenario (no weather, weather_xml or sim)
is flown with its first weather set as static weather, with a warning. Bad
input: one line on stderr, exit status 2."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from wxavoid.pywrap.cli.outputs import add_output_options, write_json, write_run_outputs
from wxavoid.pywrap.cli.progress import bar, finish, print_error, print_warnings
from wxavoid.pywrap.cli.argtypes import number, positive
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.planners.registry import ALGORITHMS
from wxavoid.spec.sim.scenario import SimScenario
from wxavoid.spec.sim.sensors import SENSORS

LONG_RUN_STEPS = 400     # by default, a progress bar is shown for runs longer than this (on a terminal)


def _report(s: dict[str, Any], timings: bool) -> str:
    lines = [
        f"status           {s['status']}  (engine {s['engine']}, sensor {s['sensor']}, "
        f"forecast {'on' if s['forecast'] else 'off'}, N_intent {s['n_intent']}, T = {s['step_s']:.1f} s)",
        f"flight time      {s['flight_time_s'] / 60.0:.1f} min",
        f"in weather       {s['time_in_weather_s']:.0f} s, {s['distance_in_weather_m'] / 1000.0:.2f} km, "
        f"{s['cell_entries']} cell entries",
        f"corridor         max violation {s['max_corridor_violation_m'] / 1000.0:.2f} km, "
        f"integrated {s['corridor_violation_m2'] / 1.0e6:.1f} km²",
        f"path             {s['path_length_m'] / 1000.0:.1f} km = {s['path_ratio']:.4f} × direct "
        f"({s['direct_leg_m'] / 1000.0:.1f} km), {s['heading_changes']} heading changes, "
        f"track within {s['max_track_error_m'] / 1000.0:.2f} km of the plan",
        f"planning         {s['plans']} calls" + (
            f", mean {s['plan_time_s']['mean'] * 1000.0:.2f} ms, max {s['plan_time_s']['max'] * 1000.0:.2f} ms"
            if timings else ""),
    ]
    ahead = [e["reported_ahead_s"] for e in s["intent"] if e["frozen_at_s"] > 0.0]
    if ahead:
        lines.append(f"intent           {len(s['intent'])} waypoints frozen, reported "
                     f"{min(ahead) / 60.0:.1f}–{max(ahead) / 60.0:.1f} min ahead")
    if s["blind_waypoints"] is not None:
        lines.append(f"radar            {s['blind_waypoints']} plans froze a waypoint outside the radar's view")
    return "\n".join(lines)


def _show_bar(a: argparse.Namespace, scn: SimScenario) -> bool:
    """--progress/--no-progress win; --quiet or a non-terminal stderr: none; else on long runs."""
    from wxavoid.spec.sim.loop import default_step, leg_grid

    if a.progress is not None or a.quiet or not sys.stderr.isatty():
        return bool(a.progress)
    grid = leg_grid(scn)
    step = scn.config.step_s or default_step(grid, scn.speed_mps)
    return grid["spacing_m"] * (grid["n"] - 1) / (scn.speed_mps * step) > LONG_RUN_STEPS


def _fly(a: argparse.Namespace) -> Any:
    """Load, configure and fly the scenario (with its progress bar); the SimResult."""
    from wxavoid.pywrap.api import load_sim, simulate

    scn, warns = load_sim(a.scenario)
    scn = scn.with_config(sensor=a.sensor, n_intent=a.intent, step_s=a.step, gain_k=a.gain,
                          forecast=None if a.forecast is None else a.forecast == "on")
    with bar("simulating", total=100.0, show=_show_bar(a, scn), unit="%") as b:
        def progress(frac: float) -> None:
            b.update(100.0 * frac - b.n)

        res = simulate(scn, engine=a.engine, progress=progress, algorithm=a.algorithm, policy=a.policy)
        finish(b)
    res.summary["warnings"] = warns
    return res


def _simulate(a: argparse.Namespace) -> int:
    from wxavoid.pywrap.api import simulation_json

    try:
        res = _fly(a)
    except WxaError as exc:
        return print_error(exc.code, str(exc), as_json=False)
    except ValueError as exc:
        return print_error("bad_scenario", str(exc), as_json=False)
    print_warnings(res.summary["warnings"], a.quiet)
    print(_report(res.summary, a.timings))
    try:
        if a.json:
            write_json("--json", a.json, simulation_json(res, timings=a.timings), indent=1)
            print(f"metrics          {a.json}")
        for line in write_run_outputs(a, res, None, res.scenario.name or "simulated run"):
            print(line)
    except WxaError as exc:
        return print_error(exc.code, str(exc), as_json=False)
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `simulate` subcommand."""
    p = sub.add_parser("simulate", help="fly a scenario in closed loop and report metrics", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", help="simulate scenario JSON file (examples/sim_*.json)")
    p.add_argument("--engine", choices=("c", "python"), default="c", help="engine of A* (and of the forecast)")
    p.add_argument("--policy", default=None, metavar="FILE.npz",
                   help="DQL policy (wxavoid train-dql --out); default: the shipped one (algorithm dql only)")
    p.add_argument("--algorithm", choices=ALGORITHMS, default="astar", help="planner (non-A* planners are Python only)")
    p.add_argument("--sensor", choices=SENSORS, default=None, help="weather source (default: the scenario's sim.sensor)")
    p.add_argument("--forecast", choices=("on", "off"), default=None,
                   help="plan on forecasts of the moving cells (default: the scenario's sim.forecast)")
    p.add_argument("--intent", type=int, default=None, metavar="N", help="N_intent frozen waypoints")
    p.add_argument("--step", type=positive("s"), default=None, metavar="T", help="guidance step, s")
    p.add_argument("--gain", type=number("pure-pursuit gain, > 2"), default=None, metavar="K", help="pure-pursuit gain K > 2")
    p.add_argument("--json", default=None, metavar="OUT.json",
                   help="write the metrics, trajectory, intent log and provenance as JSON")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                   help="progress bar on stderr (default: on long runs, when stderr is a terminal)")
    p.add_argument("--timings", action="store_true",
                   help="report and write the wall-clock planning times (plan_time_s); off: deterministic output")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no warning lines on stderr")
    add_output_options(p, run=True)          # --plot, --gif, --html, --kml, --gpx, --waypoints-csv/-json
    p.set_defaults(func=_simulate)
