"""Issue 14, CLI: provenance and deterministic JSON, --version, --timings, the simulate trajectory,
errors for a missing file, a closed pipe, train-dql's log, option help, progress bars, plan files
given to simulate."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pytest

from wxavoid.pywrap.cli import main, parser
from wxavoid.pywrap.cli.planners import log_rows
from wxavoid.spec.core.params import SPECS

ROOT = Path(__file__).resolve().parents[2]
THESIS = str(ROOT / "examples" / "thesis_4_11.json")
SIM = str(ROOT / "examples" / "sim_4_11.json")
LOCAL = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 120000.0], "forecasts": [[
    {"x": [-8000.0, 9000.0, 9000.0, -8000.0], "y": [50000.0, 50000.0, 70000.0, 70000.0]}]]}


def _run(argv: list[str], capsys: pytest.CaptureFixture) -> tuple[int, str, str]:
    code = main(argv)
    io = capsys.readouterr()
    return code, io.out, io.err


def test_plan_json_has_provenance_and_is_the_same_bytes_every_run(capsys: pytest.CaptureFixture) -> None:
    runs = [_run(["plan", THESIS, "--engine", e], capsys) for e in ("c", "c", "python")]
    assert runs[0] == runs[1]
    res = json.loads(runs[0][1])
    assert res["provenance"] == {"package": "wxavoid", "version": res["provenance"]["version"], "spec": "default",
                                 "spec_digest": SPECS["default"].digest(), "engine": "c", "algorithm": "astar"}
    assert "timings" not in res
    other = json.loads(runs[2][1])
    assert other["provenance"]["engine"] == "python"
    assert {k: v for k, v in other.items() if k != "provenance"} == {k: v for k, v in res.items() if k != "provenance"}
    code, out, _ = _run(["plan", THESIS, "--timings"], capsys)
    assert json.loads(out)["timings"]["plan_s"] > 0.0


def test_version_names_package_version_and_spec_digests(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    out = capsys.readouterr().out
    import wxavoid

    assert exc.value.code == 0 and out.startswith(f"wxavoid {wxavoid.__version__} ")
    assert all(spec.digest() in out for spec in SPECS.values())


def test_simulate_json_is_deterministic_and_has_the_trajectory(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    a, b, t = tmp_path / "a.json", tmp_path / "b.json", tmp_path / "t.json"
    for out, extra in ((a, []), (b, []), (t, ["--timings"])):
        code, text, _ = _run(["simulate", SIM, "--json", str(out)] + extra, capsys)
        assert code == 0
    assert a.read_bytes() == b.read_bytes()
    s, st = json.loads(a.read_text()), json.loads(t.read_text())
    assert "plan_time_s" not in s and len(st["plan_time_s"]["per_call"]) == s["plans"]
    tr = s["trajectory"]
    assert len(tr["t_s"]) == len(tr["at"]) == len(tr["heading_deg"]) > 10
    assert tr["at"][0] == pytest.approx([9.2, 47.5]) and tr["t_s"][-1] == s["flight_time_s"]
    assert all(0.0 <= h < 360.0 for h in tr["heading_deg"])
    assert s["provenance"]["engine"] == "c" and s["provenance"]["spec_digest"] == SPECS["default"].digest()
    assert s["warnings"] == []


def test_a_missing_file_prints_the_error_json(capsys: pytest.CaptureFixture) -> None:
    code, out, err = _run(["plan", "/nonexistent/leg.json"], capsys)
    assert code == 2 and json.loads(out)["status"] == "no_file" and "No such file" in err


@pytest.mark.parametrize("argv", [["plan", "{deep}"], ["simulate", "{deep}"], ["fly", "{deep}"],
                                  ["plan", THESIS, "--weather", "{deep}"]])
def test_json_nested_too_deeply_is_an_input_error_not_a_traceback(argv: list[str], tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture) -> None:
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    code, out, err = _run([a.replace("{deep}", str(deep)) for a in argv], capsys)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "nested too deeply" in lines[0] and "Traceback" not in err


@pytest.mark.parametrize("flag", ["--plot", "--html", "--kml", "--gpx", "--waypoints-csv", "--geojson"])
def test_an_unwritable_output_names_its_flag(flag: str, capsys: pytest.CaptureFixture) -> None:
    code, out, err = _run(["plan", THESIS, "--quiet", flag, "/proc/wxavoid-no-such/out.file"], capsys)
    assert code == 2 and flag in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("argv", [["simulate", SIM, "--quiet"], ["fly", THESIS]])
def test_an_unwritable_json_output_names_its_flag_and_keeps_the_old_file(argv: list[str], tmp_path: Path,
                                                                         capsys: pytest.CaptureFixture) -> None:
    """--json goes through a temporary file: an unwritable path is exit 2 naming --json (no traceback),
    and a good path replaced later is whole (the old bytes until the rename)."""
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    code, _, err = _run([*argv, "--json", str(blocker / "out.json")], capsys)
    assert code == 2 and "--json" in err and "unwritable_output" in err and "Traceback" not in err
    good = tmp_path / "out.json"
    good.write_text("old")
    assert _run([*argv, "--json", str(good)], capsys)[0] == 0
    assert json.loads(good.read_text()) and not list(tmp_path.glob(".out.json.*"))


@pytest.mark.parametrize("argv, flag", [
    (["forecast", "a.geojson", "b.geojson", "--dt-s", "-5", "--out", "x"], "--dt-s"),
    (["replay", THESIS, "--scans", "a.h5", "--start", "2018-08-24T18:30:00Z", "--speed-kt", "0"], "--speed-kt"),
    (["plan", THESIS, "--scans", "a.h5", "--spacing-km", "nan"], "--spacing-km"),
    (["plan", THESIS, "--scans", "a.h5", "--latency-s", "-1"], "--latency-s"),
    (["simulate", SIM, "--step", "inf"], "--step")])
def test_a_bad_number_names_the_flag_and_its_unit(argv: list[str], flag: str, capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as exc:
        parser().parse_args(argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and f"argument {flag}: must be a finite number" in err and "(" in err


def test_a_closed_pipe_ends_quietly() -> None:
    proc = subprocess.Popen([sys.executable, "-m", "wxavoid.pywrap", "plan", THESIS, "--waypoints"], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()                                  # the reader is gone before the first line
    err = proc.stderr.read().decode()
    assert proc.wait() == 141 and "Traceback" not in err and "BrokenPipeError" not in err


@pytest.mark.parametrize("n", [0, 1, 9, 10, 11, 50, 51, 3000])
def test_train_dql_prints_each_log_row_once(n: int) -> None:
    rows = log_rows(n)
    assert rows == sorted(set(rows)) and (not n or rows[-1] == n - 1) and len(rows) <= 11


def _options(name: str) -> dict[str, argparse.Action]:
    sub = next(a for a in parser()._actions if isinstance(a, argparse._SubParsersAction))
    return {opt: act for act in sub.choices[name]._actions for opt in act.option_strings}


@pytest.mark.parametrize("cmd", ["plan", "simulate", "train-dql", "bench-planners"])
def test_every_option_has_help(cmd: str) -> None:
    missing = [o for o, act in _options(cmd).items() if not act.help and o not in ("-h", "--help")]
    assert missing == []
    assert "--quiet" in _options(cmd)


def test_simulate_warns_about_a_plan_file(capsys: pytest.CaptureFixture) -> None:
    code, out, err = _run(["simulate", THESIS], capsys)
    assert code == 0 and "warning: plan_scenario" in err and "static" in err


def test_simulate_bar_is_tqdm_and_off_unless_asked(capsys: pytest.CaptureFixture) -> None:
    code, _, err = _run(["simulate", SIM, "--progress"], capsys)
    assert code == 0 and "simulating [" in err and "100.0%" in err and "#" * 40 in err
    code, _, err = _run(["simulate", SIM], capsys)           # stderr is not a terminal here
    assert code == 0 and "simulating" not in err


def test_nlp_plan_shows_a_bar_over_its_planning_steps(tmp_path: Path, capsys: pytest.CaptureFixture,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    """The bar is fed by the planner's own progress hook (wxavoid.pywrap.plan(progress=...)), not by
    replacing one of its functions."""
    import wxavoid.pywrap
    import wxavoid.pywrap.cli.plan as cli_plan
    from wxavoid.spec.planners import nlp

    f = tmp_path / "leg.json"
    f.write_text(json.dumps(LOCAL))
    before = dict(vars(nlp))
    monkeypatch.setattr(cli_plan, "enabled", lambda quiet: not quiet)
    code, out, err = _run(["plan", str(f), "--algorithm", "nlp"], capsys)
    assert code == 0 and "nlp: planning steps" in err and json.loads(out)["provenance"]["algorithm"] == "nlp"
    assert dict(vars(nlp)) == before                          # nothing of the planner was replaced
    calls: list[tuple[int, int]] = []
    res = wxavoid.pywrap.plan(LOCAL, algorithm="nlp", progress=lambda d, m: calls.append((d, m)))
    assert calls and [d for d, _ in calls] == sorted(d for d, _ in calls) and all(d <= m for d, m in calls)
    assert res["status"] == "ok"
    code, out, err = _run(["plan", str(f), "--algorithm", "nlp", "--quiet"], capsys)
    assert code == 0 and err == ""


def test_train_dql_shows_a_bar_over_its_iterations(capsys: pytest.CaptureFixture,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    import wxavoid.pywrap.cli.planners as cli_planners

    monkeypatch.setattr(cli_planners, "enabled", lambda quiet: not quiet)
    code, out, err = _run(["train-dql", "--iterations", "20", "--hidden", "8", "--eval", "0"], capsys)
    assert code == 0 and "training [" in err and "100.0%" not in out
    rows = [ln for ln in out.splitlines() if ln[:8].strip().isdigit()]
    assert len(rows) == len(set(rows))


def test_bench_planners_counts_its_steps_and_writes_provenance(tmp_path: Path, capsys: pytest.CaptureFixture,
                                                                monkeypatch: pytest.MonkeyPatch) -> None:
    import wxavoid.pywrap.cli.planners as cli_planners
    from wxavoid.pywrap import bench_planners

    def fake_run(a: argparse.Namespace, tick) -> int:       # the real one takes minutes
        bench_planners.problem(LOCAL, tick)
        bench_planners.best_time(lambda: None, 1, tick)
        Path(a.json).write_text(json.dumps({"end_to_end": {}}))
        return 0

    monkeypatch.setattr(bench_planners, "run", fake_run)
    monkeypatch.setattr(cli_planners, "enabled", lambda quiet: not quiet)
    out = tmp_path / "bench.json"
    code, _, err = _run(["bench-planners", "--json", str(out)], capsys)
    assert code == 0 and "bench-planners: 2 step" in err
    doc = json.loads(out.read_text())
    assert doc["end_to_end"] == {} and doc["provenance"]["package"] == "wxavoid"


def test_train_dql_evaluation_has_its_own_bar(capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch) -> None:
    import wxavoid.pywrap.cli.planners as cli_planners

    monkeypatch.setattr(cli_planners, "enabled", lambda quiet: not quiet)
    code, out, err = _run(["train-dql", "--iterations", "5", "--hidden", "8", "--eval", "5"], capsys)
    assert code == 0 and "held-out evaluation [" in err and "100.0%" in err
    assert sum(ln.startswith("held-out (5 random") for ln in out.splitlines()) == 2
