"""§4.6 / §4.7 table: N_intent vs weather time, without and with forecasts
(prints the table; not a test).

    .venv/bin/python -m studies.table_4_6 [--engine c] [--layouts 20]

Rows: the thesis-like layout examples/sim_4_6_cells.json, then the mean over
seeded layouts of the same generator (tests/support/layouts.py: layout(100..))."""

from __future__ import annotations

import argparse
import copy
import json
import sys
from pathlib import Path

import numpy as np

from wxavoid.pywrap import simulate
from wxavoid.spec.sim.scenario import parse_sim_scenario

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "sim_4_6_cells.json"


def row(doc: dict, forecast: bool, n: int, engine: str) -> dict:
    d = copy.deepcopy(doc)
    d["sim"] = {**d.get("sim", {}), "forecast": forecast, "n_intent": n}
    return simulate(parse_sim_scenario(d), engine=engine).summary


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--engine", choices=("c", "python"), default="c")
    ap.add_argument("--layouts", type=int, default=20)
    a = ap.parse_args(argv)
    doc = json.loads(EXAMPLE.read_text())
    print(f"{EXAMPLE.name}, sensor truth, engine {a.engine}")
    print("N_intent | T_intent (reported ahead, mean) | forecast off: weather s, entries, max corr. km "
          "| forecast on: weather s, entries, max corr. km")
    for n in (1, 2, 3, 4):
        off, on = row(doc, False, n, a.engine), row(doc, True, n, a.engine)
        ahead = [e["reported_ahead_s"] for e in off["intent"] if e["frozen_at_s"] > 0.0]
        print(f"{n:8d} | {np.mean(ahead) / 60.0:6.2f} min"
              f" | {off['time_in_weather_s']:7.0f} {off['cell_entries']:3d} {off['max_corridor_violation_m'] / 1e3:6.1f}"
              f" | {on['time_in_weather_s']:7.0f} {on['cell_entries']:3d} {on['max_corridor_violation_m'] / 1e3:6.1f}")
    from tests.support.layouts import layout

    off = np.array([[row(layout(s), False, n, a.engine)["time_in_weather_s"] for n in (1, 2, 3, 4)]
                    for s in range(100, 100 + a.layouts)])
    on = np.array([[row(layout(s), True, n, a.engine)["time_in_weather_s"] for n in (1, 2, 3, 4)]
                   for s in range(100, 100 + a.layouts)])
    print(f"mean over {a.layouts} layouts (seeds 100..{99 + a.layouts}), weather time s:")
    print("  forecast off: " + "  ".join(f"N={n}: {v:6.1f}" for n, v in zip((1, 2, 3, 4), off.mean(axis=0))))
    print("  forecast on:  " + "  ".join(f"N={n}: {v:6.1f}" for n, v in zip((1, 2, 3, 4), on.mean(axis=0))))
    mono = np.mean(np.all(np.diff(off, axis=1) >= 0.0, axis=1))
    print(f"  layouts where weather time never decreases with N (forecast off): {100.0 * mono:.0f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
