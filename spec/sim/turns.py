"""Turn geometry on paper: can an aircraft fly the grid's turns fly-by?

A coordinated level turn at true airspeed v and bank φ has radius
R = v² / (g tan φ). Flying by a waypoint where the track turns by Δ, the turn
starts (and ends) at the anticipation distance A = R·tan(Δ/2) from it, and
the arc passes R·(1 - cos(Δ/2)) inside the corner (the cross-track error a
perfect fly-by makes). A grid
segment is at least one spacing d long and may have turns at both ends, so a
turn is flyable without overlapping the next one when A < d/2; the smallest
flyable spacing is 2·A. On the grid Δ = 45° (0° <-> ±45°) or 90° (+45° <-> -45°).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

G0 = 9.80665            # m/s², standard gravity


def turn_radius(speed_mps: float, bank_deg: float) -> float:
    """R = v² / (g tan φ), metres."""
    if not speed_mps > 0.0:
        raise ValueError(f"speed_mps: {speed_mps!r} must be positive")
    if not 0.0 < bank_deg < 90.0:
        raise ValueError(f"bank_deg: {bank_deg!r} outside (0, 90)")
    return speed_mps * speed_mps / (G0 * math.tan(math.radians(bank_deg)))


def anticipation(speed_mps: float, bank_deg: float, turn_deg: float) -> float:
    """A = R·tan(Δ/2): where a fly-by turn of Δ degrees starts before the waypoint, metres."""
    if not 0.0 <= turn_deg < 180.0:
        raise ValueError(f"turn_deg: {turn_deg!r} outside [0, 180)")
    return turn_radius(speed_mps, bank_deg) * math.tan(math.radians(turn_deg) / 2.0)


def corner_cut(speed_mps: float, bank_deg: float, turn_deg: float) -> float:
    """R·(1 - cos(Δ/2)): how far inside the corner the fly-by arc passes the route, metres."""
    return turn_radius(speed_mps, bank_deg) * (1.0 - math.cos(math.radians(turn_deg) / 2.0))


@dataclass(frozen=True)
class TurnCheck:
    speed_mps: float
    bank_deg: float
    spacing_m: float
    radius_m: float
    anticipation_45_m: float
    anticipation_90_m: float
    flyable_45: bool             # A(45°) < d/2
    flyable_90: bool             # A(90°) < d/2
    min_spacing_45_m: float      # 2·A(45°)
    min_spacing_90_m: float

    def text(self) -> str:
        kt = self.speed_mps / (1852.0 / 3600.0)
        return (f"turns on paper: v = {kt:.0f} kt, bank {self.bank_deg:.0f}° -> R = {self.radius_m:.0f} m; "
                f"fly-by anticipation 45°: {self.anticipation_45_m:.0f} m, 90°: {self.anticipation_90_m:.0f} m; "
                f"corner cut 45°: {corner_cut(self.speed_mps, self.bank_deg, 45.0):.0f} m, 90°: "
                f"{corner_cut(self.speed_mps, self.bank_deg, 90.0):.0f} m; spacing d = {self.spacing_m:.0f} m: 45° {'flyable' if self.flyable_45 else 'NOT flyable'}, "
                f"90° {'flyable' if self.flyable_90 else 'NOT flyable'} (A < d/2); smallest flyable d: "
                f"{self.min_spacing_45_m:.0f} m (45°), {self.min_spacing_90_m:.0f} m (90°)")


def check_turns(speed_mps: float, bank_deg: float, spacing_m: float) -> TurnCheck:
    """Is a fly-by turn of 45° (and 90°) flyable at grid spacing d? (see the module docstring)"""
    if not spacing_m > 0.0:
        raise ValueError(f"spacing_m: {spacing_m!r} must be positive")
    a45, a90 = anticipation(speed_mps, bank_deg, 45.0), anticipation(speed_mps, bank_deg, 90.0)
    return TurnCheck(speed_mps, bank_deg, spacing_m, turn_radius(speed_mps, bank_deg), a45, a90,
                     a45 < spacing_m / 2.0, a90 < spacing_m / 2.0, 2.0 * a45, 2.0 * a90)
