"""Run the suite and write the one-page report (Markdown + figures).

`run_cases(ctx, keys)` runs the cases in §-order; `write_report(results, out)`
writes `REPORT.md` next to the figures: per case the thesis's observation or
numbers, ours next to them, the checks, the figures, and the command that
reproduces them."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any, Callable, Sequence

from wxavoid.spec.report.suite import CaseResult, Context, case_4_1, case_4_2, case_4_3, case_4_10
from wxavoid.spec.files import atomic_write_text


def cases() -> dict[str, Callable[[Context], CaseResult]]:
    from wxavoid.spec.report.sim_cases import case_4_4, case_4_5, case_4_6, case_4_11
    from wxavoid.spec.report.timing import case_4_8_9, case_4_12, case_dql_generalisation

    return {"4.1": case_4_1, "4.2": case_4_2, "4.3": case_4_3, "4.4": case_4_4, "4.5": case_4_5, "4.6": case_4_6,
            "4.8": case_4_8_9, "4.10": case_4_10, "4.11": case_4_11, "4.12": case_4_12,
            "dql": case_dql_generalisation}


def run_cases(ctx: Context, keys: Sequence[str] | None = None,
              progress: Callable[[str, float], None] | None = None) -> list[CaseResult]:
    table = cases()
    keys = list(keys) if keys else list(table)
    unknown = [k for k in keys if k not in table]
    if unknown:
        raise ValueError(f"case: {unknown[0]!r} not one of {list(table)}")
    out = []
    for k in keys:
        t0 = time.perf_counter()
        out.append(table[k](ctx))
        if progress is not None:
            progress(k, time.perf_counter() - t0)
    return out


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    return "" if v is None else str(v)


def markdown_table(rows: Sequence[dict[str, Any]]) -> list[str]:
    if not rows:
        return []
    cols: list[str] = []
    for r in rows:
        cols += [c for c in r if c not in cols]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r.get(c)) for c in cols) + " |")
    return lines


def write_report(results: Sequence[CaseResult], out: str | Path, profile: str, extra: Sequence[str] = ()) -> Path:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    passed = sum(ok for r in results for _, ok in r.checks)
    total = sum(len(r.checks) for r in results)
    lines = ["# wxavoid: the thesis's §4, measured", "",
             f"Profile `{profile}`; {passed}/{total} checks of the thesis's observations hold. Regenerate everything "
             "with `make report` (full campaign sizes) or `make figures` (figures only). Where the thesis used "
             "OPERA/radar data of 27.06.2015 the cells here are synthetic: a real-weather pipeline is being built "
             "concurrently and is not in main yet.", ""]
    lines += list(extra)
    for r in results:
        lines += [f"## §{r.section} {r.title}", "", f"**Thesis:** {r.thesis}", "",
                  f"**Reproduce:** `{r.command}`", ""]
        groups: list[list[dict[str, Any]]] = []
        for row in r.rows:                          # one table per run of rows with the same columns
            if groups and list(groups[-1][-1]) == list(row):
                groups[-1].append(row)
            else:
                groups.append([row])
        for g in groups:
            lines += markdown_table(g) + [""]
        lines += [f"- {n}" for n in r.notes]
        lines += [f"- {'✓' if ok else '✗ FAILED'} {w}" for w, ok in r.checks]
        lines += [f"- (timing, measured on this machine, not a check) {'yes' if ok else 'no'}: {w}"
                  for w, ok in r.measured] + [""]
        for f in r.figures:
            rel = os.path.relpath(f, out)
            lines.append(f"![{Path(f).stem}]({rel})")
        lines.append("")
    path = out / "REPORT.md"
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path
