"""Replay the fuzz seeds and every saved crash input through the fuzz harness.

The harness c_core/fuzz/fuzz_plan.c (its LLVMFuzzerTestOneInput) is linked with
the small replay driver c_core/fuzz/replay_main.c, built with gcc under ASan +
UBSan (always available; clang/libFuzzer is not needed), and run on:

- every seed of c_core/fuzz/corpus/: each must replay cleanly, and each
  seed's name states the status its first plan must answer (`ok_*` -> ok,
  `err_<status>*` -> that status), so the replay really decodes and plans;
- every input of c_core/fuzz/regressions/: each must replay cleanly, except
  those listed under "## OPEN" in its README.md (defects not fixed yet):
  those are strict expected failures, so a fix makes the test fail until the
  entry is removed;
- a self-test input that violates the contract on purpose: the replay must
  fail (the harness's traps reach the test).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FUZZ = ROOT / "c_core" / "fuzz"
SEEDS = FUZZ / "corpus"
REGRESSIONS = FUZZ / "regressions"
GEN = ROOT / "c_core" / "generated" / "default"
CC = shutil.which("gcc") or shutil.which("cc")
FLAGS = ["-std=c99", "-ffp-contract=off", "-fno-builtin-sin", "-fno-builtin-cos", "-Wall", "-Wextra", "-g", "-O1",
         "-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer",
         "-DWXA_FUZZ_SELFTEST=1"]
STATUS_NAMES = re.findall(r'^\s+"(\w+)",?$', (GEN / "wxa_planner.c").read_text(), re.M)


def open_defects() -> dict[str, str]:
    txt = (REGRESSIONS / "README.md").read_text()
    section = txt.split("## OPEN", 1)[1] if "## OPEN" in txt else ""
    return dict(re.findall(r"^([\w.+-]+): (.+)$", section, re.M))


def regression_inputs() -> list[Path]:
    return sorted(p for p in REGRESSIONS.iterdir() if p.is_file() and not p.name.startswith("README"))


@pytest.fixture(scope="module")
def replay(tmp_path_factory) -> Path:
    if CC is None:
        pytest.skip("no C compiler")
    exe = tmp_path_factory.mktemp("fuzz") / "replay_plan"
    cmd = [CC, *FLAGS, f"-I{GEN}", str(GEN / "wxa_planner.c"), str(FUZZ / "fuzz_plan.c"), str(FUZZ / "replay_main.c"),
           "-o", str(exe), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    return exe


def run_replay(exe: Path, files: list[Path]) -> subprocess.CompletedProcess:
    env = {"ASAN_OPTIONS": "detect_leaks=0:abort_on_error=1", "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1",
           "PATH": "/usr/bin:/bin"}
    return subprocess.run([str(exe), *map(str, files)], capture_output=True, text=True, timeout=120, env=env)


def expected_status(name: str) -> str | None:
    if name.startswith("ok_"):
        return "ok"
    if name.startswith("err_"):
        rest = name[4:]
        matches = [s for s in STATUS_NAMES if rest == s or rest.startswith(s + "_")]
        assert matches, f"seed {name}: no status name after err_"
        return max(matches, key=len)
    return None


def test_seed_corpus_replays_with_stated_statuses(replay):
    seeds = sorted(p for p in SEEDS.iterdir() if p.is_file())
    assert len(seeds) >= 20, "the seed corpus is missing (run python -m evidence.make_corpus)"
    assert sum(p.stat().st_size for p in seeds) < 200_000
    r = run_replay(replay, seeds)
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    got = dict(re.findall(r"^replay: \S*/([^/\s]+) \(\d+ bytes\) \.\.\. (\S+)$", r.stdout, re.M))
    assert len(got) == len(seeds), r.stdout[-2000:]
    assert re.search(rf"^replayed {len(seeds)} inputs", r.stdout, re.M)
    wrong = {n: (expected_status(n), s) for n, s in got.items() if expected_status(n) not in (None, s)}
    assert not wrong, f"seeds answering another status than their name states (want, got): {wrong}"
    statuses = set(got.values())
    assert "ok" in statuses and len(statuses - {"ok", "no-plan"}) >= 12, statuses
    m = re.search(r"^replayed \d+ inputs, (\d+) replans", r.stdout, re.M)
    assert m and int(m.group(1)) >= 1, "no seed exercises the replan contract"


def test_open_list_names_existing_inputs():
    names = {p.name for p in regression_inputs()}
    stale = set(open_defects()) - names
    assert not stale, f"README.md lists OPEN defects without an input file: {stale}"


def _regression_params():
    opened = open_defects()
    out = []
    for p in regression_inputs():
        marks = [pytest.mark.xfail(strict=True, reason=f"open defect: {opened[p.name]}")] if p.name in opened else []
        out.append(pytest.param(p, marks=marks, id=p.name))
    return out


@pytest.mark.parametrize("path", _regression_params())
def test_regression_input_replays_cleanly(replay, path):
    r = run_replay(replay, [path])
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]


def test_harness_traps_on_a_contract_violation(replay, tmp_path):
    bad = tmp_path / "selftest"
    bad.write_bytes(b"WXA_SELFTEST")
    r = run_replay(replay, [bad])
    assert r.returncode != 0
    assert "contract violated" in r.stderr


# ---- the wxa_forecast target (c_core/fuzz/fuzz_forecast.c), WXA-REQ-031 ----
SEEDS_FORECAST = FUZZ / "corpus_forecast"
REGRESSIONS_FORECAST = FUZZ / "regressions_forecast"


@pytest.fixture(scope="module")
def replay_forecast(tmp_path_factory) -> Path:
    if CC is None:
        pytest.skip("no C compiler")
    exe = tmp_path_factory.mktemp("fuzz") / "replay_forecast"
    cmd = [CC, *FLAGS, f"-I{GEN}", str(GEN / "wxa_planner.c"), str(FUZZ / "fuzz_forecast.c"), str(FUZZ / "replay_main.c"),
           "-o", str(exe), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    return exe


@pytest.mark.req("WXA-REQ-031")
def test_forecast_seeds_replay_with_stated_statuses(replay_forecast):
    seeds = sorted(p for p in SEEDS_FORECAST.iterdir() if p.is_file())
    assert len(seeds) >= 8, "run python -m evidence.make_corpus_forecast"
    r = run_replay(replay_forecast, seeds)
    assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
    got = dict(re.findall(r"^replay: \S*/([^/\s]+) \(\d+ bytes\) \.\.\. (\S+)$", r.stdout, re.M))
    assert len(got) == len(seeds)
    wrong = {n: (expected_status(n), s) for n, s in got.items() if expected_status(n) not in (None, s)}
    assert not wrong, wrong


@pytest.mark.req("WXA-REQ-031")
@pytest.mark.parametrize("path", sorted(p for p in REGRESSIONS_FORECAST.iterdir() if p.is_file() and not p.name.startswith("README")),
                         ids=lambda p: p.name)
def test_forecast_regression_input_replays_cleanly(replay_forecast, path):
    r = run_replay(replay_forecast, [path])
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert "forecast_nonfinite" in r.stdout


def test_forecast_seed_files_are_current():
    from evidence.make_corpus_forecast import regressions, seeds
    for sub, files in (("corpus_forecast", seeds()), ("regressions_forecast", regressions())):
        for name, data in files.items():
            assert (FUZZ / sub / name).read_bytes() == data, f"{sub}/{name}: run python -m evidence.make_corpus_forecast"
