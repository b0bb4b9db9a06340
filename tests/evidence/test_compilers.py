"""The core built by gcc and by clang-19 gives bit-identical results (and both
equal the Python reference) on generated scenarios, both specs."""

from __future__ import annotations

import importlib.util

import pytest
from hypothesis import given, strategies as st

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.scenario import parse_scenario
from tests.support.strategies import scenarios

HAVE_CLANG = all(importlib.util.find_spec(f"wxavoid.pywrap._wxa_{s}_clang") is not None for s in SPECS)
pytestmark = pytest.mark.skipif(not HAVE_CLANG, reason="clang-19 build not present (make wrap-clang)")


def _outcome(engine, scn):
    try:
        return engine.plan(scn)
    except WxaError as exc:
        return exc.code


@pytest.mark.req("WXA-REQ-019", "WXA-REQ-021")
@pytest.mark.parametrize("spec", sorted(SPECS))
@given(data=st.data())
def test_gcc_and_clang_builds_are_bit_identical(spec, data):
    doc = data.draw(scenarios(SPECS[spec], max_cells=8))
    try:
        scn = parse_scenario(doc, SPECS[spec])
    except WxaError:
        return
    gcc = _outcome(wxavoid.pywrap.c_engine(spec), scn)
    clang = _outcome(wxavoid.pywrap.c_engine(spec, "clang"), scn)
    assert gcc == clang
    assert gcc == _outcome_python(doc, spec)


def _outcome_python(doc, spec):
    try:
        return wxavoid.pywrap.plan(doc, engine="python", spec=spec, warnings=False)   # c_engine results carry none
    except WxaError as exc:
        return exc.code
