"""The budgets of wxa_planner.h (WXA-REQ-033) and the located-error field list (WXA-REQ-032)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import wxavoid.pywrap
from wxavoid.spec.core.errors import FIELD_NAMES
from wxavoid.spec.core.params import PARAM_RANGES, SPECS

GEN = Path(__file__).resolve().parents[2] / "c_core" / "generated"


def _macros(spec: str) -> dict[str, int]:
    text = (GEN / spec / "wxa_planner.h").read_text()
    upper = SPECS[spec].prefix.upper()                 # under the WXA_ names whatever the spec's prefix
    return {"WXA_" + m.group(1): int(m.group(2)) for m in re.finditer(rf"^#define {upper}(\w+) (\d+)u\b", text, re.M)}


@pytest.mark.req("WXA-REQ-033")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_header_sizes_are_the_compilers_sizeof(spec):
    ffi = wxavoid.pywrap.c_engine(spec).mod.ffi           # cffi compiled the header: its sizeof is the compiler's
    m = _macros(spec)
    for key, t in (("PROBLEM", "wxa_problem_t"), ("WORKSPACE", "wxa_workspace_t"), ("RESULT", "wxa_result_t"),
                   ("WEATHER", "wxa_weather_t")):
        assert m[f"WXA_SIZEOF_{key}"] == ffi.sizeof(t)
    assert m["WXA_SIZEOF_FORECAST_OUT"] == SPECS[spec].max_forecasts * ffi.sizeof("wxa_weather_t")


@pytest.mark.req("WXA-REQ-033")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_header_states_the_stack_and_expansion_bounds(spec):
    m, s = _macros(spec), SPECS[spec]
    assert m["WXA_MAX_EXPANDED"] == 3 * s.max_grid_side ** 2 + 1
    for fn in ("PLAN", "FORECAST", "PROJECT", "UNPROJECT", "PROBLEM_INIT", "PARAMS_DEFAULT", "STATUS_NAME", "SPEC_DIGEST"):
        assert m[f"WXA_STACK_BYTES_{fn}"] == s.max_stack_bytes


@pytest.mark.req("WXA-REQ-032")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_field_codes_are_one_list_for_both_engines(spec):
    assert FIELD_NAMES[10:20] == (*PARAM_RANGES, "n_intent", "obstacle_test", "radar_rule")
    assert FIELD_NAMES[20:25] == ("t_s", "dt_s", "lead_s", "gate_mps", "forecast_n")   # wxa_forecast_params_t's
    m = _macros(spec)
    assert [m[f"WXA_FIELD_{f.upper()}"] for f in FIELD_NAMES] == list(range(len(FIELD_NAMES)))
