"""`wxavoid campaign`: many closed-loop runs from a TOML campaign file.

    wxavoid campaign CAMPAIGN.toml [--workers N | --scheduler ADDRESS] [--out RESULTS.parquet|.csv|.jsonl]
                     [--resume | --force] [--limit K] [--plot FIG.png] [--quiet]

`--workers 1` runs in this process; N > 1 on a Dask LocalCluster of N
processes; `--scheduler` on a running Dask cluster (see wxavoid.pywrap.campaign_exec for
Slurm/PBS). Records are journalled as they finish; `--resume` skips run ids
already there; a journal that holds records is never overwritten without
`--force`; `--limit K` stops after K new runs. Bad input: one line on
stderr, exit status 2."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path


def _campaign(a: argparse.Namespace) -> int:
    from wxavoid.spec.sim.campaign import load_campaign
    from wxavoid.pywrap.campaign_exec import execute, journal_path
    from wxavoid.spec.draw.charts import plot_campaign
    from wxavoid.spec.sim.campaign_report import group_keys, summary_table

    try:
        out = Path(a.out or f"build/campaigns/{Path(a.campaign).stem}.jsonl")
        camp = load_campaign(a.campaign)
        runs = camp.runs()
        if a.limit is not None and a.limit < 0:
            raise ValueError(f"--limit: {a.limit} must not be negative")
        t0 = time.perf_counter()
        records = execute(runs, out, workers=a.workers, scheduler=a.scheduler, resume=a.resume,
                          limit=a.limit, quiet=a.quiet, force=a.force)
        wall = time.perf_counter() - t0
    except FileExistsError as exc:
        print(f"wxavoid: output_exists: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"wxavoid: {exc.filename}: {exc.strerror}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"wxavoid: bad_campaign: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"wxavoid: interrupted; finished runs are kept in {journal_path(out)}, "
              f"run again with --resume to complete", file=sys.stderr)
        return 130
    keys = group_keys(camp.varied, records)
    where = f"scheduler {a.scheduler}" if a.scheduler else ("in-process" if a.workers == 1 else
                                                             f"LocalCluster, {a.workers} processes")
    print(f"campaign {camp.name}: {len(records)}/{len(runs)} runs done ({where}, {wall:.1f} s this call)")
    print(summary_table(records, keys))
    print(f"records          {out}")
    if a.plot:
        print(f"picture          {plot_campaign(records, keys, a.plot, camp.name)}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `campaign` subcommand."""
    p = sub.add_parser("campaign", help="run a campaign of closed-loop simulations (TOML), locally or on Dask")
    p.add_argument("campaign", help="campaign TOML file")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=1, metavar="N",
                       help="1: in this process; N > 1: Dask LocalCluster with N worker processes")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS", help="a running Dask scheduler")
    p.add_argument("--out", default=None, metavar="RESULTS", help=".jsonl, .csv or .parquet "
                   "(default build/campaigns/NAME.jsonl)")
    where_to = p.add_mutually_exclusive_group()
    where_to.add_argument("--resume", action="store_true", help="skip the runs already in the output")
    where_to.add_argument("--force", action="store_true",
                          help="start again when the output's journal already holds records (they are overwritten)")
    p.add_argument("--limit", type=int, default=None, metavar="K", help="stop after K new runs")
    p.add_argument("--plot", default=None, metavar="FIG.png", help="violin/box plots grouped by the varied settings")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_campaign)
