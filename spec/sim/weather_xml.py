"""The thesis's XML weather structure (§3.1, Fig. 11): read, check, write.

Format: spec/sim/weather.xsd. Parsing is safe by construction: the input is
limited to MAX_BYTES, read with the stdlib's expat directly, and any DOCTYPE
(hence any entity declaration, internal or external) is refused before it is
processed; only XML's five predefined entities and character references
remain, which expand to one character each. Every structural or value
problem raises WeatherXmlError naming the source and the line.

Writing back out round-trips: numbers are written with repr (the shortest
text that reads back to the same double), so parse(write(w)) == w."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat

import numpy as np

from wxavoid.spec.core.frame import Aeqd

MAX_BYTES = 4 * 1024 * 1024
MAX_POLYGONS = 4096
MAX_VERTICES = 256
XSD_PATH = Path(__file__).with_name("weather.xsd")

# xs:double's finite lexical forms (INF and NaN are refused).
_DOUBLE = re.compile(r"[+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?\Z")


class WeatherXmlError(ValueError):
    """A malformed weather file; `line` is 1-based."""

    def __init__(self, source: str, line: int, detail: str) -> None:
        self.source, self.line = source, line
        super().__init__(f"{source}:{line}: {detail}")


@dataclass(frozen=True)
class XmlPolygon:
    lon: tuple[float, ...]
    lat: tuple[float, ...]
    area_km2: float
    cg: tuple[float, float]        # (lon, lat)


@dataclass(frozen=True)
class WeatherSnapshot:
    polygons: tuple[XmlPolygon, ...]
    time_s: float | None = None


@dataclass
class _Node:
    tag: str
    attrs: dict[str, str]
    line: int
    text: list[str] = field(default_factory=list)
    children: list["_Node"] = field(default_factory=list)


def _tree(data: bytes, source: str) -> _Node:
    p = expat.ParserCreate()
    stack: list[_Node] = []
    root: list[_Node] = []

    def fail(detail: str) -> None:
        raise WeatherXmlError(source, p.CurrentLineNumber, detail)

    def start(tag: str, attrs: dict[str, str]) -> None:
        node = _Node(tag, attrs, p.CurrentLineNumber)
        if stack:
            stack[-1].children.append(node)
        elif root:
            fail("more than one root element")
        else:
            root.append(node)
        if len(stack) >= 4:
            fail(f"<{tag}>: nested too deep")
        stack.append(node)

    def end(tag: str) -> None:
        stack.pop()

    def text(s: str) -> None:
        if stack:
            stack[-1].text.append(s)

    def no_doctype(*_a: object) -> None:
        fail("DOCTYPE declarations are not allowed (no DTD, no entities)")

    def no_entity(*_a: object) -> int:
        fail("entity declarations and external entities are not allowed")
        return 0

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.CharacterDataHandler = text
    p.StartDoctypeDeclHandler = no_doctype
    p.EntityDeclHandler = no_entity
    p.ExternalEntityRefHandler = no_entity
    p.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    try:
        p.Parse(data, True)
    except expat.ExpatError as exc:
        raise WeatherXmlError(source, exc.lineno, f"not well-formed XML: {expat.ErrorString(exc.code)}") from None
    return root[0]


def _numbers(node: _Node, source: str, lo: float, hi: float, count: tuple[int, int]) -> tuple[float, ...]:
    words = "".join(node.text).split()
    if not count[0] <= len(words) <= count[1]:
        want = str(count[0]) if count[0] == count[1] else f"{count[0]}..{count[1]}"
        raise WeatherXmlError(source, node.line, f"<{node.tag}>: {len(words)} values, expected {want}")
    out = []
    for w in words:
        if not _DOUBLE.match(w):
            raise WeatherXmlError(source, node.line, f"<{node.tag}>: {w!r} is not a finite number")
        v = float(w)
        if not lo <= v <= hi:
            raise WeatherXmlError(source, node.line, f"<{node.tag}>: {w} outside [{lo:g}, {hi:g}]")
        out.append(v)
    return tuple(out)


def _children(node: _Node, source: str, names: tuple[str, ...]) -> list[_Node]:
    """Exactly the children `names`, in order; no attributes, no stray text."""
    if node.attrs:
        raise WeatherXmlError(source, node.line, f"<{node.tag}>: unexpected attribute {sorted(node.attrs)[0]!r}")
    if "".join(node.text).strip():
        raise WeatherXmlError(source, node.line, f"<{node.tag}>: unexpected text")
    got = [c.tag for c in node.children]
    if got != list(names):
        for i, want in enumerate(names):
            if i >= len(got):
                raise WeatherXmlError(source, node.line, f"<{node.tag}>: missing <{want}>")
            if got[i] != want:
                raise WeatherXmlError(source, node.children[i].line, f"<{node.tag}>: found <{got[i]}>, expected <{want}>")
        raise WeatherXmlError(source, node.children[len(names)].line, f"<{node.tag}>: unexpected <{got[len(names)]}>")
    for c in node.children:
        if c.children:
            if c.tag != "CG":
                raise WeatherXmlError(source, c.children[0].line, f"<{c.tag}>: unexpected <{c.children[0].tag}>")
        elif c.attrs:
            raise WeatherXmlError(source, c.line, f"<{c.tag}>: unexpected attribute {sorted(c.attrs)[0]!r}")
    return node.children


def _polygon(node: _Node, source: str) -> XmlPolygon:
    lon_n, lat_n, area_n, cg_n = _children(node, source, ("Longitude", "Latitude", "Area", "CG"))
    lon = _numbers(lon_n, source, -180.0, 180.0, (3, MAX_VERTICES))
    lat = _numbers(lat_n, source, -90.0, 90.0, (3, MAX_VERTICES))
    if len(lon) != len(lat):
        raise WeatherXmlError(source, lat_n.line, f"<Latitude>: {len(lat)} values, <Longitude> has {len(lon)}")
    (area,) = _numbers(area_n, source, 0.0, 1.0e8, (1, 1))
    if area == 0.0:
        raise WeatherXmlError(source, area_n.line, "<Area>: must be > 0")
    cg_lon_n, cg_lat_n = _children(cg_n, source, ("Longitude", "Latitude"))
    (cg_lon,) = _numbers(cg_lon_n, source, -180.0, 180.0, (1, 1))
    (cg_lat,) = _numbers(cg_lat_n, source, -90.0, 90.0, (1, 1))
    return XmlPolygon(lon, lat, area, (cg_lon, cg_lat))


def parse_weather_xml(data: bytes | str, source: str = "<string>", max_bytes: int = MAX_BYTES) -> WeatherSnapshot:
    """Check a weather document against weather.xsd's rules and read it."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    if len(raw) > max_bytes:
        raise WeatherXmlError(source, 1, f"{len(raw)} bytes, limit {max_bytes}")
    root = _tree(raw, source)
    if root.tag != "WeatherData":
        raise WeatherXmlError(source, root.line, f"root element <{root.tag}>, expected <WeatherData>")
    time_s = None
    for k, v in root.attrs.items():
        if k != "time_s":
            raise WeatherXmlError(source, root.line, f"<WeatherData>: unexpected attribute {k!r}")
        if not _DOUBLE.match(v.strip()) or not -1.0e9 <= float(v) <= 1.0e9:
            raise WeatherXmlError(source, root.line, f"<WeatherData>: time_s {v!r} is not a number in [-1e9, 1e9]")
        time_s = float(v)
    if "".join(root.text).strip():
        raise WeatherXmlError(source, root.line, "<WeatherData>: unexpected text")
    polys = []
    for c in root.children:
        if c.tag != "Polygon":
            raise WeatherXmlError(source, c.line, f"<WeatherData>: unexpected <{c.tag}>, expected <Polygon>")
        if len(polys) == MAX_POLYGONS:
            raise WeatherXmlError(source, c.line, f"more than {MAX_POLYGONS} polygons")
        polys.append(_polygon(c, source))
    return WeatherSnapshot(tuple(polys), time_s)


def read_weather_xml(path: str | Path, max_bytes: int = MAX_BYTES) -> WeatherSnapshot:
    p = Path(path)
    size = p.stat().st_size
    if size > max_bytes:
        raise WeatherXmlError(str(p), 1, f"{size} bytes, limit {max_bytes}")
    return parse_weather_xml(p.read_bytes(), str(p), max_bytes)


def _fmt(v: float) -> str:
    if not math.isfinite(v):
        raise ValueError(f"cannot write non-finite value {v!r}")
    return repr(float(v))


def write_weather_xml(w: WeatherSnapshot) -> str:
    """The document for a snapshot (UTF-8 text)."""
    head = "<WeatherData>" if w.time_s is None else f'<WeatherData time_s="{_fmt(w.time_s)}">'
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', head]
    for poly in w.polygons:
        lines += [
            "  <Polygon>",
            f"    <Longitude>{' '.join(_fmt(v) for v in poly.lon)}</Longitude>",
            f"    <Latitude>{' '.join(_fmt(v) for v in poly.lat)}</Latitude>",
            f"    <Area>{_fmt(poly.area_km2)}</Area>",
            f"    <CG><Longitude>{_fmt(poly.cg[0])}</Longitude><Latitude>{_fmt(poly.cg[1])}</Latitude></CG>",
            "  </Polygon>",
        ]
    lines.append("</WeatherData>")
    return "\n".join(lines) + "\n"


def snapshot_from_rings(rings: list[np.ndarray], aeqd: Aeqd, time_s: float | None = None) -> WeatherSnapshot:
    """Local-frame rings (metres) -> a snapshot in lon/lat, with Area and CG computed
    in the local frame (shoelace area in km^2, area centroid projected back)."""
    from wxavoid.spec.core.forecast import centroid
    from wxavoid.spec.geometry import signed_area

    polys = []
    for ring in rings:
        ll = [aeqd.inverse(float(x), float(y)) for x, y in ring]
        cx, cy = centroid(ring)
        polys.append(XmlPolygon(tuple(p[0] for p in ll), tuple(p[1] for p in ll),
                                abs(signed_area(ring)) / 1.0e6, aeqd.inverse(cx, cy)))
    return WeatherSnapshot(tuple(polys), time_s)
