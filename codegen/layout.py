"""sizeof/alignof of the generated structs, computed from the rendered headers (WXA-REQ-033).

The struct definitions of wxa_planner.h are parsed (`typedef struct { <type> <name>[<dim>]...; } <t>;`,
dimensions from the `#define NAME <n>u` lines of wxa_config.h) and laid out by the C rules for the
targets this core is built for (LP64 / ILP32 with 8-byte aligned double: every scalar aligned to its
size). The result becomes the WXA_SIZEOF_* constants of wxa_planner.h; the header's static asserts
(C11 / C++11 callers) and the C tests (C99) make the compiler confirm them, so a different ABI fails
the build instead of silently breaking a memory budget."""

from __future__ import annotations

import re

SCALARS = {"uint8_t": 1, "uint16_t": 2, "uint32_t": 4, "int32_t": 4, "double": 8, "size_t": 8}
_STRUCT = re.compile(r"typedef struct \{(.*?)\}\s*(\w+)\s*;", re.S)
_FIELD = re.compile(r"^\s*(\w+)\s+(\w+)((?:\[[^\]]+\])*)\s*;", re.M)
_DEFINE = re.compile(r"^#define\s+(\w+)\s+(\d+)u\b", re.M)


def _dim(expr: str, macros: dict[str, int]) -> int:
    """One array dimension: an integer expression of u-suffixed literals, macros, + - * / and parentheses."""
    e = re.sub(r"\b([A-Z_][A-Z0-9_]*)\b", lambda m: str(macros[m.group(1)]), expr)
    e = re.sub(r"\b(\d+)[uU]\b", r"\1", e).replace("/", "//")
    if not re.fullmatch(r"[\d\s+\-*/()]+", e):
        raise ValueError(f"codegen/layout.py: cannot evaluate array dimension {expr!r}")
    return int(eval(e, {"__builtins__": {}}))  # noqa: S307 - digits and operators only (checked above)


def _dims(text: str, macros: dict[str, int]) -> int:
    count = 1
    for d in re.findall(r"\[([^\]]+)\]", text):
        count *= _dim(d.strip(), macros)
    return count


def struct_sizes(config_h: str, planner_h: str, prefix: str = "wxa_") -> dict[str, tuple[int, int]]:
    """typedef name -> (sizeof, alignof) of every struct of wxa_planner.h (`prefix`: the spec's)."""
    macros = {m.group(1): int(m.group(2)) for m in _DEFINE.finditer(config_h + planner_h)}
    known: dict[str, tuple[int, int]] = {k: (v, v) for k, v in SCALARS.items()}
    known[prefix + "status_t"] = (4, 4)
    out: dict[str, tuple[int, int]] = {}
    for m in _STRUCT.finditer(re.sub(r"/\*.*?\*/", "", planner_h, flags=re.S)):
        off, align = 0, 1
        for f in _FIELD.finditer(m.group(1)):
            size, al = known[f.group(1)]
            off = (off + al - 1) // al * al + size * _dims(f.group(3), macros)
            align = max(align, al)
        known[m.group(2)] = out[m.group(2)] = ((off + align - 1) // align * align, align)
    return out
