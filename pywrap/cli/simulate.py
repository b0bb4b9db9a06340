"""`wxavoid simulate`: fly one scenario in closed loop.

    wxavoid simulate SCENARIO.json [--algorithm astar|rrt-astar|nlp|dql] [--engine c|python] [--sensor radar|ground|truth|radar+ground]
                     [--forecast on|off] [--intent N] [--plot OUT.png] [--json OUT.json]

Prints the run's metrics; --json writes them all (intent log, entries, flown
waypoints), --plot the picture. Bad input: one line on stderr, exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from spec.planners.registry import ALGORITHMS
from spec.core.errors import WxaError
from spec.sim.sensors import SENSORS

LONG_RUN_STEPS = 400     # a progress bar is shown for runs longer than this


class ProgressBar:
    """A one-line bar on stderr, redrawn at most every 0.1 s."""

    def __init__(self, stream: Any = sys.stderr, width: int = 40) -> None:
        self.stream, self.width, self.last = stream, width, 0.0

    def __call__(self, frac: float) -> None:
        now = time.monotonic()
        if now - self.last < 0.1 and frac < 1.0:
            return
        self.last = now
        n = int(round(frac * self.width))
        self.stream.write(f"\rsimulating [{'#' * n}{'.' * (self.width - n)}] {100.0 * frac:5.1f}%")
        self.stream.flush()

    def close(self) -> None:
        self.stream.write("\n")
        self.stream.flush()


def _report(s: dict[str, Any]) -> str:
    pt = s["plan_time_s"]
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
        f"planning         {s['plans']} calls, mean {pt['mean'] * 1000.0:.2f} ms, max {pt['max'] * 1000.0:.2f} ms",
    ]
    ahead = [e["reported_ahead_s"] for e in s["intent"] if e["frozen_at_s"] > 0.0]
    if ahead:
        lines.append(f"intent           {len(s['intent'])} waypoints frozen, reported "
                     f"{min(ahead) / 60.0:.1f}–{max(ahead) / 60.0:.1f} min ahead")
    if s["blind_waypoints"] is not None:
        lines.append(f"radar            {s['blind_waypoints']} plans froze a waypoint outside the radar's view")
    return "\n".join(lines)


def _simulate(a: argparse.Namespace) -> int:
    from pywrap import simulate
    from spec.sim.loop import default_step, leg_grid
    from spec.sim.scenario import load_sim_scenario

    try:
        scn = load_sim_scenario(a.scenario)
        scn = scn.with_config(sensor=a.sensor, n_intent=a.intent, step_s=a.step, gain_k=a.gain,
                              forecast=None if a.forecast is None else a.forecast == "on")
        bar = None
        if a.progress or (a.progress is None and sys.stderr.isatty()):
            grid = leg_grid(scn)
            step = scn.config.step_s or default_step(grid, scn.speed_mps)
            est = grid["spacing_m"] * (grid["n"] - 1) / (scn.speed_mps * step)
            if a.progress or est > LONG_RUN_STEPS:
                bar = ProgressBar()
        res = simulate(scn, engine=a.engine, progress=bar, algorithm=a.algorithm)
        if bar is not None:
            bar(1.0)
            bar.close()
    except OSError as exc:
        print(f"wxavoid: {a.scenario}: {exc.strerror}", file=sys.stderr)
        return 2
    except WxaError as exc:
        print(f"wxavoid: {exc.code}: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"wxavoid: bad_scenario: {exc}", file=sys.stderr)
        return 2
    print(_report(res.summary))
    if a.json:
        Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        Path(a.json).write_text(json.dumps(res.summary, indent=1) + "\n")
        print(f"metrics          {a.json}")
    if a.plot:
        from spec.sim.plot import plot_run

        print(f"picture          {plot_run(res, a.plot)}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `simulate` subcommand."""
    p = sub.add_parser("simulate", help="fly a scenario in closed loop and report metrics")
    p.add_argument("scenario", help="simulate scenario JSON file")
    p.add_argument("--engine", choices=("c", "python"), default="c", help="engine of A* (and of the forecast)")
    p.add_argument("--algorithm", choices=ALGORITHMS, default="astar", help="planner (non-A* planners are Python only)")
    p.add_argument("--sensor", choices=SENSORS, default=None, help="weather source (default: the scenario's sim.sensor)")
    p.add_argument("--forecast", choices=("on", "off"), default=None)
    p.add_argument("--intent", type=int, default=None, metavar="N", help="N_intent frozen waypoints")
    p.add_argument("--step", type=float, default=None, metavar="T", help="guidance step, s")
    p.add_argument("--gain", type=float, default=None, metavar="K", help="pure-pursuit gain K > 2")
    p.add_argument("--plot", default=None, metavar="OUT.png")
    p.add_argument("--json", default=None, metavar="OUT.json")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                   help="progress bar on stderr (default: on long runs, when stderr is a terminal)")
    p.set_defaults(func=_simulate)
