"""Traceability: requirement ID -> generated C functions (trace comments) ->
tests (pytest `@pytest.mark.req(...)` and C tests' `/* Verifies: ... */`).
Fails when a requirement has no code or no test, or a C function traces to none."""

from __future__ import annotations

import ast
import re
from pathlib import Path

from spec.core.requirements import REQUIREMENTS
from tests.evidence.common import ROOT, SPECS, Check, Context, core_source, md_table

FUNC = re.compile(r"^(?:static )?[a-z_][a-z0-9_ *]*?\b([a-z_][a-z0-9_]*)\((?:[^;]*)\)(?:\s*/\*.*\*/)?$")
RID = re.compile(r"WXA-REQ-\d{3}")


def trace_comment(lines: list[str], i: int) -> str:
    """The comment ending right above line i (one line, or a block whose
    continuation lines start with ' * '), '' when there is none."""
    j = i - 1
    if j < 0 or not lines[j].rstrip().endswith("*/"):
        return ""
    while j > 0 and lines[j].startswith(" * ") and not lines[j].startswith("/*"):
        j -= 1
    return "\n".join(lines[j:i]) if lines[j].startswith("/*") else ""


def c_functions(path: Path) -> dict[str, list[str]]:
    """Function name -> requirement IDs of the trace comment right above it."""
    lines = path.read_text().splitlines()
    out: dict[str, list[str]] = {}
    for i, line in enumerate(lines):
        m = FUNC.match(line)
        if m and i + 1 < len(lines) and lines[i + 1] == "{":
            prev = trace_comment(lines, i)
            out[m.group(1)] = RID.findall(prev) if prev.startswith("/* Implements:") else []
    return out


def pytest_tags(tests_dir: Path) -> dict[str, list[str]]:
    """Requirement ID -> test node ids, from @pytest.mark.req(...) decorators."""
    out: dict[str, list[str]] = {}
    for f in sorted(tests_dir.rglob("test_*.py")):      # tests/<room>/test_*.py
        tree = ast.parse(f.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name.startswith("test"):
                for dec in node.decorator_list:
                    if (isinstance(dec, ast.Call) and isinstance(dec.func, ast.Attribute) and dec.func.attr == "req"):
                        for arg in dec.args:
                            if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                                out.setdefault(arg.value, []).append(f"{f.relative_to(ROOT)}::{node.name}")
    return out


def c_test_tags(path: Path) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("/* Verifies:"):
            m = re.match(r"static void (\w+)\(", lines[i + 1]) if i + 1 < len(lines) else None
            name = m.group(1) if m else f"line {i + 1}"
            for rid in RID.findall(line):
                out.setdefault(rid, []).append(f"{path.relative_to(ROOT)}::{name}")
    return out


def run(ctx: Context) -> Check:
    known = {r.rid for r in REQUIREMENTS}
    funcs = c_functions(core_source("default"))
    untraced = sorted(f for f, ids in funcs.items() if not ids)
    unknown = sorted({i for ids in funcs.values() for i in ids} - known)
    code: dict[str, list[str]] = {}
    for f, ids in funcs.items():
        for rid in ids:
            code.setdefault(rid, []).append(f)
    tests = pytest_tags(ROOT / "tests")
    for rid, names in c_test_tags(ROOT / "c_core" / "tests" / "test_wxa.c").items():
        tests.setdefault(rid, []).extend(names)
    unknown += sorted(set(tests) - known)
    same = all(c_functions(core_source(s)) == funcs for s in SPECS)
    rows, missing = [], []
    for r in REQUIREMENTS:
        c, t = sorted(code.get(r.rid, [])), sorted(set(tests.get(r.rid, [])))
        if not c or not t:
            missing.append(r.rid)
        rows.append([r.rid, r.text[:80] + ("…" if len(r.text) > 80 else ""), ", ".join(c) or "**NONE**",
                     f"{len(t)}: " + ", ".join(x.split("::")[-1] for x in t[:4]) + (" …" if len(t) > 4 else "") if t else "**NONE**"])
    passed = not missing and not untraced and not unknown and same
    body = [f"{len(REQUIREMENTS)} requirements (spec/requirements.py), {len(funcs)} C functions in the generated core, "
            f"{sum(len(set(v)) for v in tests.values())} requirement-test links.", "",
            f"- requirements without code or test: {', '.join(missing) or 'none'}",
            f"- C functions without a trace: {', '.join(untraced) or 'none'}",
            f"- unknown IDs cited: {', '.join(unknown) or 'none'}",
            f"- both specs' sources trace identically: {same}", "",
            md_table(["requirement", "text", "C functions", "tests"], rows)]
    return Check("Traceability (requirements -> code -> tests)", passed,
                 {"requirements": len(REQUIREMENTS), "functions": len(funcs), "missing": len(missing), "untraced": len(untraced)},
                 "\n".join(body))


if __name__ == "__main__":
    c = run(Context())
    print(c.body)
    raise SystemExit(0 if c.passed else 1)
