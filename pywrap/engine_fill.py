"""Filling the core's problem struct: from a parsed Scenario (the validating path) or straight from a
plain-JSON document (the fast path, equal in every field the core reads). Counts are passed through as
given (arrays filled up to the struct's capacity) so that the C core's own validation answers
oversize inputs."""

from __future__ import annotations

from itertools import chain
from operator import itemgetter
from typing import Any

import numpy as np

from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import Params, PlannerSpec
from wxavoid.spec.core.scenario import Scenario, params_of

from wxavoid.pywrap.engine_layout import N_HEAD, Layout

U32_MAX = 0xFFFFFFFF
OBSTACLE_TESTS = {"segment": 0, "node": 1}
CELL_KEYS = {"geo": ("lon", "lat"), "local_m": ("x", "y")}
_NUM_TYPES = frozenset((int, float))
_DOC_KEYS = frozenset(("source", "target", "forecasts", "active", "previous", "speed_kt", "params", "frame"))
_LIST, _DICT, _TWO = frozenset((list,)), {dict}, {2}
_ZERO2 = (0.0, 0.0)


class Slow(Exception):
    """The fast path met something it does not decide itself: take the reference path."""


def u32(v: int) -> int:
    """A count as the core's uint32_t; beyond it, UINT32_MAX (which the core refuses)."""
    return v if 0 <= v <= U32_MAX else U32_MAX


def _pair(v: Any) -> bool:
    """A list or tuple of two numbers that are exactly int or float (bools and numpy scalars excluded)."""
    return isinstance(v, (list, tuple)) and len(v) == 2 and type(v[0]) in _NUM_TYPES and type(v[1]) in _NUM_TYPES


def fill_ring(lay: Layout, dst: Any, ring: np.ndarray) -> None:
    """One cell: its vertex count as given, its vertices up to the struct's capacity."""
    n = int(ring.shape[0])
    dst.n_vertices = u32(n)
    m = min(n, lay.max_v)
    if m == 0:
        return
    arr = np.ascontiguousarray(ring[:m], dtype=np.float64)
    if arr.dtype != np.float64 or arr.ndim != 2 or arr.shape != (m, 2):
        raise WxaError("bad_scenario", "forecasts", f"cell array has shape {arr.shape} / {arr.dtype}, want ({m}, 2) float64")
    xs = np.ascontiguousarray(arr[:, 0])
    ys = np.ascontiguousarray(arr[:, 1])
    ffi = lay.mod.ffi
    ffi.memmove(dst.x, ffi.from_buffer("double[]", xs), 8 * m)
    ffi.memmove(dst.y, ffi.from_buffer("double[]", ys), 8 * m)


def fill_weather(lay: Layout, dst: Any, cells: Any) -> None:
    """One weather set (a scan of the forecaster): its cell count as given, its cells up to capacity."""
    dst.n_cells = u32(len(cells))
    for c, ring in enumerate(list(cells)[: lay.max_c]):
        fill_ring(lay, dst.cells[c], np.asarray(ring, dtype=np.float64).reshape(-1, 2))


def radar_word(lib: Any, rule: bool | None) -> int:
    """The params struct's radar_rule: auto (None), on or off."""
    return int(lib.WXA_RADAR_AUTO if rule is None else (lib.WXA_RADAR_ON if rule else lib.WXA_RADAR_OFF))


def fill(lay: Layout, scn: Scenario) -> None:
    """The validating path: a parsed Scenario -> the problem struct, field by field."""
    lib, pb = lay.mod.lib, lay.problem
    lib.wxa_problem_init(pb)
    pb.frame = lib.WXA_FRAME_GEO if scn.frame == "geo" else lib.WXA_FRAME_LOCAL
    pb.source.x, pb.source.y = scn.source
    pb.target.x, pb.target.y = scn.target
    pb.has_active = 0 if scn.active is None else 1
    if scn.active is not None:
        pb.active.x, pb.active.y = scn.active
    pb.has_previous = 0 if scn.previous is None else 1
    if scn.previous is not None:
        pb.previous.x, pb.previous.y = scn.previous
    pb.n_forecasts = u32(len(scn.forecasts))
    for k, ws in enumerate(scn.forecasts[: lay.max_f]):
        w = pb.forecasts[k]
        w.n_cells = u32(len(ws))
        for c, ring in enumerate(ws[: lay.max_c]):
            fill_ring(lay, w.cells[c], ring)
    p, q = scn.params, pb.params
    q.d_corr_m, q.zeta_c, q.zeta_t = p.d_corr_m, p.zeta_c, p.zeta_t
    q.w_obstacle, q.epsilon, q.a_wmin_m2, q.speed_mps = p.w_obstacle, p.epsilon, p.a_wmin_m2, p.speed_mps
    q.n_intent = u32(p.n_intent)
    q.obstacle_test = OBSTACLE_TESTS.get(p.obstacle_test, U32_MAX)
    q.radar_rule = radar_word(lib, p.radar_rule)


class ParamsReader:
    """A document's speed_kt/params -> (Params, the params struct's 7 reals, its 3 words), read by
    parse_scenario's own reader (params_of), memoised by type and repr (its errors propagate)."""

    def __init__(self, lay: Layout, spec: PlannerSpec) -> None:
        self.lay, self.spec = lay, spec
        self._memo: dict[Any, tuple[Params, list[float], list[int]]] = {}

    def __call__(self, doc: dict[str, Any]) -> tuple[Params, list[float], list[int]]:
        over = doc.get("params", {})
        if type(over) is not dict:
            raise Slow
        sk = doc.get("speed_kt")
        key = ("speed_kt" in doc, type(sk), repr(sk),
               tuple(sorted((repr(k), type(v).__name__, repr(v)) for k, v in over.items())) if over else ())
        hit = self._memo.get(key)
        if hit is None:
            p = params_of(over, self.spec, *((sk,) if "speed_kt" in doc else ()))
            hit = (p, [p.d_corr_m, p.zeta_c, p.zeta_t, p.w_obstacle, p.epsilon, p.a_wmin_m2, p.speed_mps],
                   [u32(p.n_intent), OBSTACLE_TESTS.get(p.obstacle_test, U32_MAX), radar_word(self.lay.mod.lib, p.radar_rule)])
            if len(self._memo) > 256:
                self._memo.clear()
            self._memo[key] = hit
        return hit


def fill_doc(lay: Layout, params: ParamsReader, doc: Any) -> None:
    """The fast path: a scenario dict -> the problem struct, equal (in every field the core reads) to
    fill(parse_scenario(doc)) for every doc it accepts: plain lists of int/float, cells
    {"lon"/"x": [...], "lat"/"y": [...]} as dicts, counts within the struct's capacity.
    C-level type scans and one numpy scatter store per struct; anything else raises Slow."""
    if type(doc) is not dict or not _DOC_KEYS.issuperset(doc):
        raise Slow
    frame = doc.get("frame", "geo")
    keys = CELL_KEYS.get(frame) if type(frame) is str else None
    fc = doc.get("forecasts")
    src, dst = doc.get("source"), doc.get("target")
    if keys is None or type(fc) is not list or not _pair(src) or not _pair(dst):
        raise Slow
    active, previous = doc.get("active"), doc.get("previous")
    if ("active" in doc and not _pair(active)) or ("previous" in doc and not _pair(previous)):
        raise Slow
    if not fc or len(fc) > lay.max_f or not set(map(type, fc)) <= _LIST:
        raise Slow
    n_sets = tuple(map(len, fc))
    if max(n_sets) > lay.max_c:
        raise Slow
    cells = list(chain.from_iterable(fc))
    if cells:
        kx, ky = keys
        if set(map(type, cells)) != _DICT or set(map(len, cells)) != _TWO:
            raise Slow
        try:
            xs, ys = list(map(itemgetter(kx), cells)), list(map(itemgetter(ky), cells))
        except KeyError:
            raise Slow from None
        if set(map(type, xs)) != _LIST or set(map(type, ys)) != _LIST:
            raise Slow
        n_verts = tuple(map(len, xs))
        if n_verts != tuple(map(len, ys)) or max(n_verts) > lay.max_v:
            raise Slow
        coords = [*chain.from_iterable(xs), *chain.from_iterable(ys)]
        if not set(map(type, coords)) <= _NUM_TYPES:
            raise Slow
    else:
        n_verts, coords = (), []
    _, reals, words = params(doc)
    idx, u_idx, u_val = lay.scatter((n_sets, n_verts))
    n = N_HEAD + len(coords)
    st = lay.stage                    # cffi converts the list into the staging doubles, numpy scatters them
    st[0:N_HEAD] = [*src, *dst, *(active or _ZERO2), *(previous or _ZERO2), *reals]
    st[N_HEAD:n] = coords
    lay.problem_f64[idx] = lay.stage_f64[:n]
    pu, o = lay.problem_u32, lay.off
    pu[u_idx] = u_val
    pu[o["frame"] // 4] = lay.frame_geo if frame == "geo" else lay.frame_local
    pu[o["has_active"] // 4] = active is not None
    pu[o["has_previous"] // 4] = previous is not None
    pu[lay.off_n_intent // 4:lay.off_n_intent // 4 + 3] = words


def fill_shared_params(lay: Layout, params: ParamsReader, frame: str, over: dict[str, Any] | None,
                       speed_kt: Any) -> None:
    """plan_arrays' once-per-batch part: params, frame, no active or previous waypoint."""
    doc: dict[str, Any] = {"params": {} if over is None else over}
    if speed_kt is not None:
        doc["speed_kt"] = speed_kt
    _, reals, words = params(doc)
    pd, pu, o = lay.problem_f64, lay.problem_u32, lay.off
    pd[o["params"] // 8:o["params"] // 8 + 7] = reals
    pu[lay.off_n_intent // 4:lay.off_n_intent // 4 + 3] = words
    pu[o["frame"] // 4] = lay.frame_geo if frame == "geo" else lay.frame_local
    pu[o["has_active"] // 4] = 0
    pu[o["has_previous"] // 4] = 0
