"""NEXRAD site positions for Level II files that carry none (message-1
"ARCHIVE2." volumes from before 2008) and for `--site ICAO` overrides.

To add a site: append `ICAO: (lat_deg, lon_deg, antenna_alt_m)` to SITES with
the position from NOAA NCEI's station list (HOMR, "NEXRAD" network) or from a
recent message-31 volume of the same radar (its volume-data block carries the
position: `pyart.io.read_nexrad_archive(f).latitude` / `.longitude` /
`.altitude`). The three below were taken from such volumes."""

from __future__ import annotations

from spec.ingest.errors import BadArgumentError

SITES: dict[str, tuple[float, float, float]] = {
    "KLBB": (33.65414047, -101.81416321, 1029.0),   # Lubbock TX (KLBB20160601_150025_V06)
    "KATX": (48.19472122, -122.49569702, 195.0),    # Seattle WA (Py-ART sample msg31 volume)
    "KBMX": (33.172, -86.770, 231.3),               # Birmingham AL (Py-ART sample Level III)
}


def site_position(icao: str) -> tuple[float, float, float]:
    """(lat, lon, altitude m) of a NEXRAD site; an unknown ICAO raises BadArgumentError."""
    key = icao.strip().upper()
    if key not in SITES:
        raise BadArgumentError("site", f"{icao!r} not in the site table {sorted(SITES)} (see spec/ingest/sites.py to add one)")
    return SITES[key]
