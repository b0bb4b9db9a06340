"""The one style of every picture wxavoid draws (maps, HTML pages, charts): colours, the dBZ
scale, fonts and the rules that make a figure the same bytes for the same input."""

from __future__ import annotations

from typing import Any

# Reflectivity, dBZ: the NWS-style steps from 5 to 75 dBZ (lower bound of each colour).
DBZ_BOUNDS: tuple[float, ...] = (5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0, 65.0, 70.0, 75.0)
DBZ_COLOURS: tuple[str, ...] = ("#04e9e7", "#019ff4", "#0300f4", "#02fd02", "#01c501", "#008e00", "#fdf802",
                                "#e5bc00", "#fd9500", "#fd0000", "#d40000", "#bc0000", "#f800fd", "#9854c6")

# Forecast sets by order of valid time: the earliest strongest.
SET_COLOURS: tuple[str, ...] = ("#d62728", "#ff7f0e", "#e6b800", "#8c564b", "#9467bd")
# Route pieces by what the planner judged they meet.
ROUTE_COLOURS: dict[str, str] = {"clear": "#1f4fd8", "weather": "#d62728", "near": "#ff7f0e"}
TRUTH_COLOUR = "#444444"          # weather observed later (the judge's truth)
CORRIDOR_COLOUR = "#333333"
LEG_COLOUR = "#888888"
FLOWN_COLOUR = "#111111"
COAST_COLOUR = "#5a6f80"
BORDER_COLOUR = "#8a7a6a"

FONT = "DejaVu Sans"              # ships with matplotlib: the same glyphs on every machine
PNG_METADATA: dict[str, Any] = {"Software": None}     # no version string: same bytes on every run
PDF_METADATA: dict[str, Any] = {"Creator": None, "Producer": None, "CreationDate": None}
SVG_METADATA: dict[str, Any] = {"Creator": None, "Date": None}


def set_colour(k: int) -> str:
    """Colour of forecast set k (1-based)."""
    return SET_COLOURS[min(k, len(SET_COLOURS)) - 1]


def dbz_colour(dbz: float) -> str | None:
    """Colour of one reflectivity value (None below the lowest step)."""
    out = None
    for lo, c in zip(DBZ_BOUNDS, DBZ_COLOURS):
        if dbz >= lo:
            out = c
    return out
