"""Hostile files: seeded mutations of real radar files (truncated, bit-flipped,
zero-length, random bytes, oversized) given to `wxavoid cells`, and hostile
GeoJSON (truncated, bit-flipped, wrong types, NaN, 100,000-deep nesting, huge)
given to `wxavoid cells`-made output's readers: `wxavoid forecast` and
`wxavoid plan SCENARIO --weather`. Every run ends with exit status 0 (the
mutation left a readable file) or 2 with the error JSON on stdout; never an
uncaught exception (in process) or a traceback (subprocess)."""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wxavoid.pywrap.cli import main
from wxavoid.spec.ingest import formats, geojson
from tests.support.ingest_data import FIXTURES, KLBB, OPERA_DIR, ROOT

os.environ.setdefault("PYART_QUIET", "1")
pytestmark = pytest.mark.filterwarnings("ignore")     # numpy / Py-ART warnings on nonsense values
LEG = {"source": [21.0, 50.5], "target": [23.0, 51.8], "speed_kt": 180, "forecasts": []}
RADAR_KINDS = ("truncate", "bitflip", "payload", "zero", "random", "oversized")
JSON_KINDS = ("truncate", "bitflip", "wrong_type", "nan", "deep", "huge", "many")


def radar_sources() -> list[Path]:
    """Real radar files: the shared OPERA composites and KLBB volume, and Py-ART's NEXRAD samples."""
    if not OPERA_DIR.is_dir() or not KLBB.exists():
        pytest.skip(f"shared data not found at {OPERA_DIR.parent.parent}")
    testing = pytest.importorskip("pyart.testing")
    return [OPERA_DIR / "T_PAAH21_C_EUOC_20180824184500.hdf", KLBB] + [
        Path(getattr(testing, n)) for n in ("NEXRAD_ARCHIVE_MSG1_FILE", "NEXRAD_ARCHIVE_MSG31_FILE",
                                            "NEXRAD_LEVEL3_MSG19")]


def mutate(data: bytes, kind: str, seed: int, dst: Path) -> Path:
    """A seeded hostile copy of data at dst."""
    rng = np.random.default_rng(seed)
    if kind == "zero":
        dst.write_bytes(b"")
    elif kind == "truncate":
        dst.write_bytes(data[:int(rng.integers(1, len(data)))])
    elif kind == "random":
        dst.write_bytes(rng.bytes(int(rng.integers(1, 200_000))))
    elif kind == "payload" and data[:3] == b"BZh":     # flips inside a bzip2 volume, so that Py-ART decodes them
        import bz2

        mutate(bz2.decompress(data), "bitflip", seed, dst)
        dst.write_bytes(bz2.compress(dst.read_bytes()))
    elif kind in ("bitflip", "payload"):
        buf = bytearray(data)
        for pos in rng.integers(0, len(buf), size=int(rng.integers(1, 64))):
            buf[pos] ^= 1 << int(rng.integers(0, 8))
        dst.write_bytes(bytes(buf))
    else:                                   # oversized: the real head, then a sparse tail past the limit
        dst.write_bytes(data[:4096])
        os.truncate(dst, formats.MAX_FILE_BYTES + int(rng.integers(1, 1 << 20)))
    return dst


def run(*args: object) -> tuple[int, str, str]:
    """wxavoid in process; an uncaught exception fails the test with its traceback."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main([str(a) for a in args])
    return rc, out.getvalue(), err.getvalue()


def check(rc: int, out: str, err: str) -> dict[str, Any]:
    """Exit 0 with status ok, or 2 with the error JSON {"status", "message"} naming something; no traceback."""
    assert "Traceback" not in err and "Traceback" not in out
    doc = json.loads(out.strip().splitlines()[-1])
    if rc == 0:
        assert doc["status"] == "ok"
    else:
        assert rc == 2 and doc["status"] != "ok" and doc["message"] and err.startswith(f"wxavoid: {doc['status']}: ")
    return doc


@pytest.fixture(scope="module")
def sources() -> list[tuple[Path, bytes]]:
    return [(p, p.read_bytes()) for p in radar_sources()]


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("hostile")
    (d / "leg.json").write_text(json.dumps(LEG))
    for i, name in enumerate(("opera_20180824183000_crop.h5", "opera_20180824184500_crop.h5"), start=1):
        rc, out, err = run("cells", FIXTURES / name, "--out", d / f"scan{i}.geojson", "--max-vertices", "8")
        assert rc == 0, out
    return d


@settings(max_examples=25)
@given(st.integers(0, 4), st.sampled_from(RADAR_KINDS), st.integers(0, 2 ** 32 - 1))
def test_hostile_radar_files_end_in_a_clear_error(sources: list[tuple[Path, bytes]], work: Path, which: int,
                                                  kind: str, seed: int) -> None:
    src, data = sources[which % len(sources)]
    bad = mutate(data, kind, seed, work / f"bad{src.suffix}")
    rc, out, err = run("cells", bad, "--out", work / "bad_cells.geojson")
    doc = check(rc, out, err)
    if kind in ("zero", "oversized", "truncate") and src.suffix == ".hdf":
        assert rc == 2 and str(bad) in doc["message"]


def hostile_json(text: str, kind: str, seed: int) -> bytes:
    """A seeded hostile variant of a cells GeoJSON document."""
    rng = np.random.default_rng(seed)
    if kind == "truncate":
        return text[:int(rng.integers(0, len(text)))].encode()
    if kind == "bitflip":
        buf = bytearray(text.encode())
        for pos in rng.integers(0, len(buf), size=int(rng.integers(1, 16))):
            buf[pos] ^= 1 << int(rng.integers(0, 8))
        return bytes(buf)
    if kind == "deep":
        n = 100_000
        return (text.replace('"coordinates": [', '"coordinates": ' + "[" * n, 1).replace("]]", "]]" + "]" * n, 1)
                if rng.integers(2) else "[" * n + "]" * n).encode()
    doc = json.loads(text)
    feats = doc["features"]
    f = feats[int(rng.integers(len(feats)))]
    if kind == "nan":
        f["geometry"]["coordinates"][0][int(rng.integers(3))][int(rng.integers(2))] = float(
            ["nan", "inf", "-inf"][int(rng.integers(3))])
    elif kind == "wrong_type":
        junk = [None, True, "x", 1e308, -5, 10 ** 30, [], {}, [[1, 2]], {"type": "Polygon"}, "2018-99-99T00:00:00Z",
                "9999-12-31T23:59:59Z"][int(rng.integers(12))]
        target = [(doc, "type"), (doc, "features"), (f, "type"), (f, "geometry"), (f, "properties"),
                  (f["geometry"], "coordinates"), (f["geometry"]["coordinates"], 0), (f["properties"], "set"),
                  (f["properties"], "time"), (f["geometry"]["coordinates"][0], 1)][int(rng.integers(10))]
        target[0][target[1]] = junk
    elif kind == "many":
        doc["features"] = feats * int(rng.integers(50, 400))
    return json.dumps(doc).encode()


@settings(max_examples=30)
@given(st.sampled_from(JSON_KINDS), st.integers(0, 2 ** 32 - 1), st.sampled_from(("forecast1", "forecast2", "plan")))
def test_hostile_geojson_ends_in_a_clear_error(work: Path, kind: str, seed: int, command: str) -> None:
    bad = work / "bad.geojson"
    if kind == "huge":
        bad.write_text((work / "scan2.geojson").read_text())
        os.truncate(bad, geojson.MAX_FILE_BYTES + 1 + seed % 1000)
    else:
        bad.write_bytes(hostile_json((work / "scan2.geojson").read_text(), kind, seed))
    if command == "plan":
        args = ["plan", work / "leg.json", "--weather", bad]
    else:
        scans = [bad, work / "scan2.geojson"] if command == "forecast1" else [work / "scan1.geojson", bad]
        args = ["forecast", *scans, "--dt-s", "600", "--out", work / "fc.geojson"]
    rc, out, err = run(*args)
    doc = check(rc, out, err)
    if kind in ("deep", "huge"):
        assert rc == 2 and doc["status"] == "bad_geojson" and str(bad) in doc["message"]


@pytest.mark.parametrize("command", ["cells", "forecast", "plan"])
def test_installed_command_prints_no_traceback(tmp_path: Path, command: str) -> None:
    """The same through a subprocess: 100,000-deep JSON and a bit-flipped radar file."""
    deep = tmp_path / "deep.geojson"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    (tmp_path / "leg.json").write_text(json.dumps(LEG))
    if command == "cells":
        bad = mutate((FIXTURES / "opera_20180824184500_crop.h5").read_bytes(), "bitflip", 7, tmp_path / "b.h5")
        args = ["cells", bad, "--out", tmp_path / "c.geojson"]
    elif command == "forecast":
        args = ["forecast", deep, deep, "--dt-s", "600", "--out", tmp_path / "fc.geojson"]
    else:
        args = ["plan", tmp_path / "leg.json", "--weather", deep]
    p = subprocess.run([sys.executable, "-m", "wxavoid.pywrap.cli", *map(str, args)], capture_output=True, text=True,
                       cwd=ROOT, timeout=120)
    assert "Traceback" not in p.stderr
    check(p.returncode, p.stdout, p.stderr)
    if command != "cells":
        assert p.returncode == 2 and json.loads(p.stdout)["status"] == "bad_geojson" and "deep.geojson" in p.stdout
