"""Build the cffi (API mode) extension of one spec against its static library.

    python -m pywrap.ffi_build --spec default [--lib build/default/libwxa.a] [--variant asan]

The extension is `pywrap._wxa_<spec>` (`_wxa_<spec>_<variant>` for a variant);
cffi checks the generated cdef against the generated header while compiling."""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import cffi

ROOT = Path(__file__).resolve().parent.parent


def build(spec: str, lib: Path, variant: str | None, cflags: list[str], ldflags: list[str]) -> Path:
    gen = ROOT / "c_core" / "generated" / spec
    name = f"_wxa_{spec}" + (f"_{variant}" if variant else "")
    ffi = cffi.FFI()
    ffi.cdef((gen / "wxa_cdef.h").read_text())
    ffi.set_source(
        f"pywrap.{name}",
        '#include "wxa_planner.h"\n',
        include_dirs=[str(gen)],
        extra_objects=[str(lib.resolve())],
        extra_compile_args=["-std=c99", "-O2", "-ffp-contract=off"] + cflags,
        extra_link_args=["-lm"] + ldflags,
    )
    tmp = ROOT / "build" / "cffi" / (spec + (f"_{variant}" if variant else ""))
    tmp.mkdir(parents=True, exist_ok=True)
    built = Path(ffi.compile(tmpdir=str(tmp), verbose=False))
    dest = ROOT / "pywrap" / built.name
    shutil.copyfile(built, dest)
    return dest


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--spec", default="default")
    ap.add_argument("--lib", type=Path)
    ap.add_argument("--variant")
    ap.add_argument("--cflags", default="")
    ap.add_argument("--ldflags", default="")
    a = ap.parse_args(argv)
    lib = a.lib or ROOT / "build" / a.spec / "libwxa.a"
    if not lib.is_file():
        print(f"ffi_build: {lib} not found: run make first", file=sys.stderr)
        return 2
    print(build(a.spec, lib, a.variant, a.cflags.split(), a.ldflags.split()).relative_to(ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
