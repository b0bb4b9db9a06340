"""Metrics of one planned path, as the thesis's §4.2-§4.3 compare them.

A result (wxavoid.spec.core.result.format_result) holds `path_nodes` in grid
coordinates [col, row] (fractional for off-grid NLP paths); with the grid
spacing d and mid = (n - 1) / 2 the leg-frame point is x = (row - mid) d
(lateral), y = col d (along track)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any


@dataclass(frozen=True)
class PathMetrics:
    length_km: float           # flown length of the plan
    ratio: float               # length / direct leg
    corridor_km2: float        # integral of |lateral offset| along the path (the corridor cost's measure)
    max_offset_km: float       # largest lateral offset
    outside_km: float          # length flown with |offset| > d_corr (airspace violation)
    heading_changes: int       # direction changes between consecutive moves
    through_weather: bool
    cost: float

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def leg_points(res: dict[str, Any]) -> list[tuple[float, float]]:
    """The path's nodes in the leg frame (m): (lateral, along)."""
    n, d = int(res["grid"]["n"]), float(res["grid"]["spacing_m"])
    mid = (n - 1) / 2.0
    return [((float(r) - mid) * d, float(c) * d) for c, r in res["path_nodes"]]


def _outside(xa: float, xb: float, seg: float, dc: float) -> float:
    """Length of a straight segment whose |lateral offset| exceeds dc (offsets linear along it)."""
    if seg <= 0.0:
        return 0.0
    k = 400
    inside = sum(1 for i in range(k) if abs(xa + (xb - xa) * (i + 0.5) / k) > dc)
    return seg * inside / k


def heading_changes(pts: list[tuple[float, float]]) -> int:
    moves = [(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]) if (a != b)]
    out = 0
    for (ax, ay), (bx, by) in zip(moves, moves[1:]):
        cross = ax * by - ay * bx
        dot = ax * bx + ay * by
        if abs(math.atan2(cross, dot)) > 1e-6:
            out += 1
    return out


def path_metrics(res: dict[str, Any], d_corr_m: float) -> PathMetrics:
    pts = leg_points(res)
    length = corr = outside = 0.0
    for (xa, ya), (xb, yb) in zip(pts, pts[1:]):
        seg = math.hypot(xb - xa, yb - ya)
        length += seg
        corr += 0.5 * (abs(xa) + abs(xb)) * seg if xa * xb >= 0.0 else 0.5 * (xa * xa + xb * xb) / (abs(xa) + abs(xb)) * seg
        outside += _outside(xa, xb, seg, d_corr_m)
    n, d = int(res["grid"]["n"]), float(res["grid"]["spacing_m"])
    direct = (n - 1) * d
    return PathMetrics(length / 1000.0, length / direct, corr / 1.0e6, max(abs(x) for x, _ in pts) / 1000.0,
                       outside / 1000.0, heading_changes(pts), bool(res["through_weather"]), float(res["cost"]))
