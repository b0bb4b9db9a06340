"""Campaign files (TOML) -> the list of runs, each a JSON-ready parameter dict.

    [campaign]
    name = "thesis 4.11"
    scenario = "../sim_4_11.json"     # base sim scenario, relative to this file
    engine = "c"                      # defaults for what [grid]/[zip] do not vary
    algorithm = "astar"
    metrics = ["cell_entries", ...]   # optional: the metrics kept (default: all)
    fly = false                       # optional: also fly each route with JSBSim
    aircraft = "c172x"

    [storms]                          # instead of `scenario`: a random-storm generator
    cells = [1, 4]                    # (wxavoid.spec.sim.storms; the varied `seed` picks the storm)

    [grid]                            # every combination of these
    forecast = [true, false]
    [zip]                             # these side by side (equal lengths)
    direction_deg = {uniform = [0.0, 360.0], count = 100, seed = 411}

A value list is a TOML array or a generator table: {range = [a, b]} (integers
a..b-1), {linspace = [lo, hi], count = n}, {uniform = [lo, hi], count = n,
seed = s}. Runs are the product of the zip block and the grid; each run's id
is a hash of its effective settings and the base scenario, so it is stable
across invocations and executors (`--resume` relies on it).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.json_text import loads
from wxavoid.spec.planners.registry import ALGORITHMS
from wxavoid.spec.sim.sensors import SENSORS

ENGINES = ("c", "python")
# what a campaign may vary, with the type check of one value
VARY_KEYS: dict[str, str] = {
    "seed": "int", "direction_deg": "real", "cell_speed_kmh": "real", "forecast": "bool",
    "n_intent": "int", "sensor": "str", "algorithm": "str", "engine": "str",
}
CHOICES: dict[str, tuple[str, ...]] = {"sensor": SENSORS, "algorithm": ALGORITHMS, "engine": ENGINES}
CAMPAIGN_KEYS = {"name", "scenario", "engine", "algorithm", "metrics", "fly", "aircraft", "description"}
TOP_KEYS = {"campaign", "storms", "grid", "zip"}
# The metrics a run records (every metric of `simulate`, and of `fly` when asked).
METRICS: tuple[str, ...] = (
    "status", "flight_time_s", "time_in_weather_s", "distance_in_weather_m", "cell_entries",
    "max_corridor_violation_m", "corridor_violation_m2", "corridor_use", "path_length_m", "direct_leg_m",
    "path_ratio", "heading_changes", "max_track_error_m", "plans", "blind_waypoints",
    "plan_time_mean_s", "plan_time_max_s",
)
FLY_METRICS: tuple[str, ...] = (
    "fly_max_xte_m", "fly_rms_xte_m", "fly_max_bank_deg", "fly_cell_entries", "fly_time_in_weather_s",
    "plan_cell_entries", "fly_max_corridor_violation_m", "plan_max_corridor_violation_m",
    "fly_extra_corridor_violation_m", "fly_worse_corridor",
    "fly_speed_kt", "fly_time_s", "fly_finished",
)


@dataclass(frozen=True)
class Campaign:
    name: str
    base: dict[str, Any] | None          # the base scenario document (None: storms)
    storms: dict[str, Any] | None        # the random-storm generator's settings
    fixed: dict[str, Any]                # engine, algorithm, fly, aircraft
    metrics: tuple[str, ...] | None
    grid: dict[str, list[Any]] = field(default_factory=dict)
    zipped: dict[str, list[Any]] = field(default_factory=dict)

    @property
    def varied(self) -> tuple[str, ...]:
        return tuple(self.zipped) + tuple(self.grid)

    def base_digest(self) -> str:
        src = {"scenario": self.base} if self.base is not None else {"storms": self.storms}
        return digest(src)

    def runs(self) -> list[dict[str, Any]]:
        """Every run's parameters, in campaign order (the input of wxavoid.pywrap.campaign_run.run)."""
        n_zip = len(next(iter(self.zipped.values()))) if self.zipped else 1
        zip_rows = [{k: v[i] for k, v in self.zipped.items()} for i in range(n_zip)]
        grid_rows = [dict(zip(self.grid, combo)) for combo in itertools.product(*self.grid.values())]
        out, bd = [], self.base_digest()
        for i, (z, g) in enumerate(itertools.product(zip_rows, grid_rows)):
            vary = {**z, **g}
            settings = {**self.fixed, **{k: v for k, v in vary.items() if k in self.fixed}}
            rid = digest({"base": bd, "settings": settings, "vary": vary})
            out.append({"run_id": rid, "run_index": i, "campaign": self.name, "scenario_digest": bd,
                        "base": self.base, "storms": self.storms, "vary": vary, "settings": settings,
                        "metrics": list(self.metrics) if self.metrics is not None else None})
        return out


def digest(obj: Any) -> str:
    """A stable 16-hex-digit hash of a JSON-ready object."""
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]


def _values(fld: str, v: Any) -> list[Any]:
    """A TOML array or a generator table -> the list of values."""
    if isinstance(v, list):
        if not v:
            raise ValueError(f"{fld}: empty list")
        return v
    if not isinstance(v, dict) or len(set(v) & {"range", "linspace", "uniform"}) != 1:
        raise ValueError(f"{fld}: must be a list or one of {{range = [a, b]}}, {{linspace = [lo, hi], count = n}}, "
                         f"{{uniform = [lo, hi], count = n, seed = s}}")
    kind = next(k for k in ("range", "linspace", "uniform") if k in v)
    allowed = {"range"} if kind == "range" else ({kind, "count"} | ({"seed"} if kind == "uniform" else set()))
    extra = set(v) - allowed
    if extra:
        raise ValueError(f"{fld}.{sorted(extra)[0]}: unknown key for a {kind} generator")
    lo_hi = v[kind]
    if not isinstance(lo_hi, list) or len(lo_hi) != 2 or not all(isinstance(x, (int, float)) for x in lo_hi):
        raise ValueError(f"{fld}.{kind}: must be a pair of numbers")
    if kind == "range":
        if not all(isinstance(x, int) for x in lo_hi) or lo_hi[1] <= lo_hi[0]:
            raise ValueError(f"{fld}.range: must be integers [a, b] with a < b")
        return list(range(lo_hi[0], lo_hi[1]))
    n = v.get("count")
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ValueError(f"{fld}.count: must be a positive integer")
    if kind == "linspace":
        return [float(x) for x in np.linspace(lo_hi[0], lo_hi[1], n)]
    seed = v.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise ValueError(f"{fld}.seed: must be an integer")
    return [float(x) for x in np.random.default_rng(seed).uniform(lo_hi[0], lo_hi[1], n)]


def _check_value(fld: str, key: str, x: Any) -> Any:
    kind = VARY_KEYS[key]
    ok = {"int": isinstance(x, int) and not isinstance(x, bool),
          "real": isinstance(x, (int, float)) and not isinstance(x, bool),
          "bool": isinstance(x, bool), "str": isinstance(x, str)}[kind]
    if not ok:
        raise ValueError(f"{fld}: {x!r} is not a{'n' if kind == 'int' else ''} {kind}")
    if key in CHOICES and x not in CHOICES[key]:
        raise ValueError(f"{fld}: {x!r} not one of {CHOICES[key]}")
    return float(x) if kind == "real" else x


def _block(name: str, tbl: Any) -> dict[str, list[Any]]:
    if not isinstance(tbl, dict):
        raise ValueError(f"{name}: must be a table")
    out = {}
    for key, v in tbl.items():
        if key not in VARY_KEYS:
            raise ValueError(f"{name}.{key}: cannot be varied (known: {', '.join(VARY_KEYS)})")
        out[key] = [_check_value(f"{name}.{key}[{i}]", key, x) for i, x in enumerate(_values(f"{name}.{key}", v))]
    return out


def _fixed(c: dict[str, Any]) -> dict[str, Any]:
    fixed = {"engine": c.get("engine", "c"), "algorithm": c.get("algorithm", "astar"),
             "fly": c.get("fly", False), "aircraft": c.get("aircraft", "c172x")}
    for key in ("engine", "algorithm"):
        _check_value(f"campaign.{key}", key, fixed[key])
    if not isinstance(fixed["fly"], bool):
        raise ValueError("campaign.fly: must be true or false")
    from wxavoid.spec.sim.flight import AIRCRAFT

    if fixed["aircraft"] not in AIRCRAFT:
        raise ValueError(f"campaign.aircraft: {fixed['aircraft']!r} not one of {sorted(AIRCRAFT)}")
    return fixed


def _metrics(c: dict[str, Any]) -> tuple[str, ...] | None:
    if "metrics" not in c:
        return None
    m = c["metrics"]
    if not isinstance(m, list) or not all(isinstance(x, str) for x in m):
        raise ValueError("campaign.metrics: must be a list of metric names")
    for i, x in enumerate(m):
        if x not in METRICS and x not in FLY_METRICS:
            raise ValueError(f"campaign.metrics[{i}]: unknown metric {x!r} (known: {', '.join(METRICS + FLY_METRICS)})")
    return tuple(m)


def _base(c: dict[str, Any], doc: dict[str, Any], base_dir: Path) -> tuple[dict | None, dict | None]:
    from wxavoid.spec.sim.scenario import parse_sim_scenario
    from wxavoid.spec.sim.storms import check_storms

    if ("scenario" in c) == ("storms" in doc):
        raise ValueError("campaign.scenario: give either a base scenario file or a [storms] table (not both)")
    if "storms" in doc:
        return None, check_storms(doc["storms"])
    if not isinstance(c["scenario"], str):
        raise ValueError("campaign.scenario: must be a file name")
    path = (base_dir / c["scenario"]).resolve()
    try:
        base = loads(path.read_text(), str(path))
    except (OSError, WxaError) as exc:
        raise ValueError(f"campaign.scenario: cannot read {path}: {exc}") from None
    if isinstance(base, dict) and isinstance(base.get("weather_xml"), str):
        base["weather_xml"] = str((path.parent / base["weather_xml"]).resolve())
    try:
        parse_sim_scenario(base, path.parent)
    except ValueError as exc:
        raise ValueError(f"campaign.scenario: {path.name}: {exc}") from None
    return base, None


def parse_campaign(doc: dict[str, Any], base_dir: Path) -> Campaign:
    """Check a campaign document; ValueError names the bad key."""
    unknown = set(doc) - TOP_KEYS
    if unknown:
        raise ValueError(f"{sorted(unknown)[0]}: unknown table (known: {', '.join(sorted(TOP_KEYS))})")
    c = doc.get("campaign")
    if not isinstance(c, dict):
        raise ValueError("campaign: missing [campaign] table")
    bad = set(c) - CAMPAIGN_KEYS
    if bad:
        raise ValueError(f"campaign.{sorted(bad)[0]}: unknown key (known: {', '.join(sorted(CAMPAIGN_KEYS))})")
    base, storms = _base(c, doc, base_dir)
    grid, zipped = _block("grid", doc.get("grid", {})), _block("zip", doc.get("zip", {}))
    both = set(grid) & set(zipped)
    if both:
        raise ValueError(f"zip.{sorted(both)[0]}: also in [grid]")
    lengths = {len(v) for v in zipped.values()}
    if len(lengths) > 1:
        raise ValueError(f"zip: lists of different lengths ({', '.join(f'{k}: {len(v)}' for k, v in zipped.items())})")
    if storms is None and ("seed" in grid or "seed" in zipped):
        raise ValueError(f"{'grid' if 'seed' in grid else 'zip'}.seed: a seed needs a [storms] generator")
    name = c.get("name", "campaign")
    if not isinstance(name, str):
        raise ValueError("campaign.name: must be a string")
    return Campaign(name, base, storms, _fixed(c), _metrics(c), grid, zipped)


def load_campaign(path: str | Path) -> Campaign:
    p = Path(path)
    try:
        doc = tomllib.loads(p.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{p.name}: {exc}") from None
    return parse_campaign(doc, p.parent)
