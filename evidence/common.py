"""Shared pieces of the evidence checks: context, results, subprocess helper."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

from wxavoid.pywrap.ffi_build import read_flags

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "build" / "evidence"
SPECS = ("default", "small", "small_sweep")
VPY = str(ROOT / ".venv" / "bin" / "python") if (ROOT / ".venv" / "bin" / "python").exists() else sys.executable
CLANG = shutil.which("clang-19") or "clang-19"
GCC = shutil.which("gcc") or "gcc"
FLAGS_MK = ROOT / "c_core" / "flags.mk"
_NOTE = re.compile(r"^#\s{1,3}(-W[\w=-]+): (.*)$")
_NOTE_MORE = re.compile(r"^#\s{4,}(\S.*)$")


def flag_notes(path: Path = FLAGS_MK) -> dict[str, str]:
    """Justification comments of c_core/flags.mk: `#   -Wno-x: why` (continued by lines indented further)."""
    notes: dict[str, str] = {}
    last = None
    for line in path.read_text().splitlines():
        m, more = _NOTE.match(line), _NOTE_MORE.match(line)
        if m:
            last = m.group(1)
            notes[last] = m.group(2).strip()
        elif more and last is not None:
            notes[last] += " " + more.group(1).strip()
        else:
            last = None
    return notes


# The compiler flags, all from c_core/flags.mk (bit reproducibility, warnings, instrumentation).
FLAGS = read_flags()
CORE_FLAGS = FLAGS["CORE_FLAGS"]
CFLAGS_OPT = FLAGS["CFLAGS_OPT"]
CFLAGS_BASE = FLAGS["CFLAGS_BASE"]
GCC_WARN = FLAGS["GCC_WARN"]
CLANG_WARN = FLAGS["CLANG_WARN"]
FUZZ_CFLAGS = FLAGS["FUZZ_CFLAGS"]


def gen_dir(spec: str) -> Path:
    return ROOT / "c_core" / "generated" / spec


def core_source(spec: str) -> Path:
    return gen_dir(spec) / "wxa_planner.c"


@dataclass
class Check:
    """One evidence item: pass/fail, headline figures, and a Markdown body."""

    name: str
    passed: bool
    figures: dict[str, object] = field(default_factory=dict)
    body: str = ""
    gating: bool = True          # False: reported (PASS/FAIL shown) but not part of the gate, with a reason in body


@dataclass
class Context:
    out: Path = OUT
    fuzz_seconds: int = 60
    tool_versions: dict[str, str] = field(default_factory=dict)

    def dir(self, name: str) -> Path:
        d = self.out / name
        d.mkdir(parents=True, exist_ok=True)
        return d


def sh(cmd: list[str], cwd: Path = ROOT, env: dict[str, str] | None = None, timeout: float = 1800.0,
       check: bool = False) -> subprocess.CompletedProcess:
    """Run a command, capture text output; raise on non-zero only when check."""
    full_env = dict(os.environ)
    if env:
        full_env.update(env)
    r = subprocess.run([str(c) for c in cmd], cwd=cwd, env=full_env, capture_output=True, text=True, timeout=timeout)
    if check and r.returncode != 0:
        raise RuntimeError(f"command failed ({r.returncode}): {' '.join(map(str, cmd))}\n{r.stdout[-4000:]}\n{r.stderr[-4000:]}")
    return r


def version_of(cmd: list[str]) -> str:
    try:
        r = sh(cmd, timeout=60)
        return (r.stdout or r.stderr).strip().splitlines()[0]
    except (OSError, IndexError, subprocess.TimeoutExpired):
        return "not found"


def md_table(header: list[str], rows: list[list[object]]) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)
