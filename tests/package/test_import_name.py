"""Issue 25, one import name: the rooms are imported as `wxavoid.spec`, `wxavoid.codegen` and
`wxavoid.pywrap` everywhere (the folders spec/, codegen/, pywrap/ keep their card names), and importing a
room does not load the facade's binding."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FOLDERS = ("spec", "codegen", "pywrap")


def _python_files() -> list[Path]:
    out = subprocess.run(["git", "ls-files", "-z", "*.py"], cwd=ROOT, capture_output=True, check=True).stdout
    return [ROOT / p for p in out.decode().split("\0") if p]


def test_no_import_uses_a_folder_name_as_a_package() -> None:
    """lint-imports only sees imports under `wxavoid`; an import of the folder `spec` as a package would be
    invisible to it (and load a second copy of each module), so every import statement of the repository is read here."""
    files = _python_files()
    assert len(files) > 100
    bad = []
    for path in files:
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module
                     else [])
            bad += [f"{path.relative_to(ROOT)}:{node.lineno}: {n}" for n in names if n.split(".")[0] in FOLDERS]
    assert not bad, "\n".join(bad)


def test_every_module_imports_under_wxavoid_alone() -> None:
    """Walking every module of the package loads nothing under a bare folder name; a room alone loads
    neither the binding nor numpy."""
    code = ("import json, pkgutil, sys, importlib\n"
            "import wxavoid.spec.core.params, wxavoid.codegen.generate\n"
            "light = sorted(m for m in sys.modules if m.startswith(('wxavoid.pywrap', 'numpy')))\n"
            "import wxavoid\n"
            "mods = [m.name for m in pkgutil.walk_packages(wxavoid.__path__, 'wxavoid.')]\n"
            "mods += [m.name for r in ('spec', 'codegen', 'pywrap') for m in pkgutil.walk_packages("
            "importlib.import_module('wxavoid.' + r).__path__, f'wxavoid.{r}.')]\n"
            "for m in mods:\n"
            "    if not m.rsplit('.', 1)[-1].startswith('_wxa_') and not m.endswith('__main__'):\n"
            "        importlib.import_module(m)\n"
            "print(json.dumps({'light': light, 'mods': len(mods), 'bare': sorted(m for m in sys.modules "
            "if m.split('.')[0] in ('spec', 'codegen', 'pywrap'))}))\n")
    out = json.loads(subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                                    check=True).stdout)
    assert out["light"] == [] and out["mods"] > 80 and out["bare"] == [], out


def test_tests_holds_tests() -> None:
    """Issue 25: under tests/ every Python file is a test module, a conftest, a package marker or a
    shared helper of tests/support; studies and evidence gates live in studies/ and evidence/."""
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z", "tests"], cwd=ROOT,
                         capture_output=True, check=True).stdout.decode()
    files = [Path(p) for p in out.split("\0") if p.endswith(".py")]
    assert len(files) > 50
    bad = [str(p) for p in files if not (p.name.startswith("test_") or p.name in ("conftest.py", "__init__.py")
                                         or p.parts[:2] == ("tests", "support"))]
    assert not bad, bad
