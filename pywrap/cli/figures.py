"""`wxavoid figures` and `wxavoid report`: the thesis's §4 suite (wxavoid.spec.report).

    wxavoid figures [--case 4.2 ...] [--out build/figures] [--format png|pdf|svg] [--dpi 110] [--size 12x8]
                    [--profile fast|full]
    wxavoid report  [--out build/report] [--profile full|fast] [--dpi 110] [--nlp-solver slsqp|trust-constr]

A* runs on the C engine, the other planners on their Python references, the
closed loop on the C engine. Exit status 1 when a check of the thesis's
observations fails."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def _size(text: str) -> tuple[float, float]:
    try:
        w, h = (float(t) for t in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size: {text!r} is not WIDTHxHEIGHT in inches") from None
    if not (0.5 <= w <= 100 and 0.5 <= h <= 100):
        raise argparse.ArgumentTypeError(f"--size: {text!r} outside 0.5..100 inches")
    return (w, h)


def _context(a: argparse.Namespace, out: Path) -> Any:
    import wxavoid.pywrap
    from wxavoid.spec.report import suite

    solver = a.nlp_solver
    planners = suite.python_planners(solver)
    planners["astar"] = lambda doc: wxavoid.pywrap.plan(doc, engine="c")
    return suite.Context(planners, lambda scn, algorithm="astar": wxavoid.pywrap.simulate(scn, engine="c", algorithm=algorithm),
                         out=out, profile=a.profile, dpi=a.dpi, size=a.size, ext="." + a.format, nlp_solver=solver)


def _progress(key: str, seconds: float) -> None:
    print(f"  §{key} done in {seconds:.1f} s", file=sys.stderr)


def _figures(a: argparse.Namespace) -> int:
    from wxavoid.spec.report.report import run_cases

    results = run_cases(_context(a, Path(a.out)), a.case, _progress)
    bad = 0
    for r in results:
        for f in r.figures:
            print(f)
        for w in r.failed:
            print(f"wxavoid: §{r.section}: check failed: {w}", file=sys.stderr)
            bad += 1
    return 1 if bad else 0


def _report(a: argparse.Namespace) -> int:
    from wxavoid.spec.report.report import run_cases, write_report
    from wxavoid.spec.report.table3 import table3_lines

    out = Path(a.out)
    ctx = _context(a, out)
    results = run_cases(ctx, a.case, _progress)
    extra = table3_lines(ctx) if not a.case else []
    path = write_report(results, out, a.profile, extra)
    print(path)
    failed = [(r.section, w) for r in results for w in r.failed]
    for sec, w in failed:
        print(f"wxavoid: §{sec}: check failed: {w}", file=sys.stderr)
    return 1 if failed else 0


def _common(p: argparse.ArgumentParser, out: str, profile: str) -> None:
    p.add_argument("--case", action="append", metavar="SECTION", help="only this § case (4.1, 4.2, ..., 4.12); repeatable")
    p.add_argument("--out", default=out, help=f"output directory (default {out})")
    p.add_argument("--format", choices=("png", "pdf", "svg"), default="png")
    p.add_argument("--dpi", type=int, default=110)
    p.add_argument("--size", type=_size, default=None, metavar="WxH", help="figure size in inches")
    p.add_argument("--profile", choices=("fast", "full"), default=profile,
                   help="fast: the tests' run counts; full: the thesis's campaign sizes")
    p.add_argument("--nlp-solver", choices=("slsqp", "trust-constr"), default="slsqp",
                   help="NLP solver (trust-constr: the interior-point analogue of the thesis's fmincon; minutes slower)")


def register(sub: argparse._SubParsersAction) -> None:
    """Add `figures` and `report`."""
    f = sub.add_parser("figures", help="draw the thesis's §4 figures from the scenario suite")
    _common(f, "build/figures", "fast")
    f.set_defaults(func=_figures)
    r = sub.add_parser("report", help="run the §4 suite and write build/report/REPORT.md with Table 3")
    _common(r, "build/report", "full")
    r.set_defaults(func=_report)
