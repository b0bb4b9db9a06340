"""When each weather set is flown: the time rule between the weather and the planner (docs/design.md §7).

The planner judges the move into column j (j = 1 .. J columns ahead of the
active node) against weather set min(j, F) (WXA-REQ-018). Every move advances
one column and is d (0°) or √2·d (±45°) long, so at speed v the move into
column j is flown, counted from the active node, no earlier than (j−1)·d/v
and no later than j·√2·d/v. A set is therefore valid over an interval, not at
an instant:

    set k < F:  [(k−1)·d/v,  k·√2·d/v]      (column k)
    set F:      [(F−1)·d/v,  J·√2·d/v]      (columns F .. J)

and the forecaster makes set k as the cells' hull over that whole interval
(the cell at both ends, which for a cell moving at a constant velocity holds
it at every moment between). Columns are then judged against weather valid
at every ETA they can have, not at one of them; F = min(max_forecasts, J).
The caller adds the plan's own offset (data age, time to the active node)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from wxavoid.spec.core.constants import SQRT2

HORIZON_S = 3600.0      # s: how far after its data time an Alg. 7 extrapolation of 15-min composites is trusted
MARGIN_BASE_M = 2000.0  # m: margin of a forecast cell at lead 0 (one 2 km composite pixel)
CLEARANCE_GROWTH_MPS = 10.0  # m/s: extra clearance per second of lead before a route is called clear (below)
MARGIN_GROWTH_MPS = 5.0  # m/s: added per second of lead (Alg. 7's median error growth, studies/nowcast_opera.py)
MARGIN_LADDER = (1.0, 0.5, 0.0)  # fractions of the growth a plan tries in turn (Margin.ladder)


@dataclass(frozen=True)
class Margin:
    """How far a forecast cell is grown for a lead after its data time (docs/design.md §7):
    base_m + growth_mps · lead."""

    base_m: float = MARGIN_BASE_M
    growth_mps: float = MARGIN_GROWTH_MPS

    def __post_init__(self) -> None:
        for name in ("base_m", "growth_mps"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0.0):
                raise ValueError(f"margin.{name}: must be a finite number >= 0, got {v!r}")

    def at(self, lead_s: float) -> float:
        """The margin, m, at `lead_s` s after the data time (a negative lead counts as 0)."""
        return self.base_m + self.growth_mps * max(lead_s, 0.0)

    def ladder(self) -> tuple["Margin", ...]:
        """The margins a closed-loop replan tries in turn, widest first: this one, then its growth
        scaled by each fraction of MARGIN_LADDER (the base kept, repeats left out). The replan takes the
        first whose route is clear of its cells, else the last one's (docs/design.md, Margin): the
        widest berth the weather leaves and, where none is clear, the route judged against the cells
        least grown, so that a margin ring never costs what a cell's core costs. A one-shot plan keeps
        its full margin: it flies the route without seeing the weather again."""
        out: list[Margin] = []
        for f in MARGIN_LADDER:
            m = Margin(self.base_m, self.growth_mps * f)
            if m not in out:
                out.append(m)
        return tuple(out)


NO_MARGIN = Margin(0.0, 0.0)


def clearance_m(lead_s: float, growth_mps: float = CLEARANCE_GROWTH_MPS) -> float:
    """How far a route must pass from the (margin-grown) forecast cells at `lead_s` after the data time
    to be called clear: the margin holds Alg. 7's median miss; this adds the rest up to its 90th
    percentile (measured on the OPERA sequence of 2018-08-24, studies/nowcast_opera.py: the
    median miss grows at 4.6 m/s of lead, the 90th percentile at 14.9 m/s)."""
    return growth_mps * max(lead_s, 0.0)


def move_window(first: int, last: int, spacing_m: float, speed_mps: float) -> tuple[float, float]:
    """(earliest, latest) s after the active node at which the moves into columns first..last ahead are
    flown: no earlier than (first-1)·d/v (every move before straight), no later than last·√2·d/v."""
    return float(first - 1) * (spacing_m / speed_mps), float(last) * (SQRT2 * spacing_m / speed_mps)


def set_windows(columns_ahead: int, spacing_m: float, speed_mps: float, max_sets: int) -> list[tuple[float, float]]:
    """[(t_from_s, t_to_s)] of sets 1..F, seconds after the active node (module docstring)."""
    if columns_ahead < 1:
        raise ValueError(f"columns_ahead: must be >= 1, got {columns_ahead}")
    if not (math.isfinite(spacing_m) and spacing_m > 0.0 and math.isfinite(speed_mps) and speed_mps > 0.0):
        raise ValueError(f"spacing_m, speed_mps: must be finite and > 0, got {spacing_m!r}, {speed_mps!r}")
    f = min(max_sets, columns_ahead)
    out = [move_window(k, k, spacing_m, speed_mps) for k in range(1, f)]
    out.append(move_window(f, columns_ahead, spacing_m, speed_mps))
    return out


def set_of_column(column: int, n_sets: int) -> int:
    """The 1-based weather set that judges the move into `column` (>= 1) ahead: min(column, F)."""
    return min(column, n_sets)
