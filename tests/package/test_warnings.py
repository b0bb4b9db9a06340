"""Issue 14, result warnings: leg far from every cell, swapped-looking lon/lat, cells filtered by
area, identical forecast sets; computed above the core, the same for both engines."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import wxavoid

THESIS = Path(__file__).resolve().parents[2] / "examples" / "thesis_4_11.json"


def _doc() -> dict:
    return json.loads(THESIS.read_text())


def _codes(doc: dict, engine: str = "c") -> list[str]:
    return [w["code"] for w in wxavoid.plan(doc, engine=engine)["warnings"]]


def _swap_leg(d: dict) -> dict:
    return {**d, "source": d["source"][::-1], "target": d["target"][::-1]}


def _swap_cells(d: dict) -> dict:
    return {**d, "forecasts": [[{"lon": c["lat"], "lat": c["lon"]} for c in ws] for ws in d["forecasts"]]}


def test_a_well_formed_scenario_has_no_warnings() -> None:
    assert _codes(_doc()) == [] and _codes(_doc(), "python") == []


@pytest.mark.parametrize("swap", [_swap_leg, _swap_cells])
def test_swapped_lon_lat_warns_that_leg_and_cells_would_meet(swap) -> None:
    doc = swap(_doc())
    res = wxavoid.plan(doc)
    assert res["through_weather"] is False and len(res["waypoints"]) == 2     # the straight leg: nothing on it
    assert [w["code"] for w in res["warnings"]] == ["leg_far_from_cells", "swapped_coordinates"]
    assert "swapped" in res["warnings"][1]["message"]


def test_far_cells_that_no_swap_explains_warn_only_far() -> None:
    d = _doc()
    d["forecasts"] = [[{"lon": [x + 20.0 for x in c["lon"]], "lat": c["lat"]} for c in d["forecasts"][0]]]
    assert _codes(d) == ["leg_far_from_cells"]


def test_a_leg_whose_lon_exceeds_90_is_never_called_swapped() -> None:
    d = {"source": [100.0, 10.0], "target": [101.0, 11.0],
         "forecasts": [[{"lon": [150.0, 150.5, 150.5, 150.0], "lat": [10.2, 10.2, 10.6, 10.6]}]]}
    assert _codes(d) == ["leg_far_from_cells"]


def test_cells_below_a_wmin_are_reported() -> None:
    d = _doc()
    d["params"] = {"a_wmin_m2": 1.0e12}
    res = wxavoid.plan(d)
    assert [w["code"] for w in res["warnings"]] == ["cells_filtered"]
    assert res["warnings"][0]["field"] == "forecasts[0]" and "1 of 1" in res["warnings"][0]["message"]
    assert len(res["waypoints"]) == 2                                          # the cell really was ignored
    d["params"] = {"a_wmin_m2": 1.0}
    assert _codes(d) == []


def test_identical_forecast_sets_are_reported() -> None:
    d = _doc()
    d["forecasts"] = d["forecasts"] * 3
    res = wxavoid.plan(d)
    assert [(w["code"], w["field"]) for w in res["warnings"]] == [
        ("identical_forecasts", "forecasts[1]"), ("identical_forecasts", "forecasts[2]")]


def test_both_engines_and_every_algorithm_give_the_same_warnings() -> None:
    d = _swap_leg(_doc())
    d["forecasts"] = d["forecasts"] * 2
    ref = wxavoid.plan(d, engine="c")["warnings"]
    assert len(ref) == 3
    assert wxavoid.plan(d, engine="python")["warnings"] == ref
    assert wxavoid.plan(d, algorithm="rrt-astar")["warnings"] == ref


def test_the_cli_prints_one_stderr_line_per_warning(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from wxavoid.pywrap.cli import main

    f = tmp_path / "swapped.json"
    f.write_text(json.dumps(_swap_leg(_doc())))
    assert main(["plan", str(f)]) == 0
    io = capsys.readouterr()
    assert len(json.loads(io.out)["warnings"]) == 2
    lines = [ln for ln in io.err.splitlines() if ln.startswith("wxavoid: warning: ")]
    assert len(lines) == 2 and "swapped_coordinates" in lines[1]
    assert main(["plan", str(f), "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_warnings_can_be_left_out_for_timing() -> None:
    d = _swap_leg(_doc())
    res = wxavoid.plan(d, warnings=False)
    assert "warnings" not in res and res["path"] == wxavoid.plan(d)["path"]


@pytest.mark.parametrize("engine, algorithm", [("python", "astar"), ("c", "astar"), ("python", "rrt-astar")])
def test_a_plan_parses_and_prepares_its_document_once(monkeypatch, engine, algorithm) -> None:
    """wxavoid.pywrap.plan with every warning check (a_wmin_m2 > 0 sends the C fast path's warnings the full
    way): one parse_scenario and one prepare per plan, warnings included (the C core prepares its own)."""
    from wxavoid.pywrap import api, plan_warnings
    from wxavoid.spec.core import problem

    calls = {"parse": 0, "prepare": 0}

    def counting(name, fn):
        def wrapped(*a, **k):
            calls[name] += 1
            return fn(*a, **k)
        return wrapped

    monkeypatch.setattr(api, "parse_scenario", counting("parse", api.parse_scenario))
    monkeypatch.setattr(api, "prepare", counting("prepare", api.prepare))
    monkeypatch.setattr(problem, "prepare", counting("prepare", problem.prepare))
    monkeypatch.setattr(plan_warnings, "prepare", counting("prepare", plan_warnings.prepare))
    doc = {**_doc(), "params": {**_doc().get("params", {}), "a_wmin_m2": 1.0}}
    res = wxavoid.plan(doc, engine=engine, algorithm=algorithm)
    assert "warnings" in res
    assert calls == {"parse": 1, "prepare": 1}, calls
