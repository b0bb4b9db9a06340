"""Everything the templates see, built in one place: `template_inputs(spec)`.

The templates get the spec, its derived sizes and constants, the status and
parameter tables, and two helpers: `c` (an exact C double literal) and `trace`
(the requirement trace comment above every C function).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import Any

from wxavoid.codegen import codegen_version
from wxavoid.spec.core import orient, trig
from wxavoid.spec.core.constants import DEG2RAD, RAD2DEG, SQRT2, TWIST
from wxavoid.spec.core.errors import FIELD_NAMES, STATUS_NAMES, STATUS_TEXT
from wxavoid.spec.core.params import LOCAL_COORD_LIMIT_M, PARAM_RANGES, PlannerSpec
from wxavoid.spec.core.requirements import check_ids


def c_double(v: float) -> str:
    """A C literal that parses back to exactly this double."""
    if not math.isfinite(v):
        raise ValueError(f"codegen: cannot emit non-finite constant {v!r}")
    text = repr(float(v))
    return text if ("." in text or "e" in text) else text + ".0"


MIRROR = re.compile(r"^wxavoid\.spec(\.[A-Za-z_][A-Za-z0-9_]*)+$")


def trace(*ids: str, mirrors: str | Sequence[str] | None = None) -> str:
    """Trace comment naming the requirements a function implements and, when
    it has one, the Python function(s) of spec/ it mirrors (dotted names
    under spec., checked to resolve by tests/core/test_codegen.py):

        /* Implements: WXA-REQ-010
         * mirrors: wxavoid.spec.core.problem.grid_side */
    """
    if not ids:
        raise ValueError("trace: a function must name at least one requirement")
    check_ids(list(ids))
    head = "/* Implements: " + ", ".join(ids)
    if mirrors is None:
        return head + " */"
    names = [mirrors] if isinstance(mirrors, str) else list(mirrors)
    bad = [m for m in names if not isinstance(m, str) or not MIRROR.match(m)]
    if not names or bad:
        raise ValueError(f"trace: mirrors must be dotted names under wxavoid.spec., got {mirrors!r}")
    return head + "\n * mirrors: " + ", ".join(names) + " */"


def horner(coef: Sequence[float], z: str) -> str:
    """The C text of wxavoid.spec.core.trig.horner(coef, z), nesting written out: (c0 + (z * (c1 + (z * c2))))."""
    text = c_double(coef[-1])
    for c in reversed(coef[:-1]):
        text = f"({c_double(c)} + ({z} * {text}))"
    return text


def range_kind(lo_open: bool, hi_open: bool) -> str:
    """'oc' etc.: open/closed lower and upper bound of a parameter range."""
    return ("o" if lo_open else "c") + ("o" if hi_open else "c")


def heap_depth(states: int) -> int:
    """Levels of a 4-ary heap holding `states` entries, + 1: the sift loops' bound."""
    levels, room = 0, 0
    while room < states:
        room, levels = room * 4 + 1, levels + 1
    return levels + 1


def template_inputs(spec: PlannerSpec) -> dict[str, Any]:
    """The template context of one spec (the banner is added by generate.py)."""
    kinds = {k: range_kind(r.lo_open, r.hi_open) for k, r in PARAM_RANGES.items()}
    return {
        "spec": spec,
        "prefix": spec.prefix,                 # C identifier prefix of every exported name (codegen/apply_prefix.py)
        "PREFIX": spec.prefix.upper(),         # of every macro and include guard
        "digest": spec.digest(),
        "codegen_version": codegen_version(),
        "ranges": list(PARAM_RANGES.items()),
        "kinds": kinds,
        "range_kinds": sorted(set(kinds.values())),
        "status_names": STATUS_NAMES,
        "field_names": FIELD_NAMES,
        "status_text": STATUS_TEXT,
        "heap_depth": heap_depth(spec.max_states),
        "local_limit": LOCAL_COORD_LIMIT_M,
        "sqrt2": SQRT2,
        "twist": TWIST,
        "deg2rad": DEG2RAD,
        "rad2deg": RAD2DEG,
        "trig": trig,                          # the trigonometry's constants (planner/trig.c.j2)
        "orient": orient,                      # the orientation predicate's constants (planner/orient.c.j2)
        "c": c_double,
        "horner": horner,
        "trace": trace,
    }
