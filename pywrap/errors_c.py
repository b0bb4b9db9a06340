"""The C core's located error (wxa_result_t.err, WXA-REQ-032) -> the WxaError the Python
engine raises for the same input: the same code, the same field string, the same message.

The field, the offending value and the limits come from the C; the few message parts the C
cannot know (the caller's original integer or string before the binding clamped it into a
uint32_t) come from the scenario."""

from __future__ import annotations

from typing import Any

from wxavoid.spec.core.errors import AXIS_NONE, FIELD_NAMES, STATUS_NAMES, STATUS_TEXT, WxaError, count_message, field_text
from wxavoid.spec.core.forecast import forecast_detail
from wxavoid.spec.core.params import OBSTACLE_TESTS, PARAM_RANGES, PlannerSpec
from wxavoid.spec.core.scenario import Scenario


def status_name(code: int) -> str:
    """The status name of a C status code (wxavoid.spec.core.errors.STATUS_NAMES); "internal" for a
    code the table does not hold."""
    return STATUS_NAMES[code] if 0 <= code < len(STATUS_NAMES) else "internal"


def _detail(name: str, field: str, err: Any, scn: Scenario, spec: PlannerSpec) -> str:
    v, lo, hi = float(err.value), float(err.lo), float(err.hi)
    simple: dict[str, Any] = {   # lazy: only the status's own message is formatted
        "nonfinite": lambda: f"must be finite, got {v!r}",
        "coordinate_range": lambda: f"{v!r} outside [{lo!r}, {hi!r}]",
        "cell_degenerate": lambda: "is degenerate",
        "cell_nonconvex": lambda: "is not convex",
        "degenerate_leg": lambda: "coincides with source",
        "active_unreachable": lambda: "the target cannot be reached by forward moves from this node",
        "leg_too_long": lambda: (f"leg of {v:.1f} m needs more than {spec.max_grid_side} nodes per side "
                         f"at d_corr = {scn.params.d_corr_m} m"),
    }
    if name in simple:
        return simple[name]()
    if name in ("forecast_count", "too_many_cells", "too_many_vertices"):
        return count_message(name, int(v), int(hi))
    if name == "param_range" and field in PARAM_RANGES:
        return f"{v!r} outside {PARAM_RANGES[field].text()}"
    if name == "param_range" and field == "n_intent":
        return f"{scn.params.n_intent!r} outside [1, {int(hi)}] (integer)"
    if name == "param_range" and field == "obstacle_test":
        return f"{scn.params.obstacle_test!r} not one of {OBSTACLE_TESTS}"
    if name == "active_off_grid":
        return f"no grid node within {hi} m" if hi == spec.active_tol_m else "lies outside the leg's grid"
    if name == "previous_invalid":
        return "needs a previous waypoint" if field == "radar_rule" else f"within {lo} m of active: no incoming heading"
    return STATUS_TEXT.get(name, "unknown status") + " (C core)"


def _where(err: Any) -> tuple[str, str]:
    """(field name, field string) of a wxa_error_t."""
    fid = int(err.field)
    field = FIELD_NAMES[fid] if 0 <= fid < len(FIELD_NAMES) else "none"
    axis = int(err.axis) if int(err.axis) in (0, 1) else AXIS_NONE
    return field, field_text(field, int(err.forecast), int(err.cell_index), int(err.vertex), axis)


def located_error(name: str, err: Any, scn: Scenario, spec: PlannerSpec) -> WxaError:
    """WxaError(code, field, message) from a failed wxa_plan's status name and result->err."""
    field, where = _where(err)
    return WxaError(name, "scenario" if field == "none" else where, _detail(name, field, err, scn, spec))


def forecast_error(name: str, err: Any, args: dict[str, Any]) -> WxaError:
    """WxaError(code, field, message) from a failed wxa_forecast's status name and err; `args`:
    the caller's T_s, dT_s, lead_s, gate_mps and n by field name (as the caller gave them)."""
    field, where = _where(err)
    if field == "none":
        return WxaError(name, "forecast", STATUS_TEXT.get(name, "unknown status") + " (C core)")
    value = args[field] if field in args else (int(err.value) if field in ("scan", "scan_cell") else float(err.value))
    return WxaError(name, where, forecast_detail(name, field, value, float(err.lo), float(err.hi)))
