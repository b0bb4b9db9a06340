"""MISRA-C:2012 with cppcheck's addon over the generated core (both specs) and
the FMS integration loop. Every finding must be covered by an active entry of
c_core/misra/deviations.json *and* an in-code tag citing it; else the gate fails.

    python -m evidence.gates.misra --write-table   # regenerate c_core/misra/DEVIATIONS.md"""

from __future__ import annotations

import json
import re
import sys
from fnmatch import fnmatch
from pathlib import Path

from evidence.common import ROOT, SPECS, Check, Context, core_source, gen_dir, md_table, sh

ORDER = 2                  # place in the report (evidence.gates.names)

REGISTER = ROOT / "c_core" / "misra" / "deviations.json"
TABLE = ROOT / "c_core" / "misra" / "DEVIATIONS.md"
RULE_TEXTS = ROOT / "c_core" / "misra" / "rule_texts.txt"
EXAMPLE = ROOT / "c_core" / "examples" / "fms_loop.c"
TAG = re.compile(r"wxa-deviation: (DEV-\d{3})")
CPPCHECK = str(ROOT / ".venv" / "bin" / "cppcheck")


def load_register() -> list[dict]:
    devs = json.loads(REGISTER.read_text())["deviations"]
    ids = [d["id"] for d in devs]
    if len(ids) != len(set(ids)):
        raise ValueError("deviation register: an ID is used twice")
    for d in devs:
        if not re.fullmatch(r"DEV-\d{3}", d["id"]) or d["status"] not in ("active", "withdrawn"):
            raise ValueError(f"deviation register: bad entry {d['id']!r}")
        for k in ("rules", "category", "locations", "justification"):
            if not d.get(k):
                raise ValueError(f"deviation register: {d['id']} has no {k}")
    return devs


def table_text(devs: list[dict]) -> str:
    rows = [[d["id"], d["status"], ", ".join(d["rules"]), d["category"], "<br>".join(d["locations"]), d["justification"]] for d in devs]
    return ("# MISRA-C:2012 deviation register\n\nGenerated from `deviations.json` "
            "(`python -m evidence.gates.misra --write-table`); IDs are never reused.\n\n"
            + md_table(["ID", "status", "rules", "category", "locations", "justification"], rows) + "\n")


def rule_summaries() -> dict[str, str]:
    lines = RULE_TEXTS.read_text().splitlines()
    out = {}
    for i, line in enumerate(lines):
        m = re.match(r"Rule (\d+\.\d+) (\w+)", line)
        if m and i + 1 < len(lines):
            out[f"misra-c2012-{m.group(1)}"] = f"{m.group(2)}: {lines[i + 1]}"
    return out


def run_cppcheck(ctx: Context, spec: str) -> list[tuple[str, int, str, str]]:
    work = ctx.dir("misra")
    addon = work / "misra.json"
    addon.write_text(json.dumps({"script": "misra.py", "args": [f"--rule-texts={RULE_TEXTS}"]}))
    r = sh([CPPCHECK, "--enable=all", f"--addon={addon}", "--std=c99", "--check-level=exhaustive",
            "--suppress=missingIncludeSystem", "--suppress=checkersReport", f"--cppcheck-build-dir={ctx.dir('misra/build-' + spec)}",
            "--template={file}:{line}:{id}:{message}", f"-I{gen_dir(spec)}",
            str(core_source(spec)), str(EXAMPLE)])
    (work / f"cppcheck-{spec}.txt").write_text(r.stdout + r.stderr)
    findings = []
    for line in (r.stdout + r.stderr).splitlines():
        m = re.match(r"^(.+?):(\d+):([\w.-]+):(.*)$", line)
        if m and not line.startswith("Checking"):
            path = Path(m.group(1))
            rel = str(path.resolve().relative_to(ROOT)) if path.is_absolute() else m.group(1)
            findings.append((rel, int(m.group(2)), m.group(3), m.group(4).strip()))
    if any(f[2] in ("internalError", "syntaxError", "preprocessorErrorDirective") for f in findings):
        raise RuntimeError(f"cppcheck could not analyse spec {spec}: see {work}")
    return findings


def covered(finding: tuple[str, int, str, str], devs: dict[str, dict]) -> str | None:
    """The deviation ID that covers a finding (register entry + in-code tag), or None."""
    path, line, rule, _ = finding
    try:
        src = (ROOT / path).read_text().splitlines()
    except OSError:
        return None
    for text in src[max(0, line - 4): line]:
        for dev_id in TAG.findall(text):
            d = devs.get(dev_id)
            if d and d["status"] == "active" and rule in d["rules"]:
                if any(fnmatch(path, loc.split(":")[0]) for loc in d["locations"]):
                    return dev_id
    return None


def run(ctx: Context) -> Check:
    devs = load_register()
    active = {d["id"]: d for d in devs}
    texts = rule_summaries()
    rows, uncovered, used = [], [], set()
    total = 0
    for spec in SPECS:
        for f in run_cppcheck(ctx, spec):
            total += 1
            dev = covered(f, active)
            if dev:
                used.add(dev)
            else:
                uncovered.append(f)
            rows.append([spec, f"{f[0]}:{f[1]}", f[2], texts.get(f[2], f[3])[:90], dev or "**NOT COVERED**"])
    stale = TABLE.read_text() != table_text(devs) if TABLE.exists() else True
    unused = sorted(d for d in active if active[d]["status"] == "active" and d not in used)
    tags_ok = all(t in active for p in [*(core_source(s) for s in SPECS), EXAMPLE] for t in TAG.findall(p.read_text()))
    passed = not uncovered and not stale and tags_ok
    misra_findings = sum(1 for r in rows if r[2].startswith("misra"))
    body = [f"cppcheck over {', '.join(f'c_core/generated/{s}/wxa_planner.c' for s in SPECS)} (+ headers) and "
            f"c_core/examples/fms_loop.c, `--enable=all --check-level=exhaustive`, MISRA addon with our rule summaries "
            f"(c_core/misra/rule_texts.txt).", "",
            f"- findings: {total} ({misra_findings} MISRA, {total - misra_findings} cppcheck style), "
            f"not covered by the register: {len(uncovered)}",
            f"- deviations: {len([d for d in devs if d['status'] == 'active'])} active "
            f"({', '.join(sorted(active))}); unused active deviations: {', '.join(unused) or 'none'}",
            f"- readable register c_core/misra/DEVIATIONS.md current: {not stale}; every in-code tag cites a registered ID: {tags_ok}", ""]
    body.append(md_table(["spec", "location", "id", "summary", "covered by"], rows) if rows else "No findings.")
    return Check("MISRA-C:2012 (cppcheck addon)", passed,
                 {"misra_findings": misra_findings, "all_findings": total, "uncovered": len(uncovered),
                  "deviations": len([d for d in devs if d["status"] == "active"])}, "\n".join(body))


if __name__ == "__main__":
    if "--write-table" in sys.argv:
        TABLE.write_text(table_text(load_register()))
        print(TABLE)
    else:
        c = run(Context())
        print(c.body)
        sys.exit(0 if c.passed else 1)
