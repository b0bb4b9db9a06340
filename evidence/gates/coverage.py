"""Structural coverage of the generated core from the test suite: statement and
branch with gcc --coverage/gcovr, MC/DC with clang-19 -fcoverage-mcdc/llvm-cov.

The suites that drive the C core (COVERAGE_TESTS: tests/core, tests/sim without the
JSBSim flights and the Dask campaigns, which fly and schedule but plan through the
same calls, and the real-weather end-to-end test) run twice (once per instrumented
build, in parallel),
then the C tests and the FMS example run on each build. Uncovered items must be
justified in c_core/coverage/justifications.json; totals must meet floor.json."""

from __future__ import annotations

import json
import os
import re
import subprocess
from pathlib import Path

from evidence.common import ROOT, SPECS, VPY, Check, Context, md_table, sh

ORDER = 4                  # place in the report (evidence.gates.names)

FLOOR = ROOT / "c_core" / "coverage" / "floor.json"
JUST = ROOT / "c_core" / "coverage" / "justifications.json"
GCOVR = str(ROOT / ".venv" / "bin" / "gcovr")
LLVM_PROFDATA, LLVM_COV = "llvm-profdata-19", "llvm-cov-19"
BUILD = ROOT / "build"
COVERAGE_TESTS = ("tests/core tests/sim tests/ingest/test_end_to_end.py "
                  "--ignore=tests/sim/test_flight.py --ignore=tests/sim/test_campaign.py")


def _pytest(variant: str, env_extra: dict[str, str], log: Path) -> subprocess.Popen:
    env = dict(os.environ, WXA_C_VARIANT=variant, **env_extra)
    targets = os.environ.get("WXA_COVERAGE_TESTS", COVERAGE_TESTS).split()     # override only to iterate faster
    return subprocess.Popen([VPY, "-m", "pytest", "-q", "-p", "no:cacheprovider", *targets], cwd=ROOT, env=env,
                            stdout=log.open("w"), stderr=subprocess.STDOUT)


def run_suite(ctx: Context) -> dict[str, object]:
    """Run the instrumented suites; return pytest exit codes."""
    for p in BUILD.glob("*-cov/*.gcda"):
        p.unlink()
    prof = ctx.dir("coverage/profraw")
    for p in prof.glob("*.profraw"):
        p.unlink()
    llvm_env = {"LLVM_PROFILE_FILE": str(prof / "py-%p-%m.profraw")}
    a = _pytest("cov", {"WXA_OBSERVED_OUT": str(ctx.out / "observed_bounds.json")}, ctx.out / "coverage" / "pytest-gcov.log")
    b = _pytest("mcdc", llvm_env, ctx.out / "coverage" / "pytest-mcdc.log")
    rc = {"pytest_gcov": a.wait(), "pytest_mcdc": b.wait()}
    for spec in SPECS:
        rc[f"ctest_gcov_{spec}"] = sh([BUILD / f"{spec}-cov" / "test_wxa"]).returncode
        rc[f"ctest_mcdc_{spec}"] = sh([BUILD / f"{spec}-mcdc" / "test_wxa"],
                                      env={"LLVM_PROFILE_FILE": str(prof / f"c-{spec}-%p.profraw")}).returncode
    rc["fms_gcov"] = sh([BUILD / "default-cov" / "fms_example"]).returncode
    rc["fms_mcdc"] = sh([BUILD / "default-mcdc" / "fms_example"], env={"LLVM_PROFILE_FILE": str(prof / "fms-%p.profraw")}).returncode
    return rc


def gcov_items(ctx: Context) -> tuple[dict[str, tuple[int, int]], list[dict]]:
    """Totals {'statement': (hit, total), 'branch': ...} and the uncovered items."""
    out = ctx.dir("coverage") / "gcovr.json"
    filters = [a for s in SPECS for a in ("--filter", f"c_core/generated/{s}/")]
    sh([GCOVR, "-r", ROOT, *filters, "--json", out, "--html-details", ctx.dir("coverage/html") / "index.html"], check=True)
    data = json.loads(out.read_text())
    totals = {"statement": [0, 0], "branch": [0, 0]}
    items = []
    for f in data["files"]:
        src = (ROOT / f["file"]).read_text().splitlines()
        for ln in f["lines"]:
            code = src[ln["line_number"] - 1].strip()
            totals["statement"][1] += 1
            if ln["count"] > 0:
                totals["statement"][0] += 1
            else:
                items.append({"kind": "line", "file": f["file"], "line": ln["line_number"], "function": ln.get("function_name", ""), "code": code})
            br = ln.get("branches", [])
            taken = sum(1 for b in br if b["count"] > 0)
            totals["branch"][0] += taken
            totals["branch"][1] += len(br)
            if br and taken < len(br) and ln["count"] > 0:
                items.append({"kind": "branch", "file": f["file"], "line": ln["line_number"], "function": ln.get("function_name", ""),
                              "code": code, "detail": f"{taken}/{len(br)} branches taken"})
    return {k: tuple(v) for k, v in totals.items()}, items


def mcdc_items(ctx: Context) -> tuple[tuple[int, int], list[dict]]:
    prof = ctx.dir("coverage/profraw")
    merged = ctx.dir("coverage") / "merged.profdata"
    raws = sorted(prof.glob("*.profraw"))
    if not raws:
        raise RuntimeError("no MC/DC profiles were written")
    sh([LLVM_PROFDATA, "merge", "-sparse", "-o", merged, *raws], check=True)
    objects = []
    for spec in SPECS:
        objects += sorted(str(p) for p in (ROOT / "pywrap").glob(f"_wxa_{spec}_mcdc*.so"))
        objects.append(str(BUILD / f"{spec}-mcdc" / "test_wxa"))
    objects.append(str(BUILD / "default-mcdc" / "fms_example"))
    obj_args = [objects[0]] + [a for o in objects[1:] for a in ("-object", o)]
    sources = [str(ROOT / "c_core" / "generated" / s / "wxa_planner.c") for s in SPECS]
    show = sh([LLVM_COV, "show", *obj_args, f"-instr-profile={merged}", "--show-mcdc", "--show-mcdc-summary", *sources], check=True).stdout
    (ctx.dir("coverage") / "mcdc.txt").write_text(show)
    exported = json.loads(sh([LLVM_COV, "export", *obj_args, f"-instr-profile={merged}", "-summary-only", *sources], check=True).stdout)
    hit = total = 0
    for f in exported["data"][0]["files"]:
        m = f["summary"].get("mcdc", {})
        hit += m.get("covered", 0)
        total += m.get("count", 0)
    items = []
    # llvm-cov show: "MC/DC Decision Region (l:c) to (l:c)", "Condition CN --> (l:c)", then "CN-Pair: not covered".
    cur_file, conds = "", {}
    for line in show.splitlines():
        m = re.match(r"^(/\S+wxa_planner\.c):$", line)
        if m:
            cur_file = str(Path(m.group(1)).relative_to(ROOT))
            continue
        if "MC/DC Decision Region" in line:
            conds = {}
            continue
        m = re.search(r"Condition (C\d+) --> \((\d+):(\d+)\)", line)
        if m:
            conds[m.group(1)] = (int(m.group(2)), int(m.group(3)))
            continue
        m = re.search(r"(C\d+)-Pair: not covered", line)
        if m and m.group(1) in conds:
            ln, col = conds[m.group(1)]
            items.append({"kind": "mcdc", "file": cur_file, "line": ln, "function": "",
                          "code": _src_line(cur_file, ln), "detail": f"condition {m.group(1)} at column {col} not shown independent"})
    return (hit, total), items


def _src_line(rel: str, n: int) -> str:
    try:
        return (ROOT / rel).read_text().splitlines()[n - 1].strip()
    except (OSError, IndexError):
        return ""


def justify(item: dict, just: list[dict]) -> str | None:
    for j in just:
        if j["kind"] == item["kind"] and j["code"] in item["code"] and (not j.get("function") or not item["function"] or j["function"] == item["function"]):
            return j["reason"]
    return None


def run(ctx: Context) -> Check:
    rc = run_suite(ctx)
    totals, items = gcov_items(ctx)
    (mh, mt), mitems = mcdc_items(ctx)
    items += mitems
    floor = json.loads(FLOOR.read_text())
    just = json.loads(JUST.read_text())["items"]
    pct = {k: (100.0 * h / t if t else 100.0) for k, (h, t) in totals.items()}
    pct["mcdc"] = 100.0 * mh / mt if mt else 100.0
    rows, unjustified = [], 0
    for it in items:
        why = justify(it, just)
        unjustified += why is None
        rows.append([it["kind"], f"{it['file']}:{it['line']}", it["function"], f"`{it['code'][:70]}`", it.get("detail", ""), why or "**UNJUSTIFIED**"])
    below = [k for k in ("statement", "branch", "mcdc") if pct[k] + 1e-9 < float(floor[k])]
    runs_ok = all(v == 0 for v in rc.values())
    passed = runs_ok and not below and unjustified == 0
    figures = {"statement_pct": round(pct["statement"], 2), "branch_pct": round(pct["branch"], 2), "mcdc_pct": round(pct["mcdc"], 2),
               "uncovered_items": len(items), "unjustified": unjustified}
    body = [f"Suite: `pytest {COVERAGE_TESTS}` (ci profile) through the instrumented cffi builds, the C tests and the FMS example; "
            f"runs: {', '.join(f'{k}={v}' for k, v in rc.items())}.", "",
            md_table(["metric", "covered", "total", "percent", "floor"],
                     [["statement (gcov)", *totals["statement"], f"{pct['statement']:.2f}", floor["statement"]],
                      ["branch (gcov)", *totals["branch"], f"{pct['branch']:.2f}", floor["branch"]],
                      ["MC/DC (llvm-cov)", mh, mt, f"{pct['mcdc']:.2f}", floor["mcdc"]]]), "",
            f"Below floor: {', '.join(below) or 'none'}. Uncovered items: {len(items)}, unjustified: {unjustified}. "
            f"HTML: build/evidence/coverage/html/index.html, MC/DC detail: build/evidence/coverage/mcdc.txt.", ""]
    if rows:
        body.append(md_table(["kind", "where", "function", "code", "detail", "justification"], rows))
    return Check("Structural coverage (statement, branch, MC/DC)", passed, figures, "\n".join(body))


if __name__ == "__main__":
    c = run(Context())
    print(c.body)
    raise SystemExit(0 if c.passed else 1)
