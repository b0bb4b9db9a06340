"""The C core's routes on the peer-bench layouts (studies/peers/layouts.py), checked with shapely, not with
the planner's own geometry: a route reported not through weather never enters the open interior of a cell."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Polygon

import wxavoid.pywrap
from studies.peers import layouts


@pytest.mark.parametrize("n", (21, 65, 129, 255))
@pytest.mark.parametrize("name", sorted(layouts.LAYOUTS))
def test_route_outside_cells(name: str, n: int) -> None:
    cells = layouts.LAYOUTS[name]
    r = wxavoid.pywrap.plan(layouts.scenario(cells, n), engine="c", spec="large")
    assert r["path"][0] == [0.0, 0.0] and r["path"][-1] == [0.0, layouts.LEG_M]
    assert not r["through_weather"]
    line = LineString(r["path"])
    for c in cells:
        assert Polygon(layouts.to_metres(c)).intersection(line).length == 0.0
