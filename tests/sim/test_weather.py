"""Weather model, polygon helpers, the XML structure and its XSD, sensors."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xmlschema
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Polygon

from wxavoid.spec.core.cells import make_cell
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.frame import Aeqd, LegFrame
from wxavoid.spec.sim.sensors import GroundService, Radar, Truth
from wxavoid.spec.sim.scenario import parse_sim_scenario
from wxavoid.spec.sim.weather import MovingCell, make_moving_cell, snapshot
from wxavoid.spec.geometry import MIN_EDGE_M, circle_ring, clip_convex, convex_clean, segment_interval, signed_area
from wxavoid.spec.sim.weather_xml import (XSD_PATH, WeatherSnapshot, WeatherXmlError, XmlPolygon, parse_weather_xml,
                              snapshot_from_rings, write_weather_xml)
from tests.support.strategies import convex_cells

SCHEMA = xmlschema.XMLSchema(str(XSD_PATH))


def xsd_valid(text: str) -> bool:
    try:
        return bool(SCHEMA.is_valid(text))
    except xmlschema.XMLResourceError:      # not even well-formed
        return False

# ---------------------------------------------------------------- polygons


def _accepted_after_rigid_motions(ring: np.ndarray) -> bool:
    for ang in (0.0, 0.7, 2.1, 4.0):
        c, s = math.cos(ang), math.sin(ang)
        xs = [c * x - s * y + 3.0e5 for x, y in ring]
        ys = [s * x + c * y - 1.0e5 for x, y in ring]
        if isinstance(make_cell(xs, ys), str):
            return False
    return True


@given(st.lists(st.tuples(st.floats(-1e5, 1e5), st.floats(-1e5, 1e5)), min_size=1, max_size=30))
def test_convex_clean_lies_in_the_hull_and_the_planner_accepts_it(pts: list) -> None:
    ring = convex_clean(np.array(pts))
    if ring is None:
        return
    hull = Polygon(np.array(pts)).convex_hull
    assert hull.buffer(1e-6).contains(Polygon(ring))
    assert _accepted_after_rigid_motions(ring)


@given(convex_cells())
def test_convex_clean_keeps_a_cell(cell: np.ndarray) -> None:
    ring = convex_clean(cell)
    assert ring is not None and signed_area(ring) > 0.0
    # merging vertices closer than MIN_EDGE_M moves the boundary by less than that
    assert -1e-9 * Polygon(cell).area <= Polygon(cell).area - Polygon(ring).area <= MIN_EDGE_M * Polygon(cell).length + 1e-6 * Polygon(cell).area
    assert _accepted_after_rigid_motions(ring)


@given(convex_cells(), convex_cells())
def test_clip_convex_is_the_intersection(a: np.ndarray, b: np.ndarray) -> None:
    b = b - b.mean(axis=0) + a.mean(axis=0) + (b.mean(axis=0) - a.mean(axis=0)) * 0.01
    region = convex_clean(b)
    got = clip_convex(a, region)
    assert region is not None
    want = Polygon(a).intersection(Polygon(region))      # the clip region is the cleaned ring
    if got is None:
        assert want.area < 1.0e4
    else:
        # cleaning the result merges vertices closer than MIN_EDGE_M: the boundary moves by less than that
        assert Polygon(got).area == pytest.approx(want.area, rel=1e-6, abs=MIN_EDGE_M * Polygon(a).length)
        assert not isinstance(make_cell(list(got[:, 0]), list(got[:, 1])), str)


@given(convex_cells(), st.tuples(st.floats(-6e5, 6e5), st.floats(-6e5, 6e5)),
       st.tuples(st.floats(-6e5, 6e5), st.floats(-6e5, 6e5)))
def test_segment_interval_is_the_part_inside(ring: np.ndarray, a: tuple, b: tuple) -> None:
    ring = convex_clean(ring)
    if math.dist(a, b) < 1.0:
        return
    iv = segment_interval(a, b, ring)
    inside = LineString([a, b]).intersection(Polygon(ring)).length / math.dist(a, b)
    if iv is None:
        assert inside < 1e-6
    else:
        assert iv[1] - iv[0] == pytest.approx(inside, abs=1e-6)


def test_moving_cell_position_and_existence() -> None:
    c = make_moving_cell("c", circle_ring(0.0, 0.0, 1000.0, 6), velocity=(10.0, -5.0), at_s=100.0,
                         t_on_s=50.0, t_off_s=500.0)
    assert c.at(49.0) is None and c.at(500.0) is None
    assert np.allclose(c.at(300.0), c.ring + np.array([2000.0, -1000.0]))
    assert len(snapshot([c], 60.0)) == 1 and snapshot([c], 600.0) == []


@pytest.mark.parametrize("ring, msg", [
    (np.array([[0.0, 0.0], [1000.0, 0.0], [200.0, 200.0], [0.0, 1000.0]]), "not convex"),
    (np.array([[0.0, 0.0], [1000.0, 0.0], [2000.0, 0.0]]), "degenerate"),
])
def test_bad_cells_are_refused(ring: np.ndarray, msg: str) -> None:
    with pytest.raises(ValueError, match=msg):
        make_moving_cell("weather[0]", ring)


# ---------------------------------------------------------------- XML

lon = st.floats(-180.0, 180.0, allow_nan=False)
lat = st.floats(-90.0, 90.0, allow_nan=False)


@st.composite
def snapshots(draw) -> WeatherSnapshot:
    polys = []
    for _ in range(draw(st.integers(0, 4))):
        k = draw(st.integers(3, 10))
        polys.append(XmlPolygon(tuple(draw(st.lists(lon, min_size=k, max_size=k))),
                                tuple(draw(st.lists(lat, min_size=k, max_size=k))),
                                draw(st.floats(1e-9, 1e8).filter(lambda v: v > 0.0)), (draw(lon), draw(lat))))
    t = draw(st.none() | st.floats(-1e9, 1e9))
    return WeatherSnapshot(tuple(polys), t)


@given(snapshots())
def test_xml_round_trips_and_is_valid_against_the_xsd(w: WeatherSnapshot) -> None:
    text = write_weather_xml(w)
    back = parse_weather_xml(text)
    assert back == w
    assert write_weather_xml(back) == text
    SCHEMA.validate(text)


def test_rings_to_xml_carry_area_and_cg() -> None:
    aeqd = Aeqd.at_midpoint((9.2, 47.5), (12.0, 50.0), 6371008.8)
    ring = circle_ring(1.0e4, -2.0e4, 27151.5, 24)
    w = snapshot_from_rings([ring], aeqd, time_s=900.0)
    (p,) = w.polygons
    assert p.area_km2 == pytest.approx(Polygon(ring).area / 1e6, rel=1e-12)
    assert aeqd.forward(*p.cg) == pytest.approx((1.0e4, -2.0e4), abs=1e-3)
    assert parse_weather_xml(write_weather_xml(w)) == w


GOOD = write_weather_xml(WeatherSnapshot((XmlPolygon((10.0, 10.5, 10.2), (48.0, 48.1, 48.5), 700.0, (10.2, 48.2)),),
                                         600.0))


def _line_of(text: str, needle: str) -> int:
    return text[:text.index(needle)].count("\n") + 1


@pytest.mark.parametrize("mutate, needle, detail", [
    (lambda s: s.replace("<Area>700.0</Area>", "<Area>abc</Area>"), "<Area>", "not a finite number"),
    (lambda s: s.replace("<Area>700.0</Area>", "<Area>NaN</Area>"), "<Area>", "not a finite number"),
    (lambda s: s.replace("<Area>700.0</Area>", "<Area>-1.0</Area>"), "<Area>", "outside"),
    (lambda s: s.replace("<Area>700.0</Area>", ""), "<CG>", "expected <Area>"),
    (lambda s: s.replace("48.0 48.1 48.5", "48.0 48.1 95.0"), "<Latitude>48", "outside"),
    (lambda s: s.replace("10.0 10.5 10.2", "10.0 10.5"), "<Longitude>10.0", "2 values"),
    (lambda s: s.replace("<Polygon>", '<Polygon id="1">'), "<Polygon", "unexpected attribute"),
    (lambda s: s.replace("</CG>", "</CG>\n    <Extra/>"), "<Extra", "unexpected <Extra>"),
    (lambda s: s.replace("<WeatherData", "<Weather").replace("</WeatherData>", "</Weather>"), "<Weather", "root element"),
    (lambda s: s.replace("</Polygon>", ""), "</WeatherData>", "not well-formed"),
    (lambda s: s.replace('time_s="600.0"', 'time_s="soon"'), "<WeatherData", "time_s"),
])
def test_malformed_files_name_the_line_and_fail_the_xsd_too(mutate, needle: str, detail: str) -> None:
    bad = mutate(GOOD)
    with pytest.raises(WeatherXmlError, match=detail) as exc:
        parse_weather_xml(bad, "w.xml")
    assert exc.value.line == _line_of(bad, needle)
    assert str(exc.value).startswith(f"w.xml:{exc.value.line}: ")
    assert not xsd_valid(bad)


def test_unequal_lists_are_refused_though_xsd_1_0_cannot_say_so() -> None:
    bad = GOOD.replace("48.0 48.1 48.5", "48.0 48.1 48.5 48.6")
    assert xsd_valid(bad)
    with pytest.raises(WeatherXmlError, match="<Latitude>: 4 values"):
        parse_weather_xml(bad)


@pytest.mark.parametrize("doc", [
    '<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;">]>\n'
    '<WeatherData><Polygon><Longitude>&lol2;</Longitude></Polygon></WeatherData>',
    '<?xml version="1.0"?>\n<!DOCTYPE x [<!ENTITY e SYSTEM "file:///etc/passwd">]>\n<WeatherData>&e;</WeatherData>',
    '<?xml version="1.0"?>\n<!DOCTYPE WeatherData SYSTEM "http://example.invalid/w.dtd">\n<WeatherData/>',
])
def test_doctype_and_entities_are_refused(doc: str) -> None:
    with pytest.raises(WeatherXmlError, match="DOCTYPE") as exc:
        parse_weather_xml(doc)
    assert exc.value.line == 2


def test_size_limit_and_undefined_entities() -> None:
    with pytest.raises(WeatherXmlError, match="limit"):
        parse_weather_xml(GOOD, max_bytes=100)
    with pytest.raises(WeatherXmlError, match="not well-formed"):
        parse_weather_xml(GOOD.replace("700.0", "&big;"))


# ---------------------------------------------------------------- sensors


def _cells() -> tuple[MovingCell, ...]:
    return (make_moving_cell("a", circle_ring(30000.0, 0.0, 8000.0, 16)),                 # ahead, in range
            make_moving_cell("b", circle_ring(58000.0, 20000.0, 9000.0, 16)),              # straddles the arc
            make_moving_cell("c", circle_ring(-30000.0, 0.0, 8000.0, 16)),                 # behind
            make_moving_cell("d", circle_ring(0.0, 50000.0, 8000.0, 16), velocity=(0.0, -20.0)))  # abeam, moving


@settings(max_examples=60)
@given(st.floats(0.0, 2.0 * math.pi), st.floats(10.0, 90.0), st.floats(0.0, 3000.0))
def test_radar_reports_only_what_lies_in_its_coverage(heading: float, half: float, t: float) -> None:
    radar = Radar(_cells(), range_m=60000.0, half_angle_deg=half)
    scan = radar.scan(t, (0.0, 0.0), heading)
    cov = Polygon(scan.coverage)
    seen = 0.0
    for ring in scan.cells:
        assert cov.buffer(1.0).contains(Polygon(ring))
        assert not isinstance(make_cell(list(ring[:, 0]), list(ring[:, 1])), str)
        seen += Polygon(ring).area
    truth = sum(Polygon(r).intersection(cov).area for r in snapshot(radar.cells, t))
    assert seen == pytest.approx(truth, rel=1e-6, abs=1e3)


def test_radar_sees_ahead_not_behind() -> None:
    scan = Radar(_cells()).scan(0.0, (0.0, 0.0), 0.0)            # heading east, ±60°, 60 km
    areas = sorted(Polygon(r).area for r in scan.cells)
    full = Polygon(circle_ring(0.0, 0.0, 8000.0, 16)).area
    assert len(areas) == 2 and areas[1] == pytest.approx(full)      # a whole, b clipped, c and d unseen
    assert areas[0] < Polygon(circle_ring(0.0, 0.0, 9000.0, 16)).area
    assert scan.partial == (False, True)           # b is cut by the arc: no velocity from it
    with pytest.raises(ValueError, match="radar_half_angle_deg"):
        Radar(_cells(), half_angle_deg=120.0)


def test_ground_service_shows_the_latest_snapshot() -> None:
    late = make_moving_cell("late", circle_ring(0.0, 0.0, 5000.0, 8), t_on_s=960.0)
    moving = make_moving_cell("m", circle_ring(1.0e5, 0.0, 5000.0, 8), velocity=(10.0, 0.0))
    g = GroundService((late, moving), period_s=900.0)
    s = g.scan(1799.0, (0.0, 0.0), 0.0)
    assert s.data_time_s == 900.0 and len(s.cells) == 1
    assert np.allclose(s.cells[0], moving.at(900.0))
    s = g.scan(1800.0, (0.0, 0.0), 0.0)
    assert s.data_time_s == 1800.0 and len(s.cells) == 2
    assert Truth((late, moving)).scan(1000.0, (0.0, 0.0), 0.0).data_time_s == 1000.0


# ---------------------------------------------------------------- scenario


@pytest.mark.parametrize("patch, field", [
    ({"weather": [{"lon": [10.0, 10.1], "lat": [48.0, 48.1]}]}, "weather[0]"),
    ({"weather": [{"circle": {"centre": [10.0, 48.0]}}]}, "weather[0].circle"),
    ({"weather": [{"circle": {"centre": [10.0, 48.0], "radius_km": 5}, "velocity_kmh": [1]}]}, "weather[0].velocity_kmh"),
    ({"weather": [{"circle": {"centre": [10.0, 48.0], "radius_km": 5}, "colour": 1}]}, "weather[0].colour"),
    ({"sim": {"gain_k": 2.0}}, "sim.gain_k"),
    ({"sim": {"sensor": "lidar"}}, "sim.sensor"),
    ({"sim": {"n_intent": 0}}, "sim.n_intent"),
    ({"sim": {"warp": 1}}, "sim.warp"),
    ({"params": {"n_intent": 2}}, "params.n_intent"),
    ({"wind": 1}, "wind"),
])
def test_scenario_errors_name_the_field(patch: dict, field: str) -> None:
    doc = {"source": [9.2, 47.5], "target": [12.0, 50.0], **patch}
    with pytest.raises(WxaError) as exc:
        parse_sim_scenario(doc)
    assert str(exc.value).startswith(field)


def test_scenario_with_an_xml_snapshot(tmp_path) -> None:
    aeqd = Aeqd.at_midpoint((9.2, 47.5), (12.0, 50.0), 6371008.8)
    leg = LegFrame.between(aeqd.forward(9.2, 47.5), aeqd.forward(12.0, 50.0))
    ring = circle_ring(*leg.from_leg(0.0, 1.5e5), 20000.0, 12)
    (tmp_path / "w.xml").write_text(write_weather_xml(snapshot_from_rings([ring], aeqd)))
    scn = parse_sim_scenario({"source": [9.2, 47.5], "target": [12.0, 50.0], "weather_xml": "w.xml"}, tmp_path)
    (cell,) = scn.cells
    assert Polygon(cell.ring).area == pytest.approx(Polygon(ring).area, rel=1e-9)
    (tmp_path / "bad.xml").write_text(GOOD.replace("<Area>700.0</Area>", "<Area>x</Area>"))
    with pytest.raises(WeatherXmlError, match=r"bad.xml:6:"):
        parse_sim_scenario({"source": [9.2, 47.5], "target": [12.0, 50.0], "weather_xml": "bad.xml"}, tmp_path)
