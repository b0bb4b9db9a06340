"""Table 3 of the thesis, regenerated from measurements per algorithm.

On seeded random problems (local frame, d = d_corr): optimality (cost gap to
A*'s optimum, and A*'s and every planner's gap to a brute force over all
forward grid paths costed by wxavoid.spec.planners.pathcost on 7x7 grids),
completeness (runs whose path does not end at the target), time complexity
(exponent of a power law fitted to the time against the grid side n),
standardization (share of moves that are 0°/±45° grid moves), radar range
(first moves into the radar's non-feasible half-plane with a 45° incoming
move), moving weather (paths through the forecast weather where A* avoids it),
intent reporting (results reporting n_intent = 3 waypoints)."""

from __future__ import annotations

import itertools
import math
import time
from typing import Any, Callable, Mapping

import numpy as np

from wxavoid.spec.core.astar import in_radar_shadow
from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.core.problem import problem_of
from wxavoid.spec.planners.pathcost import grid_path_cost
from wxavoid.spec.report.report import markdown_table

D = 18520.0
THESIS = {  # Table 3 as printed
    "astar": {"optimal": "Yes", "complete": "Yes", "complexity": "Less", "standardization": "Inherent",
              "radar loss": "Yes", "moving weather": "Yes", "intent": "Yes"},
    "rrt-astar": {"optimal": "Yes", "complete": "Yes", "complexity": "Moderate", "standardization": "Inherent",
                  "radar loss": "Yes", "moving weather": "Yes", "intent": "Yes"},
    "nlp": {"optimal": "No", "complete": "Yes", "complexity": "High", "standardization": "Optional",
            "radar loss": "Yes", "moving weather": "Yes", "intent": "No"},
    "dql": {"optimal": "No", "complete": "Yes", "complexity": "Very high", "standardization": "Inherent",
            "radar loss": "Yes", "moving weather": "No", "intent": "Yes"},
}


def _circle(cx: float, cy: float, r: float, k: int = 12) -> dict[str, list[float]]:
    return {"x": [cx + r * math.cos(2 * math.pi * i / k) for i in range(k)],
            "y": [cy + r * math.sin(2 * math.pi * i / k) for i in range(k)]}


def random_doc(rng: np.random.Generator, n: int = 7, moving: bool = False) -> dict[str, Any]:
    L = (n - 1) * D
    sets = []
    cells = [(float(rng.uniform(-1.2, 1.2)) * D, float(rng.uniform(1.5, n - 2.5)) * D, float(rng.uniform(0.4, 1.3)) * D)
             for _ in range(int(rng.integers(1, 3)))]
    vx = float(rng.uniform(-0.8, 0.8)) * D if moving else 0.0
    for k in range(3 if moving else 1):
        sets.append([_circle(cx + vx * (k + 1), cy, r) for cx, cy, r in cells])
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L], "forecasts": sets,
            "params": {"zeta_c": float(rng.choice([0.0, 0.5, 1.0])), "zeta_t": float(rng.choice([0.0, 0.5, 1.0]))}}


def brute_force(p: Any) -> float:
    best = math.inf
    for moves in itertools.product((-1, 0, 1), repeat=p.n - 1 - p.col0):
        row, nodes = p.row0, [(p.col0, p.row0)]
        for i, dr in enumerate(moves):
            row += dr
            if not 0 <= row < p.n:
                break
            nodes.append((p.col0 + i + 1, row))
        else:
            if row == p.mid:
                best = min(best, grid_path_cost(p, nodes)[0])
    return best


def _grid_moves(res: dict[str, Any]) -> tuple[int, int]:
    nodes = res["path_nodes"]
    good = sum(1 for a, b in zip(nodes, nodes[1:])
               if float(b[0]) - float(a[0]) == 1.0 and abs(float(b[1]) - float(a[1])) in (0.0, 1.0)
               and float(b[1]).is_integer())
    return good, len(nodes) - 1


def measure(planners: Mapping[str, Callable[[dict[str, Any]], dict[str, Any]]], runs: int = 30,
            sides: tuple[int, ...] = (7, 11, 15, 21), seed: int = 3,
            timers: Mapping[str, Callable[[dict[str, Any]], dict[str, Any]]] | None = None) -> dict[str, dict[str, Any]]:
    rng = np.random.default_rng(seed)
    docs = [random_doc(rng) for _ in range(runs)]
    moving = [random_doc(rng, moving=True) for _ in range(runs)]
    out: dict[str, dict[str, Any]] = {name: {"gap_astar": [], "gap_brute": [], "no_path": 0, "std": [0, 0],
                                             "shadow": 0, "wx_where_free": 0, "free_n": 0, "moving_hit": 0, "moving_n": 0, "intent": 0} for name in planners}
    for doc in docs:
        p = problem_of(doc, DEFAULT_SPEC)
        ref, brute = planners["astar"](doc)["cost"], brute_force(p)
        radar_doc = {**doc, "previous": [-D, -D], "params": {**doc["params"], "radar_rule": True, "n_intent": 3}}
        pr = problem_of(radar_doc, DEFAULT_SPEC)
        for name, fn in planners.items():
            res = fn(doc)
            if brute < DEFAULT_SPEC.w_obstacle * D:       # a weather-free optimum exists
                out[name]["wx_where_free"] += bool(res["through_weather"])
                out[name]["free_n"] += 1
            if not res["through_weather"]:
                out[name]["gap_astar"].append(res["cost"] / ref - 1.0)
                out[name]["gap_brute"].append(res["cost"] / brute - 1.0)
            end = res["path_nodes"][-1]
            out[name]["no_path"] += not (abs(end[0] - (p.n - 1)) < 1e-9 and abs(end[1] - p.mid) < 1e-9)
            g, t = _grid_moves(res)
            out[name]["std"][0] += g
            out[name]["std"][1] += t
            rr = fn(radar_doc)
            c, row = rr["path_nodes"][1]
            x, y = pr.node_xy(int(round(c)), int(round(row))) if float(row).is_integer() else ((row - pr.mid) * pr.d, c * pr.d)
            out[name]["shadow"] += in_radar_shadow(pr, x, y)
            out[name]["intent"] += len(rr["planned"]) == 3
    for doc in moving:
        a = planners["astar"](doc)
        for name, fn in planners.items():
            if not a["through_weather"]:
                out[name]["moving_n"] += 1
                out[name]["moving_hit"] += fn(doc)["through_weather"]
    for name, fn in planners.items():
        fn = (timers or {}).get(name, fn)               # time every planner in one language (Python)
        ns, ts = [], []
        for n in (sides if name != "dql" else (7,)):
            doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, (n - 1) * D],
                   "forecasts": [[_circle(0.2 * D, (n - 1) * D / 2.0, (n - 1) * D / 6.0)]]}
            fn(doc)                                     # warm-up (caches, the C engine's first call)
            reps = []
            for _ in range(3):
                t0 = time.perf_counter()
                fn(doc)
                reps.append(time.perf_counter() - t0)
            ns.append(n)
            ts.append(min(reps))
        out[name]["times"] = (ns, ts)
        out[name]["exponent"] = float(np.polyfit(np.log(ns), np.log(ts), 1)[0]) if len(ns) > 1 else math.nan
    return out


def rows(m: dict[str, dict[str, Any]], runs: int) -> list[dict[str, Any]]:
    table = []
    for name, v in m.items():
        th = THESIS.get(name, {})
        ga, gb = np.array(v["gap_astar"]), np.array(v["gap_brute"])
        table.append({
            "algorithm": name,
            "optimal (thesis)": th.get("optimal"),
            "cost gap to A* (weather-free paths): mean / max": f"{ga.mean():.2%} / {ga.max():.2%}" if len(ga) else "-",
            "max gap to brute force": f"{gb.max():.2%}" if len(gb) else "-",
            "through weather where avoidable": f"{v['wx_where_free']}/{v['free_n']}",
            f"runs without a path (of {runs}; thesis complete: {th.get('complete')})": v["no_path"],
            "time exponent in n (thesis complexity)": (f"{v['exponent']:.2f}" if math.isfinite(v["exponent"])
                                                        else "n = 7 only") + f" ({th.get('complexity')})",
            "standard moves (thesis)": f"{v['std'][0] / max(v['std'][1], 1):.1%} ({th.get('standardization')})",
            "first moves into radar shadow (thesis radar loss)": f"{v['shadow']}/{runs} ({th.get('radar loss')})",
            "through forecast weather where A* avoids (thesis moving weather)":
                f"{v['moving_hit']}/{v['moving_n']} ({th.get('moving weather')})",
            "reports n_intent = 3 (thesis intent)": f"{v['intent']}/{runs} ({th.get('intent')})",
        })
    return table


def table3_lines(ctx: Any) -> list[str]:
    runs = 100 if ctx.full else 20
    sides = (7, 11, 15, 21) if ctx.full else (7, 11, 15)
    from wxavoid.spec.report.suite import python_planners

    m = measure(ctx.planners, runs, sides, timers=python_planners(ctx.nlp_solver))
    lines = ["## Table 3, regenerated", "",
             f"Measured on {runs} seeded random 7x7 problems (1-2 cells, zeta_c, zeta_t in {{0, 0.5, 1}}), {runs} moving-cell "
             f"problems (3 forecasts), time (Python references, best of 3) against n in {list(sides)}; each cell: ours (the thesis's entry). "
             "Reproduce: `wxavoid report`.", ""]
    return lines + markdown_table(rows(m, runs)) + [""]
