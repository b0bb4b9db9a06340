"""Errors of the weather ingest: `ValueError` subclasses whose message names
the bad field (a file, an attribute, an argument) and whose `code` is the
status the CLI prints."""

from __future__ import annotations


class IngestError(ValueError):
    """A bad weather input; `field` names what is wrong."""

    code = "bad_weather"

    def __init__(self, field: str, detail: str) -> None:
        self.field = field
        self.detail = detail
        super().__init__(f"{field}: {detail}")


class UnknownFormatError(IngestError):
    """The file is none of the formats read here (or not the one asked for)."""

    code = "unknown_format"


class CorruptFileError(IngestError):
    """The file is of a known format but truncated or lacks a required item."""

    code = "corrupt_file"


class NoCellsError(IngestError):
    """No region reaches the threshold (or none passes the area filter)."""

    code = "no_cells"


class OutsideBboxError(IngestError):
    """Cells exist, but none meets the bounding box asked for."""

    code = "outside_bbox"


class GeoJSONError(IngestError):
    """A GeoJSON document that is not a FeatureCollection of cell polygons."""

    code = "bad_geojson"


class BadArgumentError(IngestError):
    """An argument (threshold, limits, bbox, site) out of range."""

    code = "bad_argument"
