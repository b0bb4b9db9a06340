"""The C binding's fast path (CEngine.fill_doc / try_plan_doc / plan_many and the API's fast
warnings) gives exactly what the validating path gives: the same result dict, the same
warnings, the same error (type, code, field, message) on valid and invalid documents."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest
from hypothesis import event, given, strategies as st

import wxavoid.pywrap
from wxavoid.pywrap import api, plan_warnings
from wxavoid.spec import WxaError
from wxavoid.spec.core.errors import STATUS_NAMES
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.scenario import parse_scenario
from studies.bench import bench_scenario
from tests.support.strategies import scenarios

SPEC = SPECS["default"]
ROOT = Path(__file__).resolve().parents[2]
ENG = wxavoid.pywrap.c_engine("default")


def slow_c(doc: Any, warnings: bool = True) -> dict[str, Any]:
    """The validating C path: parse_scenario, CEngine.fill, wxa_plan, located errors, warnings_of."""
    res = ENG.plan(parse_scenario(doc, SPEC))
    if warnings:
        res["warnings"] = api.warnings_of(parse_scenario(doc, SPEC))
    return res


def outcome(fn: Callable[[], Any]) -> Any:
    """A result, or what was raised: exception type, code and field (WxaError) and message."""
    try:
        return ("ok", fn())
    except Exception as exc:                      # noqa: BLE001 - any exception must match exactly
        return (type(exc).__name__, getattr(exc, "code", None), getattr(exc, "field", None), str(exc))


def _keys(doc: dict[str, Any]) -> tuple[str, str]:
    return ("x", "y") if doc.get("frame") == "local_m" else ("lon", "lat")


@st.composite
def valid_docs(draw: Any) -> dict[str, Any]:
    """Generated scenarios, with some speed_kt, d_corr_m / a_wmin_m2 overrides, integer
    coordinates, repeated weather sets and far-away weather (the fast warnings' fall-backs)."""
    doc = copy.deepcopy(draw(scenarios(SPEC, max_cells=8)))
    kx, ky = _keys(doc)
    if draw(st.booleans()):
        doc["speed_kt"] = draw(st.one_of(st.integers(60, 600), st.floats(60.0, 600.0)))
    if draw(st.integers(0, 3)) == 0:
        doc["params"]["d_corr_m"] = draw(st.sampled_from([18520, 20000.0, 25000.0]))
    if draw(st.integers(0, 5)) == 0:
        doc["params"]["a_wmin_m2"] = draw(st.sampled_from([0, 1.0e6, 1.0e9]))
    if doc.get("frame") == "local_m" and draw(st.integers(0, 3)) == 0:
        for ws in doc["forecasts"]:
            for c in ws:
                c[kx], c[ky] = [round(v) for v in c[kx]], [round(v) for v in c[ky]]
    fc = doc["forecasts"]
    if len(fc) > 1 and draw(st.booleans()):
        k = draw(st.integers(1, len(fc) - 1))
        fc[k] = copy.deepcopy(fc[k - 1])           # identical_forecasts
    if draw(st.integers(0, 5)) == 0:
        for ws in fc:                              # weather shifted far off the leg: leg_far_from_cells
            for c in ws:
                c[kx] = [v + (40.0 if kx == "lon" else 4.0e6) for v in c[kx]]
                if kx == "lon":
                    c[kx] = [v - 360.0 if v > 180.0 else v for v in c[kx]]
    return doc


BAD_VALUES = (True, False, None, "1.0", math.nan, -math.inf, 1e300, 10 ** 400, np.float64(1.5), np.int32(2),
              np.bool_(True), [1.0], 2 ** 70)


@st.composite
def invalid_docs(draw: Any) -> dict[str, Any]:
    """A generated scenario with one structural or value fault anywhere (the fast path must
    hand it to the validating path, or decide it the same way)."""
    doc = copy.deepcopy(draw(scenarios(SPEC, max_cells=6)))
    kx, ky = _keys(doc)
    cells = [c for ws in doc["forecasts"] for c in ws]
    how = draw(st.sampled_from(("coord", "point", "container", "cell_keys", "lengths", "top_keys", "param",
                                "speed", "counts", "frame")))
    bad = draw(st.sampled_from(BAD_VALUES))
    if how == "coord" and cells:
        c = draw(st.sampled_from(cells))
        c[draw(st.sampled_from((kx, ky)))][draw(st.integers(0, len(c[kx]) - 1))] = bad
    elif how == "point":
        spot = draw(st.sampled_from(("source", "target", "active", "previous")))
        if spot in doc:
            doc[spot][draw(st.integers(0, 1))] = bad
        else:
            doc[spot] = draw(st.sampled_from((bad, [0.0], [1.0, 2.0, 3.0], (doc["source"][0], doc["source"][1]))))
    elif how == "container":
        spot = draw(st.sampled_from(("forecasts", "set", "xs", "cell", "source")))
        if spot == "forecasts":
            doc["forecasts"] = draw(st.sampled_from((tuple(doc["forecasts"]), {}, None, [])))
        elif spot == "set":
            k = draw(st.integers(0, len(doc["forecasts"]) - 1))
            doc["forecasts"][k] = draw(st.sampled_from((tuple(doc["forecasts"][k]), None, {"x": 1})))
        elif spot == "xs" and cells:
            c = draw(st.sampled_from(cells))
            c[kx] = draw(st.sampled_from((tuple(c[kx]), np.asarray(c[kx]), None, 1.0)))
        elif spot == "cell" and cells:
            k = next(i for i, ws in enumerate(doc["forecasts"]) if ws)
            c = doc["forecasts"][k][0]
            doc["forecasts"][k][0] = draw(st.sampled_from((np.column_stack([c[kx], c[ky]]),
                                                           [list(p) for p in zip(c[kx], c[ky])], None)))
        else:
            doc["source"] = np.asarray(doc["source"])
    elif how == "cell_keys" and cells:
        c = draw(st.sampled_from(cells))
        what = draw(st.sampled_from(("extra", "missing", "other_frame")))
        if what == "extra":
            c["z"] = [0.0] * len(c[kx])
        elif what == "missing":
            del c[ky]
        else:
            c["x" if kx == "lon" else "lon"] = c.pop(kx)
    elif how == "lengths" and cells:
        c = draw(st.sampled_from(cells))
        c[ky] = c[ky][:-1] if draw(st.booleans()) else c[ky] + [c[ky][0]]
    elif how == "top_keys":
        if draw(st.booleans()):
            doc["colour"] = 1
        else:
            del doc[draw(st.sampled_from(("source", "target", "forecasts")))]
    elif how == "param":
        name = draw(st.sampled_from(("zeta_c", "d_corr_m", "n_intent", "obstacle_test", "radar_rule", "a_wmin_m2",
                                     "colour")))
        doc["params"][name] = bad
        if draw(st.integers(0, 4)) == 0:
            doc["params"] = draw(st.sampled_from(([], None, "x")))
    elif how == "speed":
        doc["speed_kt"] = draw(st.sampled_from((bad, 0, -5.0, 1e-9)))
    elif how == "counts":
        what = draw(st.sampled_from(("sets", "cells", "vertices")))
        if what == "sets":
            doc["forecasts"] = doc["forecasts"] + [[] for _ in range(SPEC.max_forecasts)]
        elif what == "cells" and cells:
            doc["forecasts"][0] = [copy.deepcopy(cells[0]) for _ in range(SPEC.max_cells + 1)]
        elif cells:
            c = cells[0]
            m = SPEC.max_vertices + 1
            r = 1e-3 if kx == "lon" else 100.0
            c[kx] = [c[kx][0] + r * math.cos(2 * math.pi * i / m) for i in range(m)]
            c[ky] = [c[ky][0] + r * math.sin(2 * math.pi * i / m) for i in range(m)]
    elif how == "frame":
        doc["frame"] = draw(st.sampled_from(("geo" if kx == "x" else "local_m", "GEO", None, 1)))
    return doc


def _assert_same_ways(doc: dict[str, Any]) -> Any:
    """wxavoid.pywrap.plan(engine="c") and plan_many against the validating C path (with and without warnings)."""
    fast = outcome(lambda: wxavoid.pywrap.plan(doc, engine="c"))
    assert fast == outcome(lambda: slow_c(doc))
    assert outcome(lambda: wxavoid.pywrap.plan(doc, engine="c", warnings=False)) == outcome(lambda: slow_c(doc, False))
    many = outcome(lambda: wxavoid.pywrap.plan_many([doc, doc]))
    one = outcome(lambda: slow_c(doc, False))
    assert many == (("ok", [one[1], one[1]]) if one[0] == "ok" else one)
    return fast


@given(valid_docs())
def test_fast_path_equals_the_validating_path_and_the_reference_on_valid_documents(doc: dict[str, Any]) -> None:
    fast = _assert_same_ways(doc)
    ref = outcome(lambda: wxavoid.pywrap.plan(doc, engine="python"))
    assert fast == ref                              # the Python reference: result, warnings, or error
    event(f"outcome {fast[0] if fast[0] != 'ok' else 'ok'}")
    if fast[0] == "ok":
        assert ENG.try_plan_doc(doc) is not None   # plain lists of numbers: the fast path decided it
        w = plan_warnings.fast(doc, ENG, "default")
        event("fast warnings decided" if w is not None else "fast warnings fell back")
        if w is not None:
            assert w == fast[1]["warnings"]


@given(invalid_docs())
def test_fast_path_errors_equal_the_validating_path_on_invalid_documents(doc: dict[str, Any]) -> None:
    got = _assert_same_ways(doc)
    event(f"outcome {got[0]} {got[1]}" if got[0] != "ok" else "ok")


@pytest.mark.parametrize("doc", [bench_scenario(), bench_scenario(3, 30, 12),
                                 json.loads((ROOT / "examples" / "thesis_4_11.json").read_text())],
                         ids=["bench_scenario", "30_cells", "thesis_4_11"])
def test_bench_documents_take_the_fast_path_and_equal_the_reference(doc: dict[str, Any]) -> None:
    res = ENG.try_plan_doc(doc)
    assert res is not None
    assert res == slow_c(doc, False)
    w = plan_warnings.fast(doc, ENG, "default")
    assert w is not None and w == api.warnings_of(parse_scenario(doc, SPEC))
    assert wxavoid.pywrap.plan(doc, engine="c") == wxavoid.pywrap.plan(doc, engine="python")


def test_fast_fill_leaves_no_trace_of_the_previous_document() -> None:
    """A big document then a small one: the small one plans as on a fresh engine."""
    small = json.loads((ROOT / "examples" / "thesis_4_11.json").read_text())
    big = bench_scenario(3, 30, 12)
    expect = slow_c(small, False)
    ENG.try_plan_doc(big)
    assert ENG.try_plan_doc(small) == expect
    assert wxavoid.pywrap.plan_many([big, small, big]) == [slow_c(big, False), expect, slow_c(big, False)]


def test_a_failed_plan_raises_the_located_error_of_the_validating_path() -> None:
    doc = bench_scenario()
    doc["forecasts"][1][2]["lat"][3] = math.nan
    assert ENG.try_plan_doc(doc) is None
    with pytest.raises(WxaError) as info:
        wxavoid.pywrap.plan(doc)
    assert (info.value.code, info.value.field) == ("nonfinite", "forecasts[1][2].vertex[3][1]")
    assert outcome(lambda: wxavoid.pywrap.plan_many([bench_scenario(), doc])) == outcome(lambda: slow_c(doc))


@st.composite
def array_batches(draw: Any) -> list[dict[str, Any]]:
    """1..4 generated scenarios of one frame with the first one's params and speed, no active or
    previous point; sometimes one vertex made NaN (that leg fails alone)."""
    geo = draw(st.booleans())
    docs = [copy.deepcopy(draw(scenarios(SPEC, max_cells=6, geo=geo, active=False, previous=False)))
            for _ in range(draw(st.integers(1, 4)))]
    speed = draw(st.one_of(st.none(), st.floats(60.0, 600.0)))
    for d in docs:
        d["params"] = docs[0]["params"]
        if speed is not None:
            d["speed_kt"] = speed
    cells = [c for d in docs for ws in d["forecasts"] for c in ws]
    if cells and draw(st.integers(0, 3)) == 0:
        c = draw(st.sampled_from(cells))
        c["lat" if geo else "y"][0] = math.nan
    return docs


@given(array_batches())
def test_plan_arrays_gives_each_leg_the_plan_of_its_scenario(docs: list[dict[str, Any]]) -> None:
    from studies.bench import as_arrays

    out = wxavoid.pywrap.plan_arrays(**as_arrays(docs))
    for b, doc in enumerate(docs):
        got = outcome(lambda: slow_c(doc, False))
        if got[0] != "ok":
            event(f"leg fails: {got[1]}")
            assert STATUS_NAMES[out["status"][b]] == got[1] and out["n_path"][b] == 0 and out["cost"][b] == 0.0
            continue
        res, n_path, n_w = got[1], int(out["n_path"][b]), int(out["n_waypoints"][b])
        path = out["path"][b]
        assert out["status"][b] == 0 and not path[n_path:].any()
        assert path[:n_path].tolist() == res["path"] and out["path_nodes"][b, :n_path].tolist() == res["path_nodes"]
        assert path[1:1 + int(out["n_planned"][b])].tolist() == res["planned"]
        assert path[out["waypoint_index"][b, :n_w]].tolist() == res["waypoints"]
        assert (float(out["cost"][b]), bool(out["through_weather"][b]), int(out["expanded"][b])) == \
            (res["cost"], res["through_weather"], res["expanded"])
        assert {"n": int(out["n"][b]), "spacing_m": float(out["spacing_m"][b]), "dt_s": float(out["dt_s"][b])} \
            == res["grid"]


def test_plan_arrays_rejects_bad_shapes_and_counts() -> None:
    from studies.bench import as_arrays

    good = as_arrays([bench_scenario()])
    bad = [{"source": np.zeros((1, 3))}, {"cells": good["cells"][..., :1]},
           {"n_cells": good["n_cells"] + 100}, {"n_vertices": good["n_vertices"].astype(float)},
           {"cells": np.zeros((1, SPEC.max_forecasts + 1, 1, 3, 2)),
            "n_cells": np.zeros((1, SPEC.max_forecasts + 1), int),
            "n_vertices": np.zeros((1, SPEC.max_forecasts + 1, 1), int)},
           {"n_forecasts": np.full(1, SPEC.max_forecasts + 1)}, {"frame": "polar"}]
    for change in bad:
        with pytest.raises(WxaError) as info:
            wxavoid.pywrap.plan_arrays(**{**good, **change})
        assert info.value.code == "bad_argument"
    with pytest.raises(WxaError) as info:
        wxavoid.pywrap.plan_arrays(**{**good, "params": {"zeta_c": True}})
    assert (info.value.code, info.value.field) == ("bad_scenario", "params.zeta_c")
