"""C core ≡ Python reference on generated scenarios (both specs)."""

from __future__ import annotations

import math

import pytest
from hypothesis import event, given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.params import SPECS
from tests.support.strategies import scenarios


def _run(doc, engine, spec):
    try:
        return wxavoid.pywrap.plan(doc, engine=engine, spec=spec)
    except WxaError as exc:
        return {"status": exc.code}


def _assert_same(doc, spec):
    a, b = _run(doc, "c", spec), _run(doc, "python", spec)
    event(f"status {b['status']}")
    assert a["status"] == b["status"]
    if b["status"] == "ok":
        assert a["path_nodes"] == b["path_nodes"]
        assert math.isclose(a["cost"], b["cost"], rel_tol=1e-12, abs_tol=0.0)
        assert a == b                         # bit for bit: every coordinate and field
    return b


@pytest.mark.req("WXA-REQ-008", "WXA-REQ-009", "WXA-REQ-010", "WXA-REQ-013", "WXA-REQ-014", "WXA-REQ-015",
                 "WXA-REQ-016", "WXA-REQ-017", "WXA-REQ-018", "WXA-REQ-019", "WXA-REQ-020", "WXA-REQ-021",
                 "WXA-REQ-022", "WXA-REQ-023")
@given(st.data())
def test_c_equals_python_default_spec(data):
    doc = data.draw(scenarios(SPECS["default"]))
    _assert_same(doc, "default")


@pytest.mark.req("WXA-REQ-010", "WXA-REQ-020", "WXA-REQ-021", "WXA-REQ-022")
@given(st.data())
def test_c_equals_python_small_spec(data):
    doc = data.draw(scenarios(SPECS["small"], max_cells=8))
    _assert_same(doc, "small")


@pytest.mark.req("WXA-REQ-016")
@given(st.data(), st.floats(0.0, 5.0e10))
def test_c_equals_python_with_area_filter(data, a_wmin):
    doc = data.draw(scenarios(SPECS["default"], max_cells=6))
    doc["params"]["a_wmin_m2"] = a_wmin
    _assert_same(doc, "default")
