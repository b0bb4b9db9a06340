"""Where the generated core's structs keep their fields, for one cffi module: the problem, workspace
and result structs a CEngine owns, their float64/uint32/uint16 views and the offsets the fast paths
write and read (every double of these structs is 8-byte aligned)."""

from __future__ import annotations

from types import ModuleType
from typing import Any

import numpy as np

N_HEAD = 15                 # the fast fill's staged doubles before the vertices: 4 points, 7 params reals


class Layout:
    """One problem/workspace/result triple of a cffi module, views of its bytes and field offsets
    (`off_*`: bytes; `at_*`: indices into the view of the field's element type)."""

    def __init__(self, mod: ModuleType) -> None:
        self.mod = mod
        ffi, lib = mod.ffi, mod.lib
        self.problem = ffi.new("wxa_problem_t *")
        self.workspace = ffi.new("wxa_workspace_t *")
        self.result = ffi.new("wxa_result_t *")
        self.max_f, self.max_c = int(lib.WXA_MAX_FORECASTS), int(lib.WXA_MAX_CELLS)
        self.max_v, self.side = int(lib.WXA_MAX_VERTICES), int(lib.WXA_MAX_GRID_SIDE)
        self.frame_geo, self.frame_local = int(lib.WXA_FRAME_GEO), int(lib.WXA_FRAME_LOCAL)
        # the result struct, read in bulk
        self.result_f64 = np.frombuffer(ffi.buffer(self.result), dtype=np.float64)
        self.result_u16 = np.frombuffer(ffi.buffer(self.result), dtype=np.uint16)
        self.result_u32 = np.frombuffer(ffi.buffer(self.result), dtype=np.uint32)
        off = ffi.offsetof
        self.at_path = off("wxa_result_t", "path") // 8
        self.at_nodes = off("wxa_result_t", "path_nodes") // 2
        self.at_turns = off("wxa_result_t", "waypoint_index") // 4
        # the problem struct, written in bulk
        size = ffi.sizeof("wxa_problem_t")
        self.problem_f64 = np.frombuffer(ffi.buffer(self.problem), dtype=np.uint8)[:size // 8 * 8].view(np.float64)
        self.problem_u32 = np.frombuffer(ffi.buffer(self.problem), dtype=np.uint8)[:size // 4 * 4].view(np.uint32)
        self.off = {f: off("wxa_problem_t", f) for f in ("frame", "source", "target", "has_active", "active",
                                                          "has_previous", "previous", "n_forecasts", "params")}
        self.off_n_intent = self.off["params"] + off("wxa_params_t", "n_intent")
        fc, ws = off("wxa_problem_t", "forecasts"), ffi.sizeof("wxa_weather_t")
        cl, cs = off("wxa_weather_t", "cells"), ffi.sizeof("wxa_cell_t")
        self.at_n_cells = [(fc + k * ws) // 4 for k in range(self.max_f)]
        self.off_cell = [[fc + k * ws + cl + c * cs for c in range(self.max_c)] for k in range(self.max_f)]
        self.off_cx, self.off_cy = off("wxa_cell_t", "x"), off("wxa_cell_t", "y")
        # the staging doubles cffi converts a list into before numpy scatters them
        self.stage = ffi.new("double[]", N_HEAD + 2 * self.max_f * self.max_c * self.max_v)
        self.stage_f64 = np.frombuffer(ffi.buffer(self.stage), dtype=np.float64)
        self._scatter_memo: dict[Any, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    def scatter(self, sig: tuple[tuple[int, ...], tuple[int, ...]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For weather sets of sig[0] cells whose vertex counts are sig[1] (flattened): the float64
        slots of [points and params reals] + every x + every y, and the uint32 slots and values of
        n_forecasts, every n_cells and every n_vertices (memoised per shape)."""
        hit = self._scatter_memo.get(sig)
        if hit is not None:
            return hit
        n_sets, n_verts = sig
        o = self.off
        head = [o[f] // 8 + i for f in ("source", "target", "active", "previous") for i in (0, 1)]
        head += [o["params"] // 8 + i for i in range(7)]
        xs: list[np.ndarray] = []
        ys: list[np.ndarray] = []
        u_idx, u_val = [o["n_forecasts"] // 4], [len(n_sets)]
        j = 0
        for k in range(self.max_f):
            n_c = n_sets[k] if k < len(n_sets) else 0
            u_idx.append(self.at_n_cells[k])
            u_val.append(n_c)
            for c in range(n_c):
                oc, m = self.off_cell[k][c], n_verts[j]
                u_idx.append(oc // 4)
                u_val.append(m)
                xs.append((oc + self.off_cx) // 8 + np.arange(m))
                ys.append((oc + self.off_cy) // 8 + np.arange(m))
                j += 1
        idx = np.concatenate([np.asarray(head, dtype=np.intp)] + [a.astype(np.intp) for a in xs + ys])
        hit = (idx, np.asarray(u_idx, dtype=np.intp), np.asarray(u_val, dtype=np.uint32))
        if len(self._scatter_memo) > 256:
            self._scatter_memo.clear()
        self._scatter_memo[sig] = hit
        return hit
