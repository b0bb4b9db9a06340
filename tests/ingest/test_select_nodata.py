"""select_cells (nearest to the leg first, else largest; nothing dropped without a
report), ODIM nodata as unknown weather (gap report or conservative cells), and
the `cells` CLI's summary, warning and GeoJSON for both."""

from __future__ import annotations

import json
from datetime import datetime, timezone
from pathlib import Path

import h5py
import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from wxavoid.pywrap.cli import main
from wxavoid.spec.ingest import CellOptions, NoCellsError, cells_from_grid, read_grid
from wxavoid.spec.ingest.cells_from_grid import RadarCell, leg_distances_km, nodata_cells, select_cells
from wxavoid.spec.ingest.errors import BadArgumentError
from wxavoid.spec.ingest.geojson import load, read_features, weather_sets
from wxavoid.spec.ingest.grid import ReflectivityGrid, centres_from_edges, corners_from_edges
from tests.support.ingest_data import FIXTURES, OPERA_DIR

T0 = datetime(2018, 8, 24, 18, 0, tzinfo=timezone.utc)
SCAN1 = FIXTURES / "opera_20180824183000_crop.h5"
SCAN2 = FIXTURES / "opera_20180824184500_crop.h5"
LEG = {"source": [21.0, 50.5], "target": [23.0, 51.8], "speed_kt": 180, "forecasts": []}
KM_PER_DEG = 6371.0088 * np.pi / 180.0


def square(lon: float, lat: float, half: float) -> RadarCell:
    lo = np.array([lon - half, lon + half, lon + half, lon - half])
    la = np.array([lat - half, lat - half, lat + half, lat + half])
    return RadarCell(lo, la, 45.0, (2 * half * KM_PER_DEG) ** 2 * np.cos(np.radians(lat)))


squares = st.lists(st.tuples(st.floats(-3.0, 3.0), st.floats(-3.0, 3.0), st.floats(0.01, 0.5)), min_size=1,
                   max_size=25).map(lambda v: [square(*t) for t in v])


@settings(max_examples=60)
@given(squares, st.integers(1, 30), st.booleans())
def test_select_keeps_the_nearest_or_largest_and_reports_the_rest(cells: list[RadarCell], k: int, with_leg: bool) -> None:
    leg = ((-1.0, -0.5), (1.5, 0.8)) if with_leg else None
    kept, rep = select_cells(cells, k, leg)
    rest = [c for c in cells if all(c is not x for x in kept)]
    assert len(kept) == rep["kept"] == min(k, len(cells)) and rep["dropped"] == len(rest) == len(cells) - len(kept)
    assert rep["dropped_area_km2"] == pytest.approx(sum(c.area_km2 for c in rest), abs=1e-3)
    if leg is None:
        assert rep["nearest_dropped_km"] is None
        assert all(a.area_km2 >= b.area_km2 for a in kept for b in rest)
        return
    dk, dr = leg_distances_km(kept, leg), leg_distances_km(rest, leg)
    assert dk == sorted(dk) and all(a <= b for a in dk for b in dr)
    assert rep["nearest_dropped_km"] == (pytest.approx(min(dr), abs=1e-3) if rest else None)


def test_leg_distance_is_metric_and_ties_go_to_the_larger() -> None:
    leg = ((0.0, 0.0), (2.0, 0.0))                        # along the equator
    north = RadarCell(np.array([0.9, 1.1, 1.1, 0.9]), np.array([0.9, 0.9, 1.1, 1.1]), 45.0, 1.0)
    assert leg_distances_km([north], leg)[0] == pytest.approx(0.9 * KM_PER_DEG, rel=2e-4)
    on, big_on = square(1.0, 0.0, 0.1), square(0.5, 0.0, 0.3)
    kept, rep = select_cells([north, on, big_on], 2, leg)
    assert kept == [big_on, on] and rep["nearest_dropped_km"] == pytest.approx(0.9 * KM_PER_DEG, rel=2e-4)
    with pytest.raises(BadArgumentError, match="max_cells"):
        select_cells([north], 0)
    with pytest.raises(BadArgumentError, match="leg.target"):
        select_cells([north], 1, ((0.0, 0.0), (float("nan"), 0.0)))


def edge_map(r: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return 10.0 + 0.02 * c, 50.0 - 0.015 * r


def grid(dbz: np.ndarray, nodata: np.ndarray | None = None) -> ReflectivityGrid:
    return ReflectivityGrid(dbz, corners_from_edges(edge_map), centres_from_edges(edge_map), T0, "synthetic",
                            nodata=nodata)


def pixel_quads(mask: np.ndarray) -> list[shapely.Polygon]:
    rows, cols = np.nonzero(mask)
    lon, lat = corners_from_edges(edge_map)(rows, cols)
    return [shapely.Polygon(np.column_stack([a, b])) for a, b in zip(lon, lat)]


def test_cells_from_grid_with_a_leg_keeps_the_nearest() -> None:
    dbz = np.full((30, 30), np.nan)
    dbz[2:4, 2:4] = 42.0                                 # small, where the leg passes
    dbz[10:20, 10:20] = 50.0                             # large, far from it
    lon, lat = centres_from_edges(edge_map)(np.array([3]), np.array([3]))
    leg = ((float(lon[0]) - 0.5, float(lat[0])), (float(lon[0]) + 0.5, float(lat[0])))
    assert cells_from_grid(grid(dbz), CellOptions(max_cells=1))[0].max_dbz == 50.0
    assert cells_from_grid(grid(dbz), CellOptions(max_cells=1, leg=leg))[0].max_dbz == 42.0


nodata_masks = st.integers(0, 2 ** 32 - 1).map(lambda s: np.random.default_rng(s).random((18, 16)) < 0.15)


@settings(max_examples=40)
@given(nodata_masks)
def test_nodata_regions_become_unknown_cells_covering_every_pixel(mask: np.ndarray) -> None:
    dbz = np.where(mask, np.nan, 20.0)
    dbz[0, 0] = 45.0 if not mask[0, 0] else np.nan
    g = grid(dbz, mask)
    unknown = nodata_cells(g, CellOptions(max_vertices=8))
    polys = [c.polygon().buffer(1e-9) for c in unknown]
    assert all(c.unknown and np.isnan(c.max_dbz) and len(c.lon) <= 8 for c in unknown)
    assert all(any(p.contains(q) for p in polys) for q in pixel_quads(mask))
    weather = cells_from_grid(g) if dbz[0, 0] == 45.0 else []
    assert not any(c.unknown for c in weather)           # gap mode: no-coverage areas are not cells
    if mask.any() or weather:
        both = cells_from_grid(g, CellOptions(nodata="unknown", max_cells=1000))
        assert sum(c.unknown for c in both) == len(unknown) and len(both) == len(unknown) + len(weather)


def test_nodata_is_not_clear_air_and_a_box_crops_the_frame() -> None:
    mask = np.zeros((40, 40), dtype=bool)
    mask[:, :3] = mask[:, -3:] = mask[:3, :] = mask[-3:, :] = True       # a no-coverage frame around the grid
    g = grid(np.where(mask, np.nan, 10.0), mask)
    with pytest.raises(NoCellsError, match="threshold_dbz"):
        cells_from_grid(g)                                # gap mode, no echo: no cells
    whole = cells_from_grid(g, CellOptions(nodata="unknown"))
    assert len(whole) == 1 and whole[0].unknown            # one region: its hull is the whole grid
    lon, lat = centres_from_edges(edge_map)(np.array([1, 10]), np.array([1, 10]))
    box = (float(lon[0]) - 0.001, float(lat[1]), float(lon[1]), float(lat[0]) + 0.001)   # the NW corner only
    cropped = cells_from_grid(g, CellOptions(nodata="unknown", bbox=box))
    assert len(cropped) == 1 and cropped[0].area_km2 < 0.2 * whole[0].area_km2
    inside = [q for q in pixel_quads(mask) if q.intersects(shapely.box(*box))]
    assert inside and all(cropped[0].polygon().buffer(1e-9).contains(q) for q in inside)
    far = (lon[1] + 0.1, lat[1] - 0.1, lon[1] + 0.2, lat[1] - 0.05)       # inside the covered area
    assert nodata_cells(g, CellOptions(bbox=far)) == []


def test_odim_reader_keeps_nodata_apart_from_undetect(tmp_path: Path) -> None:
    src = OPERA_DIR / "T_PAAH21_C_EUOC_20180824184500.hdf"
    if not src.exists():
        pytest.skip(f"shared data not found at {src}")
    g = read_grid(src)
    with h5py.File(src) as f:
        raw = f["dataset1/data1/data"][()]
        what = f["dataset1/what"].attrs
        nodata, undetect = raw == what["nodata"], raw == what["undetect"]
    assert nodata.any() and undetect.any()
    assert np.array_equal(g.nodata_mask(), nodata) and not (g.nodata_mask() & undetect).any()
    assert np.all(np.isnan(g.dbz[nodata | undetect]))


def with_hole(tmp_path: Path) -> tuple[Path, np.ndarray]:
    """The 18:45 fixture with a 12 x 10 pixel block marked nodata (no coverage) next to the leg."""
    p = tmp_path / "hole.h5"
    p.write_bytes(SCAN2.read_bytes())
    with h5py.File(p, "a") as f:
        d = f["dataset1/data1/data"]
        data = d[()]
        data[60:72, 40:50] = f["dataset1/what"].attrs["nodata"]
        d[...] = data
    mask = np.zeros(data.shape, dtype=bool)
    mask[60:72, 40:50] = True
    return p, mask


def run(capsys: pytest.CaptureFixture, *args: object) -> tuple[int, dict, str]:
    rc = main([str(a) for a in args])
    cap = capsys.readouterr()
    return rc, json.loads(cap.out.strip().splitlines()[-1]), cap.err


def test_cli_gap_mode_reports_gaps_that_readers_skip(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    hole, mask = with_hole(tmp_path)
    out = tmp_path / "c.geojson"
    rc, s, _ = run(capsys, "cells", hole, "--out", out, "--max-vertices", "8")
    assert rc == 0 and s["coverage_gaps"]["count"] == 1
    doc = json.loads(out.read_text())
    gaps = [f for f in doc["features"] if f["properties"].get("kind") == "coverage_gap"]
    assert len(gaps) == 1 and gaps[0]["properties"]["area_km2"] == pytest.approx(s["coverage_gaps"]["area_km2"])
    g = read_grid(hole)
    gap = shapely.Polygon(gaps[0]["geometry"]["coordinates"][0]).buffer(1e-9)
    lon, lat = g.corners(*np.nonzero(mask))
    assert all(gap.contains(shapely.Polygon(np.column_stack([a, b]))) for a, b in zip(lon, lat))
    assert 120 * 3.9 < s["coverage_gaps"]["area_km2"] < 120 * 4.6          # 120 pixels of about 2 km x 2 km
    cells = load(out)
    assert len(cells) == s["cells"] == len(doc["features"]) - 1 and not any(c.props.get("kind") for c in cells)
    assert sum(len(ws) for ws in weather_sets(read_features(doc))) == s["cells"]
    leg = tmp_path / "leg.json"
    leg.write_text(json.dumps(LEG))
    rc, res, _ = run(capsys, "plan", leg, "--weather", out, "--geojson", tmp_path / "r.geojson")
    route = json.loads((tmp_path / "r.geojson").read_text())
    assert rc == 0 and [f["properties"]["kind"] for f in route["features"]].count("cell") == s["cells"]


def test_cli_unknown_mode_plans_gaps_as_weather(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    hole, mask = with_hole(tmp_path)
    out = tmp_path / "u.geojson"
    rc, s, _ = run(capsys, "cells", hole, "--out", out, "--nodata", "unknown", "--max-vertices", "8")
    assert rc == 0 and s["unknown_cells"] == 1 and "coverage_gaps" not in s
    unknown = [c for c in load(out) if c.props.get("unknown")]
    assert len(unknown) == 1 and unknown[0].props["max_dbz"] is None
    g = read_grid(hole)
    clon, clat = g.centres(*np.nonzero(mask))
    poly = shapely.Polygon(np.column_stack([unknown[0].lon, unknown[0].lat]))
    assert all(poly.contains(shapely.Point(a, b)) for a, b in zip(clon, clat))
    leg = tmp_path / "leg.json"
    leg.write_text(json.dumps(LEG))
    rc, res, _ = run(capsys, "plan", leg, "--weather", out)
    assert rc == 0 and res["status"] == "ok"


def test_cli_max_cells_keeps_the_nearest_of_all_inputs_and_warns(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    leg = tmp_path / "leg.json"
    leg.write_text(json.dumps(LEG))
    rc, full, err = run(capsys, "cells", SCAN1, SCAN2, "--leg", leg, "--max-cells", "1000", "--out", tmp_path / "a.json")
    assert rc == 0 and full["dropped"]["dropped"] == 0 and "cells_dropped" not in err
    rc, s, err = run(capsys, "cells", SCAN1, SCAN2, "--leg", leg, "--max-cells", "3", "--out", tmp_path / "k.json")
    assert rc == 0 and s["cells"] == 3 and s["dropped"]["kept"] == 3
    assert s["dropped"]["dropped"] == full["cells"] - 3
    lines = [x for x in err.splitlines() if x.startswith("wxavoid: warning: cells_dropped: ")]
    assert len(lines) == 1 and f"dropped {full['cells'] - 3}" in lines[0]
    leg_pts = (tuple(LEG["source"]), tuple(LEG["target"]))
    every = [RadarCell(np.array(c.lon), np.array(c.lat), 0.0, c.props["area_km2"]) for c in load(tmp_path / "a.json")]
    d_all = sorted(leg_distances_km(every, leg_pts))
    kept = [RadarCell(np.array(c.lon), np.array(c.lat), 0.0, 1.0) for c in load(tmp_path / "k.json")]
    assert leg_distances_km(kept, leg_pts) == pytest.approx(d_all[:3], abs=1e-6)
    assert s["dropped"]["nearest_dropped_km"] == pytest.approx(d_all[3], abs=1e-3)
    assert s["dropped"]["dropped_area_km2"] == pytest.approx(
        sum(c.area_km2 for c in every) - sum(c.props["area_km2"] for c in load(tmp_path / "k.json")),
        abs=1e-3 * len(every))
