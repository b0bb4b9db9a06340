"""§4.11 operational test case: the campaign (prints the counts; not a test).

Leg [9.2, 47.5] -> [12.0, 50.0] at 180 kt; a circular cell of radius 27.15 km
moving at 50 km/h in a random direction, placed so that its centre is at
p = [10.6, 48.6] when the aircraft, flying the direct leg, passes abeam p.

    .venv/bin/python -m studies.campaign_4_11 [--runs 100] [--seed 411] [--engine c] [--sensor truth]
    .venv/bin/python -m studies.campaign_4_11 --table     # markdown: every sensor x forecast on/off
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

import numpy as np

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.core.params import DEFAULT_SPEC, KT_TO_MPS
from wxavoid.spec.sim.sensors import SENSORS

SOURCE = (9.2, 47.5)
TARGET = (12.0, 50.0)
MEET = (10.6, 48.6)
SPEED_KT = 180.0
RADIUS_KM = 27.1515
CELL_SPEED_KMH = 50.0


def meet_time_s() -> float:
    """When the aircraft on the direct leg passes abeam p (along-track distance / v)."""
    aeqd = Aeqd.at_midpoint(SOURCE, TARGET, DEFAULT_SPEC.earth_radius_m)
    leg = LegFrame.between(aeqd.forward(*SOURCE), aeqd.forward(*TARGET))
    return leg.to_leg(*aeqd.forward(*MEET))[1] / (SPEED_KT * KT_TO_MPS)


def scenario(towards_deg: float, sensor: str = "truth", forecast: bool = True, n_intent: int = 1) -> dict[str, Any]:
    """The §4.11 scenario with the cell moving towards `towards_deg` (clockwise from north)."""
    a = math.radians(towards_deg)
    return {
        "name": f"thesis §4.11, cell moving towards {towards_deg:.1f}°",
        "source": list(SOURCE), "target": list(TARGET), "speed_kt": SPEED_KT,
        "weather": [{
            "name": "cell",
            "circle": {"centre": list(MEET), "radius_km": RADIUS_KM, "vertices": 24},
            "velocity_kmh": [CELL_SPEED_KMH * math.sin(a), CELL_SPEED_KMH * math.cos(a)],
            "at_s": meet_time_s(),
        }],
        "sim": {"sensor": sensor, "forecast": forecast, "n_intent": n_intent},
    }


def directions(runs: int, seed: int) -> list[float]:
    return [float(x) for x in np.random.default_rng(seed).uniform(0.0, 360.0, runs)]


def campaign(runs: int = 100, seed: int = 411, engine: str = "c", sensor: str = "truth",
             forecast: bool = True, progress: bool = False) -> list[dict[str, Any]]:
    from wxavoid.pywrap import simulate
    from wxavoid.spec.sim.scenario import parse_sim_scenario

    out = []
    for i, deg in enumerate(directions(runs, seed)):
        s = simulate(parse_sim_scenario(scenario(deg, sensor, forecast)), engine=engine).summary
        out.append({"towards_deg": deg, "entries": s["cell_entries"], "time_in_weather_s": s["time_in_weather_s"],
                    "path_ratio": s["path_ratio"], "status": s["status"]})
        if progress:
            print(f"\r  {'on ' if forecast else 'off'} {i + 1}/{runs}", end="", file=sys.stderr)
    if progress:
        print(file=sys.stderr)
    return out


def totals(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """A campaign's counts: runs with an entry, entries, time in weather (all runs), mean path ratio."""
    return {"hit": sum(r["entries"] > 0 for r in rows), "runs": len(rows), "entries": sum(r["entries"] for r in rows),
            "time_in_weather_s": sum(r["time_in_weather_s"] for r in rows),
            "path_ratio": sum(r["path_ratio"] for r in rows) / len(rows),
            "not_arrived": sum(r["status"] != "arrived" for r in rows)}


TABLE_HEAD = ("| sensor | forecast | runs with an entry | entries | time in weather (s, all runs) | mean path ratio |\n"
              "| --- | --- | --- | --- | --- | --- |")


def table_row(sensor: str, forecast: bool, t: dict[str, Any]) -> str:
    return (f"| {sensor} | {'on' if forecast else 'off'} | {t['hit']}/{t['runs']} | {t['entries']} | "
            f"{t['time_in_weather_s']:.0f} | {t['path_ratio']:.4f} |")


def table(runs: int, seed: int, engine: str) -> None:
    """Print the markdown table, every sensor x forecast on/off, one row as soon as it is flown."""
    print(f"§4.11 campaign: {runs} directions (seed {seed}), engine {engine}\n")
    print(TABLE_HEAD, flush=True)
    for sensor in ("truth", "ground", "radar", "radar+ground"):
        for fc in (True, False):
            rows = campaign(runs, seed, engine, sensor, fc, progress=sys.stderr.isatty())
            print(table_row(sensor, fc, totals(rows)), flush=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--seed", type=int, default=411)
    ap.add_argument("--engine", choices=("c", "python"), default="c")
    ap.add_argument("--sensor", choices=SENSORS, default="truth")
    ap.add_argument("--table", action="store_true", help="every sensor, forecast on and off, as a markdown table")
    a = ap.parse_args(argv)
    if a.table:
        table(a.runs, a.seed, a.engine)
        return 0
    print(f"§4.11 campaign: {a.runs} directions (seed {a.seed}), sensor {a.sensor}, engine {a.engine}, "
          f"cell meets the direct leg at {MEET} at t = {meet_time_s():.0f} s")
    for fc in (True, False):
        rows = campaign(a.runs, a.seed, a.engine, a.sensor, fc, progress=sys.stderr.isatty())
        t = totals(rows)
        print(f"forecast {'on ' if fc else 'off'}: runs with a cell entry {t['hit']}/{t['runs']}, "
              f"entries {t['entries']}, time in weather {t['time_in_weather_s']:.0f} s in all, "
              f"mean path ratio {t['path_ratio']:.4f}, not arrived {t['not_arrived']}")
        hit = [r for r in rows if r["entries"] > 0]
        if hit:
            print("   directions entered: " + ", ".join(f"{r['towards_deg']:.1f}°" for r in hit))
    return 0


if __name__ == "__main__":
    sys.exit(main())
