"""Campaign scaling (a benchmark, not a test): runs/s of the §4.11 campaign
in-process (--workers 1) and on a Dask LocalCluster of 1 and 2 processes.

    .venv/bin/python -m studies.campaign_scaling [--runs 200] [--out build/campaign_scaling.json]

Two figures per executor: runs/s over the whole call (cluster start-up
included) and in steady state (first to last finished record). The machine
is shared; repeat and compare with care."""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from wxavoid.spec.sim.campaign import load_campaign
from wxavoid.pywrap.campaign_exec import execute, on_dask

CAMPAIGN = Path(__file__).resolve().parents[1] / "examples" / "campaigns" / "thesis_4_11.toml"
EXECUTORS = (("in-process", 1, False), ("LocalCluster, 1 process", 1, True), ("LocalCluster, 2 processes", 2, True))


def measure(runs: list[dict], workers: int, dask: bool) -> dict[str, float]:
    stamps: list[float] = []
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        if dask:                       # execute() runs workers == 1 in-process, so call the Dask path itself
            out = Path(d) / "r.jsonl"
            with out.open("w") as fh:
                for rec in on_dask(runs, workers, None):
                    fh.write(json.dumps(rec) + "\n")
                    stamps.append(time.perf_counter())
        else:
            execute(runs, Path(d) / "r.jsonl", workers=1, quiet=True,
                    on_record=lambda r: stamps.append(time.perf_counter()))
        wall = time.perf_counter() - t0
    steady = (len(stamps) - 1) / (stamps[-1] - stamps[0]) if len(stamps) > 1 else float("nan")
    return {"runs": len(runs), "wall_s": wall, "runs_per_s": len(runs) / wall, "steady_runs_per_s": steady}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--out", default="build/campaign_scaling.json")
    a = ap.parse_args(argv)
    runs = load_campaign(CAMPAIGN).runs()[: a.runs]
    rows = {}
    print(f"{'executor':28s} {'runs':>5s} {'wall s':>8s} {'runs/s':>8s} {'steady runs/s':>14s}")
    for name, workers, dask in EXECUTORS:
        r = rows[name] = measure(runs, workers, dask)
        print(f"{name:28s} {r['runs']:5d} {r['wall_s']:8.1f} {r['runs_per_s']:8.2f} {r['steady_runs_per_s']:14.2f}")
        sys.stdout.flush()
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
