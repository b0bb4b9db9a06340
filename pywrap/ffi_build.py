"""Build the cffi (API mode) extension of one spec against its static library.

    python -m wxavoid.pywrap.ffi_build --spec default [--lib build/default/libwxa.a] [--variant asan]

The extension is `wxavoid.pywrap._wxa_<spec>` (`_wxa_<spec>_<variant>` for a variant);
cffi checks the generated cdef against the generated header while compiling.

`pip install .` builds the same extensions through cffi's setuptools integration
(`cffi_modules` in setup.py: `ffi_default`, `ffi_small`, `ffi_large`, `ffi_small_sweep`), compiling the committed
generated C directly with c_core/flags.mk's CFLAGS_BASE (no make, no libwxa.a)."""

from __future__ import annotations

import argparse
import os
import re
import shutil
import sys
from pathlib import Path

import cffi

ROOT = Path(__file__).resolve().parent.parent
_ASSIGN = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\s*:=\s*(.*)$")
_REF = re.compile(r"\$\(([A-Za-z_][A-Za-z0-9_]*)\)")


def read_flags(path: Path = ROOT / "c_core" / "flags.mk") -> dict[str, list[str]]:
    """The `NAME := value` lines of c_core/flags.mk (the Makefile includes the same file), `$(NAME)`
    expanded from the names above it, `\\` continuations joined, `#` comments dropped: the one reader
    of the flags (this build, setup.py's and the evidence gates)."""
    text = path.read_text().replace("\\\n", " ")
    values: dict[str, str] = {}

    def expand(m: re.Match[str]) -> str:
        if m.group(1) not in values:
            raise ValueError(f"{path.name}: $({m.group(1)}) used before it is defined")
        return values[m.group(1)]

    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = _ASSIGN.match(line)
        if not m:
            raise ValueError(f"{path.name}: not a `NAME := value` line: {raw!r}")
        values[m.group(1)] = " ".join(_REF.sub(expand, m.group(2)).split())
    return {k: v.split() for k, v in values.items()}


def flags_mk(name: str, path: Path = ROOT / "c_core" / "flags.mk") -> list[str]:
    """The value of one variable of c_core/flags.mk (read_flags)."""
    values = read_flags(path)
    if name not in values:
        raise KeyError(f"{name}: not defined in {path}")
    return values[name]


# The wrapper's own C (not part of the core, never linked into an FMS): plan_arrays' batch loop. Leg b
# is scattered into the one problem struct (source, target, n_forecasts, n_cells of every set (0 from
# set n_forecasts[b] on), then n_vertices, x and y of every cell slot of the F x C x V block), wxa_plan
# runs, and its result goes to out[b]. Returns -1, planning
# nothing, when the block exceeds the core's arrays (pywrap checks every shape and count before).
BATCH_CDEF = """
int32_t pywrap_plan_batch(wxa_problem_t *pb, wxa_workspace_t *ws, wxa_result_t *out, int32_t *status,
                          uint32_t b_n, const double *src, const double *dst, const double *xy,
                          uint32_t f_n, uint32_t c_n, uint32_t v_n,
                          const uint32_t *nf, const uint32_t *nc, const uint32_t *nv);
"""
BATCH_C = """
static int32_t pywrap_plan_batch(wxa_problem_t *pb, wxa_workspace_t *ws, wxa_result_t *out, int32_t *status,
                                 uint32_t b_n, const double *src, const double *dst, const double *xy,
                                 uint32_t f_n, uint32_t c_n, uint32_t v_n,
                                 const uint32_t *nf, const uint32_t *nc, const uint32_t *nv)
{
    size_t b;
    size_t k;
    size_t c;
    size_t i;
    if ((f_n > WXA_MAX_FORECASTS) || (c_n > WXA_MAX_CELLS) || (v_n > WXA_MAX_VERTICES)) {
        return -1;
    }
    for (b = 0u; b < b_n; b++) {
        pb->source.x = src[2u * b];
        pb->source.y = src[(2u * b) + 1u];
        pb->target.x = dst[2u * b];
        pb->target.y = dst[(2u * b) + 1u];
        pb->n_forecasts = nf[b];
        for (k = 0u; k < WXA_MAX_FORECASTS; k++) {
            pb->forecasts[k].n_cells = ((k < f_n) && (k < nf[b])) ? nc[(b * f_n) + k] : 0u;
        }
        for (k = 0u; k < f_n; k++) {
            for (c = 0u; c < c_n; c++) {
                const size_t slot = (((b * f_n) + k) * c_n) + c;
                const double *p = &xy[slot * v_n * 2u];
                wxa_cell_t *cell = &pb->forecasts[k].cells[c];
                cell->n_vertices = nv[slot];
                for (i = 0u; i < v_n; i++) {
                    cell->x[i] = p[2u * i];
                    cell->y[i] = p[(2u * i) + 1u];
                }
            }
        }
        status[b] = (int32_t)wxa_plan(pb, ws, &out[b]);
    }
    return 0;
}
"""


def cdef_and_preamble(gen: Path) -> tuple[str, str]:
    """The cdef and the C preamble of a generated core, with the wrapper's batch loop (BATCH_C).
    A spec with another C prefix than wxa_ (spec file key `prefix`) is bound under the wxa_ names:
    the cdef is read back to wxa_, and the preamble aliases every wxa_ name to the prefixed one
    (types by typedef, the rest by #define), so pywrap's engine is prefix-independent."""
    cdef = (gen / "wxa_cdef.h").read_text()
    m = re.search(r"^#define ([A-Z][A-Z0-9]*_)SPEC_NAME ", (gen / "wxa_config.h").read_text(), re.M)
    upper = m.group(1) if m else "WXA_"
    lower = upper.lower()
    preamble = '#include "wxa_planner.h"\n'
    if upper != "WXA_":
        cdef = re.sub(rf"\b{lower}", "wxa_", re.sub(rf"\b{upper}", "WXA_", cdef))
        preamble += alias_lines(gen, upper)
    return cdef + BATCH_CDEF, preamble + BATCH_C


def alias_lines(gen: Path, upper: str) -> str:
    """`typedef <p>x_t wxa_x_t;` / `#define wxa_x <p>x` / `#define WXA_X <P>X` for every prefixed name
    of the generated headers (none for the wxa_ prefix)."""
    if upper == "WXA_":
        return ""
    lower = upper.lower()
    text = (gen / "wxa_config.h").read_text() + (gen / "wxa_planner.h").read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    out = []
    for name in sorted(set(re.findall(rf"\b{lower}(\w+)", text))):
        out.append(f"typedef {lower}{name} wxa_{name};" if name.endswith("_t") else f"#define wxa_{name} {lower}{name}")
    for name in sorted(set(re.findall(rf"\b{upper}(\w+)", text)) - {"PLANNER_H", "CONFIG_H"}):
        out.append(f"#define WXA_{name} {upper}{name}")
    return "\n".join(out) + "\n"


def alias_header(spec: str) -> str:
    """A header that includes a spec's wxa_planner.h and names everything under wxa_ (the C tests
    and the FMS example are written against the wxa_ names; `make test-c` force-includes it)."""
    gen = ROOT / "c_core" / "generated" / spec
    m = re.search(r"^#define ([A-Z][A-Z0-9]*_)SPEC_NAME ", (gen / "wxa_config.h").read_text(), re.M)
    return '#include "wxa_planner.h"\n' + alias_lines(gen, m.group(1) if m else "WXA_")


def install_ffi(spec: str) -> cffi.FFI:
    """The FFI that setup.py builds for `spec`: the generated C compiled as a source (relative paths)."""
    gen = ROOT / "c_core" / "generated" / spec
    rel = Path(os.path.relpath(gen, Path.cwd()))
    ffi = cffi.FFI()
    cdef, preamble = cdef_and_preamble(gen)
    ffi.cdef(cdef)
    ffi.set_source(
        f"wxavoid.pywrap._wxa_{spec}",
        preamble,
        sources=[str(rel / "wxa_planner.c")],
        include_dirs=[str(rel)],
        extra_compile_args=flags_mk("CFLAGS_BASE"),
        extra_link_args=["-lm"],
    )
    return ffi


def build(spec: str, lib: Path, variant: str | None, cflags: list[str], ldflags: list[str]) -> Path:
    gen = ROOT / "c_core" / "generated" / spec
    name = f"_wxa_{spec}" + (f"_{variant}" if variant else "")
    ffi = cffi.FFI()
    cdef, preamble = cdef_and_preamble(gen)
    ffi.cdef(cdef)
    ffi.set_source(
        f"wxavoid.pywrap.{name}",
        preamble,
        include_dirs=[str(gen)],
        extra_objects=[str(lib.resolve())],
        extra_compile_args=["-std=c99", "-O2", "-ffp-contract=off"] + cflags,
        extra_link_args=["-lm"] + ldflags,
    )
    tmp = ROOT / "build" / "cffi" / (spec + (f"_{variant}" if variant else ""))
    tmp.mkdir(parents=True, exist_ok=True)
    built = Path(ffi.compile(tmpdir=str(tmp), verbose=False))
    dest = ROOT / "pywrap" / built.name
    # a new file renamed into place: a process that has the old extension loaded keeps its mapping
    # (copying over it in place changes the pages under that process and crashes it)
    tmp = dest.with_name(f".{dest.name}.tmp")
    shutil.copyfile(built, tmp)
    os.replace(tmp, dest)
    return dest


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--spec", default="default")
    ap.add_argument("--lib", type=Path)
    ap.add_argument("--variant")
    ap.add_argument("--cflags", default="")
    ap.add_argument("--ldflags", default="")
    ap.add_argument("--alias-header", type=Path, help="write the wxa_ alias header of --spec here and stop")
    a = ap.parse_args(argv)
    if a.alias_header:
        a.alias_header.parent.mkdir(parents=True, exist_ok=True)
        a.alias_header.write_text(alias_header(a.spec))
        return 0
    lib = a.lib or ROOT / "build" / a.spec / "libwxa.a"
    if not lib.is_file():
        print(f"ffi_build: {lib} not found: run make first", file=sys.stderr)
        return 2
    print(build(a.spec, lib, a.variant, a.cflags.split(), a.ldflags.split()).relative_to(ROOT))
    return 0


def ffi_default() -> cffi.FFI:
    """setup.py's `cffi_modules` entry of the default spec."""
    return install_ffi("default")


def ffi_small() -> cffi.FFI:
    """setup.py's `cffi_modules` entry of the small spec."""
    return install_ffi("small")


def ffi_large() -> cffi.FFI:
    """setup.py's `cffi_modules` entry of the large spec (every spec in wxavoid.spec.core.params.SPECS is built)."""
    return install_ffi("large")


def ffi_small_sweep() -> cffi.FFI:
    """setup.py's `cffi_modules` entry of the small_sweep spec (the small sizes, the column sweep)."""
    return install_ffi("small_sweep")


if __name__ == "__main__":
    sys.exit(main())
