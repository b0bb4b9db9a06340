"""Radar file -> cells -> plan: whenever the planner reports through_weather
false, the route's turn-point polyline meets no >= 40 dBZ cell.

The check is made where the aircraft flies straight lines: in the planner's
metric frame (wxavoid.spec.core.frame.Aeqd at the leg's midpoint), against the convex hull
of each cell's projected vertices (docs/design.md, Frames and units). In lon/lat a 50 km route
segment and its great-circle image differ by tens of metres."""

from __future__ import annotations

import pytest
import shapely

import wxavoid.pywrap
from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.frame import Aeqd
from wxavoid.spec.ingest import CellOptions, cells_from_grid, read_grid
from wxavoid.spec.ingest.crop import leg_bbox
from wxavoid.spec.ingest.geojson import cells_collection, read_features, weather_sets
from wxavoid.spec.core.params import DEFAULT_SPEC
from tests.support.ingest_data import FIXTURES

ODIM = FIXTURES / "opera_20180824184500_crop.h5"
LEGS = ([21.0, 50.5], [23.0, 51.8]), ([20.6, 51.0], [23.4, 51.2]), ([22.0, 50.1], [22.3, 52.2])


class NeedsCoreConvexity(Exception):
    """The planner rejected a lon/lat-convex cell as non-convex in its metric frame."""


def scenario(leg: tuple[list[float], list[float]], max_vertices: int) -> dict:
    doc = {"source": leg[0], "target": leg[1], "speed_kt": 180}
    g = read_grid(ODIM)
    cells = cells_from_grid(g, CellOptions(bbox=leg_bbox(doc), max_vertices=max_vertices))
    doc["forecasts"] = weather_sets(read_features(cells_collection(cells, g.time, 40.0, g.source)))
    return doc


def check_route_avoids_cells(doc: dict, engine: str) -> dict:
    try:
        res = wxavoid.pywrap.plan(doc, engine=engine)
    except WxaError as exc:
        if exc.code == "cell_nonconvex":
            raise NeedsCoreConvexity(str(exc)) from exc
        raise
    assert res["status"] == "ok"
    aeqd = Aeqd.at_midpoint(tuple(doc["source"]), tuple(doc["target"]), DEFAULT_SPEC.earth_radius_m)
    route = shapely.LineString([aeqd.forward(*p) for p in res["waypoints"]])
    cells = [shapely.convex_hull(shapely.multipoints([aeqd.forward(*p) for p in zip(c["lon"], c["lat"])]))
             for c in doc["forecasts"][0]]
    crossed = [i for i, c in enumerate(cells) if route.intersects(c)]
    assert res["through_weather"] or not crossed, f"route crosses cells {crossed} but through_weather is false"
    return res


@pytest.mark.parametrize("engine", ["c", "python"])
def test_route_across_real_cells_avoids_them(engine: str) -> None:
    for leg in LEGS:
        check_route_avoids_cells(scenario(leg, CellOptions().max_vertices), engine)


@pytest.mark.parametrize("engine", ["c", "python"])
def test_route_across_real_quadrilateral_cells_avoids_them(engine: str) -> None:
    """The same with cells reduced (outward) to 4 vertices, which stay convex when projected."""
    results = [check_route_avoids_cells(scenario(leg, 4), engine) for leg in LEGS]
    assert any(len(r["waypoints"]) > 2 for r in results)          # some leg had to deviate


def forecast_scenario(leg: tuple[list[float], list[float]], max_vertices: int) -> dict:
    """Cells of the 18:30 and 18:45 fixtures -> Alg. 7 forecast sets 1..3 for the leg."""
    from wxavoid.spec.ingest.forecast_cells import forecast_collection
    from wxavoid.spec.core.result import column_time

    doc = {"source": leg[0], "target": leg[1], "speed_kt": 180, "forecasts": [[]]}
    scans = []
    for name in ("opera_20180824183000_crop.h5", "opera_20180824184500_crop.h5"):
        g = read_grid(FIXTURES / name)
        cells = cells_from_grid(g, CellOptions(bbox=leg_bbox(doc), max_vertices=max_vertices))
        scans.append(read_features(cells_collection(cells, g.time, 40.0, g.source)))
    grid = wxavoid.pywrap.plan(doc)["grid"]
    dt = column_time(grid["spacing_m"], 180 * 1852.0 / 3600.0)
    doc["forecasts"] = weather_sets(read_features(forecast_collection(scans[0], scans[1], 0.0, dt)))
    return doc


@pytest.mark.parametrize("leg", LEGS[:2])
def test_route_against_forecast_sets_avoids_each_moves_set(leg: tuple) -> None:
    """Every move into column k misses the cells of set min(k, 3) when through_weather is false."""
    doc = forecast_scenario(leg, 4)
    res = wxavoid.pywrap.plan(doc)
    aeqd = Aeqd.at_midpoint(tuple(doc["source"]), tuple(doc["target"]), DEFAULT_SPEC.earth_radius_m)
    sets = [[shapely.convex_hull(shapely.multipoints([aeqd.forward(*p) for p in zip(c["lon"], c["lat"])]))
             for c in ws] for ws in doc["forecasts"]]
    assert len(sets) == 3 and res["status"] == "ok"
    path = [aeqd.forward(*p) for p in res["path"]]
    for i, (col, _row) in enumerate(res["path_nodes"][1:]):
        move = shapely.LineString([path[i], path[i + 1]])
        crossed = [j for j, c in enumerate(sets[min(col, 3) - 1]) if move.intersects(c)]
        assert res["through_weather"] or not crossed, f"move into column {col} crosses set {min(col, 3)} cells {crossed}"
