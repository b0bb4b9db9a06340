"""One plan as every picture and every export shows it, computed once (wxavoid.spec.draw, wxavoid.spec.export).

From the result of `wxavoid.plan` and the scenario it was planned for: each move of the route
with its times after the start and the planner's own weather judgement of it
(wxavoid.spec.core.astar.weather_between against the set in force), the turn points with their times
and heading changes, the weather sets with their valid times, the corridor, and the words of
a title (what was planned, where, when, from which weather)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any, Sequence

import numpy as np

from wxavoid.spec.core.astar import weather_between
from wxavoid.spec.core.constants import RAD2DEG
from wxavoid.spec.core.params import SPECS, PlannerSpec
from wxavoid.spec.core.problem import Problem, problem_of
from wxavoid.spec.core.result import turn_points
from wxavoid.spec.core.timing import set_of_column

Point = tuple[float, float]


@dataclass(frozen=True)
class Move:
    """One straight piece of the route, a -> b (lon, lat degrees; x, y m in the local frame)."""

    a: Point
    b: Point
    column: int          # columns ahead of the active node at b (1 ..)
    set: int             # the weather set in force for it (1-based, WXA-REQ-018)
    t0_s: float          # s after the start (the active node) when it begins
    t1_s: float          # s after the start when it ends
    weather: bool        # the planner's own obstacle test of it (WXA-REQ-015, -016)


@dataclass(frozen=True)
class TurnPoint:
    """A point where the route's heading changes (and its two ends)."""

    index: int
    lon: float
    lat: float
    t_s: float           # s after the start
    turn_deg: float      # heading change here, degrees, + to the right; 0 at the ends


@dataclass(frozen=True)
class WeatherSet:
    """One forecast set as the planner used it, with the times it is valid for (None: not given)."""

    number: int                            # 1-based
    cells: tuple[np.ndarray, ...]          # each (k, 2): lon, lat (or x, y m)
    valid_from: datetime | None
    valid_to: datetime | None
    columns: tuple[int, int] | None        # columns ahead it judges (None: not given)
    name: str = ""                         # what it is when not a forecast set (a run's "weather when passed")

    @property
    def label(self) -> str:
        """How every picture names it: "set 3 valid 18:31–19:12Z", "set 3" without times, or its name."""
        if self.name:
            return self.name
        if self.valid_from is None or self.valid_to is None:
            return f"set {self.number}"
        return f"set {self.number} valid {self.valid_from:%H:%M}–{self.valid_to:%H:%M}Z"


@dataclass(frozen=True)
class PlanView:
    """Everything a map, an HTML page or a route export of one plan shows."""

    frame: str                             # "geo" or "local_m"
    source: Point
    target: Point
    start: datetime | None                 # when the active node is flown (None: times are relative)
    speed_mps: float
    d_corr_m: float
    moves: tuple[Move, ...]
    turn_points: tuple[TurnPoint, ...]
    sets: tuple[WeatherSet, ...]
    corridor: tuple[np.ndarray, np.ndarray]    # the two edges at +-d_corr, each (k, 2)
    through_weather: bool
    clear: bool | None                     # plans from scans: called clear with the clearance (None: not judged)
    planner: str                           # e.g. "A* (C engine), spec default 445bb3c0"
    weather_source: str                    # e.g. "ODIM ORG:247 RATE, scans 18:15, 18:30 UTC"
    grid: str                              # e.g. "35 x 35 nodes at 4.93 km"
    judge: str = "planner's test"          # who marked the moves `weather` (a run: "simulator's count")

    def eta(self, t_s: float) -> datetime | None:
        """The UTC time `t_s` s after the start (None when the plan has no start time)."""
        return None if self.start is None else self.start + timedelta(seconds=t_s)

    def clock(self, t_s: float) -> str:
        """`t_s` as a time of day ("18:39:14Z") or, without a start time, as "T+09:14"."""
        when = self.eta(t_s)
        if when is not None:
            return when.strftime("%H:%M:%SZ")
        m, s = divmod(int(round(t_s)), 60)
        return f"T+{m:02d}:{s:02d}"

    def bbox(self, pad: float = 0.08) -> tuple[float, float, float, float]:
        """Lon/lat box (west, south, east, north) of the corridor and the route, padded by `pad` of
        its larger side (taken in degrees of latitude)."""
        pts = np.vstack([*self.corridor, np.array([self.source, self.target]),
                         np.array([m.a for m in self.moves] + [m.b for m in self.moves]).reshape(-1, 2)])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        cos = max(math.cos(math.radians(0.5 * (lo[1] + hi[1]))), 1e-6)
        side = max((hi[0] - lo[0]) * cos, hi[1] - lo[1], 1e-3)
        return (float(lo[0] - pad * side / cos), float(lo[1] - pad * side),
                float(hi[0] + pad * side / cos), float(hi[1] + pad * side))

    def hhmm(self, t_s: float) -> str:
        """`t_s` as a map labels it: the ETA to the nearest minute ("18:38Z"), or "T+08:00" without
        a start time (the one rounding every picture uses)."""
        when = self.eta(t_s)
        if when is None:
            return self.clock(t_s)
        return f"{when + timedelta(seconds=30):%H:%M}Z"

    @property
    def seconds_in_weather(self) -> float:
        """Time on moves the planner judged to meet weather, s."""
        return float(sum(m.t1_s - m.t0_s for m in self.moves if m.weather))

    def title(self) -> str:
        """What, where and when: the leg, the time, the weather it was planned on, the planner."""
        def pt(p: Point) -> str:
            if self.frame != "geo":
                return f"({p[0] / 1000.0:.1f}, {p[1] / 1000.0:.1f}) km"
            return f"{abs(p[1]):.2f}°{'N' if p[1] >= 0 else 'S'} {abs(p[0]):.2f}°{'E' if p[0] >= 0 else 'W'}"
        when = f", {self.start.strftime('%Y-%m-%d %H:%M')}Z" if self.start is not None else ""
        if self.judge != "planner's test":
            verdict = "in weather as flown" if self.through_weather else "out of weather as flown"
        else:
            verdict = ("through weather" if self.through_weather
                       else "clear" if self.clear else "clear of the sets" if self.clear is None else "near weather")
        return (f"Leg {pt(self.source)} → {pt(self.target)}{when}: {verdict}\n"
                f"{self.weather_source}; {self.planner}; {self.grid}")


def _spec_of(result: dict[str, Any]) -> PlannerSpec:
    name = result.get("provenance", {}).get("spec", "default")
    return SPECS.get(name, SPECS["default"])


def _leg_xy(p: Problem, pt: Sequence[float]) -> Point:
    x, y = (float(pt[0]), float(pt[1]))
    if p.aeqd is not None:
        x, y = p.aeqd.forward(x, y)
    return p.leg.to_leg(x, y)


def _column(p: Problem, y: float) -> int:
    """Columns ahead of the active node of a point `y` m along the leg (the nearest column)."""
    return max(1, int(round(y / p.d)) - p.col0)


def on_grid(nodes: Sequence[Sequence[Any]] | None, path: Sequence[Any]) -> bool:
    """Are `nodes` the grid nodes (integers) of every point of `path` (A*'s path_nodes)?"""
    return (nodes is not None and len(nodes) == len(path)
            and all(isinstance(v, int) and not isinstance(v, bool) for n in nodes for v in n))


def route_moves(p: Problem, path: Sequence[Sequence[float]], nodes: Sequence[Sequence[int]] | None = None) -> list[Move]:
    """The route's moves with their times (length / speed, from the active node) and the planner's
    weather test of each against the set in force at its end column: on the grid, at the nodes'
    own leg-frame coordinates (exactly the planner's test, wxavoid.spec.core.astar.weather_on_move);
    off the grid (RRT-A*, NLP), at the path's points projected to the leg frame."""
    out, t = [], 0.0
    n_sets = max(1, len(p.forecasts))
    grid = on_grid(nodes, path)
    for i, (a, b) in enumerate(zip(path, path[1:])):
        if grid:
            assert nodes is not None
            (ax, ay), (bx, by) = p.node_xy(*nodes[i]), p.node_xy(*nodes[i + 1])
        else:
            (ax, ay), (bx, by) = _leg_xy(p, a), _leg_xy(p, b)
        col = _column(p, by)
        k = set_of_column(col, n_sets)
        dt = math.hypot(bx - ax, by - ay) / p.params.speed_mps
        hit = bool(p.forecasts) and weather_between(p, col, ax, ay, bx, by)
        out.append(Move((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), col, k, t, t + dt, hit))
        t += dt
    return out


def turn_points_of(moves: Sequence[Move], p: Problem, nodes: Sequence[Sequence[int]] | None) -> list[TurnPoint]:
    """The route's ends and every point where its heading changes, with the change (+ right). On the
    grid (A*'s `path_nodes`) the points are the planner's own waypoints (wxavoid.spec.core.result.turn_points)
    and the changes are exact multiples of 45°; an off-grid path (RRT-A*, NLP) turns where its
    direction in the leg frame changes."""
    if not moves:
        return []
    if nodes is not None and len(nodes) == len(moves) + 1 and on_grid(nodes, nodes):
        rows = [int(n[1]) for n in nodes]
        steps = [b - a for a, b in zip(rows, rows[1:])]
        idx = turn_points(tuple((int(c), int(r)) for c, r in nodes))
        turns = [0.0] + [45.0 * float(steps[i] - steps[i - 1]) for i in idx[1:-1]] + [0.0]
    else:
        heads = []
        for m in moves:
            (ax, ay), (bx, by) = _leg_xy(p, m.a), _leg_xy(p, m.b)
            heads.append(math.atan2(bx - ax, by - ay) * RAD2DEG)     # from the leg's axis, + right
        idx = [0] + [i for i in range(1, len(moves)) if abs(heads[i] - heads[i - 1]) > 1e-6] + [len(moves)]
        turns = [0.0] + [heads[i] - heads[i - 1] for i in idx[1:-1]] + [0.0]
    pts = [moves[0].a] + [m.b for m in moves]
    times = [0.0] + [m.t1_s for m in moves]
    return [TurnPoint(j, pts[i][0], pts[i][1], times[i], turns[j]) for j, i in enumerate(idx)]


def corridor_edges(p: Problem, d_corr_m: float, samples: int = 33) -> tuple[np.ndarray, np.ndarray]:
    """The corridor's two edges at +-d_corr of the leg, in the scenario's frame."""
    ys = np.linspace(0.0, p.leg.length, samples)

    def edge(side: float) -> np.ndarray:
        pts = [p.leg.from_leg(side * d_corr_m, float(y)) for y in ys]
        if p.aeqd is not None:
            pts = [p.aeqd.inverse(x, y) for x, y in pts]
        return np.array(pts, dtype=float)

    return edge(-1.0), edge(1.0)


def _parse_time(text: Any) -> datetime | None:
    if not isinstance(text, str):
        return None
    return datetime.fromisoformat(text.replace("Z", "+00:00"))


def _ring(c: Any) -> np.ndarray:
    """A cell as the scenario gives it ({lon, lat}, {x, y} or a list of points) -> (k, 2)."""
    if isinstance(c, dict):
        keys = ("lon", "lat") if "lon" in c else ("x", "y")
        return np.column_stack([np.asarray(c[keys[0]], float), np.asarray(c[keys[1]], float)])
    return np.asarray(c, float).reshape(-1, 2)


def _sets(doc: dict[str, Any], result: dict[str, Any]) -> tuple[WeatherSet, ...]:
    given = result.get("weather", {}).get("sets", [])
    out = []
    for k, ws in enumerate(doc.get("forecasts", []), start=1):
        cells = tuple(_ring(c) for c in ws)
        info = given[k - 1] if k - 1 < len(given) else {}
        cols = info.get("columns")
        out.append(WeatherSet(k, cells, _parse_time(info.get("valid_from")), _parse_time(info.get("valid_to")),
                              (int(cols[0]), int(cols[1])) if cols else None))
    return tuple(out)


def _weather_source(result: dict[str, Any]) -> str:
    w = result.get("weather")
    if not w:
        return "weather: the scenario's forecast sets"
    scans = w.get("scans", [])
    names = sorted({s["source"].rsplit(" ", 1)[0] for s in scans})
    times = ", ".join(s["time"][11:16] for s in scans)
    return f"{'; '.join(names) or 'scans'} at {times} UTC" if scans else "weather: scans"


def _planner(result: dict[str, Any]) -> str:
    prov = result.get("provenance", {})
    alg = {"astar": "A*", "rrt-astar": "RRT-A*", "nlp": "NLP", "dql": "DQL"}.get(prov.get("algorithm", "astar"), "A*")
    engine = f" ({prov['engine']} engine)" if prov.get("engine") else ""
    digest = f" {prov['spec_digest'][:8]}" if prov.get("spec_digest") else ""
    return f"{alg}{engine}, spec {prov.get('spec', 'default')}{digest}"


def plan_view(result: dict[str, Any], doc: dict[str, Any]) -> PlanView:
    """The view of one plan: `result` of wxavoid.plan for scenario `doc` (the scenario it planned,
    with its forecast sets). Bad input raises WxaError as the planner would."""
    spec = _spec_of(result)
    p = problem_of(doc, spec)
    # The corridor the user was cleared for: a `params.spacing_m` plan hands the planner d_corr := spacing.
    d_corr = float(doc.get("params", {}).get("d_corr_m", spec.d_corr_m))
    moves = route_moves(p, result["path"], result.get("path_nodes"))
    w = result.get("weather", {})
    start = _parse_time(w.get("start"))
    g = result["grid"]
    return PlanView(
        frame=str(doc.get("frame", "geo")), source=tuple(map(float, doc["source"])),  # type: ignore[arg-type]
        target=tuple(map(float, doc["target"])), start=start,  # type: ignore[arg-type]
        speed_mps=p.params.speed_mps, d_corr_m=d_corr, moves=tuple(moves),
        turn_points=tuple(turn_points_of(moves, p, result.get("path_nodes"))), sets=_sets(doc, result), corridor=corridor_edges(p, d_corr),
        through_weather=bool(result["through_weather"]),
        clear=result.get("clear") if isinstance(result.get("clear"), bool) else None,
        planner=_planner(result), weather_source=_weather_source(result),
        grid=f"grid {g['n']} x {g['n']} nodes at {g['spacing_m'] / 1000.0:.2f} km")
