"""Issue 14, docs: the README's links stay in the repo, its Limits table is SPECS, and what it says
about the closing vertex is what both engines do (it counts toward max_vertices)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

import wxavoid
from wxavoid.spec.core.params import PARAM_RANGES, SPECS

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text()


def test_links_point_into_the_repo_and_design_notes_cite_the_thesis() -> None:
    assert "../shared" not in README and "DESIGN.md" not in README
    for target in re.findall(r"\]\(([^)#]+)\)", README):
        if "://" not in target:
            assert (ROOT / target).exists(), target
    design = (ROOT / "docs" / "design.md").read_text()
    assert "Developing an Efficient Weather Avoidance Algorithm" in " ".join(design.split()) and "(docs/design.md)" in README


def _limits_rows() -> dict[str, list[str]]:
    rows = {}
    for line in README.split("### Limits", 1)[1].splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 8 and cells[0].startswith("`"):
            rows[cells[0].strip("`")] = cells[1:]
    return rows


def test_limits_table_is_the_specs() -> None:
    rows = _limits_rows()
    assert set(rows) == set(SPECS)
    for name, s in SPECS.items():
        longest = (s.max_grid_side - 1) * s.d_corr_m / 1000.0
        longest_max = (s.max_grid_side - 1) * PARAM_RANGES["d_corr_m"].hi / 1000.0
        assert rows[name] == [str(s.max_cells), str(s.max_vertices), str(s.max_forecasts), str(s.max_grid_side),
                              f"1–{s.max_intent}", f"{longest:.1f} km", f"{longest_max:.1f} km"]


def _polygon(k: int, closed: bool) -> dict:
    ang = [2.0 * math.pi * i / k for i in range(k)]
    xs = [20000.0 * math.cos(a) for a in ang]
    ys = [60000.0 + 20000.0 * math.sin(a) for a in ang]
    return {"x": xs + xs[:1], "y": ys + ys[:1]} if closed else {"x": xs, "y": ys}


def _scenario(cell: dict) -> dict:
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 150000.0], "forecasts": [[cell]]}


@pytest.mark.parametrize("engine", ["c", "python"])
@pytest.mark.parametrize("spec", sorted(SPECS))
def test_the_closing_vertex_counts_toward_max_vertices(engine: str, spec: str) -> None:
    m = SPECS[spec].max_vertices
    assert wxavoid.plan(_scenario(_polygon(m, closed=False)), engine=engine, spec=spec)["status"] == "ok"
    assert wxavoid.plan(_scenario(_polygon(m - 1, closed=True)), engine=engine, spec=spec)["status"] == "ok"
    with pytest.raises(wxavoid.WxaError) as exc:
        wxavoid.plan(_scenario(_polygon(m, closed=True)), engine=engine, spec=spec)
    assert exc.value.code == "too_many_vertices"
    assert "counts toward the vertex" in README.replace("**", "")


def test_the_readme_python_api_example_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    import numpy as np

    code = README.split("### Python API", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    sq = np.array([[0.0, 0.0], [5000.0, 0.0], [5000.0, 5000.0], [0.0, 5000.0]])
    monkeypatch.chdir(ROOT)
    scope = {"scan1": [sq], "scan2": [sq + 1000.0]}
    exec(compile(code, "README.md", "exec"), scope)                       # noqa: S102 (our own README)
    assert scope["res"]["provenance"]["engine"] == "c" and len(scope["sets"]) == 3
    assert scope["doc"]["trajectory"]["t_s"] and len(scope["res"]["waypoints"]) > 2


def test_the_changelog_names_this_version_or_holds_it_unreleased() -> None:
    """CHANGELOG.md (Keep a Changelog) has a section for pyproject's version, or an Unreleased one above
    the newest release; LICENSE is the one pyproject declares."""
    import re
    import tomllib
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    project = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    heads = re.findall(r"^## \[([^\]]+)\]", (root / "CHANGELOG.md").read_text(), re.M)
    released = [h for h in heads if h != "Unreleased"]
    assert released and (released[0] == project["version"] or heads[0] == "Unreleased")
    assert project["version"] in released or heads[0] == "Unreleased"
    assert project["license"] == "Apache-2.0" and "Apache License" in (root / "LICENSE").read_text()[:200]
