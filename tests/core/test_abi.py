"""ABI check (WXA-REQ-035): the checked entry points refuse another spec's digest or struct sizes
and touch nothing; the header's macros pass the right ones (every other test goes through them)."""

from __future__ import annotations

import pytest

import wxavoid.pywrap
from wxavoid.spec.core.errors import FIELD_CODE, STATUS_CODE
from wxavoid.spec.core.params import SPECS

MISMATCH = STATUS_CODE["abi_mismatch"]


@pytest.mark.req("WXA-REQ-035")
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_wrong_digest_or_size_answers_abi_mismatch_and_writes_nothing(spec):
    eng = wxavoid.pywrap.c_engine(spec)
    ffi, lib = eng.mod.ffi, eng.mod.lib
    pb, ws, res = eng.problem, eng.workspace, eng.result
    sizes = (ffi.sizeof("wxa_problem_t"), ffi.sizeof("wxa_workspace_t"), ffi.sizeof("wxa_result_t"))
    digest = lib.WXA_ABI_DIGEST
    assert digest == int(SPECS[spec].digest()[:8], 16)
    res.status = 12345
    for args in ((digest ^ 1, *sizes), (digest, sizes[0] - 8, *sizes[1:]), (digest, sizes[0], sizes[1] + 8, sizes[2]),
                 (digest, *sizes[:2], sizes[2] * 2)):
        assert lib.wxa_plan_abi(pb, ws, res, *args) == MISMATCH
        assert res.status == 12345
    assert lib.wxa_problem_init_abi(pb, digest, sizes[0] + 1) == MISMATCH
    w = ffi.new("wxa_weather_t[5]")
    fp = ffi.new("wxa_forecast_params_t *")
    err = ffi.new("wxa_error_t *")
    err.field = 77
    fsizes = (ffi.sizeof("wxa_weather_t"), ffi.sizeof("wxa_forecast_params_t"), ffi.sizeof("wxa_error_t"))
    for bad in range(3):
        sz = [v - 8 if i == bad else v for i, v in enumerate(fsizes)]
        assert lib.wxa_forecast_abi(w, w + 1, fp, w + 2, err, digest, *sz) == MISMATCH
    assert lib.wxa_forecast_abi(w, w + 1, fp, w + 2, err, digest ^ 1, *fsizes) == MISMATCH
    assert err.field == 77                       # untouched
    assert lib.wxa_forecast_abi(w, w + 1, fp, w + 2, err, digest, *fsizes) == STATUS_CODE["param_range"]   # runs: t_s = 0
    assert err.field == FIELD_CODE["t_s"]
    assert lib.wxa_problem_init_abi(pb, digest, sizes[0]) == 0
    assert lib.wxa_plan_abi(pb, ws, res, digest, *sizes) == STATUS_CODE["forecast_count"]   # checked: runs
