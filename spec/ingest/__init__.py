"""Real weather in: radar files -> convex cells (GeoJSON) -> forecasts -> plan.

Python only (not mirrored by the C core). Readers (`odim`, `nexrad`) give a
format-independent `ReflectivityGrid`; `cells_from_grid` turns it into convex
lon/lat cells; `geojson` writes and reads them; `crop` selects an area;
`nowcast` scores forecasts. Py-ART is imported only when a NEXRAD file is read."""

from __future__ import annotations

from typing import Any

from wxavoid.spec.ingest.errors import (BadArgumentError, CorruptFileError, GeoJSONError, IngestError, NoCellsError,
                                OutsideBboxError, UnknownFormatError)
from wxavoid.spec.ingest.formats import FORMATS, detect_format, read_grid
from wxavoid.spec.ingest.grid import ReflectivityGrid

_NEEDS_SHAPELY = ("CellOptions", "RadarCell", "cells_from_grid")
try:
    from wxavoid.spec.ingest.cells_from_grid import CellOptions, RadarCell, cells_from_grid
except ModuleNotFoundError as _exc:          # shapely is in the [ingest] extra: --help must work without it
    _missing = _exc

    def __getattr__(name: str) -> Any:
        if name in _NEEDS_SHAPELY:
            raise ModuleNotFoundError(str(_missing), name=_missing.name)
        raise AttributeError(f"module 'wxavoid.spec.ingest' has no attribute {name!r}")

__all__ = ["CellOptions", "RadarCell", "cells_from_grid", "ReflectivityGrid", "FORMATS", "detect_format",
           "read_grid", "IngestError", "BadArgumentError", "CorruptFileError", "GeoJSONError", "NoCellsError",
           "OutsideBboxError", "UnknownFormatError"]
