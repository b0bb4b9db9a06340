"""NEXRAD site positions for Level II files that carry none (message-1
"ARCHIVE2." volumes from before 2008) and for `--site ICAO` overrides.

The table is Py-ART's own (`pyart.io.nexrad_common.NEXRAD_LOCATIONS`: every
WSR-88D and TDWR site from NOAA's HOMR, lat/lon degrees, ground elevation in
feet), copied once and converted to metres. Py-ART's `get_nexrad_location`
converts its table entry in place on every call, so it is not used: the copy
is taken before any file is read (`nexrad._read` calls `site_table()` first).
A site missing from Py-ART's table is added to EXTRA_SITES with its position
from NOAA NCEI's station list or from a recent message-31 volume of the same
radar (`pyart.io.read_nexrad_archive(f).latitude` / `.longitude` / `.altitude`)."""

from __future__ import annotations

import re
from functools import cache

from wxavoid.spec.ingest.errors import BadArgumentError

FEET_M = 0.3048
ICAO = re.compile(r"^[A-Z]{4}$")
# ICAO: (lat_deg, lon_deg, altitude_m) for sites Py-ART's table lacks; these take precedence.
EXTRA_SITES: dict[str, tuple[float, float, float]] = {}


@cache
def site_table() -> dict[str, tuple[float, float, float]]:
    """Every known NEXRAD site: ICAO -> (lat deg, lon deg, altitude m)."""
    from pyart.io.nexrad_common import NEXRAD_LOCATIONS

    table = {k.upper(): (float(v["lat"]), float(v["lon"]), float(v["elev"]) * FEET_M)
             for k, v in NEXRAD_LOCATIONS.items()}
    return {**table, **EXTRA_SITES}


def clean_icao(raw: object) -> str | None:
    """An ICAO from a header or file name ("KLBB"), or None when it is blank or not four letters."""
    text = raw.decode("ascii", "replace") if isinstance(raw, bytes) else str(raw or "")
    key = text.replace("\x00", "").strip().upper()
    return key if ICAO.match(key) else None


def site_position(icao: str, field: str = "site") -> tuple[float, float, float]:
    """(lat, lon, altitude m) of a NEXRAD site; an unknown ICAO raises BadArgumentError naming `field`."""
    key = icao.strip().upper()
    table = site_table()
    if key not in table:
        raise BadArgumentError(field, f"{icao!r} not in the NEXRAD site table ({len(table)} sites, Py-ART's "
                               "pyart.io.nexrad_common; see spec/ingest/sites.py to add one)")
    return table[key]
