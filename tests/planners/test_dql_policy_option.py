"""`--policy FILE` on plan and simulate: the DQL planner takes the given policy file."""

from __future__ import annotations

from pathlib import Path

import pytest

import wxavoid.pywrap
from wxavoid.spec.planners.dql import DEFAULT_POLICY, LOCAL_POLICY

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "thesis_4_11.json"


def test_the_given_policy_is_the_one_used() -> None:
    shipped = wxavoid.pywrap.plan(EXAMPLE, algorithm="dql")
    local = wxavoid.pywrap.plan(EXAMPLE, algorithm="dql", policy=str(LOCAL_POLICY))
    assert local["path_nodes"] == shipped["path_nodes"]         # n = 21: the shipped choice is the local policy
    with pytest.raises(Exception, match="7x7|grid.n"):           # the thesis's 7x7 policy cannot plan n = 21
        wxavoid.pywrap.plan(EXAMPLE, algorithm="dql", policy=str(DEFAULT_POLICY))


def test_a_policy_needs_the_dql_algorithm_and_an_existing_file(tmp_path: Path) -> None:
    with pytest.raises(wxavoid.pywrap.WxaError, match="policy") as e:
        wxavoid.pywrap.plan(EXAMPLE, algorithm="astar", policy=str(LOCAL_POLICY))
    assert e.value.code == "bad_argument"
    with pytest.raises(wxavoid.pywrap.WxaError, match="policy") as e:
        wxavoid.pywrap.plan(EXAMPLE, algorithm="dql", policy=str(tmp_path / "none.npz"))
    assert e.value.code == "no_file"


def test_the_cli_answers_a_missing_policy_with_status_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from wxavoid.pywrap.cli import main

    assert main(["plan", str(EXAMPLE), "--algorithm", "dql", "--policy", str(tmp_path / "none.npz")]) == 2
    assert '"no_file"' in capsys.readouterr().out


def test_train_dql_local_is_reproducible_and_its_policy_plans_the_4_11_leg(tmp_path: Path) -> None:
    from wxavoid.pywrap.cli import main

    outs = [tmp_path / "a.npz", tmp_path / "b.npz"]
    for out in outs:
        assert main(["train-dql", "--obs", "local", "--iterations", "30", "--eval", "0", "--quiet",
                     "--out", str(out)]) == 0
    assert outs[0].read_bytes() == outs[1].read_bytes()          # seeded, one BLAS thread: the same bytes
    res = wxavoid.pywrap.plan(EXAMPLE, algorithm="dql", policy=str(outs[0]))
    assert res["grid"]["n"] == 21 and res["path_nodes"][-1] == [20, 10]
