"""Issue 14, build: `pip install` of an sdist / wheel gives a working package with both engines,
declared dependencies and the generated C inside; planned from another directory in a fresh venv."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import sysconfig
import tarfile
import tomllib
import zipfile
from pathlib import Path

import pytest
from packaging.requirements import Requirement

from wxavoid.spec.core.params import SPECS

ROOT = Path(__file__).resolve().parents[2]
RUNTIME = {"numpy", "cffi", "jinja2", "scipy", "threadpoolctl", "matplotlib", "tqdm"}


def _pins() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        if "==" in line and not line.startswith("#"):
            name, ver = line.split("==")
            pins[name.strip().lower()] = ver.strip()
    return pins


def test_declared_dependencies_admit_the_pinned_versions() -> None:
    proj = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pins = _pins()
    runtime = [Requirement(r) for r in proj["dependencies"]]
    test = [Requirement(r) for r in proj["optional-dependencies"]["test"]]
    assert {r.name.lower() for r in runtime} == RUNTIME
    assert {"pytest", "hypothesis"} <= {r.name.lower() for r in test}
    assert not {r.name.lower() for r in test} & RUNTIME
    extras = [Requirement(r) for reqs in proj["optional-dependencies"].values() for r in reqs]
    for r in runtime + extras:
        assert r.name.lower() in pins, f"{r} (pyproject.toml) is pinned nowhere in requirements.txt"
        assert r.specifier.contains(pins[r.name.lower()]), f"{r} excludes the pinned {pins[r.name.lower()]}"


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """An sdist built from the tree, then a wheel built from that sdist (as `python -m build` does)."""
    out = tmp_path_factory.mktemp("dist")
    code = f"from setuptools import build_meta as b; print(b.build_sdist({str(out)!r}))"
    name = subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, capture_output=True,
                          text=True).stdout.split()[-1]
    sdist = out / name
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", str(out),
                    str(sdist)], check=True, capture_output=True, text=True)
    return {"sdist": sdist, "wheel": next(out.glob("wxavoid-*.whl"))}


def test_sdist_carries_the_generated_c_and_its_flags(dist: dict[str, Path]) -> None:
    with tarfile.open(dist["sdist"]) as tf:
        names = {n.split("/", 1)[1] for n in tf.getnames() if "/" in n}
    for spec in SPECS:
        for f in ("wxa_planner.c", "wxa_planner.h", "wxa_config.h", "wxa_cdef.h"):
            assert f"c_core/generated/{spec}/{f}" in names
    assert {"c_core/flags.mk", "setup.py", "pywrap/ffi_build.py", "wxavoid/py.typed"} <= names


def test_wheel_holds_both_engines_and_declares_dependencies(dist: dict[str, Path]) -> None:
    with zipfile.ZipFile(dist["wheel"]) as zf:
        names = zf.namelist()
        meta = zf.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    for spec in SPECS:                     # every spec wxavoid.SPECS lists is built by the install
        assert any(re.fullmatch(rf"wxavoid/pywrap/_wxa_{spec}\..*so", n) for n in names), spec
    assert {"wxavoid/__init__.py", "wxavoid/py.typed", "wxavoid/pywrap/py.typed", "wxavoid/spec/specs/default.toml",
            "wxavoid/spec/planners/data/dql_policy_n7.npz", "wxavoid/codegen/templates/planner/search.c.j2"} <= set(names)
    required = {Requirement(m.group(1)).name for m in re.finditer(r"^Requires-Dist: (.*)$", meta, re.M)
                if "extra ==" not in m.group(1)}
    assert required == RUNTIME


def test_wheel_installs_one_import_name(dist: dict[str, Path]) -> None:
    """Issue 25: the wheel holds `wxavoid` and its dist-info only (no generic top-level `spec`, `pywrap`,
    `codegen`), and its RECORD says the same."""
    with zipfile.ZipFile(dist["wheel"]) as zf:
        names = zf.namelist()
        info = next(n.split("/")[0] for n in names if n.endswith(".dist-info/RECORD"))
        record = [line.split(",")[0] for line in zf.read(f"{info}/RECORD").decode().splitlines() if line]
        top = zf.read(f"{info}/top_level.txt").decode().split()
    assert {n.split("/")[0] for n in names} == {"wxavoid", info}
    assert {n.split("/")[0] for n in record} == {"wxavoid", info}
    assert top == ["wxavoid"]


def test_wheel_in_a_fresh_venv_plans_with_the_c_engine_from_another_directory(
        dist: dict[str, Path], tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "-q", "--no-deps", "--no-index",
                    str(dist["wheel"])], check=True, capture_output=True, text=True)
    # The dependencies come from this venv's site-packages (offline), added after the install.
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               check=True, capture_output=True, text=True).stdout.strip())
    (site / "_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    work = tmp_path / "elsewhere"
    work.mkdir()
    scenario = work / "leg.json"
    scenario.write_text((ROOT / "examples" / "thesis_4_11.json").read_text())
    code = ("import json, wxavoid, wxavoid.pywrap._wxa_default as m, wxavoid.pywrap._wxa_small as s; "
            "assert wxavoid.plan('leg.json', spec='large')['status'] == 'ok'; "
            "c = wxavoid.plan('leg.json'); p = wxavoid.plan('leg.json', engine='python'); "
            "print(json.dumps([wxavoid.__file__, m.__file__, s.__file__, c == p, c['provenance'] if 'provenance' in c "
            "else wxavoid.provenance(), wxavoid.__version__, c['waypoints']]))")
    out = json.loads(subprocess.run([str(py), "-c", code], cwd=work, check=True, capture_output=True,
                                    text=True).stdout)
    assert all(str(venv) in f for f in out[:3]), out[:3]
    assert out[3] is True                                  # C engine of the wheel == Python reference, bit for bit
    assert out[5] == tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert len(out[6]) > 2                                 # planned around the cell
    cli = subprocess.run([str(venv / "bin" / "wxavoid"), "plan", "leg.json"], cwd=work, check=True,
                         capture_output=True, text=True)
    assert json.loads(cli.stdout)["provenance"]["engine"] == "c"
    _extras_in_the_installed_cli(venv, site, work)


INGEST_MODULES = ("shapely", "h5py", "pyproj", "pyart")
SCANS = [ROOT / "tests" / "ingest" / "fixtures" / f"opera_20180824{t}_crop.h5" for t in ("183000", "184500")]


def _extras_in_the_installed_cli(venv: Path, site: Path, work: Path) -> None:
    """`--version`; with the [ingest] modules, `cells` and `plan --scans` run from another directory; without them (hidden by an
    import hook, as in a base install) --help, replay --help and a JSON plan still work and `plan --scans`
    names the extra to install, exit 2, no traceback."""
    wx = str(venv / "bin" / "wxavoid")
    version = subprocess.run([wx, "--version"], cwd=work, capture_output=True, text=True)
    assert version.returncode == 0 and tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"] \
        in version.stdout, version
    cells = subprocess.run([wx, "cells", str(SCANS[-1]), "--out", "cells.geojson"], cwd=work, capture_output=True,
                           text=True)
    assert cells.returncode == 0, cells.stderr
    assert json.loads((work / "cells.geojson").read_text())["type"] == "FeatureCollection"
    (work / "leg.json").write_text(json.dumps({"source": [20.8, 51.1], "target": [23.2, 51.1], "speed_kt": 180}))
    scans = subprocess.run([wx, "plan", "leg.json", "--scans", *map(str, SCANS), "--quiet", "--plot", "m.png",
                            "--html", "m.html", "--kml", "m.kml"], cwd=work, capture_output=True, text=True)
    assert scans.returncode == 0, scans.stderr
    assert json.loads(scans.stdout)["weather"]["scans"][-1]["time"] == "2018-08-24T18:45:00Z"
    # [maps] from the wheel: the page's template, Leaflet, the coastlines and the map were all found
    assert (work / "m.png").stat().st_size > 10_000 and "<kml" in (work / "m.kml").read_text()
    assert "Leaflet 1.9" in (work / "m.html").read_text()
    hook = ("import sys\nclass _NoExtra:\n    def find_spec(self, name, path=None, target=None):\n"
            f"        if name.split('.')[0] in {INGEST_MODULES!r}:\n"
            "            raise ModuleNotFoundError(f'No module named {name!r}', name=name)\n"
            "sys.meta_path.insert(0, _NoExtra())\n")
    (site / "_no_ingest.py").write_text(hook)
    (site / "_no_ingest.pth").write_text("import _no_ingest\n")
    for args in (["--help"], ["replay", "--help"], ["plan", "leg.json", "--help"]):
        assert subprocess.run([wx, *args], cwd=work, capture_output=True, text=True).returncode == 0, args
    missing = subprocess.run([wx, "plan", "leg.json", "--scans", *map(str, SCANS)], cwd=work,
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "wxavoid[ingest]" in missing.stderr, missing.stderr
    assert "Traceback" not in missing.stderr


def test_install_build_compiles_with_the_makefiles_cflags_base() -> None:
    from wxavoid.pywrap.ffi_build import flags_mk, install_ffi

    make = subprocess.run(["make", "-s", "--no-print-directory", "print-CFLAGS_BASE"], cwd=ROOT, check=True,
                          capture_output=True, text=True).stdout.split()
    assert flags_mk("CFLAGS_BASE") == make and "-ffp-contract=off" in make
    _, _, _, kwds = install_ffi("default")._assigned_source
    assert kwds["extra_compile_args"] == make
    assert [Path(s).name for s in kwds["sources"]] == ["wxa_planner.c"]
