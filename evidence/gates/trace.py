"""Traceability: requirement ID -> generated C functions (trace comments) ->
tests (pytest `@pytest.mark.req(...)` and C tests' `/* Verifies: ... */`).
Fails when a requirement has no code or no test, or a C function traces to none."""

from __future__ import annotations

import ast
import re
from pathlib import Path

from wxavoid.spec.core.params import SPECS as PLANNER_SPECS
from wxavoid.spec.core.requirements import REQUIREMENTS
from evidence.common import ROOT, SPECS, Check, Context, core_source, md_table

ORDER = 6                  # place in the report (evidence.gates.names)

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


SIG_START = re.compile(r"^(?:static )?[a-z_][a-z0-9_ *]*?\b[a-z_][a-z0-9_]*\(")


def signature(lines: list[str], i: int) -> tuple[int, str] | None:
    """(first line, the signature joined into one line) of the function whose body opens with the
    lone "{" of line i (the generator's style: continuation lines are indented); None when the
    lines above do not read as one signature."""
    j = i - 1
    while j >= 0 and not SIG_START.match(lines[j]):
        if not lines[j].startswith(" ") or lines[j].lstrip().startswith(("*", "/*")):
            return None
        j -= 1
    if j < 0:
        return None
    joined = " ".join(line.strip() for line in lines[j:i])
    return (j, joined) if FUNC.match(joined) else None


def c_functions(path: Path) -> dict[str, list[str]]:
    """Function name -> requirement IDs of the trace comment right above its signature."""
    lines = path.read_text().splitlines()
    out: dict[str, list[str]] = {}
    for i, line in enumerate(lines):
        sig = signature(lines, i) if line == "{" else None
        if sig is not None:
            m = FUNC.match(sig[1])
            assert m is not None
            prev = trace_comment(lines, sig[0])
            out[m.group(1)] = RID.findall(prev) if prev.startswith("/* Implements:") else []
    return out


def unparsed_bodies(path: Path) -> list[int]:
    """Lines (1-based) that open a function body (a lone "{") under lines that do not read as one
    signature: a function the trace would otherwise not see."""
    lines = path.read_text().splitlines()
    return [i + 1 for i, line in enumerate(lines) if line == "{" and signature(lines, i) is None]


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
    # one function table per search (a core holds only its spec's search, WXA-REQ-020): the specs of one
    # search must trace identically; code traces are the union over the searches' tables
    first: dict[str, str] = {}
    for s in SPECS:
        first.setdefault(PLANNER_SPECS[s].search, s)
    tables = {search: c_functions(core_source(s)) for search, s in first.items()}
    funcs = {f: ids for table in tables.values() for f, ids in table.items()}
    untraced = sorted(f for f, ids in funcs.items() if not ids)
    unknown = sorted({i for ids in funcs.values() for i in ids} - known)
    code: dict[str, list[str]] = {}
    for table in tables.values():
        for f, ids in table.items():
            for rid in ids:
                if f not in code.get(rid, []):
                    code.setdefault(rid, []).append(f)
    tests = pytest_tags(ROOT / "tests")
    for rid, names in c_test_tags(ROOT / "c_core" / "tests" / "test_wxa.c").items():
        tests.setdefault(rid, []).extend(names)
    unknown += sorted(set(tests) - known)
    same = all(c_functions(core_source(s)) == tables[PLANNER_SPECS[s].search] for s in SPECS)
    rows, missing = [], []
    for r in REQUIREMENTS:
        c, t = sorted(code.get(r.rid, [])), sorted(set(tests.get(r.rid, [])))
        if not c or not t:
            missing.append(r.rid)
        rows.append([r.rid, r.text[:80] + ("…" if len(r.text) > 80 else ""), ", ".join(c) or "**NONE**",
                     f"{len(t)}: " + ", ".join(x.split("::")[-1] for x in t[:4]) + (" …" if len(t) > 4 else "") if t else "**NONE**"])
    unparsed = [u for s in first.values() for u in unparsed_bodies(core_source(s))]
    passed = not missing and not untraced and not unknown and same and not unparsed
    body = [f"{len(REQUIREMENTS)} requirements (spec/requirements.py), {len(funcs)} C functions in the generated core, "
            f"{sum(len(set(v)) for v in tests.values())} requirement-test links.", "",
            f"- requirements without code or test: {', '.join(missing) or 'none'}",
            f"- C functions without a trace: {', '.join(untraced) or 'none'}",
            f"- function bodies under a signature the trace cannot read (lines): {unparsed or 'none'}",
            f"- unknown IDs cited: {', '.join(unknown) or 'none'}",
            f"- the specs of one search trace identically ({', '.join(f'{k}: {v}' for k, v in first.items())} and "
            f"the others): {same}", "",
            md_table(["requirement", "text", "C functions", "tests"], rows)]
    return Check("Traceability (requirements -> code -> tests)", passed,
                 {"requirements": len(REQUIREMENTS), "functions": len(funcs), "missing": len(missing), "untraced": len(untraced),
                  "unparsed": len(unparsed)},
                 "\n".join(body))


if __name__ == "__main__":
    c = run(Context())
    print(c.body)
    raise SystemExit(0 if c.passed else 1)
