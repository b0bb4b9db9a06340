"""Coverage-guided fuzzing of the public C API (default spec) with libFuzzer + ASan + UBSan.

Builds c_core/fuzz/fuzz_plan.c with clang-19, runs it for ctx.fuzz_seconds on a
fresh copy of the committed seed corpus (c_core/fuzz/corpus/), then replays
every saved regression input (c_core/fuzz/regressions/) once. The harness
checks the API contract after every call and traps on a violation (see its
header comment), so a crash is a sanitizer error, a contract violation, a
timeout (> FUZZ_TIMEOUT_S per input) or an out-of-memory.

Gate: no crash in the run and no regression input that still crashes.
Crash inputs land in build/evidence/fuzz/artifacts/; keep them as regressions
(cp ... c_core/fuzz/regressions/), the check never writes into the repo.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from pathlib import Path

from evidence.common import CLANG, FUZZ_CFLAGS, ROOT, Check, Context, gen_dir, md_table, sh, version_of

ORDER = 7                  # place in the report (evidence.gates.names)

NAME = "fuzz"
SRC = ROOT / "c_core" / "fuzz" / "fuzz_plan.c"
SEEDS = ROOT / "c_core" / "fuzz" / "corpus"
REGRESSIONS = ROOT / "c_core" / "fuzz" / "regressions"
SPEC = "default"
# FUZZ_CFLAGS of c_core/flags.mk, as the Makefile's `fuzz` target.
FUZZ_TIMEOUT_S = 10
MAX_LEN = 8192

_DONE = re.compile(r"^#(?P<execs>\d+)\s+DONE\s+cov: (?P<cov>\d+) ft: (?P<ft>\d+) corp: (?P<units>\d+)/(?P<size>\S+)"
                   r".*?exec/s: (?P<eps>\d+)(?: rss: (?P<rss>\S+))?")
_ANY_STATUS = re.compile(r"^#(?P<execs>\d+)\s+\w+\s+cov: (?P<cov>\d+) ft: (?P<ft>\d+) corp: (?P<units>\d+)/(?P<size>\S+)")
_COUNTERS = re.compile(r"INFO: Loaded \d+ modules?\s+\((?P<n>\d+) inline 8-bit counters\)")
_STAT = re.compile(r"^stat::(?P<k>\w+):\s+(?P<v>\d+)")


def rel(p: Path) -> str:
    try:
        return str(p.resolve().relative_to(ROOT))
    except ValueError:
        return str(p)


def regression_inputs() -> list[Path]:
    return sorted(p for p in REGRESSIONS.iterdir() if p.is_file() and not p.name.startswith("README"))


def seed_inputs() -> list[Path]:
    return sorted(p for p in SEEDS.iterdir() if p.is_file())


def build(out: Path) -> tuple[list[str], subprocess.CompletedProcess]:
    exe = out / "fuzz_plan"
    cmd = [CLANG, *FUZZ_CFLAGS, "-I", str(gen_dir(SPEC)), str(gen_dir(SPEC) / "wxa_planner.c"), str(SRC),
           "-o", str(exe), "-lm"]
    return cmd, sh(cmd, timeout=600)


def parse_run(text: str) -> dict:
    fig: dict[str, object] = {}
    last = None
    for line in text.splitlines():
        m = _DONE.match(line)
        if m:
            last = m.groupdict()
            fig["done_line"] = line.strip()
        elif last is None or "done_line" not in fig:
            m2 = _ANY_STATUS.match(line)
            if m2:
                last = m2.groupdict()
        m = _COUNTERS.search(line)
        if m:
            fig["edge_counters"] = int(m.group("n"))
        m = _STAT.match(line.strip())
        if m:
            fig[m.group("k")] = int(m.group("v"))
    if "number_of_executed_units" in fig:            # -print_final_stats=1, also printed after a crash
        fig["executions"] = fig["number_of_executed_units"]
    if "average_exec_per_sec" in fig:
        fig["exec_per_s"] = fig["average_exec_per_sec"]
    if last:
        fig.setdefault("executions", int(last["execs"]))
        fig["cov"] = int(last["cov"])
        fig["ft"] = int(last["ft"])
        fig["corpus_units"] = int(last["units"])
        fig["corpus_size"] = last["size"]
        if last.get("eps"):
            fig.setdefault("exec_per_s", int(last["eps"]))
    return fig


def fresh_corpus(out: Path) -> tuple[Path, Path, list[Path]]:
    """Empty corpus and artifact directories, the corpus seeded with a copy of the committed seeds."""
    corpus, artifacts = out / "corpus", out / "artifacts"
    for d in (corpus, artifacts):
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
    seeds = seed_inputs()
    for p in seeds:
        shutil.copy2(p, corpus / p.name)
    return corpus, artifacts, seeds


def fuzz_run(exe: Path, out: Path, corpus: Path, artifacts: Path, seconds: int) -> tuple[list[str], str, int, float]:
    """One libFuzzer run: (command, output, exit status, wall seconds); the log goes to run.log."""
    rcmd = [str(exe), f"-max_total_time={seconds}", f"-timeout={FUZZ_TIMEOUT_S}", f"-max_len={MAX_LEN}",
            "-print_final_stats=1", f"-artifact_prefix={artifacts}/", str(corpus)]
    t0 = time.monotonic()
    try:
        r = sh(rcmd, timeout=seconds + 300)
        text, rc = r.stdout + r.stderr, r.returncode
    except subprocess.TimeoutExpired as e:
        text, rc = f"{e}", -1
    wall = time.monotonic() - t0
    (out / "run.log").write_text(f"$ {' '.join(rcmd)}\n# exit {rc}, {wall:.0f} s\n{text}")
    return rcmd, text, rc, wall


def replay_regressions(exe: Path, out: Path) -> tuple[list[Path], list[list[str]], list[str]]:
    """Each regression input once through the same binary (libFuzzer runs file arguments once):
    (inputs, table rows, names of those that still crash)."""
    regs = regression_inputs()
    reg_rows, reg_open = [], []
    for p in regs:
        rr = sh([str(exe), f"-timeout={FUZZ_TIMEOUT_S}", str(p)], timeout=120)
        ok = rr.returncode == 0
        why = ""
        if not ok:
            m = re.search(r"contract violated: .*|ERROR: \w+Sanitizer: [^\n]*|runtime error: [^\n]*|ERROR: libFuzzer: [^\n]*",
                          rr.stdout + rr.stderr)
            why = m.group(0) if m else f"exit {rr.returncode}"
            reg_open.append(p.name)
        reg_rows.append([f"`{p.name}`", "passes" if ok else "**still crashes**", why.replace("|", "\\|")])
        (out / f"regression-{p.name}.log").write_text(rr.stdout + rr.stderr)
    return regs, reg_rows, reg_open


def figures_of(fig: dict, seconds: int, seeds: list[Path], corpus_files: list[Path], crashes: list[str],
               regs: list[Path], reg_open: list[str]) -> dict[str, object]:
    return {
        "seconds": seconds,
        "executions": fig.get("executions"),
        "exec_per_s": fig.get("exec_per_s"),
        "cov_edges": fig.get("cov"),
        "edge_counters": fig.get("edge_counters"),
        "features": fig.get("ft"),
        "corpus_start": len(seeds),
        "corpus_end": len(corpus_files),
        "crashes": len(crashes),
        "regressions": len(regs),
        "regressions_open": len(reg_open),
    }


def run_body(fig: dict, version: str, seconds: int, seeds: list[Path], corpus_files: list[Path], crashes: list[str],
             rc: int, wall: float, bcmd: list[str], rcmd: list[str]) -> list[str]:
    """The report's description, figure table and command lines of the run."""
    cov, counters = fig.get("cov"), fig.get("edge_counters")
    return [
        f"libFuzzer target `c_core/fuzz/fuzz_plan.c` on the `{SPEC}` spec, `{version}`, "
        f"{seconds} s on a fresh copy of the {len(seeds)} committed seeds "
        f"(`c_core/fuzz/corpus/`, written by `evidence/make_corpus.py`). "
        "The harness decodes the input into a problem (frame, counts up to max + 1, parameters scaled or raw "
        "IEEE doubles, legs, active/previous waypoints, convex/jittered/raw cells), calls the API "
        "(also with NULL pointers and arbitrary status codes) and checks the contract after every call; "
        "any violation traps.",
        "",
        md_table(["figure", "value"], [
            ["executions", fig.get("executions", "?")],
            ["exec/s", fig.get("exec_per_s", "?")],
            ["coverage (edges hit / inline 8-bit counters)", f"{cov} / {counters}" if cov is not None else "?"],
            ["features", fig.get("ft", "?")],
            ["corpus (units in the final stats line)", fig.get("corpus_units", "?")],
            ["corpus files at the end (seeds + new)", len(corpus_files)],
            ["crashes / timeouts / OOM (artifacts)", len(crashes)],
            ["exit status", rc],
            ["wall time s", f"{wall:.0f}"],
        ]),
        "",
        "```",
        " ".join(bcmd),
        " ".join(rcmd),
        fig.get("done_line", "(no DONE line: the run ended early, see run.log)"),
        "```",
    ]


def findings_body(text: str, artifacts: Path, crashes: list[str], regs: list[Path], reg_rows: list[list[str]],
                  reg_open: list[str]) -> list[str]:
    """The report's crash inputs (with their first diagnostics) and regression table."""
    body: list[str] = []
    if crashes:
        body += ["", f"**Crash inputs** (in `{rel(artifacts)}/`; keep them in `c_core/fuzz/regressions/`, "
                 "replay with `WXA_FUZZ_DUMP=1 <fuzz_plan> <input>`):",
                 "", *(f"- `{c}`" for c in crashes)]
        tail = [ln for ln in text.splitlines() if "contract violated" in ln or "ERROR:" in ln or "runtime error" in ln]
        if tail:
            body += ["", "```", *tail[:10], "```"]
    body += ["", f"Regression inputs (`c_core/fuzz/regressions/`): {len(regs)}"
             + (f", **{len(reg_open)} still crash** (open defects)." if reg_open else ", none crashes.")]
    if reg_rows:
        body += ["", md_table(["input", "result", "first diagnostic"], reg_rows)]
    return body


FC_SRC = ROOT / "c_core" / "fuzz" / "fuzz_forecast.c"
FC_SEEDS = ROOT / "c_core" / "fuzz" / "corpus_forecast"
FC_REGRESSIONS = ROOT / "c_core" / "fuzz" / "regressions_forecast"


def forecast_target(out: Path, seconds: int) -> tuple[bool, dict[str, object], list[str]]:
    """The second target, wxa_forecast (c_core/fuzz/fuzz_forecast.c): its own seeds, run and regressions."""
    out.mkdir(parents=True, exist_ok=True)
    corpus, artifacts = out / "corpus", out / "artifacts"
    for d in (corpus, artifacts):
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
    seeds = sorted(p for p in FC_SEEDS.iterdir() if p.is_file())
    for p in seeds:
        shutil.copy2(p, corpus / p.name)
    exe = out / "fuzz_forecast"
    bcmd = [CLANG, *FUZZ_CFLAGS, "-I", str(gen_dir(SPEC)), str(gen_dir(SPEC) / "wxa_planner.c"), str(FC_SRC), "-o", str(exe), "-lm"]
    b = sh(bcmd, timeout=600)
    if b.returncode != 0:
        return False, {"forecast_build": "failed"}, ["", "**wxa_forecast target**: build failed", "", "```", (b.stdout + b.stderr)[-2000:], "```"]
    rcmd, text, rc, wall = fuzz_run(exe, out, corpus, artifacts, seconds)
    fig = parse_run(text)
    crashes = sorted(p.name for p in artifacts.iterdir() if p.is_file())
    regs = sorted(p for p in FC_REGRESSIONS.iterdir() if p.is_file() and not p.name.startswith("README"))
    still = [p.name for p in regs if sh([str(exe), f"-timeout={FUZZ_TIMEOUT_S}", str(p)], timeout=120).returncode != 0]
    ok = rc == 0 and not crashes and not still and int(fig.get("executions", 0) or 0) > 0
    figures = {"forecast_seconds": seconds, "forecast_executions": fig.get("executions"),
               "forecast_exec_per_s": fig.get("exec_per_s"), "forecast_cov_edges": fig.get("cov"),
               "forecast_crashes": len(crashes), "forecast_regressions": len(regs), "forecast_regressions_open": len(still)}
    body = ["", "**Second target: `c_core/fuzz/fuzz_forecast.c` (wxa_forecast)**, "
            f"{seconds} s on the {len(seeds)} seeds of `c_core/fuzz/corpus_forecast/` "
            "(`evidence/make_corpus_forecast.py`); contract: valid status, const inputs untouched, on ok the "
            "counts of scan 2 and every vertex finite (WXA-REQ-031), a repeated call identical.", "",
            md_table(["figure", "value"], [["executions", fig.get("executions", "?")], ["exec/s", fig.get("exec_per_s", "?")],
                                          ["coverage (edges)", fig.get("cov", "?")], ["crashes", len(crashes)],
                                          ["regression inputs (`c_core/fuzz/regressions_forecast/`)", len(regs)],
                                          ["regressions still crashing", ", ".join(still) or "none"],
                                          ["exit status", rc], ["wall time s", f"{wall:.0f}"]]),
            "", "```", " ".join(bcmd), " ".join(rcmd), "```"]
    return ok, figures, body


def run(ctx: Context) -> Check:
    out = ctx.dir(NAME)
    corpus, artifacts, seeds = fresh_corpus(out)
    version = version_of([CLANG, "--version"])

    if shutil.which(CLANG) is None:
        return Check(NAME, False, {"clang": "not found"}, f"`{CLANG}` not found: the fuzzer cannot be built.")
    bcmd, b = build(out)
    (out / "build.log").write_text(f"$ {' '.join(bcmd)}\n# exit {b.returncode}\n{b.stdout}{b.stderr}")
    if b.returncode != 0:
        return Check(NAME, False, {"build": "failed"},
                     f"build failed:\n\n```\n{' '.join(bcmd)}\n{(b.stdout + b.stderr)[-3000:]}\n```")
    exe = out / "fuzz_plan"

    total = int(ctx.fuzz_seconds)
    seconds = total - total // 2            # the fuzz time is split between the two targets
    rcmd, text, rc, wall = fuzz_run(exe, out, corpus, artifacts, seconds)
    fig = parse_run(text)
    crashes = sorted(p.name for p in artifacts.iterdir() if p.is_file())
    corpus_files = [p for p in corpus.iterdir() if p.is_file()]
    regs, reg_rows, reg_open = replay_regressions(exe, out)

    passed = rc == 0 and not crashes and not reg_open and "executions" in fig and fig["executions"] > 0
    figures = figures_of(fig, seconds, seeds, corpus_files, crashes, regs, reg_open)
    body = run_body(fig, version, seconds, seeds, corpus_files, crashes, rc, wall, bcmd, rcmd)
    body += findings_body(text, artifacts, crashes, regs, reg_rows, reg_open)
    fc_ok, fc_figures, fc_body = forecast_target(out / "forecast", max(total // 2, 1))
    figures.update(fc_figures)
    body += fc_body
    return Check(NAME, passed and fc_ok, figures, "\n".join(body))
