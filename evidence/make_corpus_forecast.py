"""Seeds of the wxa_forecast fuzz target (c_core/fuzz/fuzz_forecast.c, byte layout there) and its
regression inputs: `python -m evidence.make_corpus_forecast` writes c_core/fuzz/corpus_forecast/
(each seed named after the status its call must answer: ok_*, err_<status>_*) and the defect inputs of
c_core/fuzz/regressions_forecast/."""

from __future__ import annotations

import struct
from pathlib import Path

from wxavoid.spec.core.params import SPECS

ROOT = Path(__file__).resolve().parents[1]
SPEC = SPECS["default"]
SUBNORMAL, INF, NAN, MINUS_DT = 2, 8, 10, 11     # boundary-table indices of the harness


def raw(v: float) -> bytes:
    return bytes([192]) + struct.pack("<d", v)


def boundary(idx: int) -> bytes:
    return bytes([128 + idx])


def polygon(cx: int, cy: int, r: int, nv: int = 8) -> bytes:
    return bytes([nv, 0]) + struct.pack("<hhB", cx, cy, r)


def scan(*cells: bytes, count: int | None = None) -> bytes:
    return bytes([len(cells) if count is None else count]) + b"".join(cells)


def params(t: bytes, dt: bytes, lead: bytes, gate: bytes, n: int = 3) -> bytes:
    return t + dt + lead + gate + bytes([n])


def seeds() -> dict[str, bytes]:
    one = scan(polygon(0, 0, 50)), scan(polygon(10, 0, 50))
    ok = params(raw(120.0), raw(100.0), raw(0.0), raw(40.0))
    s = {
        "ok_basic": ok + b"".join(one),
        "ok_lead_minus_dt": params(raw(120.0), raw(100.0), boundary(MINUS_DT), raw(40.0)) + b"".join(one),
        "ok_gate_off_three_cells": params(raw(60.0), raw(225.0), raw(0.0), boundary(INF), 2)
        + scan(polygon(0, 0, 50), polygon(300, 0, 40), polygon(-300, 200, 30))
        + scan(polygon(5, 5, 50), polygon(290, 10, 40), polygon(-310, 190, 30)),
        "ok_scan1_empty": ok + scan() + one[1],
        "err_nonfinite_t_nan": params(boundary(NAN), raw(100.0), raw(0.0), raw(40.0)) + b"".join(one),
        "err_param_range_n0": params(raw(120.0), raw(100.0), raw(0.0), raw(40.0), 0) + b"".join(one),
        "err_param_range_lead": params(raw(120.0), raw(100.0), raw(-100.5), raw(40.0)) + b"".join(one),
        "err_too_many_cells": ok + one[0] + scan(count=SPEC.max_cells + 1),
        "err_cell_degenerate": ok + one[0] + scan(polygon(0, 0, 50, nv=2)),
        "err_forecast_nonfinite_huge_dt": params(raw(60.0), raw(1e308), raw(0.0), raw(40.0)) + b"".join(one),
    }
    return s


def regressions() -> dict[str, bytes]:
    one = scan(polygon(0, 0, 50)) + scan(polygon(10, 0, 50))
    return {
        # subnormal T with the gate off: v = d / T overflows to inf; wxa_forecast answered ok with inf vertices
        "forecast-subnormal-t-inf-gate": params(boundary(SUBNORMAL), raw(100.0), raw(0.0), boundary(INF)) + one,
        # the same with lead = -dT: h = 0 for the first forecast, 0 * inf = NaN vertices with ok
        "forecast-lead-minus-dt-nan": params(boundary(SUBNORMAL), raw(100.0), boundary(MINUS_DT), boundary(INF)) + one,
    }


def main() -> int:
    for sub, files in (("corpus_forecast", seeds()), ("regressions_forecast", regressions())):
        d = ROOT / "c_core" / "fuzz" / sub
        d.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (d / name).write_bytes(data)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
