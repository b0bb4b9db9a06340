"""Picture of one closed-loop run, in the spirit of the thesis's Figs 51–62.

Left: the whole leg — grid nodes, corridor, every plan (thin), the flown
track, the true cells (red) and their tracks at the key moment, the forecast
cells used then (green), the radar coverage (radar runs). Right: a zoom on
the key moment — the first cell entry if there is one, else the plan made
closest to weather. Axes are lon/lat degrees (metres for local_m scenarios)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from spec.core.params import SPECS
from spec.sim.loop import PlanRecord, SimResult
from spec.sim.weather import snapshot


def save_figure(fig, path: str | Path, dpi: int = 120) -> Path:
    """Lay out, write (format by extension: png, pdf, svg), close; the written path."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return out


def _to_out(res: SimResult, pts: np.ndarray) -> np.ndarray:
    scn = res.scenario
    if scn.aeqd is None:
        return np.asarray(pts, dtype=np.float64) / 1000.0
    return np.array([scn.aeqd.inverse(float(x), float(y)) for x, y in pts], dtype=np.float64)


def key_moment(res: SimResult) -> tuple[float, PlanRecord]:
    """(time, plan in force): the first entry, else the plan nearest to weather."""
    if res.metrics.entries:
        t = res.metrics.entries[0].t_s
        before = [p for p in res.plans if p.t_s <= t] or res.plans[:1]
        return t, before[-1]
    best, best_d = res.plans[0], math.inf
    for p in res.plans:
        for ring in snapshot(res.scenario.cells, p.t_s):
            dd = float(np.min(np.hypot(ring[:, 0] - p.aircraft[0], ring[:, 1] - p.aircraft[1])))
            if dd < best_d:
                best, best_d = p, dd
    return best.t_s, best


def _draw(ax, res: SimResult, t_key: float, plan: PlanRecord, zoom: bool) -> None:
    g = _draw_grid(ax, res, plan)
    _draw_weather(ax, res, t_key, plan)
    k = _draw_flight(ax, res, t_key, plan)
    _set_view(ax, res, t_key, k, zoom, g)


def _draw_grid(ax, res: SimResult, plan: PlanRecord) -> np.ndarray:
    """Grid nodes, corridor and radar coverage; returns the nodes in the output frame."""
    from matplotlib.patches import Polygon as MplPolygon

    scn, leg, grid = res.scenario, res.leg, res.grid
    n, d = int(grid["n"]), float(grid["spacing_m"])
    mid = (n - 1) // 2
    nodes = np.array([leg.from_leg(float(r - mid) * d, float(c) * d) for c in range(n) for r in range(n)])
    g = _to_out(res, nodes)
    ax.plot(g[:, 0], g[:, 1], ".", color="0.75", ms=2, zorder=1, label="grid")
    dc = float(scn.params.get("d_corr_m", SPECS[scn.config.spec].d_corr_m))
    ys = np.linspace(0.0, leg.length, 60)
    for off, style in ((-dc, "--"), (dc, "--"), (0.0, ":")):
        line = _to_out(res, np.array([leg.from_leg(off, y) for y in ys]))
        ax.plot(line[:, 0], line[:, 1], style, color="0.45", lw=0.9, zorder=2,
                label="corridor" if off == dc else None)
    if plan.scan.coverage is not None:
        cov = _to_out(res, plan.scan.coverage)
        ax.add_patch(MplPolygon(cov, closed=True, fc="#fff3b0", ec="#d9b300", lw=0.6, alpha=0.6, zorder=0,
                                label="radar coverage"))
    return g


def _draw_weather(ax, res: SimResult, t_key: float, plan: PlanRecord) -> None:
    """Cell tracks, the true weather at t_key, and what the planner got (forecasts or the scan)."""
    from matplotlib.patches import Polygon as MplPolygon

    scn = res.scenario
    t_end = float(res.times[-1])
    for k, cell in enumerate(scn.cells):
        track = _to_out(res, np.array([cell.centre(t) for t in np.linspace(0.0, t_end, 40)]))
        if cell.velocity != (0.0, 0.0):
            ax.plot(track[:, 0], track[:, 1], ":", color="tab:red", lw=0.8, zorder=3)
    for k, ring in enumerate(snapshot(scn.cells, t_key)):
        ax.add_patch(MplPolygon(_to_out(res, ring), closed=True, fc="tab:red", ec="darkred", alpha=0.35, zorder=4,
                                label="true weather" if k == 0 else None))
    if len(plan.weather_sets) > 1 or scn.config.forecast:
        for j, cells in enumerate(plan.weather_sets):
            for k, ring in enumerate(cells):
                ax.add_patch(MplPolygon(_to_out(res, ring), closed=True, fill=False, ec="tab:green",
                                        lw=1.2, alpha=1.0 - 0.25 * j, zorder=5,
                                        label="forecast +ΔT..+3ΔT" + (" (swept)" if scn.config.sweep else "") if j == 0 and k == 0 else None))
    else:
        for k, ring in enumerate(plan.scan.cells):
            ax.add_patch(MplPolygon(_to_out(res, ring), closed=True, fill=False, ec="tab:orange", lw=1.2, zorder=5,
                                    label="weather seen" if k == 0 else None))


def _draw_flight(ax, res: SimResult, t_key: float, plan: PlanRecord) -> int:
    """Every plan, the key plan, the flown track, waypoints, entries, the aircraft; returns its track index."""
    for p in res.plans:
        q = _to_out(res, p.path)
        ax.plot(q[:, 0], q[:, 1], "-", color="tab:blue", lw=0.6, alpha=0.25, zorder=6)
    q = _to_out(res, plan.path)
    ax.plot(q[:, 0], q[:, 1], "--", color="tab:blue", lw=1.6, zorder=7, label="plan at key moment")
    tr = _to_out(res, res.track)
    ax.plot(tr[:, 0], tr[:, 1], "-", color="black", lw=1.4, zorder=8, label="flown")
    wp = _to_out(res, np.array([w.xy for w in res.flown_waypoints]))
    ax.plot(wp[:, 0], wp[:, 1], "s", color="black", ms=2.5, zorder=9)
    if res.metrics.entries:
        e = _to_out(res, np.array([x.pos for x in res.metrics.entries]))
        ax.plot(e[:, 0], e[:, 1], "x", color="red", ms=8, mew=2, zorder=10, label="cell entry")
    k = int(np.searchsorted(res.times, t_key, side="right")) - 1
    a = _to_out(res, res.track[max(0, k):max(0, k) + 1])
    ax.plot(a[:, 0], a[:, 1], "^", color="tab:purple", ms=9, zorder=11, label=f"aircraft, t = {t_key / 60.0:.1f} min")
    return k


def _set_view(ax, res: SimResult, t_key: float, k: int, zoom: bool, g: np.ndarray) -> None:
    """Zoom on the aircraft, or the whole corridor, track and cells; axes and aspect."""
    scn, leg = res.scenario, res.leg
    d = float(res.grid["spacing_m"])
    dc = float(scn.params.get("d_corr_m", SPECS[scn.config.spec].d_corr_m))
    if zoom:
        c = res.track[max(0, k)]
        half = 3.0 * d
        pts = np.array([[c[0] - half, c[1] - half], [c[0] + half, c[1] + half],
                        [c[0] - half, c[1] + half], [c[0] + half, c[1] - half]])
    else:   # the corridor, the track and the cells then, with a margin of two spacings
        m = dc + 2.0 * d
        frame = [leg.from_leg(x, y) for x in (-m, m) for y in (-2.0 * d, leg.length + 2.0 * d)]
        pts = np.vstack([np.array(frame), res.track] + [r for r in snapshot(scn.cells, t_key)])
    box = _to_out(res, pts)
    ax.set_xlim(box[:, 0].min(), box[:, 0].max())
    ax.set_ylim(box[:, 1].min(), box[:, 1].max())
    unit = "km" if scn.aeqd is None else "°"
    ax.set_xlabel(f"x [{unit}]" if scn.aeqd is None else "longitude [°]")
    ax.set_ylabel(f"y [{unit}]" if scn.aeqd is None else "latitude [°]")
    if scn.aeqd is not None:
        ax.set_aspect(1.0 / math.cos(math.radians(float(np.mean(g[:, 1])))))
    else:
        ax.set_aspect("equal")
    ax.grid(True, lw=0.3, alpha=0.5)


def plot_run(res: SimResult, out: str | Path, title: str | None = None, dpi: int = 110,
             size: tuple[float, float] | None = None) -> Path:
    """Write the run's picture (PNG, PDF or SVG by the extension) and return its path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t_key, plan = key_moment(res)
    fig, axes = plt.subplots(1, 2, figsize=size or (14, 6.6))
    _draw(axes[0], res, t_key, plan, zoom=False)
    _draw(axes[1], res, t_key, plan, zoom=True)
    s = res.summary
    axes[0].set_title("whole leg")
    axes[1].set_title("key moment: " + ("first cell entry" if res.metrics.entries else "plan nearest to weather"))
    axes[0].legend(loc="upper left", fontsize=7, framealpha=0.85)
    head = title or res.scenario.name or "wxavoid simulate"
    fig.suptitle(f"{head} — sensor {s['sensor']}, forecast {'on' if s['forecast'] else 'off'}, "
                 f"N_intent {s['n_intent']}, engine {s['engine']}\n"
                 f"in weather {s['time_in_weather_s']:.0f} s ({s['cell_entries']} entries), "
                 f"max corridor violation {s['max_corridor_violation_m'] / 1000.0:.1f} km, "
                 f"path {s['path_ratio']:.3f} × direct, {s['heading_changes']} heading changes", fontsize=10)
    return save_figure(fig, out, dpi=dpi)
