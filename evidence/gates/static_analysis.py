"""Static analysis of the generated C core: clang-19 --analyze, gcc -fanalyzer, Frama-C Eva.

Targets: the generated planner of each spec (c_core/generated/<spec>/wxa_planner.c)
and the hand-written FMS integration example (c_core/examples/fms_loop.c,
included against the default spec).

Gate: clang's analyzer and gcc's analyzer report nothing on any target (every
diagnostic counts, compiler warnings included), and both still report every
seeded defect of c_core/evidence/sa_canary.c (so a clean report cannot come
from a tool that stopped looking).

Frama-C Eva (sound abstract interpretation): the two drivers of
c_core/evidence/eva_main.c on both shipped specs (small: every input count;
default: up to EVA_CELLS_DEFAULT cells of up to EVA_VERTICES_DEFAULT vertices
per weather set, see the driver), 0 alarms
required while the item `static_analysis.eva` is in the gate (evidence/gates/__init__.py decides;
it is: every run reaches 0 alarms); the alarms are reported either way.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from pathlib import Path

from evidence.gates import in_gate, reason_out
from evidence.common import (CLANG, CORE_FLAGS, GCC, GCC_WARN, ROOT, Check, Context, core_source, gen_dir, md_table, sh,
                     version_of)

ORDER = 3                  # place in the report (evidence.gates.names)

NAME = "static_analysis"

CLANG_CHECKERS = ",".join([
    "core", "deadcode", "unix", "security", "nullability", "optin.portability",
    "security.FloatLoopCounter",            # not on by default in the security package
    "alpha.security.ArrayBoundV2",          # array bounds, the defect class that matters most here
    "alpha.core.CastSize", "alpha.core.Conversion", "alpha.core.IdenticalExpr", "alpha.core.PointerArithm",
    "alpha.core.TestAfterDivZero", "alpha.deadcode.UnreachableCode", "alpha.unix.cstring.OutOfBounds",
])
GCC_LEVELS = ("-O0", "-O2")     # the analyzer sees different GIMPLE at each level; the canary needs both
CANARY = ROOT / "c_core" / "evidence" / "sa_canary.c"
EVA_DRIVER = ROOT / "c_core" / "evidence" / "eva_main.c"
# (spec, entry point, -eva-precision, driver defines): see eva_main.c for the input ranges of each entry.
# Precision 3 is the lowest at which the drivers' own loops stay precise; plevel 2000 keeps every cell
# vertex of the problem a separate location. The default spec's drivers build up to EVA_CELLS_DEFAULT
# cells of up to EVA_VERTICES_DEFAULT vertices per weather set (the counts over the limits are the small
# runs'; the hull's sort of 40 abstract vertices takes minutes per cell, and 64 x 3 cells would take days). EVA_JOBS runs at a
# time in this order, each bounded by EVA_TIMEOUT_S from its own start.
EVA_CELLS_DEFAULT = 2
EVA_VERTICES_DEFAULT = 12
_EVA_DEFAULT_DEFINES = (f"-DEVA_CELLS={EVA_CELLS_DEFAULT}", f"-DEVA_VERTICES={EVA_VERTICES_DEFAULT}")
# Longest first (make evidence, two runs at a time, 2026-12-15: default eva_leg 1475 s, default
# eva_local_y 1093 s, small eva_local_y 460 s, small eva_leg 364 s): about 1850 s wall on 2 cores.
EVA_RUNS = (("default", "eva_leg", 3, _EVA_DEFAULT_DEFINES), ("default", "eva_local_y", 3, _EVA_DEFAULT_DEFINES),
            ("small", "eva_local_y", 3, ()), ("small", "eva_leg", 3, ()))
EVA_OPTS = ["-eva-plevel", "2000"]
EVA_JOBS = 2             # the machine's cores: each run is single-threaded
EVA_TIMEOUT_S = 2400.0   # s per run: the longest measured 1539 s, two runs at a time on 2 cores (2026-12-15)
EVA_IN_GATE = in_gate("static_analysis.eva")   # 0 alarms on every run: small since 2026-12-15, default since 2026-12-15

_DIAG = re.compile(r"^(?P<file>[^:\s]+):(?P<line>\d+):(?P<col>\d+): (?P<kind>warning|error): (?P<msg>.*)$")


def targets() -> list[tuple[str, Path, Path]]:
    """(label, source, include dir)."""
    out = [(f"planner ({s})", core_source(s), gen_dir(s)) for s in ("default", "small")]
    out.append(("fms_loop.c (default)", ROOT / "c_core" / "examples" / "fms_loop.c", gen_dir("default")))
    return out


def diagnostics(text: str) -> list[dict]:
    out = []
    for line in text.splitlines():
        m = _DIAG.match(line.strip())
        if m:
            out.append(m.groupdict())
    return out


def rel(p: Path | str) -> str:
    try:
        return str(Path(p).resolve().relative_to(ROOT))
    except ValueError:
        return str(p)


def includes(src: Path, inc: Path) -> list[str]:
    dirs = [rel(inc)] + ([rel(src.parent)] if src.parent.resolve() != inc.resolve() else [])
    return [f"-I{d}" for d in dirs]


def clang_cmd(src: Path, inc: Path) -> list[str]:
    return [CLANG, "--analyze", *CORE_FLAGS, *includes(src, inc),
            "--analyzer-output", "text", "-Xanalyzer", f"-analyzer-checker={CLANG_CHECKERS}",
            "-o", "/dev/null", rel(src)]


def gcc_cmd(src: Path, inc: Path, level: str, obj: Path) -> list[str]:
    warn = [w for w in GCC_WARN if w != "-Werror"]      # count them instead: every diagnostic is a finding
    return [GCC, "-fanalyzer", "-Wanalyzer-too-complex", "-fdiagnostics-plain-output", *CORE_FLAGS, *warn, level,
            *includes(src, inc), "-c", rel(src), "-o", str(obj)]


def run_clang(src: Path, inc: Path, log: Path) -> dict:
    cmd = clang_cmd(src, inc)
    r = sh(cmd, timeout=600)
    log.write_text(f"$ {' '.join(cmd)}\n# exit {r.returncode}\n{r.stdout}{r.stderr}")
    d = diagnostics(r.stderr)
    return {"cmd": cmd, "rc": r.returncode, "findings": d}


def run_gcc(src: Path, inc: Path, out: Path, tag: str) -> dict:
    findings, truncated, cmds, rcs = [], set(), [], []
    text = []
    for level in GCC_LEVELS:
        cmd = gcc_cmd(src, inc, level, out / f"{tag}{level}.o")
        r = sh(cmd, timeout=600)
        cmds.append(cmd)
        rcs.append(r.returncode)
        text.append(f"$ {' '.join(cmd)}\n# exit {r.returncode}\n{r.stdout}{r.stderr}")
        for d in diagnostics(r.stderr):
            if "[-Wanalyzer-too-complex]" in d["msg"]:
                truncated.add((d["file"], d["line"]))
            else:
                d["level"] = level
                findings.append(d)
    (out / f"gcc_{tag}.txt").write_text("\n".join(text))
    return {"cmd": cmds, "rc": max(rcs), "findings": findings, "truncated": sorted(truncated)}


def canary_lines() -> set[int]:
    return {i for i, line in enumerate(CANARY.read_text().splitlines(), 1) if "CANARY:" in line}


def canary_check(out: Path) -> tuple[bool, str]:
    want = canary_lines()
    c = run_clang(CANARY, CANARY.parent, out / "clang_canary.txt")
    g = run_gcc(CANARY, CANARY.parent, out, "canary")
    seen_c = {int(d["line"]) for d in c["findings"]}
    seen_g = {int(d["line"]) for d in g["findings"]}
    ok = bool(want) and want <= seen_c and want <= seen_g
    rows = [[ln, "yes" if ln in seen_c else "**no**", "yes" if ln in seen_g else "**no**"] for ln in sorted(want)]
    return ok, md_table(["seeded defect (line of sa_canary.c)", "clang --analyze", "gcc -fanalyzer"], rows)


# ---- Frama-C Eva ------------------------------------------------------------

_ALARM = re.compile(r"^\[eva:alarm\] (?P<loc>\S+?):(?P<line>\d+): Warning:\s*$")
_SUMMARY_ALARMS = re.compile(r"^\s*(\d+) alarms? generated by the analysis")
_SUMMARY_KIND = re.compile(r"^\s+(\d+) (.+)$")
_COVERAGE = re.compile(r"(\d+) functions analyzed \(out of (\d+)\)|(\d+) statements reached \(out of (\d+)\)")


def eva_cmd(spec: str, entry: str, precision: int, defines: tuple[str, ...]) -> list[str]:
    inc = rel(gen_dir(spec))
    return ["frama-c", "-machdep", "x86_64", f"-cpp-extra-args={' '.join((f'-I{inc}', *defines))}",
            rel(core_source(spec)), rel(EVA_DRIVER), "-main", entry,
            "-eva", "-eva-precision", str(precision), *EVA_OPTS, "-eva-no-show-progress", "-eva-print-callstacks"]


def parse_eva(text: str) -> dict:
    lines = text.splitlines()
    alarms, kinds, coverage = None, {}, []
    listed = []
    for i, line in enumerate(lines):
        m = _ALARM.match(line)
        if m:
            what = lines[i + 1].strip() if i + 1 < len(lines) else ""
            listed.append(f"{Path(m.group('loc')).name}:{m.group('line')}: {what}")
        m = _SUMMARY_ALARMS.match(line)
        if m:
            alarms = int(m.group(1))
            for k in lines[i + 1:]:
                mk = _SUMMARY_KIND.match(k)
                if not mk or k.strip().startswith("-"):
                    break
                kinds[mk.group(2).strip()] = int(mk.group(1))
        for mc in _COVERAGE.finditer(line):
            coverage.append(mc.group(0))
    return {"alarms": alarms, "kinds": kinds, "listed": listed, "coverage": coverage,
            "finished": "====== ANALYSIS SUMMARY ======" in text}


def run_eva(out: Path) -> dict:
    """The Eva runs, EVA_JOBS at a time in EVA_RUNS order (each is single-threaded), each with its
    own timeout from its start."""
    if shutil.which("frama-c") is None:
        return {"available": False, "runs": []}
    pending = list(EVA_RUNS)
    start = time.monotonic()
    active: list[tuple[tuple, list[str], Path, object, float, subprocess.Popen]] = []
    runs = []
    while pending or active:
        while pending and len(active) < EVA_JOBS:
            spec, entry, precision, defines = job = pending.pop(0)
            cmd = eva_cmd(spec, entry, precision, defines)
            log = out / f"eva_{spec}_{entry}.txt"
            fh = log.open("w")
            active.append((job, cmd, log, fh, time.monotonic(),
                           subprocess.Popen(cmd, cwd=ROOT, stdout=fh, stderr=subprocess.STDOUT, text=True)))
        for item in list(active):
            (spec, entry, precision, _), cmd, log, fh, t0, p = item
            rc = p.poll()
            if rc is None and time.monotonic() - t0 > EVA_TIMEOUT_S:
                p.kill()
                p.wait()
                rc = -9
            if rc is None:
                continue
            dt = time.monotonic() - t0
            active.remove(item)
            fh.close()
            text = log.read_text()
            log.write_text(f"$ {' '.join(cmd)}\n# exit {rc}, {dt:.1f} s\n{text}")
            r = parse_eva(text)
            r.update({"spec": spec, "entry": entry, "precision": precision, "cmd": cmd, "rc": rc,
                      "seconds": round(dt, 1), "timed_out": rc == -9})
            runs.append(r)
        time.sleep(0.5)
    order = [(s, e) for s, e, _, _ in EVA_RUNS]
    runs.sort(key=lambda r: order.index((r["spec"], r["entry"])))
    return {"available": True, "runs": runs, "wall_s": round(time.monotonic() - start, 1)}


def eva_canary(out: Path) -> tuple[bool, list[int]]:
    """Eva on each seeded defect of sa_canary.c (-lib-entry: arguments unknown): an alarm on every CANARY line."""
    if shutil.which("frama-c") is None:
        return False, []
    seen: set[int] = set()
    text = []
    for fn in ("canary_null", "canary_uninit", "canary_index"):
        cmd = ["frama-c", "-machdep", "x86_64", rel(CANARY), "-main", fn, "-lib-entry", "-eva", "-eva-no-show-progress"]
        r = sh(cmd, timeout=120)
        text.append(f"$ {' '.join(cmd)}\n# exit {r.returncode}\n{r.stdout}{r.stderr}")
        for line in (r.stdout + r.stderr).splitlines():
            m = _ALARM.match(line)
            if m and Path(m.group("loc")).name == CANARY.name:
                seen.add(int(m.group("line")))
    (out / "eva_canary.txt").write_text("\n".join(text))
    want = canary_lines()
    return bool(want) and want <= seen, sorted(seen)


def eva_clean(eva: dict) -> bool:
    return (eva["available"] and bool(eva["runs"])
            and all(r["rc"] == 0 and r["finished"] and r["alarms"] == 0 for r in eva["runs"]))


# ---- the check ----------------------------------------------------------------

def fmt_findings(fs: list[dict], limit: int = 30) -> str:
    rows = [f"- `{rel(d['file'])}:{d['line']}` {d.get('level', '')} {d['kind']}: {d['msg']}" for d in fs[:limit]]
    if len(fs) > limit:
        rows.append(f"- ... {len(fs) - limit} more (see the logs)")
    return "\n".join(rows)


def analyse_targets(out: Path) -> dict:
    """clang --analyze and gcc -fanalyzer on every target: counts, table rows, problems, finding lists."""
    rows, problems, details = [], [], []
    n_clang = n_gcc = n_trunc = 0
    for i, (label, src, inc) in enumerate(targets()):
        tag = f"t{i}_{src.stem}"
        c = run_clang(src, inc, out / f"clang_{tag}.txt")
        g = run_gcc(src, inc, out, tag)
        n_clang += len(c["findings"])
        n_gcc += len(g["findings"])
        n_trunc += len(g["truncated"])
        if c["rc"] != 0:
            problems.append(f"clang --analyze exited {c['rc']} on {label}")
        if g["rc"] != 0:
            problems.append(f"gcc -fanalyzer exited {g['rc']} on {label}")
        rows.append([label, f"`{rel(src)}`", len(c["findings"]), len(g["findings"]), len(g["truncated"])])
        if c["findings"]:
            details.append(f"**clang --analyze, {label}:**\n\n{fmt_findings(c['findings'])}")
        if g["findings"]:
            details.append(f"**gcc -fanalyzer, {label}:**\n\n{fmt_findings(g['findings'])}")
    return {"rows": rows, "problems": problems, "details": details, "clang": n_clang, "gcc": n_gcc, "trunc": n_trunc}


def analyzers_body(versions: dict[str, str], res: dict, canary_ok: bool, canary_table: str) -> list[str]:
    """The report on the two bug-finding analyzers and their seeded defects."""
    body = [
        "Two bug-finding analyzers on every target; every diagnostic is a finding and fails the gate. "
        "A seeded-defect file proves each analyzer, as configured, still reports what it should.",
        "",
        md_table(["target", "source", "clang --analyze findings", "gcc -fanalyzer findings",
                  "gcc: program points not fully explored"], res["rows"]),
        "",
        f"- clang: `{versions['clang']}`; checkers `{CLANG_CHECKERS}`.",
        f"- gcc: `{versions['gcc']}`; analyzer run at {' and '.join(GCC_LEVELS)} with "
        f"`{' '.join(w for w in GCC_WARN if w != '-Werror')}`; diagnostics counted, not -Werror.",
        "- gcc's analyzer explores paths with a budget per program point; the last column counts the points "
        "where it stopped exploring (`-Wanalyzer-too-complex`, reported, not a finding). It is a bug finder, "
        "not a proof; the proof attempt is Eva below.",
        "",
        "Command lines (per target; logs under `build/evidence/static_analysis/`):",
        "",
        "```",
        " ".join(clang_cmd(*targets()[0][1:])),
        *(" ".join(gcc_cmd(*targets()[0][1:], lv, Path("out.o"))) for lv in GCC_LEVELS),
        "```",
        "",
        "Seeded defects (`c_core/evidence/sa_canary.c`): " + ("all reported." if canary_ok else "**missed**."),
        "",
        canary_table,
    ]
    if res["details"]:
        body += ["", "### Findings", "", *res["details"]]
    if res["problems"]:
        body += ["", "### Problems", "", *(f"- {p}" for p in res["problems"])]
    return body


def eva_body(versions: dict[str, str], eva: dict, eva_ok: bool, eva_alarms: int | None, eva_seconds: float | None,
             eva_canary_ok: bool, eva_canary_lines: list[int]) -> list[str]:
    """The report on the Frama-C Eva stretch item."""
    body = ["", "### Frama-C Eva" + ("" if EVA_IN_GATE else " (stretch)"), ""]
    if not eva["available"]:
        body.append("frama-c not found: not run.")
        return body
    failed = [f"{r['spec']}/{r['entry']}" for r in eva["runs"] if r["rc"] != 0 or not r["finished"] or r["alarms"] is None]
    if eva_ok:
        status = "**met**: 0 alarms"
    elif failed:
        status = f"**not met**: analysis did not complete for {', '.join(failed)} (see the logs)"
    else:
        status = f"**not met**: {eva_alarms} alarm(s)"
    body += [
        f"`{versions['frama-c']}`, driver `{rel(EVA_DRIVER)}` on the `small` spec (every input count) and the "
        f"`default` spec (0 to {EVA_CELLS_DEFAULT} cells of 0 to {EVA_VERTICES_DEFAULT} vertices per weather set, "
        "with the default spec's code and array sizes; "
        f"input ranges in the driver's header comment). {status}; {EVA_JOBS} runs at a time, {eva_seconds} s wall. "
        + ("Part of the gate." if EVA_IN_GATE else f"Not part of the gate: {reason_out('static_analysis.eva')}"),
        "",
        md_table(["spec", "entry", "precision", "alarms", "kinds", "coverage", "time s", "exit"],
                 [[r["spec"], r["entry"], r["precision"], "?" if r["alarms"] is None else r["alarms"],
                   ", ".join(f"{v} {k}" for k, v in r["kinds"].items()) or "-",
                   "; ".join(r["coverage"]) or "-", r["seconds"], r["rc"]] for r in eva["runs"]]),
        "",
        "```",
        *(" ".join(r["cmd"]) for r in eva["runs"]),
        "```",
        "",
        "Seeded defects for Eva (`sa_canary.c`, `-lib-entry`): alarms on lines "
        f"{eva_canary_lines or 'none'} of {sorted(canary_lines())}: "
        + ("all reported." if eva_canary_ok else "**missed**."),
    ]
    listed = [f"- {r['spec']}/{r['entry']}: {a}" for r in eva["runs"] for a in r["listed"]]
    if listed:
        body += ["", "Alarms:", "", *listed[:60]]
    return body


def run(ctx: Context) -> Check:
    out = ctx.dir(NAME)
    versions = {
        "clang": version_of([CLANG, "--version"]),
        "gcc": version_of([GCC, "--version"]),
        "frama-c": version_of(["frama-c", "-version"]),
    }
    ctx.tool_versions.update({f"static_analysis/{k}": v for k, v in versions.items()})

    res = analyse_targets(out)
    canary_ok, canary_table = canary_check(out)
    if not canary_ok:
        res["problems"].append("an analyzer missed a seeded defect of sa_canary.c")

    eva = run_eva(out)
    eva_canary_ok, eva_canary_lines = eva_canary(out)
    eva_ok = eva_clean(eva) and eva_canary_ok
    eva_alarms = sum((r["alarms"] or 0) for r in eva["runs"]) if eva["available"] else None
    eva_seconds = eva.get("wall_s") if eva["available"] else None

    passed = res["clang"] == 0 and res["gcc"] == 0 and canary_ok and not res["problems"]
    if EVA_IN_GATE:
        passed = passed and eva_ok

    body = analyzers_body(versions, res, canary_ok, canary_table)
    body += eva_body(versions, eva, eva_ok, eva_alarms, eva_seconds, eva_canary_ok, eva_canary_lines)
    figures = {
        "clang_findings": res["clang"],
        "gcc_findings": res["gcc"],
        "gcc_truncated_points": res["trunc"],
        "canary_detected": canary_ok,
        "eva_canary_detected": eva_canary_ok,
        "eva_alarms": eva_alarms,
        "eva_seconds": eva_seconds,
        "eva_in_gate": EVA_IN_GATE,
    }
    return Check(NAME, passed, figures, "\n".join(body))
