"""Render the C core of one PlannerSpec: config header, planner header and
source, and the cffi cdef. Deterministic: the same spec gives the same bytes.

    python -m wxavoid.codegen.generate --spec default --out c_core/generated/default
    python -m wxavoid.codegen.generate --spec default --out DIR --check   # no writes; exit 1 on drift
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import jinja2

from wxavoid.codegen import TEMPLATES
from wxavoid.codegen.inputs import c_double, template_inputs, trace
from wxavoid.codegen.layout import struct_sizes
from wxavoid.spec.core.params import PlannerSpec, SPECS, spec_from_toml
from wxavoid.spec.core.requirements import required_ids

__all__ = ["OUTPUTS", "c_double", "main", "render", "trace", "traced_ids"]

OUTPUTS = ("wxa_config.h", "wxa_planner.h", "wxa_planner.c", "wxa_cdef.h")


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
    ctx = template_inputs(spec)
    ctx["banner"] = f"/* generated from spec {ctx['digest']} by codegen {ctx['codegen_version']} \u2014 do not edit */"
    ctx["sizes"] = {}
    first = {name: env.get_template(name + ".j2").render(**ctx) for name in ("wxa_config.h", "wxa_planner.h")}
    ctx["sizes"] = struct_sizes(first["wxa_config.h"], first["wxa_planner.h"], spec.prefix)    # WXA_SIZEOF_* (codegen/layout.py)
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
    ap.add_argument("--spec-file", type=Path, help="a spec TOML file (keys: PlannerSpec's fields and prefix); overrides --spec")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--check", action="store_true", help="compare with the files in --out; write nothing")
    a = ap.parse_args(argv)
    try:
        spec = spec_from_toml(a.spec_file) if a.spec_file else SPECS[a.spec]
        a.spec = spec.name
        files = render(spec)
    except (ValueError, OSError, jinja2.TemplateError) as exc:
        print(f"codegen: spec {str(a.spec_file or a.spec)!r}: {exc}", file=sys.stderr)
        return 2
    missing = required_ids(spec.search) - traced_ids(files["wxa_planner.c"])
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
