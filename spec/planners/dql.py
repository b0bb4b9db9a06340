"""Deep Q-learning planner (thesis §3.5, Alg. 21-23, §4.12) in numpy.

A fully connected Q network (sigmoid hidden layers, linear output: §3.5.2-3)
maps the GridEnv state to the three actions' Q values. Training (Alg. 22):
one random single-cell scenario per iteration, epsilon-greedy moves, every
transition stored in a replay memory (Alg. 22 keeps only s != s'; here the
one move that leaves s unchanged, off the grid, ends the episode and is kept,
or the -120 would never be learnt), and once the memory holds more than a
batch, one gradient step per move on a random batch with the target
Q_obs = r (terminal) or r + gamma max_a' Q(s', a'), batch error
E = 1/(2 B) sum (Q(s, a) - Q_obs)^2. Choices the thesis leaves open, stated:
Adam instead of plain gradient descent (it converges in the 3000 iterations of
§4.12), Glorot-uniform initial weights, float32, the network learning
Q / 100 (rewards reach +-200; unscaled, some seeds diverge to leaving the
grid), no separate target network (as Alg. 22; `target_sync` adds one),
epsilon decaying linearly from 1 to EPS_END over the first 60 % of the
iterations, gamma = 0.9, batch 32, memory 20 000 transitions (oldest
replaced first). Logs, plots and Policy.q are in reward units.

Everything is drawn from one numpy Generator seeded by `seed`, so a run is
reproducible on the same machine and BLAS.

The agent (Alg. 23) takes the greedy action among the moves A* would offer
(masked argmax), so it always reaches the target (Table 3: complete); how
often the unmasked argmax would have left the grid is counted separately.

Generalisation (beyond the thesis): with `obs="local"` the state is
dql_env.LocalGridEnv's egocentric window (the next n_cols columns, `half` rows
either side of the agent: weather / free / blocked, the corridor offset, the
offset left to recover per column, the incoming move), so one policy plans
any grid side; it is trained on sides drawn from `n_train`. The shipped
`data/dql_policy_local.npz` is `train(LOCAL_CONFIG)` (reproducible: seeded,
one BLAS thread); `plan_problem` uses the thesis's 7x7 policy on 7x7 grids
and the local one elsewhere (§4.11's n = 21, up to n = 65)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable

import numpy as np
from threadpoolctl import threadpool_limits

from wxavoid.spec.core.astar import astar
from wxavoid.spec.planners.dql_env import ACTIONS, GridEnv, LocalGridEnv, local_size
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import DEFAULT_SPEC, PlannerSpec
from wxavoid.spec.planners.base import static_weather
from wxavoid.spec.planners.pathcost import grid_result
from wxavoid.spec.core.problem import Problem
from wxavoid.spec.core.problem import problem_of as core_problem_of

EPS_END = 0.05
DEFAULT_POLICY = Path(__file__).with_name("data") / "dql_policy_n7.npz"          # §4.12: the thesis's 7x7 state
LOCAL_POLICY = Path(__file__).with_name("data") / "dql_policy_local.npz"         # egocentric window: any n


@dataclass(frozen=True)
class DqlConfig:
    n: int = 7                            # grid side: 49 nodes (§4.12)
    n_cols: int = 4                       # state columns: 4 x 7 = 28 inputs
    hidden: tuple[int, ...] = (1000, 500)  # 28 x 1000 x 500 x 3
    iterations: int = 3000
    gamma: float = 0.9
    lr: float = 1.0e-3
    batch: int = 32
    memory: int = 20000
    eps_decay: float = 0.6                # fraction of the iterations over which epsilon falls
    log_every: int = 100                  # moves between log points
    seed: int = 0
    obstacle_test: str = "node"           # the thesis's node test (§3.5.3 "enters a node inside")
    zeta_c: float = 0.5
    q_scale: float = 100.0                # the network learns Q / q_scale (rewards reach +-200)
    target_sync: int = 0                  # > 0: a target network, refreshed every target_sync moves
    obs: str = "global"                   # "global": the thesis's state (n_cols whole columns, one n);
                                          # "local": LocalGridEnv's egocentric window (any n)
    half: int = 3                         # local: rows either side of the agent
    n_train: tuple[int, ...] = ()         # local: grid sides drawn per training iteration (default (n,))
    max_cells: int = 1                    # cells per training scenario, drawn from 1..max_cells

    def validated(self) -> "DqlConfig":
        ints = {"n": (3, 65), "n_cols": (1, 65), "iterations": (1, 10**7), "batch": (1, 4096),
                "memory": (1, 10**7), "log_every": (1, 10**7), "seed": (0, 2**63 - 1)}
        for name, (lo, hi) in ints.items():
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise ValueError(f"{name}: {v!r} outside [{lo}, {hi}] (integer)")
        if self.n % 2 == 0:
            raise ValueError(f"n: {self.n} must be odd")
        if not self.hidden or any(isinstance(h, bool) or not isinstance(h, int) or h < 1 for h in self.hidden):
            raise ValueError(f"hidden: {self.hidden!r} must be positive integers")
        if isinstance(self.target_sync, bool) or not isinstance(self.target_sync, int) or self.target_sync < 0:
            raise ValueError(f"target_sync: {self.target_sync!r} must be an integer >= 0")
        for name, lo, hi in (("gamma", 0.0, 1.0), ("lr", 1e-9, 1.0), ("eps_decay", 1e-9, 1.0), ("zeta_c", 0.0, 100.0),
                             ("q_scale", 1e-6, 1e6)):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not lo <= float(v) <= hi:
                raise ValueError(f"{name}: {v!r} outside [{lo}, {hi}]")
        if self.obs not in ("global", "local"):
            raise ValueError(f"obs: {self.obs!r} not 'global' or 'local'")
        if any(isinstance(m, bool) or not isinstance(m, int) or m < 3 or m % 2 == 0 or m > 65 for m in self.n_train):
            raise ValueError(f"n_train: {self.n_train!r} must be odd integers in 3..65")
        if self.obstacle_test not in ("node", "segment"):
            raise ValueError(f"obstacle_test: {self.obstacle_test!r} not 'node' or 'segment'")
        return self


# ---------------------------------------------------------------- the network

def _sigmoid(z: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * z))          # = 1 / (1 + e^-z), without overflow


class QNetwork:
    """Sigmoid hidden layers, linear output, Adam."""

    def __init__(self, sizes: tuple[int, ...], rng: np.random.Generator | None = None,
                 lr: float = 1.0e-3) -> None:
        self.sizes = tuple(sizes)
        self.lr = lr
        self.W: list[np.ndarray] = []
        self.b: list[np.ndarray] = []
        if rng is not None:
            for fan_in, fan_out in zip(sizes, sizes[1:]):
                lim = math.sqrt(6.0 / (fan_in + fan_out))
                self.W.append(rng.uniform(-lim, lim, size=(fan_in, fan_out)).astype(np.float32))
                self.b.append(np.zeros(fan_out, dtype=np.float32))
        self._m = [np.zeros_like(w) for w in self.W] + [np.zeros_like(b) for b in self.b]
        self._v = [np.zeros_like(w) for w in self.W] + [np.zeros_like(b) for b in self.b]
        self._t = 0

    def _forward(self, x: np.ndarray) -> list[np.ndarray]:
        acts = [np.asarray(x, dtype=self.W[0].dtype if self.W else np.float32)]
        for i, (w, b) in enumerate(zip(self.W, self.b)):
            z = acts[-1] @ w + b
            acts.append(z if i == len(self.W) - 1 else _sigmoid(z))
        return acts

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Q values, shape (batch, 3) (or (3,) for one state)."""
        x = np.asarray(x, dtype=np.float32)
        out = self._forward(x[None, :] if x.ndim == 1 else x)[-1]
        return out[0] if x.ndim == 1 else out

    def gradients(self, s: np.ndarray, a: np.ndarray, target: np.ndarray) -> tuple[float, float, list[np.ndarray]]:
        """E = 1/(2B) sum (Q(s,a) - target)^2, mean max Q(s), and dE/d(W..., b...) (eqs. 41-45)."""
        acts = self._forward(s)
        q = acts[-1]
        rows = np.arange(len(a))
        err = q[rows, a] - np.asarray(target, dtype=q.dtype)
        loss = float(0.5 * np.mean(err.astype(np.float64) ** 2))
        delta = np.zeros_like(q)
        delta[rows, a] = err / float(len(a))
        grads_w, grads_b = [], []
        for i in range(len(self.W) - 1, -1, -1):
            grads_w.append(acts[i].T @ delta)
            grads_b.append(delta.sum(axis=0))
            if i > 0:
                delta = (delta @ self.W[i].T) * acts[i] * (1.0 - acts[i])
        return loss, float(q.max(axis=1).mean()), grads_w[::-1] + grads_b[::-1]

    def train_batch(self, s: np.ndarray, a: np.ndarray, target: np.ndarray) -> tuple[float, float]:
        """One Adam step on the batch error; returns (E, mean max Q(s)) before the step."""
        loss, qmean, grads = self.gradients(s, a, target)
        self._t += 1
        b1, b2, eps = 0.9, 0.999, 1e-8
        c1, c2 = 1.0 - b1 ** self._t, 1.0 - b2 ** self._t
        for p, g, m, v in zip(self.W + self.b, grads, self._m, self._v):
            m *= b1
            m += (1.0 - b1) * g
            v *= b2
            v += (1.0 - b2) * g * g
            p -= (self.lr / c1) * m / (np.sqrt(v / c2) + eps)
        return loss, qmean

    def copy(self) -> "QNetwork":
        twin = QNetwork(self.sizes, None, self.lr)
        twin.W = [w.copy() for w in self.W]
        twin.b = [b.copy() for b in self.b]
        return twin

    def weights(self) -> dict[str, np.ndarray]:
        out = {f"W{i}": w for i, w in enumerate(self.W)}
        out.update({f"b{i}": b for i, b in enumerate(self.b)})
        return out


# ---------------------------------------------------------------- scenarios

def random_scenario(rng: np.random.Generator, n: int = 7, obstacle_test: str = "node",
                    zeta_c: float = 0.5, d_corr_m: float = 18520.0, cells: int = 1) -> dict[str, Any]:
    """§4.12: one circular cell (or `cells` of them) of random size and position along
    the track, on a leg of (n - 1) d_corr (so d = d_corr). Local frame, metres."""
    length = float(n - 1) * d_corr_m
    d = d_corr_m
    k = 16
    ang = [2.0 * math.pi * i / k for i in range(k)]
    out = []
    for _ in range(cells):
        cx = float(rng.uniform(-1.0, 1.0)) * d
        cy = float(rng.uniform(1.5, float(n - 1) - 1.5)) * d
        r = float(rng.uniform(0.4, 1.4)) * d
        out.append({"x": [cx + r * math.cos(t) for t in ang], "y": [cy + r * math.sin(t) for t in ang]})
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, length], "forecasts": [out],
            "params": {"d_corr_m": d_corr_m, "zeta_c": zeta_c, "obstacle_test": obstacle_test}}


def problem_of(doc: dict[str, Any], spec: PlannerSpec = DEFAULT_SPEC) -> Problem:
    return core_problem_of(doc, spec)


def obs_size(cfg: DqlConfig) -> int:
    return local_size(cfg.n_cols, cfg.half) if cfg.obs == "local" else cfg.n_cols * cfg.n


def make_env(cfg: DqlConfig, p: Problem) -> GridEnv:
    return LocalGridEnv(p, cfg.n_cols, cfg.half) if cfg.obs == "local" else GridEnv(p, cfg.n_cols)


def training_scenario(rng: np.random.Generator, cfg: DqlConfig) -> dict[str, Any]:
    """One training iteration's scenario: the thesis's (global), or a random side and cell count (local)."""
    if cfg.obs != "local":
        return random_scenario(rng, cfg.n, cfg.obstacle_test, cfg.zeta_c)
    sides = cfg.n_train or (cfg.n,)
    n = int(sides[int(rng.integers(len(sides)))])
    cells = int(rng.integers(1, cfg.max_cells + 1))
    return random_scenario(rng, n, cfg.obstacle_test, cfg.zeta_c, cells=max(1, cells * n // 7 if n > 7 else cells))


# ---------------------------------------------------------------- training

LOCAL_CONFIG = DqlConfig(obs="local", n=7, n_train=(7, 11, 15, 21), hidden=(128, 64), iterations=2500, seed=0,
                        max_cells=2)


@dataclass
class TrainLog:
    moves: list[int] = field(default_factory=list)
    batch_q: list[float] = field(default_factory=list)      # mean max Q over the batch
    batch_error: list[float] = field(default_factory=list)
    mean_reward: list[float] = field(default_factory=list)  # per move, over the last log_every moves
    episode_reward: list[float] = field(default_factory=list)


@dataclass
class Policy:
    net: QNetwork
    config: DqlConfig

    def q(self, obs: np.ndarray) -> np.ndarray:
        """Q values in reward units."""
        return self.net.predict(obs) * np.float32(self.config.q_scale)

    def save(self, path: str | Path) -> None:
        meta = json.dumps(asdict(self.config))
        np.savez_compressed(path, meta=np.array(meta), **self.net.weights())

    @staticmethod
    def load(path: str | Path) -> "Policy":
        with np.load(path) as z:
            meta = json.loads(str(z["meta"]))
            meta["hidden"] = tuple(meta["hidden"])
            meta["n_train"] = tuple(meta.get("n_train", ()))
            cfg = DqlConfig(**meta)
            sizes = (obs_size(cfg),) + cfg.hidden + (len(ACTIONS),)
            net = QNetwork(sizes)
            net.W = [z[f"W{i}"].astype(np.float32) for i in range(len(sizes) - 1)]
            net.b = [z[f"b{i}"].astype(np.float32) for i in range(len(sizes) - 1)]
        return Policy(net, cfg)


def train(cfg: DqlConfig, progress: Callable[[int, TrainLog], None] | None = None) -> tuple[Policy, TrainLog]:
    """Alg. 22: DQL with experience replay; reproducible from cfg.seed (one BLAS thread)."""
    with threadpool_limits(1, user_api="blas"):
        return _train(cfg.validated(), progress)


def _train(cfg: DqlConfig, progress: Callable[[int, TrainLog], None] | None) -> tuple[Policy, TrainLog]:
    rng = np.random.default_rng(cfg.seed)
    n_in = obs_size(cfg)
    net = QNetwork((n_in,) + cfg.hidden + (len(ACTIONS),), rng, cfg.lr)
    frozen = net.copy() if cfg.target_sync else net
    cap = cfg.memory
    mem_s = np.zeros((cap, n_in), dtype=np.float32)
    mem_s2 = np.zeros((cap, n_in), dtype=np.float32)
    mem_a = np.zeros(cap, dtype=np.int64)
    mem_r = np.zeros(cap, dtype=np.float32)
    mem_done = np.zeros(cap, dtype=bool)
    size = head = 0
    log = TrainLog()
    moves = 0
    window = 0.0
    loss = qmean = math.nan
    for it in range(cfg.iterations):
        eps = max(EPS_END, 1.0 - (1.0 - EPS_END) * it / (cfg.eps_decay * cfg.iterations))
        env = make_env(cfg, problem_of(training_scenario(rng, cfg)))
        s, _ = env.reset()
        total = 0.0
        done = False
        while not done:
            if rng.random() < eps:
                a = int(rng.integers(len(ACTIONS)))
            else:
                a = int(np.argmax(net.predict(s)))
            s2, r, done, _, _ = env.step(a)
            mem_s[head], mem_a[head], mem_r[head], mem_s2[head], mem_done[head] = s, a, r / cfg.q_scale, s2, done
            head = (head + 1) % cap
            size = min(size + 1, cap)
            total += r
            window += r
            moves += 1
            if size > cfg.batch:
                idx = rng.integers(size, size=cfg.batch)
                q_next = frozen.predict(mem_s2[idx]).max(axis=1)
                target = mem_r[idx] + np.where(mem_done[idx], 0.0, cfg.gamma * q_next)
                loss, qmean = net.train_batch(mem_s[idx], mem_a[idx], target)
                loss, qmean = loss * cfg.q_scale ** 2, qmean * cfg.q_scale     # reward units
            if cfg.target_sync and moves % cfg.target_sync == 0:
                frozen = net.copy()
            if moves % cfg.log_every == 0:
                log.moves.append(moves)
                log.batch_q.append(qmean)
                log.batch_error.append(loss)
                log.mean_reward.append(window / cfg.log_every)
                window = 0.0
            s = s2
        log.episode_reward.append(total)
        if progress is not None:
            progress(it + 1, log)
    return Policy(net, cfg), log


# ---------------------------------------------------------------- the agent

@dataclass(frozen=True)
class Rollout:
    nodes: tuple[tuple[int, int], ...]
    masked_moves: int          # moves where the unmasked argmax would have left the grid


def rollout(policy: Policy, p: Problem) -> Rollout:
    """Alg. 23 with the masked argmax: the greedy path from the active node to the target."""
    if policy.config.obs != "local" and p.n != policy.config.n:
        raise WxaError("unsupported", "grid.n", f"the DQL policy was trained on a {policy.config.n}x{policy.config.n} grid; "
                       f"this leg gives n = {p.n} (n = {policy.config.n} needs a leg longer than "
                       f"{(policy.config.n - 3) * p.params.d_corr_m / 1000.0:.2f} km and at most "
                       f"{(policy.config.n - 1) * p.params.d_corr_m / 1000.0:.2f} km)")
    env = make_env(policy.config, p)
    s, _ = env.reset()
    nodes = [(env.col, env.row)]
    masked = 0
    while not env.at_target():
        q = policy.q(s)
        ok = env.valid_actions()
        if not ok[int(np.argmax(q))]:
            masked += 1
        a = int(np.argmax(np.where(ok, q, -np.inf)))
        s, _, _, _, _ = env.step(a)
        nodes.append((env.col, env.row))
    return Rollout(tuple(nodes), masked)


@lru_cache(maxsize=4)
def load_policy(path: str = str(DEFAULT_POLICY)) -> Policy:
    if not Path(path).exists():
        raise FileNotFoundError(f"policy: {path} not found (make one with `wxavoid train-dql --out {path}`)")
    return Policy.load(path)


def plan_problem(p: Problem, *, policy: Policy | None = None) -> dict[str, Any]:
    """The planner-registry entry: the shipped policy's greedy path. The agent
    sees the first weather set only (Table 3: no moving weather); the path is
    costed against every forecast, as A* would cost it."""
    if policy is None:        # the thesis's 7x7 policy on its grid, the egocentric one elsewhere
        policy = load_policy() if p.n == load_policy().config.n else load_policy(str(LOCAL_POLICY))
    pol = policy
    ro = rollout(pol, static_weather(p))
    return grid_result(p, ro.nodes, len(ro.nodes) - 1, "dql")


# ---------------------------------------------------------------- evaluation

@dataclass(frozen=True)
class Evaluation:
    scenarios: int
    eligible: int              # A* finds a weather-free path
    success: int               # ... and so does the agent
    masked_moves: int
    astar_equal_cost: int      # agent path costs what A*'s optimum costs
    cost_ratio: float          # mean agent cost / A* cost over the successes

    @property
    def success_rate(self) -> float:
        return self.success / self.eligible if self.eligible else math.nan


def _score(paths: list[tuple[Any, Any, dict[str, Any]]], n_scenarios: int, masked: int) -> Evaluation:
    """Evaluation of (problem, A* plan, agent result) triples: success where A* avoids weather,
    equal-cost count, mean cost ratio over the successes."""
    eligible = success = equal = 0
    ratios = []
    for _, ref, res in paths:
        if not ref.through_weather:
            eligible += 1
            success += not res["through_weather"]
            if not res["through_weather"]:
                ratios.append(res["cost"] / ref.cost)
        equal += math.isclose(res["cost"], ref.cost, rel_tol=1e-9)
    return Evaluation(n_scenarios, eligible, success, masked, equal, float(np.mean(ratios)) if ratios else math.nan)


def evaluate(policy: Policy, n_scenarios: int = 500, seed: int = 10_000,
             obstacle_test: str | None = None, n: int | None = None, cells: int = 1,
             progress: Callable[[], None] | None = None) -> Evaluation:
    """Success rate on held-out random scenarios of grid side `n` (default the policy's)
    with `cells` cells (a seed stream separate from training's: `seed` is mixed with a tag
    the trainer never uses); `progress()` after each scenario."""
    side = n if n is not None else policy.config.n
    rng = np.random.default_rng([seed, 0x5EED])
    test = obstacle_test or policy.config.obstacle_test
    masked = 0
    paths = []
    with threadpool_limits(1, user_api="blas"):
        for _ in range(n_scenarios):
            p = problem_of(random_scenario(rng, side, test, policy.config.zeta_c, cells=cells))
            ro = rollout(policy, p)
            masked += ro.masked_moves
            paths.append((p, astar(p), grid_result(p, ro.nodes, 0, "dql")))
            if progress is not None:
                progress()
    return _score(paths, n_scenarios, masked)


def random_policy_evaluation(n: int, n_scenarios: int, seed: int, obstacle_test: str = "node",
                             zeta_c: float = 0.5, progress: Callable[[], None] | None = None) -> Evaluation:
    """The same measure for a uniformly random (masked) agent: the baseline; `progress()` after each scenario."""
    rng = np.random.default_rng([seed, 0x5EED])
    pick = np.random.default_rng([seed, 0xBAD])
    paths = []
    for _ in range(n_scenarios):
        p = problem_of(random_scenario(rng, n, obstacle_test, zeta_c))
        env = GridEnv(p)
        env.reset()
        nodes = [(env.col, env.row)]
        while not env.at_target():
            ok = np.flatnonzero(env.valid_actions())
            env.step(int(pick.choice(ok)))
            nodes.append((env.col, env.row))
        paths.append((p, astar(p), grid_result(p, nodes, 0, "dql")))
        if progress is not None:
            progress()
    return _score(paths, n_scenarios, 0)