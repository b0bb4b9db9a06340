"""The C engine: one spec's generated core through cffi. A CEngine owns one problem/workspace/result
triple (wxavoid.pywrap.engine_layout), fills it from a parsed Scenario or straight from a document
(wxavoid.pywrap.engine_fill), runs the core and reads its result: one dict reader for a plan, one
array reader for a batch (plan_arrays), one status-name lookup (wxavoid.pywrap.errors_c.status_name)."""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import Any

import numpy as np

from wxavoid.spec.core.constants import GATE_MPS
from wxavoid.spec.core.errors import STATUS_TEXT, WxaError
from wxavoid.spec.core.forecast import as_scan, check_arguments
from wxavoid.spec.core.params import SEARCHES, SPECS, Params
from wxavoid.spec.core.result import format_result
from wxavoid.spec.core.scenario import Scenario

from wxavoid.pywrap.engine_fill import (CELL_KEYS, U32_MAX, ParamsReader, Slow, fill, fill_doc, fill_shared_params,
                                        fill_weather, u32)
from wxavoid.pywrap.engine_layout import Layout
from wxavoid.pywrap.errors_c import forecast_error, located_error, status_name

# Per spec: number of successful plans and the largest `expanded` seen (evidence: observed work bound).
STATS: dict[str, dict[str, int]] = {}


def _count(spec_name: str, plans: int, expanded: int) -> None:
    st = STATS.setdefault(spec_name, {"calls": 0, "max_expanded": 0})
    st["calls"] += plans
    st["max_expanded"] = max(st["max_expanded"], expanded)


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


class CEngine:
    """One reusable problem/workspace/result triple (not thread-safe; make one per thread)."""

    def __init__(self, spec_name: str = "default", variant: str | None = None) -> None:
        self.spec = SPECS[spec_name]
        self.mod = load_module(spec_name, variant)
        self.layout = Layout(self.mod)
        self.problem, self.workspace, self.result = self.layout.problem, self.layout.workspace, self.layout.result
        self._params = ParamsReader(self.layout, self.spec)

    # -- fill --------------------------------------------------------------------------------
    def fill(self, scn: Scenario) -> None:
        """The validating path's fill (wxavoid.pywrap.engine_fill.fill)."""
        fill(self.layout, scn)

    def fill_doc(self, doc: Any) -> None:
        """The fast path's fill (wxavoid.pywrap.engine_fill.fill_doc); raises Slow when it does not decide."""
        fill_doc(self.layout, self._params, doc)

    def doc_params(self, doc: dict[str, Any]) -> Params:
        """The parsed Params of a document fill_doc accepted (memoised)."""
        return self._params(doc)[0]

    # -- run -----------------------------------------------------------------------------------
    def run(self) -> int:
        """Call wxa_plan on the filled problem; return the status code."""
        return int(self.mod.lib.wxa_plan(self.problem, self.workspace, self.result))

    def plan(self, scn: Scenario) -> dict[str, Any]:
        """Fill, plan, read; a failed plan raises the located WxaError the Python engine raises."""
        self.fill(scn)
        st = self.run()
        if st != 0:
            raise located_error(status_name(st), self.result.err, scn, self.spec)
        return self._result()

    def try_plan_doc(self, doc: Any) -> dict[str, Any] | None:
        """The result of a doc fill_doc accepts and the core plans; None for any other doc (the
        caller then takes the reference way: parse, fill, plan, located errors)."""
        try:
            self.fill_doc(doc)
        except (Slow, OverflowError, ValueError, TypeError):
            return None
        if self.run() != 0:
            return None
        return self._result()

    def plan_doc(self, doc: Any) -> dict[str, Any]:
        """wxavoid.pywrap.plan(doc, engine="c") without warnings in one pass (fill_doc, wxa_plan, bulk
        result read); a doc the fast path does not decide, or a failed plan, goes the reference way."""
        res = self.try_plan_doc(doc)
        if res is not None:
            return res
        from wxavoid.spec.core.scenario import parse_scenario

        return self.plan(parse_scenario(doc, self.spec))

    def plan_many(self, docs: Any) -> list[dict[str, Any]]:
        """plan_doc over a sequence, one engine, buffers reused."""
        plan_doc = self.plan_doc
        return [plan_doc(d) for d in docs]

    # -- read ----------------------------------------------------------------------------------
    def _result(self) -> dict[str, Any]:
        """The result dict of the plan just run, read from the result struct with bulk numpy copies."""
        r, lay = self.result, self.layout
        expanded, n_path = int(r.expanded), int(r.n_path)
        _count(self.spec.name, 1, expanded)
        path = lay.result_f64[lay.at_path:lay.at_path + 2 * n_path].reshape(n_path, 2).tolist()
        nodes = lay.result_u16[lay.at_nodes:lay.at_nodes + 2 * n_path].reshape(n_path, 2).tolist()
        turns = lay.result_u32[lay.at_turns:lay.at_turns + int(r.n_waypoints)].tolist()
        return format_result(path, nodes, int(r.n_planned), turns, float(r.cost), bool(r.through_weather),
                             expanded, int(r.n), float(r.spacing_m), float(r.dt_s), SEARCHES[int(r.search)])

    def plan_arrays(self, source: Any, target: Any, cells: Any, n_cells: Any, n_vertices: Any, frame: str = "geo",
                    params: dict[str, Any] | None = None, speed_kt: Any = None,
                    n_forecasts: Any = None) -> dict[str, np.ndarray]:
        """B legs with shared params, arrays in and out (wxavoid.pywrap.plan_arrays documents the layout):
        params and frame are set once, then the wrapper's C loop (ffi_build.BATCH_C) scatters each leg
        into the problem struct and runs wxa_plan into that leg's result struct, with no Python per
        leg; the outputs are decoded for the whole batch at the end. Shapes are checked here, values
        by the core (a leg's `status` is its C status code, 0 = ok; nothing is raised for it)."""
        lay = self.layout
        src = np.ascontiguousarray(source, dtype=np.float64)
        dst = np.ascontiguousarray(target, dtype=np.float64)
        xy = np.ascontiguousarray(cells, dtype=np.float64)
        if src.ndim != 2 or src.shape[1] != 2 or dst.shape != src.shape:
            raise WxaError("bad_argument", "source",
                           f"source and target must be (B, 2) arrays, got {src.shape} and {dst.shape}")
        if xy.ndim != 5 or xy.shape[0] != src.shape[0] or xy.shape[4] != 2:
            raise WxaError("bad_argument", "cells", f"must be a (B, F, C, V, 2) array, got {xy.shape}")
        b_n, f_n, c_n, v_n, _ = xy.shape
        if not (1 <= f_n <= lay.max_f and c_n <= lay.max_c and v_n <= lay.max_v):
            raise WxaError("bad_argument", "cells", f"(F, C, V) = {(f_n, c_n, v_n)} beyond the spec's "
                                                    f"({lay.max_f}, {lay.max_c}, {lay.max_v}), F >= 1")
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
        if frame not in CELL_KEYS:
            raise WxaError("bad_argument", "frame", f"{frame!r} not one of {tuple(CELL_KEYS)}")
        fill_shared_params(self.layout, self._params, frame, params, speed_kt)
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
        side = self.layout.side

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
        _count(self.spec.name, int(ok.sum()), int(out["expanded"].max(initial=0)))
        return out

    # -- the core's other entry points -----------------------------------------------------------
    def forecast(self, scan1: Any, scan2: Any, T_s: float, dT_s: float, n: int = 3,
                 lead_s: float = 0.0, gate_mps: float = GATE_MPS) -> list[list[np.ndarray]]:
        """wxa_forecast() on two scans of (k, 2) arrays (metres); the same contract, refusals and
        located errors as wxavoid.spec.core.forecast.forecast with this core's spec."""
        ffi, lib = self.mod.ffi, self.mod.lib
        if not hasattr(self, "_scans"):
            self._scans = ffi.new("wxa_weather_t[2]")
            self._fout = ffi.new("wxa_weather_t[]", self.layout.max_f)
            self._fp = ffi.new("wxa_forecast_params_t *")
            self._ferr = ffi.new("wxa_error_t *")
        reals = (T_s, dT_s, lead_s, gate_mps)
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in reals):
            check_arguments(T_s, dT_s, n, lead_s, gate_mps, self.layout.max_f)   # raises what the reference raises
        fill_weather(self.layout, self._scans[0], as_scan(1, scan1))
        fill_weather(self.layout, self._scans[1], as_scan(2, scan2))
        fp = self._fp
        fp.t_s, fp.dt_s, fp.lead_s, fp.gate_mps = (float(v) for v in reals)
        fp.n = u32(n) if isinstance(n, int) and not isinstance(n, bool) else U32_MAX
        st = int(lib.wxa_forecast(ffi.addressof(self._scans[0]), ffi.addressof(self._scans[1]), fp, self._fout, self._ferr))
        if st != 0:
            name = status_name(st)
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
            name = status_name(st)
            raise WxaError(name, "project", STATUS_TEXT.get(name, "unknown status") + " (C core)")
        return (float(pts[3].x), float(pts[3].y))
