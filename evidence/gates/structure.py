"""No heap, no recursion, bounded stack and bounded work, checked on the built
objects: undefined symbols (nm), the call graph and frame sizes from gcc's
-fcallgraph-info=su -fstack-usage, sizeof from a probe, loop bounds from the
spec, and the largest expansion count the test suite observed."""

from __future__ import annotations

import json
import re
from pathlib import Path

from wxavoid.codegen.generate import render
from wxavoid.spec.core.params import SIZE_LIMITS, SPECS, PlannerSpec
from evidence.common import CFLAGS_OPT, CORE_FLAGS, GCC, SPECS as SPEC_NAMES, Check, Context, core_source, gen_dir, md_table, sh

ORDER = 5                  # place in the report (evidence.gates.names)

HEAP = {"malloc", "calloc", "realloc", "free", "aligned_alloc", "posix_memalign", "alloca", "sbrk", "mmap"}
# No libm trigonometry (WXA-REQ-036: wxavoid.spec.core.trig, generated as trig_*): sqrt, floor and ceil are correctly rounded.
ALLOWED_EXTERNAL = {"sqrt", "floor", "ceil", "fabs", "memset", "memcpy", "memmove"}
API = ("wxa_plan", "wxa_forecast", "wxa_project", "wxa_unproject", "wxa_problem_init", "wxa_params_default", "wxa_status_name", "wxa_spec_digest",
       "wxa_plan_abi", "wxa_forecast_abi", "wxa_project_abi", "wxa_unproject_abi", "wxa_problem_init_abi", "wxa_params_default_abi")
# Stack allowed for one call into libm/libc leaf routines (not visible to -fstack-usage): an assumption
# stated in the report; what remains (sqrt, floor, ceil, mem*) keeps a few hundred bytes at most.
EXTERNAL_STACK_ALLOWANCE = 512


def parse_callgraph(ci: Path) -> tuple[dict[str, int | None], dict[str, set[str]]]:
    """Frame bytes per function (None for externals) and call edges from a .ci (VCG) file."""
    frames: dict[str, int | None] = {}
    edges: dict[str, set[str]] = {}
    for line in ci.read_text().splitlines():
        m = re.match(r'node: \{ title: "([^"]+)" label: "([^"]*)"', line)
        if m:
            name = m.group(1).split(":")[-1]
            b = re.search(r"\\n(\d+) bytes \((static|dynamic[^)]*)\)", m.group(2))
            if b and b.group(2) != "static":
                raise ValueError(f"{name}: dynamic stack frame ({b.group(2)})")
            frames[name] = int(b.group(1)) if b else None
            continue
        e = re.match(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', line)
        if e:
            edges.setdefault(e.group(1).split(":")[-1], set()).add(e.group(2).split(":")[-1])
    return frames, edges


def find_cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """A call cycle, if any (iterative DFS; white/grey/black)."""
    colour: dict[str, int] = {}
    for root in edges:
        if colour.get(root):
            continue
        stack = [(root, iter(sorted(edges.get(root, ()))))]
        path = [root]
        colour[root] = 1
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                colour[node] = 2
                stack.pop()
                path.pop()
            elif colour.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            elif not colour.get(nxt):
                colour[nxt] = 1
                path.append(nxt)
                stack.append((nxt, iter(sorted(edges.get(nxt, ())))))
    return None


def worst_stack(fn: str, frames: dict[str, int | None], edges: dict[str, set[str]]) -> tuple[int, list[str]]:
    """Deepest frame sum from fn (graph is acyclic), with the path."""
    memo: dict[str, tuple[int, list[str]]] = {}
    order = [fn]
    seen = {fn}
    i = 0
    while i < len(order):                      # collect reachable nodes
        for c in edges.get(order[i], ()):
            if c not in seen:
                seen.add(c)
                order.append(c)
        i += 1
    changed = True
    while changed:                              # longest path on a DAG by relaxation (small graph)
        changed = False
        for node in order:
            own = frames.get(node)
            own_b = EXTERNAL_STACK_ALLOWANCE if own is None else own
            best, best_path = 0, []
            for c in edges.get(node, ()):
                if c in memo and memo[c][0] > best:
                    best, best_path = memo[c]
            val = (own_b + best, [node] + best_path)
            if memo.get(node) != val:
                memo[node] = val
                changed = True
    return memo[fn]


def sizeof_probe(ctx: Context, name: str, include: Path) -> dict[str, int]:
    d = ctx.dir(f"structure/{name}")
    probe = d / "probe.c"
    probe.write_text('#include <stdio.h>\n#include "wxa_planner.h"\nint main(void){printf("%zu %zu %zu\\n", '
                     'sizeof(wxa_problem_t), sizeof(wxa_workspace_t), sizeof(wxa_result_t)); return 0;}\n')
    sh([GCC, *CORE_FLAGS, f"-I{include}", str(probe), "-o", str(d / "probe")], check=True)
    a, b, c = map(int, sh([str(d / "probe")], check=True).stdout.split())
    return {"problem": a, "workspace": b, "result": c}


def largest_spec() -> PlannerSpec:
    kw = {k: hi for k, (lo, hi) in SIZE_LIMITS.items()}
    return PlannerSpec(name="largest", **kw)


def symbols_and_stack(ctx: Context, figures: dict[str, object]) -> tuple[bool, list, list, list[str]]:
    """Per spec: undefined symbols (no heap), call-graph cycles, worst-case stack per API function."""
    ok = True
    rows_sym, rows_stack, notes = [], [], []
    for spec in SPEC_NAMES:
        d = ctx.dir(f"structure/{spec}")
        obj = d / "wxa_planner.o"
        sh([GCC, *CORE_FLAGS, *CFLAGS_OPT, "-fcallgraph-info=su", "-fstack-usage", f"-I{gen_dir(spec)}", "-c",
            str(core_source(spec)), "-o", str(obj)], cwd=d, check=True)
        undefined = set(sh(["nm", "-u", str(obj)], check=True).stdout.split()) - {"U"}
        heap = sorted(undefined & HEAP)
        other = sorted(undefined - ALLOWED_EXTERNAL - HEAP)
        ok &= not heap and not other
        rows_sym.append([spec, ", ".join(sorted(undefined)), ", ".join(heap) or "none", ", ".join(other) or "none"])
        frames, edges = parse_callgraph(d / "wxa_planner.ci")
        cycle = find_cycle(edges)
        ok &= cycle is None
        if cycle:
            notes.append(f"{spec}: call cycle {' -> '.join(cycle)}")
        header = (gen_dir(spec) / "wxa_planner.h").read_text()
        for fn in API:
            depth, path = worst_stack(fn, frames, edges)
            limit = SPECS[spec].max_stack_bytes
            ok &= depth <= limit
            # the budget the header states for this entry point (WXA-REQ-033) is the checked bound
            stated = re.search(rf"#define WXA_STACK_BYTES_{fn.removeprefix('wxa_').upper()} (\d+)u", header)
            ok &= stated is not None and int(stated.group(1)) == limit
            rows_stack.append([spec, fn, depth, limit, " -> ".join(path)])
            figures[f"stack_{spec}_{fn}"] = depth
        figures[f"acyclic_{spec}"] = cycle is None
    return ok, rows_sym, rows_stack, notes


def storage_sizes(ctx: Context) -> list[list[object]]:
    """sizeof the three caller-owned structs: every evidence spec and the largest spec the size limits allow."""
    rows_size = []
    for name, include in ((s, gen_dir(s)) for s in SPEC_NAMES):
        sizes = sizeof_probe(ctx, name, include)
        header = (include / "wxa_planner.h").read_text()
        for key, v in sizes.items():      # the header's WXA_SIZEOF_* (WXA-REQ-033) equal the compiler's sizeof
            stated = re.search(rf"#define WXA_SIZEOF_{key.upper()} (\d+)u", header)
            if stated is None or int(stated.group(1)) != v:
                raise ValueError(f"{name}: WXA_SIZEOF_{key.upper()} in wxa_planner.h is not sizeof = {v}")
        rows_size.append([name, *sizes.values()])
    big = largest_spec()
    big_dir = ctx.dir("structure/largest-gen")
    for fname, text in render(big).items():
        (big_dir / fname).write_text(text)
    rows_size.append(["largest allowed (" + ", ".join(f"{k}={hi}" for k, (lo, hi) in SIZE_LIMITS.items()) + ")",
                      *sizeof_probe(ctx, "largest", big_dir).values()])
    return rows_size


def work_bounds(ctx: Context) -> tuple[bool, list[list[object]]]:
    """Expansion bound 3n²+1 per spec against the largest `expanded` the coverage run observed."""
    ok = True
    observed = {}
    obs_file = ctx.out / "observed_bounds.json"
    if obs_file.exists():
        observed = json.loads(obs_file.read_text())
    rows_bound = []
    for spec in SPEC_NAMES:
        n = SPECS[spec].max_grid_side
        bound = 3 * n * n + 1
        seen = observed.get(spec, {}).get("max_expanded", "not recorded")
        calls = observed.get(spec, {}).get("calls", 0)
        if isinstance(seen, int):
            ok &= seen <= bound
        rows_bound.append([spec, n, bound, 4 * n * n, seen, calls])
    return ok, rows_bound


def run(ctx: Context) -> Check:
    figures: dict[str, object] = {}
    ok, rows_sym, rows_stack, notes = symbols_and_stack(ctx, figures)
    rows_size = storage_sizes(ctx)
    figures["workspace_default"] = rows_size[0][2]
    bounds_ok, rows_bound = work_bounds(ctx)
    ok &= bounds_ok
    figures["stack_bound_bytes"] = SPECS["default"].max_stack_bytes
    body = [
        "Objects built by gcc with the shipped flags (-O2) plus `-fcallgraph-info=su -fstack-usage`.", "",
        "**Undefined symbols** (no heap allocator may appear; only the listed libm/libc leaf routines are allowed):", "",
        md_table(["spec", "undefined symbols", "heap", "unexpected"], rows_sym), "",
        "**Call graph**: " + ("acyclic for every spec (no recursion)." if not notes else "; ".join(notes)), "",
        f"**Worst-case stack depth** per API function (frame sizes from -fstack-usage summed along the deepest call path; "
        f"each call into libm/libc counted as {EXTERNAL_STACK_ALLOWANCE} bytes, an allowance, since their frames are not visible), "
        "against the spec's bound `max_stack_bytes`:", "",
        md_table(["spec", "function", "bytes", "bound", "deepest path"], rows_stack), "",
        "**Storage** (sizeof, bytes; all caller-owned):", "",
        md_table(["spec", "wxa_problem_t", "wxa_workspace_t", "wxa_result_t"], rows_size), "",
        "**Work bounds** per wxa_plan call derived from the spec: states (node, heading) = 3n²+1 reachable at most, so at most "
        "that many expansions; the search loop is bounded by WXA_MAX_STATES = 4n² iterations, each heap sift by "
        "WXA_HEAP_DEPTH steps, every other loop by a size constant. Observed: the largest `expanded` over all C-engine plans "
        "of the test suite (coverage run).", "",
        md_table(["spec", "n max", "expansion bound", "loop bound", "max observed", "plans observed"], rows_bound),
    ]
    return Check("No heap, no recursion, stack and work bounds", ok, figures, "\n".join(body))


if __name__ == "__main__":
    c = run(Context())
    print(c.body)
    raise SystemExit(0 if c.passed else 1)
