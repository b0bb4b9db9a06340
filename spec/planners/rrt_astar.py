"""RRT-A* (thesis §3.3, Alg. 14) with the decisions of docs/design.md and errata fixed.

Determinism (§3.3.1 "deterministic sampling"): there is no random number
anywhere, so there is no seed to set (SEED = None, stated for the record).
The three samples of an expansion are the fixed offsets SAMPLE_OFFSETS in
that order, OPEN breaks ties of f first-in first-out (an insertion counter),
and NodeList.near returns indices in insertion order; the same problem
therefore yields the same NodeList, the same expansions and the same path
on every run and machine (positions are whole numbers of d, exact in floating
point). `tests/planners/test_rrt_astar.py` checks that two runs agree node for
node.

No grid is kept. From the node u_i taken off OPEN (smallest f = g + h, ties
first-in first-out), three nodes are sampled deterministically at 0, -d, +d
lateral and +d along track (§3.3.1; the leg frame already holds the rotation
by theta_x - pi/2). A NodeList with a spatial hash detects duplicates: two
nodes are the same when they lie within DUP_TOL * d of each other. A new node
u_j takes as parent the cheapest node w of OPEN within beta_rad * d,
beta_rad = (1 + epsilon) * sqrt(2), from which w -> u_j is a standard forward
move (0 deg or +-45 deg, docs/design.md, Grid and moves: lateral and backward neighbours inside the
radius are not moves). Twist: the angle between a = u_j - w and
b = w - parent(w) (or previous -> active for the first move), cost sin(theta/2).
Time cost: t(u_j) = min over parents of t(w) + dT, kept as a whole number of
dT; the forecast is min(t/dT, F) (Alg. 12). Edge cost as in A* (docs/design.md, Cost).

Positions are kept in units of d, so a node's coordinates are small whole
numbers, exact in floating point, and its metre coordinates equal A*'s node
coordinates bit for bit; the tolerance guards the duplicate test all the same.

Errata fixed:
- Alg. 14 skips a sampled node already in the NodeList. A node first met from
  a parent that is not yet expanded then keeps that parent's stale cost, and
  the search misses optima even with zeta_t = 0. Here a duplicate still in
  OPEN is relaxed through u_i, as A* relaxes a neighbour.
- The thesis's twist cost sin(theta_twist * pi/8) with theta in radians is
  replaced by sin(theta/2) (docs/design.md, Cost); they agree on the grid's 45 deg steps
  when theta is counted in steps of 45 deg.
- Samples are kept on the leg's square and in the target cone (the region
  from which forward moves reach the target), as A*'s successors are; so the
  search always ends at the target and never returns no path.

The search state is the node alone (one parent per node), so with zeta_t > 0
the result can cost more than A*'s (node, heading) optimum; the reported cost
is that of the returned path, evaluated as A* would (wxavoid.spec.planners.pathcost)."""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Any

from wxavoid.spec.core.astar import edge_cost, twist, weather_between
from wxavoid.spec.planners.pathcost import grid_path_cost, grid_result
from wxavoid.spec.core.problem import Problem, in_target_cone

SEED = None                      # no random numbers: the sampling is deterministic (see the docstring)
DUP_TOL = 1.0e-6                 # duplicate-node tolerance, units of d
SAMPLE_OFFSETS = (0.0, -1.0, 1.0)  # lateral offsets of the three samples (nodes 1, 2, 3 of §3.3.1)
UNSET_STEPS = 2 ** 62              # a new node's time cost before its first parent ("infinity")


@dataclass
class Node:
    x: float                     # leg frame, units of d (lateral)
    y: float                     # leg frame, units of d (along track)
    g: float = math.inf
    h: float = 0.0
    k: int = 0                   # time cost in steps of dT (UNSET_STEPS while unset)
    parent: int = -1
    open: bool = True


class NodeList:
    """Sampled nodes with a spatial hash (buckets of size d) for duplicates and neighbourhoods."""

    def __init__(self) -> None:
        self.nodes: list[Node] = []
        self._buckets: dict[tuple[int, int], list[int]] = {}

    @staticmethod
    def _key(x: float, y: float) -> tuple[int, int]:
        return (math.floor(x + 0.5), math.floor(y + 0.5))

    def add(self, node: Node) -> int:
        i = len(self.nodes)
        self.nodes.append(node)
        self._buckets.setdefault(self._key(node.x, node.y), []).append(i)
        return i

    def near(self, x: float, y: float, radius: float) -> list[int]:
        """Indices of the nodes within `radius` (units of d) of (x, y), in insertion order."""
        kx, ky = self._key(x, y)
        reach = int(math.ceil(radius)) + 1
        out: list[int] = []
        for bx in range(kx - reach, kx + reach + 1):
            for by in range(ky - reach, ky + reach + 1):
                for i in self._buckets.get((bx, by), ()):
                    n = self.nodes[i]
                    if math.hypot(n.x - x, n.y - y) <= radius:
                        out.append(i)
        out.sort()
        return out

    def find(self, x: float, y: float) -> int:
        """Index of a node within DUP_TOL of (x, y), or -1."""
        for i in self.near(x, y, DUP_TOL):
            return i
        return -1


@dataclass(frozen=True)
class RrtPlan:
    nodes: tuple[tuple[int, int], ...]   # (col, row) from active to target
    cost: float                          # the returned path's cost (docs/design.md, Cost)
    g_target: float                      # the search's g at the target
    through_weather: bool
    expanded: int                        # nodes closed
    sampled: int                         # NodeList size


def beta_rad(p: Problem) -> float:
    return (1.0 + p.params.epsilon) * math.sqrt(2.0)


def _in_region(p: Problem, x: float, y: float) -> bool:
    """On the leg's square and inside the target cone (units of d)."""
    return in_target_cone(p.n, x, y, DUP_TOL)


def _is_forward_move(w: Node, u: Node) -> bool:
    dx, dy = u.x - w.x, u.y - w.y
    return abs(dy - 1.0) <= DUP_TOL and min(abs(dx), abs(dx - 1.0), abs(dx + 1.0)) <= DUP_TOL


def _twist(p: Problem, nl: NodeList, w: Node, u: Node) -> float:
    """sin(theta/2), theta the angle between b = w - parent(w) and a = u - w."""
    ax, ay = u.x - w.x, u.y - w.y
    if w.parent >= 0:
        par = nl.nodes[w.parent]
        bx, by = w.x - par.x, w.y - par.y
    elif p.vh is not None:
        bx, by = p.vh
    else:
        return 0.0
    return twist(bx, by, ax, ay)


def _weather(p: Problem, k: int, w: Node, u: Node) -> bool:
    """Weather of forecast min(k, F) on the move w -> u (obstacle test as in A*)."""
    return weather_between(p, k, w.x * p.d, w.y * p.d, u.x * p.d, u.y * p.d)


def _edge_cost(p: Problem, nl: NodeList, w: Node, u: Node, k: int) -> float:
    length = math.hypot(u.x - w.x, u.y - w.y) * p.d
    return edge_cost(p, _weather(p, k, w, u), u.x * p.d, u.y * p.d, _twist(p, nl, w, u), length)


def _relax(p: Problem, nl: NodeList, wi: int, ui: int) -> bool:
    """Offer w as u's parent; True when u's g fell."""
    w, u = nl.nodes[wi], nl.nodes[ui]
    u.k = min(u.k, w.k + 1)                         # time cost, in dT
    cost = w.g + _edge_cost(p, nl, w, u, u.k)
    if cost < u.g:
        u.g, u.parent = cost, wi
        return True
    return False


def search(p: Problem, max_iter: int | None = None, relax_duplicates: bool = True) -> RrtPlan:
    """RRT-A* from the active node to the target. `relax_duplicates=False` is
    Alg. 14 as printed (duplicates skipped), kept to measure that erratum."""
    tx, ty = 0.0, float(p.n - 1)
    radius = beta_rad(p)
    nl = NodeList()
    x0, y0 = float(p.row0 - p.mid), float(p.col0)

    def h(x: float, y: float) -> float:
        return math.hypot(x - tx, y - ty) * p.d

    start = nl.add(Node(x0, y0, g=0.0, h=h(x0, y0), k=0))
    heap: list[tuple[float, int, int]] = [(nl.nodes[start].h, 0, start)]
    seq = 1
    expanded = 0
    goal = -1
    n_iter = max_iter if max_iter is not None else p.n * p.n + 1   # more than the cone's node count
    for _ in range(n_iter):
        if not heap:
            break
        f, _, ui = heapq.heappop(heap)
        u = nl.nodes[ui]
        if not u.open or f > u.g + u.h:
            continue                                # closed, or an outdated entry
        if abs(u.x - tx) <= DUP_TOL and abs(u.y - ty) <= DUP_TOL:
            goal = ui
            break
        for dx in SAMPLE_OFFSETS:
            sx, sy = u.x + dx, u.y + 1.0
            if not _in_region(p, sx, sy):
                continue
            j = nl.find(sx, sy)
            if j < 0:
                cand = Node(sx, sy, h=h(sx, sy), k=UNSET_STEPS)
                neigh = [wi for wi in nl.near(sx, sy, radius) if nl.nodes[wi].open]
                j = nl.add(cand)
                for wi in neigh:
                    if _is_forward_move(nl.nodes[wi], cand):
                        _relax(p, nl, wi, j)
                heapq.heappush(heap, (cand.g + cand.h, seq, j))
                seq += 1
            elif relax_duplicates and nl.nodes[j].open and _relax(p, nl, ui, j):   # erratum: relax a duplicate in OPEN
                heapq.heappush(heap, (nl.nodes[j].g + nl.nodes[j].h, seq, j))
                seq += 1
        u.open = False
        expanded += 1
    if goal < 0:
        raise AssertionError("RRT-A*: iteration limit or OPEN exhausted before the target")
    chain = [goal]
    while nl.nodes[chain[-1]].parent >= 0:
        chain.append(nl.nodes[chain[-1]].parent)
    chain.reverse()
    nodes = tuple((int(round(nl.nodes[i].y)), int(round(nl.nodes[i].x)) + p.mid) for i in chain)
    cost, through = grid_path_cost(p, nodes)
    return RrtPlan(nodes, cost, nl.nodes[goal].g, through, expanded, len(nl.nodes))


def plan_problem(p: Problem) -> dict[str, Any]:
    """The planner-registry entry: the result dict (format_result shape)."""
    plan = search(p)
    return grid_result(p, plan.nodes, plan.expanded, "rrt-astar")
