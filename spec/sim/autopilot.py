"""A simple autopilot for flying planned turn points (SI units, local frame).

Lateral: fly-by waypoint switching -- the active segment advances when the
along-track distance left to its end waypoint falls below the anticipation
distance R·tan(Δ/2) of the coming turn (wxavoid.spec.sim.turns, at the nominal bank) --
then a cross-track vector field (intercept angle up to 45°) gives a track
command, and the track error a bank command, limited to the bank limit.
Bank -> aileron is a PD loop on roll angle and rate.
Longitudinal: altitude -> pitch (PI on altitude, damping on climb rate,
pitch limited to ±10°), pitch -> elevator (PD), airspeed -> throttle (PI).
Bearings are clockwise from the local +y axis (north at the frame's centre);
positive bank turns right, positive cross-track error is right of the route.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wxavoid.spec.sim.turns import anticipation


def wrap_pi(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class Gains:
    bank_limit_deg: float = 25.0
    nominal_bank_deg: float = 20.0      # anticipation distance: turns are started for this bank
    bank_per_track: float = 2.0         # rad of bank per rad of track error
    intercept_deg: float = 45.0         # largest intercept angle of the vector field
    xte_scale_m: float = 800.0          # cross-track error giving half the intercept angle
    roll_rate_deg: float = 10.0         # the bank command changes at most this fast (deg/s)
    kp_roll: float = 4.0                # aileron (norm) per rad of bank error
    ki_roll: float = 1.0                # aileron per rad·s
    kd_roll: float = 0.8                # aileron per rad/s of roll rate
    kp_alt: float = 0.004               # rad of pitch per m of altitude error
    ki_alt: float = 0.0002              # rad of pitch per m·s
    kd_alt: float = 0.03                # rad of pitch per m/s of climb rate
    pitch_limit_deg: float = 10.0
    kp_pitch: float = 2.0               # elevator (norm) per rad of pitch error
    kd_pitch: float = 0.6               # elevator per rad/s of pitch rate
    kp_speed: float = 0.05              # throttle per m/s of airspeed error
    ki_speed: float = 0.005

    def __post_init__(self) -> None:
        if not 0.0 < self.nominal_bank_deg <= self.bank_limit_deg < 60.0:
            raise ValueError(f"bank_limit_deg: need 0 < nominal bank ({self.nominal_bank_deg}) <= bank limit "
                             f"({self.bank_limit_deg}) < 60")


class FlyBy:
    """Lateral guidance along a polyline of waypoints (local metres)."""

    def __init__(self, waypoints: np.ndarray, speed_mps: float, gains: Gains) -> None:
        wp = np.asarray(waypoints, dtype=np.float64)
        if wp.ndim != 2 or wp.shape[1] != 2 or len(wp) < 2:
            raise ValueError("waypoints: need at least two [x, y] points")
        seg = np.diff(wp, axis=0)
        keep = np.hypot(seg[:, 0], seg[:, 1]) > 1e-6
        self.wp = np.vstack([wp[:1], wp[1:][keep]])
        seg = np.diff(self.wp, axis=0)
        self.length = np.hypot(seg[:, 0], seg[:, 1])
        self.unit = seg / self.length[:, None]
        self.bearing = np.arctan2(self.unit[:, 0], self.unit[:, 1])
        turns = [abs(wrap_pi(b - a)) for a, b in zip(self.bearing, self.bearing[1:])]
        self.anticipate = [anticipation(speed_mps, gains.nominal_bank_deg, math.degrees(t)) for t in turns] + [0.0]
        self.g, self.i = gains, 0

    def geometry(self, pos: tuple[float, float]) -> tuple[float, float]:
        """(distance left along the active segment, cross-track error) at pos."""
        d = (pos[0] - self.wp[self.i, 0], pos[1] - self.wp[self.i, 1])
        u = self.unit[self.i]
        along = d[0] * u[0] + d[1] * u[1]
        return float(self.length[self.i] - along), float(d[0] * u[1] - d[1] * u[0])

    def update(self, pos: tuple[float, float]) -> tuple[float, bool]:
        """Advance the active segment if due; (cross-track error, route finished)."""
        left, xte = self.geometry(pos)
        while self.i < len(self.length) - 1 and left <= self.anticipate[self.i]:
            self.i += 1
            left, xte = self.geometry(pos)
        return xte, self.i == len(self.length) - 1 and left <= 0.0

    def bank_command(self, xte: float, track: float) -> float:
        """Bank (rad) from the cross-track error and the ground track bearing (rad)."""
        g = self.g
        cmd = self.bearing[self.i] - math.radians(g.intercept_deg) * (2.0 / math.pi) * math.atan(xte / g.xte_scale_m)
        lim = math.radians(g.bank_limit_deg)
        return max(-lim, min(lim, g.bank_per_track * wrap_pi(cmd - track)))


@dataclass
class Holds:
    """Altitude and airspeed hold, bank tracking: control surface commands (normalised)."""

    gains: Gains
    alt_m: float
    speed_mps: float
    elevator_trim: float
    throttle_trim: float
    pitch_trim: float
    _alt_int: float = 0.0
    _speed_int: float = 0.0
    _roll_int: float = 0.0
    _bank_cmd: float = 0.0

    def aileron(self, bank_cmd: float, bank: float, roll_rate: float, dt: float) -> float:
        g = self.gains
        step = math.radians(g.roll_rate_deg) * dt
        self._bank_cmd += max(-step, min(step, bank_cmd - self._bank_cmd))
        err = self._bank_cmd - bank
        self._roll_int = max(-0.2, min(0.2, self._roll_int + err * dt))
        return max(-1.0, min(1.0, g.kp_roll * err + g.ki_roll * self._roll_int - g.kd_roll * roll_rate))

    def elevator(self, alt: float, climb: float, pitch: float, pitch_rate: float, dt: float) -> float:
        g = self.gains
        err = self.alt_m - alt
        self._alt_int = max(-200.0, min(200.0, self._alt_int + err * dt))
        lim = math.radians(g.pitch_limit_deg)
        theta = self.pitch_trim + max(-lim, min(lim, g.kp_alt * err + g.ki_alt * self._alt_int - g.kd_alt * climb))
        return max(-1.0, min(1.0, self.elevator_trim - g.kp_pitch * (theta - pitch) + g.kd_pitch * pitch_rate))

    def throttle(self, speed: float, dt: float) -> float:
        g = self.gains
        err = self.speed_mps - speed
        self._speed_int = max(-50.0, min(50.0, self._speed_int + err * dt))
        return max(0.0, min(1.0, self.throttle_trim + g.kp_speed * err + g.ki_speed * self._speed_int))
