"""The `wxavoid simulate` scenario JSON -> SimScenario.

    {
      "source": [lon, lat], "target": [lon, lat], "speed_kt": 180,
      "frame": "geo" | "local_m",              (optional; local_m: metres, cells in x/y)
      "params": {...},                          (planner parameters, as for `plan`)
      "weather": [cell, ...],                   (the true weather), and/or
      "weather_xml": "snapshot.xml",            (a static snapshot, path relative to the file)
      "forecasts": [[cell, ...]],               (a `plan` scenario: its first set, static)
      "sim": {...}                              (SimConfig fields, all optional)
    }
    cell = {"lon": [...], "lat": [...]}  or  {"x": [...], "y": [...]}
           or {"circle": {"centre": [lon, lat], "radius_km": 27.15, "vertices": 24}}
           plus optional "velocity_kmh": [east, north], "at_s" (when the geometry
           holds, default 0), "t_on_s", "t_off_s" (when the cell exists), "name".

Everything is simulated in the leg's local frame: the planner's own spherical
AEQD centred at the great-circle midpoint of source and target (metres, x east,
y north at the centre). Velocities are taken along those axes."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.core.constants import GATE_MPS, KMH_TO_MPS
from wxavoid.spec.core.json_text import loads
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.scenario import bad as _bad
from wxavoid.spec.core.scenario import check_keys, number, point
from wxavoid.spec.core.frame import Aeqd
from wxavoid.spec.core.params import KT_TO_MPS, SPECS
from wxavoid.spec.sim.sensors import SENSORS
from wxavoid.spec.core.cells import make_cell
from wxavoid.spec.sim.weather import MovingCell, make_moving_cell
from wxavoid.spec.geometry import circle_ring, convex_clean
from wxavoid.spec.sim.weather_xml import read_weather_xml

_TOP_KEYS = {"source", "target", "speed_kt", "frame", "params", "weather", "weather_xml", "forecasts", "sim",
             "name", "description"}
_CELL_KEYS = {"lon", "lat", "x", "y", "circle", "velocity_kmh", "at_s", "t_on_s", "t_off_s", "name"}


@dataclass(frozen=True)
class SimConfig:
    """Closed-loop settings (sim block of the scenario; CLI flags override)."""

    sensor: str = "truth"
    forecast: bool = True
    n_intent: int = 1
    step_s: float | None = None      # T: guidance step and scan spacing; None: min(20 s, d / 6v)
    gain_k: float = 8.0              # K > 2 (eq. 9); 8: flies within ~1.5 km of the plan, turns near standard rate
    radar_range_km: float = 60.0
    radar_half_angle_deg: float = 60.0
    radar_rule: bool = True          # the half-plane rule, with radar data only
    ground_period_s: float = 900.0
    ground_phase_s: float = 0.0
    ground_latency_s: float = 0.0    # s from a ground snapshot's data time to its delivery
    sweep: bool = True               # set k holds the cells over the moves it judges (wxavoid.spec.sim.sets); off: at k·ΔT
    margin_m: float = 0.0            # m: forecast cells grown by margin_m + margin_growth_mps x lead (sweep on)
    margin_growth_mps: float = 0.0   # m/s: growth of the margin per second of lead (real weather: wxavoid.spec.core.timing)
    gate_kmh: float = GATE_MPS / KMH_TO_MPS  # forecast matching gate, km/h (144)
    max_time_s: float | None = None  # default: 3 x direct-leg time + 1 h
    spec: str = "default"

    def validated(self) -> "SimConfig":
        if self.sensor not in SENSORS:
            raise _bad("sim.sensor", f"{self.sensor!r} not one of {SENSORS}")
        if self.spec not in SPECS:
            raise _bad("sim.spec", f"{self.spec!r} not one of {sorted(SPECS)}")
        mx = SPECS[self.spec].max_intent
        if isinstance(self.n_intent, bool) or not isinstance(self.n_intent, int) or not 1 <= self.n_intent <= mx:
            raise _bad("sim.n_intent", f"{self.n_intent!r} outside 1..{mx} (integer)")
        for name in ("forecast", "radar_rule", "sweep"):
            if not isinstance(getattr(self, name), bool):
                raise _bad(f"sim.{name}", "must be true or false")
        if self.step_s is not None:
            _real("sim.step_s", self.step_s, 0.1, 600.0)
        checks = {"radar_range_km": (1.0, 1000.0), "radar_half_angle_deg": (1.0, 90.0),
                  "ground_period_s": (1.0, 86400.0), "ground_phase_s": (-86400.0, 86400.0),
                  "ground_latency_s": (0.0, 86400.0), "gate_kmh": (1.0, 1.0e4),
                  "margin_m": (0.0, 1.0e6), "margin_growth_mps": (0.0, 1.0e3)}
        for name, (lo, hi) in checks.items():
            _real(f"sim.{name}", getattr(self, name), lo, hi)
        _real("sim.gain_k", self.gain_k, 2.0, 100.0)
        if not self.gain_k > 2.0:
            raise _bad("sim.gain_k", "must be > 2 (eq. 6: the lateral acceleration then vanishes at the waypoint)")
        if self.max_time_s is not None:
            _real("sim.max_time_s", self.max_time_s, 1.0, 1.0e7)
        return self


@dataclass(frozen=True)
class SimScenario:
    frame: str
    aeqd: Aeqd | None                     # None for local_m
    source: tuple[float, float]           # local frame, m
    target: tuple[float, float]
    speed_kt: float
    params: dict[str, Any]                # planner parameters
    cells: tuple[MovingCell, ...]
    config: SimConfig
    name: str = ""

    @property
    def speed_mps(self) -> float:
        return self.speed_kt * KT_TO_MPS

    def with_config(self, **kw: Any) -> "SimScenario":
        """Override config fields (None values are ignored)."""
        kw = {k: v for k, v in kw.items() if v is not None}
        return replace(self, config=replace(self.config, **kw).validated())

    def to_output(self, p: tuple[float, float]) -> tuple[float, float]:
        """Local metres -> the scenario's frame (lon/lat, or metres)."""
        return self.aeqd.inverse(p[0], p[1]) if self.aeqd is not None else (float(p[0]), float(p[1]))


def _real(fld: str, v: Any, lo: float = -math.inf, hi: float = math.inf) -> float:
    x = number(fld, v)
    if not math.isfinite(x) or not lo <= x <= hi:
        raise _bad(fld, f"{v!r} outside [{lo:g}, {hi:g}]")
    return x


def _pair(fld: str, v: Any) -> tuple[float, float]:
    x, y = point(fld, v)
    return (_real(f"{fld}[0]", x), _real(f"{fld}[1]", y))


def _geo_hull(fld: str, given: list[tuple[float, float]], ring: np.ndarray) -> np.ndarray:
    """A lon/lat cell: convex judged in lon/lat, simulated as the hull of its projected vertices
    (docs/design.md, Frames and units: projected, long edges bend, so a ring convex in lon/lat need not be in metres)."""
    pts = given[:-1] if len(given) > 3 and given[0] == given[-1] else given
    if len(pts) < 3:
        return ring
    shape = make_cell([p[0] for p in pts], [p[1] for p in pts])
    if isinstance(shape, str):
        raise _bad(fld, "is degenerate" if shape == "cell_degenerate" else "is not convex (in lon/lat)")
    hull = convex_clean(ring)
    return ring if hull is None else hull


def _cell(fld: str, c: Any, geo: bool, project: Any) -> MovingCell:
    if not isinstance(c, dict):
        raise _bad(fld, "must be an object")
    unknown = set(c) - _CELL_KEYS
    if unknown:
        raise _bad(f"{fld}.{sorted(unknown)[0]}", f"unknown key (known: {', '.join(sorted(_CELL_KEYS))})")
    keys = ("lon", "lat") if geo else ("x", "y")
    if "circle" in c:
        circ = c["circle"]
        if not isinstance(circ, dict) or not {"centre", "radius_km"} <= set(circ) <= {"centre", "radius_km", "vertices"}:
            raise _bad(f"{fld}.circle", 'must be {"centre": [..], "radius_km": r, "vertices": n (optional)}')
        cx, cy = project(_pair(f"{fld}.circle.centre", circ["centre"]))
        r = _real(f"{fld}.circle.radius_km", circ["radius_km"], 0.001, 1000.0) * 1000.0
        nv = circ.get("vertices", 24)
        if isinstance(nv, bool) or not isinstance(nv, int) or not 3 <= nv <= 64:
            raise _bad(f"{fld}.circle.vertices", "must be an integer in 3..64")
        ring = circle_ring(cx, cy, r, nv)
    else:
        if set(keys) & set(c) != set(keys):
            raise _bad(fld, f"needs {list(keys)} (or a circle)")
        xs, ys = c[keys[0]], c[keys[1]]
        if not isinstance(xs, list) or not isinstance(ys, list) or len(xs) != len(ys):
            raise _bad(fld, f"{keys[0]!r} and {keys[1]!r} must be lists of equal length")
        given = [(_real(f"{fld}.{keys[0]}[{i}]", a), _real(f"{fld}.{keys[1]}[{i}]", b))
                 for i, (a, b) in enumerate(zip(xs, ys))]
        ring = np.array([project(p) for p in given], dtype=np.float64).reshape(-1, 2)
        if geo:
            ring = _geo_hull(fld, given, ring)
    vel = (0.0, 0.0)
    if "velocity_kmh" in c:
        ve, vn = _pair(f"{fld}.velocity_kmh", c["velocity_kmh"])
        vel = (ve * KMH_TO_MPS, vn * KMH_TO_MPS)
    at_s = _real(f"{fld}.at_s", c.get("at_s", 0.0))
    t_on = _real(f"{fld}.t_on_s", c["t_on_s"]) if "t_on_s" in c else -math.inf
    t_off = _real(f"{fld}.t_off_s", c["t_off_s"]) if "t_off_s" in c else math.inf
    name = c.get("name", "")
    if not isinstance(name, str):
        raise _bad(f"{fld}.name", "must be a string")
    try:
        return make_moving_cell(fld, ring, vel, at_s, t_on, t_off, name)
    except ValueError as exc:
        raise _bad(fld, str(exc).split(": ", 1)[-1]) from None


def parse_sim_scenario(doc: Any, base_dir: Path | None = None) -> SimScenario:
    """Check a simulate scenario and return it (WxaError names the bad field)."""
    check_keys(doc, _TOP_KEYS, ("source", "target"))
    frame = doc.get("frame", "geo")
    if frame not in ("geo", "local_m"):
        raise _bad("frame", f"{frame!r} not one of ('geo', 'local_m')")
    geo = frame == "geo"
    src, dst = _pair("source", doc["source"]), _pair("target", doc["target"])
    sim = doc.get("sim", {})
    if not isinstance(sim, dict):
        raise _bad("sim", "must be an object")
    names = {f.name for f in fields(SimConfig)}
    for k in sim:
        if k not in names:
            raise _bad(f"sim.{k}", f"unknown setting (known: {', '.join(sorted(names))})")
    config = SimConfig(**sim).validated()
    radius = SPECS[config.spec].earth_radius_m
    aeqd = Aeqd.at_midpoint(src, dst, radius) if geo else None

    def project(p: tuple[float, float]) -> tuple[float, float]:
        return aeqd.forward(p[0], p[1]) if aeqd is not None else p

    params = doc.get("params", {})
    if not isinstance(params, dict):
        raise _bad("params", "must be an object")
    for k in ("n_intent", "radar_rule"):
        if k in params:
            raise _bad(f"params.{k}", f"set by the simulator: use sim.{k}")
    speed_kt = _real("speed_kt", doc.get("speed_kt", SPECS[config.spec].speed_mps / KT_TO_MPS), 1.0, 1200.0)
    cells = _cells(doc, geo, project, base_dir)
    name = doc.get("name", "")
    return SimScenario(frame, aeqd, project(src), project(dst), speed_kt, dict(params), tuple(cells),
                       config, name if isinstance(name, str) else "")


def _cells(doc: dict[str, Any], geo: bool, project: Any, base_dir: Path | None) -> list[MovingCell]:
    """The true weather: `weather` cells, the first set of `forecasts` (static), a `weather_xml` snapshot."""
    cells: list[MovingCell] = []
    weather = doc.get("weather", [])
    if not isinstance(weather, list):
        raise _bad("weather", "must be a list of cells")
    cells += [_cell(f"weather[{i}]", c, geo, project) for i, c in enumerate(weather)]
    if "forecasts" in doc:
        fc = doc["forecasts"]
        if not isinstance(fc, list) or not fc or not isinstance(fc[0], list):
            raise _bad("forecasts", "must be a list of weather sets (the first is used, static)")
        cells += [_cell(f"forecasts[0][{i}]", c, geo, project) for i, c in enumerate(fc[0])]
    if "weather_xml" in doc:
        if not geo:
            raise _bad("weather_xml", "lon/lat snapshots need the geo frame")
        path = doc["weather_xml"]
        if not isinstance(path, str):
            raise _bad("weather_xml", "must be a file name")
        snap = read_weather_xml((base_dir or Path(".")) / path)
        at = snap.time_s if snap.time_s is not None else 0.0
        for i, poly in enumerate(snap.polygons):
            ring = np.array([project(p) for p in zip(poly.lon, poly.lat)], dtype=np.float64)
            try:
                cells.append(make_moving_cell(f"weather_xml polygon {i}", ring, at_s=at))
            except ValueError as exc:
                raise _bad("weather_xml", str(exc)) from None
    return cells


def load_sim_scenario(path: str | Path) -> SimScenario:
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise WxaError("no_file", str(p), exc.strerror or "cannot be read") from None
    return parse_sim_scenario(loads(text, str(p)), p.parent)
