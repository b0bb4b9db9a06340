"""Scenario JSON -> `Scenario`: structure and types only.

Values (finiteness, ranges, counts against the spec, cell shapes) are checked
by the planners themselves, in WXA-REQ-026 order, so that the Python reference
and the C core are judged on the same raw input. Structural problems raise
WxaError("bad_scenario", field, ...).

Besides JSON's lists and numbers, points and coordinate lists may be tuples or
numpy arrays (numpy scalars count as numbers), and a cell may be given as a
(k, 2) array (or list of pairs) of [x, y] vertices instead of an object."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import KT_TO_MPS, Params, PlannerSpec

FRAMES = ("geo", "local_m")
_KNOWN_KEYS = {"source", "target", "forecasts", "active", "previous", "speed_kt", "params", "frame"}
_REAL_PARAMS = ("d_corr_m", "zeta_c", "zeta_t", "w_obstacle", "epsilon", "a_wmin_m2")
SPACING_KEY = "spacing_m"
SPACING_RANGE_M = (100.0, 200000.0)


def spacing_request(over: Any, spec: PlannerSpec) -> float:
    """The length the grid rule divides the leg by (WXA-REQ-010's d_corr): `params.spacing_m` when a
    scenario gives it, else `params.d_corr_m`, else the spec's default. One function for every caller
    that needs a leg's grid before planning (crop, simulator)."""
    over = over if isinstance(over, dict) else {}
    return float(over.get(SPACING_KEY, over.get("d_corr_m", spec.d_corr_m)))


def with_spacing(params: Params, spacing_m: float) -> Params:
    """A plan's own grid spacing, on a core that knows only d_corr (docs/design.md §3): the grid is
    built at d_corr := spacing_m and the corridor weight rescaled, zeta_c' = zeta_c * spacing_m / d_corr,
    so that zeta_c' * |x| / spacing_m is the corridor term zeta_c * |x| / d_corr of the 10 NM corridor
    (equal up to rounding; both engines receive the same two numbers)."""
    lo, hi = SPACING_RANGE_M
    if not (math.isfinite(spacing_m) and lo <= spacing_m <= hi):
        raise bad(f"params.{SPACING_KEY}", f"{spacing_m!r} outside [{lo:g}, {hi:g}] m")
    return params.with_overrides(d_corr_m=spacing_m, zeta_c=params.zeta_c * (spacing_m / params.d_corr_m))


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario; points are (x, y) = (lon, lat) degrees or metres."""

    frame: str
    source: tuple[float, float]
    target: tuple[float, float]
    forecasts: tuple[tuple[np.ndarray, ...], ...]   # each cell: float64 array (k, 2), ring as given
    params: Params
    active: tuple[float, float] | None = None
    previous: tuple[float, float] | None = None


def bad(fld: str, detail: str) -> WxaError:
    """The structural error of every scenario reader (plan and simulate): bad_scenario at `fld`."""
    return WxaError("bad_scenario", fld, detail)


def number(fld: str, v: Any) -> float:
    """A JSON number (not a bool; numpy integer and real scalars count) as float; finiteness and
    ranges are the validator's (WXA-REQ-002)."""
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise bad(fld, f"must be a number, got {type(v).__name__}")
    return float(v)


def _seq(v: Any) -> list[Any] | None:
    """A list, tuple or 1-D numpy array as a list; anything else None."""
    if isinstance(v, np.ndarray):
        return list(v) if v.ndim == 1 else None
    return list(v) if isinstance(v, (list, tuple)) else None


def point(fld: str, v: Any) -> tuple[float, float]:
    """A pair [x, y] of numbers (list, tuple or numpy array of 2)."""
    pair = _seq(v)
    if pair is None or len(pair) != 2:
        raise bad(fld, "must be a pair [x, y] ([lon, lat] in degrees, or metres with frame local_m), "
                       f"got {type(v).__name__}" + (f" of length {len(pair)}" if pair is not None else ""))
    return (number(f"{fld}[0]", pair[0]), number(f"{fld}[1]", pair[1]))


def _vertex_rows(fld: str, v: Any, keys: tuple[str, str]) -> dict[str, list[Any]]:
    """A cell given as (k, 2) vertices -> {keys[0]: xs, keys[1]: ys}."""
    rows = np.asarray(v, dtype=object) if isinstance(v, (list, tuple)) else v
    if not isinstance(rows, np.ndarray) or rows.ndim != 2 or rows.shape[1] != 2:
        raise bad(fld, f"must be an object with exactly the keys {list(keys)}, or a (k, 2) array of [x, y] vertices")
    return {keys[0]: list(rows[:, 0]), keys[1]: list(rows[:, 1])}


def _cell(fld: str, v: Any, keys: tuple[str, str]) -> np.ndarray:
    if not isinstance(v, dict):
        v = _vertex_rows(fld, v, keys)
    if set(v) != set(keys):
        raise bad(fld, f"must be an object with exactly the keys {list(keys)}, or a (k, 2) array of [x, y] vertices")
    xs, ys = _seq(v[keys[0]]), _seq(v[keys[1]])
    if xs is None or ys is None or len(xs) != len(ys):
        raise bad(fld, f"{keys[0]!r} and {keys[1]!r} must be lists (or 1-D arrays) of equal length")
    pts = np.empty((len(xs), 2), dtype=np.float64)
    for i, (a, b) in enumerate(zip(xs, ys)):
        pts[i, 0] = number(f"{fld}.{keys[0]}[{i}]", a)
        pts[i, 1] = number(f"{fld}.{keys[1]}[{i}]", b)
    return pts


def check_keys(doc: Any, known: set[str], required: tuple[str, ...]) -> None:
    """A JSON object with no unknown and every required top-level key (every scenario reader)."""
    if not isinstance(doc, dict):
        raise bad("scenario", f"must be a JSON object (a dict), got {type(doc).__name__}")
    unknown = set(doc) - known
    if unknown:
        raise bad(sorted(unknown)[0], f"unknown key (known: {', '.join(sorted(known))})")
    for req in required:
        if req not in doc:
            raise bad(req, "missing")


_SPEC_SPEED = object()


def params_of(over: Any, spec: PlannerSpec, speed_kt: Any = _SPEC_SPEED) -> Params:
    """A plan's Params: the spec's defaults, the speed (kt; left out: the spec's) and a scenario's `params`
    object (types checked here, values by the validator, WXA-REQ-002). The one reader of `params`:
    parse_scenario and the simulator, which builds its Scenario without a document."""
    params = spec.defaults()
    if speed_kt is not _SPEC_SPEED:
        params = params.with_overrides(speed_mps=number("speed_kt", speed_kt) * KT_TO_MPS)
    if not isinstance(over, dict):
        raise bad("params", "must be an object")
    typed: dict[str, Any] = {}
    for name, v in over.items():
        fld = f"params.{name}"
        if name in _REAL_PARAMS or name == SPACING_KEY:
            typed[name] = number(fld, v)
        elif name == "n_intent":
            if isinstance(v, bool) or not isinstance(v, int):
                raise bad(fld, "must be an integer")
            typed[name] = v
        elif name == "obstacle_test":
            if not isinstance(v, str):
                raise bad(fld, 'must be "segment" or "node"')
            typed[name] = v
        elif name == "radar_rule":
            if not isinstance(v, bool):
                raise bad(fld, "must be true or false")
            typed[name] = v
        else:
            known = ", ".join(_REAL_PARAMS + (SPACING_KEY, "n_intent", "obstacle_test", "radar_rule"))
            raise bad(fld, f"unknown parameter (known: {known})")
    spacing = typed.pop(SPACING_KEY, None)
    params = params.with_overrides(**typed)
    if spacing is not None:
        params = with_spacing(params.validated(), spacing)
    return params


def parse_scenario(doc: Any, spec: PlannerSpec) -> Scenario:
    """Check the scenario's structure and types; return a Scenario."""
    check_keys(doc, _KNOWN_KEYS, ("source", "target", "forecasts"))
    frame = doc.get("frame", "geo")
    if frame not in FRAMES:
        raise bad("frame", f"{frame!r} not one of {FRAMES} (omit it for lon/lat degrees)")
    keys = ("lon", "lat") if frame == "geo" else ("x", "y")
    fc = doc["forecasts"] if isinstance(doc["forecasts"], (list, tuple)) else None
    if fc is None:
        raise bad("forecasts", "must be a list of weather sets (each a list of cells)")
    sets = []
    for k, ws in enumerate(fc):
        if not isinstance(ws, (list, tuple)):
            raise bad(f"forecasts[{k}]", "must be a list of cells")
        sets.append(tuple(_cell(f"forecasts[{k}][{c}]", cell, keys) for c, cell in enumerate(ws)))
    params = params_of(doc.get("params", {}), spec, doc["speed_kt"] if "speed_kt" in doc else _SPEC_SPEED)
    return Scenario(
        frame=frame,
        source=point("source", doc["source"]),
        target=point("target", doc["target"]),
        forecasts=tuple(sets),
        params=params,
        active=point("active", doc["active"]) if "active" in doc else None,
        previous=point("previous", doc["previous"]) if "previous" in doc else None,
    )

