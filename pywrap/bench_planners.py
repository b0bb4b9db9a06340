"""Planner time complexity (thesis §4.8, §4.9): A*, RRT-A* and NLP end to end.

Setup (the thesis's, §4.8/§4.9): one elliptical cell on the flight path, in
ten cases whose along-track extent spans 20 % ... 80 % of the leg, at varying
positions. The leg is 20 d_corr = 370.4 km (n = 21, d = d_corr), about the
§4.11 leg's size. "End to end" = the whole source-to-target path: one call of
A* or RRT-A*, the receding-horizon loop of NLP (N_ext = 5, one NLP step per
waypoint). As the thesis's waypoint-control loop calls a planner once per
waypoint, A* and RRT-A* are also timed that way ("/wp": replanned from every
waypoint of their path, previous = the last waypoint, radar rule off). Times
are the best of `repeat` runs, wall clock, on this machine; the thesis's are
MATLAB."""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from dataclasses import replace
from typing import Any, Callable

from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.core.problem import Problem, problem_of

D_CORR = 18520.0
LEG_M = 20.0 * D_CORR
THESIS_MEANS = {"astar": 3.1426, "rrt-astar": 5.9719, "nlp": 13.3696}      # s, appendix table
THESIS_NEXT_MEAN = (4.25, 6.90, 9.40, 11.46, 13.37, 15.37, 17.10, 18.45, 20.07, 21.22)
THESIS_NEXT_RATIO = (1.00, 1.62, 2.21, 2.70, 3.15, 3.62, 4.02, 4.34, 4.72, 4.99)


def case(i: int, n_cases: int = 10, vertices: int = 24) -> dict[str, Any]:
    """Case i: an ellipse spanning 20 % + 60 % i/(n-1) of the leg along track."""
    span = 0.2 + 0.6 * i / max(n_cases - 1, 1)
    a = 0.5 * span * LEG_M                              # along-track semi-axis
    b = 0.35 * a                                        # lateral semi-axis
    free = 0.8 - span
    u = (i * 0.6180339887498949) % 1.0                  # spread the positions (golden ratio)
    cy = (0.1 + 0.5 * span + free * u) * LEG_M
    cx = (0.05 if i % 2 == 0 else -0.05) * b            # slightly off the track: no exact ties
    ang = [2.0 * math.pi * k / vertices for k in range(vertices)]
    cell = {"x": [cx + b * math.cos(t) for t in ang], "y": [cy + a * math.sin(t) for t in ang]}
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, LEG_M], "forecasts": [[cell]],
            "params": {"d_corr_m": D_CORR}}


Tick = Callable[[], None]


def _nothing() -> None:
    return None


def problem(doc: dict[str, Any], tick: Tick = _nothing) -> Problem:
    """The prepared problem of `doc`; `tick()` once it is made (the caller's progress hook)."""
    p = problem_of(doc, DEFAULT_SPEC)
    tick()
    return p


def best_time(fn: Callable[[], Any], repeat: int, tick: Tick = _nothing) -> tuple[float, Any]:
    """The best of `repeat` timed calls of `fn` and its last result; `tick()` after the timing."""
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    tick()
    return best, out


def per_waypoint(fn: Callable[[Problem], dict[str, Any]], name: str) -> Callable[[Problem], dict[str, Any]]:
    """fn called once per waypoint, each time from the first planned node."""
    def run(p: Problem) -> dict[str, Any]:
        q, calls = p, 0
        nodes = [(p.col0, p.row0)]
        while nodes[-1] != (p.n - 1, p.mid):
            res = fn(q)
            calls += 1
            c, r = res["path_nodes"][1]
            (ax, ay), (bx, by) = p.node_xy(*nodes[-1]), p.node_xy(c, r)
            q = replace(p, col0=c, row0=r, vh=(bx - ax, by - ay), q=None, radar=False)
            nodes.append((c, r))
        from wxavoid.spec.planners.pathcost import grid_result

        return grid_result(p, nodes, calls, name)
    return run


def planners(solver: str, n_ext: int = 5) -> dict[str, Callable[[Problem], dict[str, Any]]]:
    from wxavoid.spec.core import result as reference
    from wxavoid.spec.planners import nlp, rrt_astar

    opts = nlp.NlpOptions(n_ext=n_ext, solver=solver)
    def astar(p: Problem) -> dict[str, Any]:
        return reference.plan_problem(p, "astar")

    return {"astar": astar, "rrt-astar": rrt_astar.plan_problem,
            "astar/wp": per_waypoint(astar, "astar/wp"), "rrt-astar/wp": per_waypoint(rrt_astar.plan_problem, "rrt-astar/wp"),
            "nlp": lambda p: nlp.plan_problem(p, opts=opts)}


def end_to_end(n_cases: int, repeat: int, solver: str, c_engine: bool, tick: Tick = _nothing) -> dict[str, Any]:
    """§4.9 table: per-case times, costs and weather of each planner."""
    fns = planners(solver)
    rows = []
    for i in range(n_cases):
        doc = case(i, n_cases)
        p = problem(doc, tick)
        row: dict[str, Any] = {"case": i + 1, "span": 0.2 + 0.6 * i / max(n_cases - 1, 1)}
        for name, fn in fns.items():
            t, res = best_time(lambda: fn(p), repeat if name != "nlp" else 1, tick)
            row[name] = {"t": t, "cost": res["cost"], "through_weather": res["through_weather"]}
        if c_engine:
            import wxavoid.pywrap

            t, res = best_time(lambda: wxavoid.pywrap.plan(doc, engine="c"), repeat, tick)
            row["astar-c"] = {"t": t, "cost": res["cost"], "through_weather": res["through_weather"]}
        rows.append(row)
    names = list(fns) + (["astar-c"] if c_engine else [])
    means = {k: statistics.fmean(r[k]["t"] for r in rows) for k in names}
    t_min = min(means[k] for k in ("astar", "rrt-astar", "nlp"))
    return {"rows": rows, "means": means, "ratios": {k: means[k] / t_min for k in names},
            "n": problem(case(0, n_cases)).n, "solver": solver}


def next_sweep(n_cases: int, next_max: int, solver: str, tick: Tick = _nothing) -> dict[str, Any]:
    """§4.8 table: NLP end-to-end time for N_ext = 1 .. next_max."""
    from wxavoid.spec.planners import nlp

    probs = [problem(case(i, n_cases), tick) for i in range(n_cases)]
    means = []
    for k in range(1, next_max + 1):
        opts = nlp.NlpOptions(n_ext=k, solver=solver)
        ts = [best_time(lambda: nlp.plan_problem(p, opts=opts), 1, tick)[0] for p in probs]
        means.append(statistics.fmean(ts))
    return {"n_ext": list(range(1, next_max + 1)), "means": means, "ratios": [m / means[0] for m in means],
            "solver": solver}


def random_leg(rng: Any, zeta_t: float) -> dict[str, Any]:
    """A random leg of 5-20 d_corr with 1-6 elliptical cells, optionally a previous waypoint."""
    length = float(rng.uniform(5.0, 20.0)) * D_CORR
    cells = []
    for _ in range(int(rng.integers(1, 7))):
        cx, cy = float(rng.uniform(-0.3, 0.3)) * length, float(rng.uniform(0.1, 0.9)) * length
        a, b = float(rng.uniform(0.02, 0.15)) * length, float(rng.uniform(0.02, 0.15)) * length
        ang = [2.0 * math.pi * k / 12 for k in range(12)]
        cells.append({"x": [cx + a * math.cos(t) for t in ang], "y": [cy + b * math.sin(t) for t in ang]})
    doc: dict[str, Any] = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, length], "forecasts": [cells],
                           "params": {"zeta_t": zeta_t, "zeta_c": float(rng.uniform(0.0, 1.0))}}
    if rng.random() < 0.5:
        doc["previous"] = [float(rng.uniform(-1.0, 1.0)) * D_CORR, -D_CORR]
    return doc


def rrt_vs_astar(n_scenarios: int, seed: int, zeta_ts: tuple[float, ...] = (0.0, 0.25, 0.5, 1.0, 2.0),
                 tick: Tick = _nothing) -> list[dict[str, Any]]:
    """How often, and by how much, RRT-A* (node state) costs more than A*'s
    (node, heading) optimum; also Alg. 14 as printed (duplicates skipped)."""
    import numpy as np

    from wxavoid.spec.core.astar import astar
    from wxavoid.spec.planners.rrt_astar import search

    out = []
    for zt in zeta_ts:
        rng = np.random.default_rng(seed)                 # the same legs for every zeta_t
        excess, literal, lit_weather = [], [], 0
        for _ in range(n_scenarios):
            p = problem(random_leg(rng, zt), tick)
            ref = astar(p)
            excess.append(search(p).cost / ref.cost - 1.0)
            lit = search(p, relax_duplicates=False)
            literal.append(lit.cost / ref.cost - 1.0)
            lit_weather += lit.through_weather and not ref.through_weather
        diff = [e for e in excess if e > 1e-9]
        ldiff = [e for e in literal if e > 1e-9]
        out.append({"zeta_t": zt, "n": n_scenarios, "differ": len(diff),
                    "mean_excess": statistics.fmean(diff) if diff else 0.0,
                    "median_excess": statistics.median(diff) if diff else 0.0,
                    "max_excess": max(diff) if diff else 0.0, "mean_excess_all": statistics.fmean(excess),
                    "below": sum(e < -1e-9 for e in excess),
                    "literal_differ": len(ldiff), "literal_weather": lit_weather})
    return out


def print_rrt(rows: list[dict[str, Any]], seed: int, out: Any = sys.stdout) -> None:
    print(f"RRT-A* vs A* optimum: random legs of 5-20 d_corr, 1-6 elliptical cells, zeta_c ~ U(0, 1), "
          f"half with a previous waypoint (seed {seed})", file=out)
    print("zeta_t  scenarios  RRT-A* > A*   mean / median / max excess when it differs   mean over all   "
          "below A*   Alg.14 as printed > A* (through weather A* avoids)", file=out)
    for r in rows:
        print(f"{r['zeta_t']:6.2f}  {r['n']:9d}  {r['differ']:5d} ({100.0 * r['differ'] / r['n']:4.1f} %)   "
              f"{100.0 * r['mean_excess']:8.3f} % / {100.0 * r['median_excess']:6.3f} % / {100.0 * r['max_excess']:7.3f} %"
              f"           {100.0 * r['mean_excess_all']:7.4f} %   {r['below']:8d}   "
              f"{r['literal_differ']:5d} ({r['literal_weather']})", file=out)


def print_end_to_end(r: dict[str, Any], out: Any = sys.stdout) -> None:
    names = [k for k in ("astar", "rrt-astar", "nlp", "astar/wp", "rrt-astar/wp", "astar-c") if k in r["means"]]
    print(f"§4.9 end-to-end planning time: {len(r['rows'])} elliptical cells spanning 20-80 % of a "
          f"{LEG_M / 1000.0:.1f} km leg (n = {r['n']}); NLP N_ext = 5, solver {r['solver']}", file=out)
    print("case  span  " + "  ".join(f"{k + ' [s]':>14}" for k in names) + "   cost rrt/A*   cost nlp/A*  nlp in wx", file=out)
    for row in r["rows"]:
        a = row["astar"]["cost"]
        print(f"{row['case']:4d}  {row['span']:.2f}  " + "  ".join(f"{row[k]['t']:14.4f}" for k in names)
              + f"   {row['rrt-astar']['cost'] / a:11.4f}   {row['nlp']['cost'] / a:11.4f}  {row['nlp']['through_weather']!s:>9}",
              file=out)
    print("mean        " + "  ".join(f"{r['means'][k]:14.4f}" for k in names), file=out)
    print("t/t_min     " + "  ".join(f"{r['ratios'][k]:14.2f}" for k in names), file=out)
    th = THESIS_MEANS
    print(f"thesis (MATLAB) mean {th['astar']:.2f} s : {th['rrt-astar']:.2f} s : {th['nlp']:.2f} s  ->  "
          f"1 : {th['rrt-astar'] / th['astar']:.2f} : {th['nlp'] / th['astar']:.2f}", file=out)
    m = r["means"]
    print(f"ours, one call:       A* : RRT-A* : NLP = 1 : {m['rrt-astar'] / m['astar']:.2f} : {m['nlp'] / m['astar']:.2f}", file=out)
    print(f"ours, per waypoint:   A* : RRT-A* : NLP = 1 : {m['rrt-astar/wp'] / m['astar/wp']:.2f} : {m['nlp'] / m['astar/wp']:.2f}",
          file=out)


def print_next(r: dict[str, Any], out: Any = sys.stdout) -> None:
    print(f"§4.8 NLP time vs N_ext (solver {r['solver']}), mean over the same cells", file=out)
    print("N_ext   t mean [s]   t/t1   thesis t mean [s]   thesis t/t1", file=out)
    for k, m, q in zip(r["n_ext"], r["means"], r["ratios"]):
        th = f"{THESIS_NEXT_MEAN[k - 1]:17.2f}   {THESIS_NEXT_RATIO[k - 1]:11.2f}" if k <= len(THESIS_NEXT_MEAN) else ""
        print(f"{k:5d}   {m:10.4f}   {q:4.2f}   {th}", file=out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="bench-planners", description=__doc__.splitlines()[0])
    add_arguments(ap)
    return run(ap.parse_args(argv))


def add_arguments(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--cases", type=int, default=10, help="number of cells (default 10, the thesis's)")
    ap.add_argument("--repeat", type=int, default=3, help="best of R runs for A* and RRT-A* (NLP: 1)")
    ap.add_argument("--solver", choices=("trust-constr", "slsqp"), default="trust-constr")
    ap.add_argument("--next-max", type=int, default=10, help="largest N_ext of the §4.8 sweep (0: skip it)")
    ap.add_argument("--next-cases", type=int, default=None, help="cells in the §4.8 sweep (default: --cases)")
    ap.add_argument("--no-c", action="store_true", help="leave out the C engine's A* time")
    ap.add_argument("--rrt-scenarios", type=int, default=1000, help="random legs per zeta_t for RRT-A* vs A* (0: skip)")
    ap.add_argument("--seed", type=int, default=2018, help="seed of the random legs")
    ap.add_argument("--json", metavar="OUT", help="also write the numbers as JSON")


def run(a: argparse.Namespace, tick: Tick = _nothing) -> int:
    """The whole benchmark; `tick()` after every prepared problem and every timed planner (progress)."""
    if a.cases < 1 or a.repeat < 1 or a.next_max < 0:
        raise SystemExit("bench-planners: --cases and --repeat must be >= 1, --next-max >= 0")
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1, user_api="blas"):
        out: dict[str, Any] = {}
        if a.rrt_scenarios:
            out["rrt_vs_astar"] = rrt_vs_astar(a.rrt_scenarios, a.seed, tick=tick)
            print_rrt(out["rrt_vs_astar"], a.seed)
            print()
        e2e = end_to_end(a.cases, a.repeat, a.solver, not a.no_c, tick)
        print_end_to_end(e2e)
        out["end_to_end"] = e2e
        if a.next_max:
            print()
            sweep = next_sweep(a.next_cases or a.cases, a.next_max, a.solver, tick)
            print_next(sweep)
            out["n_ext"] = sweep
    if a.json:
        from wxavoid.spec.files import atomic_write_text

        atomic_write_text(a.json, json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
