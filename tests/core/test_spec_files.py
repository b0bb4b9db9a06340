"""Spec files (TOML): the shipped specs are spec/specs/*.toml, a user spec is any such file
(`python -m wxavoid.codegen.generate --spec-file`, `make SPEC_FILE=...`); every key is checked by name."""

from __future__ import annotations

import dataclasses

import pytest

from wxavoid.codegen.generate import main as generate_main
from wxavoid.codegen.generate import render
from wxavoid.spec.core.params import SPEC_DIR, SPECS, PlannerSpec, spec_from_dict, spec_from_toml


def test_shipped_specs_are_the_toml_files():
    names = sorted(p.stem for p in SPEC_DIR.glob("*.toml"))
    assert {"default", "small"} <= set(names)
    for n in names:
        assert SPECS[n] == spec_from_toml(SPEC_DIR / f"{n}.toml")
    assert SPECS["default"] == PlannerSpec()          # the dataclass defaults are the default spec's


@pytest.mark.parametrize("doc,key", [
    ({"name": "x", "colour": 1}, "colour"),
    ({"name": "x", "max_cells": "many"}, "max_cells"),
    ({"name": "x", "max_cells": True}, "max_cells"),
    ({"name": "x", "zeta_c": "half"}, "zeta_c"),
    ({"name": "x", "max_grid_side": 20}, "max_grid_side"),
    ({"name": "x", "max_vertices": 2}, "max_vertices"),
    ({"name": "x", "prefix": "Wxa"}, "prefix"),
    ({"name": "x", "prefix": "1a_"}, "prefix"),
    ({"name": "x", "prefix": 3}, "prefix"),
    ({"name": "Bad"}, "name"),
    ({"name": "x", "max_intent": 30, "max_grid_side": 15}, "max_intent"),
    ({"name": "x", "earth_radius_m": 1.0}, "earth_radius_m"),
    ({"name": "x", "max_stack_bytes": 10}, "max_stack_bytes"),
])
def test_every_bad_value_names_its_key(doc, key):
    with pytest.raises(ValueError, match=rf"^{key}:"):
        spec_from_dict(doc, "test.toml")


def test_bad_default_parameters_name_their_key():
    with pytest.raises(ValueError) as info:
        spec_from_dict({"name": "x", "zeta_c": -1.0})
    assert str(info.value).startswith("zeta_c:")


def test_generate_from_a_spec_file(tmp_path):
    f = tmp_path / "mine.toml"
    f.write_text('name = "mine"\nprefix = "wxa_"\nmax_grid_side = 21\nmax_cells = 4\nmax_vertices = 8\nmax_intent = 2\n')
    assert generate_main(["--spec-file", str(f), "--out", str(tmp_path / "out")]) == 0
    spec = spec_from_toml(f)
    assert dataclasses.asdict(spec)["max_grid_side"] == 21
    for name, text in render(spec).items():
        assert (tmp_path / "out" / name).read_text() == text
    assert "#define WXA_MAX_GRID_SIDE 21u" in (tmp_path / "out" / "wxa_config.h").read_text()
    (tmp_path / "bad.toml").write_text('name = "bad"\nmax_cells = 0\n')
    assert generate_main(["--spec-file", str(tmp_path / "bad.toml"), "--out", str(tmp_path / "bad")]) == 2
