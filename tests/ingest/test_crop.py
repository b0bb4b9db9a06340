"""Crop boxes: a leg's box holds every node of the planner's grid (plus the
margin); `--bbox` text is checked."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from wxavoid.spec.ingest.crop import leg_bbox, parse_bbox
from wxavoid.spec.ingest.errors import BadArgumentError
from wxavoid.spec.core.params import DEFAULT_SPEC
from wxavoid.spec.core.problem import prepare
from wxavoid.spec.core.scenario import parse_scenario

legs = st.tuples(st.floats(-20.0, 30.0), st.floats(35.0, 60.0), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0)).filter(
    lambda v: abs(v[2]) + abs(v[3]) > 0.05)


@given(legs, st.floats(0.0, 50000.0))
def test_leg_box_holds_the_grid(v: tuple[float, float, float, float], margin: float) -> None:
    doc = {"source": [v[0], v[1]], "target": [v[0] + v[2], v[1] + v[3]], "forecasts": [[]]}
    box = leg_bbox(doc, margin_m=margin)
    p = prepare(parse_scenario(doc, DEFAULT_SPEC), DEFAULT_SPEC)
    for col in (0, p.n - 1):
        for row in (0, p.n - 1):
            lon, lat = p.to_scenario_frame(col, row)
            assert box[0] <= lon <= box[2] and box[1] <= lat <= box[3]
    if margin > 1000.0:
        assert leg_bbox(doc, margin_m=margin)[2] > leg_bbox(doc, margin_m=0.0)[2]


def test_parse_bbox() -> None:
    assert parse_bbox("9.2,47.5,12,50") == (9.2, 47.5, 12.0, 50.0)
    for bad in ("1,2,3", "a,b,c,d", "12,47,9,50", "0,0,1,nan", "0,-91,1,0"):
        with pytest.raises(BadArgumentError, match="bbox"):
            parse_bbox(bad)


def test_leg_needs_lon_lat() -> None:
    with pytest.raises(BadArgumentError, match="leg.frame"):
        leg_bbox({"source": [0, 0], "target": [1000, 0], "frame": "local_m"})
    with pytest.raises(BadArgumentError, match="leg.source"):
        leg_bbox({"target": [1.0, 2.0]})
