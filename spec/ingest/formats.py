"""Format detection and the one entry point `read_grid(path, format=None)`.

Detected from the first bytes (after gzip/bzip2 decompression of the whole
file, as NEXRAD archives are often stored): HDF5's signature -> `odim`;
"AR2V" or "ARCHIVE2" -> `nexrad2`; a WMO heading (e.g. "SDUS54 KBMX 020205",
optionally after NOAAPORT's SOH line) -> `nexrad3`. `format=` skips detection.
Files above MAX_FILE_BYTES are refused before any reader sees them."""

from __future__ import annotations

import bz2
import gzip
import re
import zlib
from pathlib import Path

from wxavoid.spec.ingest.errors import CorruptFileError, UnknownFormatError
from wxavoid.spec.ingest.grid import ReflectivityGrid

FORMATS: tuple[str, ...] = ("odim", "nexrad2", "nexrad3")
HDF5_MAGIC = b"\x89HDF\r\n\x1a\n"
MAX_FILE_BYTES = 512 * 1024 * 1024     # a full NEXRAD Level II volume is ~10-100 MB, an OPERA composite ~1 MB
_WMO = re.compile(rb"^(\x01\r\r\n[0-9 ]*\r\r\n)?[A-Z]{4}[0-9]{2} [A-Z]{4} [0-9]{6}")


def _head(path: str, n: int = 64) -> bytes:
    try:
        size = Path(path).stat().st_size
        if size > MAX_FILE_BYTES:
            raise CorruptFileError(path, f"is {size} bytes, more than {MAX_FILE_BYTES} (not a radar file of a "
                                   "size read here)")
        with open(path, "rb") as f:
            head = f.read(n)
        if head[:2] == b"\x1f\x8b":
            with gzip.open(path, "rb") as g:
                return g.read(n)
        if head[:3] == b"BZh":
            with bz2.open(path, "rb") as b:
                return b.read(n)
        return head
    except FileNotFoundError:
        raise CorruptFileError(path, "no such file") from None
    except (OSError, EOFError, zlib.error) as exc:
        raise CorruptFileError(path, f"cannot be read ({exc})") from None


def detect_format(path: str | Path) -> str:
    """One of FORMATS, from the file's first bytes; UnknownFormatError otherwise."""
    p = str(path)
    head = _head(p)
    if head.startswith(HDF5_MAGIC):
        return "odim"
    if head.startswith(b"AR2V") or head.startswith(b"ARCHIVE2"):
        return "nexrad2"
    if _WMO.match(head):
        return "nexrad3"
    if not head:
        raise CorruptFileError(p, "is empty")
    raise UnknownFormatError(p, f"not ODIM HDF5, NEXRAD Level II or Level III (starts {head[:8]!r}); "
                             f"give --format {'|'.join(FORMATS)} to force a reader")


def read_grid(path: str | Path, format: str | None = None, site: str | None = None) -> ReflectivityGrid:
    """Read a radar file as a reflectivity grid; `site` (ICAO) is for NEXRAD only."""
    if format is not None:
        _head(str(path))        # exists, readable, not oversized, as detection checks
    fmt = detect_format(path) if format is None else format
    if fmt not in FORMATS:
        raise UnknownFormatError("format", f"{fmt!r} not one of {FORMATS}")
    if fmt == "odim":
        from wxavoid.spec.ingest.odim import read_odim

        return read_odim(path)
    from wxavoid.spec.ingest.nexrad import read_nexrad

    return read_nexrad(path, 2 if fmt == "nexrad2" else 3, site)
