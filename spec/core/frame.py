"""Coordinate frames (WXA-REQ-008, WXA-REQ-009).

geo (lon, lat degrees) --AEQD--> local (x east, y north, metres)
local --rotation--> leg frame (x right of track, y along track, origin at source).

Every formula here is mirrored operation by operation in the generated C, so
the two agree bit for bit; the trigonometry is wxavoid.spec.core.trig's (WXA-REQ-036, the
same operations in both, no libm), the rest +, -, *, / and sqrt, never numpy."""

from __future__ import annotations

import math
from dataclasses import dataclass

from wxavoid.spec.core.constants import DEG2RAD, RAD2DEG
from wxavoid.spec.core.trig import asin, atan2, sin_cos
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import LOCAL_COORD_LIMIT_M


@dataclass(frozen=True)
class Aeqd:
    """Spherical azimuthal-equidistant projection centred at (lon0, lat0) radians."""

    lon0: float
    sin_lat0: float
    cos_lat0: float
    radius: float

    @staticmethod
    def at_midpoint(src: tuple[float, float], dst: tuple[float, float], radius: float) -> "Aeqd":
        """Centre at the great-circle midpoint of two (lon, lat) points in degrees."""
        lam1, phi1 = src[0] * DEG2RAD, src[1] * DEG2RAD
        lam2, phi2 = dst[0] * DEG2RAD, dst[1] * DEG2RAD
        s1, c1 = sin_cos(phi1)
        sl1, cl1 = sin_cos(lam1)
        s2, c2 = sin_cos(phi2)
        sl2, cl2 = sin_cos(lam2)
        mx = c1 * cl1 + c2 * cl2
        my = c1 * sl1 + c2 * sl2
        mz = s1 + s2
        lat0 = atan2(mz, math.sqrt(mx * mx + my * my))
        lon0 = atan2(my, mx)
        return Aeqd(lon0, *sin_cos(lat0), radius)

    def forward(self, lon_deg: float, lat_deg: float) -> tuple[float, float]:
        phi = lat_deg * DEG2RAD
        dlam = lon_deg * DEG2RAD - self.lon0
        sp, cp = sin_cos(phi)
        sdl, cdl = sin_cos(dlam)
        e = cp * sdl
        n = self.cos_lat0 * sp - self.sin_lat0 * cp * cdl
        cosc = self.sin_lat0 * sp + self.cos_lat0 * cp * cdl
        s = math.sqrt(e * e + n * n)            # sin(c)
        if s == 0.0:
            return (0.0, 0.0)                   # only the centre: for |lat| <= 90 nothing else gives s == 0

        k = atan2(s, cosc) / s * self.radius
        return (k * e, k * n)

    def inverse(self, x: float, y: float) -> tuple[float, float]:
        rho = math.sqrt(x * x + y * y)
        if rho == 0.0:
            return (self.lon0 * RAD2DEG, atan2(self.sin_lat0, self.cos_lat0) * RAD2DEG)
        c = rho / self.radius
        sc, cc = sin_cos(c)
        arg = cc * self.sin_lat0 + y * sc * self.cos_lat0 / rho
        arg = min(1.0, max(-1.0, arg))
        phi = asin(arg)
        lam = self.lon0 + atan2(x * sc, rho * self.cos_lat0 * cc - y * self.sin_lat0 * sc)
        lon = lam * RAD2DEG
        if lon > 180.0:
            lon = lon - 360.0
        elif lon < -180.0:
            lon = lon + 360.0
        return (lon, phi * RAD2DEG)


@dataclass(frozen=True)
class LegFrame:
    """Rotation/translation between the local frame and the leg frame."""

    sx: float
    sy: float
    ux: float      # unit vector along track
    uy: float
    length: float  # L, metres

    @staticmethod
    def between(src: tuple[float, float], dst: tuple[float, float]) -> "LegFrame":
        dx, dy = dst[0] - src[0], dst[1] - src[1]
        length = math.sqrt(dx * dx + dy * dy)
        if length == 0.0:
            return LegFrame(src[0], src[1], 0.0, 1.0, 0.0)
        return LegFrame(src[0], src[1], dx / length, dy / length, length)

    def to_leg(self, px: float, py: float) -> tuple[float, float]:
        rx, ry = px - self.sx, py - self.sy
        return (rx * self.uy - ry * self.ux, rx * self.ux + ry * self.uy)

    def from_leg(self, x: float, y: float) -> tuple[float, float]:
        return (self.sx + x * self.uy + y * self.ux, self.sy - x * self.ux + y * self.uy)


def project(source: tuple[float, float], target: tuple[float, float], p: tuple[float, float], radius: float,
            inverse: bool = False) -> tuple[float, float]:
    """The projection wxa_plan uses for a geo leg source->target (AEQD at its great-circle midpoint,
    WXA-REQ-034): lon/lat degrees -> metres, or back with inverse=True (C: wxa_project / wxa_unproject),
    so forecasts (metres, wxavoid.spec.core.forecast) and plans (lon/lat) run on the same data. Checks in this
    order: source, target (finite, |lon| <= 180, |lat| <= 90), then p (the same, or finite metres within
    the local coordinate limit for inverse): ValueError naming the argument (C: nonfinite /
    coordinate_range)."""
    checks = [("source", source, (180.0, 90.0)), ("target", target, (180.0, 90.0)),
              ("p", p, (LOCAL_COORD_LIMIT_M, LOCAL_COORD_LIMIT_M) if inverse else (180.0, 90.0))]
    for name, q, lims in checks:
        for axis in (0, 1):
            v = float(q[axis])
            if not math.isfinite(v):
                raise WxaError("nonfinite", f"{name}[{axis}]", f"must be finite, got {v!r}")
            if not -lims[axis] <= v <= lims[axis]:
                raise WxaError("coordinate_range", f"{name}[{axis}]", f"{v!r} outside [{-lims[axis]!r}, {lims[axis]!r}]")
    a = Aeqd.at_midpoint(source, target, radius)
    return a.inverse(float(p[0]), float(p[1])) if inverse else a.forward(float(p[0]), float(p[1]))
