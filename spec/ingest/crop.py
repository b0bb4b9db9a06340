"""Areas to keep cells in: an explicit `lon0,lat0,lon1,lat1` box, or a leg's
grid extent plus a margin.

The leg's grid (README "Rules shared by both engines") spans x in
+-(n-1)/2*d laterally and y in [0, L] along the leg, in the planner's own
frame (wxavoid.spec.core.frame: AEQD at the leg's midpoint, then the leg frame). Its
boundary, widened by the margin on every side, is sampled and mapped back to
lon/lat; the box is the lon/lat bounds of those samples."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.ingest.errors import BadArgumentError
from wxavoid.spec.core.params import DEFAULT_SPEC, PlannerSpec
from wxavoid.spec.core.problem import leg_grid
from wxavoid.spec.core.scenario import spacing_request

Bbox = tuple[float, float, float, float]
MARGIN_M = 20000.0
PAD_M = 1.0            # on top of the margin, so that rounding never leaves a grid node outside
_SAMPLES = 64


def parse_bbox(text: str) -> Bbox:
    """`lon0,lat0,lon1,lat1` (degrees, lon0 < lon1, lat0 < lat1)."""
    try:
        v = tuple(float(s) for s in text.split(","))
    except ValueError:
        raise BadArgumentError("bbox", f"{text!r} is not four numbers lon0,lat0,lon1,lat1") from None
    if len(v) != 4 or not all(math.isfinite(x) for x in v):
        raise BadArgumentError("bbox", f"{text!r} is not four finite numbers lon0,lat0,lon1,lat1")
    lon0, lat0, lon1, lat1 = v
    if not (-180.0 <= lon0 < lon1 <= 180.0 and -90.0 <= lat0 < lat1 <= 90.0):
        raise BadArgumentError("bbox", f"{text!r} needs -180 <= lon0 < lon1 <= 180 and -90 <= lat0 < lat1 <= 90")
    return (lon0, lat0, lon1, lat1)


def _leg_point(doc: dict[str, Any], key: str) -> tuple[float, float]:
    p = doc.get(key)
    if not isinstance(p, list) or len(p) != 2 or not all(isinstance(c, (int, float)) for c in p):
        raise BadArgumentError(f"leg.{key}", "must be [lon, lat]")
    return (float(p[0]), float(p[1]))


def leg_bbox(doc: dict[str, Any], margin_m: float = MARGIN_M, spec: PlannerSpec = DEFAULT_SPEC) -> Bbox:
    """Lon/lat box of a scenario leg's grid widened by margin_m on every side."""
    if doc.get("frame", "geo") != "geo":
        raise BadArgumentError("leg.frame", "a leg for cropping must be in lon/lat (frame geo)")
    src, dst = _leg_point(doc, "source"), _leg_point(doc, "target")
    d_corr = spacing_request(doc.get("params", {}), spec)
    aeqd = Aeqd.at_midpoint(src, dst, spec.earth_radius_m)
    leg = LegFrame.between(aeqd.forward(*src), aeqd.forward(*dst))
    grid = leg_grid(leg.length, d_corr, spec) if leg.length > 0.0 else None
    if grid is None:
        raise BadArgumentError("leg", "source and target give no grid (coincide, or the leg is too long)")
    n, d = grid
    half = 0.5 * float(n - 1) * d + margin_m + PAD_M
    xs = np.linspace(-half, half, _SAMPLES)
    ys = np.linspace(-margin_m - PAD_M, leg.length + margin_m + PAD_M, _SAMPLES)
    edge = [(x, ys[0]) for x in xs] + [(x, ys[-1]) for x in xs] + [(xs[0], y) for y in ys] + [(xs[-1], y) for y in ys]
    pts = np.array([aeqd.inverse(*leg.from_leg(x, y)) for x, y in edge])
    return (float(pts[:, 0].min()), float(pts[:, 1].min()), float(pts[:, 0].max()), float(pts[:, 1].max()))
