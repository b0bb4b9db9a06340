"""The warnings of a plan (docs: README, "Warnings"): what a result says beside the route, the same
for every engine and never part of the C or of wxavoid.spec.core. Computed from the plan's own parsed and
prepared problem (`of_problem`), or, for a document the C fast path planned, from the document with
no preparation when that can decide (`fast`)."""

from __future__ import annotations

from dataclasses import replace
from itertools import chain, islice
from typing import Any

import numpy as np

from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import SPECS, Params
from wxavoid.spec.core.problem import Frames, Problem, frames_init, leg_grid, prepare
from wxavoid.spec.core.scenario import Scenario


def warning(code: str, fld: str, message: str) -> dict[str, str]:
    return {"code": code, "field": fld, "message": message}


def _near(p: Problem) -> bool:
    """Does any cell's box overlap the grid's extent (the leg's square)?"""
    half, length = p.mid * p.d, (p.n - 1) * p.d
    return any(c.xmin <= half and c.xmax >= -half and c.ymin <= length and c.ymax >= 0.0
               for ws in p.forecasts for c in ws)


def _cells_near_leg(scn: Scenario, spec: str) -> bool | None:
    """_near for a scenario; None when it does not plan."""
    try:
        return _near(prepare(scn, SPECS[spec]))
    except WxaError:
        return None


def _swap(pt: tuple[float, float]) -> tuple[float, float]:
    return (pt[1], pt[0])


def _swap_warnings(scn: Scenario, spec: str) -> list[dict[str, str]]:
    """One warning when swapping lon and lat of the leg's points, or of the cells, brings leg and cells
    together (both do when everything is swapped alike: the warning then names both)."""
    legs = replace(scn, source=_swap(scn.source), target=_swap(scn.target),
                   active=None if scn.active is None else _swap(scn.active),
                   previous=None if scn.previous is None else _swap(scn.previous))
    leg_swapped = all(abs(v) <= 90.0 for v in scn.source + scn.target) and bool(_cells_near_leg(legs, spec))
    cells = replace(scn, forecasts=tuple(tuple(np.ascontiguousarray(r[:, ::-1]) for r in ws) for ws in scn.forecasts))
    cells_swapped = bool(_cells_near_leg(cells, spec))
    if not (leg_swapped or cells_swapped):
        return []
    what = [f"source {list(scn.source)} and target {list(scn.target)}"] if leg_swapped else []
    what += ["the cells' lon and lat"] if cells_swapped else []
    fld = "source" if not cells_swapped else ("forecasts" if not leg_swapped else "source, forecasts")
    return [warning("swapped_coordinates", fld, (
        f"coordinates look swapped: with {' or '.join(what)} swapped, the leg passes the cells; points are "
        '[lon, lat] degrees and cells {"lon": [...], "lat": [...]}'))]


def _area_warnings(p: Problem) -> list[dict[str, str]]:
    a_min = p.params.a_wmin_m2
    out = []
    for k, ws in enumerate(p.forecasts):
        small = [c for c, cell in enumerate(ws) if cell.area < a_min]
        if small:
            out.append(warning("cells_filtered", f"forecasts[{k}]", (
                f"{len(small)} of {len(ws)} cells (indices {small}) have an area below a_wmin_m2 = {a_min:g} m² "
                "and are ignored (WXA-REQ-016)")))
    return out


def _identical_warning(k: int) -> dict[str, str]:
    return warning("identical_forecasts", f"forecasts[{k}]", (
        f"identical to forecasts[{k - 1}]: the cells do not move; give one weather set for static "
        "weather, or forecasts of the moving cells (wxavoid.forecast)"))


def _identical_sets(scn: Scenario) -> list[dict[str, str]]:
    out = []
    for k in range(1, len(scn.forecasts)):
        a, b = scn.forecasts[k - 1], scn.forecasts[k]
        if len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b)):
            out.append(_identical_warning(k))
    return out


def warnings_of(scn: Scenario, spec: str = "default") -> list[dict[str, str]]:
    """The warnings of a scenario that plans: leg far from every cell, swapped-looking
    coordinates, cells ignored by area, identical forecast sets. The same for every engine."""
    return of_problem(scn, prepare(scn, SPECS[spec]), spec)


def of_problem(scn: Scenario, p: Problem, spec: str = "default") -> list[dict[str, str]]:
    """warnings_of for a scenario and the problem prepared from it (prepare(scn, SPECS[spec])):
    nothing is prepared again but the swapped variants of the swap check."""
    out: list[dict[str, str]] = []
    if any(p.forecasts) and not _near(p):
        out.append(warning("leg_far_from_cells", "forecasts", (
            "no cell lies within the grid's extent (the leg's square, "
            f"{(p.n - 1) * p.d / 1000.0:.1f} km a side): the plan is the straight leg")))
        if scn.frame == "geo":
            out += _swap_warnings(scn, spec)
    if p.params.a_wmin_m2 > 0.0:
        out += _area_warnings(p)
    return out + _identical_sets(scn)


_LEG_MEMO: dict[Any, tuple[Frames, float, float]] = {}
_NEAR_MARGIN_M = 1.0      # far above the rounding of a hull (nm): a vertex this deep inside is in its cell's box
_NEAR_PROBES = 4          # cells whose vertices are tried (in order, up to the first inside) before the full check


def _leg_extent(doc: dict[str, Any], params: Params, spec: str) -> tuple[Frames, float, float]:
    """(frames, half width, length) of the grid's square as prepare() computes them (memoised)."""
    frame = doc.get("frame", "geo")
    s, t = doc["source"], doc["target"]
    src, dst = (float(s[0]), float(s[1])), (float(t[0]), float(t[1]))
    key = (frame, src, dst, params.d_corr_m, spec)
    hit = _LEG_MEMO.get(key)
    if hit is None:
        ps = SPECS[spec]
        fr = frames_init(Scenario(frame, src, dst, (), params), ps)
        grid = leg_grid(fr.leg.length, params.d_corr_m, ps)
        if grid is None:
            raise WxaError("leg_too_long", "target", "the core planned it")     # unreachable after a plan
        n, d = grid
        hit = (fr, ((n - 1) // 2) * d, (n - 1) * d)
        if len(_LEG_MEMO) > 256:
            _LEG_MEMO.clear()
        _LEG_MEMO[key] = hit
    return hit


def fast(doc: dict[str, Any], eng: Any, spec: str) -> list[dict[str, str]] | None:
    """warnings_of(parse_scenario(doc)) for a document the C fast path planned (plain lists of
    numbers the core validated), without preparing every cell; None when it cannot decide so.
    Near: a vertex of one of the first cells lies inside the grid's square by _NEAR_MARGIN_M (then
    its hull's box meets the square); identical sets: the coordinate lists compare equal (finite
    numbers of at most 1e8 in size: equal as lists exactly when equal as float64 arrays)."""
    params = eng.doc_params(doc)
    if params.a_wmin_m2 > 0.0:
        return None
    fc = doc["forecasts"]
    kx, ky = ("lon", "lat") if doc.get("frame", "geo") == "geo" else ("x", "y")
    if any(fc):
        fr, half, length = _leg_extent(doc, params, spec)
        lo_x, hi_x, hi_y, m = -half + _NEAR_MARGIN_M, half - _NEAR_MARGIN_M, length - _NEAR_MARGIN_M, _NEAR_MARGIN_M
        to_leg = fr.to_leg
        if not any(lo_x <= x <= hi_x and m <= y <= hi_y for cell in islice(chain.from_iterable(fc), _NEAR_PROBES)
                   for x, y in map(to_leg, zip(map(float, cell[kx]), map(float, cell[ky])))):
            return None
    out = []
    for k in range(1, len(fc)):
        a, b = fc[k - 1], fc[k]
        if len(a) == len(b) and all(ca[kx] == cb[kx] and ca[ky] == cb[ky] for ca, cb in zip(a, b)):
            out.append(_identical_warning(k))
    return out


