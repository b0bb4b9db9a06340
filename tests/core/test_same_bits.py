"""The same bits on every C library (WXA-REQ-036): c_core/tests/same_bits.c, built statically against glibc
(gcc) and musl (musl-gcc) with the core's flags, prints the trigonometry, projections and geo plans of inputs
it makes by integer arithmetic; both builds must print the same bytes, and those the Python reference
prints for the same inputs (repeated here: the same xorshift, the same exact conversions)."""

from __future__ import annotations

import os
import shutil
import struct
import subprocess
from pathlib import Path

import pytest

import wxavoid.pywrap
from wxavoid.spec import WxaError
from wxavoid.spec.core import trig
from wxavoid.spec.core.errors import STATUS_CODE
from evidence.common import FLAGS

ROOT = Path(__file__).resolve().parents[2]
DRIVER = ROOT / "c_core" / "tests" / "same_bits.c"
GEN = ROOT / "c_core" / "generated" / "default"
N_TRIG = 2000          # draws of each trig input kind (two sin_cos, an atan2 and an asin per draw)
N_PLANS = 300          # geo plans, each with a projection and an inverse projection
MASK = (1 << 64) - 1


class XorShift:
    """same_bits.c's generator, step for step."""

    def __init__(self) -> None:
        self.state = 0x9E3779B97F4A7C15

    def u64(self) -> int:
        x = self.state
        x ^= (x << 13) & MASK
        x ^= x >> 7
        x ^= (x << 17) & MASK
        self.state = x
        return x

    def unit(self) -> float:
        return float(self.u64() >> 11) * (1.0 / 9007199254740992.0)

    def scaled(self, lo: int, hi: int) -> float:
        r = self.u64()
        e = (lo + 1023) + ((r >> 52) % (hi - lo + 1))
        return _double((r & 0x800FFFFFFFFFFFFF) | (e << 52))


def _double(u: int) -> float:
    return struct.unpack("<d", struct.pack("<Q", u))[0]


def _hex(v: float | int) -> str:
    u = struct.unpack("<Q", struct.pack("<d", v))[0] if isinstance(v, float) else v
    return f"{u:016x}"


def _line(tag: str, *vals: float | int) -> str:
    return " ".join([tag, *(_hex(v) for v in vals)])


def expected(n_trig: int, n_plans: int) -> str:
    """What same_bits.c must print, from the Python reference."""
    g = XorShift()
    out: list[str] = []
    ranges = (0.8, 8.0, 30.0, 1024.0)
    for i in range(n_trig):
        x = ((2.0 * g.unit()) - 1.0) * ranges[i % 4]
        xs = g.scaled(-40, 9)
        y, yx = g.scaled(-30, 30), g.scaled(-30, 30)
        u = g.unit()
        a = ((2.0 * u) - 1.0) if i % 2 == 0 else (1.0 - (((u * u) * u) * u))
        out.append(_line("sc", x, *trig.sin_cos(x)))
        out.append(_line("sc", xs, *trig.sin_cos(xs)))
        out.append(_line("at", y, yx, trig.atan2(y, yx)))
        out.append(_line("as", a, trig.asin(a)))
    for i in range(n_plans):
        lon = -170.0 + (340.0 * g.unit())
        lat = -60.0 + (120.0 * g.unit())
        tlon = lon + ((8.0 * g.unit()) - 4.0)
        tlat = lat + ((8.0 * g.unit()) - 4.0)
        cx = (0.5 * (lon + tlon)) + ((g.unit() - 0.5) * 2.0)
        cy = (0.5 * (lat + tlat)) + ((g.unit() - 0.5) * 2.0)
        h = 0.1 + (0.5 * g.unit())
        ux = (g.unit() - 0.5) * 4.0e5
        uy = (g.unit() - 0.5) * 4.0e5
        src, dst = (lon, lat), (tlon, tlat)
        ring = [(cx - h, cy - h), (cx + h, cy - h), (cx + h, cy + h), (cx - h, cy + h)]
        doc = {"source": list(src), "target": list(dst),
               "forecasts": [[{"lon": [p[0] for p in ring], "lat": [p[1] for p in ring]}]]}
        try:
            r = wxavoid.pywrap.plan(doc, engine="python", spec="default")
        except WxaError as exc:
            out.append(_line("plan", i, STATUS_CODE[exc.code]))
        else:
            vals: list[float | int] = [i, STATUS_CODE["ok"], r["grid"]["n"], r["expanded"], int(r["through_weather"]),
                                       float(r["cost"]), len(r["path"])]
            vals += [float(c) for p in r["path"] for c in p]
            vals += [len(r["waypoints"])] + [float(c) for p in r["waypoints"] for c in p]
            out.append(_line("plan", *vals))
        q = wxavoid.pywrap.project(src, dst, ring[0], engine="python", spec="default")
        out.append(_line("proj", i, 0, ring[0][0], ring[0][1], *q))
        q = wxavoid.pywrap.project(src, dst, (ux, uy), inverse=True, engine="python", spec="default")
        out.append(_line("unproj", i, 0, ux, uy, *q))
    return "\n".join(out) + "\n"


def _build(cc: str, out: Path) -> Path:
    """same_bits.c with the generated default core, static, the core's flags (c_core/flags.mk CFLAGS_CORE)."""
    subprocess.run([cc, *FLAGS["CFLAGS_CORE"], "-static", f"-I{GEN}", str(DRIVER), "-o", str(out), "-lm"], check=True,
                   capture_output=True, text=True)
    return out


def _run(exe: Path) -> tuple[str, str]:
    """(the libc line, the results)."""
    out = subprocess.run([str(exe), str(N_TRIG), str(N_PLANS)], check=True, capture_output=True, text=True).stdout
    head, _, rest = out.partition("\n")
    return head, rest


@pytest.fixture(scope="module")
def reference() -> str:
    return expected(N_TRIG, N_PLANS)


@pytest.fixture(scope="module")
def glibc_output(tmp_path_factory: pytest.TempPathFactory) -> str:
    head, out = _run(_build("gcc", tmp_path_factory.mktemp("glibc") / "same_bits"))
    assert head == "libc glibc"
    return out


def _musl_gcc() -> str:
    """musl-gcc (Debian package musl-tools): required when WXA_REQUIRE_MUSL=1 (.ci/run), else skipped if absent."""
    cc = shutil.which("musl-gcc")
    if cc:
        return cc
    if os.environ.get("WXA_REQUIRE_MUSL") == "1":
        pytest.fail("musl-gcc is missing: the musl build must be checked in CI (apt-get install musl-tools)")
    pytest.skip("musl-gcc is not installed (Debian package musl-tools): the musl build is not checked")


@pytest.mark.req("WXA-REQ-036", "WXA-REQ-008", "WXA-REQ-034")
def test_glibc_build_prints_the_python_reference(glibc_output, reference):
    assert glibc_output.count("\nplan ") + glibc_output.startswith("plan ") == N_PLANS
    assert glibc_output.count("\nsc ") + glibc_output.startswith("sc ") == 2 * N_TRIG
    ok = [ln for ln in glibc_output.splitlines() if ln.startswith("plan ") and ln.split()[2] == "0" * 16]
    assert len(ok) > 0.9 * N_PLANS                  # the plans are planned, not refused
    assert glibc_output == reference


@pytest.mark.req("WXA-REQ-036", "WXA-REQ-008", "WXA-REQ-034")
def test_musl_build_prints_the_same_bytes_as_glibc_and_python(tmp_path, glibc_output, reference):
    head, out = _run(_build(_musl_gcc(), tmp_path / "same_bits_musl"))
    assert head == "libc other"                     # musl's headers, not glibc's
    assert out == glibc_output
    assert out == reference

