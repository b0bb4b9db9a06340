"""Two compilers: gcc 12 (strict warnings) and clang-19 (-Weverything minus three
justified groups), both with -Werror, over both specs and the FMS loop; then the
equivalence suite runs on the clang build, and gcc == clang == Python is checked."""

from __future__ import annotations


from evidence.common import (CFLAGS_BASE, CLANG, CLANG_WARN, GCC, GCC_WARN, ROOT, SPECS, VPY, Check, Context, core_source,
                                   flag_notes, gen_dir, md_table, sh)

ORDER = 1                  # place in the report (evidence.gates.names)

# Flags and the justification of every disabled clang group: c_core/flags.mk (the Makefile builds with the same).
JUSTIFIED = flag_notes()
DISABLED = [w for w in CLANG_WARN if w.startswith("-Wno-")]


def run(ctx: Context) -> Check:
    rows, ok = [], True
    out = ctx.dir("compilers")
    example = ROOT / "c_core" / "examples" / "fms_loop.c"
    for spec in SPECS:
        for name, cc, warn in (("gcc", GCC, GCC_WARN), ("clang-19", CLANG, CLANG_WARN)):
            for src in (core_source(spec), example):
                r = sh([cc, *CFLAGS_BASE, *warn, f"-I{gen_dir(spec)}", "-c", src, "-o", out / f"{name}-{spec}-{src.stem}.o"])
                ok &= r.returncode == 0
                warnings = (r.stdout + r.stderr).count("warning:") + (r.stdout + r.stderr).count("error:")
                rows.append([spec, name, src.name, "pass" if r.returncode == 0 else "FAIL", warnings])
    eq = sh([VPY, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/core/test_equivalence.py", "tests/core/test_boundaries.py"],
            env={"WXA_C_VARIANT": "clang"}, timeout=3600)
    same = sh([VPY, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/evidence/test_compilers.py"], timeout=3600)
    (out / "equivalence-clang.log").write_text(eq.stdout + eq.stderr)
    (out / "gcc-vs-clang.log").write_text(same.stdout + same.stderr)
    tail = lambda r: (r.stdout.strip().splitlines() or ["(no output)"])[-1]
    skipped = "skipped" in tail(same) and "passed" not in tail(same)
    unjustified = [w for w in DISABLED if w not in JUSTIFIED]
    ok &= eq.returncode == 0 and same.returncode == 0 and not skipped and not unjustified
    body = [f"gcc: `{' '.join(GCC_WARN)}`; clang-19: `{' '.join(CLANG_WARN)}`; both with `{' '.join(CFLAGS_BASE)}` (all from `c_core/flags.mk`).", "",
            "Disabled clang groups and why:", ""] + [f"- `{k}`: {JUSTIFIED.get(k, '**UNJUSTIFIED**')}" for k in DISABLED] + ["",
            md_table(["spec", "compiler", "file", "result", "warnings"], rows), "",
            f"- equivalence and boundary suites on the clang build (WXA_C_VARIANT=clang): {tail(eq)}",
            f"- gcc build == clang build == Python, bit for bit (tests/evidence/test_compilers.py): {tail(same)}"]
    return Check("Compilers: gcc 12 and clang-19, -Werror", ok, {"builds": len(rows), "clang_equivalence": tail(eq), "gcc_eq_clang": tail(same)}, "\n".join(body))
