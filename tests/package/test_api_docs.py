"""docs/api.md is made from the code (wxavoid.api_docs) and is up to date, and its field tables name
exactly the fields a plan result and a run's summary have."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import wxavoid
from wxavoid import api_docs
from wxavoid.spec.core.result import RESULT_FIELDS
from wxavoid.spec.sim.loop import SUMMARY_FIELDS

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_docs_api_md_is_what_the_code_makes():
    assert api_docs.OUT.read_text() == api_docs.render(), "stale: run python -m wxavoid.api_docs"


def test_render_is_deterministic_and_names_every_export():
    text = api_docs.render()
    assert text == api_docs.render()
    assert all(f"wxavoid.{name}" in text for name in wxavoid.__all__)


@pytest.mark.parametrize("engine", ["c", "python"])
def test_result_fields_are_the_fields_of_a_plan(engine):
    doc = json.loads((EXAMPLES / "thesis_4_11.json").read_text())
    res = wxavoid.plan(doc, engine=engine, with_provenance=True)
    assert set(res) == set(RESULT_FIELDS) | set(api_docs.API_FIELDS)
    assert set(wxavoid.plan(doc, engine=engine, warnings=False)) == set(RESULT_FIELDS)


def test_summary_fields_are_the_fields_of_a_run():
    run = wxavoid.simulate(EXAMPLES / "sim_4_4_1_ground.json")
    assert list(run.summary) == list(SUMMARY_FIELDS) + list(api_docs.API_SUMMARY_FIELDS)
