"""Scenario JSON -> `Scenario`: structure and types only.

Values (finiteness, ranges, counts against the spec, cell shapes) are checked
by the planners themselves, in WXA-REQ-026 order, so that the Python reference
and the C core are judged on the same raw input. Structural problems raise
WxaError("bad_scenario", field, ...)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from spec.core.errors import WxaError
from spec.core.params import KT_TO_MPS, Params, PlannerSpec

FRAMES = ("geo", "local_m")
_KNOWN_KEYS = {"source", "target", "forecasts", "active", "previous", "speed_kt", "params", "frame"}
_REAL_PARAMS = ("d_corr_m", "zeta_c", "zeta_t", "w_obstacle", "epsilon", "a_wmin_m2")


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
    """A JSON number (not a bool) as float; finiteness and ranges are the validator's (WXA-REQ-002)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise bad(fld, f"must be a number, got {type(v).__name__}")
    return float(v)


def point(fld: str, v: Any) -> tuple[float, float]:
    """A pair [x, y] of numbers."""
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise bad(fld, "must be a pair [x, y] ([lon, lat] in degrees, or metres with frame local_m)")
    return (number(f"{fld}[0]", v[0]), number(f"{fld}[1]", v[1]))


def _cell(fld: str, v: Any, keys: tuple[str, str]) -> np.ndarray:
    if not isinstance(v, dict) or set(v) != set(keys):
        raise bad(fld, f"must be an object with exactly the keys {list(keys)}")
    xs, ys = v[keys[0]], v[keys[1]]
    if not isinstance(xs, list) or not isinstance(ys, list) or len(xs) != len(ys):
        raise bad(fld, f"{keys[0]!r} and {keys[1]!r} must be lists of equal length")
    pts = np.empty((len(xs), 2), dtype=np.float64)
    for i, (a, b) in enumerate(zip(xs, ys)):
        pts[i, 0] = number(f"{fld}.{keys[0]}[{i}]", a)
        pts[i, 1] = number(f"{fld}.{keys[1]}[{i}]", b)
    return pts


def check_keys(doc: Any, known: set[str], required: tuple[str, ...]) -> None:
    """A JSON object with no unknown and every required top-level key (every scenario reader)."""
    if not isinstance(doc, dict):
        raise bad("scenario", "must be a JSON object")
    unknown = set(doc) - known
    if unknown:
        raise bad(sorted(unknown)[0], f"unknown key (known: {', '.join(sorted(known))})")
    for req in required:
        if req not in doc:
            raise bad(req, "missing")


def parse_scenario(doc: Any, spec: PlannerSpec) -> Scenario:
    """Check the scenario's structure and types; return a Scenario."""
    check_keys(doc, _KNOWN_KEYS, ("source", "target", "forecasts"))
    frame = doc.get("frame", "geo")
    if frame not in FRAMES:
        raise bad("frame", f"{frame!r} not one of {FRAMES} (omit it for lon/lat degrees)")
    keys = ("lon", "lat") if frame == "geo" else ("x", "y")
    fc = doc["forecasts"]
    if not isinstance(fc, list):
        raise bad("forecasts", "must be a list of weather sets")
    sets = []
    for k, ws in enumerate(fc):
        if not isinstance(ws, list):
            raise bad(f"forecasts[{k}]", "must be a list of cells")
        sets.append(tuple(_cell(f"forecasts[{k}][{c}]", cell, keys) for c, cell in enumerate(ws)))
    params = spec.defaults()
    if "speed_kt" in doc:
        params = params.with_overrides(speed_mps=number("speed_kt", doc["speed_kt"]) * KT_TO_MPS)
    over = doc.get("params", {})
    if not isinstance(over, dict):
        raise bad("params", "must be an object")
    typed: dict[str, Any] = {}
    for name, v in over.items():
        fld = f"params.{name}"
        if name in _REAL_PARAMS:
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
            known = ", ".join(_REAL_PARAMS + ("n_intent", "obstacle_test", "radar_rule"))
            raise bad(fld, f"unknown parameter (known: {known})")
    params = params.with_overrides(**typed)
    return Scenario(
        frame=frame,
        source=point("source", doc["source"]),
        target=point("target", doc["target"]),
        forecasts=tuple(sets),
        params=params,
        active=point("active", doc["active"]) if "active" in doc else None,
        previous=point("previous", doc["previous"]) if "previous" in doc else None,
    )

