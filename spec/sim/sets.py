"""The weather sets one plan is judged against: the one time rule (docs/design.md §7).

The planner judges the move into column j ahead of its active node against set
min(j, F) (WXA-REQ-018). Each set is made for the columns it judges:

- the move into column j is flown within wxavoid.spec.core.timing.move_window(j, j);
- set k < F holds, for column k, every cell swept over that window (the hull of
  its forecast positions at both ends, each grown by the margin of its lead)
  and clipped to column k's strip of the leg, (c0 + k - 1)·d <= y <= (c0 + k)·d;
- set F holds the same for every group of columns F..J, the groups as narrow as
  the spec's cell limit allows (one column each when it can), so that no column
  is judged against the weather of another time.

Leads count from each source's data time (the age of the data included). A
source is one forecaster call (Alg. 7 on two observations, or persistence with
no earlier observation). Rings are in the leg's metric frame; the caller maps
them to the planner's frame. The same function makes the sets of
`wxavoid plan --scans` (wxavoid.spec.ingest.leg_plan) and of every replan of the closed
loop (wxavoid.spec.sim.loop)."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from wxavoid.spec.core.frame import LegFrame
from wxavoid.spec.core.timing import Margin, move_window
from wxavoid.spec.geometry import clip_convex, convex_clean, signed_area

Forecaster = Callable[..., list[list[np.ndarray]]]
"""Alg. 7 with the signature of wxavoid.spec.core.forecast.forecast."""

_OCTAGON = np.array([(math.cos(a), math.sin(a)) for a in np.arange(8) * (math.pi / 4.0) + math.pi / 8.0])
_OCTAGON_SCALE = 1.0 / math.cos(math.pi / 8.0)   # the octagon circumscribes the unit circle


@dataclass(frozen=True)
class Source:
    """One forecaster call: `latest` observed at `data_time_s`, `earlier` `T_s` before it (empty:
    persistence, the cells stay where they are)."""

    earlier: Sequence[np.ndarray]
    latest: Sequence[np.ndarray]
    T_s: float
    data_time_s: float


@dataclass(frozen=True)
class Columns:
    """Where and when a plan flies: the active node's column c0 of an n-column grid of spacing d
    along the leg frame, reached at `start_s` (the sources' clock), flown at `speed_mps`."""

    frame: LegFrame
    c0: int
    n: int
    spacing_m: float
    speed_mps: float
    start_s: float

    @property
    def ahead(self) -> int:
        return self.n - 1 - self.c0


def _grown_points(ring: np.ndarray, by_m: float) -> np.ndarray:
    """Points whose hull is the ring grown outward by at least `by_m` everywhere (its Minkowski sum
    with the octagon circumscribing a circle of that radius); the ring itself for by_m <= 0."""
    if by_m <= 0.0:
        return ring
    return (ring[:, None, :] + (by_m * _OCTAGON_SCALE) * _OCTAGON[None, :, :]).reshape(-1, 2)


def swept(r0: np.ndarray, r1: np.ndarray, m0: float, m1: float) -> np.ndarray | None:
    """The cell over a window: the hull of its positions at both ends, each grown by its margin."""
    return convex_clean(np.vstack([_grown_points(r0, m0), _grown_points(r1, m1)]))


def strip(frame: LegFrame, y0: float, y1: float) -> np.ndarray:
    """The strip y0 <= y <= y1 of the leg frame (x over ±L), a CCW ring of the frame's metres."""
    w = max(frame.length, 1.0)
    ring = np.array([frame.from_leg(x, y) for x, y in ((-w, y0), (-w, y1), (w, y1), (w, y0))])
    return ring if signed_area(ring) > 0.0 else ring[::-1]


def column_groups(first: int, last: int, size: int) -> list[tuple[int, int]]:
    """Columns first..last in consecutive groups of `size` (the last group may be shorter)."""
    return [(a, min(a + size - 1, last)) for a in range(first, last + 1, size)]


class _Positions:
    """Alg. 7 positions of a source's latest cells at a lead after its data time, one forecaster call
    per distinct lead (window ends repeat across the groupings tried)."""

    def __init__(self, forecaster: Forecaster, src: Source, frame: LegFrame) -> None:
        self.forecaster, self.src, self.frame = forecaster, src, frame
        self.memo: dict[float, list[np.ndarray]] = {}
        self.spans: dict[float, tuple[np.ndarray, np.ndarray]] = {}

    def span(self, lead_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Per cell, the (lowest, highest) distance along the leg of its vertices at `lead_s`, m."""
        if lead_s not in self.spans:
            along = [_along(self.frame, r) for r in self.at(lead_s)]
            self.spans[lead_s] = (np.array([a.min() for a in along]), np.array([a.max() for a in along]))
        return self.spans[lead_s]

    def at(self, lead_s: float) -> list[np.ndarray]:
        if not len(self.src.latest):
            return []
        if lead_s not in self.memo:
            s = self.src
            self.memo[lead_s] = self.forecaster(list(s.earlier), list(s.latest), s.T_s, 1.0, n=1,
                                                lead_s=lead_s - 1.0)[0]
        return self.memo[lead_s]


def _window(cols: Columns, src: Source, a: int, b: int) -> tuple[float, float]:
    """The leads (s after the source's data time) at which the moves into columns a..b ahead begin and end."""
    w0, w1 = move_window(a, b, cols.spacing_m, cols.speed_mps)
    return cols.start_s + w0 - src.data_time_s, cols.start_s + w1 - src.data_time_s


def _reach(frame: LegFrame) -> float:
    """How far along the leg the octagon of radius 1 reaches (its support in the leg's direction)."""
    return float(np.max(_OCTAGON @ np.array([frame.ux, frame.uy]))) * _OCTAGON_SCALE


def _meeting(cols: Columns, p: _Positions, t0: float, t1: float, margin: Margin, y0: float, y1: float) -> np.ndarray:
    """Per cell: does the cell swept over [t0, t1] and grown meet the strip y0..y1? Exactly when its
    y-range does (the cell is convex, the strip a slab): the two positions' ranges widened by the margins."""
    if not len(p.src.latest):
        return np.zeros(0, dtype=bool)
    (lo0, hi0), (lo1, hi1) = p.span(t0), p.span(t1)
    r = _reach(cols.frame)
    lo = np.minimum(lo0 - r * margin.at(t0), lo1 - r * margin.at(t1))
    hi = np.maximum(hi0 + r * margin.at(t0), hi1 + r * margin.at(t1))
    return (lo <= y1) & (hi >= y0)


def _count(cols: Columns, pos: Sequence[_Positions], groups: Sequence[tuple[int, int]], margin: Margin) -> int:
    """How many cells meet their group's strip (_meeting): the pieces a grouping makes, up to slivers."""
    d, n = cols.spacing_m, 0
    for a, b in groups:
        for p in pos:
            t0, t1 = _window(cols, p.src, a, b)
            n += int(np.count_nonzero(_meeting(cols, p, t0, t1, margin, (cols.c0 + a - 1) * d, (cols.c0 + b) * d)))
    return n


def _along(frame: LegFrame, ring: np.ndarray) -> np.ndarray:
    """The ring's vertices' distance along the leg (the leg frame's y), m."""
    return (ring[:, 0] - frame.sx) * frame.ux + (ring[:, 1] - frame.sy) * frame.uy


def pieces(cols: Columns, pos: Sequence[_Positions], groups: Sequence[tuple[int, int]],
           margin: Margin) -> list[tuple[int, int, np.ndarray]]:
    """(source index, latest cell index, ring): per group [a, b] of columns ahead, each cell swept
    over the group's move window and clipped to the group's strip."""
    d, out = cols.spacing_m, []
    for a, b in groups:
        y0, y1 = (cols.c0 + a - 1) * d, (cols.c0 + b) * d
        band = strip(cols.frame, y0, y1)
        for s, p in enumerate(pos):
            t0, t1 = _window(cols, p.src, a, b)
            m0, m1 = margin.at(t0), margin.at(t1)
            meets = _meeting(cols, p, t0, t1, margin, y0, y1)
            for i, (r0, r1) in enumerate(zip(p.at(t0), p.at(t1))):
                if not meets[i]:
                    continue
                hull = swept(r0, r1, m0, m1)
                piece = None if hull is None else clip_convex(hull, band)
                if piece is not None:
                    out.append((s, i, piece))
    return out


def weather_sets(cols: Columns, sources: Sequence[Source], n_sets: int, forecaster: Forecaster,
                 margin: Margin, max_cells: int) -> list[list[tuple[int, int, np.ndarray]]]:
    """Per set 1..F (F = min(n_sets, columns ahead)), (source, cell, ring) of every cell it holds
    (module docstring). The last set's groups are the narrowest whose count of pieces (_count) fits
    `max_cells`; the widest grouping (one group) is kept even when it does not, for the caller to
    refuse or reduce."""
    if cols.ahead < 1:
        raise ValueError(f"c0: the active column {cols.c0} leaves no column ahead on a grid of {cols.n}")
    pos = [_Positions(forecaster, src, cols.frame) for src in sources]
    f = min(n_sets, cols.ahead)
    sets = [pieces(cols, pos, [(k, k)], margin) for k in range(1, f)]
    size = 1
    while size < cols.ahead - f + 1 and _count(cols, pos, column_groups(f, cols.ahead, size), margin) > max_cells:
        size += 1
    sets.append(pieces(cols, pos, column_groups(f, cols.ahead, size), margin))
    return sets
