"""Routes judged against the weather that really came (the study of `studies/real_weather.py`).

A route (lon/lat turn points or nodes) is flown at constant speed from its
start time along straight lines of the planner's frame; the flown track is
judged every 20 s against the observed scans nearest in time
(wxavoid.spec.ingest.scans.time_in_observed). The straight leg, persistence (the
newest scan alone, kept where it was), the one-shot plan from the newest two
scans, and the closed loop (`wxavoid replay`) are measured the same way."""

from __future__ import annotations

import math
from collections.abc import Sequence
from datetime import datetime

import numpy as np

from wxavoid.spec.core.frame import Aeqd
from wxavoid.spec.ingest.scans import Exposure, ObservedScan, time_in_observed


def flown_track(points: Sequence[Sequence[float]], aeqd: Aeqd, speed_mps: float,
                sample_m: float = 500.0) -> np.ndarray:
    """Rows (lon, lat, t_s): the polyline through `points` flown at `speed_mps` from t = 0, sampled
    every `sample_m` along straight lines of the frame `aeqd` (the planner's)."""
    xy = np.array([aeqd.forward(float(p[0]), float(p[1])) for p in points])
    rows, t = [], 0.0
    for a, b in zip(xy, xy[1:]):
        length = float(math.hypot(b[0] - a[0], b[1] - a[1]))
        steps = max(1, math.ceil(length / sample_m))
        for i in range(steps):
            f = i / steps
            lon, lat = aeqd.inverse(float(a[0] + f * (b[0] - a[0])), float(a[1] + f * (b[1] - a[1])))
            rows.append((lon, lat, t + f * length / speed_mps))
        t += length / speed_mps
    lon, lat = aeqd.inverse(float(xy[-1][0]), float(xy[-1][1]))
    rows.append((lon, lat, t))
    return np.array(rows)


def judge(points: Sequence[Sequence[float]], aeqd: Aeqd, speed_mps: float, start: datetime,
          scans: Sequence[ObservedScan], step_s: float = 20.0) -> Exposure:
    """The route flown from `start`, measured against the observed scans."""
    return time_in_observed(flown_track(points, aeqd, speed_mps), start, scans, step_s)
