"""Non-linear programming planner (thesis §3.4, Alg. 15-18) in the leg frame.

Weather model (eqs. 13-14): each cell of a weather set is a bivariate-Gaussian
"mountain" DF_i(x) = exp(-1/2 (x - mu_i)' S_i^-1 (x - mu_i)) with mu_i, S_i the
mean and sample covariance (1/(N-1)) of its vertices; cells below A_Wmin are
ignored. Objective (Alg. 15): obj(x) = (zeta_c d_pl + ||target - x||) / L *
(1 + sum_i DF_i(x))^2, d_pl = |x_lat| the distance from the source-target line.

One planning step builds three extended paths j = A, B, C (first move 0 deg,
+45 deg, -45 deg) of up to N_ext + 1 nodes, each node x_i the solution of one
small NLP from x_{i-1}:
- heading (eq. 19): ||x - target|| - ||x_{i-1} - target|| <= 0, every node;
- first node, standardized (eqs. 15-17): atan2 inclination of x - x_0 equals
  theta_x + {0, +pi/4, -pi/4} and ||x - x_0|| = d, sqrt(2) d, sqrt(2) d;
- extended nodes, and the first node when unstandardized (eq. 18):
  d <= ||x - x_{i-1}|| <= sqrt(2) d.
Initial guess (Fig. 42): x_{i-1} + v^j d with v^j the track direction turned by
0, +45 deg, -45 deg for the three paths. Node i (1-based) of a step taken s
moves after the original active node is judged against forecast min(s + i, F)
(Alg. 16 with the indexing of docs/design.md, Time and forecasts). Path value (eq. 20): the trapezoidal
integral of obj along the path, times the twist weight: W for a first move that
turns by 90 deg or more from the incoming move (the "maximum twist" of Fig. 41;
with a straight incoming move no candidate reaches it and all weigh 1), else 1.
The path with the smallest value gives the planned waypoint; `plan_problem`
repeats steps (receding horizon, as the thesis's waypoint-control loop does)
until the target, which gives the end-to-end path.

Solver: scipy's 'trust-constr', whose 'tr_interior_point' branch is a barrier
(interior-point) SQP method like the thesis's fmincon interior-point (Alg. 17);
'slsqp' is offered as a faster alternative. Gradients are analytic, Hessians
BFGS. Choices the thesis leaves open, stated here:
- coordinates are scaled to units of d for conditioning;
- |x_lat| in the objective is smoothed to sqrt(x_lat^2 + DPL_SMOOTH^2) so the
  gradient exists on the track line (DPL_SMOOTH = 1e-3 d);
- Alg. 18's "||x_{i-1} - target|| < eps then x_i = target" uses eps = sqrt(2) d
  (the target is within one longest step; a shorter eps is infeasible with
  eq. 18's minimum step) for extended and unstandardized nodes;
- standardized first moves are grid moves, offered only when they stay on the
  leg's square and in the target cone (as A*'s successors), so the path ends at
  the target; the solver's first node is snapped to its grid node, after
  checking that it satisfies eqs. 15-17 to SNAP_TOL (else the exact point, the
  unique feasible one, is used and counted in `NlpStats.snap_misses`);
- the unstandardized loop is capped at 4 n steps (then the target is joined
  directly, counted in `NlpStats.capped`);
- the Gaussian "mountains" are soft (DF is about e^-1 at a cell's edge), so an
  extended path whose moves meet weather (judged as A* judges a move) has its
  value multiplied by W, as A*'s edge cost is; and an initial guess exactly on
  a mountain's axis (a cell centred on the track) is moved SYM_BREAK to the
  left, since its lateral gradient is zero there. Without both, a cell centred
  on the track was flown through when zeta_c > 0 (the known bug);
- `progress(steps_done, steps_max)` (optional) is called after every planning
  step, so a caller can show progress on solves that take seconds."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np
from scipy.optimize import NonlinearConstraint, minimize

from wxavoid.spec.core.cells import Cell
from wxavoid.spec.planners.pathcost import grid_result, polyline_hits, polyline_result
from wxavoid.spec.core.problem import Problem, in_target_cone

SQRT2 = math.sqrt(2.0)
DPL_SMOOTH = 1.0e-3      # units of d
SNAP_TOL = 1.0e-4        # units of d: solver first node vs its grid node
SYM_BREAK = 1.0e-3       # units of d: a guess on a mountain's axis is moved this far off it
SOLVERS = ("trust-constr", "slsqp")
TURNS = (0.0, math.pi / 4.0, -math.pi / 4.0)       # paths A, B, C: first move vs theta_x (CCW)
ROW_STEP = (0, -1, 1)                               # the same moves as row changes (+45 deg = left)


@dataclass(frozen=True)
class NlpOptions:
    n_ext: int = 5
    standardized: bool = True
    solver: str = "trust-constr"
    tol: float = 1.0e-8
    max_iter: int = 200

    def validated(self) -> "NlpOptions":
        if isinstance(self.n_ext, bool) or not isinstance(self.n_ext, int) or not 0 <= self.n_ext <= 50:
            raise ValueError(f"n_ext: {self.n_ext!r} outside [0, 50] (integer)")
        if self.solver not in SOLVERS:
            raise ValueError(f"solver: {self.solver!r} not one of {SOLVERS}")
        if not (isinstance(self.tol, float) and 0.0 < self.tol < 1.0):
            raise ValueError(f"tol: {self.tol!r} outside (0, 1)")
        if isinstance(self.max_iter, bool) or not isinstance(self.max_iter, int) or self.max_iter < 1:
            raise ValueError(f"max_iter: {self.max_iter!r} must be a positive integer")
        return self


@dataclass
class NlpStats:
    solves: int = 0
    snap_misses: int = 0
    capped: int = 0
    infeasible: int = 0            # solves whose result breaks a constraint by more than 1e-6 d


SIGMA_MIN = 0.05                 # units of d: the narrowest weather "mountain" (needle cells)


@dataclass(frozen=True)
class Mountains:
    """Gaussian parameters of one weather set, units of d."""

    mu: np.ndarray               # (m, 2)
    icov: np.ndarray             # (m, 2, 2) inverse covariances

    @staticmethod
    def of(cells: Sequence[Cell], a_wmin: float, d: float) -> "Mountains":
        mus, icovs = [], []
        for c in cells:
            if c.area < a_wmin:
                continue
            pts = np.column_stack([np.asarray(c.xs), np.asarray(c.ys)]) / d
            mu = pts.mean(axis=0)
            dev = pts - mu
            cov = dev.T @ dev / float(len(pts) - 1)          # eq. 14
            # a needle-thin cell has a (nearly) singular covariance: floor its spread at
            # SIGMA_MIN (units of d) in every direction; ordinary cells are unchanged
            w, v = np.linalg.eigh(cov)
            w = np.maximum(w, SIGMA_MIN * SIGMA_MIN)
            mus.append(mu)
            icovs.append((v / w) @ v.T)
        if not mus:
            return Mountains(np.zeros((0, 2)), np.zeros((0, 2, 2)))
        return Mountains(np.array(mus), np.array(icovs))

    def value_grad(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        """f = sum_i DF_i(x) and its gradient."""
        if len(self.mu) == 0:
            return 0.0, np.zeros(2)
        dev = x - self.mu                                    # (m, 2)
        sd = np.einsum("mij,mj->mi", self.icov, dev)         # S^-1 (x - mu)
        e = np.exp(-0.5 * np.einsum("mi,mi->m", dev, sd))
        return float(e.sum()), -(e[:, None] * sd).sum(axis=0)


@dataclass(frozen=True)
class Objective:
    """Alg. 15 in units of d; target at (0, L)."""

    length: float                # L / d
    zeta_c: float
    mountains: Mountains

    def __call__(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        lat = math.sqrt(x[0] * x[0] + DPL_SMOOTH * DPL_SMOOTH) - DPL_SMOOTH
        tx, ty = -x[0], self.length - x[1]
        dist = math.hypot(tx, ty)
        a = (self.zeta_c * lat + dist) / self.length
        grad_a = np.array([self.zeta_c * x[0] / (lat + DPL_SMOOTH), 0.0])
        if dist > 0.0:
            grad_a = grad_a + np.array([-tx, -ty]) / dist
        grad_a = grad_a / self.length
        f, grad_f = self.mountains.value_grad(x)
        b = (1.0 + f) ** 2
        return a * b, grad_a * b + a * 2.0 * (1.0 + f) * grad_f


def _norm_and_grad(v: np.ndarray) -> tuple[float, np.ndarray]:
    r = math.hypot(v[0], v[1])
    return r, (v / r if r > 0.0 else np.zeros(2))


def _constraints(prev: np.ndarray, target: np.ndarray, first_turn: float | None) -> tuple[Any, ...]:
    """Constraints for one node: first_turn None -> eq. 18, else eqs. 15-17 for that turn."""
    r_prev_t = math.hypot(*(prev - target))

    def heading(x: np.ndarray) -> np.ndarray:
        return np.array([math.hypot(*(x - target)) - r_prev_t])

    def heading_jac(x: np.ndarray) -> np.ndarray:
        return _norm_and_grad(x - target)[1][None, :]

    cons = [NonlinearConstraint(heading, -np.inf, 0.0, jac=heading_jac)]
    if first_turn is None:
        def sep(x: np.ndarray) -> np.ndarray:
            return np.array([math.hypot(*(x - prev))])

        def sep_jac(x: np.ndarray) -> np.ndarray:
            return _norm_and_grad(x - prev)[1][None, :]

        cons.append(NonlinearConstraint(sep, 1.0, SQRT2, jac=sep_jac))
    else:
        theta_j = math.pi / 2.0 + first_turn          # theta_x = pi/2 in the leg frame
        length = 1.0 if first_turn == 0.0 else SQRT2

        def eq(x: np.ndarray) -> np.ndarray:
            v = x - prev
            ang = math.atan2(v[1], v[0]) - theta_j
            ang = (ang + math.pi) % (2.0 * math.pi) - math.pi
            return np.array([ang, math.hypot(v[0], v[1]) - length])

        def eq_jac(x: np.ndarray) -> np.ndarray:
            v = x - prev
            r2 = v[0] * v[0] + v[1] * v[1]
            r = math.sqrt(r2)
            return np.array([[-v[1] / r2, v[0] / r2], [v[0] / r, v[1] / r]])

        cons.append(NonlinearConstraint(eq, 0.0, 0.0, jac=eq_jac))
    return tuple(cons)


def _violation(cons: Sequence[NonlinearConstraint], x: np.ndarray) -> float:
    worst = 0.0
    for c in cons:
        v = c.fun(x)
        worst = max(worst, float(np.max(np.maximum(c.lb - v, v - c.ub))))
    return worst


def _to_slsqp(cons: Sequence[NonlinearConstraint]) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []
    for c in cons:
        if np.all(c.lb == c.ub):
            out.append({"type": "eq", "fun": c.fun, "jac": c.jac})
            continue
        if np.all(np.isfinite(c.ub)):
            out.append({"type": "ineq", "fun": (lambda x, c=c: c.ub - c.fun(x)), "jac": (lambda x, c=c: -c.jac(x))})
        if np.all(np.isfinite(c.lb)):
            out.append({"type": "ineq", "fun": (lambda x, c=c: c.fun(x) - c.lb), "jac": c.jac})
    return out


def solve_node(obj: Objective, prev: np.ndarray, guess: np.ndarray, target: np.ndarray,
               first_turn: float | None, opts: NlpOptions, stats: NlpStats) -> np.ndarray:
    """One node's NLP (§3.4.7) from the informed initial guess."""
    cons = _constraints(prev, target, first_turn)
    stats.solves += 1
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if opts.solver == "trust-constr":
            res = minimize(obj, guess, jac=True, method="trust-constr", constraints=cons,
                           options={"gtol": opts.tol, "xtol": opts.tol, "maxiter": opts.max_iter})
        else:
            res = minimize(obj, guess, jac=True, method="SLSQP", constraints=_to_slsqp(cons),
                           options={"ftol": opts.tol, "maxiter": opts.max_iter})
    x = np.asarray(res.x, dtype=float)
    if _violation(cons, x) > 1.0e-6:
        stats.infeasible += 1
    return x


@dataclass(frozen=True)
class ExtendedPath:
    turn: float                  # first-move turn vs theta_x, rad
    nodes: tuple[tuple[float, float], ...]   # x_0 = active ... , units of d
    value: float                 # eq. 20 times the twist weight
    first_solved: tuple[float, float]        # the solver's first node, before any snapping


@dataclass(frozen=True)
class Step:
    paths: tuple[ExtendedPath, ...]
    best: int                    # index into paths


def _turn_angle(inc: np.ndarray | None, move: np.ndarray) -> float:
    if inc is None:
        return 0.0
    c = float(inc @ move) / (math.hypot(*inc) * math.hypot(*move))
    return math.acos(min(1.0, max(-1.0, c)))


def _first_moves(p: Problem, pos: np.ndarray) -> list[int]:
    """Paths whose standardized first move stays on the square and in the target cone."""
    out = []
    for j, dr in enumerate(ROW_STEP):
        if in_target_cone(p.n, float(pos[0] + dr), float(pos[1] + 1.0), 1e-9):
            out.append(j)
    return out


def forecast_index(steps_done: int, i: int, n_forecasts: int) -> int:
    """Alg. 16: node i (1-based; 0 = the active node) of a step taken after
    `steps_done` committed moves uses forecast min(steps_done + i, F), 1-based."""
    return min(max(steps_done + i, 1), n_forecasts)


def _meets_weather(p: Problem, nodes: Sequence[np.ndarray], steps_done: int, n_forecasts: int) -> bool:
    """Does a move of the extended path meet weather (the forecast of its end node, obstacle test of
    the problem) or the radar shadow? The Gaussian "mountains" are soft: inside a cell, near its
    edge, DF is only about e^-1, so eq. 20 alone can prefer crossing a cell to a detour when zeta_c
    is large. The path value carries W for that, as A*'s edge cost does (docs/design.md, Cost)."""
    for i in range(1, len(nodes)):
        a, b = nodes[i - 1] * p.d, nodes[i] * p.d
        if polyline_hits(p, forecast_index(steps_done, i, n_forecasts), float(a[0]), float(a[1]),
                         float(b[0]), float(b[1])):
            return True
    return False


def _unpin(guess: np.ndarray, mountains: Mountains) -> np.ndarray:
    """A guess on a mountain's axis of symmetry (a cell centred exactly on the track, seen along
    the track) has a zero lateral gradient: the solver would stay on the ridge and fly through the
    cell. Move such a guess SYM_BREAK (units of d) to the left (+x) so that it slides off."""
    for mu in mountains.mu:
        if abs(float(guess[0] - mu[0])) < SYM_BREAK:
            return guess + np.array([SYM_BREAK, 0.0])
    return guess


def plan_step(p: Problem, pos: np.ndarray, inc: np.ndarray | None, steps_done: int,
              mountains: Sequence[Mountains], opts: NlpOptions, stats: NlpStats) -> Step:
    """Alg. 18 from `pos` (units of d): three extended paths, the best by eq. 20."""
    target = np.array([0.0, float(p.n - 1)])
    length = float(p.n - 1)
    w = p.params.w_obstacle
    n_f = len(mountains)

    def objective(i: int) -> Objective:
        return Objective(length, p.params.zeta_c, mountains[forecast_index(steps_done, i, n_f) - 1])

    candidates = _first_moves(p, pos) if opts.standardized else [0, 1, 2]
    paths = []
    for j in candidates:
        turn = TURNS[j]
        v = np.array([-math.sin(turn), math.cos(turn)])      # track direction turned CCW by `turn`
        nodes = [pos.copy()]
        raw = None
        for i in range(1, opts.n_ext + 2):
            prev = nodes[-1]
            first = i == 1
            if first and opts.standardized:
                x = solve_node(objective(i), prev, prev + v, target, turn, opts, stats)
                raw = x
                exact = prev + v * (1.0 if turn == 0.0 else SQRT2)
                exact = np.round(exact)                        # a grid node: whole units of d
                if np.max(np.abs(x - exact)) > SNAP_TOL:
                    stats.snap_misses += 1
                x = exact
            elif math.hypot(*(prev - target)) <= SQRT2 + 1e-9:
                x = target.copy()
            else:
                obj_i = objective(i)
                x = solve_node(obj_i, prev, _unpin(prev + v, obj_i.mountains), target, None, opts, stats)
            nodes.append(x)
            if raw is None:
                raw = x
            if math.hypot(*(x - target)) <= 1e-9:
                break
        value = 0.0
        for i in range(len(nodes) - 1):
            value += 0.5 * (objective(i)(nodes[i])[0] + objective(i + 1)(nodes[i + 1])[0]) \
                * math.hypot(*(nodes[i + 1] - nodes[i]))
        weight = w if _turn_angle(inc, nodes[1] - nodes[0]) >= math.pi / 2.0 - 1e-9 else 1.0
        if _meets_weather(p, nodes, steps_done, n_f):
            weight *= w
        paths.append(ExtendedPath(turn, tuple((float(a), float(b)) for a, b in nodes), value * weight,
                                  (float(raw[0]), float(raw[1]))))
    best = min(range(len(paths)), key=lambda k: (paths[k].value, k))
    return Step(tuple(paths), best)


def mountains_of(p: Problem) -> tuple[Mountains, ...]:
    return tuple(Mountains.of(ws, p.params.a_wmin_m2, p.d) for ws in p.forecasts)


@dataclass(frozen=True)
class NlpPlan:
    points: tuple[tuple[float, float], ...]   # leg frame, m, active ... target
    nodes: tuple[tuple[int, int], ...] | None  # grid nodes (standardized mode)
    steps: tuple[Step, ...]
    stats: NlpStats


def search(p: Problem, opts: NlpOptions = NlpOptions(),
           progress: Callable[[int, int], None] | None = None) -> NlpPlan:
    """Receding-horizon NLP from the active node to the target; `progress(done, max)` after each step."""
    opts = opts.validated()
    stats = NlpStats()
    mountains = mountains_of(p)
    target = np.array([0.0, float(p.n - 1)])
    pos = np.array([float(p.row0 - p.mid), float(p.col0)])
    inc = np.array(p.vh) / p.d if p.vh is not None else None
    pts = [pos.copy()]
    steps: list[Step] = []
    cap = p.n - 1 - p.col0 if opts.standardized else 4 * p.n
    while math.hypot(*(pos - target)) > 1e-9:
        if len(steps) >= cap:
            stats.capped += 1
            pts.append(target.copy())
            break
        step = plan_step(p, pos, inc, len(steps), mountains, opts, stats)
        steps.append(step)
        if progress is not None:
            progress(len(steps), cap)
        nxt = np.array(step.paths[step.best].nodes[1])
        inc = nxt - pos
        pos = nxt
        pts.append(pos.copy())
    metres = tuple((float(x) * p.d, float(y) * p.d) for x, y in pts)
    nodes = None
    if opts.standardized:
        nodes = tuple((int(round(y)), int(round(x)) + p.mid) for x, y in pts)
    return NlpPlan(metres, nodes, tuple(steps), stats)


def plan_problem(p: Problem, *, opts: NlpOptions = NlpOptions(),
                 progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    """The planner-registry entry (standardized, N_ext = 5 unless told)."""
    plan = search(p, opts, progress)
    if plan.nodes is not None:
        return grid_result(p, plan.nodes, plan.stats.solves, "nlp")
    return polyline_result(p, plan.points, plan.stats.solves, "nlp")
