"""Real weather in: radar files -> convex cells (GeoJSON) -> forecasts -> plan.

Python only (not mirrored by the C core). Readers (`odim`, `nexrad`) give a
format-independent `ReflectivityGrid`; `cells_from_grid` turns it into convex
lon/lat cells; `geojson` writes and reads them; `crop` selects an area;
`nowcast` scores forecasts. Py-ART is imported only when a NEXRAD file is read."""

from spec.ingest.cells_from_grid import CellOptions, RadarCell, cells_from_grid
from spec.ingest.errors import (BadArgumentError, CorruptFileError, GeoJSONError, IngestError, NoCellsError,
                                OutsideBboxError, UnknownFormatError)
from spec.ingest.formats import FORMATS, detect_format, read_grid
from spec.ingest.grid import ReflectivityGrid

__all__ = ["CellOptions", "RadarCell", "cells_from_grid", "ReflectivityGrid", "FORMATS", "detect_format",
           "read_grid", "IngestError", "BadArgumentError", "CorruptFileError", "GeoJSONError", "NoCellsError",
           "OutsideBboxError", "UnknownFormatError"]
