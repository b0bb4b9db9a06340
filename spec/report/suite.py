"""The thesis's §4 test cases (§4.1-§4.12), each a named scenario file under
`scenarios/`, a function measuring it, its qualitative checks and its figure.

A case function takes a `Context` (the planners and the closed loop passed in,
where to write figures, the profile) and returns a `CaseResult`: the measured
numbers, the thesis's where it gives them, named checks (the thesis's
observation as a statement on our metrics; the tests assert them all) and
the figures written. Profile "fast" (make test) runs fewer closed-loop runs
than "full" (make report); the checks are the same.

Where the thesis used OPERA data (§4.4.1, §4.11) the cells are synthetic: a
real-weather pipeline is being built concurrently and is not in main yet."""

from __future__ import annotations

import copy
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.core.problem import problem_of
from wxavoid.spec.planners.pathcost import grid_path_cost
from wxavoid.spec.report.measure import path_metrics
from wxavoid.spec.draw.panels import Panel, plot_panels

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
PlanFn = Callable[[dict[str, Any]], dict[str, Any]]
SimFn = Callable[..., Any]          # (SimScenario, algorithm="astar") -> wxavoid.spec.sim.loop.SimResult


def python_planners(nlp_solver: str = "trust-constr") -> dict[str, PlanFn]:
    """Every registered planner on the Python reference (wxavoid.spec.planners.registry);
    NLP with the given solver ("slsqp" is the fast profile's)."""
    from wxavoid.spec.planners.nlp import NlpOptions
    from wxavoid.spec.planners.nlp import plan_problem as nlp_plan
    from wxavoid.spec.planners.registry import ALGORITHMS, plan

    out: dict[str, PlanFn] = {name: (lambda doc, name=name: plan(doc, name)) for name in ALGORITHMS}
    def nlp(doc: dict[str, Any]) -> dict[str, Any]:
        res = nlp_plan(problem_of(doc, DEFAULT_SPEC), opts=NlpOptions(solver=nlp_solver))
        res["planned"] = res["path"][1:2]          # one waypoint per call, as the registry's entry (Table 3)
        return res

    out["nlp"] = nlp
    return out


@dataclass
class Context:
    planners: Mapping[str, PlanFn]
    simulate: SimFn | None = None
    out: Path = ROOT / "build" / "figures"
    profile: str = "fast"                       # "fast" (tests) or "full" (report)
    dpi: int = 110
    size: tuple[float, float] | None = None
    ext: str = ".png"
    nlp_solver: str = "slsqp"                   # or "trust-constr" (the thesis's interior point; much slower)

    def fig(self, name: str) -> Path:
        return self.out / f"{name}{self.ext}"

    @property
    def full(self) -> bool:
        return self.profile == "full"


@dataclass
class CaseResult:
    key: str
    section: str
    title: str
    command: str
    rows: list[dict[str, Any]] = field(default_factory=list)      # measured numbers, one dict a row
    thesis: str = ""                                              # what the thesis observes / reports
    checks: list[tuple[str, bool]] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    measured: list[tuple[str, bool]] = field(default_factory=list)    # wall-clock comparisons: reported only

    def check(self, what: str, ok: bool) -> None:
        self.checks.append((what, bool(ok)))

    def measure(self, what: str, ok: bool) -> None:
        """A comparison of wall-clock times: shown in the report, never a failed check (a loaded
        machine reorders timings; the benchmarks, not assertions, speak for them)."""
        self.measured.append((what, bool(ok)))

    @property
    def failed(self) -> list[str]:
        return [w for w, ok in self.checks if not ok]


def load(name: str) -> dict[str, Any]:
    return json.loads((SCENARIOS / f"{name}.json").read_text())


def with_params(doc: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    d = copy.deepcopy(doc)
    d.setdefault("params", {}).update(params)
    return d


def _metrics(doc: dict[str, Any], res: dict[str, Any]) -> dict[str, Any]:
    dc = problem_of(doc, DEFAULT_SPEC).params.d_corr_m
    return path_metrics(res, dc).as_dict()


# ---------------------------------------------------------------- §4.1

def case_4_1(ctx: Context) -> CaseResult:
    spec = load("4_01_no_weather")
    r = CaseResult("4_01_no_weather", "4.1", spec["title"], "wxavoid figures --case 4.1",
                   thesis="the path is the straight line between source and target (Fig. 51)")
    panels = []
    for name, fn in ctx.planners.items():
        doc = spec["dql_scenario"] if name == "dql" else spec["scenario"]
        res = fn(doc)
        m = _metrics(doc, res)
        r.rows.append({"planner": name, "grid n": res["grid"]["n"], **m})
        straight = abs(m["ratio"] - 1.0) < 1e-9 and m["heading_changes"] == 0 and not m["through_weather"]
        if name == "dql":      # not an optimal planner (Table 3); measured, not asserted
            r.notes.append(f"dql (shipped 7x7 policy): {'straight' if straight else 'NOT straight'}, "
                           f"{m['heading_changes']} heading changes, length {m['ratio']:.3f} x direct")
            r.check("dql: reaches the target without weather", not m["through_weather"])
        else:
            r.check(f"{name}: straight (length = direct, no heading change, no weather)", straight)
        panels.append(Panel(f"§4.1 {name}", doc, {name: res}))
    r.figures.append(plot_panels(panels, ctx.fig("4_01_no_weather"), "§4.1 no weather", ctx.dpi, ctx.size, cols=4))
    return r


# ---------------------------------------------------------------- §4.2

def case_4_2(ctx: Context) -> CaseResult:
    spec = load("4_02_weights")
    r = CaseResult("4_02_weights", "4.2", spec["title"], "wxavoid figures --case 4.2",
                   thesis="(a) shortest; (b), (f) fewest twists; (c) least corridor violation, (d) = (c); "
                          "(e) zeta_c = 1, zeta_t = 0 passes through the cell but returns a path; A* = RRT-A*")
    m: dict[str, dict[str, Any]] = {}
    paths: dict[str, tuple] = {}
    panels = []
    for case in spec["cases"]:
        doc = with_params(spec["scenario"], case["params"])
        got = {}
        for name in ("astar", "rrt-astar"):
            if name in ctx.planners:
                got[name] = ctx.planners[name](doc)
        a = got["astar"]
        lab = case["label"]
        m[lab] = _metrics(doc, a)
        paths[lab] = tuple(map(tuple, a["path_nodes"]))
        row = {"case": lab, **case["params"], **m[lab]}
        if "rrt-astar" in got:
            row["rrt-astar cost / A*"] = got["rrt-astar"]["cost"] / a["cost"]
            r.check(f"({lab}) RRT-A* returns A*'s path cost (thesis: exactly the same)",
                    math.isclose(got["rrt-astar"]["cost"], a["cost"], rel_tol=1e-9))
        r.rows.append(row)
        zc, zt = case["params"]["zeta_c"], case["params"]["zeta_t"]
        panels.append(Panel(f"({lab}) ζc = {zc}, ζt = {zt}", doc, got,
                            f"{m[lab]['length_km']:.0f} km, corridor {m[lab]['corridor_km2']:.0f} km², "
                            f"{m[lab]['heading_changes']} turns"))
    free = [k for k in m if not m[k]["through_weather"]]
    r.check("(a) has the shortest weather-free path", all(m["a"]["length_km"] <= m[k]["length_km"] + 1e-9 for k in free))
    r.check("(b) has the fewest heading changes, fewer than (a)",
            all(m["b"]["heading_changes"] <= m[k]["heading_changes"] for k in free)
            and m["b"]["heading_changes"] < m["a"]["heading_changes"])
    r.check("(c) has the least corridor violation, less than (a) and (b)",
            all(m["c"]["corridor_km2"] <= m[k]["corridor_km2"] + 1e-9 for k in free)
            and m["c"]["corridor_km2"] < min(m["a"]["corridor_km2"], m["b"]["corridor_km2"]))
    r.check("(d) flies the same path as (c)", paths["d"] == paths["c"])
    r.check("(f) flies the same path as (b)", paths["f"] == paths["b"])
    r.check("(e) passes through the weather and still returns a path to the target",
            m["e"]["through_weather"] and paths["e"][-1][0] == len(paths["e"]) - 1 + paths["e"][0][0])
    r.check("(a)-(d), (f) avoid the weather", all(not m[k]["through_weather"] for k in "abcdf"))
    r.figures.append(plot_panels(panels, ctx.fig("4_02_weights"), "§4.2 effect of ζc and ζt (A* and RRT-A*)",
                                 ctx.dpi, ctx.size, cols=3))
    return r


# ---------------------------------------------------------------- §4.3

def case_4_3(ctx: Context) -> CaseResult:
    from wxavoid.spec.planners.nlp import NlpOptions
    from wxavoid.spec.planners.nlp import plan_problem as nlp_plan

    spec = load("4_03_nlp_standardization")
    r = CaseResult("4_03_nlp_standardization", "4.3", spec["title"], "wxavoid figures --case 4.3",
                   thesis="without standardization the path lies more and more in the corridor as zeta_c grows "
                          "(Fig. 53); with it, likewise (Fig. 54); standardized NLP is not optimal (vs A*, Fig. 52(d))")
    free_panels, std_panels = [], []
    prev_free = prev_std = math.inf
    mono_free = mono_std = True
    gaps = []
    for case in spec["cases"]:
        doc = with_params(spec["scenario"], case["params"])
        p = problem_of(doc, DEFAULT_SPEC)
        free = nlp_plan(p, opts=NlpOptions(standardized=False, solver=ctx.nlp_solver))
        std = nlp_plan(p, opts=NlpOptions(solver=ctx.nlp_solver))
        ref = ctx.planners["astar"](doc)
        mf, ms = _metrics(doc, free), _metrics(doc, std)
        gaps.append(std["cost"] / ref["cost"] - 1.0)
        r.rows.append({"zeta_c": case["params"]["zeta_c"], "free corridor km²": mf["corridor_km2"],
                       "free max offset km": mf["max_offset_km"], "free weather": mf["through_weather"],
                       "std corridor km²": ms["corridor_km2"], "std weather": ms["through_weather"],
                       "std cost / A* - 1": gaps[-1]})
        mono_free &= mf["corridor_km2"] <= prev_free + 1e-6
        mono_std &= ms["corridor_km2"] <= prev_std + 1e-6
        prev_free, prev_std = mf["corridor_km2"], ms["corridor_km2"]
        r.check(f"zeta_c = {case['params']['zeta_c']}: NLP avoids the weather with and without standardization",
                not mf["through_weather"] and not ms["through_weather"])
        lab = case["label"]
        free_panels.append(Panel(f"no standardization, {lab}", doc, {"nlp-free": free}))
        std_panels.append(Panel(f"standardized, {lab}", doc, {"nlp": std, "astar": ref}))
    r.check("unstandardized: the corridor violation does not grow with zeta_c", mono_free)
    r.check("standardized: the corridor violation does not grow with zeta_c", mono_std)
    r.check("standardized NLP costs at least A*'s optimum (and more somewhere)", min(gaps) >= -1e-9 and max(gaps) > 1e-9)
    r.figures.append(plot_panels(free_panels, ctx.fig("4_03_nlp_free"), "§4.3 NLP without standardization (Fig. 53)",
                                 ctx.dpi, ctx.size, cols=4))
    r.figures.append(plot_panels(std_panels, ctx.fig("4_03_nlp_standardized"), "§4.3 NLP with standardization vs A* (Fig. 54)",
                                 ctx.dpi, ctx.size, cols=4))
    return r


# ---------------------------------------------------------------- §4.10

def trapezium(n: int, offset: int) -> list[tuple[int, int]]:
    """The standard manoeuvre to `offset` rows and back: diverge at 45°, parallel, converge."""
    mid, k = (n - 1) // 2, abs(offset)
    s = 1 if offset > 0 else -1
    rows = [mid + s * min(c, k, n - 1 - c) for c in range(n)]
    return [(c, row) for c, row in enumerate(rows)]


def case_4_10(ctx: Context) -> CaseResult:
    spec = load("4_10_least_worst")
    r = CaseResult("4_10_least_worst", "4.10", spec["title"], "wxavoid figures --case 4.10",
                   thesis="(a) path A chosen: B runs between two cells, C violates the corridor most; "
                          "(b) path A, round the wall, is the least worst; B passes between cells")
    panels = []
    for lab, lay in spec["layouts"].items():
        doc = lay["scenario"]
        p = problem_of(doc, DEFAULT_SPEC)
        res = ctx.planners["astar"](doc)
        chosen = [tuple(x) for x in res["path_nodes"]]
        cand = {}
        for name, off in lay["offsets"].items():
            nodes = trapezium(p.n, int(off))
            cost, wx = grid_path_cost(p, nodes)
            cand[name] = (nodes, cost, wx)
            r.rows.append({"layout": lab, "path": name, "offset rows": off, "cost": cost, "through weather": wx,
                           "A* cost": res["cost"]})
        best = min(cand, key=lambda k: cand[k][1])
        r.check(f"({lab}) path A is the cheapest candidate and weather-free", best == "A" and not cand["A"][2])
        side = [x[1] - p.mid for x in chosen]
        r.check(f"({lab}) A* passes on path A's side, weather-free, at no more than A's cost",
                not res["through_weather"] and all(s * lay["offsets"]["A"] >= 0 for s in side)
                and res["cost"] <= cand["A"][1] + 1e-6)
        shown = {"astar": res}
        for name, (nodes, cost, wx) in cand.items():
            shown[f"candidate {name}"] = {"path": [list(p.to_scenario_frame(c, row)) for c, row in nodes],
                                          "through_weather": wx}
        panels.append(Panel(f"§4.10 ({lab})", doc, shown))
    r.figures.append(plot_panels(panels, ctx.fig("4_10_least_worst"), "§4.10 least-worst choice (Fig. 66)",
                                 ctx.dpi, ctx.size, cols=2))
    return r
