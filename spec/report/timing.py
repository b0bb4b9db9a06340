"""§4.8 (NLP time vs N_ext), §4.9 (A* : RRT-A* : NLP end to end) and §4.12 (DQL training).

Timings are of the Python references (one language for all three, as the
thesis timed three MATLAB implementations), one BLAS thread."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from threadpoolctl import threadpool_limits

from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.core.problem import problem_of
from wxavoid.spec.draw.panels import figure, plot_curves, plot_panels, save, Panel
from wxavoid.spec.report.suite import CaseResult, Context, load


def ellipse_case(leg: dict[str, Any], i: int, cases: int) -> dict[str, Any]:
    """Fig. 63: one ellipse on the track spanning 20 % .. 80 % of the leg, its position varied."""
    length = float(leg["target"][1])
    span = 0.2 + 0.6 * i / max(cases - 1, 1)
    free = 0.9 - 0.1 - span
    cy = (0.1 + span / 2.0 + free * ((i * 7) % 5) / 4.0) * length
    a, b = span * length / 2.0, 0.18 * span * length + 4000.0
    k = 20
    cell = {"x": [b * math.cos(2 * math.pi * j / k) for j in range(k)],
            "y": [cy + a * math.sin(2 * math.pi * j / k) for j in range(k)]}
    return {**leg, "forecasts": [[cell]]}


def _timed(fn: Any, *args: Any) -> tuple[float, Any]:
    t0 = time.perf_counter()
    out = fn(*args)
    return time.perf_counter() - t0, out


def linear_fit(xs: list[float], ys: list[float]) -> tuple[float, float, float]:
    """(intercept, slope, R²) of least squares y = a + b x."""
    b, a = np.polyfit(xs, ys, 1)
    pred = a + b * np.asarray(xs)
    ss = float(np.sum((np.asarray(ys) - np.mean(ys)) ** 2))
    return float(a), float(b), 1.0 - float(np.sum((np.asarray(ys) - pred) ** 2)) / ss if ss > 0 else 1.0


def case_4_8_9(ctx: Context) -> CaseResult:
    from wxavoid.spec.core.result import plan_problem as astar_plan
    from wxavoid.spec.planners.nlp import NlpOptions
    from wxavoid.spec.planners.nlp import plan_problem as nlp_plan
    from wxavoid.spec.planners.rrt_astar import plan_problem as rrt_plan

    spec = load("4_08_time_complexity")
    r = CaseResult("4_08_time_complexity", "4.8, 4.9", spec["title"], "wxavoid report (full profile)",
                   thesis="NLP time about linear in N_ext, t/t1 = 4.99 at N_ext = 10 (Fig. 64); mean end-to-end "
                          "A* 3.14 s, RRT-A* 5.97 s, NLP 13.37 s: 1 : 1.90 : 4.25 (Fig. 65, MATLAB)")
    cases = spec["cases"] if ctx.full else 3
    n_ext = spec["n_ext"] if ctx.full else spec["n_ext"][:4]
    docs = [ellipse_case(spec["leg"], i, cases) for i in range(cases)]
    probs = [problem_of(d, DEFAULT_SPEC) for d in docs]
    per_next = []
    with threadpool_limits(1, user_api="blas"):
        for ne in n_ext:
            opts = NlpOptions(n_ext=ne, solver=ctx.nlp_solver)
            per_next.append(float(np.mean([_timed(nlp_plan, p, opts)[0] if False else
                                           _timed(lambda q: nlp_plan(q, opts=opts), p)[0] for p in probs])))
        means = {}
        for name, fn in (("astar", lambda q: astar_plan(q, "astar")), ("rrt-astar", rrt_plan),
                         ("nlp", lambda q: nlp_plan(q, opts=NlpOptions(n_ext=5, solver=ctx.nlp_solver)))):
            means[name] = float(np.mean([_timed(fn, p)[0] for p in probs]))
    rel = [t / per_next[0] for t in per_next]
    a, b, r2 = linear_fit([float(x) for x in n_ext], rel)
    thesis_rel = spec["thesis"]["n_ext_t_over_t1"]
    for ne, t, q in zip(n_ext, per_next, rel):
        r.rows.append({"N_ext": ne, "NLP mean s": round(t, 4), "t/t1": round(q, 3), "thesis t/t1": thesis_rel[ne - 1]})
    base = means["astar"]
    th = spec["thesis"]["mean_s"]
    for name, t in means.items():
        r.rows.append({"planner": name, "mean end-to-end s": round(t, 5), "ratio to A*": round(t / base, 2),
                       "thesis s": th[name], "thesis ratio": round(th[name] / th["astar"], 2)})
    r.notes.append(f"NLP t/t1 linear fit: slope {b:.3f} per extended node, R² {r2:.3f} "
                   f"(thesis: slope {np.polyfit(range(1, 11), thesis_rel, 1)[0]:.3f}); solver {ctx.nlp_solver}, "
                   f"{cases} cases")
    r.measure("NLP time grows with N_ext", per_next[-1] > per_next[0])
    if ctx.full:                                  # 10 N_ext x 10 cases; the fast profile's 4 x 3 is too noisy
        r.measure("NLP time about linear in N_ext (R² >= 0.9)", r2 >= 0.9)
    r.measure("end to end A* < RRT-A* < NLP (mean)", means["astar"] < means["rrt-astar"] < means["nlp"])
    r.figures.append(plot_curves([("measured", n_ext, rel)], ctx.fig("4_08_nlp_n_ext"), "N_ext", "t / t1",
                                 "§4.8 NLP time vs N_ext (Fig. 64)", ctx.dpi, ctx.size,
                                 reference=[("thesis", list(range(1, 11)), thesis_rel)]))
    names = list(means)
    fig, axes = figure(1, ctx.size or (5.5, 4.0))
    ax = axes[0]
    x = np.arange(len(names))
    ax.bar(x - 0.2, [means[k] / base for k in names], 0.4, label="measured (Python)")
    ax.bar(x + 0.2, [th[k] / th["astar"] for k in names], 0.4, label="thesis (MATLAB)", fill=False, hatch="//")
    ax.set_xticks(x, names)
    ax.set_ylabel("mean end-to-end time / A*'s")
    ax.set_xlabel("planner")
    ax.set_yscale("log")
    ax.set_title("§4.9 time complexity (Fig. 65)", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    r.figures.append(save(fig, ctx.fig("4_09_time_complexity"), ctx.dpi))
    r.figures.append(plot_panels([Panel(f"case {i + 1}", d) for i, d in enumerate(docs[:3])],
                                 ctx.fig("4_08_layouts"), "§4.8/§4.9 ellipse layouts (Fig. 63)", ctx.dpi, ctx.size, cols=3))
    return r


def case_4_12(ctx: Context) -> CaseResult:
    from wxavoid.spec.planners import dql

    spec = load("4_12_dql_training")
    cfgd = dict(spec["config"])
    if not ctx.full:
        cfgd.update(spec["fast"])
    cfgd["hidden"] = tuple(cfgd["hidden"])
    cfg = dql.DqlConfig(**cfgd)
    r = CaseResult("4_12_dql_training", "4.12", spec["title"], "wxavoid train-dql --plot build/dql.png",
                   thesis="mean batch Q settles, batch error falls, mean reward turns from negative to positive "
                          "(Fig. 68); the agent avoids weather and passes through it only when it must (Fig. 69)")
    policy, log = dql.train(cfg)
    _, log2 = dql.train(cfg)
    r.check("training is reproducible (same seed, one BLAS thread: identical logs)",
            log.batch_error == log2.batch_error and log.mean_reward == log2.mean_reward)
    r.check("training logs every log_every moves", len(log.moves) >= 1)
    first, last = log.mean_reward[: max(1, len(log.mean_reward) // 10)], log.mean_reward[-max(1, len(log.mean_reward) // 10):]
    r.rows.append({"network": "x".join(map(str, (cfg.n_cols * cfg.n,) + cfg.hidden + (3,))), "iterations": cfg.iterations,
                   "moves": log.moves[-1] if log.moves else 0, "mean reward first 10 %": round(float(np.mean(first)), 2),
                   "mean reward last 10 %": round(float(np.mean(last)), 2)})
    if ctx.full:
        r.check("mean reward per move is positive at the end", float(np.mean(last)) > 0.0)
    fig, axes = figure(3, ctx.size or (6.5, 8.0), cols=1)
    for ax, ys, lab in zip(axes, (log.batch_q, log.batch_error, log.mean_reward),
                           ("mean max Q of the batch", "batch error E", "mean reward per move")):
        ax.plot(log.moves, ys, lw=0.8, label=lab)
        ax.set_ylabel(lab)
        ax.set_xlabel("moves")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[1].set_yscale("log")
    axes[2].axhline(0.0, color="k", lw=0.6)
    fig.suptitle(f"§4.12 DQL training (Fig. 68), {r.rows[0]['network']}, {cfg.iterations} iterations, seed {cfg.seed}",
                 fontsize=9)
    fig.tight_layout()
    r.figures.append(save(fig, ctx.fig("4_12_dql_training"), ctx.dpi))
    ex = spec["example"]
    shipped = dql.plan_problem(problem_of(ex, DEFAULT_SPEC))
    r.figures.append(plot_panels([Panel("§4.12 shipped 7x7 policy (Fig. 69)", ex, {"dql": shipped})],
                                 ctx.fig("4_12_dql_path"), "", ctx.dpi, ctx.size))
    r.check("the shipped policy's path reaches the target", shipped["path_nodes"][-1] == [6, 3])
    return r


def case_dql_generalisation(ctx: Context) -> CaseResult:
    """One egocentric policy on n = 7, 21 (§4.11's grid) and 65: success where A* avoids weather, cost gap."""
    from wxavoid.spec.planners import dql

    r = CaseResult("dql_generalisation", "4.12+", "DQL generalises: one local-window policy on any grid",
                   "wxavoid report (full profile: 500 held-out scenarios per n)",
                   thesis="not in the thesis: its state (whole columns) ties a policy to one grid (7x7)")
    pol = dql.load_policy(str(dql.LOCAL_POLICY))
    cfg = pol.config
    runs = 500 if ctx.full else 20
    rates = {}
    for n in (7, 21, 65):
        cells = max(1, n // 7)
        ev = dql.evaluate(pol, runs, 20_000 + n, n=n, cells=cells)
        rates[n] = ev.success_rate
        r.rows.append({"n": n, "held-out scenarios": runs, "cells each": cells, "A* weather-free": ev.eligible,
                       "DQL weather-free too": ev.success, "success rate": round(ev.success_rate, 3),
                       "mean cost / A* (successes)": round(ev.cost_ratio, 3), "equal to A*'s cost": ev.astar_equal_cost,
                       "masked moves": ev.masked_moves})
    r.notes.append(f"policy {dql.LOCAL_POLICY.name}: window {cfg.n_cols} columns x {2 * cfg.half + 1} rows, "
                   f"hidden {cfg.hidden}, trained on n in {cfg.n_train}, {cfg.iterations} iterations, seed {cfg.seed}")
    for n, rate in rates.items():
        r.check(f"n = {n}: the one policy plans and avoids weather in most scenarios A* can (>= 80 %)", rate >= 0.8)
    return r
