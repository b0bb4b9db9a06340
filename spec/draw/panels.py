"""The §4 suite's figures in the thesis's style (Figs 51-69): cells, corridor, grid, paths.

Every figure has a legend, labelled axes (km for `local_m` scenarios, degrees
for lon/lat ones), the cells drawn whole (the view always includes every
cell), the corridor (±d_corr, dashed) and the track (dotted). `save(fig, out,
dpi)` writes PNG, PDF or SVG by the file's extension."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from wxavoid.spec.core.params import DEFAULT_SPEC, PlannerSpec
from wxavoid.spec.core.problem import problem_of
from wxavoid.spec.draw.figure import pyplot, save as save_figure

STYLES = {  # planner -> (colour, line style, marker)
    "astar": ("tab:blue", "-", "o"),
    "rrt-astar": ("tab:orange", "--", "s"),
    "nlp": ("tab:green", "-.", "^"),
    "nlp-free": ("tab:olive", ":", "v"),
    "dql": ("tab:purple", (0, (5, 1, 1, 1)), "D"),
}
FORMATS = (".png", ".pdf", ".svg")


@dataclass
class Panel:
    """One axes: a plan scenario and the paths planned on it (label -> result)."""

    title: str
    doc: dict[str, Any]
    paths: dict[str, dict[str, Any]] = field(default_factory=dict)
    note: str = ""


def figure(n_panels: int, size: tuple[float, float] | None = None, cols: int | None = None):
    plt = pyplot()
    cols = cols or min(n_panels, 3)
    rows = int(math.ceil(n_panels / cols))
    w, h = size or (4.2 * cols, 5.6 * rows)
    fig, axes = plt.subplots(rows, cols, figsize=(w, h), squeeze=False)
    for ax in axes.ravel()[n_panels:]:
        ax.set_visible(False)
    return fig, list(axes.ravel()[:n_panels])


def save(fig: Any, out: str | Path, dpi: int = 110) -> Path:
    out = Path(out)
    if out.suffix.lower() not in FORMATS:
        raise ValueError(f"figure: {out.name}: extension must be one of {FORMATS}")
    return save_figure(fig, out, dpi=dpi)


def _convert(p: Any, pts: np.ndarray) -> np.ndarray:
    """Scenario-frame points (lon/lat, or m) -> plot units (degrees, or km)."""
    pts = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
    return pts if p.aeqd is not None else pts / 1000.0


def _leg_to_out(p: Any, pts: Sequence[tuple[float, float]]) -> np.ndarray:
    out = []
    for x, y in pts:
        px, py = p.leg.from_leg(x, y)
        out.append(p.aeqd.inverse(px, py) if p.aeqd is not None else (px / 1000.0, py / 1000.0))
    return np.array(out, dtype=np.float64)


def _cells(doc: dict[str, Any]) -> list[list[np.ndarray]]:
    sets = []
    for ws in doc.get("forecasts", []):
        rings = []
        for c in ws:
            keys = ("lon", "lat") if "lon" in c else ("x", "y")
            rings.append(np.column_stack([c[keys[0]], c[keys[1]]]).astype(np.float64))
        sets.append(rings)
    return sets


def draw_panel(ax: Any, panel: Panel, spec: PlannerSpec = DEFAULT_SPEC, legend: bool = True) -> None:
    from matplotlib.patches import Polygon as MplPolygon

    p = problem_of(panel.doc, spec)
    n, d, dc = p.n, p.d, p.params.d_corr_m
    mid = (n - 1) // 2
    g = _leg_to_out(p, [((r - mid) * d, c * d) for c in range(n) for r in range(n)])
    ax.plot(g[:, 0], g[:, 1], ".", color="0.78", ms=2.5, zorder=1, label="grid nodes")
    ys = np.linspace(0.0, (n - 1) * d, 40)
    for off, style, lab in ((-dc, "--", "corridor ±d_corr"), (dc, "--", None), (0.0, ":", "track")):
        line = _leg_to_out(p, [(off, y) for y in ys])
        ax.plot(line[:, 0], line[:, 1], linestyle=style, color="0.4", lw=0.9, zorder=2, label=lab)
    box = [g]
    scale = 1.0 if p.aeqd is not None else 1000.0
    for j, rings in enumerate(_cells(panel.doc)):
        for k, ring in enumerate(rings):
            r = ring / scale
            box.append(r)
            if j == 0:
                ax.add_patch(MplPolygon(r, closed=True, fc="tab:red", ec="darkred", alpha=0.4, zorder=3,
                                        label="weather (set 1)" if k == 0 else None))
            else:
                ax.add_patch(MplPolygon(r, closed=True, fill=False, ec="tab:green", lw=1.0, alpha=1.0 - 0.2 * j,
                                        zorder=3, label=f"forecast set {j + 1}" if k == 0 else None))
    for i, (label, res) in enumerate(panel.paths.items()):
        colour, ls, mk = STYLES.get(label.split(" ")[0], (f"C{i}", "-", "o"))
        q = _convert(p, res["path"])
        tag = label + (" (through weather)" if res.get("through_weather") else "")
        ax.plot(q[:, 0], q[:, 1], linestyle=ls, color=colour, lw=1.8, marker=mk, ms=3.5, zorder=5 + i, label=tag)
        box.append(q)
    allpts = np.vstack(box)
    lo, hi = allpts.min(axis=0), allpts.max(axis=0)
    pad = 0.04 * (hi - lo).max()
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    if p.aeqd is not None:
        ax.set_xlabel("longitude [°]")
        ax.set_ylabel("latitude [°]")
        ax.set_aspect(1.0 / math.cos(math.radians(float(np.mean(g[:, 1])))))
    else:
        ax.set_xlabel("x (east) [km]")
        ax.set_ylabel("y (north) [km]")
        ax.set_aspect("equal")
    ax.set_title(panel.title + (f"\n{panel.note}" if panel.note else ""), fontsize=9)
    ax.grid(True, lw=0.3, alpha=0.5)
    if legend:
        # below the axes: a legend inside could hide a cell
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=6.5, framealpha=0.85)


def plot_panels(panels: Sequence[Panel], out: str | Path, suptitle: str = "", dpi: int = 110,
                size: tuple[float, float] | None = None, cols: int | None = None,
                spec: PlannerSpec = DEFAULT_SPEC) -> Path:
    fig, axes = figure(len(panels), size, cols)
    for ax, panel in zip(axes, panels):
        draw_panel(ax, panel, spec)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    fig.tight_layout()
    return save(fig, out, dpi)


def plot_curves(series: Sequence[tuple[str, Sequence[float], Sequence[float]]], out: str | Path, xlabel: str,
                ylabel: str, title: str, dpi: int = 110, size: tuple[float, float] | None = None,
                logx: bool = False, logy: bool = False, reference: Sequence[tuple[str, Sequence[float], Sequence[float]]] = ()) -> Path:
    """Line plot of measured series, with the thesis's values (dashed, hollow markers) when given."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=size or (6.0, 4.2))
    for i, (lab, xs, ys) in enumerate(series):
        ax.plot(xs, ys, "-o", color=f"C{i}", ms=4, lw=1.4, label=lab)
    for i, (lab, xs, ys) in enumerate(reference):
        ax.plot(xs, ys, "--o", color=f"C{i}", mfc="none", ms=5, lw=1.0, label=lab)
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, out, dpi)
