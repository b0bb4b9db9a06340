"""The C engine: a parsed Scenario -> the generated core through cffi.

Counts are passed through as given (arrays filled up to the struct's capacity)
so that the C core's own validation answers oversize inputs."""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import Any

import numpy as np

from spec.core.constants import GATE_MPS
from spec.core.errors import STATUS_NAMES, STATUS_TEXT, WxaError
from spec.core.params import SPECS
from spec.core.result import format_result
from spec.core.scenario import Scenario

from pywrap.errors_c import located_error

_OBST = {"segment": 0, "node": 1}
# Per spec: number of successful plans and the largest `expanded` seen (evidence: observed work bound).
STATS: dict[str, dict[str, int]] = {}
_U32_MAX = 0xFFFFFFFF


def load_module(spec_name: str, variant: str | None = None) -> ModuleType:
    """Import pywrap._wxa_<spec>[_<variant>] and check it was built from this spec."""
    name = f"pywrap._wxa_{spec_name}" + (f"_{variant}" if variant else "")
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
        """wxa_forecast() on two scans of (k, 2) arrays (metres); the same contract as spec.forecast."""
        ffi, lib = self.mod.ffi, self.mod.lib
        if not hasattr(self, "_scans"):
            self._scans = ffi.new("wxa_weather_t[2]")
            self._fout = ffi.new("wxa_weather_t[]", self.max_f)
            self._fp = ffi.new("wxa_forecast_params_t *")
        self._weather(self._scans[0], scan1)
        self._weather(self._scans[1], scan2)
        fp = self._fp
        fp.t_s, fp.dt_s, fp.lead_s, fp.gate_mps = float(T_s), float(dT_s), float(lead_s), float(gate_mps)
        fp.n = _u32(n) if isinstance(n, int) and not isinstance(n, bool) else _U32_MAX
        st = int(lib.wxa_forecast(ffi.addressof(self._scans[0]), ffi.addressof(self._scans[1]), fp, self._fout))
        if st != 0:
            name = STATUS_NAMES[st] if 0 <= st < len(STATUS_NAMES) else "internal"
            raise WxaError(name, "forecast", STATUS_TEXT.get(name, "unknown status") + " (C core)")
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
        """wxa_project / wxa_unproject of one point for the leg source -> target (spec.core.frame.project)."""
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
