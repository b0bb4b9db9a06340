"""`wxavoid train-dql` (thesis §4.12) and `wxavoid bench-planners` (§4.8, §4.9).

    wxavoid train-dql [--iterations 3000] [--seed 0] [--hidden 1000,500] [--plot OUT.png]
                      [--out POLICY.npz] [--eval 500] [--quiet]
    wxavoid bench-planners [--cases 10] [--solver trust-constr|slsqp] [--next-max 10] [--quiet]

Both show a progress bar on stderr when it is a terminal (not with --quiet)."""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

from wxavoid.pywrap.cli.progress import bar, enabled, finish


def _hidden(text: str) -> tuple[int, ...]:
    try:
        sizes = tuple(int(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--hidden: {text!r} is not a comma-separated list of integers") from None
    if not sizes or min(sizes) < 1:
        raise argparse.ArgumentTypeError(f"--hidden: {text!r} needs positive layer sizes")
    return sizes


def turned_positive(mean_reward: list[float], window: int = 10) -> int | None:
    """Index of the first log point from which the running mean over `window`
    log points stays positive to the end, or None."""
    if len(mean_reward) < window:
        return None
    runs = [sum(mean_reward[i - window + 1:i + 1]) / window for i in range(window - 1, len(mean_reward))]
    first = None
    for i, v in enumerate(runs):
        if v > 0.0:
            if first is None:
                first = i + window - 1
        else:
            first = None
    return first


def log_rows(n: int, rows: int = 10) -> list[int]:
    """About `rows` evenly spaced log indices, the last one included, none twice."""
    if n <= 0:
        return []
    k = max(1, n // rows)
    return sorted(set(range(0, n, k)) | {n - 1})


def _evaluate(dql: Any, policy: Any, cfg: Any, a: argparse.Namespace) -> list[str]:
    """Held-out success of the policy and of a random agent, node and segment test (with a bar)."""
    lines = []
    with bar("held-out evaluation", total=4 * a.eval, show=enabled(a.quiet), unit="scenario") as b:
        def tick() -> None:
            b.update(1)

        for test in ("node", "segment"):
            ev = dql.evaluate(policy, a.eval, a.eval_seed, test, progress=tick)
            base = dql.random_policy_evaluation(cfg.n, a.eval, a.eval_seed, test, cfg.zeta_c, progress=tick)
            lines.append(f"held-out ({a.eval} random single-cell scenarios, seed {a.eval_seed}, {test} test): "
                         f"success {ev.success}/{ev.eligible} = {ev.success_rate:.3f} where A* avoids weather "
                         f"(random agent {base.success_rate:.3f}); equal to A*'s cost {ev.astar_equal_cost}; "
                         f"masked moves {ev.masked_moves}")
        finish(b)
    return lines


def _train_dql(a: argparse.Namespace) -> int:
    from wxavoid.spec.planners import dql

    from dataclasses import replace

    base = dql.LOCAL_CONFIG if a.obs == "local" else dql.DqlConfig()
    given = {"n": a.n, "n_cols": a.cols, "hidden": a.hidden, "iterations": a.iterations, "seed": a.seed,
             "obstacle_test": a.obstacle_test}
    cfg = replace(base, **{k: v for k, v in given.items() if v is not None}).validated()
    sizes = "x".join(str(s) for s in (cfg.n_cols * cfg.n,) + cfg.hidden + (3,))
    print(f"DQL (§4.12): {cfg.n * cfg.n} nodes, {cfg.n_cols} columns ({cfg.n_cols * cfg.n} inputs), network {sizes}, "
          f"{cfg.iterations} iterations, seed {cfg.seed}, obstacle test {cfg.obstacle_test}")
    t0 = time.perf_counter()
    with bar("training", total=cfg.iterations, show=enabled(a.quiet), unit="iteration") as b:
        policy, log = dql.train(cfg, progress=lambda it, _log: b.update(it - b.n))
        finish(b)
    dt = time.perf_counter() - t0
    print(f"trained in {dt:.1f} s, {log.moves[-1] if log.moves else 0} moves")
    print("   moves   mean batch Q   batch error   mean reward/move")
    for i in log_rows(len(log.moves)):
        print(f"{log.moves[i]:8d}   {log.batch_q[i]:12.2f}   {log.batch_error[i]:11.2f}   {log.mean_reward[i]:16.2f}")
    tail = log.mean_reward[-10:]
    at = turned_positive(log.mean_reward)
    print(f"mean reward per move over the last {len(tail)} log points: {sum(tail) / max(len(tail), 1):.2f}; "
          + (f"positive from move {log.moves[at]} on" if at is not None else "NOT positive at the end"))
    if a.plot:
        from wxavoid.spec.draw.charts import plot_training

        plot_training(log, a.plot, f"DQL training, {sizes}, seed {cfg.seed}")
        print(f"plot: {a.plot}")
    if a.out:
        policy.save(a.out)
        print(f"policy: {a.out}")
    if a.eval:
        for line in _evaluate(dql, policy, cfg, a):
            print(line)
    return 0


def _bench(a: argparse.Namespace) -> int:
    """bench_planners.run with a counter of planning problems and timed calls; provenance in its JSON."""
    from wxavoid.pywrap import bench_planners

    with bar("bench-planners", show=enabled(a.quiet), unit="step") as b:
        code = bench_planners.run(a, tick=lambda: b.update(1))
        finish(b)
    if a.json:
        from wxavoid.pywrap.api import provenance

        with open(a.json) as fh:
            out = json.load(fh)
        out["provenance"] = provenance("default", "python", "astar") | {"algorithm": "astar,rrt-astar,nlp"}
        from wxavoid.spec.files import atomic_write_text

        atomic_write_text(a.json, json.dumps(out, indent=1) + "\n")
    return code


def register(sub: argparse._SubParsersAction) -> None:
    """Add `train-dql` and `bench-planners`."""
    t = sub.add_parser("train-dql", help="train the DQL agent (thesis §4.12) and report its success rate")
    t.add_argument("--obs", choices=("global", "local"), default="global",
                   help="observation: global = the thesis's §4.12 state (one grid side); local = the egocentric "
                        "window that plans any grid (defaults of wxavoid.spec.planners.dql.LOCAL_CONFIG, the shipped "
                        "dql_policy_local.npz)")
    t.add_argument("--iterations", type=int, default=None, help="training iterations (default 3000, the thesis's; "
                                                                  "local: 2500)")
    t.add_argument("--seed", type=int, default=None, help="seed of the scenarios and of the network (default 0)")
    t.add_argument("--hidden", type=_hidden, default=None, help="hidden layer sizes (default 1000,500; local: 128,64)")
    t.add_argument("--n", type=int, default=None, help="grid side (default 7: 49 nodes)")
    t.add_argument("--cols", type=int, default=None, help="state columns (default 4)")
    t.add_argument("--obstacle-test", choices=("node", "segment"), default=None,
                   help="weather test of a move in training: its end node (default, the thesis's) or the segment")
    t.add_argument("--plot", metavar="OUT.png", help="plot mean batch Q, batch error and mean reward")
    t.add_argument("--out", metavar="POLICY.npz", help="save the trained policy")
    t.add_argument("--eval", type=int, default=500, metavar="N", help="held-out scenarios to measure (0: none)")
    t.add_argument("--eval-seed", type=int, default=10_000, help="seed of the held-out scenarios (default 10000)")
    t.add_argument("--quiet", action="store_true", help="no progress bar")
    t.set_defaults(func=_train_dql)

    from wxavoid.pywrap import bench_planners

    b = sub.add_parser("bench-planners", help="time A*, RRT-A* and NLP end to end (thesis §4.8, §4.9)")
    bench_planners.add_arguments(b)
    for act in b._actions:
        if "--solver" in act.option_strings and not act.help:
            act.help = "scipy.optimize method of the NLP's node solves (default trust-constr)"
    b.add_argument("--quiet", action="store_true", help="no progress bar")
    b.set_defaults(func=_bench)
