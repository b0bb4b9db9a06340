"""Weather model of the simulator: convex cells, static or moving with a
constant velocity, in the leg's local metric frame (x east, y north, metres).

A cell's ring is given at a reference time `at_s`; at time t it is the ring
moved by velocity*(t - at_s), and it exists only for t_on_s <= t < t_off_s
(a cell that appears or vanishes between two ground snapshots, §4.4.1).

The polygon helpers (convex clean-up, clipping, circles) are wxavoid.spec.geometry's."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from wxavoid.spec.core.cells import make_cell
from wxavoid.spec.geometry import MIN_AREA_M2, convex_clean


@dataclass(frozen=True)
class MovingCell:
    """A convex cell; `ring` (CCW, metres) holds at time `at_s`."""

    ring: np.ndarray
    velocity: tuple[float, float] = (0.0, 0.0)   # m/s, local frame
    at_s: float = 0.0
    t_on_s: float = -math.inf
    t_off_s: float = math.inf
    name: str = ""

    def exists(self, t: float) -> bool:
        return self.t_on_s <= t < self.t_off_s

    def at(self, t: float) -> np.ndarray | None:
        """The ring at time t, or None when the cell does not exist then."""
        if not self.exists(t):
            return None
        dt = t - self.at_s
        return self.ring + np.array([self.velocity[0] * dt, self.velocity[1] * dt])

    def centre(self, t: float) -> tuple[float, float]:
        """Vertex mean at time t (existence ignored): for plotting tracks."""
        c = self.ring.mean(axis=0)
        dt = t - self.at_s
        return (float(c[0] + self.velocity[0] * dt), float(c[1] + self.velocity[1] * dt))


def snapshot(cells: Sequence[MovingCell], t: float) -> list[np.ndarray]:
    """The true weather at time t: every existing cell's ring."""
    out = []
    for c in cells:
        r = c.at(t)
        if r is not None:
            out.append(r)
    return out


def make_moving_cell(fld: str, ring: np.ndarray, velocity: tuple[float, float] = (0.0, 0.0),
                     at_s: float = 0.0, t_on_s: float = -math.inf, t_off_s: float = math.inf,
                     name: str = "") -> MovingCell:
    """Check and normalise one cell; ValueError names `fld`."""
    if ring.ndim != 2 or ring.shape[1] != 2 or len(ring) < 3:
        raise ValueError(f"{fld}: needs at least 3 vertices")
    if not np.all(np.isfinite(ring)):
        raise ValueError(f"{fld}: vertices must be finite")
    for v, name_ in ((velocity[0], "velocity"), (velocity[1], "velocity"), (at_s, "at_s")):
        if not math.isfinite(v):
            raise ValueError(f"{fld}.{name_}: must be finite")
    if not t_on_s < t_off_s:
        raise ValueError(f"{fld}: t_on_s ({t_on_s}) must be before t_off_s ({t_off_s})")
    pts = ring[:-1] if len(ring) > 3 and np.array_equal(ring[0], ring[-1]) else ring
    shape = make_cell([float(v) for v in pts[:, 0]], [float(v) for v in pts[:, 1]])
    if isinstance(shape, str):
        raise ValueError(f"{fld}: {'is degenerate' if shape == 'cell_degenerate' else 'is not convex'}")
    clean = convex_clean(pts)
    if clean is None:
        raise ValueError(f"{fld}: is degenerate (area below {MIN_AREA_M2} m^2)")
    return MovingCell(clean, (float(velocity[0]), float(velocity[1])), float(at_s),
                      float(t_on_s), float(t_off_s), name)
