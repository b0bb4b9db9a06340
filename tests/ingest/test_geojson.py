"""GeoJSON: cells round-trip (CCW, closed, [lon, lat]), sets group into the
scenario's forecasts, bad documents name the field, route output."""

from __future__ import annotations

import json
from datetime import datetime, timezone

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st

from wxavoid.spec.ingest.cells_from_grid import RadarCell
from wxavoid.spec.ingest.errors import GeoJSONError
from wxavoid.spec.ingest.geojson import (cells_collection, ccw_ring, iso_utc, parse_time, read_features, route_geojson,
                                 weather_sets)

T0 = datetime(2018, 8, 24, 18, 45, tzinfo=timezone.utc)

coords = st.integers(-1000, 1000).map(lambda i: i / 1000.0)      # a lattice: offsets keep vertices distinct
convex_rings = st.lists(st.tuples(coords, coords), min_size=3, max_size=30).map(
    lambda p: shapely.convex_hull(shapely.multipoints(np.array(p)))).filter(
    lambda h: isinstance(h, shapely.Polygon)).map(lambda h: np.asarray(h.exterior.coords)[:-1])


def signed_area(ring: list[list[float]]) -> float:
    x, y = np.array(ring)[:, 0], np.array(ring)[:, 1]
    return 0.5 * float(np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]))


@given(st.lists(convex_rings, min_size=1, max_size=5), st.booleans(), st.floats(-170, 170), st.floats(-80, 80))
def test_cells_round_trip_ccw_and_closed(rings: list[np.ndarray], flip: bool, lon0: float, lat0: float) -> None:
    cells = [RadarCell(r[::-1, 0] + lon0 if flip else r[:, 0] + lon0, r[::-1, 1] + lat0 if flip else r[:, 1] + lat0,
                       45.0, 10.0) for r in rings]
    doc = json.loads(json.dumps(cells_collection(cells, T0, 40.0, "test")))
    for f in doc["features"]:
        ring = f["geometry"]["coordinates"][0]
        assert ring[0] == ring[-1] and signed_area(ring) > 0.0
        assert set(f["properties"]) == {"id", "time", "threshold_dbz", "max_dbz", "area_km2", "source"}
    back = read_features(doc)
    for c, b in zip(cells, back):
        assert shapely.Polygon(np.column_stack([c.lon, c.lat])).equals(shapely.Polygon(np.column_stack([b.lon, b.lat])))
        assert len(b.lon) == len(c.lon)             # no closing vertex
    sets = weather_sets(back)
    assert len(sets) == 1 and len(sets[0]) == len(cells)


def test_ccw_ring_drops_a_given_closing_vertex() -> None:
    ring = ccw_ring([0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0])      # clockwise, closed
    assert ring == [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]


def feature(set_: int | None, lon0: float = 0.0) -> dict:
    props = {"id": 1} if set_ is None else {"id": 1, "set": set_}
    ring = [[lon0, 0.0], [lon0 + 1.0, 0.0], [lon0, 1.0], [lon0, 0.0]]
    return {"type": "Feature", "properties": props, "geometry": {"type": "Polygon", "coordinates": [ring]}}


def test_sets_group_in_order() -> None:
    doc = {"type": "FeatureCollection", "features": [feature(2, 5.0), feature(1), feature(2, 7.0), feature(3)]}
    sets = weather_sets(read_features(doc))
    assert [len(s) for s in sets] == [1, 2, 1]
    assert sets[1][0]["lon"] == [5.0, 6.0, 5.0]
    assert sets[0][0] == {"lon": [0.0, 1.0, 0.0], "lat": [0.0, 0.0, 1.0]}


@pytest.mark.parametrize("doc, field", [
    ({"type": "Feature"}, "geojson.type"),
    ({"type": "FeatureCollection", "features": {}}, "geojson.features"),
    ({"type": "FeatureCollection", "features": [feature(0)]}, r"features\[0\].properties.set"),
    ({"type": "FeatureCollection", "features": [feature(1), feature(3)]}, "sets \\[2\\] are empty"),
    ({"type": "FeatureCollection", "features": []}, "holds no cell"),
])
def test_bad_collections_name_the_field(doc: dict, field: str) -> None:
    with pytest.raises(GeoJSONError, match=field):
        weather_sets(read_features(doc))


@pytest.mark.parametrize("change, field", [
    (lambda g: g.update(type="Point"), r"features\[0\].geometry: must be a Polygon"),
    (lambda g: g["coordinates"][0].__setitem__(-1, [0.5, 0.0]), "is not closed"),
    (lambda g: g["coordinates"].append(g["coordinates"][0]), "exactly one ring"),
    (lambda g: g["coordinates"][0].__setitem__(1, [200.0, 0.0]), r"coordinates\[0\]\[1\]"),
    (lambda g: g["coordinates"][0].__setitem__(1, ["a", 0.0]), r"coordinates\[0\]\[1\]"),
])
def test_bad_geometries_name_the_position(change, field: str) -> None:
    f = feature(1)
    change(f["geometry"])
    with pytest.raises(GeoJSONError, match=field):
        read_features({"type": "FeatureCollection", "features": [f]})


def test_times_are_iso_utc() -> None:
    assert iso_utc(T0) == "2018-08-24T18:45:00Z"
    assert parse_time("2018-08-24T20:45:00+02:00", "t") == T0
    with pytest.raises(GeoJSONError, match="t: 'yesterday'"):
        parse_time("yesterday", "t")


def test_route_geojson_has_route_turn_points_and_cells() -> None:
    scn = {"source": [9.2, 47.5], "target": [12.0, 50.0],
           "forecasts": [[{"lon": [10.0, 10.5, 10.0], "lat": [48.0, 48.0, 48.5]}]]}
    res = {"status": "ok", "cost": 1.0, "through_weather": False, "grid": {"n": 3},
           "path": [[9.2, 47.5], [10.6, 48.8], [12.0, 50.0]], "waypoints": [[9.2, 47.5], [12.0, 50.0]]}
    fc = route_geojson(res, scn)
    kinds = [f["properties"]["kind"] for f in fc["features"]]
    assert kinds == ["route", "turn_point", "turn_point", "cell"]
    assert fc["features"][0]["geometry"] == {"type": "LineString", "coordinates": res["path"]}
    assert fc["features"][0]["properties"]["through_weather"] is False


def rfc7946_problems(fc: dict, max_decimals: int | None = None) -> list[str]:
    """What breaks RFC 7946 in a FeatureCollection: member types, no `crs`, positions [lon, lat] in range,
    LineStrings of two positions or more, Polygon rings closed, of four positions or more, the exterior
    counter-clockwise and holes clockwise (§3.1.6); optionally more decimals than `max_decimals`."""
    out = []
    if fc.get("type") != "FeatureCollection" or not isinstance(fc.get("features"), list):
        return ["not a FeatureCollection with a features list"]
    if "crs" in fc:
        out.append("crs member (removed by RFC 7946)")

    def position(p: object, where: str) -> None:
        if not (isinstance(p, list) and len(p) in (2, 3) and all(isinstance(v, (int, float)) for v in p)):
            out.append(f"{where}: not a position")
            return
        if not (-180.0 <= p[0] <= 180.0 and -90.0 <= p[1] <= 90.0):
            out.append(f"{where}: {p} outside lon/lat range")
        if max_decimals is not None and any(len(repr(float(v)).split(".")[1]) > max_decimals for v in p[:2]):
            out.append(f"{where}: {p} has more than {max_decimals} decimals")

    for i, f in enumerate(fc["features"]):
        g = f.get("geometry") if isinstance(f, dict) else None
        if not isinstance(f, dict) or f.get("type") != "Feature" or "properties" not in f or not isinstance(g, dict):
            out.append(f"features[{i}]: not a Feature with geometry and properties")
            continue
        c, kind = g.get("coordinates"), g.get("type")
        if kind == "Point":
            position(c, f"features[{i}]")
        elif kind == "LineString":
            if len(c) < 2:
                out.append(f"features[{i}]: LineString of fewer than 2 positions")
            for j, p in enumerate(c):
                position(p, f"features[{i}][{j}]")
        elif kind == "Polygon":
            for r, ring in enumerate(c):
                for j, p in enumerate(ring):
                    position(p, f"features[{i}][{r}][{j}]")
                if len(ring) < 4 or ring[0] != ring[-1]:
                    out.append(f"features[{i}][{r}]: ring not closed or shorter than 4 positions")
                    continue
                area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(ring, ring[1:]))
                if (area2 > 0.0) != (r == 0):
                    out.append(f"features[{i}][{r}]: {'exterior' if r == 0 else 'hole'} wound the wrong way")
        else:
            out.append(f"features[{i}]: unexpected geometry {kind}")
    return out


def test_the_checker_finds_what_breaks_rfc_7946() -> None:
    cw = {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
        [[0.0, 0.0], [0.0, 1.0], [1.0, 0.0], [0.0, 0.0]]]}}
    fine = {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [10.5, 48.25]}}
    long = {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [49.300000000000004, 1]}}
    assert rfc7946_problems({"type": "FeatureCollection", "features": [fine]}, 7) == []
    assert "wound the wrong way" in rfc7946_problems({"type": "FeatureCollection", "features": [cw]})[0]
    assert "decimals" in rfc7946_problems({"type": "FeatureCollection", "features": [long]}, 7)[0]


def test_a_planned_route_file_keeps_rfc_7946_and_1e7_degrees(tmp_path) -> None:
    """`wxavoid plan LEG --scans ... --geojson` on the OPERA fixtures: RFC 7946 throughout, positions
    to 1e-7 deg at most, the route's line and turn points those of the plan."""
    import json as _json

    from wxavoid.pywrap.cli import main
    from tests.support.ingest_data import FIXTURES

    leg = tmp_path / "leg.json"
    leg.write_text(_json.dumps({"source": [20.8, 51.1], "target": [23.2, 51.1]}))
    out = tmp_path / "route.geojson"
    scans = [str(FIXTURES / f"opera_20180824{t}_crop.h5") for t in ("181500", "183000")]
    assert main(["plan", str(leg), "--scans", *scans, "--quiet", "--geojson", str(out)]) == 0
    fc = _json.loads(out.read_text())
    assert rfc7946_problems(fc, max_decimals=7) == []
    kinds = [f["properties"]["kind"] for f in fc["features"]]
    assert kinds[0] == "route" and "turn_point" in kinds and "cell" in kinds
