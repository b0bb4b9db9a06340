"""Status codes shared by the Python reference and the generated C core.

The order of STATUS_NAMES fixes the numeric C codes (index = code)."""

from __future__ import annotations

STATUS_NAMES: tuple[str, ...] = (
    "ok",
    "null_pointer",
    "nonfinite",
    "param_range",
    "coordinate_range",
    "forecast_count",
    "too_many_cells",
    "too_many_vertices",
    "cell_degenerate",
    "cell_nonconvex",
    "degenerate_leg",
    "leg_too_long",
    "active_off_grid",
    "active_unreachable",
    "previous_invalid",
    "internal",
    "forecast_nonfinite",
    "abi_mismatch",
)

STATUS_TEXT: dict[str, str] = {
    "ok": "plan computed",
    "null_pointer": "a required pointer argument is NULL",
    "nonfinite": "a coordinate or parameter is NaN or infinite",
    "param_range": "a parameter is outside its allowed range",
    "coordinate_range": "a coordinate is outside its allowed range",
    "forecast_count": "the number of weather sets is not 1..max_forecasts",
    "too_many_cells": "a weather set holds more cells than the spec allows",
    "too_many_vertices": "a cell holds more vertices than the spec allows",
    "cell_degenerate": "a cell has fewer than 3 distinct vertices, a repeated vertex, a spike or no area",
    "cell_nonconvex": "a cell is not convex or winds more than once",
    "degenerate_leg": "source and target coincide",
    "leg_too_long": "the leg needs a grid larger than the spec allows",
    "active_off_grid": "the active waypoint is not a node of the leg's grid",
    "active_unreachable": "no forward path leads from the active node to the target",
    "previous_invalid": "previous waypoint within active_tol_m of active, or the radar rule was asked for without one",
    "internal": "internal consistency check failed (never expected)",
    "forecast_nonfinite": "a forecast velocity or vertex would be NaN or infinite (overflow from finite inputs)",
    "abi_mismatch": "the caller was compiled against another spec's header or struct layout than this library",
}

STATUS_CODE: dict[str, int] = {name: i for i, name in enumerate(STATUS_NAMES)}


class WxaError(ValueError):
    """A bad input: `code` is a status name from STATUS_NAMES (or `bad_scenario`
    / `bad_json` for structural problems), the message names the field."""

    def __init__(self, code: str, field: str, detail: str) -> None:
        self.code = code
        self.field = field
        self.detail = detail
        super().__init__(f"{field}: {detail}")


# Fields an input error is located at (WXA-REQ-032): the C core's wxa_error_t.field, index =
# WXA_FIELD_* code. The parameter names are those of PARAM_RANGES, then the three integer ones
# (tests/core/test_budgets.py checks the list against wxavoid.spec.core.params).
# The last ten are wxa_forecast's (its arguments T_s, dT_s, lead_s, gate_mps, n; scan k = 1, 2 and
# its cells and vertices; the velocity of a scan-2 cell; vertex i of cell c of output set k).
FIELD_NAMES: tuple[str, ...] = (
    "none", "source", "target", "active", "previous", "forecasts", "forecast_set", "cell", "vertex", "frame",
    "d_corr_m", "zeta_c", "zeta_t", "w_obstacle", "epsilon", "a_wmin_m2", "speed_mps",
    "n_intent", "obstacle_test", "radar_rule",
    "t_s", "dt_s", "lead_s", "gate_mps", "forecast_n", "scan", "scan_cell", "scan_vertex", "velocity", "out_vertex",
)
FIELD_CODE: dict[str, int] = {name: i for i, name in enumerate(FIELD_NAMES)}
AXIS_NONE = 2


def count_message(code: str, count: object, limit: int) -> str:
    """The message of a count over its limit (forecast_count, too_many_cells, too_many_vertices),
    worded once for the plan and the forecast, either engine."""
    if code == "forecast_count":
        return f"{count} weather sets, allowed 1..{limit}"
    if code == "too_many_cells":
        return f"{count} cells, allowed {limit}"
    return f"{count} vertices, allowed {limit} (a closing vertex counts)"


def field_text(field: str, k: int = 0, c: int = 0, i: int = 0, axis: int = AXIS_NONE) -> str:
    """The field string of a located error, as the Python engine names it: `source[0]`,
    `forecasts[1]`, `forecasts[1][2]`, `forecasts[1][2].vertex[3][0]`, `params.radar_rule`, ..."""
    ax = f"[{axis}]" if axis != AXIS_NONE else ""
    if field == "forecasts":
        return "forecasts"
    if field == "forecast_set":
        return f"forecasts[{k}]"
    if field == "cell":
        return f"forecasts[{k}][{c}]"
    if field == "vertex":
        return f"forecasts[{k}][{c}].vertex[{i}]{ax}"
    if field == "radar_rule":
        return "params.radar_rule"
    return _FORECAST_TEXT[field](k, c, i, ax) if field in _FORECAST_TEXT else f"{field}{ax}"


# wxa_forecast's fields, named as wxavoid.spec.core.forecast.forecast's arguments (k: the scan, 1 or 2, of
# the scan fields; the output set, 0-based, of out_vertex).
_FORECAST_TEXT = {
    "t_s": lambda k, c, i, ax: "T_s",
    "dt_s": lambda k, c, i, ax: "dT_s",
    "forecast_n": lambda k, c, i, ax: "n",
    "scan": lambda k, c, i, ax: f"scan{k}",
    "scan_cell": lambda k, c, i, ax: f"scan{k}[{c}]",
    "scan_vertex": lambda k, c, i, ax: f"scan{k}[{c}].vertex[{i}]{ax}",
    "velocity": lambda k, c, i, ax: f"scan2[{c}].velocity{ax}",
    "out_vertex": lambda k, c, i, ax: f"out[{k}][{c}].vertex[{i}]{ax}",
}
