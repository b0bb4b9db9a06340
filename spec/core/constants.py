"""Numerical constants shared by the reference, the code generator (emitted into the C as
exact doubles) and every Python-only planner: each is defined here once."""

from __future__ import annotations

import math

SQRT2 = math.sqrt(2.0)
"""Length factor of a ±45° grid move."""
TWIST = (0.0, math.sin(math.pi / 8.0), math.sin(math.pi / 4.0))
"""sin(θ/2) for a turn of k·45° between grid moves, k = 0, 1, 2 (docs/design.md, Cost)."""
DEG2RAD = math.pi / 180.0
RAD2DEG = 180.0 / math.pi
NM_TO_M = 1852.0
KT_TO_MPS = 1852.0 / 3600.0
KMH_TO_MPS = 1.0 / 3.6
GATE_MPS = 40.0
"""Forecast matching gate, m/s (144 km/h): faster than thunderstorm cells move (WXA-REQ-028)."""
