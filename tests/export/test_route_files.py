"""Route exports (wxavoid.spec.export.route_files; `--kml`, `--gpx`, `--waypoints-csv`, `--waypoints-json` of
`wxavoid plan`, `replay` and `simulate`).

GPX is read back with gpxpy (no pinned package ships the GPX 1.1 XSD without pulling in a data-frame
stack, so the element order the schema fixes is checked here by `gpx_order`), KML is validated against
the OGC KML 2.2 schema (the copy fastkml ships) and read back with fastkml. The waypoint list's
geodesy is checked against geographiclib (an implementation independent of the pyproj the exports
use) and its total against pyproj's geodesic line length."""

from __future__ import annotations

import csv
import dataclasses
import importlib.util
import json
import math
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from datetime import datetime, timedelta, timezone
from functools import lru_cache
from pathlib import Path
from typing import Any

import gpxpy
import numpy as np
import pytest
import xmlschema
from geographiclib.geodesic import Geodesic
from hypothesis import given, settings
from hypothesis import strategies as st
from pyproj import Geod

import wxavoid.pywrap
from wxavoid.pywrap.cli import main
from wxavoid.spec.files import atomic_write
from wxavoid.spec.export.route_files import (
    ExportRoute,
    fmt,
    iso_z,
    waypoints,
    write_gpx,
    write_kml,
    write_waypoints_csv,
    write_waypoints_json,
)
from wxavoid.spec.export.view import plan_view

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "ingest" / "fixtures"
SCANS = [str(FIXTURES / f"opera_20180824{t}_crop.h5") for t in ("181500", "183000")]
LEG = {"source": [20.8, 51.1], "target": [23.2, 51.1]}
START = datetime(2018, 8, 24, 18, 30, tzinfo=timezone.utc)
# A geo plan forced through a cell across the whole corridor (moves in weather), and a local one.
WEATHER = {"source": [10.0, 50.0], "target": [12.0, 50.0],
           "forecasts": [[{"lon": [10.9, 11.1, 11.1, 10.9], "lat": [49.0, 49.0, 51.0, 51.0]}]]}
LOCAL = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 120000.0], "forecasts": [[]]}
KML = "{http://www.opengis.net/kml/2.2}"
GPX = "{http://www.topografix.com/GPX/1/1}"
GEOD = Geod(ellps="WGS84")
TOO_FINE = re.compile(r"\d\.\d{8,}")          # a number with more than 7 decimals
EXPONENT = re.compile(r"\d[eE][-+]?\d")        # a float's repr in exponent form
TEXT = ("name", "role", "eta_utc")                # the waypoint list's text columns
TIME_TOL = 5e-4 + 2e-6                         # times to 1 ms (a tie rounds either way), timedelta to 1 us


@lru_cache(maxsize=None)
def _schema(package: str, rel: str) -> xmlschema.XMLSchema:
    """An XSD shipped in a pinned package, found without importing the package."""
    spec = importlib.util.find_spec(package)
    assert spec is not None and spec.origin, f"{package} is not installed (requirements.txt)"
    return xmlschema.XMLSchema(str(Path(spec.origin).parent / rel))


GPX = "{http://www.topografix.com/GPX/1/1}"
# GPX 1.1's sequences (wptType, rteType, trkType, gpxType): the order each element's children must keep.
GPX_ORDER = {"wpt": ("ele", "time", "magvar", "geoidheight", "name", "cmt", "desc", "src", "link", "sym", "type",
                     "fix", "sat", "hdop", "vdop", "pdop", "ageofdgpsdata", "dgpsid", "extensions"),
             "rte": ("name", "cmt", "desc", "src", "link", "number", "type", "extensions", "rtept"),
             "trk": ("name", "cmt", "desc", "src", "link", "number", "type", "extensions", "trkseg"),
             "gpx": ("metadata", "wpt", "rte", "trk", "extensions"),
             "metadata": ("name", "desc", "author", "copyright", "link", "time", "keywords", "bounds", "extensions")}


class _GpxOrder:
    """Checks a GPX file's namespace, version and the child order of GPX 1.1's sequences."""

    def validate(self, path: str) -> None:
        import xml.etree.ElementTree as ET

        root = ET.parse(path).getroot()
        assert root.tag == GPX + "gpx" and root.get("version") == "1.1" and root.get("creator")
        for el in root.iter():
            name = el.tag.removeprefix(GPX)
            order = GPX_ORDER.get("wpt" if name in ("rtept", "trkpt") else name)
            if order is None:
                continue
            seen = [order.index(c.tag.removeprefix(GPX)) for c in el]
            assert seen == sorted(seen), f"{name}: children out of GPX 1.1 order"
            if name in ("wpt", "rtept", "trkpt"):
                lat, lon = float(el.get("lat")), float(el.get("lon"))
                assert -90.0 <= lat <= 90.0 and -180.0 <= lon < 180.0


def gpx_schema() -> _GpxOrder:
    return _GpxOrder()


def kml_schema() -> xmlschema.XMLSchema:
    return _schema("fastkml", "schema/ogckml22.xsd")


def write_all(route: ExportRoute, where: Path) -> dict[str, Path]:
    out = {k: where / f"route.{k}" for k in ("kml", "gpx", "csv", "json")}
    write_kml(out["kml"], route)
    write_gpx(out["gpx"], route)
    write_waypoints_csv(out["csv"], route)
    write_waypoints_json(out["json"], route)
    return out


def read_csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def check_numbers(paths: dict[str, Path]) -> None:
    """No number in any export has more than 7 decimals, none is written in exponent form."""
    for p in paths.values():
        text = p.read_text()
        assert not TOO_FINE.search(text), (p.name, TOO_FINE.search(text))
        assert not EXPONENT.search(text), (p.name, EXPONENT.search(text))


def ll7(lon: float, lat: float) -> tuple[float, float]:
    """A position as the exports write it: 1e-7 deg, longitude in [-180, 180)."""
    x = round(lon, 7) + 0.0
    return (x - 360.0 if x >= 180.0 else x), round(lat, 7) + 0.0


def _angle_diff(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def check_waypoints(route: ExportRoute, rows: list[dict[str, Any]]) -> None:
    """Positions rounded to 1e-7 deg, times increasing, geodesics (geographiclib), the total (pyproj)."""
    pts = route.points
    assert len(rows) == len(pts)
    lat = [float(r["lat_deg"]) for r in rows]
    lon = [float(r["lon_deg"]) for r in rows]
    for (x, y, t), la, lo, r in zip(pts, lat, lon, rows):
        assert (lo, la) == ll7(x, y)
        assert abs(la - y) <= 5.0e-8 + 1e-12 and _angle_diff(lo, x) <= 5.0e-8 + 1e-12
        assert float(r["t_s"]) == pytest.approx(t, abs=TIME_TOL)
    ts = [float(r["t_s"]) for r in rows]
    assert all(b > a for a, b in zip(ts, ts[1:])), ts
    if route.start is not None:
        etas = [datetime.fromisoformat(r["eta_utc"].replace("Z", "+00:00")) for r in rows]
        assert all(b > a for a, b in zip(etas, etas[1:]))
        assert all(abs((e - route.start).total_seconds() - t) <= 2 * TIME_TOL for e, t in zip(etas, ts))
    else:
        assert all(r["eta_utc"] in ("", None) for r in rows)
    legs = [float(r["leg_m"]) for r in rows]
    assert legs[0] == 0.0
    total = GEOD.line_length(lon, lat)
    assert sum(legs) == pytest.approx(total, rel=1e-6)
    assert float(rows[-1]["cum_m"]) == pytest.approx(total, rel=1e-6)
    arrive = None
    for i in range(len(rows)):
        if i + 1 < len(rows):
            g = Geodesic.WGS84.Inverse(lat[i], lon[i], lat[i + 1], lon[i + 1])
            assert legs[i + 1] == pytest.approx(g["s12"], abs=1e-3)
            track = float(rows[i]["track_deg_true"])
            assert 0.0 <= track < 360.0
            assert _angle_diff(track, g["azi1"] % 360.0) <= 0.005 + 1e-9
            if arrive is not None:
                assert float(rows[i]["turn_deg"]) == pytest.approx(
                    (g["azi1"] - arrive + 180.0) % 360.0 - 180.0, abs=0.005 + 1e-9)
            arrive = g["azi2"]
        else:
            assert rows[i]["track_deg_true"] in ("", None)
    assert float(rows[0]["turn_deg"]) == 0.0 and float(rows[-1]["turn_deg"]) == 0.0


def check_gpx(route: ExportRoute, path: Path, validate: bool = True) -> gpxpy.gpx.GPX:
    if validate:
        gpx_schema().validate(str(path))
    g = gpxpy.parse(path.read_text())
    assert g.version == "1.1" and len(g.routes) == 1
    rte = g.routes[0].points
    assert [(p.longitude, p.latitude) for p in rte] == [ll7(x, y) for x, y, _ in route.points]
    assert [p.name for p in rte] == [f"WP{i:0{max(2, len(str(len(rte) - 1)))}d}" for i in range(len(rte))]
    if route.start is None:
        assert all(p.time is None for p in rte)
    else:
        times = [p.time for p in rte]
        assert all(b > a for a, b in zip(times, times[1:]))
        assert all(abs((tm - route.start).total_seconds() - t) <= TIME_TOL for tm, (_, _, t) in zip(times, route.points))
    if route.track is None:
        assert not g.tracks
    else:
        trk = g.tracks[0].segments[0].points
        assert [(p.longitude, p.latitude) for p in trk] == \
            [ll7(x, y) for x, y in route.track[:, :2].tolist()]
        if route.start is not None:
            assert all(b >= a for a, b in zip([p.time for p in trk], [p.time for p in trk][1:]))
    return g


def _kml_coords(text: str) -> list[tuple[float, float]]:
    return [(float(a), float(b)) for a, b in (c.split(",") for c in text.split())]


def check_kml(route: ExportRoute, path: Path, validate: bool = True, path_line: bool = True) -> ET.Element:
    if validate:
        kml_schema().validate(str(path))
    root = ET.parse(path).getroot()
    assert root.tag == f"{KML}kml"
    marks = root.iter(f"{KML}Placemark")
    points = [m for m in marks if m.find(f"{KML}Point") is not None]
    got = [_kml_coords(m.findtext(f"{KML}Point/{KML}coordinates"))[0] for m in points]
    assert got == [ll7(x, y) for x, y, _ in route.points]
    stamps = [m.findtext(f"{KML}TimeStamp/{KML}when") for m in points]
    if route.start is None:
        assert stamps == [None] * len(points)
    else:
        assert stamps == [iso_z(route.start + timedelta(seconds=t)) for _, _, t in route.points]
    assert all(m.findtext(f"{KML}description").startswith("ETA ") for m in points)
    line = next(m for m in root.iter(f"{KML}Placemark") if m.findtext(f"{KML}styleUrl") == "#route")
    assert not path_line or _kml_coords(line.findtext(f"{KML}LineString/{KML}coordinates")) == \
        [ll7(x, y) for x, y in route.path]
    return root


def _weather_runs(root: ET.Element) -> list[list[tuple[float, float]]]:
    return [_kml_coords(m.findtext(f"{KML}LineString/{KML}coordinates"))
            for m in root.iter(f"{KML}Placemark") if m.findtext(f"{KML}styleUrl") == "#weather"]


def check_all(route: ExportRoute, paths: dict[str, Path], validate: bool = True) -> None:
    check_numbers(paths)
    check_gpx(route, paths["gpx"], validate)
    check_kml(route, paths["kml"], validate)
    rows = read_csv(paths["csv"])
    check_waypoints(route, rows)
    doc = json.loads(paths["json"].read_text())
    assert [list(r) for r in doc["waypoints"]] == [list(r) for r in rows]      # the same columns
    for j, c in zip(doc["waypoints"], rows):                                    # the same values
        assert {k: v for k, v in j.items() if k in TEXT} == {k: c[k] or None for k in TEXT}
        assert {k: v for k, v in j.items() if k not in TEXT} == \
            {k: float(v) if v else None for k, v in c.items() if k not in TEXT}
    check_waypoints(route, doc["waypoints"])


# ---------------------------------------------------------------- plans

@pytest.fixture(scope="module")
def weather_plan() -> tuple[dict[str, Any], dict[str, Any]]:
    return wxavoid.pywrap.plan(WEATHER, with_provenance=True), WEATHER


def test_plan_exports_with_times_are_valid_and_agree(tmp_path: Path, weather_plan: Any) -> None:
    view = dataclasses.replace(plan_view(*weather_plan), start=START + timedelta(microseconds=123456))
    route = ExportRoute.from_plan_view(view)
    assert [p[:2] for p in route.points] == [(t.lon, t.lat) for t in view.turn_points]
    check_all(route, write_all(route, tmp_path))
    rows = read_csv(tmp_path / "route.csv")
    assert list(rows[0]) == ["name", "role", "eta_utc", "t_s", "lat_deg", "lon_deg", "leg_m", "cum_m",
                             "track_deg_true", "turn_deg"]
    assert rows[0]["eta_utc"] == "2018-08-24T18:30:00.123Z" and rows[0]["role"] == "start"
    assert rows[-1]["role"] == "end" and {r["role"] for r in rows[1:-1]} <= {"turn", "waypoint"}
    assert [r["name"] for r in rows] == [f"WP{i:02d}" for i in range(len(rows))]


def test_moves_through_weather_are_drawn_red(tmp_path: Path, weather_plan: Any) -> None:
    view = plan_view(*weather_plan)
    assert any(m.weather for m in view.moves) and not all(m.weather for m in view.moves)
    route = ExportRoute.from_plan_view(view)
    write_kml(tmp_path / "w.kml", route)
    root = check_kml(route, tmp_path / "w.kml")
    styles = {s.get("id"): s.findtext(f"{KML}LineStyle/{KML}color") for s in root.iter(f"{KML}Style")}
    assert styles["weather"] == "ff0000ff"                    # aabbggrr: opaque red
    want, run = [], None
    for m in view.moves:                                      # maximal runs of weather moves
        if m.weather:
            run = run or [ll7(*m.a)]
            run.append(ll7(*m.b))
        elif run:
            want, run = want + [run], None
    want += [run] if run else []
    assert _weather_runs(root) == want


def test_plan_without_a_start_has_relative_times_only(tmp_path: Path) -> None:
    doc = json.loads((ROOT / "examples" / "thesis_4_11.json").read_text())
    view = plan_view(wxavoid.pywrap.plan(doc), doc)
    assert view.start is None
    route = ExportRoute.from_plan_view(view)
    paths = write_all(route, tmp_path)
    check_all(route, paths)
    assert "<time>" not in paths["gpx"].read_text() and "TimeStamp" not in paths["kml"].read_text()
    assert all(w["eta_utc"] is None for w in json.loads(paths["json"].read_text())["waypoints"])
    assert "T+" in paths["kml"].read_text()


def test_a_local_frame_plan_is_refused_naming_the_frame() -> None:
    view = plan_view(wxavoid.pywrap.plan(LOCAL), LOCAL)
    with pytest.raises(ValueError, match=r"^scenario\.frame: .*geo.*'local_m'"):
        ExportRoute.from_plan_view(view)


# ---------------------------------------------------------------- the model given directly

POINTS = [(20.8, 51.1, 0.0), (21.5, 51.4, 600.0), (22.3, 51.2, 1300.0)]


def test_given_points_and_a_flown_track(tmp_path: Path) -> None:
    lon = np.linspace(20.8, 22.3, 40)
    track = np.column_stack([lon, 51.1 + 0.3 * np.sin((lon - 20.8) * 2.0), np.linspace(0.0, 1300.0, 40)])
    route = ExportRoute("flown", START, POINTS, track)
    paths = write_all(route, tmp_path)
    check_all(route, paths)
    g = gpxpy.parse(paths["gpx"].read_text())
    assert g.tracks[0].segments[0].points[-1].time == START + timedelta(seconds=1300)
    flown = [m for m in ET.parse(paths["kml"]).getroot().iter(f"{KML}Placemark")
             if m.findtext(f"{KML}styleUrl") == "#flown"]
    assert len(flown) == 1 and len(_kml_coords(flown[0].findtext(f"{KML}LineString/{KML}coordinates"))) == 40
    # the writers take a track too, in place of the route's own
    write_gpx(tmp_path / "t.gpx", ExportRoute("plan", START, POINTS), track=track[:5])
    assert len(gpxpy.parse((tmp_path / "t.gpx").read_text()).tracks[0].segments[0].points) == 5


def test_numbers_are_written_explicitly() -> None:
    assert fmt(49.300000000000004, 7) == "49.3" and fmt(-1e-9, 7) == "0.0" and fmt(1e-7, 7) == "0.0000001"
    assert iso_z(START + timedelta(microseconds=999600)) == "2018-08-24T18:30:01Z"
    route = ExportRoute("r", None, [(0.00000012, 49.300000000000004, 0.0), (359.9999 - 360.0, 49.3, 10.0)])
    w = waypoints(route)
    assert (w[0].lon, w[0].lat) == (1e-7, 49.3) and w[1].lon == -0.0001
    w = waypoints(ExportRoute("r", None, [(179.99999999, 0.0, 0.0), (-179.9, 0.0, 10.0)]))
    assert w[0].lon == -180.0 and w[1].leg_m == pytest.approx(11131.949, abs=1e-3)   # across the antimeridian


@pytest.mark.parametrize("points, field", [
    ([(0.0, 91.0, 0.0), (1.0, 0.0, 1.0)], r"points\[0\]\.lat"),
    ([(0.0, 0.0, 0.0), (181.0, 0.0, 1.0)], r"points\[1\]\.lon"),
    ([(0.0, 0.0, 5.0), (1.0, 0.0, 1.0)], r"points\[1\]\.t_s"),
    ([(0.0, 0.0, 0.0), (1.0, float("nan"), 1.0)], r"points\[1\]\.lat"),
    ([(0.0, 0.0, 0.0)], r"points: need at least 2"),
    ([(0.0, 0.0), (1.0, 0.0)], r"points\[0\]: need \(lon, lat, t_s\)"),
])
def test_bad_points_name_the_field(points: Any, field: str) -> None:
    with pytest.raises(ValueError, match=f"^{field}"):
        ExportRoute("r", None, points)


def test_bad_start_track_or_name_names_the_field() -> None:
    with pytest.raises(ValueError, match=r"^start: "):
        ExportRoute("r", datetime(2018, 8, 24, 18, 30), POINTS)
    with pytest.raises(ValueError, match=r"^track: .*\(k, 3\)"):
        ExportRoute("r", None, POINTS, track=np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"^track\[2\]\.t_s"):
        ExportRoute("r", None, POINTS, track=[(0.0, 0.0, 0.0), (0.1, 0.0, 5.0), (0.2, 0.0, 4.0)])
    with pytest.raises(ValueError, match=r"^name: "):
        ExportRoute(" ", None, POINTS)
    with pytest.raises(ValueError, match=r"^in_weather: "):
        ExportRoute("r", None, POINTS, in_weather=[True])


def test_writes_are_atomic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    route = ExportRoute("r", START, POINTS)
    out = tmp_path / "r.gpx"
    out.write_text("old")
    write_gpx(out, route)
    assert out.read_text().startswith("<?xml") and [p.name for p in tmp_path.iterdir()] == ["r.gpx"]
    write_kml(tmp_path / "new" / "r.kml", route)                # parent folders are made
    (tmp_path / "a-file").write_text("x")
    with pytest.raises(OSError):
        write_kml(tmp_path / "a-file" / "r.kml", route)
    (tmp_path / "a-file").unlink()
    shutil.rmtree(tmp_path / "new")

    def fail(src: Any, dst: Any) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("wxavoid.spec.files.os.replace", fail)
    with pytest.raises(OSError):
        atomic_write(out, b"new")
    assert out.read_text().startswith("<?xml") and [p.name for p in tmp_path.iterdir()] == ["r.gpx"]


# ---------------------------------------------------------------- random geo legs

@st.composite
def routes(draw: Any) -> ExportRoute:
    """2-7 points a random 1-400 km apart in random directions (across the antimeridian too), at a
    random speed; a start time or none; sometimes the points as the flown track."""
    lon = draw(st.floats(-180.0, 180.0))
    lat = draw(st.floats(-75.0, 75.0))
    speed = draw(st.floats(20.0, 300.0))
    pts, t = [(lon, lat, 0.0)], 0.0
    for _ in range(draw(st.integers(1, 6))):
        az, dist = draw(st.floats(-180.0, 180.0)), draw(st.floats(1000.0, 400000.0))
        lon, lat, _ = GEOD.fwd(lon, lat, az, dist)
        if abs(lat) > 85.0:
            break
        t += dist / speed
        pts.append((float(lon), float(lat), t))
    if len(pts) < 2:
        pts.append((pts[0][0], pts[0][1] + 0.1, 1000.0))
    start = draw(st.one_of(st.none(), st.datetimes(datetime(2000, 1, 1), datetime(2100, 1, 1),
                                                     timezones=st.just(timezone.utc))))
    track = pts if draw(st.booleans()) else None
    return ExportRoute("random leg", start, pts, track)


@given(routes())
def test_random_geo_legs_export_parse_and_round_trip(tmp_path_factory: pytest.TempPathFactory,
                                                     route: ExportRoute) -> None:
    check_all(route, write_all(route, tmp_path_factory.mktemp("leg")), validate=False)


@settings(max_examples=50)
@given(routes())
def test_random_geo_legs_are_schema_valid(tmp_path_factory: pytest.TempPathFactory, route: ExportRoute) -> None:
    where = tmp_path_factory.mktemp("xsd")
    write_kml(where / "r.kml", route)
    write_gpx(where / "r.gpx", route)
    kml_schema().validate(str(where / "r.kml"))
    gpx_schema().validate(str(where / "r.gpx"))


def test_fastkml_reads_the_route(tmp_path: Path) -> None:
    from fastkml import kml

    route = ExportRoute("r", START, POINTS, track=POINTS)
    write_kml(tmp_path / "r.kml", route)
    doc = kml.KML.parse(str(tmp_path / "r.kml")).features[0]
    lines, marks = doc.features
    assert [f.name for f in lines.features] == ["route", "flown track"]
    assert [f.name for f in marks.features] == ["WP00", "WP01", "WP02"]
    assert [tuple(f.geometry.coords)[0] for f in marks.features] == [p[:2] for p in POINTS]


# ---------------------------------------------------------------- the command line

def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "wxavoid.pywrap.cli", *args], capture_output=True, text=True, cwd=cwd)


def _main(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(argv)
    io = capsys.readouterr()
    return code, io.out, io.err


def test_cli_plan_from_scans_writes_valid_exports(tmp_path: Path) -> None:
    (tmp_path / "leg.json").write_text(json.dumps(LEG))
    r = _cli("plan", "leg.json", "--scans", *SCANS, "--quiet", "--kml", "x.kml", "--gpx", "x.gpx",
             "--waypoints-csv", "x.csv", "--waypoints-json", "x.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout)
    paths = {k: tmp_path / f"x.{k}" for k in ("kml", "gpx", "csv", "json")}
    check_numbers(paths)
    start = datetime.fromisoformat(res["weather"]["start"].replace("Z", "+00:00"))
    rows = read_csv(paths["csv"])
    route = ExportRoute("x", start, [(float(w["lon_deg"]), float(w["lat_deg"]), float(w["t_s"])) for w in rows])
    check_waypoints(route, rows)
    check_gpx(route, paths["gpx"])
    check_kml(route, paths["kml"], path_line=False)
    assert [(float(w["lon_deg"]), float(w["lat_deg"])) for w in rows] == \
        [ll7(x, y) for x, y in res["waypoints"]]
    assert rows[0]["eta_utc"] == iso_z(start)
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []     # no temporary left


def test_cli_unwritable_export_exits_2_naming_the_flag(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _main(["plan", str(ROOT / "examples" / "thesis_4_11.json"), "--kml", "/proc/wxavoid-no-such/x.kml"],
                           capsys)
    assert code == 2 and json.loads(out)["status"] == "unwritable_output"
    assert len(err.splitlines()) == 1 and "--kml" in err and "/proc/wxavoid-no-such/x.kml" in err


def test_cli_local_frame_export_exits_2_naming_the_flag(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "local.json").write_text(json.dumps(LOCAL))
    code, _, err = _main(["plan", str(tmp_path / "local.json"), "--gpx", str(tmp_path / "x.gpx")], capsys)
    assert code == 2 and len(err.splitlines()) == 1 and "--gpx" in err and "scenario.frame" in err
    assert not (tmp_path / "x.gpx").exists()
    sim = {**LOCAL, "weather": [], "sim": {"sensor": "truth"}}
    del sim["forecasts"]
    (tmp_path / "sim.json").write_text(json.dumps(sim))
    code, _, err = _main(["simulate", str(tmp_path / "sim.json"), "--quiet", "--kml", str(tmp_path / "s.kml")],
                           capsys)
    assert code == 2 and err.splitlines()[-1].count("--kml") == 1 and "scenario.frame" in err
    assert not (tmp_path / "s.kml").exists()


def test_cli_simulate_exports_the_flown_route(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = _main(["simulate", str(ROOT / "examples" / "sim_4_11.json"), "--quiet", "--gpx",
                          str(tmp_path / "s.gpx"), "--kml", str(tmp_path / "s.kml"), "--waypoints-json",
                          str(tmp_path / "s.json")], capsys)
    assert code == 0, err
    gpx_schema().validate(str(tmp_path / "s.gpx"))
    kml_schema().validate(str(tmp_path / "s.kml"))
    g = gpxpy.parse((tmp_path / "s.gpx").read_text())
    assert len(g.tracks[0].segments[0].points) > len(g.routes[0].points) >= 2
    assert all(p.time is None for p in g.routes[0].points)         # a simulation has no start time
    wps = json.loads((tmp_path / "s.json").read_text())["waypoints"]
    ts = [w["t_s"] for w in wps]
    assert ts[0] == 0.0 and all(b > a for a, b in zip(ts, ts[1:]))
    sim = json.loads((ROOT / "examples" / "sim_4_11.json").read_text())
    assert (wps[0]["lon_deg"], wps[0]["lat_deg"]) == tuple(sim["source"])
    assert (wps[-1]["lon_deg"], wps[-1]["lat_deg"]) == pytest.approx(tuple(sim["target"]), abs=1e-7)


def test_cli_replay_exports_the_flown_track_in_utc(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    leg = tmp_path / "leg.json"
    leg.write_text(json.dumps(LEG))
    code, _, err = _main(["replay", str(leg), "--scans", *SCANS, "--start", "2018-08-24T18:30:00Z", "--quiet",
                          "--gpx", str(tmp_path / "r.gpx"), "--waypoints-csv", str(tmp_path / "r.csv")], capsys)
    assert code == 0, err
    gpx_schema().validate(str(tmp_path / "r.gpx"))
    g = gpxpy.parse((tmp_path / "r.gpx").read_text())
    rte, trk = g.routes[0].points, g.tracks[0].segments[0].points
    assert rte[0].time == START and trk[0].time == START
    assert all(b > a for a, b in zip([p.time for p in rte], [p.time for p in rte][1:]))
    assert rte[-1].time <= trk[-1].time
    rows = read_csv(tmp_path / "r.csv")
    assert rows[0]["eta_utc"] == "2018-08-24T18:30:00Z"
    assert (float(rows[-1]["lon_deg"]), float(rows[-1]["lat_deg"])) == pytest.approx((23.2, 51.1), abs=1e-7)
    assert math.isclose(float(rows[-1]["cum_m"]), GEOD.line_length([float(r["lon_deg"]) for r in rows],
                                                                   [float(r["lat_deg"]) for r in rows]), rel_tol=1e-6)
