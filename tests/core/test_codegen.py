"""The generator: deterministic, banner and trace comments, committed output
current, spec errors fail generation, both spec sizes build."""

from __future__ import annotations

import ast
import dataclasses
import importlib
import re
import subprocess
import sys
from pathlib import Path

import jinja2
import pytest

from wxavoid.codegen import codegen_version, template_files
from wxavoid.codegen.generate import OUTPUTS, c_double, render, trace
from wxavoid.spec.core.params import SPECS, PlannerSpec
from wxavoid.spec.core.requirements import REQ_BY_ID, required_ids
from evidence.gates.trace import trace_comment

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", sorted(SPECS))
def test_generation_is_deterministic_and_committed_files_are_current(name):
    a, b = render(SPECS[name]), render(SPECS[name])
    assert a == b
    for f in OUTPUTS:
        assert (ROOT / "c_core" / "generated" / name / f).read_text() == a[f], f"{name}/{f} is stale: run make"


def test_every_file_starts_with_the_do_not_edit_banner():
    spec = SPECS["default"]
    for f, text in render(spec).items():
        first = text.splitlines()[0]
        assert first == f"/* generated from spec {spec.digest()} by codegen {codegen_version()} \u2014 do not edit */", f


def test_the_banner_hash_covers_every_rendered_template(monkeypatch):
    loaded: list[str] = []
    get_source = jinja2.FileSystemLoader.get_source

    def spy(self, environment, name):
        loaded.append(name)
        return get_source(self, environment, name)

    monkeypatch.setattr(jinja2.FileSystemLoader, "get_source", spy)
    render(SPECS["small"])
    assert any(n.startswith("planner/") for n in loaded)          # the planner source is composed of partials
    assert "planner/sweep.c.j2" not in loaded                      # an A* core holds no sweep (and vice versa)
    render(SPECS["small_sweep"])
    assert set(loaded) == set(template_files())                    # every rendered file is hashed, and only those


@pytest.mark.parametrize("spec", ["default", "small_sweep"])
def test_every_c_function_carries_a_trace_comment_with_known_ids(spec):
    text = render(SPECS[spec])["wxa_planner.c"]
    lines = text.splitlines()
    defs = [i for i, l in enumerate(lines) if re.match(r"^(static )?[a-z_][a-z0-9_ *]*\b[a-z_0-9]+\(.*\)$", l) and not l.startswith("    ")]
    assert len(defs) > 30
    for i in defs:
        comment = trace_comment(lines, i)
        assert comment.startswith("/* Implements: WXA-REQ-"), lines[i]
        for rid in re.findall(r"WXA-REQ-\d{3}", comment):
            assert rid in REQ_BY_ID
    assert required_ids(SPECS[spec].search) <= set(re.findall(r"WXA-REQ-\d{3}", text))


def mirrored_names() -> set[str]:
    out: set[str] = set()
    for name in sorted(SPECS):
        for m in re.finditer(r"^ \* mirrors: (.*) \*/$", render(SPECS[name])["wxa_planner.c"], re.M):
            out.update(x.strip() for x in m.group(1).split(","))
    return out


def resolve(dotted: str) -> object:
    """The object a dotted name under spec. names: longest importable module, then attributes."""
    parts = dotted.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ModuleNotFoundError:
            continue
        for attr in parts[k:]:
            obj = getattr(obj, attr)
        return obj
    raise ModuleNotFoundError(dotted)


def test_trace_names_the_mirrored_python_function():
    assert trace("WXA-REQ-010", mirrors="wxavoid.spec.core.problem.grid_side") == \
        "/* Implements: WXA-REQ-010\n * mirrors: wxavoid.spec.core.problem.grid_side */"
    assert trace("WXA-REQ-010", mirrors=("wxavoid.spec.a", "wxavoid.spec.b")).endswith(" * mirrors: wxavoid.spec.a, wxavoid.spec.b */")
    for bad in ("grid_side", "os.path", "spec..x", ()):
        with pytest.raises(ValueError, match="mirrors"):
            trace("WXA-REQ-010", mirrors=bad)


def test_every_mirrored_python_name_resolves():
    names = mirrored_names()
    assert len(names) > 30
    missing = []
    for dotted in sorted(names):
        try:
            resolve(dotted)
        except (ImportError, AttributeError):
            missing.append(dotted)
    assert not missing, f"mirrors= names with no Python counterpart: {missing}"


def test_exported_symbols_carry_the_prefix():
    text = render(SPECS["default"])["wxa_planner.c"]
    for m in re.finditer(r"^(?!static)[a-z_][a-z0-9_ *]*?\b([a-z_0-9]+)\(", text, re.M):
        assert m.group(1).startswith("wxa_"), m.group(0)


def test_the_spec_digest_changes_with_the_spec():
    base = SPECS["default"]
    other = dataclasses.replace(base, max_cells=base.max_cells + 1)
    assert other.digest() != base.digest()
    assert render(other)["wxa_config.h"] != render(base)["wxa_config.h"]


@pytest.mark.parametrize("field,value", [
    ("max_grid_side", 64), ("max_grid_side", 1), ("max_cells", 0), ("max_vertices", 2),
    ("max_intent", 0), ("zeta_c", -0.1), ("epsilon", 0.0), ("w_obstacle", 1.0), ("d_corr_m", float("nan")),
    ("active_tol_m", 0.0), ("name", "Bad Name"), ("obstacle_test", "polygon"), ("n_intent", 99),
])
def test_invalid_spec_raises_naming_the_field(field, value):
    with pytest.raises(ValueError, match=field if field != "n_intent" else "n_intent"):
        PlannerSpec(**{field: value})


def test_constants_round_trip_exactly():
    for v in (0.1, 1e6, 18520.0, 2 ** 0.5, 1e-300, 123456789.125):
        assert float(c_double(v)) == v
    with pytest.raises(ValueError):
        c_double(float("inf"))
    with pytest.raises(ValueError, match="unknown requirement"):
        trace("WXA-REQ-999")


def test_generator_cli_check_detects_drift(tmp_path):
    out = tmp_path / "gen"
    run = [sys.executable, "-m", "wxavoid.codegen.generate", "--spec", "small", "--out", str(out)]
    assert subprocess.run(run, cwd=ROOT).returncode == 0
    assert subprocess.run(run + ["--check"], cwd=ROOT).returncode == 0
    (out / "wxa_planner.c").write_text("/* edited */\n")
    assert subprocess.run(run + ["--check"], cwd=ROOT, capture_output=True).returncode == 1


def test_spec_sizes_cover_real_use():
    spec = SPECS["default"]
    from wxavoid.spec.core.problem import grid_side
    assert grid_side(1000e3, spec.d_corr_m, spec) is not None     # 1000 km legs at 10 NM
    assert spec.max_vertices >= 37 and spec.max_cells >= 36         # 36-vertex hulls (+ closing), dozens of cells


def test_no_function_over_60_lines_in_the_generator_and_the_evidence():
    long = []
    for folder in ("codegen", "evidence"):
        for f in sorted((ROOT / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(f.read_text())):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.end_lineno - node.lineno + 1 > 60:
                    long.append(f"{f.relative_to(ROOT)}:{node.lineno} {node.name} ({node.end_lineno - node.lineno + 1} lines)")
    assert not long, long
