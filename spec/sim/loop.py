"""The closed loop (thesis Alg. 6 with §3.1.2 forecasts and §3.6 intent).

Frame: everything runs in the leg's local metric frame (wxavoid.spec.sim.scenario);
each replan sends the planner (a function given to `simulate`) a `local_m`
scenario, so the C and the Python engine are driven identically and, as they
agree bit for bit, fly the same trajectory.

One run:

1. t = 0 at the source, heading along the leg. The aircraft is taken to be
   arriving along the leg: the first two scans are at t = -T (one step back
   on the leg) and t = 0, and the first plan's `previous` is that point.
2. The first plan's first N_intent waypoints are frozen and reported. The
   active waypoint is the first frozen one.
3. Every step of T seconds, with r = distance to the active waypoint:
   - r < 3Tv, first time for this waypoint: scan 1;
   - r < 2Tv: scan 2, the weather sets for the planner (forecast on: Alg. 7
     from the two scans, 3 forecasts; off: scan 2 alone), a plan from the last
     frozen waypoint (previous = the one before it) — with grown cells, at each
     margin of Margin.ladder in turn until its route is clear —, whose first new waypoint
     is frozen and reported; the active waypoint is passed and the next frozen
     one becomes active (N_intent waypoints stay frozen ahead). No plan once
     the target is frozen.
   - pure pursuit (eqs. 7–9): x += T v cos γ, y += T v sin γ,
     γ += -T K v sin(δ) / r with δ = γ - (bearing of the active waypoint),
     wrapped to (-π, π]; the turn in one step is limited to |δ| (with
     TKv/r > 1 the discrete law would turn past the line of sight).
   - with the target active and r <= vT the aircraft flies straight to it: done.
4. Forecast horizons (N_t real, §3.1.2): the planner evaluates the node k
   columns ahead of its start against forecast k, reached k·ΔT after the start
   node. The forecast therefore extrapolates from each observation's data
   time by (now - data time) + ETA(start node) + k·ΔT, ETA along the frozen
   chain.
   Which observations give the velocities depends on the sensor
   (wxavoid.spec.sim.tracking, docs/forecast_sensors.md): the two scans (truth); the
   last two distinct ground snapshots, 15 min apart (ground); for radar views
   cut by the coverage, the motion of the boundary really seen (radar); the
   ground's cells and velocities with the radar's current views (radar+ground).
   Each group is one forecaster call, extrapolated from its own data time.
5. Sets by the one time rule (sim.sweep, default on; wxavoid.spec.sim.sets, the same
   function as `plan --scans`): set k < F holds every cell swept over the
   window in which the move into column k can be flown (wxavoid.spec.core.timing,
   both ends of the window) and clipped to that column's strip; set F does the
   same per group of the remaining columns, so no column is judged against the
   weather of another time. Each cell is grown by sim.margin_m +
   sim.margin_growth_mps x lead (0 by default: a rigid synthetic cell is
   forecast exactly; `wxavoid replay` uses the real-weather margin). Sweep off:
   set k is the forecast for start + kΔT alone (k = 1..3).
6. Defaults: T = min(20 s, d / 6v), checked against 5Tv < d so that each
   waypoint's 3Tv and 2Tv bands are crossed once, one step each; K = 8. With
   K = 3 the law turns so slowly after a 90° switch (K v / r at r ≈ d) that
   the track strays up to 6 km from the plan, which is what caught the
   aircraft in 5 of the 100 §4.11 runs with forecasts; with K = 8 the track
   stays within about 1.5 km of the plan (fly-by corners) and the fastest
   turn on the §4.11 grid is about the standard rate (3°/s).
7. Radar (sensors radar and radar+ground): the planner's half-plane rule
   (docs/design.md, Cost) is on when sim.radar_rule is; each newly frozen waypoint is checked against the coverage of the scan
   it was planned from ("blind" when the radar could not see it).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from wxavoid.spec.core.frame import LegFrame
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.core.problem import leg_grid as grid_of
from wxavoid.spec.core.scenario import Scenario, params_of, spacing_request
from wxavoid.spec.core.result import column_time
from wxavoid.spec.sim.sensors import Scan, make_sensor, radar_of
from wxavoid.spec.sim.tracking import Tracks, observe
from wxavoid.spec.sim.metrics import Metrics, heading_changes, max_track_error
from wxavoid.spec.core.constants import KMH_TO_MPS
from wxavoid.spec.core.timing import Margin
from wxavoid.spec.sim.scenario import SimScenario
from wxavoid.spec.sim.sets import Columns, Source, weather_sets
from wxavoid.spec.geometry import within_vertices

Point = tuple[float, float]


@dataclass(frozen=True)
class Waypoint:
    node: tuple[int, int]       # (col, row) of the leg's grid
    xy: Point                   # local frame, m


@dataclass
class PlanRecord:
    t_s: float
    aircraft: Point
    heading: float
    start: Waypoint
    previous: Point
    path: np.ndarray            # (k, 2) local, start .. target
    path_nodes: list[tuple[int, int]]
    weather_sets: list[list[np.ndarray]]
    scan: Scan                  # scan 2 (the plan's weather)
    scan1: Scan
    eta_start_s: float          # when the plan's start node is reached, from t_s
    new_waypoints: list[Waypoint]
    blind: bool | None          # radar: was a new waypoint outside the coverage?
    plan_time_s: float          # s, all the margins tried
    through_weather: bool
    margin: Margin              # the margin of the sets planned with (Margin.ladder's first clear one, else its last)


@dataclass
class IntentEntry:
    order: int
    waypoint: Waypoint
    frozen_at_s: float
    reported_ahead_s: float     # ETA along the frozen chain when reported
    reached_at_s: float | None = None


@dataclass
class SimResult:
    scenario: SimScenario
    engine: str
    status: str                 # "arrived" | "timeout"
    step_s: float
    times: np.ndarray
    track: np.ndarray           # (N, 2) local
    headings: np.ndarray
    plans: list[PlanRecord]
    intent: list[IntentEntry]
    flown_waypoints: list[Waypoint]
    metrics: Metrics
    grid: dict[str, Any]
    leg: LegFrame
    blind_waypoints: int = 0
    summary: dict[str, Any] = field(default_factory=dict)
    algorithm: str = "astar"


def wrap_pi(a: float) -> float:
    """Angle in (-π, π]."""
    a = math.fmod(a, 2.0 * math.pi)
    if a <= -math.pi:
        a += 2.0 * math.pi
    elif a > math.pi:
        a -= 2.0 * math.pi
    return a


def pursuit_step(pos: Point, gamma: float, wp: Point, v: float, T: float, K: float) -> tuple[Point, float]:
    """One step of eqs. 7–9 (turn limited to the line-of-sight error)."""
    rx, ry = wp[0] - pos[0], wp[1] - pos[1]
    r = math.hypot(rx, ry)
    delta = wrap_pi(gamma - math.atan2(ry, rx))
    dg = -T * K * v * math.sin(delta) / r if r > 0.0 else 0.0
    if abs(dg) > abs(delta):
        dg = -delta
    new = (pos[0] + T * v * math.cos(gamma), pos[1] + T * v * math.sin(gamma))
    return new, gamma + dg


def leg_grid(scn: SimScenario) -> dict[str, Any]:
    """The planner's grid for the scenario's leg: n, spacing d, column time ΔT (docs/design.md, Grid and moves; Time and forecasts)."""
    spec = SPECS[scn.config.spec]
    leg = LegFrame.between(scn.source, scn.target)
    grid = grid_of(leg.length, spacing_request(scn.params, spec), spec)
    if grid is None:
        raise ValueError(f"target: the leg of {leg.length:.0f} m needs a grid larger than spec {spec.name!r} allows")
    n, d = grid
    return {"n": n, "spacing_m": d, "dt_s": column_time(d, scn.speed_mps)}


def default_step(grid: dict[str, Any], speed_mps: float) -> float:
    """T = min(20 s, d / (6 v)): the 3Tv and 2Tv bands then lie within one waypoint spacing."""
    return min(20.0, grid["spacing_m"] / (6.0 * speed_mps))


PlanFn = Callable[[Scenario], dict[str, Any]]
"""A planner: a parsed plan scenario (frame local_m, built by the loop, no JSON document in between) ->
result dict (wxavoid.spec.core.result.format_result)."""
ForecastFn = Callable[..., list[list[np.ndarray]]]
"""A forecaster with the signature of wxavoid.spec.core.forecast.forecast (Alg. 7)."""


class _Loop:
    def __init__(self, scn: SimScenario, planner: PlanFn, forecaster: ForecastFn) -> None:
        self.scn, self.cfg = scn, scn.config
        self.plan_fn, self.forecast_fn = planner, forecaster
        self.grid = leg_grid(scn)
        self.v, self.K = scn.speed_mps, scn.config.gain_k
        self.T = scn.config.step_s if scn.config.step_s is not None else default_step(self.grid, self.v)
        d = self.grid["spacing_m"]
        if not 5.0 * self.T * self.v < d:
            raise ValueError(f"sim.step_s: 5·T·v = {5.0 * self.T * self.v:.0f} m must be below the grid spacing "
                             f"{d:.0f} m (T < {d / (5.0 * self.v):.1f} s at this speed)")
        self.leg = LegFrame.between(scn.source, scn.target)
        self.sensor = make_sensor(self.cfg.sensor, scn.cells, radar_range_m=self.cfg.radar_range_km * 1000.0,
                                  radar_half_angle_deg=self.cfg.radar_half_angle_deg,
                                  ground_period_s=self.cfg.ground_period_s, ground_phase_s=self.cfg.ground_phase_s,
                                  ground_latency_s=self.cfg.ground_latency_s)
        self.radar = radar_of(self.sensor)
        self.radar_rule = self.radar is not None and self.cfg.radar_rule
        self.tracks = Tracks()          # radar velocities kept between plans
        self.margin = Margin(self.cfg.margin_m, self.cfg.margin_growth_mps)
        # forecast or sweep off: the margin is not applied, one try
        self.margins = self.margin.ladder() if self.cfg.forecast and self.cfg.sweep else (self.margin,)
        self.plans: list[PlanRecord] = []
        self.intent: list[IntentEntry] = []
        # the planner's parameters, read once by the plan scenario's own reader
        self.params = params_of({**self.scn.params, "n_intent": self.cfg.n_intent, "radar_rule": self.radar_rule},
                                SPECS[self.cfg.spec], self.scn.speed_kt)

    def _scenario(self, start: Point, previous: Point, sets: list[list[np.ndarray]]) -> Scenario:
        """The planner's input for one replan: the leg, the active and previous waypoints and the weather
        sets, each ring a float64 (k, 2) array within the spec's vertex limit; the planner validates it."""
        spec = SPECS[self.cfg.spec]
        for k, cells in enumerate(sets):
            if len(cells) > spec.max_cells:
                raise ValueError(f"weather: {len(cells)} cells in weather set {k}, spec {spec.name!r} "
                                 f"plans with at most {spec.max_cells}")
        # radar clipping and sweeping add vertices: refit (outward) to the spec's limit
        fitted = [within_vertices(cells, spec.max_vertices) for cells in sets]
        return Scenario(
            frame="local_m",
            source=(float(self.scn.source[0]), float(self.scn.source[1])),
            target=(float(self.scn.target[0]), float(self.scn.target[1])),
            forecasts=tuple(tuple(np.array(r, dtype=np.float64) for r in cells) for cells in fitted),
            params=self.params,
            active=(float(start[0]), float(start[1])),
            previous=(float(previous[0]), float(previous[1])),
        )

    def weather_sets(self, s1: Scan, s2: Scan, now: float, start: Waypoint, eta_start: float,
                     dt_col: float) -> Callable[[Margin], list[list[np.ndarray]]]:
        """The planner's weather for a margin: forecast off, the cells as observed; on, one forecaster
        call per Motion of wxavoid.spec.sim.tracking (point 4), the sets made by wxavoid.spec.sim.sets (point 5) or,
        sweep off, the forecasts for start + kΔT. The scans are observed once (the radar's tracks are
        updated once per replan); only the sets are made again for each margin tried."""
        if not self.cfg.forecast:
            return lambda _margin: [s2.all_cells()]
        gate = self.cfg.gate_kmh * KMH_TO_MPS
        seen = observe(self.cfg.sensor, s1, s2, now, gate, self.tracks)
        lim = SPECS[self.cfg.spec].max_vertices
        # both engines forecast from cells within the spec's vertex limit (the C core's fixed size)
        sources = [Source(within_vertices(m.earlier, lim), within_vertices(m.latest, lim), m.T_s, m.data_time_s)
                   for m in seen.motions]
        if not self.cfg.sweep:
            instants = self._instants(sources, now + eta_start, dt_col, gate, list(seen.kept))
            return lambda _margin: instants
        if seen.kept:
            sources.append(Source((), within_vertices(seen.kept, lim), self.grid["dt_s"], now))
        spec = SPECS[self.cfg.spec]
        cols = Columns(self.leg, start.node[0], int(self.grid["n"]), float(self.grid["spacing_m"]), self.v,
                       now + eta_start)

        def forecaster(*args: Any, **kw: Any) -> list[list[np.ndarray]]:
            return self.forecast_fn(*args, gate_mps=gate, **kw)

        def made(margin: Margin) -> list[list[np.ndarray]]:
            sets = weather_sets(cols, sources, spec.max_forecasts, forecaster, margin, spec.max_cells)
            return [[ring for _, _, ring in s] for s in sets]
        return made

    def _instants(self, sources: list[Source], start_s: float, dt_col: float, gate: float,
                  kept: list[np.ndarray]) -> list[list[np.ndarray]]:
        """Sweep off: set k is each source's forecast for start_s + kΔT, k = 1..3, plus the kept cells."""
        sets: list[list[np.ndarray]] = [[], [], []]
        for src in sources:
            out = self.forecast_fn(list(src.earlier), list(src.latest), src.T_s, dt_col, n=3,
                                   lead_s=start_s - src.data_time_s, gate_mps=gate)
            for k, cells in enumerate(out):
                sets[k] += cells
        return [cells + kept for cells in sets]

    def plan(self, t: float, pos: Point, gamma: float, start: Waypoint, previous: Point,
             s1: Scan, s2: Scan, eta_start: float, count: int) -> PlanRecord:
        t0 = time.perf_counter()
        sets_for = self.weather_sets(s1, s2, t, start, eta_start, self.grid["dt_s"])
        for margin in self.margins:
            sets = sets_for(margin)
            res = self.plan_fn(self._scenario(start.xy, previous, sets))
            if not res["through_weather"]:
                break
        elapsed = time.perf_counter() - t0
        if res["grid"] != self.grid:
            raise AssertionError(f"planner grid {res['grid']} differs from the simulator's {self.grid}")
        nodes = [(int(c), int(r)) for c, r in res["path_nodes"]]
        path = np.array(res["path"], dtype=np.float64)
        new = [Waypoint(nodes[i], (float(path[i, 0]), float(path[i, 1]))) for i in range(1, min(1 + count, len(nodes)))]
        blind = None
        if self.radar is not None:
            blind = any(not self.radar.sees(w.xy, pos, gamma) for w in new)
        rec = PlanRecord(t, pos, gamma, start, previous, path, nodes, sets, s2, s1, eta_start, new, blind, elapsed,
                         bool(res["through_weather"]), margin)
        self.plans.append(rec)
        return rec


def _eta(pos: Point, chain: list[Waypoint], v: float) -> list[float]:
    """ETA (s) of each waypoint of the chain, flying pos -> chain[0] -> chain[1] ..."""
    out, d, p = [], 0.0, pos
    for w in chain:
        d += math.hypot(w.xy[0] - p[0], w.xy[1] - p[1])
        out.append(d / v)
        p = w.xy
    return out


class _Flight:
    """The aircraft's state along one run: position, time, heading, the frozen chain."""

    def __init__(self, loop: _Loop) -> None:
        self.loop, self.v, self.T = loop, loop.v, loop.T
        S = loop.scn.source
        self.n_grid = int(loop.grid["n"])
        self.gamma = math.atan2(loop.leg.uy, loop.leg.ux)
        back = (S[0] - loop.leg.ux * self.v * self.T, S[1] - loop.leg.uy * self.v * self.T)
        src = Waypoint((0, (self.n_grid - 1) // 2), S)
        s1 = loop.sensor.scan(-self.T, back, self.gamma)
        s2 = loop.sensor.scan(0.0, S, self.gamma)
        first = loop.plan(0.0, S, self.gamma, src, back, s1, s2, 0.0, loop.cfg.n_intent)
        self.frozen: list[Waypoint] = list(first.new_waypoints)
        for w, eta in zip(self.frozen, _eta(S, self.frozen, self.v)):
            loop.intent.append(IntentEntry(len(loop.intent) + 1, w, 0.0, eta))
        self.flown = [src]
        self.pos, self.t = S, 0.0
        self.times, self.track, self.heads = [0.0], [S], [self.gamma]
        self.scan1: Scan | None = None

    def is_target(self, w: Waypoint) -> bool:
        return w.node[0] == self.n_grid - 1

    def record(self) -> None:
        self.times.append(self.t)
        self.track.append(self.pos)
        self.heads.append(self.gamma)

    def reach(self, w: Waypoint, when: float) -> None:
        for e in self.loop.intent:
            if e.waypoint == w and e.reached_at_s is None:
                e.reached_at_s = when
        self.flown.append(w)

    def arrive(self, metrics: Metrics) -> bool:
        """With the target active and within one step: fly straight to it; True when arrived."""
        active = self.frozen[0]
        r = math.hypot(active.xy[0] - self.pos[0], active.xy[1] - self.pos[1])
        if not (self.is_target(active) and r <= self.v * self.T):
            return False
        metrics.step(self.t, self.pos, active.xy, r / self.v)
        self.t += r / self.v
        self.pos = active.xy
        self.record()
        self.reach(active, self.t)
        return True

    def scans_and_replan(self) -> bool:
        """Scan 1 in the 3Tv band, scan 2 and the replan in the 2Tv band (Alg. 6); True when the
        active waypoint was passed."""
        loop, active, T, v = self.loop, self.frozen[0], self.T, self.v
        r = math.hypot(active.xy[0] - self.pos[0], active.xy[1] - self.pos[1])
        if self.scan1 is None and r < 3.0 * T * v:
            self.scan1 = loop.sensor.scan(self.t, self.pos, self.gamma)
        if not (r < 2.0 * T * v and not self.is_target(active)):
            return False
        scan2 = loop.sensor.scan(self.t, self.pos, self.gamma)
        if not self.is_target(self.frozen[-1]):
            prev = self.frozen[-2].xy if len(self.frozen) >= 2 else self.flown[-1].xy
            eta_start = _eta(self.pos, self.frozen, v)[-1]
            rec = loop.plan(self.t, self.pos, self.gamma, self.frozen[-1], prev, self.scan1 or scan2, scan2,
                            eta_start, 1)
            for w in rec.new_waypoints:
                self.frozen.append(w)
                loop.intent.append(IntentEntry(len(loop.intent) + 1, w, self.t, _eta(self.pos, self.frozen, v)[-1]))
        self.reach(self.frozen.pop(0), self.t)
        self.scan1 = None
        return True

    def pursue(self, metrics: Metrics) -> None:
        """One pure-pursuit step of T seconds towards the active waypoint."""
        new_pos, self.gamma = pursuit_step(self.pos, self.gamma, self.frozen[0].xy, self.v, self.T, self.loop.K)
        metrics.step(self.t, self.pos, new_pos, self.T)
        self.pos, self.t = new_pos, self.t + self.T
        self.record()


def simulate(scn: SimScenario, planner: PlanFn, forecaster: ForecastFn,
             progress: Callable[[float], None] | None = None, engine: str = "", algorithm: str = "") -> SimResult:
    """Fly one scenario in closed loop with the given planner and forecaster; see the module docstring.

    `engine` and `algorithm` only label the result; wxavoid.pywrap.simulate builds planner and
    forecaster for an engine (c | python) and an algorithm of wxavoid.spec.planners."""
    cfg = scn.config
    loop = _Loop(scn, planner, forecaster)
    leg = loop.leg
    metrics = Metrics(scn.cells, leg, float(scn.params.get("d_corr_m", SPECS[cfg.spec].d_corr_m)), loop.v)
    max_time = cfg.max_time_s if cfg.max_time_s is not None else 3.0 * leg.length / loop.v + 3600.0
    fl = _Flight(loop)
    status = "timeout"
    while fl.t <= max_time:
        if fl.arrive(metrics):
            status = "arrived"
            break
        if fl.scans_and_replan():
            continue
        fl.pursue(metrics)
        if progress is not None:
            progress(min(1.0, max(0.0, leg.to_leg(*fl.pos)[1] / leg.length)))
    res = SimResult(scn, engine, status, loop.T, np.array(fl.times), np.array(fl.track), np.array(fl.heads),
                    loop.plans, loop.intent, fl.flown, metrics, loop.grid, leg)
    res.blind_waypoints = sum(1 for p in loop.plans if p.blind)
    res.algorithm = algorithm
    res.summary = summarize(res)
    return res


SUMMARY_FIELDS: dict[str, str] = {
    "status": "\"arrived\" or \"timeout\" (sim.max_time_s, default 3 × the leg's flight time + 1 h)",
    "engine": "the engine that planned: \"c\" or \"python\"",
    "algorithm": "the planner (wxavoid.spec.planners.registry)",
    "sensor": "truth | radar | ground | radar+ground (wxavoid.spec.sim.sensors)",
    "forecast": "true when the planner was given Alg. 7 forecasts, false: the cells as seen",
    "n_intent": "waypoints frozen and reported ahead, count",
    "step_s": "the simulation step T, s",
    "flight_time_s": "source to target (or to the timeout), s",
    "time_in_weather_s": "time the track spent inside the true cells, s (wxavoid.spec.sim.metrics)",
    "distance_in_weather_m": "time_in_weather_s × the speed, m",
    "cell_entries": "entries into a true cell, count",
    "entries": "each entry: cell index, t_s (s) and where (the scenario's frame)",
    "max_corridor_violation_m": "largest distance beyond the corridor's edge (±d_corr), m",
    "corridor_violation_m2": "the distance beyond the corridor's edge integrated along the track, m²",
    "path_length_m": "length flown, m",
    "direct_leg_m": "the straight leg's length, m",
    "path_ratio": "path_length_m / direct_leg_m",
    "heading_changes": "changes of the flown waypoints' heading, count",
    "max_track_error_m": "largest distance of the track from the flown waypoints' polyline, m",
    "plans": "replans, count (the first plan included)",
    "plans_through_weather": "plans whose route met their weather sets, count",
    "plans_margin_reduced": "plans made below the full margin (wxavoid.spec.core.timing.Margin.ladder), count",
    "plan_time_s": "wall-clock per plan, s: mean, max, per_call (left out of the JSON unless asked for)",
    "blind_waypoints": "radar sensors: new waypoints outside the radar's coverage when frozen, count; else null",
    "grid": "the grid planned on: n, spacing_m (m), dt_s (s), as the plan result's",
    "intent": "every waypoint reported: order, node, at, frozen_at_s, reported_ahead_s, reached_at_s (s)",
    "flown_waypoints": "the waypoints flown, in the scenario's frame",
}
"""Every field of summarize's dict, with its unit: the API reference (docs/api.md) is made from it."""


def summarize(res: SimResult) -> dict[str, Any]:
    """The run's metrics as a JSON-ready dict (positions in the scenario's frame)."""
    m = res.metrics
    scn = res.scenario
    times = [p.plan_time_s for p in res.plans]
    direct = res.leg.length
    full = Margin(scn.config.margin_m, scn.config.margin_growth_mps)
    return {
        "status": res.status,
        "engine": res.engine,
        "algorithm": res.algorithm,
        "sensor": scn.config.sensor,
        "forecast": scn.config.forecast,
        "n_intent": scn.config.n_intent,
        "step_s": res.step_s,
        "flight_time_s": float(res.times[-1]),
        "time_in_weather_s": m.time_in_weather_s,
        "distance_in_weather_m": m.distance_in_weather_m,
        "cell_entries": len(m.entries),
        "entries": [{"cell": e.cell, "t_s": float(e.t_s), "at": list(scn.to_output(e.pos))} for e in m.entries],
        "max_corridor_violation_m": m.max_corridor_violation_m,
        "corridor_violation_m2": m.corridor_violation_m2,
        "path_length_m": m.flown_m,
        "direct_leg_m": direct,
        "path_ratio": m.flown_m / direct,
        "heading_changes": heading_changes([w.node for w in res.flown_waypoints]),
        "max_track_error_m": max_track_error(res.track, np.array([w.xy for w in res.flown_waypoints])),
        "plans": len(res.plans),
        "plans_through_weather": sum(1 for p in res.plans if p.through_weather),
        "plans_margin_reduced": sum(1 for p in res.plans if p.margin != full),
        "plan_time_s": {"mean": sum(times) / len(times), "max": max(times), "per_call": times},
        "blind_waypoints": res.blind_waypoints if "radar" in scn.config.sensor else None,
        "grid": res.grid,
        "intent": [{"order": e.order, "node": list(e.waypoint.node), "at": list(scn.to_output(e.waypoint.xy)),
                    "frozen_at_s": e.frozen_at_s, "reported_ahead_s": e.reported_ahead_s,
                    "reached_at_s": e.reached_at_s} for e in res.intent],
        "flown_waypoints": [list(scn.to_output(w.xy)) for w in res.flown_waypoints],
    }
