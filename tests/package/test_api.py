"""Issue 14, Python API: inputs as numpy arrays, tuples, (k, 2) cells, a path or a dict; errors say
what was expected; a typed, documented public surface; simulate takes a path or a dict."""

from __future__ import annotations

import inspect
import json
from pathlib import Path

import numpy as np
import pytest

import wxavoid.pywrap
import wxavoid
from wxavoid.spec.sim.scenario import load_sim_scenario

ROOT = Path(__file__).resolve().parents[2]
THESIS = ROOT / "examples" / "thesis_4_11.json"
SIM = ROOT / "examples" / "sim_4_11.json"


def _doc() -> dict:
    return json.loads(THESIS.read_text())


def _variants() -> list[dict]:
    d = _doc()
    c = d["forecasts"][0][0]
    ring = np.column_stack([c["lon"], c["lat"]])
    return [
        {**d, "source": tuple(d["source"]), "target": np.array(d["target"])},
        {**d, "forecasts": [[ring]]},                                              # (k, 2) array
        {**d, "forecasts": [[[tuple(v) for v in ring.tolist()]]]},                 # list of pairs
        {**d, "forecasts": ([{"lon": np.array(c["lon"]), "lat": tuple(c["lat"])}],)},
        {**d, "forecasts": [[{"lon": np.array(c["lon"], dtype=np.float32).astype(np.float64), "lat": c["lat"]}]]},
    ]


@pytest.mark.parametrize("engine", ["c", "python"])
def test_numpy_tuples_and_k2_cells_plan_as_the_json_lists(engine: str) -> None:
    ref = wxavoid.plan(_doc(), engine=engine)
    assert len(ref["waypoints"]) > 2
    for doc in _variants():
        assert wxavoid.plan(doc, engine=engine) == ref


def test_a_path_plans_as_its_dict() -> None:
    assert wxavoid.plan(THESIS) == wxavoid.plan(str(THESIS)) == wxavoid.plan(_doc())


def test_numpy_scalars_count_as_numbers() -> None:
    d = _doc()
    d["source"] = [np.float64(9.2), np.float32(47.5).item()]
    d["speed_kt"] = np.int64(180)
    assert wxavoid.plan(d)["status"] == "ok"


@pytest.mark.parametrize("bad, field, expected", [
    (42, "scenario", "a dict (the scenario JSON) or a path"),
    ({**_doc(), "source": np.array([1.0, 2.0, 3.0])}, "source", "must be a pair [x, y]"),
    ({**_doc(), "forecasts": [[np.zeros((4, 3))]]}, "forecasts[0][0]", "(k, 2) array"),
    ({**_doc(), "forecasts": "cells"}, "forecasts", "list of weather sets"),
    ({**_doc(), "source": [True, 1.0]}, "source[0]", "must be a number"),
])
def test_errors_name_the_field_and_what_was_expected(bad: object, field: str, expected: str) -> None:
    with pytest.raises(wxavoid.WxaError) as exc:
        wxavoid.plan(bad)
    assert exc.value.field == field and expected in str(exc.value)
    assert isinstance(exc.value, ValueError)


def test_missing_file_and_bad_json_are_errors(tmp_path: Path) -> None:
    with pytest.raises(wxavoid.WxaError) as exc:
        wxavoid.plan(tmp_path / "none.json")
    assert exc.value.code == "no_file"
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(wxavoid.WxaError) as exc:
        wxavoid.plan(tmp_path / "bad.json")
    assert exc.value.code == "bad_json"


@pytest.mark.parametrize("fld, kw", [("engine", {"engine": "fortran"}), ("spec", {"spec": "huge"}),
                                     ("algorithm", {"algorithm": "dijkstra"})])
def test_bad_choices_name_the_argument(fld: str, kw: dict) -> None:
    with pytest.raises(ValueError, match=f"^{fld}: "):
        wxavoid.plan(_doc(), **kw)


def test_simulate_takes_a_path_a_dict_or_a_sim_scenario() -> None:
    doc = json.loads(SIM.read_text())
    runs = [wxavoid.simulate(SIM), wxavoid.simulate(doc), wxavoid.simulate(load_sim_scenario(SIM))]
    summaries = [{k: v for k, v in r.summary.items() if k != "plan_time_s"} for r in runs]
    assert summaries[0] == summaries[1] == summaries[2]
    assert summaries[0]["status"] == "arrived"


def test_public_surface_is_listed_typed_and_documented() -> None:
    for mod in (wxavoid, wxavoid.pywrap):
        assert dir(mod) == sorted(mod.__all__)
        assert all(hasattr(mod, name) for name in mod.__all__)
        assert (Path(mod.__file__).parent / "py.typed").is_file()
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isfunction(obj):
                assert obj.__doc__ and obj.__doc__.strip(), f"{mod.__name__}.{name} has no docstring"
                assert "return" in inspect.get_annotations(obj), f"{mod.__name__}.{name} is untyped"
    assert wxavoid.plan is wxavoid.pywrap.plan and wxavoid.simulate is wxavoid.pywrap.simulate and wxavoid.forecast is wxavoid.pywrap.forecast
    assert isinstance(wxavoid.__version__, str) and wxavoid.__version__[0].isdigit()


def test_forecast_is_reachable_from_the_facade() -> None:
    sq = np.array([[0.0, 0.0], [1000.0, 0.0], [1000.0, 1000.0], [0.0, 1000.0]])
    sets = wxavoid.forecast([sq], [sq + [500.0, 0.0]], T_s=100.0, dT_s=100.0, n=2)
    assert len(sets) == 2 and np.allclose(sets[1][0], sq + [1500.0, 0.0])
