"""A cffi probe of a generated core's static functions: C wrappers (`src`, which #includes the core's
wxa_planner.c) compiled with the core's CFLAGS_BASE into a throwaway module, for C == Python tests of
functions the core does not export (trig_*, orient*)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

import cffi

from wxavoid.pywrap.ffi_build import flags_mk

ROOT = Path(__file__).resolve().parents[2]


def compile_probe(name: str, cdef: str, src: str, tmpdir: Path, spec: str = "default") -> ModuleType:
    """The compiled probe module `name` (not left in sys.modules)."""
    ffi = cffi.FFI()
    ffi.cdef(cdef)
    ffi.set_source(name, src, include_dirs=[str(ROOT / "c_core" / "generated" / spec)],
                   extra_compile_args=flags_mk("CFLAGS_BASE"), libraries=["m"])
    so = ffi.compile(tmpdir=str(tmpdir))
    found = importlib.util.spec_from_file_location(name, so)
    assert found is not None and found.loader is not None
    mod = importlib.util.module_from_spec(found)
    found.loader.exec_module(mod)
    sys.modules.pop(name, None)
    return mod
