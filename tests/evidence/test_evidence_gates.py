"""The evidence gates can fail: their decision functions on crafted inputs."""

from __future__ import annotations

import json
import subprocess

import pytest

from evidence.gates import coverage, misra, structure, trace
from evidence.common import ROOT


def test_callgraph_cycle_and_stack_depth(tmp_path):
    ci = tmp_path / "x.ci"
    ci.write_text("\n".join([
        'node: { title: "f.c:a" label: "a\\nf.c:1:1\\n100 bytes (static)" }',
        'node: { title: "f.c:b" label: "b\\nf.c:2:1\\n40 bytes (static)" }',
        'node: { title: "sin" label: "sin\\nmath.h:1:1" shape : ellipse }',
        'edge: { sourcename: "f.c:a" targetname: "f.c:b" label: "" }',
        'edge: { sourcename: "f.c:b" targetname: "sin" label: "" }',
    ]))
    frames, edges = structure.parse_callgraph(ci)
    assert structure.find_cycle(edges) is None
    depth, path = structure.worst_stack("a", frames, edges)
    assert depth == 100 + 40 + structure.EXTERNAL_STACK_ALLOWANCE and path == ["a", "b", "sin"]
    edges["sin"] = {"a"}
    assert structure.find_cycle(edges) is not None


def test_misra_finding_needs_register_entry_and_tag():
    devs = {d["id"]: d for d in misra.load_register()}
    src = ROOT / "c_core" / "generated" / "default" / "wxa_planner.c"
    lines = src.read_text().splitlines()
    api = next(i for i, l in enumerate(lines, 1) if l.startswith("wxa_status_t wxa_plan("))
    static = next(i for i, l in enumerate(lines, 1) if l.startswith("static int32_t orient("))
    rel = str(src.relative_to(ROOT))
    assert misra.covered((rel, api, "misra-c2012-8.7", ""), devs) == "DEV-001"
    assert misra.covered((rel, api, "misra-c2012-10.4", ""), devs) is None      # tag, but not for this rule
    assert misra.covered((rel, static, "misra-c2012-8.7", ""), devs) is None    # no tag there


def test_coverage_items_need_a_matching_justification():
    just = json.loads(coverage.JUST.read_text())["items"]
    item = {"kind": "line", "function": "aeqd_inverse", "code": "arg = 1.0;"}
    assert coverage.justify(item, just)
    assert coverage.justify({**item, "kind": "mcdc"}, just) is None
    assert coverage.justify({"kind": "line", "function": "astar", "code": "st = WXA_OK;"}, just) is None


def test_trace_finds_functions_and_tags(tmp_path):
    c = tmp_path / "x.c"
    c.write_text("/* Implements: WXA-REQ-001 */\nstatic int f(void)\n{\n}\nstatic int g(int a)\n{\n}\n")
    assert trace.c_functions(c) == {"f": ["WXA-REQ-001"], "g": []}
    c.write_text("/* Implements: WXA-REQ-002\n * mirrors: x */\nstatic int h(int a,\n             int b)  /* note */\n{\n}\n"
                 "int k(int a,\n/* broken */ int b)\n{\n}\n")
    assert trace.c_functions(c) == {"h": ["WXA-REQ-002"]}        # a signature over two lines is read whole
    assert trace.unparsed_bodies(c) == [9]                        # k's is not: its body is reported
    tags = trace.pytest_tags(ROOT / "tests")
    assert "tests/core/test_boundaries.py::test_null_pointers_answer_null_pointer_and_touch_nothing" in tags["WXA-REQ-001"]


def test_flags_parser_agrees_with_make(tmp_path):
    from evidence.common import FLAGS, FLAGS_MK, flag_notes, read_flags
    for name, value in FLAGS.items():
        r = subprocess.run(["make", "-s", "--no-print-directory", f"print-{name}"], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 0 and r.stdout.split() == value, name
    assert {"CORE_FLAGS", "CFLAGS_BASE", "GCC_WARN", "CLANG_WARN", "SAN", "COV_FLAGS", "MCDC_FLAGS", "FUZZ_CFLAGS"} <= set(FLAGS)
    assert all(w in flag_notes() for w in FLAGS["CLANG_WARN"] if w.startswith("-Wno-"))   # every disabled group justified
    bad = tmp_path / "bad.mk"
    bad.write_text("A := $(B)\n")
    with pytest.raises(ValueError, match="before it is defined"):
        read_flags(bad)
    assert sum(1 for ln in FLAGS_MK.read_text().splitlines() if " := " in ln and not ln.startswith("#")) == len(FLAGS)


def test_the_gate_list_is_the_folder_and_the_gate_is_decided_in_one_place(monkeypatch) -> None:
    """Every module of evidence/gates is a gate (in ORDER), nothing else is; an item named in
    evidence.gates.OUT_OF_THE_GATE is reported but does not fail the run."""
    from pathlib import Path

    from evidence import gates, run
    from evidence.common import Check

    folder = sorted(p.stem for p in (Path(gates.__file__).parent).glob("*.py") if not p.name.startswith("_"))
    assert sorted(gates.names()) == folder and len(folder) >= 8
    assert [gates.load(n).ORDER for n in gates.names()] == sorted(gates.load(n).ORDER for n in folder)
    with pytest.raises(ValueError, match="no gate"):
        gates.load("nonexistent")
    failing = type("G", (), {"ORDER": 0, "run": staticmethod(lambda ctx: Check("probe", False, {}, "body"))})
    monkeypatch.setattr(gates, "names", lambda: ["probe"])
    monkeypatch.setattr(gates, "load", lambda name: failing)
    monkeypatch.setattr(run, "tool_versions", lambda: {})
    monkeypatch.setattr(run, "OUT", run.OUT.parent / "evidence-probe")
    assert run.main([]) == 1                                   # a failing item in the gate fails the run
    monkeypatch.setitem(gates.OUT_OF_THE_GATE, "probe", "probe of the rule")
    assert run.main([]) == 0                                   # out of the gate: reported, not failing
    assert "probe of the rule" in (run.OUT / "REPORT.md").read_text()
