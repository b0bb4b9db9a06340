"""The evidence gates: every module of this folder is one item of `make evidence`, exposing
`ORDER` (its place in the report) and `run(ctx: Context) -> Check`. The folder is the list.

Whether an item counts toward the gate is decided here and nowhere else: an item named in
OUT_OF_THE_GATE is run and reported with its reason but does not fail `make evidence`. Items are a
gate module's name, or `module.part` for a part of one (`static_analysis.eva`: Frama-C Eva's
alarms). Taking an item out needs its reason here and in the commit; today every item gates."""

from __future__ import annotations

import importlib
import pkgutil
from types import ModuleType

OUT_OF_THE_GATE: dict[str, str] = {}


def in_gate(item: str) -> bool:
    """Does the item (a gate's module name, or module.part) count toward the gate?"""
    return item not in OUT_OF_THE_GATE


def reason_out(item: str) -> str:
    """Why an item is out of the gate ("" when it is in)."""
    return OUT_OF_THE_GATE.get(item, "")


def names() -> list[str]:
    """Every gate of this folder, in report order."""
    mods = [m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_")]
    return sorted(mods, key=lambda n: (load(n).ORDER, n))


def load(name: str) -> ModuleType:
    """The gate module `name` (ValueError naming the known gates for any other name)."""
    known = [m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_")]
    if name not in known:
        raise ValueError(f"--only: no gate {name!r} (the gates: {', '.join(sorted(known))})")
    return importlib.import_module(f"{__name__}.{name}")
