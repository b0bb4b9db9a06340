"""The C engine: a parsed Scenario -> the generated core through cffi.

Counts are passed through as given (arrays filled up to the struct's capacity)
so that the C core's own validation answers oversize inputs."""

from __future__ import annotations

import importlib
from itertools import chain
from operator import itemgetter
from types import ModuleType
from typing import Any

import numpy as np

from wxavoid.spec.core.constants import GATE_MPS
from wxavoid.spec.core.errors import STATUS_NAMES, STATUS_TEXT, WxaError
from wxavoid.spec.core.forecast import as_scan, check_arguments
from wxavoid.spec.core.params import SPECS, Params
from wxavoid.spec.core.result import format_result
from wxavoid.spec.core.scenario import Scenario

from wxavoid.pywrap.errors_c import forecast_error, located_error

_OBST = {"segment": 0, "node": 1}
_NUM_TYPES = frozenset((int, float))
_DOC_KEYS = frozenset(("source", "target", "forecasts", "active", "previous", "speed_kt", "params", "frame"))
_CELL_KEYS = {"geo": ("lon", "lat"), "local_m": ("x", "y")}
_LIST, _DICT, _TWO = frozenset((list,)), {dict}, {2}
_ZERO2 = (0.0, 0.0)
_N_HEAD = 15                 # fill_doc's staged doubles before the vertices: 4 points, 7 params reals


class _Slow(Exception):
    """The fast path met something it does not decide itself: take the reference path."""


def _pair(v: Any) -> bool:
    """A list or tuple of two numbers that are exactly int or float (bools and numpy scalars excluded)."""
    return isinstance(v, (list, tuple)) and len(v) == 2 and type(v[0]) in _NUM_TYPES and type(v[1]) in _NUM_TYPES


# Per spec: number of successful plans and the largest `expanded` seen (evidence: observed work bound).
STATS: dict[str, dict[str, int]] = {}
_U32_MAX = 0xFFFFFFFF


def load_module(spec_name: str, variant: str | None = None) -> ModuleType:
    """Import wxavoid.pywrap._wxa_<spec>[_<variant>] and check it was built from this spec."""
    name = f"wxavoid.pywrap._wxa_{spec_name}" + (f"_{variant}" if variant else "")
    try:
        mod = importlib.import_module(name)
    except ImportError as exc:
        raise RuntimeError(f"{name} is not built: run `make` ({exc})") from None
    digest = mod.ffi.string(mod.lib.wxa_spec_digest()).decode()
    if digest != SPECS[spec_name].digest():
        raise RuntimeError(f"{name} was built from spec {digest}, the spec is now {SPECS[spec_name].digest()}: run `make`")
    return mod


def _u32(v: int) -> int:
    return v if 0 <= v <= _U32_MAX else _U32_MAX


class CEngine:
    """One reusable problem/workspace/result triple (not thread-safe; make one per thread)."""

    def __init__(self, spec_name: str = "default", variant: str | None = None) -> None:
        self.spec = SPECS[spec_name]
        self.mod = load_module(spec_name, variant)
        ffi = self.mod.ffi
        self.problem = ffi.new("wxa_problem_t *")
        self.workspace = ffi.new("wxa_workspace_t *")
        self.result = ffi.new("wxa_result_t *")
        self.max_f = int(self.mod.lib.WXA_MAX_FORECASTS)
        self.max_c = int(self.mod.lib.WXA_MAX_CELLS)
        self.max_v = int(self.mod.lib.WXA_MAX_VERTICES)
        self._layout()

    def _layout(self) -> None:
        """float64 / uint32 / uint16 views of the problem and result structs and the offsets the
        fast path writes and reads (every double of these structs is 8-byte aligned)."""
        ffi = self.mod.ffi
        self._rd = np.frombuffer(ffi.buffer(self.result), dtype=np.float64)
        self._ru16 = np.frombuffer(ffi.buffer(self.result), dtype=np.uint16)
        self._ru32 = np.frombuffer(ffi.buffer(self.result), dtype=np.uint32)
        off = ffi.offsetof
        fc, ws = off("wxa_problem_t", "forecasts"), ffi.sizeof("wxa_weather_t")
        cl, cs = off("wxa_weather_t", "cells"), ffi.sizeof("wxa_cell_t")
        self._o_ncells = [(fc + k * ws) // 4 for k in range(self.max_f)]
        self._o_cell = [[(fc + k * ws + cl + c * cs) for c in range(self.max_c)] for k in range(self.max_f)]
        self._o_cx, self._o_cy = off("wxa_cell_t", "x"), off("wxa_cell_t", "y")
        self._o_path = off("wxa_result_t", "path") // 8
        self._o_nodes = off("wxa_result_t", "path_nodes") // 2
        self._o_turns = off("wxa_result_t", "waypoint_index") // 4
        self._o = {f: off("wxa_problem_t", f) for f in ("frame", "source", "target", "has_active", "active",
                                                         "has_previous", "previous", "n_forecasts", "params")}
        self._o_pn = self._o["params"] + off("wxa_params_t", "n_intent")
        self._frame_geo, self._frame_local = int(self.mod.lib.WXA_FRAME_GEO), int(self.mod.lib.WXA_FRAME_LOCAL)
        self._params_memo: dict[Any, Any] = {}
        self._scatter_memo: dict[Any, Any] = {}
        self._n_stage = _N_HEAD + 2 * self.max_f * self.max_c * self.max_v
        self._stage = ffi.new("double[]", self._n_stage)
        self._stage_np = np.frombuffer(ffi.buffer(self._stage), dtype=np.float64)
        size = ffi.sizeof("wxa_problem_t")
        self._pd_np = np.frombuffer(ffi.buffer(self.problem), dtype=np.uint8)[:size // 8 * 8].view(np.float64)
        self._pu_np = np.frombuffer(ffi.buffer(self.problem), dtype=np.uint8)[:size // 4 * 4].view(np.uint32)

    def _ring(self, dst: Any, ring: np.ndarray) -> None:
        n = int(ring.shape[0])
        dst.n_vertices = _u32(n)
        m = min(n, self.max_v)
        if m == 0:
            return
        arr = np.ascontiguousarray(ring[:m], dtype=np.float64)
        if arr.dtype != np.float64 or arr.ndim != 2 or arr.shape != (m, 2):
            raise WxaError("bad_scenario", "forecasts", f"cell array has shape {arr.shape} / {arr.dtype}, want ({m}, 2) float64")
        xs = np.ascontiguousarray(arr[:, 0])
        ys = np.ascontiguousarray(arr[:, 1])
        ffi = self.mod.ffi
        ffi.memmove(dst.x, ffi.from_buffer("double[]", xs), 8 * m)
        ffi.memmove(dst.y, ffi.from_buffer("double[]", ys), 8 * m)

    def fill(self, scn: Scenario) -> None:
        lib, pb = self.mod.lib, self.problem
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
        pb.n_forecasts = _u32(len(scn.forecasts))
        for k, ws in enumerate(scn.forecasts[: self.max_f]):
            w = pb.forecasts[k]
            w.n_cells = _u32(len(ws))
            for c, ring in enumerate(ws[: self.max_c]):
                self._ring(w.cells[c], ring)
        p, q = scn.params, pb.params
        q.d_corr_m, q.zeta_c, q.zeta_t = p.d_corr_m, p.zeta_c, p.zeta_t
        q.w_obstacle, q.epsilon, q.a_wmin_m2, q.speed_mps = p.w_obstacle, p.epsilon, p.a_wmin_m2, p.speed_mps
        q.n_intent = _u32(p.n_intent)
        q.obstacle_test = _OBST.get(p.obstacle_test, _U32_MAX)
        q.radar_rule = lib.WXA_RADAR_AUTO if p.radar_rule is None else (lib.WXA_RADAR_ON if p.radar_rule else lib.WXA_RADAR_OFF)

    def _weather(self, dst: Any, cells: Any) -> None:
        dst.n_cells = _u32(len(cells))
        for c, ring in enumerate(list(cells)[: self.max_c]):
            self._ring(dst.cells[c], np.asarray(ring, dtype=np.float64).reshape(-1, 2))

    def forecast(self, scan1: Any, scan2: Any, T_s: float, dT_s: float, n: int = 3,
                 lead_s: float = 0.0, gate_mps: float = GATE_MPS) -> list[list[np.ndarray]]:
        """wxa_forecast() on two scans of (k, 2) arrays (metres); the same contract, refusals and
        located errors as wxavoid.spec.core.forecast.forecast with this core's spec."""
        ffi, lib = self.mod.ffi, self.mod.lib
        if not hasattr(self, "_scans"):
            self._scans = ffi.new("wxa_weather_t[2]")
            self._fout = ffi.new("wxa_weather_t[]", self.max_f)
            self._fp = ffi.new("wxa_forecast_params_t *")
            self._ferr = ffi.new("wxa_error_t *")
        reals = (T_s, dT_s, lead_s, gate_mps)
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in reals):
            check_arguments(T_s, dT_s, n, lead_s, gate_mps, self.max_f)   # raises what the reference raises
        self._weather(self._scans[0], as_scan(1, scan1))
        self._weather(self._scans[1], as_scan(2, scan2))
        fp = self._fp
        fp.t_s, fp.dt_s, fp.lead_s, fp.gate_mps = (float(v) for v in reals)
        fp.n = _u32(n) if isinstance(n, int) and not isinstance(n, bool) else _U32_MAX
        st = int(lib.wxa_forecast(ffi.addressof(self._scans[0]), ffi.addressof(self._scans[1]), fp, self._fout, self._ferr))
        if st != 0:
            name = STATUS_NAMES[st] if 0 <= st < len(STATUS_NAMES) else "internal"
            args = dict(zip(("t_s", "dt_s", "lead_s", "gate_mps", "forecast_n"), (*reals, n)))
            raise forecast_error(name, self._ferr, args)
        out = []
        for k in range(int(n)):
            ws = self._fout[k]
            cells = []
            for c in range(int(ws.n_cells)):
                cell = ws.cells[c]
                m = int(cell.n_vertices)
                arr = np.empty((m, 2), dtype=np.float64)
                arr[:, 0] = np.frombuffer(ffi.buffer(cell.x, 8 * m), dtype=np.float64)
                arr[:, 1] = np.frombuffer(ffi.buffer(cell.y, 8 * m), dtype=np.float64)
                cells.append(arr)
            out.append(cells)
        return out

    def project(self, source: Any, target: Any, p: Any, inverse: bool = False) -> tuple[float, float]:
        """wxa_project / wxa_unproject of one point for the leg source -> target (wxavoid.spec.core.frame.project)."""
        ffi, lib = self.mod.ffi, self.mod.lib
        pts = ffi.new("wxa_point_t[4]")
        for k, q in enumerate((source, target, p)):
            pts[k].x, pts[k].y = float(q[0]), float(q[1])
        fn = lib.wxa_unproject if inverse else lib.wxa_project
        st = int(fn(ffi.addressof(pts[0]), ffi.addressof(pts[1]), ffi.addressof(pts[2]), ffi.addressof(pts[3])))
        if st != 0:
            name = STATUS_NAMES[st] if 0 <= st < len(STATUS_NAMES) else "internal"
            raise WxaError(name, "project", STATUS_TEXT.get(name, "unknown status") + " (C core)")
        return (float(pts[3].x), float(pts[3].y))

    def run(self) -> int:
        """Call wxa_plan on the filled problem; return the status code."""
        return int(self.mod.lib.wxa_plan(self.problem, self.workspace, self.result))

    def _fast_params(self, doc: dict[str, Any]) -> tuple[Params, list[float], list[int]]:
        """(Params, the params struct's reals, its words) of this doc's speed_kt/params, by parse_scenario's
        own reader (params_of), memoised by type and repr (the same code decides; its errors propagate)."""
        over = doc.get("params", {})
        if type(over) is not dict:
            raise _Slow
        sk = doc.get("speed_kt")
        key = ("speed_kt" in doc, type(sk), repr(sk),
               tuple(sorted((repr(k), type(v).__name__, repr(v)) for k, v in over.items())) if over else ())
        hit = self._params_memo.get(key)
        if hit is None:
            from wxavoid.spec.core.scenario import params_of

            p = params_of(over, self.spec, *((sk,) if "speed_kt" in doc else ()))
            lib = self.mod.lib
            radar = lib.WXA_RADAR_AUTO if p.radar_rule is None else \
                (lib.WXA_RADAR_ON if p.radar_rule else lib.WXA_RADAR_OFF)
            hit = (p, [p.d_corr_m, p.zeta_c, p.zeta_t, p.w_obstacle, p.epsilon, p.a_wmin_m2, p.speed_mps],
                   [_u32(p.n_intent), _OBST.get(p.obstacle_test, _U32_MAX), int(radar)])
            if len(self._params_memo) > 256:
                self._params_memo.clear()
            self._params_memo[key] = hit
        return hit

    def doc_params(self, doc: dict[str, Any]) -> Params:
        """The parsed Params of a document fill_doc accepted (memoised)."""
        return self._fast_params(doc)[0]

    def _scatter(self, sig: tuple[tuple[int, ...], tuple[int, ...]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For weather sets of sig[0] cells whose vertex counts are sig[1] (flattened): the float64
        slots of [points and params reals] + every x + every y, and the uint32 slots and values of
        n_forecasts, every n_cells and every n_vertices (memoised per shape)."""
        hit = self._scatter_memo.get(sig)
        if hit is not None:
            return hit
        n_sets, n_verts = sig
        o, ox, oy = self._o, self._o_cx, self._o_cy
        head = [o[f] // 8 + i for f in ("source", "target", "active", "previous") for i in (0, 1)]
        head += [o["params"] // 8 + i for i in range(7)]
        xs: list[np.ndarray] = []
        ys: list[np.ndarray] = []
        u_idx, u_val = [o["n_forecasts"] // 4], [len(n_sets)]
        j = 0
        for k in range(self.max_f):
            n_c = n_sets[k] if k < len(n_sets) else 0
            u_idx.append(self._o_ncells[k])
            u_val.append(n_c)
            for c in range(n_c):
                oc, m = self._o_cell[k][c], n_verts[j]
                u_idx.append(oc // 4)
                u_val.append(m)
                xs.append((oc + ox) // 8 + np.arange(m))
                ys.append((oc + oy) // 8 + np.arange(m))
                j += 1
        idx = np.concatenate([np.asarray(head, dtype=np.intp)] + [a.astype(np.intp) for a in xs + ys])
        hit = (idx, np.asarray(u_idx, dtype=np.intp), np.asarray(u_val, dtype=np.uint32))
        if len(self._scatter_memo) > 256:
            self._scatter_memo.clear()
        self._scatter_memo[sig] = hit
        return hit

    def fill_doc(self, doc: Any) -> None:
        """Scenario dict -> problem struct, equal (in every field the core reads) to
        fill(parse_scenario(doc)) for every doc it accepts: plain lists of int/float, cells
        {"lon"/"x": [...], "lat"/"y": [...]} as dicts, counts within the struct's capacity.
        C-level type scans and one numpy scatter store per struct; anything else raises _Slow."""
        if type(doc) is not dict or not _DOC_KEYS.issuperset(doc):
            raise _Slow
        frame = doc.get("frame", "geo")
        keys = _CELL_KEYS.get(frame) if type(frame) is str else None
        fc = doc.get("forecasts")
        src, dst = doc.get("source"), doc.get("target")
        if keys is None or type(fc) is not list or not _pair(src) or not _pair(dst):
            raise _Slow
        active, previous = doc.get("active"), doc.get("previous")
        if ("active" in doc and not _pair(active)) or ("previous" in doc and not _pair(previous)):
            raise _Slow
        if not fc or len(fc) > self.max_f or not set(map(type, fc)) <= _LIST:
            raise _Slow
        n_sets = tuple(map(len, fc))
        if max(n_sets) > self.max_c:
            raise _Slow
        cells = list(chain.from_iterable(fc))
        if cells:
            kx, ky = keys
            if set(map(type, cells)) != _DICT or set(map(len, cells)) != _TWO:
                raise _Slow
            try:
                xs, ys = list(map(itemgetter(kx), cells)), list(map(itemgetter(ky), cells))
            except KeyError:
                raise _Slow from None
            if set(map(type, xs)) != _LIST or set(map(type, ys)) != _LIST:
                raise _Slow
            n_verts = tuple(map(len, xs))
            if n_verts != tuple(map(len, ys)) or max(n_verts) > self.max_v:
                raise _Slow
            coords = [*chain.from_iterable(xs), *chain.from_iterable(ys)]
            if not set(map(type, coords)) <= _NUM_TYPES:
                raise _Slow
        else:
            n_verts, coords = (), []
        _, reals, words = self._fast_params(doc)
        idx, u_idx, u_val = self._scatter((n_sets, n_verts))
        n = _N_HEAD + len(coords)
        st = self._stage                  # cffi converts the list into the staging doubles, numpy scatters them
        st[0:_N_HEAD] = [*src, *dst, *(active or _ZERO2), *(previous or _ZERO2), *reals]
        st[_N_HEAD:n] = coords
        self._pd_np[idx] = self._stage_np[:n]
        pu, o = self._pu_np, self._o
        pu[u_idx] = u_val
        pu[o["frame"] // 4] = self._frame_geo if frame == "geo" else self._frame_local
        pu[o["has_active"] // 4] = active is not None
        pu[o["has_previous"] // 4] = previous is not None
        pu[self._o_pn // 4:self._o_pn // 4 + 3] = words

    def try_plan_doc(self, doc: Any) -> dict[str, Any] | None:
        """The result of a doc fill_doc accepts and the core plans; None for any other doc (the
        caller then takes the reference way: parse, fill, plan, located errors)."""
        try:
            self.fill_doc(doc)
        except (_Slow, OverflowError, ValueError, TypeError):
            return None
        if self.run() != 0:
            return None
        return self._result()

    def plan_doc(self, doc: Any) -> dict[str, Any]:
        """wxavoid.pywrap.plan(doc, engine="c") without warnings in one pass (fill_doc, wxa_plan, bulk
        result read); a doc the fast path does not decide, or a failed plan, goes the reference way."""
        res = self.try_plan_doc(doc)
        return self._plan_slow(doc) if res is None else res

    def _plan_slow(self, doc: Any) -> dict[str, Any]:
        from wxavoid.spec.core.scenario import parse_scenario

        return self.plan(parse_scenario(doc, self.spec))

    def _result(self) -> dict[str, Any]:
        """The result dict read from the result struct with bulk numpy copies."""
        r = self.result
        st_spec = STATS.setdefault(self.spec.name, {"calls": 0, "max_expanded": 0})
        st_spec["calls"] += 1
        expanded = int(r.expanded)
        if expanded > st_spec["max_expanded"]:
            st_spec["max_expanded"] = expanded
        n_path = int(r.n_path)
        path = self._rd[self._o_path:self._o_path + 2 * n_path].reshape(n_path, 2).tolist()
        nodes = self._ru16[self._o_nodes:self._o_nodes + 2 * n_path].reshape(n_path, 2).tolist()
        turns = self._ru32[self._o_turns:self._o_turns + int(r.n_waypoints)].tolist()
        return format_result(path, nodes, int(r.n_planned), turns, float(r.cost), bool(r.through_weather),
                             expanded, int(r.n), float(r.spacing_m), float(r.dt_s))

    def plan_many(self, docs: Any) -> list[dict[str, Any]]:
        """plan_doc over a sequence, one engine, buffers reused."""
        plan_doc = self.plan_doc
        return [plan_doc(d) for d in docs]

    def plan_arrays(self, source: Any, target: Any, cells: Any, n_cells: Any, n_vertices: Any, frame: str = "geo",
                    params: dict[str, Any] | None = None, speed_kt: Any = None,
                    n_forecasts: Any = None) -> dict[str, np.ndarray]:
        """B legs with shared params, arrays in and out (wxavoid.pywrap.plan_arrays documents the layout):
        params and frame are set once, then the wrapper's C loop (ffi_build.BATCH_C) scatters each leg
        into the problem struct and runs wxa_plan into that leg's result struct, with no Python per
        leg; the outputs are decoded for the whole batch at the end. Shapes are checked here, values
        by the core (a leg's `status` is its C status code, 0 = ok; nothing is raised for it)."""
        src = np.ascontiguousarray(source, dtype=np.float64)
        dst = np.ascontiguousarray(target, dtype=np.float64)
        xy = np.ascontiguousarray(cells, dtype=np.float64)
        if src.ndim != 2 or src.shape[1] != 2 or dst.shape != src.shape:
            raise WxaError("bad_argument", "source",
                           f"source and target must be (B, 2) arrays, got {src.shape} and {dst.shape}")
        if xy.ndim != 5 or xy.shape[0] != src.shape[0] or xy.shape[4] != 2:
            raise WxaError("bad_argument", "cells", f"must be a (B, F, C, V, 2) array, got {xy.shape}")
        b_n, f_n, c_n, v_n, _ = xy.shape
        if not (1 <= f_n <= self.max_f and c_n <= self.max_c and v_n <= self.max_v):
            raise WxaError("bad_argument", "cells", f"(F, C, V) = {(f_n, c_n, v_n)} beyond the spec's "
                                                    f"({self.max_f}, {self.max_c}, {self.max_v}), F >= 1")
        nc, nv = np.asarray(n_cells), np.asarray(n_vertices)
        if nc.shape != (b_n, f_n) or nv.shape != (b_n, f_n, c_n) or nc.dtype.kind not in "iu" \
                or nv.dtype.kind not in "iu":
            raise WxaError("bad_argument", "n_cells", "n_cells (B, F) and n_vertices (B, F, C) integer arrays "
                                                      f"wanted, got {nc.shape} {nc.dtype} and {nv.shape} {nv.dtype}")
        if nc.size and (nc.min() < 0 or nc.max() > c_n) or nv.size and (nv.min() < 0 or nv.max() > v_n):
            raise WxaError("bad_argument", "n_cells",
                           f"counts must lie in 0..C = {c_n} (cells) and 0..V = {v_n} (vertices)")
        nf = np.full(b_n, f_n) if n_forecasts is None else np.asarray(n_forecasts)
        if nf.shape != (b_n,) or nf.dtype.kind not in "iu" or nf.size and (nf.min() < 0 or nf.max() > f_n):
            raise WxaError("bad_argument", "n_forecasts", f"must be a (B,) integer array in 0..F = {f_n}")
        if frame not in _CELL_KEYS:
            raise WxaError("bad_argument", "frame", f"{frame!r} not one of {tuple(_CELL_KEYS)}")
        doc: dict[str, Any] = {"params": {} if params is None else params}
        if speed_kt is not None:
            doc["speed_kt"] = speed_kt
        _, reals, words = self._fast_params(doc)
        pd, pu, o = self._pd_np, self._pu_np, self._o
        pd[o["params"] // 8:o["params"] // 8 + 7] = reals
        pu[self._o_pn // 4:self._o_pn // 4 + 3] = words
        pu[o["frame"] // 4] = self._frame_geo if frame == "geo" else self._frame_local
        pu[o["has_active"] // 4] = 0
        pu[o["has_previous"] // 4] = 0
        ffi = self.mod.ffi
        raw = np.empty((b_n, ffi.sizeof("wxa_result_t")), dtype=np.uint8)
        status = np.empty(b_n, dtype=np.int32)
        if b_n:
            # ffi.from_buffer does not check dtypes: every array is made with its C type here
            def buf(ctype: str, a: np.ndarray, dtype: Any) -> Any:
                return ffi.from_buffer(ctype, np.ascontiguousarray(a, dtype=dtype))

            rc = self.mod.lib.pywrap_plan_batch(
                self.problem, self.workspace, ffi.from_buffer("wxa_result_t[]", raw),
                ffi.from_buffer("int32_t[]", status), b_n, buf("double[]", src, np.float64),
                buf("double[]", dst, np.float64), buf("double[]", xy, np.float64), f_n, c_n, v_n,
                buf("uint32_t[]", nf, np.uint32), buf("uint32_t[]", nc, np.uint32), buf("uint32_t[]", nv, np.uint32))
            if rc != 0:
                raise WxaError("bad_argument", "cells", f"(F, C, V) = {(f_n, c_n, v_n)} beyond the core's arrays")
        return self._decode(raw, status)

    def _decode(self, raw: np.ndarray, status: np.ndarray) -> dict[str, np.ndarray]:
        """The result structs copied by plan_arrays -> the output arrays (zero where not planned)."""
        ffi, b_n = self.mod.ffi, raw.shape[0]
        side = int(self.mod.lib.WXA_MAX_GRID_SIDE)

        def field(name: str, dtype: Any, count: int = 1) -> np.ndarray:
            off = ffi.offsetof("wxa_result_t", name)
            size = np.dtype(dtype).itemsize * count
            return raw[:, off:off + size].copy().view(dtype).reshape((b_n,) if count == 1 else (b_n, count))

        ok = status == 0
        out = {"status": status, "cost": field("cost", np.float64),
               "through_weather": field("through_weather", np.uint32) != 0,
               "expanded": field("expanded", np.uint32), "n": field("n", np.uint32),
               "spacing_m": field("spacing_m", np.float64), "dt_s": field("dt_s", np.float64),
               "n_path": field("n_path", np.uint32), "n_planned": field("n_planned", np.uint32),
               "n_waypoints": field("n_waypoints", np.uint32),
               "path": field("path", np.float64, 2 * side).reshape(b_n, side, 2),
               "path_nodes": field("path_nodes", np.uint16, 2 * side).reshape(b_n, side, 2),
               "waypoint_index": field("waypoint_index", np.uint32, side)}
        for name, arr in out.items():
            if name != "status":
                arr[~ok] = 0
        beyond = np.arange(side)[None, :] >= out["n_path"][:, None]
        out["path"][beyond] = 0.0
        out["path_nodes"][beyond] = 0
        out["waypoint_index"][np.arange(side)[None, :] >= out["n_waypoints"][:, None]] = 0
        st_spec = STATS.setdefault(self.spec.name, {"calls": 0, "max_expanded": 0})
        st_spec["calls"] += int(ok.sum())
        st_spec["max_expanded"] = max(st_spec["max_expanded"], int(out["expanded"].max(initial=0)))
        return out

    def plan(self, scn: Scenario) -> dict[str, Any]:
        self.fill(scn)
        st = self.run()
        r = self.result
        if st != 0:
            name = STATUS_NAMES[st] if 0 <= st < len(STATUS_NAMES) else "internal"
            raise located_error(name, r.err, scn, self.spec)
        st_spec = STATS.setdefault(self.spec.name, {"calls": 0, "max_expanded": 0})
        st_spec["calls"] += 1
        st_spec["max_expanded"] = max(st_spec["max_expanded"], int(r.expanded))
        n_path = int(r.n_path)
        path = [[r.path[i].x, r.path[i].y] for i in range(n_path)]
        nodes = [[int(r.path_nodes[i].col), int(r.path_nodes[i].row)] for i in range(n_path)]
        turns = [int(r.waypoint_index[i]) for i in range(int(r.n_waypoints))]
        return format_result(path, nodes, int(r.n_planned), turns, float(r.cost), bool(r.through_weather),
                             int(r.expanded), int(r.n), float(r.spacing_m), float(r.dt_s))
