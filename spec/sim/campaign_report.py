"""A campaign's records -> summary table and violin/box plots, grouped by the
varied parameters that take few values (seeds and directions are samples)."""

from __future__ import annotations

import statistics
from typing import Any

SAMPLE_KEYS = ("seed", "direction_deg", "cell_speed_kmh")
MAX_LEVELS = 12
PLOTTED = (("time_in_weather_s", "time in weather (s)"), ("path_ratio", "path length / direct"),
           ("corridor_use", "corridor use (max |offset| / d_corr)"))


def group_keys(varied: tuple[str, ...], records: list[dict[str, Any]]) -> list[str]:
    """The varied parameters to group by: not samples, at most MAX_LEVELS values."""
    keys = []
    for k in varied:
        levels = {repr(r.get(k)) for r in records}
        if k not in SAMPLE_KEYS and 1 < len(levels) <= MAX_LEVELS:
            keys.append(k)
    return keys


def groups(records: list[dict[str, Any]], keys: list[str]) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        label = ", ".join(f"{k}={r.get(k)}" for k in keys) or "all"
        out.setdefault(label, []).append(r)
    return out


def _row(label: str, rs: list[dict[str, Any]]) -> list[str]:
    ok = [r for r in rs if r.get("status") != "error"]
    ratio = [r["path_ratio"] for r in ok if "path_ratio" in r]
    corr = [r["max_corridor_violation_m"] for r in ok if "max_corridor_violation_m" in r]
    xte = [r["fly_max_xte_m"] for r in ok if r.get("fly_max_xte_m") is not None]
    return [label, str(len(rs)), str(sum(r.get("status") == "arrived" for r in rs)),
            str(sum(r.get("cell_entries", 0) > 0 for r in ok)),
            f"{sum(r.get('time_in_weather_s', 0.0) for r in ok):.0f}",
            f"{statistics.median(ratio):.4f}" if ratio else "-",
            f"{max(corr) / 1000.0:.2f}" if corr else "-",
            f"{max(xte):.0f}" if xte else "-", str(len(rs) - len(ok))]


def summary_table(records: list[dict[str, Any]], keys: list[str]) -> str:
    """One line per group: runs, arrived, runs with a cell entry, total weather time, median path ratio ..."""
    head = ["group", "runs", "arrived", "entered a cell", "weather s (total)", "median path ratio",
            "max corr. viol. km", "fly max xte m", "errors"]
    rows = [head] + [_row(label, rs) for label, rs in groups(records, keys).items()]
    widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
    lines = ["  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths))) for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
