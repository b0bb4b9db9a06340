"""Charts in the one style: a campaign's distributions, a JSBSim flight, DQL training."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from wxavoid.spec.draw.figure import pyplot, save
from wxavoid.spec.draw.style import FLOWN_COLOUR, ROUTE_COLOURS, TRUTH_COLOUR
from wxavoid.spec.sim.campaign_report import PLOTTED, groups


def plot_campaign(records: list[dict[str, Any]], keys: list[str], path: str | Path, title: str = "") -> Path:
    """Violin (box where a group does not vary) plots of PLOTTED, one panel each, grouped by `keys`."""
    plt = pyplot()
    g = groups([r for r in records if r.get("status") != "error"], keys)
    labels = list(g)
    fig, axes = plt.subplots(1, len(PLOTTED), figsize=(4.5 * len(PLOTTED), 4.2), squeeze=False)
    for ax, (metric, name) in zip(axes[0], PLOTTED):
        data = [[float(r[metric]) for r in g[lb] if r.get(metric) is not None] for lb in labels]
        pos = [i + 1 for i, d in enumerate(data) if d]
        varying = [i + 1 for i, d in enumerate(data) if len(set(d)) > 1]
        if varying:
            ax.violinplot([data[i - 1] for i in varying], positions=varying, showmedians=True)
        ax.boxplot([data[i - 1] for i in pos], positions=pos, widths=0.15, showfliers=False)
        ax.set_xticks(range(1, len(labels) + 1), labels, rotation=20, ha="right", fontsize=8)
        ax.set_title(name, fontsize=10)
        ax.grid(alpha=0.3)
    fig.suptitle(title or f"{len(records)} runs")
    fig.tight_layout()
    return save(fig, path)


def plot_flight(ctx: Any, flight: Any, path: str | Path, title: str = "") -> Path:
    """A flight (wxavoid.spec.sim.flight) against its route (wxavoid.spec.sim.flight_metrics.RouteContext): map in
    lon/lat (the route's own projection), and the cross-track error over time."""
    from wxavoid.spec.sim.flight_metrics import cross_track

    plt = pyplot()

    def lonlat(pts: np.ndarray) -> np.ndarray:
        return np.array([ctx.aeqd.inverse(float(x), float(y)) for x, y in pts], dtype=float)

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 5.5), gridspec_kw={"width_ratios": [1.2, 1]})
    for j, c in enumerate(ctx.cells):
        r = lonlat(c.ring)
        a.fill(r[:, 0], r[:, 1], color=TRUTH_COLOUR, alpha=0.3, label="cells (as given)" if j == 0 else None)
    w, t = lonlat(ctx.waypoints), lonlat(flight.track)
    a.plot(w[:, 0], w[:, 1], "o--", color=ROUTE_COLOURS["clear"], ms=4, label="planned turn points")
    a.plot(t[:, 0], t[:, 1], color=FLOWN_COLOUR, lw=1.2, label=f"flown ({flight.aircraft.model}, JSBSim)")
    a.set_aspect(1.0 / np.cos(np.radians(float(np.mean(w[:, 1])))))
    a.set_xlabel("longitude (°)")
    a.set_ylabel("latitude (°)")
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
    xt = cross_track(flight.track, ctx.waypoints)
    b.plot((flight.times - flight.times[0]) / 60.0, xt, lw=0.8, color=FLOWN_COLOUR)
    b.set_xlabel("time (min)")
    b.set_ylabel("cross-track error (m)")
    b.set_title(f"max {float(np.max(xt)):.0f} m, median {float(np.median(xt)):.0f} m", fontsize=9)
    b.grid(alpha=0.3)
    fig.suptitle(title or f"route flown by JSBSim's {flight.aircraft.model}")
    fig.tight_layout()
    return save(fig, path)


def plot_training(log: Any, path: str | Path, title: str) -> Path:
    """Fig. 68: mean batch Q, batch error and mean reward against moves."""
    plt = pyplot()
    fig, ax = plt.subplots(3, 1, figsize=(7.0, 8.0), sharex=True)
    for a, ys, label in zip(ax, (log.batch_q, log.batch_error, log.mean_reward),
                            ("mean max Q of the batch", "batch error E", "mean reward per move")):
        a.plot(log.moves, ys, lw=0.8)
        a.set_ylabel(label)
        a.grid(alpha=0.3)
    ax[1].set_yscale("log")
    ax[2].axhline(0.0, color="k", lw=0.6)
    ax[2].set_xlabel("moves")
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)
