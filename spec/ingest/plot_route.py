"""Picture of a planned leg: cells, the leg, the corridor +-d_corr and the route,
on lon/lat axes with aspect 1/cos(mid latitude) (locally true shape)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from spec.core.frame import Aeqd, LegFrame
from spec.core.params import DEFAULT_SPEC

_SET_STYLE = ({"color": "tab:red", "alpha": 0.45}, {"color": "tab:orange", "alpha": 0.3}, {"color": "gold", "alpha": 0.25})


def corridor_lines(doc: dict[str, Any], samples: int = 32) -> list[np.ndarray]:
    """The corridor's two edges (lon/lat arrays (samples, 2)), at +-d_corr of the leg."""
    src, dst = tuple(doc["source"]), tuple(doc["target"])
    d_corr = float(doc.get("params", {}).get("d_corr_m", DEFAULT_SPEC.d_corr_m))
    aeqd = Aeqd.at_midpoint(src, dst, DEFAULT_SPEC.earth_radius_m)
    leg = LegFrame.between(aeqd.forward(*src), aeqd.forward(*dst))
    ys = np.linspace(0.0, leg.length, samples)
    return [np.array([aeqd.inverse(*leg.from_leg(side * d_corr, y)) for y in ys]) for side in (-1.0, 1.0)]


def plot_route(path: str | Path, result: dict[str, Any], doc: dict[str, Any]) -> None:
    """Write the picture of one plan (result of pywrap.plan for scenario doc) to a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as MplPolygon

    fig, ax = plt.subplots(figsize=(7, 7))
    for k, ws in enumerate(doc["forecasts"]):
        style = _SET_STYLE[min(k, len(_SET_STYLE) - 1)]
        for c in ws:
            ax.add_patch(MplPolygon(np.column_stack([c["lon"], c["lat"]]), closed=True, lw=0.8,
                                    label=f"cells, set {k + 1}" if c is ws[0] else None, **style))
    for i, edge in enumerate(corridor_lines(doc)):
        ax.plot(edge[:, 0], edge[:, 1], "k--", lw=0.8, label="corridor" if i == 0 else None)
    src, dst = doc["source"], doc["target"]
    ax.plot([src[0], dst[0]], [src[1], dst[1]], color="grey", lw=0.8, label="leg")
    p = np.asarray(result["path"])
    w = np.asarray(result["waypoints"])
    ax.plot(p[:, 0], p[:, 1], "b-", lw=1.5, label=f"route (through weather: {result['through_weather']})")
    ax.plot(w[:, 0], w[:, 1], "bo", ms=4, label="turn points")
    lat_mid = 0.5 * (float(src[1]) + float(dst[1]))
    ax.set_aspect(1.0 / math.cos(math.radians(lat_mid)))
    ax.autoscale_view()
    ax.set_xlabel("longitude (deg)")
    ax.set_ylabel("latitude (deg)")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"cost {result['cost']:.1f}, grid {result['grid']['n']}x{result['grid']['n']}")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
