"""Pictures of a closed-loop run (`wxavoid simulate` / `replay --plot`) that are true in time.

A cell moves, so one picture of the weather at one moment lies about the rest of the flight.
The run's picture therefore has
- an overview in which every cell is drawn where it was when the aircraft passed it (its
  closest approach), labelled with that time, and the flown track red exactly where the
  simulator's own judge (wxavoid.spec.sim.metrics.Metrics.inside_intervals) counts time in weather;
- small multiples, one per replan (evenly chosen when there are more than fit): the true
  weather at that moment, the weather sets the planner was given, the plan it made, the track
  flown so far and the aircraft.
`run_animation` writes the same as frames of a GIF (matplotlib's Pillow writer)."""

from __future__ import annotations

import math
from datetime import datetime, timedelta
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from wxavoid.spec.draw import basemap
from wxavoid.spec.draw.figure import pyplot, save
from wxavoid.spec.draw.maps import outlines
from wxavoid.spec.draw.style import (BORDER_COLOUR, COAST_COLOUR, CORRIDOR_COLOUR, FLOWN_COLOUR, ROUTE_COLOURS,
                             TRUTH_COLOUR, set_colour)
from wxavoid.spec.sim.loop import PlanRecord, SimResult
from wxavoid.spec.export.run_view import corridor_local, in_weather, passing

Out = Callable[[np.ndarray], np.ndarray]


def output_of(res: SimResult) -> Out:
    """Local metres -> what the maps draw: lon/lat for a geo run, km for a local one."""
    scn = res.scenario
    if scn.aeqd is None:
        return lambda pts: np.asarray(pts, dtype=float).reshape(-1, 2) / 1000.0
    aeqd = scn.aeqd
    return lambda pts: np.array([aeqd.inverse(float(x), float(y)) for x, y in np.asarray(pts).reshape(-1, 2)],
                                dtype=float).reshape(-1, 2)


def clock(start: datetime | None, t_s: float) -> str:
    """hh:mmZ after `start`, or t = m:ss without one."""
    if start is not None:
        return f"{start + timedelta(seconds=t_s):%H:%MZ}"
    m, s = divmod(int(round(t_s)), 60)
    return f"t = {m}:{s:02d}"


def _extent(res: SimResult, pad_m: float) -> np.ndarray:
    """Local box (4 corners) around the corridor and the track, padded."""
    pts = np.vstack(corridor_local(res) + [res.track])
    lo, hi = pts.min(axis=0) - pad_m, pts.max(axis=0) + pad_m
    return np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])


class RunAxes:
    """One map panel of a run: cartopy in lon/lat for a geo run, plain km axes for a local one."""

    def __init__(self, fig: Any, spec: Any, res: SimResult, box: np.ndarray, grid_labels: bool = True) -> None:
        self.res, self.out = res, output_of(res)
        self.geo = res.scenario.aeqd is not None
        if self.geo:
            import cartopy.crs as ccrs

            a = res.scenario.aeqd
            assert a is not None
            lon0, lat0 = a.inverse(0.0, 0.0)
            self.ax = fig.add_subplot(spec, projection=ccrs.AzimuthalEquidistant(lon0, lat0))
            self.tr = self.ax.transData          # everything is projected once, vectorised (native)
            b = self.out(box)
            bbox = (float(b[:, 0].min()), float(b[:, 1].min()), float(b[:, 0].max()), float(b[:, 1].max()))
            self.ax.set_extent([bbox[0], bbox[2], bbox[1], bbox[3]], crs=ccrs.PlateCarree())
            basemap.draw(self.ax, bbox, {"coast": COAST_COLOUR, "borders": BORDER_COLOUR})
            gl = self.ax.gridlines(crs=ccrs.PlateCarree(), draw_labels=grid_labels, lw=0.3, color="#bbbbbb",
                                   rotate_labels=False)
            gl.top_labels = gl.right_labels = False
            gl.xlabel_style = gl.ylabel_style = {"size": 6}
        else:
            self.ax = fig.add_subplot(spec)
            self.tr = self.ax.transData
            b = self.out(box)
            self.ax.set_xlim(b[:, 0].min(), b[:, 0].max())
            self.ax.set_ylim(b[:, 1].min(), b[:, 1].max())
            self.ax.set_aspect("equal")
            self.ax.set_xlabel("x (km)")
            self.ax.set_ylabel("y (km)")
            self.ax.grid(True, lw=0.3, alpha=0.5)

    def native(self, pts: np.ndarray) -> np.ndarray:
        """Local metres -> the axes' own coordinates (projected metres of the map, or km)."""
        q = self.out(pts)
        if not self.geo:
            return q
        import cartopy.crs as ccrs

        return self.ax.projection.transform_points(ccrs.PlateCarree(), q[:, 0], q[:, 1])[:, :2]

    def line(self, pts: np.ndarray, **kw: Any) -> None:
        q = self.native(pts)
        self.ax.plot(q[:, 0], q[:, 1], transform=self.tr, **kw)

    def ring(self, pts: np.ndarray, **kw: Any) -> None:
        from matplotlib.patches import Polygon

        self.ax.add_patch(Polygon(self.native(pts), closed=True, transform=self.tr, **kw))

    def text(self, pt: np.ndarray, s: str, **kw: Any) -> None:
        """A label at a local point, drawn only when the point is inside the panel."""
        q = self.native(np.asarray(pt).reshape(1, 2))[0]
        (x0, x1), (y0, y1) = self.ax.get_xlim(), self.ax.get_ylim()
        if not (min(x0, x1) <= q[0] <= max(x0, x1) and min(y0, y1) <= q[1] <= max(y0, y1)):
            return
        self.ax.text(q[0], q[1], s, transform=self.tr, fontsize=6.5, zorder=9, clip_on=True,
                     bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.7}, **kw)

    def corridor(self) -> None:
        for i, edge in enumerate(corridor_local(self.res)):
            self.line(edge, ls="--", lw=0.8, color=CORRIDOR_COLOUR, zorder=3, label="corridor" if i == 0 else None)


def _overview(ra: RunAxes, res: SimResult, start: datetime | None) -> None:
    ra.corridor()
    near_m = float(res.grid["spacing_m"])
    for j, (t, ring) in enumerate(passing(res, 40_000.0)):
        ra.ring(ring, fc=TRUTH_COLOUR, ec="black", alpha=0.25, lw=0.6, zorder=2,
                label="weather when the aircraft passed it (time: cells within one grid spacing)" if j == 0 else None)
        i = int(np.argmin(np.abs(res.times - t)))
        if float(np.min(np.hypot(*(ring - res.track[i]).T))) <= near_m:
            ra.text(ring.mean(axis=0), clock(start, t), ha="center", va="center")
    ra.line(res.track, color=FLOWN_COLOUR, lw=1.4, zorder=5, label="flown")
    for j, (a, b, _, _) in enumerate(in_weather(res)):
        ra.line(np.array([a, b]), color=ROUTE_COLOURS["weather"], lw=3.0, zorder=6,
                label="in weather (the judge's count)" if j == 0 else None)
    wp = np.array([w.xy for w in res.flown_waypoints])
    if len(wp):
        ra.line(wp, ls="none", marker="s", ms=2.5, color=FLOWN_COLOUR, zorder=7, label="flown waypoints")


def _replan(ra: RunAxes, res: SimResult, plan: PlanRecord, start: datetime | None) -> None:
    from wxavoid.spec.sim.weather import snapshot

    ra.corridor()
    for j, ring in enumerate(snapshot(res.scenario.cells, plan.t_s)):
        ra.ring(ring, fc=TRUTH_COLOUR, ec="none", alpha=0.3, zorder=2, label="true weather now" if j == 0 else None)
    for k, cells in enumerate(plan.weather_sets, start=1):
        for j, ring in enumerate(outlines(cells)):
            ra.ring(ring, fill=False, ec=set_colour(k), lw=0.9, zorder=3,
                    label=f"set {k} given to the planner" if j == 0 else None)
    k = int(np.searchsorted(res.times, plan.t_s, side="right"))
    ra.line(res.track[:max(k, 1)], color=FLOWN_COLOUR, lw=1.2, zorder=5, label="flown so far")
    ra.line(plan.path, ls="--", color=ROUTE_COLOURS["clear"], lw=1.3, zorder=6, label="plan made now")
    ra.line(np.asarray(plan.aircraft).reshape(1, 2), ls="none", marker="^", ms=7, color="tab:purple", zorder=8)


def pick_plans(plans: Sequence[PlanRecord], n: int) -> list[PlanRecord]:
    """At most `n` replans, evenly spread, the first and last among them."""
    if len(plans) <= n:
        return list(plans)
    idx = sorted({int(round(i * (len(plans) - 1) / (n - 1))) for i in range(n)})
    return [plans[i] for i in idx]


def _unique(pairs: Sequence[tuple[Any, str]]) -> tuple[list[Any], list[str]]:
    """Legend handles and labels, each label once, in first-seen order."""
    seen: dict[str, Any] = {}
    for h, label in pairs:
        seen.setdefault(label, h)
    return list(seen.values()), list(seen)


def run_title(res: SimResult, title: str | None, start: datetime | None) -> str:
    s = res.summary
    when = f" from {start:%Y-%m-%d %H:%MZ}" if start is not None else ""
    head = title or res.scenario.name or "closed loop"
    return (f"{head}{when}: sensor {s['sensor']}, forecast {'on' if s['forecast'] else 'off'}, engine {s['engine']}\n"
            f"in weather {s['time_in_weather_s']:.0f} s ({s['cell_entries']} entries), "
            f"max corridor violation {s['max_corridor_violation_m'] / 1000.0:.1f} km, "
            f"path {s['path_ratio']:.3f} × direct, {s['heading_changes']} heading changes")


def run_figure(out: str | Path, res: SimResult, start: datetime | None = None, title: str | None = None,
               panels: int = 6, dpi: int = 110) -> Path:
    """Write the run's time-true picture: the overview and one small map per replan (module docstring)."""
    plt = pyplot()
    chosen = pick_plans(res.plans, panels)
    cols = 3
    rows = 1 + math.ceil(len(chosen) / cols)
    box = _extent(res, 2.0 * float(res.grid["spacing_m"]))
    aspect = float(np.ptp(box[:, 1]) / max(np.ptp(box[:, 0]), 1.0))     # map height / width
    small = min(max(4.2 * aspect, 1.6), 5.0)                             # inches per small map row
    fig = plt.figure(figsize=(13.0, 2.0 * small + small * (rows - 1) + 0.8))
    gs = fig.add_gridspec(rows, cols, height_ratios=[2.0] + [1.0] * (rows - 1))
    top = RunAxes(fig, gs[0, :2], res, box)
    _overview(top, res, start)
    top.ax.set_title("as flown: each cell where it was when the aircraft passed it", fontsize=9, loc="left")
    key = fig.add_subplot(gs[0, 2])
    key.axis("off")
    handles = []
    for i, plan in enumerate(chosen):
        ra = RunAxes(fig, gs[1 + i // cols, i % cols], res, box, grid_labels=False)
        _replan(ra, res, plan, start)
        n = res.plans.index(plan) + 1
        ra.ax.set_title(f"replan {n}/{len(res.plans)} at {clock(start, plan.t_s)}", fontsize=8, loc="left")
        handles += list(zip(*ra.ax.get_legend_handles_labels()))
    key.legend(*_unique(list(zip(*top.ax.get_legend_handles_labels())) + handles), loc="upper left",
               fontsize=8, title="as flown (top); at each replan (below)", title_fontsize=8)
    fig.suptitle(run_title(res, title, start), fontsize=10, x=0.01, ha="left")
    return save(fig, out, dpi=dpi)


def run_animation(out: str | Path, res: SimResult, start: datetime | None = None, title: str | None = None,
                  frame_s: float = 60.0, fps: int = 6, dpi: int = 80) -> Path:
    """Write a GIF of the run: the true weather, the plan in force and the track, every `frame_s` s."""
    from matplotlib.animation import PillowWriter

    from wxavoid.spec.sim.weather import snapshot

    plt = pyplot()
    fig = plt.figure(figsize=(8.0, 6.0))
    box = _extent(res, 2.0 * float(res.grid["spacing_m"]))
    times = np.arange(float(res.times[0]), float(res.times[-1]) + frame_s, frame_s)
    writer = PillowWriter(fps=fps)
    out = Path(out)
    with writer.saving(fig, str(out), dpi=dpi):
        for t in times:
            fig.clear()
            ra = RunAxes(fig, 111, res, box)
            ra.corridor()
            for ring in snapshot(res.scenario.cells, float(t)):
                ra.ring(ring, fc=TRUTH_COLOUR, ec="black", alpha=0.3, lw=0.5, zorder=2)
            now = [p for p in res.plans if p.t_s <= t]
            if now:
                ra.line(now[-1].path, ls="--", color=ROUTE_COLOURS["clear"], lw=1.2, zorder=4)
            k = int(np.searchsorted(res.times, t, side="right"))
            ra.line(res.track[:max(k, 1)], color=FLOWN_COLOUR, lw=1.3, zorder=5)
            ra.ax.set_title(f"{title or res.scenario.name or 'closed loop'}: {clock(start, float(t))}", fontsize=9)
            writer.grab_frame()
    plt.close(fig)
    return out
