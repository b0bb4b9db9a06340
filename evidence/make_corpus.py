"""Write the seed corpus of the libFuzzer target c_core/fuzz/fuzz_plan.c.

The seeds use the byte layout documented at the top of fuzz_plan.c: each seed
is a readable, named scenario (the thesis leg, the C tests' leg, every
validation error, full-size weather sets, NULL pointers ...). The output is
committed (c_core/fuzz/corpus/); rerun after changing the layout:

    python -m evidence.make_corpus [--out DIR]

Sizes come from c_core/generated/default/wxa_config.h (the fuzz target's spec).
"""

from __future__ import annotations

import argparse
import re
import struct
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "c_core" / "generated" / "default" / "wxa_config.h"
OUT = ROOT / "c_core" / "fuzz" / "corpus"


def config() -> dict[str, int]:
    txt = CONFIG.read_text()
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"#define WXA_(MAX_\w+) (\d+)u", txt)}


CFG = config()
MAX_CELLS = CFG["MAX_CELLS"]
MAX_VERTICES = CFG["MAX_VERTICES"]
MAX_FORECASTS = CFG["MAX_FORECASTS"]
MAX_INTENT = CFG["MAX_INTENT"]
MAX_GRID_SIDE = CFG["MAX_GRID_SIDE"]
D = 18520.0  # default d_corr_m

# ctl bits
LOCAL, GEO, RAW_FRAME = 0, 1, 3
ACTIVE, PREVIOUS, REPLAN, TWICE = 4, 8, 16, 32
MODE_NULL, MODE_NAME = 0x80, 0xC0
WXA_STATUS_COUNT = int(re.search(r"#define WXA_STATUS_COUNT (\d+)", (CONFIG.parent / "wxa_planner.h").read_text()).group(1))


class Seed:
    """Byte writer mirroring the decoder of fuzz_plan.c."""

    def __init__(self) -> None:
        self.b = bytearray()

    def u8(self, v: int) -> "Seed":
        self.b += struct.pack("<B", v & 0xFF)
        return self

    def i8(self, v: int) -> "Seed":
        self.b += struct.pack("<b", max(-128, min(127, int(round(v)))))
        return self

    def u16(self, v: int) -> "Seed":
        self.b += struct.pack("<H", v)
        return self

    def i16(self, v: float) -> "Seed":
        self.b += struct.pack("<h", max(-32768, min(32767, int(round(v)))))
        return self

    def u32(self, v: int) -> "Seed":
        self.b += struct.pack("<I", v & 0xFFFFFFFF)
        return self

    def f64(self, v: float) -> "Seed":
        self.b += struct.pack("<d", v)
        return self

    def raw_f64(self, bits: int) -> "Seed":
        self.b += struct.pack("<Q", bits)
        return self

    # --- header -----------------------------------------------------------
    def header(self, ctl: int, n_forecasts: int, params: list[tuple] | None = None,
               n_intent: int = 0, obstacle: int = 0, radar: int = 0, raw_frame: int | None = None,
               name_code: int | None = None) -> "Seed":
        self.u8(ctl)
        if name_code is not None:         # MODE_NAME: a status code for wxa_status_name first
            self.u32(name_code)
        if raw_frame is not None:
            self.u32(raw_frame)
        self.u8(n_forecasts)
        params = params or [("default",)] * 7
        for p in params:
            if p[0] == "default":
                self.u8(0)
            elif p[0] == "scaled":        # fraction of [min, max]
                self.u8(128).u16(int(round(p[1] * 65535)))
            elif p[0] == "boundary":      # 0 lo, 1 hi, 2 below lo, 3 above hi, 4 0, 5 -0, 6 -1, 7 1e308
                self.u8(224 + p[1])
            elif p[0] == "raw":
                self.u8(240).f64(p[1])
            elif p[0] == "rawbits":
                self.u8(240).raw_f64(p[1])
        self.u8(0 if n_intent == 0 else n_intent + 1)   # decoder: (b - 1) % (MAX_INTENT + 2)
        self.u8(obstacle).u8(radar)
        return self

    def leg_local(self, sx_km: float, sy_km: float, dx_m: float, dy_m: float) -> "Seed":
        return self.u8(0).i16(sx_km).i16(sy_km).i16(dx_m / 40.0).i16(dy_m / 40.0)

    def leg_geo(self, slon: float, slat: float, tlon: float, tlat: float) -> "Seed":
        ulon, ulat = 180.0 / 32767.0, 90.0 / 32767.0
        s_lon, s_lat = round(slon / ulon), round(slat / ulat)
        return (self.u8(0).i16(s_lon).i16(s_lat)
                .i16((tlon - s_lon * ulon) / 0.0004).i16((tlat - s_lat * ulat) / 0.0004))

    def leg_raw(self, sx: float, sy: float, tx: float, ty: float) -> "Seed":
        return self.u8(1).f64(sx).f64(sy).f64(tx).f64(ty)

    def leg_mode(self, mode: int, sx: int, sy: int, dx: int, dy: int) -> "Seed":
        return self.u8(mode).i16(sx).i16(sy).i16(dx).i16(dy)

    # --- cells --------------------------------------------------------------
    def count(self, n: int) -> "Seed":
        if n == MAX_CELLS + 1:
            return self.u8(255)
        if n < 5:
            return self.u8(n)
        return self.u8(128 + n)

    def polygon(self, nv: int, t: float, ox: float, oy: float, radius: int, rot: int = 0,
                closing: bool = False, cw: bool = False, jitter: list[tuple[int, int]] | None = None) -> "Seed":
        """Regular polygon of nv vertices at fraction t along the leg, offset (ox, oy) units,
        radius (1 + radius) * 500 m (geo: * 0.005 deg)."""
        kind = 2 if jitter is not None else 0
        self.u8(kind | (4 if closing else 0) | (8 if cw else 0))
        self.u8(nv - 3).u8(int(round(t * 255))).i8(ox).i8(oy).u8(radius).u8(rot)
        if jitter is not None:
            for jx, jy in jitter:
                self.i8(jx).i8(jy)
        return self

    def raw_cell(self, pts: list[tuple[float, float]], n_vertices: int | None = None) -> "Seed":
        self.u8(3)
        nb = len(pts) if n_vertices is None else n_vertices
        self.u8(nb)
        for x, y in pts:
            self.f64(x).f64(y)
        return self

    def data(self) -> bytes:
        return bytes(self.b)


def base_local(ctl: int = LOCAL, **kw) -> Seed:
    """The C tests' leg: 10 spacings north, one square cell ahead on the leg."""
    return Seed().header(ctl, 1, **kw).leg_local(0, 0, 0, 10 * D)


def square_cell(e: Seed) -> Seed:
    """One weather set of one square cell ahead on the leg."""
    return e.count(1).polygon(4, 0.4, 0, 0, 48, rot=32)


def valid_seeds() -> dict[str, bytes]:
    """Problems the planner accepts: both frames, replans, previous/active, parameters, full sizes, poles."""
    s: dict[str, bytes] = {}
    s["ok_local_square"] = square_cell(base_local()).data()
    s["ok_local_twice_replan"] = square_cell(base_local(LOCAL | TWICE | REPLAN)).u8(3).data()
    s["ok_geo_thesis_4_11"] = (Seed().header(GEO | REPLAN, 1).leg_geo(9.2, 47.5, 12.0, 50.0)
                               .count(1).polygon(8, 0.5, 0, 0, 40).u8(5).data())
    s["ok_geo_radar_previous"] = (Seed().header(GEO | PREVIOUS | REPLAN, 2, radar=2).leg_geo(9.2, 47.5, 12.0, 50.0)
                                  .u8(0).i16(-200).i16(-200)
                                  .count(2).polygon(8, 0.3, 5, 0, 30).polygon(6, 0.7, -5, 3, 20)
                                  .count(1).polygon(10, 0.5, 0, 0, 60).u8(7).data())
    three = Seed().header(LOCAL | TWICE, 3, n_intent=MAX_INTENT, obstacle=1).leg_local(-50, 20, 30000, 600000)
    for k in range(3):
        three.count(3)
        for c in range(3):
            three.polygon(5 + c, 0.25 * (c + 1), 3 * k - 3, 0, 20 + 5 * c, rot=17 * c, closing=(c == 1), cw=(c == 2))
    s["ok_three_sets_node_test"] = three.data()
    s["ok_active_node_previous"] = (Seed().header(LOCAL | ACTIVE | PREVIOUS, 1, n_intent=3)
                                    .leg_local(0, 0, 0, 20 * D)
                                    .u8(0).u8(4).u8(11).i8(3).i8(-2)          # active: grid node col 4, row 11
                                    .u8(0).i16(-100).i16(-300)                # previous: offset
                                    .count(2).polygon(4, 0.5, 0, 0, 30).polygon(12, 0.8, 10, 0, 10).data())
    s["ok_params_scaled"] = (Seed().header(LOCAL, 1, params=[("scaled", 0.01), ("scaled", 0.3), ("scaled", 0.9),
                                                             ("scaled", 0.5), ("scaled", 1.0), ("scaled", 0.0),
                                                             ("scaled", 0.2)], n_intent=2)
                             .leg_local(0, 0, 8000, 60000).count(1).polygon(6, 0.5, 0, 0, 8).data())
    s["ok_params_boundaries"] = (Seed().header(LOCAL | TWICE, 1, params=[("boundary", 1), ("boundary", 0),
                                                                         ("boundary", 1), ("boundary", 0),
                                                                         ("boundary", 1), ("boundary", 0),
                                                                         ("boundary", 0)])
                                 .leg_local(0, 0, 0, 3 * 200000.0).count(1).polygon(4, 0.5, 0, 0, 100).data())
    s["ok_area_filter"] = (Seed().header(LOCAL, 1, params=[("default",)] * 5 + [("raw", 1e9), ("default",)])
                           .leg_local(0, 0, 0, 10 * D).count(2).polygon(4, 0.4, 0, 0, 48).polygon(4, 0.6, 0, 0, 10).data())
    full = Seed().header(LOCAL, MAX_FORECASTS).leg_local(0, 0, 0, (MAX_GRID_SIDE - 1) * D * 0.999)
    for k in range(MAX_FORECASTS):
        full.count(MAX_CELLS)
        for c in range(MAX_CELLS):
            full.polygon(MAX_VERTICES, (c + 0.5) / MAX_CELLS, (c % 9) - 4 + k, 0, 3 + (c % 5), rot=c)
    s["ok_full_size_sets"] = full.data()
    s["ok_max_grid_geo"] = (Seed().header(GEO, 1).leg_geo(-70.0, 60.0, -50.0, 65.0)
                            .count(1).polygon(8, 0.5, 0, 0, 200).data())
    s["ok_near_pole_geo"] = Seed().header(GEO | REPLAN, 1).leg_geo(10.0, 88.0, -170.0, 89.0).count(0).u8(1).data()
    s["ok_antimeridian_geo"] = (Seed().header(GEO | REPLAN, 1).leg_raw(179.0, -10.0, -179.0, -9.0)
                                .count(1).polygon(8, 0.5, 0, 0, 20).u8(2).data())

    # a 1 cm leg at the south pole, replanned: nodes 5 mm apart, below the geo round-trip accuracy
    s["ok_geo_tiny_leg_pole_replan"] = (Seed().header(GEO | REPLAN, 1).leg_mode(2, 1, -32767, 0, 10)
                                        .count(0).u8(1).data())
    return s


def error_seeds() -> dict[str, bytes]:
    """One seed per validation error (the first error wins, WXA-REQ-026)."""
    s: dict[str, bytes] = {}
    s["err_nonfinite_param"] = base_local(params=[("rawbits", 0x7FF8000000000000)] + [("default",)] * 6).data()
    s["err_param_range_epsilon"] = base_local(params=[("default",)] * 4 + [("boundary", 0)] + [("default",)] * 2).data()
    s["err_param_range_n_intent"] = square_cell(base_local(n_intent=MAX_INTENT + 1)).data()
    s["err_param_range_frame"] = Seed().header(RAW_FRAME, 1, raw_frame=5).leg_local(0, 0, 0, 10 * D).data()
    s["err_forecast_count_0"] = Seed().header(LOCAL, 0).leg_local(0, 0, 0, 10 * D).data()
    s["err_forecast_count_max1"] = Seed().header(LOCAL, MAX_FORECASTS + 1).leg_local(0, 0, 0, 10 * D).data()
    s["err_coordinate_range_geo"] = Seed().header(GEO, 1).leg_raw(9.2, 91.0, 12.0, 50.0).count(0).data()
    s["err_nonfinite_source"] = Seed().header(LOCAL, 1).leg_raw(float("inf"), 0.0, 0.0, 1e5).count(0).data()
    s["err_too_many_cells"] = base_local().count(MAX_CELLS + 1).data()
    s["err_too_many_vertices"] = base_local().count(1).raw_cell([], n_vertices=255).data()
    s["err_cell_degenerate"] = base_local().count(1).raw_cell([(0.0, 50000.0), (1000.0, 50000.0)]).data()
    s["err_cell_nonconvex"] = base_local().count(1).polygon(
        6, 0.5, 0, 0, 40, jitter=[(0, 0), (-60, -60), (0, 0), (0, 0), (0, 0), (0, 0)]).data()
    s["err_degenerate_leg"] = Seed().header(LOCAL, 1).leg_mode(2, 5, 5, 0, 0).count(0).data()
    s["err_leg_too_long"] = Seed().header(LOCAL, 1).leg_local(0, 0, 0, (MAX_GRID_SIDE - 1) * D + 1000.0).count(0).data()
    s["err_active_off_grid"] = (Seed().header(LOCAL | ACTIVE, 1).leg_local(0, 0, 0, 10 * D)
                                .u8(1).i16(0.3 * D / 50).i16(2 * D / 50).count(0).data())
    s["err_active_unreachable"] = (Seed().header(LOCAL | ACTIVE, 1).leg_local(0, 0, 0, 10 * D)
                                   .u8(0).u8(8).u8(0).i8(0).i8(0).count(0).data())
    s["err_previous_invalid"] = Seed().header(LOCAL, 1, radar=2).leg_local(0, 0, 0, 10 * D).count(0).data()
    s["err_previous_invalid_equals_active"] = (Seed().header(LOCAL | ACTIVE | PREVIOUS, 1).leg_local(0, 0, 0, 10 * D)
                                       .u8(0).u8(2).u8(5).i8(0).i8(0).u8(2).count(0).data())
    return s


def api_seeds() -> dict[str, bytes]:
    """API calls outside wxa_plan's happy path."""
    s: dict[str, bytes] = {}
    s["api_null_pointers"] = Seed().u8(MODE_NULL).u32(7).data()
    s["api_status_name_negative"] = Seed().u8(MODE_NULL).u32(-3).data()
    s["api_status_name_then_plan"] = square_cell(base_local(MODE_NAME | LOCAL, name_code=WXA_STATUS_COUNT)).data()
    return s


def seeds() -> dict[str, bytes]:
    """Every committed seed, by name: valid problems, then one per error, then API misuse."""
    return {**valid_seeds(), **error_seeds(), **api_seeds()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=OUT)
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    total = 0
    for name, data in sorted(seeds().items()):
        (a.out / name).write_bytes(data)
        total += len(data)
    print(f"wrote {len(seeds())} seeds, {total} bytes, to {a.out}")


if __name__ == "__main__":
    main()
