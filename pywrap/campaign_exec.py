"""Running a campaign's runs: in-process or on Dask, results kept as they finish.

Every finished record is appended at once to a JSON-lines journal (the output
itself for `.jsonl`, else `OUT.jsonl` beside it) and flushed, so an
interrupted campaign keeps what finished; `.csv` / `.parquet` outputs are
written from the journal at the end. With `resume`, run ids already in the
journal are skipped.

Executors: `workers == 1` and no scheduler runs in this process, without Dask;
otherwise a `distributed.LocalCluster(n_workers=workers, threads_per_worker=1,
processes=True)` or, with `scheduler`, the cluster at that address. On
Slurm/PBS start the cluster with dask-jobqueue and pass its scheduler address
(the workers need wxavoid installed, `make` in the same tree):

    from dask_jobqueue import SLURMCluster
    cluster = SLURMCluster(cores=1, processes=1, memory="2GB", walltime="02:00:00")
    cluster.scale(jobs=50)
    print(cluster.scheduler_address)   # -> wxavoid campaign C.toml --scheduler tcp://...
"""

from __future__ import annotations

import csv
import json
import logging
import os
import sys
import traceback
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from wxavoid.pywrap.campaign_run import run
from wxavoid.spec.files import atomic_write_text, temporary_beside

Record = dict[str, Any]


def safe_run(params: dict[str, Any]) -> Record:
    """run(), but a failing run becomes a record with status "error" (the campaign goes on)."""
    try:
        return run(params)
    except Exception as exc:                                  # noqa: BLE001 - reported in the record
        last = traceback.format_exception_only(type(exc), exc)[-1].strip()
        return {"run_id": params["run_id"], "run_index": params["run_index"], "campaign": params["campaign"],
                "scenario_digest": params["scenario_digest"], **params["vary"], **params["settings"],
                "status": "error", "error": last}


def journal_path(out: Path) -> Path:
    return out if out.suffix == ".jsonl" else out.with_name(out.name + ".jsonl")


def read_journal(path: Path) -> list[Record]:
    """The records of a journal; a torn last line (killed while writing) is dropped."""
    if not path.exists():
        return []
    out = []
    for line in path.read_text().splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return out


def repair_journal(path: Path) -> list[Record]:
    """read_journal, and rewrite the file without a torn line so that appending continues cleanly."""
    records = read_journal(path)
    if path.exists() and path.read_text() != "".join(json.dumps(r) + "\n" for r in records):
        atomic_write_text(path, "".join(json.dumps(r) + "\n" for r in records))
    return records


def in_process(todo: list[dict[str, Any]]) -> Iterator[Record]:
    for p in todo:
        yield safe_run(p)


def on_dask(todo: list[dict[str, Any]], workers: int, scheduler: str | None) -> Iterator[Record]:
    """Records in completion order from a LocalCluster (or the scheduler at `scheduler`)."""
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
    client = Client(cluster if cluster is not None else scheduler)
    try:
        futures = [client.submit(safe_run, p, key=f"wxavoid-run-{p['run_id']}", pure=False) for p in todo]
        for fut in as_completed(futures):
            yield fut.result()
            fut.release()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def write_table(out: Path, records: list[Record]) -> None:
    """`.csv` or `.parquet` from the records (columns in order of first appearance), written to a
    temporary file beside `out` and renamed, so a reader never sees half a table."""
    cols: dict[str, None] = {}
    for r in records:
        cols.update(dict.fromkeys(r))
    if out.suffix not in (".jsonl", ".csv", ".parquet"):
        raise ValueError(f"--out: {out.name}: use .jsonl, .csv or .parquet")
    if out.suffix == ".jsonl":
        return
    tmp = temporary_beside(out, out.suffix)
    try:
        if out.suffix == ".csv":
            with tmp.open("w", newline="") as fh:
                w = csv.DictWriter(fh, fieldnames=list(cols), restval="")
                w.writeheader()
                w.writerows(records)
        else:
            import pyarrow as pa
            import pyarrow.parquet as pq

            pq.write_table(pa.Table.from_pylist([{c: r.get(c) for c in cols} for r in records]), tmp)
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)


def execute(runs: list[dict[str, Any]], out: Path, workers: int = 1, scheduler: str | None = None,
            resume: bool = False, limit: int | None = None, quiet: bool = False,
            on_record: Callable[[Record], None] | None = None, force: bool = False) -> list[Record]:
    """Run what is not done yet, journal each record, write `out`; the campaign's records, in run order.
    A journal that already holds records is continued with `resume`, replaced only with `force`;
    otherwise FileExistsError (nothing is lost)."""
    if out.suffix not in (".jsonl", ".csv", ".parquet"):
        raise ValueError(f"--out: {out.name}: use .jsonl, .csv or .parquet")
    if workers < 1:
        raise ValueError(f"--workers: {workers} must be at least 1")
    journal = journal_path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not resume:
        if not force and journal.exists() and journal.stat().st_size > 0:
            n = len(read_journal(journal))
            raise FileExistsError(f"--out: {journal} already holds {n} record(s): --resume continues that "
                                  "campaign, --force starts again and overwrites it, or give another --out")
        journal.unlink(missing_ok=True)
    wanted = {p["run_id"]: p for p in runs}                   # a repeated run is run once
    done = {r["run_id"]: r for r in repair_journal(journal) if r["run_id"] in wanted}
    todo = [p for rid, p in wanted.items() if rid not in done][:limit]
    source = in_process(todo) if workers == 1 and scheduler is None else on_dask(todo, workers, scheduler)
    from tqdm import tqdm

    with journal.open("a") as fh, tqdm(total=len(todo), disable=quiet or not sys.stderr.isatty(),
                                       unit="run", file=sys.stderr) as bar:
        for rec in source:
            fh.write(json.dumps(rec) + "\n")
            fh.flush()
            done[rec["run_id"]] = rec
            bar.update(1)
            if on_record is not None:
                on_record(rec)
    records = sorted(done.values(), key=lambda r: r["run_index"])
    write_table(out, records)
    return records
