"""Issue 12: campaigns -- Dask and in-process give the same records, resume, TOML validation."""

from __future__ import annotations

from pathlib import Path

import pytest

from wxavoid.spec.sim.campaign import load_campaign, parse_campaign
from wxavoid.pywrap.campaign_exec import execute, journal_path, read_journal
from wxavoid.pywrap.campaign_run import TIMING_FIELDS
from wxavoid.spec.sim.storms import random_storms

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SIM_4_11 = (EXAMPLES / "sim_4_11.json").as_posix()


def _toml(tmp_path: Path, count: int = 10) -> Path:
    p = tmp_path / "c.toml"
    p.write_text(f'''[campaign]
name = "t20"
scenario = "{SIM_4_11}"
[zip]
direction_deg = {{uniform = [0.0, 360.0], count = {count}, seed = 5}}
[grid]
forecast = [true, false]
''')
    return p


def _strip(records: list[dict]) -> dict[str, dict]:
    return {r["run_id"]: {k: v for k, v in r.items() if k not in TIMING_FIELDS} for r in records}


@pytest.fixture(scope="module")
def serial(tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    d = tmp_path_factory.mktemp("serial")
    return execute(load_campaign(_toml(d)).runs(), d / "r.jsonl", workers=1, quiet=True)


def test_twenty_runs_in_process_are_complete_and_journalled(serial: list[dict]) -> None:
    assert len(serial) == 20 and len({r["run_id"] for r in serial}) == 20
    assert all(r["status"] == "arrived" for r in serial)
    assert {r["forecast"] for r in serial} == {True, False}
    for key in ("time_in_weather_s", "path_ratio", "corridor_use", "spec_digest", "version", "engine"):
        assert all(key in r for r in serial)


def test_dask_local_cluster_gives_the_same_records(serial: list[dict], tmp_path: Path) -> None:
    out = tmp_path / "r.parquet"
    dask = execute(load_campaign(_toml(tmp_path)).runs(), out, workers=2, quiet=True)
    assert _strip(dask) == _strip(serial)
    import pyarrow.parquet as pq

    table = pq.read_table(out)
    assert table.num_rows == 20 and set(table.column("run_id").to_pylist()) == set(_strip(serial))
    assert len(read_journal(journal_path(out))) == 20


def test_resume_completes_an_interrupted_campaign(serial: list[dict], tmp_path: Path) -> None:
    from wxavoid.pywrap.cli import main

    toml, out = _toml(tmp_path), tmp_path / "r.csv"
    assert main(["campaign", str(toml), "--out", str(out), "--limit", "7", "--quiet"]) == 0
    journal = journal_path(out)
    assert len(read_journal(journal)) == 7
    with journal.open("a") as fh:                      # killed while writing the 8th record
        fh.write('{"run_id": "torn", "run_ind')
    assert main(["campaign", str(toml), "--out", str(out), "--resume", "--quiet",
                 "--plot", str(tmp_path / "c.png")]) == 0
    assert (tmp_path / "c.png").stat().st_size > 0
    records = read_journal(journal)
    assert _strip([r for r in records]) == _strip(serial)
    assert len(out.read_text().splitlines()) == 21     # header + 20 rows


def test_a_journal_with_records_is_never_overwritten_without_force(tmp_path: Path, capsys) -> None:
    from wxavoid.pywrap.cli import main

    toml, out = _toml(tmp_path), tmp_path / "r.jsonl"
    assert main(["campaign", str(toml), "--out", str(out), "--limit", "5", "--quiet"]) == 0
    before = out.read_bytes()
    capsys.readouterr()
    assert main(["campaign", str(toml), "--out", str(out), "--limit", "2", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "output_exists" in err and "5 record(s)" in err and "--force" in err and "--resume" in err
    assert out.read_bytes() == before                  # nothing lost
    assert main(["campaign", str(toml), "--out", str(out), "--limit", "2", "--quiet", "--force"]) == 0
    assert len(read_journal(journal_path(out))) == 2


def test_run_ids_are_stable_and_distinct(tmp_path: Path) -> None:
    a, b = load_campaign(_toml(tmp_path)).runs(), load_campaign(_toml(tmp_path)).runs()
    assert [r["run_id"] for r in a] == [r["run_id"] for r in b]
    c = load_campaign(_toml(tmp_path, count=11)).runs()
    assert {r["run_id"] for r in a} < {r["run_id"] for r in c}     # the first 10 directions are the same draws


def test_random_storms_follow_the_seed() -> None:
    from wxavoid.spec.sim.scenario import parse_sim_scenario

    a, b, c = random_storms(3), random_storms(3), random_storms(4)
    assert a == b and a != c
    for seed in range(20):
        doc = random_storms(seed, {"cells": [2, 3]})
        assert 2 <= len(doc["weather"]) <= 3
        parse_sim_scenario(doc)


def _doc(**over: object) -> dict:
    doc: dict = {"campaign": {"scenario": SIM_4_11}, "grid": {"forecast": [True, False]}}
    for k, v in over.items():
        if v is None:
            doc.pop(k, None)
        else:
            doc[k] = v
    return doc


BAD = [
    (_doc(extra={}), "extra"),
    (_doc(campaign={"scenario": SIM_4_11, "engin": "c"}), "campaign.engin"),
    (_doc(campaign=None), "campaign"),
    (_doc(campaign={"scenario": SIM_4_11, "engine": "fortran"}), "campaign.engine"),
    (_doc(campaign={"scenario": SIM_4_11, "aircraft": "zeppelin"}), "campaign.aircraft"),
    (_doc(campaign={"scenario": SIM_4_11, "metrics": ["speed_of_light"]}), r"campaign.metrics\[0\]"),
    (_doc(campaign={"scenario": "missing.json"}), "campaign.scenario"),
    (_doc(campaign={}), "campaign.scenario"),
    (_doc(grid={"wind_kt": [1, 2]}), "grid.wind_kt"),
    (_doc(grid={"n_intent": [1, "two"]}), r"grid.n_intent\[1\]"),
    (_doc(grid={"sensor": ["lidar"]}), r"grid.sensor\[0\]"),
    (_doc(grid={"forecast": []}), "grid.forecast"),
    (_doc(grid={"direction_deg": {"uniform": [0, 360]}}), "grid.direction_deg.count"),
    (_doc(grid={"direction_deg": {"range": [0, 3], "count": 2}}), "grid.direction_deg.count"),
    (_doc(zip={"direction_deg": [1.0, 2.0], "cell_speed_kmh": [1.0]}), "zip"),
    (_doc(zip={"forecast": [True]}), "zip.forecast"),
    (_doc(grid={"seed": [1, 2]}), "grid.seed"),
    ({"campaign": {}, "storms": {"cells": [0, 2]}}, "storms.cells"),
    ({"campaign": {}, "storms": {"hail": True}}, "storms.hail"),
    ({"campaign": {"scenario": SIM_4_11}, "storms": {}}, "campaign.scenario"),
]


@pytest.mark.parametrize("doc,field", BAD, ids=[f for _, f in BAD])
def test_bad_campaign_files_name_the_key(doc: dict, field: str, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=rf"^{field}"):
        parse_campaign(doc, tmp_path)


def test_cli_rejects_a_bad_campaign_with_status_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from wxavoid.pywrap.cli import main

    p = tmp_path / "bad.toml"
    p.write_text('[campaign]\nscenario = "nope.json"\n')
    assert main(["campaign", str(p), "--out", str(tmp_path / "r.jsonl")]) == 2
    assert "campaign.scenario" in capsys.readouterr().err
    p.write_text("[campaign\n")
    assert main(["campaign", str(p)]) == 2
    good = _toml(tmp_path)
    assert main(["campaign", str(good), "--out", str(tmp_path / "r.xlsx")]) == 2


def test_shipped_campaign_files_load() -> None:
    sizes = {p.stem: len(load_campaign(p).runs()) for p in sorted((EXAMPLES / "campaigns").glob("*.toml"))}
    assert sizes["random_storms_10k"] == 10000
    assert sizes["thesis_4_11"] >= 200
    assert set(sizes) >= {"thesis_4_6", "thesis_4_7", "thesis_4_11", "random_storms_10k"}
