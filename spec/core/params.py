"""Planner sizes (fixed at generation time) and run-time parameters.

`PlannerSpec` fixes the array sizes of the generated C and the parameter
defaults; `Params` is one plan's parameter set. Both are validated on
construction and name the bad field in their ValueError."""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import tomllib
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

from wxavoid.spec.core.errors import WxaError

from wxavoid.spec.core.constants import KT_TO_MPS, NM_TO_M


@dataclass(frozen=True)
class Range:
    """A numeric range; `lo_open`/`hi_open` exclude the bound itself."""

    lo: float
    hi: float
    unit: str
    lo_open: bool = False
    hi_open: bool = False

    def contains(self, v: float) -> bool:
        above = v > self.lo if self.lo_open else v >= self.lo
        below = v < self.hi if self.hi_open else v <= self.hi
        return above and below

    def text(self) -> str:
        return f"{'(' if self.lo_open else '['}{self.lo!r}, {self.hi!r}{')' if self.hi_open else ']'} {self.unit}".rstrip()


# Run-time parameter ranges, in validation order (WXA-REQ-003, WXA-REQ-026).
PARAM_RANGES: dict[str, Range] = {
    "d_corr_m": Range(100.0, 200000.0, "m"),
    "zeta_c": Range(0.0, 100.0, ""),
    "zeta_t": Range(0.0, 100.0, ""),
    "w_obstacle": Range(2.0, 1.0e12, ""),
    "epsilon": Range(0.0, 0.1, "", lo_open=True),
    "a_wmin_m2": Range(0.0, 1.0e13, "m^2"),
    "speed_mps": Range(1.0, 600.0, "m/s"),
}
OBSTACLE_TESTS: tuple[str, ...] = ("segment", "node")
SEARCHES: tuple[str, ...] = ("astar", "sweep")
"""The searches a spec may name (`search`): A* (WXA-REQ-020, -021) or the column sweep (WXA-REQ-038)."""
LOCAL_COORD_LIMIT_M = 1.0e8

# Generation-time size limits: field -> (min, max).
SIZE_LIMITS: dict[str, tuple[int, int]] = {
    "max_grid_side": (3, 255),
    "max_cells": (1, 512),
    "max_vertices": (3, 256),
    "max_forecasts": (1, 3),
    "max_intent": (1, 254),
}


def _check_real(field: str, v: object, rng: Range) -> float:
    """Type, finiteness (nonfinite) and range (param_range) of one number."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise WxaError("bad_scenario", field, f"must be a number, got {type(v).__name__}")
    x = float(v)
    if not math.isfinite(x):
        raise WxaError("nonfinite", field, f"must be finite, got {x!r}")
    if not rng.contains(x):
        raise WxaError("param_range", field, f"{x!r} outside {rng.text()}")
    return x


@dataclass(frozen=True)
class PlannerSpec:
    """Fixed sizes and parameter defaults of one generated planner."""

    name: str = "default"
    prefix: str = "wxa_"           # C identifier prefix of every exported symbol (macros: upper case)
    max_grid_side: int = 65        # nodes per grid side (odd); 1000 km legs need 55 at d_corr = 10 NM
    max_cells: int = 64            # cells per weather set
    max_vertices: int = 40         # vertices per cell, a closing vertex included
    max_forecasts: int = 3         # weather sets: t+dT, t+2dT, t+3dT
    max_intent: int = 8            # largest n_intent
    active_tol_m: float = 1.0      # m, distance within which `active` matches a grid node
    earth_radius_m: float = 6371008.8  # m, mean Earth radius of the spherical projection
    max_stack_bytes: int = 4096    # bytes, worst-case stack depth allowed per API call
    d_corr_m: float = 10.0 * NM_TO_M
    zeta_c: float = 0.5
    zeta_t: float = 0.5
    w_obstacle: float = 1.0e6
    epsilon: float = 0.05
    a_wmin_m2: float = 0.0
    speed_mps: float = 180.0 * KT_TO_MPS
    n_intent: int = 1
    obstacle_test: str = "segment"
    search: str = "astar"          # the one search the generated core holds: "astar" or "sweep" (SEARCHES)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.isidentifier() or not self.name.islower():
            raise ValueError(f"name: {self.name!r} must be a lower-case identifier")
        if not isinstance(self.prefix, str) or not re.fullmatch(r"[a-z][a-z0-9]{0,14}_", self.prefix):
            raise ValueError(f"prefix: {self.prefix!r} must be a lower-case C identifier prefix ending in '_' "
                             "(letters and digits, at most 16 characters, e.g. 'wxa_')")
        for f, (lo, hi) in SIZE_LIMITS.items():
            v = getattr(self, f)
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise ValueError(f"{f}: {v!r} outside [{lo}, {hi}] (integer)")
        if not isinstance(self.search, str) or self.search not in SEARCHES:
            raise ValueError(f"search: {self.search!r} not one of {SEARCHES}")
        if self.max_grid_side % 2 == 0:
            raise ValueError(f"max_grid_side: {self.max_grid_side} must be odd")
        if self.max_intent > self.max_grid_side - 1:
            raise ValueError(f"max_intent: {self.max_intent} outside [1, max_grid_side-1 = {self.max_grid_side - 1}]")
        _check_real("active_tol_m", self.active_tol_m, Range(0.0, 100.0, "m", lo_open=True))
        _check_real("earth_radius_m", self.earth_radius_m, Range(6.0e6, 7.0e6, "m"))
        if not isinstance(self.max_stack_bytes, int) or not 256 <= self.max_stack_bytes <= 1 << 20:
            raise ValueError(f"max_stack_bytes: {self.max_stack_bytes!r} outside [256, 1048576] (integer)")
        self.defaults().validated()

    def defaults(self) -> "Params":
        """The spec's default run-time parameters."""
        return Params(
            d_corr_m=self.d_corr_m, zeta_c=self.zeta_c, zeta_t=self.zeta_t,
            w_obstacle=self.w_obstacle, epsilon=self.epsilon, a_wmin_m2=self.a_wmin_m2,
            speed_mps=self.speed_mps, n_intent=self.n_intent, obstacle_test=self.obstacle_test,
            radar_rule=None, max_intent=self.max_intent,
        )

    @property
    def max_states(self) -> int:
        """States (node, incoming heading) of the largest grid: 4 headings per node."""
        return self.max_grid_side * self.max_grid_side * 4

    def digest(self) -> str:
        """Short content hash of the spec and the requirement table."""
        from wxavoid.spec.core.requirements import REQUIREMENTS

        payload = {"spec": asdict(self), "requirements": [(r.rid, r.text) for r in REQUIREMENTS],
                   "param_ranges": {k: asdict(v) for k, v in PARAM_RANGES.items()}}
        return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Params:
    """One plan's parameters; `radar_rule=None` means "on when previous is given"."""

    d_corr_m: float
    zeta_c: float
    zeta_t: float
    w_obstacle: float
    epsilon: float
    a_wmin_m2: float
    speed_mps: float
    n_intent: int
    obstacle_test: str
    radar_rule: bool | None
    max_intent: int

    def validated(self) -> "Params":
        """Check every field in WXA-REQ-026 order; raise ValueError naming it."""
        for name, rng in PARAM_RANGES.items():
            _check_real(name, getattr(self, name), rng)
        n = self.n_intent
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= self.max_intent:
            raise WxaError("param_range", "n_intent", f"{n!r} outside [1, {self.max_intent}] (integer)")
        if self.obstacle_test not in OBSTACLE_TESTS:
            raise WxaError("param_range", "obstacle_test", f"{self.obstacle_test!r} not one of {OBSTACLE_TESTS}")
        if self.radar_rule is not None and not isinstance(self.radar_rule, bool):
            raise WxaError("bad_scenario", "radar_rule", f"must be a bool, got {type(self.radar_rule).__name__}")
        return self

    def with_overrides(self, **kw: object) -> "Params":
        names = {f.name for f in fields(self)} - {"max_intent"}
        for k in kw:
            if k not in names:
                raise WxaError("bad_scenario", f"params.{k}", f"unknown parameter (known: {', '.join(sorted(names))})")
        return replace(self, **kw)  # type: ignore[arg-type]


# ---- spec files (TOML): the shipped specs in spec/specs/*.toml, a user spec via --spec-file / WXA_SPEC_FILE ----
SPEC_DIR = Path(__file__).resolve().parents[1] / "specs"
_TYPES = {"int": (int,), "float": (int, float), "str": (str,)}


def spec_from_dict(doc: dict[str, object], source: str = "spec") -> PlannerSpec:
    """A PlannerSpec from a TOML table: every key known and of its field's type; every value then
    validated by PlannerSpec (ValueError naming the key)."""
    kinds = {f.name: str(f.type) for f in fields(PlannerSpec)}
    kw: dict[str, object] = {}
    for key, v in doc.items():
        if key not in kinds:
            raise ValueError(f"{key}: unknown key in {source} (known: {', '.join(kinds)})")
        if isinstance(v, bool) or not isinstance(v, _TYPES[kinds[key]]):
            raise ValueError(f"{key}: must be {'a number' if kinds[key] == 'float' else 'an integer' if kinds[key] == 'int' else 'a string'}"
                             f" in {source}, got {v!r}")
        kw[key] = float(v) if kinds[key] == "float" else v  # type: ignore[arg-type]
    return PlannerSpec(**kw)  # type: ignore[arg-type]


def spec_from_toml(path: str | Path) -> PlannerSpec:
    """Read one spec file (keys: PlannerSpec's fields; `name` defaults to "default")."""
    p = Path(path)
    try:
        with p.open("rb") as f:
            doc = tomllib.load(f)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{p}: not TOML ({exc})") from None
    return spec_from_dict(doc, str(p))


def load_specs() -> dict[str, PlannerSpec]:
    """The shipped specs (spec/specs/<name>.toml, each file named after its spec), then the user spec
    file named by the environment variable WXA_SPEC_FILE (`make SPEC_FILE=...`), if any."""
    specs: dict[str, PlannerSpec] = {}
    for p in sorted(SPEC_DIR.glob("*.toml")):
        s = spec_from_toml(p)
        if s.name != p.stem:
            raise ValueError(f"name: {s.name!r} in {p} must equal the file name {p.stem!r}")
        specs[s.name] = s
    extra = os.environ.get("WXA_SPEC_FILE")
    if extra:
        s = spec_from_toml(extra)
        if s.name in specs and s != specs[s.name]:
            raise ValueError(f"name: {s.name!r} in {extra} is a shipped spec; choose another name")
        specs[s.name] = s
    return specs


SPECS: dict[str, PlannerSpec] = load_specs()
DEFAULT_SPEC = SPECS["default"]
SMALL_SPEC = SPECS["small"]
LARGE_SPEC = SPECS["large"]
