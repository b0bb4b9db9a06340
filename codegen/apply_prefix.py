"""One mechanical transformation of the templates (Issue 9, item 10): every exported identifier,
macro and include guard carries the spec's prefix (`prefix` of the spec file, default `wxa_`).

    python -m wxavoid.codegen.apply_prefix [TEMPLATE_DIR]      # idempotent; default codegen/templates

Outside jinja tags: `wxa_` -> `{{ prefix }}`, `WXA_` -> `{{ PREFIX }}` (file names wxa_planner.h,
wxa_config.h, wxa_planner.c, wxa_cdef.h and the `wxa-deviation` / `WXA-REQ` tags stay). Inside
`{{ ... }}` / `{% ... %}`: a string literal "wxa_x" -> prefix ~ "x", "WXA_x" -> PREFIX ~ "x". With the
default prefix the generated C is unchanged byte for byte."""

from __future__ import annotations

import re
import sys
from pathlib import Path

KEEP = r"(?!planner\.h|planner\.c|config\.h|cdef\.h|planner\.c\.j2)"
_TAG = re.compile(r"(\{\{.*?\}\}|\{%.*?%\})", re.S)


def _in_tag(tag: str) -> str:
    tag = re.sub(r'"wxa_' + KEEP + r'([^"]*)"', r'prefix ~ "\1"', tag)
    return re.sub(r'"WXA_([^"]*)"', r'PREFIX ~ "\1"', tag)


def _outside(text: str) -> str:
    text = re.sub(r"\bwxa_" + KEEP, "{{ prefix }}", text)
    return re.sub(r"\bWXA_", "{{ PREFIX }}", text)


def transform(text: str) -> str:
    parts = _TAG.split(text)
    return "".join(_in_tag(p) if i % 2 else _outside(p) for i, p in enumerate(parts))


def main(argv: list[str] | None = None) -> int:
    root = Path((argv or sys.argv[1:] or [str(Path(__file__).parent / "templates")])[0])
    for p in sorted(root.rglob("*.j2")):
        text = p.read_text()
        new = transform(text)
        if new != text:
            p.write_text(new)
            print(f"prefixed {p}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
