"""Install-time build of the C engines: one cffi extension per spec, compiled from the committed
generated C (c_core/generated/<spec>/wxa_planner.c) with c_core/flags.mk's CFLAGS_BASE.
Everything else is declared in pyproject.toml."""

from setuptools import setup

setup(cffi_modules=["pywrap/ffi_build.py:ffi_default", "pywrap/ffi_build.py:ffi_small",
                    "pywrap/ffi_build.py:ffi_large",
                    "pywrap/ffi_build.py:ffi_small_sweep"])
