"""The thesis's §4 as a scenario suite (fast profile): each case's qualitative
result on our metrics, and its figure written (wxavoid.spec.report)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import wxavoid.pywrap
from wxavoid.spec.report import report, suite

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def ctx(tmp_path_factory: pytest.TempPathFactory) -> suite.Context:
    planners = suite.python_planners("slsqp")
    planners["astar"] = lambda doc: wxavoid.pywrap.plan(doc, engine="c")
    return suite.Context(planners, lambda scn, algorithm="astar": wxavoid.pywrap.simulate(scn, engine="c", algorithm=algorithm),
                         out=tmp_path_factory.mktemp("figures"), profile="fast", dpi=60)


@pytest.mark.parametrize("key", list(report.cases()))
def test_case_holds_the_thesis_observation_and_draws_its_figure(ctx: suite.Context, key: str) -> None:
    res = report.cases()[key](ctx)
    assert res.checks or res.measured, key          # §4.8/4.9 measures wall-clock times only
    assert not res.failed, res.failed
    assert key == "dql" or res.figures
    assert all(Path(f).stat().st_size > 1000 for f in res.figures)


def test_every_section_of_chapter_4_has_a_scenario_file() -> None:
    names = sorted(p.stem for p in (ROOT / "scenarios").glob("*.json"))
    for sec in ("4_01", "4_02", "4_03", "4_04_1", "4_04_2", "4_05_1", "4_05_2", "4_06", "4_08", "4_10", "4_11", "4_12"):
        assert any(n.startswith(sec) for n in names), sec
    for p in (ROOT / "scenarios").glob("*.json"):
        json.loads(p.read_text())


def test_figures_honour_the_extension(ctx: suite.Context, tmp_path: Path) -> None:
    from wxavoid.spec.draw.panels import Panel, plot_panels

    doc = suite.load("4_02_weights")["scenario"]
    for ext in (".pdf", ".svg"):
        out = plot_panels([Panel("x", doc, {"astar": wxavoid.pywrap.plan(doc)})], tmp_path / f"f{ext}", dpi=50)
        assert out.read_bytes()[:4] in (b"%PDF", b"<?xm")
    with pytest.raises(ValueError):
        plot_panels([Panel("x", doc)], tmp_path / "f.gif")


def test_report_writes_markdown_with_every_figure(ctx: suite.Context, tmp_path: Path) -> None:
    results = report.run_cases(ctx, ["4.1", "4.10"])
    md = report.write_report(results, tmp_path, "fast").read_text()
    assert "## §4.1" in md and "## §4.10" in md and "Reproduce" in md
    assert md.count("![") == sum(len(r.figures) for r in results)
