"""Render the C core of one PlannerSpec: config header, planner header and
source, and the cffi cdef. Deterministic: the same spec gives the same bytes.

    python -m codegen.generate --spec default --out c_core/generated/default
    python -m codegen.generate --spec default --out DIR --check   # no writes; exit 1 on drift
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path

import jinja2

from codegen import codegen_version
from spec.core.constants import DEG2RAD, RAD2DEG, SQRT2, TWIST
from spec.core.errors import STATUS_NAMES, STATUS_TEXT
from spec.core.params import LOCAL_COORD_LIMIT_M, PARAM_RANGES, SPECS, PlannerSpec
from spec.core.requirements import REQ_BY_ID, check_ids

TEMPLATES = Path(__file__).with_name("templates")
OUTPUTS = ("wxa_config.h", "wxa_planner.h", "wxa_planner.c", "wxa_cdef.h")


def c_double(v: float) -> str:
    """A C literal that parses back to exactly this double."""
    if not math.isfinite(v):
        raise ValueError(f"codegen: cannot emit non-finite constant {v!r}")
    text = repr(float(v))
    return text if ("." in text or "e" in text) else text + ".0"


def trace(*ids: str) -> str:
    """Trace comment naming the requirements a function implements."""
    if not ids:
        raise ValueError("trace: a function must name at least one requirement")
    check_ids(list(ids))
    return "/* Implements: " + ", ".join(ids) + " */"


def render(spec: PlannerSpec) -> dict[str, str]:
    """File name -> text for one spec."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    digest = spec.digest()
    version = codegen_version()
    ctx = {
        "spec": spec,
        "digest": digest,
        "codegen_version": version,
        "banner": f"/* generated from spec {digest} by codegen {version} \u2014 do not edit */",
        "ranges": list(PARAM_RANGES.items()),
        "kinds": {k: ("o" if r.lo_open else "c") + ("o" if r.hi_open else "c") for k, r in PARAM_RANGES.items()},
        "range_kinds": sorted({("o" if r.lo_open else "c") + ("o" if r.hi_open else "c") for r in PARAM_RANGES.values()}),
        "status_names": STATUS_NAMES,
        "status_text": STATUS_TEXT,
        "heap_depth": math.ceil(math.log2(spec.max_states + 1)) + 1,
        "local_limit": LOCAL_COORD_LIMIT_M,
        "sqrt2": SQRT2,
        "twist": TWIST,
        "deg2rad": DEG2RAD,
        "rad2deg": RAD2DEG,
        "c": c_double,
        "trace": trace,
    }
    out = {name: env.get_template(name + ".j2").render(**ctx) for name in OUTPUTS}
    for name, text in out.items():
        if re.search(r"\{\{|\}\}|\{%", text):
            raise ValueError(f"codegen: unrendered template syntax left in {name}")
    return out


def traced_ids(text: str) -> set[str]:
    return set(re.findall(r"WXA-REQ-\d{3}", text))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--spec", choices=sorted(SPECS), default="default")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--check", action="store_true", help="compare with the files in --out; write nothing")
    a = ap.parse_args(argv)
    try:
        files = render(SPECS[a.spec])
    except (ValueError, jinja2.TemplateError) as exc:
        print(f"codegen: spec {a.spec!r}: {exc}", file=sys.stderr)
        return 2
    missing = set(REQ_BY_ID) - traced_ids(files["wxa_planner.c"])
    if missing:
        print(f"codegen: requirements with no C trace: {', '.join(sorted(missing))}", file=sys.stderr)
        return 2
    if a.check:
        drift = [n for n, t in files.items() if not (a.out / n).is_file() or (a.out / n).read_text() != t]
        if drift:
            print(f"codegen: {a.out} differs from spec {a.spec!r}: {', '.join(drift)}", file=sys.stderr)
            return 1
        return 0
    a.out.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        path = a.out / name
        if not path.is_file() or path.read_text() != text:
            path.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
