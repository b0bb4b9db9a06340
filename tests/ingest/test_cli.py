"""`wxavoid cells`, `wxavoid forecast` and `wxavoid plan --weather/--geojson/--plot`:
outputs on the ODIM fixtures, and exit status 2 with the error JSON on bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from wxavoid.pywrap.cli import main
from wxavoid.spec.ingest.geojson import load
from wxavoid.spec.core.params import DEFAULT_SPEC
from tests.support.ingest_data import FIXTURES, ROOT

SCAN1 = FIXTURES / "opera_20180824183000_crop.h5"
SCAN2 = FIXTURES / "opera_20180824184500_crop.h5"
LEG = {"source": [21.0, 50.5], "target": [23.0, 51.8], "speed_kt": 180, "forecasts": []}


def run(capsys: pytest.CaptureFixture, *args: str) -> tuple[int, dict]:
    rc = main([str(a) for a in args])
    out = capsys.readouterr().out.strip().splitlines()
    return rc, json.loads(out[-1]) if out else {}


@pytest.fixture
def leg(tmp_path: Path) -> Path:
    p = tmp_path / "leg.json"
    p.write_text(json.dumps(LEG))
    return p


def test_cells_defaults_fit_the_default_spec(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    rc, summary = run(capsys, "cells", SCAN2, "--out", tmp_path / "c.geojson")
    assert rc == 0 and summary["times"] == ["2018-08-24T18:45:00Z"]
    cells = load(tmp_path / "c.geojson")
    assert 0 < len(cells) == summary["cells"] <= DEFAULT_SPEC.max_cells
    assert all(len(c.lon) + 1 <= DEFAULT_SPEC.max_vertices for c in cells)       # even with a closing vertex
    assert [c.props["id"] for c in cells] == list(range(1, len(cells) + 1))


def test_cells_limits_and_leg_crop(tmp_path: Path, leg: Path, capsys: pytest.CaptureFixture) -> None:
    rc, s = run(capsys, "cells", SCAN2, "--out", tmp_path / "c.geojson", "--max-cells", "5", "--max-vertices", "6",
                "--min-area-km2", "10")
    cells = load(tmp_path / "c.geojson")
    assert rc == 0 and len(cells) <= 5 and all(len(c.lon) <= 6 and c.props["area_km2"] >= 10 for c in cells)
    rc, whole = run(capsys, "cells", SCAN2, "--out", tmp_path / "all.geojson", "--max-cells", "500")
    rc2, cropped = run(capsys, "cells", SCAN2, "--out", tmp_path / "leg.geojson", "--leg", leg, "--max-cells", "500",
                       "--margin-km", "0")
    assert rc == rc2 == 0 and 0 < cropped["cells"] < whole["cells"]


def test_forecast_c_equals_python_and_sets(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    for i, scan in enumerate((SCAN1, SCAN2), start=1):
        assert run(capsys, "cells", scan, "--out", tmp_path / f"s{i}.geojson")[0] == 0
    for engine in ("c", "python"):
        rc, s = run(capsys, "forecast", tmp_path / "s1.geojson", tmp_path / "s2.geojson", "--dt-s", "600",
                    "--lead-s", "60", "--engine", engine, "--out", tmp_path / f"fc_{engine}.geojson")
        assert rc == 0 and s["sets"] == 3
    assert (tmp_path / "fc_c.geojson").read_text() == (tmp_path / "fc_python.geojson").read_text()
    fc = load(tmp_path / "fc_c.geojson")
    assert sorted({c.set for c in fc}) == [1, 2, 3]
    assert {c.props["time"] for c in fc if c.set == 2} == {"2018-08-24T19:06:00Z"}    # 18:45 + 60 s + 2 x 600 s
    assert all(len(c.props["velocity_mps"]) == 2 for c in fc)


def test_plan_with_weather_geojson_and_plot(tmp_path: Path, leg: Path, capsys: pytest.CaptureFixture) -> None:
    assert run(capsys, "cells", SCAN2, "--leg", leg, "--max-vertices", "4", "--out", tmp_path / "c.geojson")[0] == 0
    rc, res = run(capsys, "plan", leg, "--weather", tmp_path / "c.geojson", "--geojson", tmp_path / "route.geojson",
                  "--plot", tmp_path / "route.png")
    assert rc == 0 and res["status"] == "ok"
    route = json.loads((tmp_path / "route.geojson").read_text())
    kinds = [f["properties"]["kind"] for f in route["features"]]
    assert kinds.count("route") == 1 and kinds.count("turn_point") == len(res["waypoints"])
    assert kinds.count("cell") == len(load(tmp_path / "c.geojson"))
    assert (tmp_path / "route.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("make, status", [
    (lambda d: (d / "x.h5").write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 100), "corrupt_file"),
    (lambda d: (d / "x.h5").write_text("not radar"), "unknown_format"),
])
def test_cells_bad_file_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture, make, status: str) -> None:
    make(tmp_path)
    rc, err = run(capsys, "cells", tmp_path / "x.h5", "--out", tmp_path / "c.geojson")
    assert rc == 2 and err["status"] == status and "x.h5" in err["message"]
    assert not (tmp_path / "c.geojson").exists()


@pytest.mark.parametrize("args, status, field", [
    (["--threshold-dbz", "90"], "no_cells", "threshold_dbz"),
    (["--bbox", "0,0,1,1"], "outside_bbox", "bbox"),
    (["--bbox", "1,2,3"], "bad_argument", "bbox"),
    (["--max-vertices", "3"], "bad_argument", "max_vertices"),
])
def test_cells_bad_arguments_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture, args, status, field) -> None:
    rc, err = run(capsys, "cells", SCAN2, "--out", tmp_path / "c.geojson", *args)
    assert rc == 2 and err["status"] == status and err["message"].startswith(field)


def test_plan_bad_weather_exit_2(tmp_path: Path, leg: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "w.geojson").write_text(json.dumps({"type": "FeatureCollection", "features": [{"type": "Feature"}]}))
    rc, err = run(capsys, "plan", leg, "--weather", tmp_path / "w.geojson")
    assert rc == 2 and err["status"] == "bad_geojson" and "features[0].geometry" in err["message"]


def test_forecast_needs_times_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    ring = [[21.0, 50.0], [21.1, 50.0], [21.0, 50.1], [21.0, 50.0]]
    doc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}}]}
    (tmp_path / "s.geojson").write_text(json.dumps(doc))
    rc, err = run(capsys, "forecast", tmp_path / "s.geojson", tmp_path / "s.geojson", "--dt-s", "900",
                  "--out", tmp_path / "f.geojson")
    assert rc == 2 and err["status"] == "bad_geojson" and "time" in err["message"]


def test_exit_status_of_the_installed_command(tmp_path: Path) -> None:
    (tmp_path / "x.hdf").write_text("not radar")
    p = subprocess.run([sys.executable, "-m", "wxavoid.pywrap.cli", "cells", str(tmp_path / "x.hdf"), "--out",
                        str(tmp_path / "c.geojson")], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and json.loads(p.stdout)["status"] == "unknown_format"
    assert p.stderr.startswith("wxavoid: unknown_format: ")
