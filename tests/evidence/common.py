"""Shared pieces of the evidence checks: context, results, subprocess helper."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "build" / "evidence"
SPECS = ("default", "small")
VPY = str(ROOT / ".venv" / "bin" / "python") if (ROOT / ".venv" / "bin" / "python").exists() else sys.executable
CLANG = shutil.which("clang-19") or "clang-19"
GCC = shutil.which("gcc") or "gcc"
# The flags every build of the core uses (bit-reproducibility: no FMA contraction, no sincos fusion).
CORE_FLAGS = ["-std=c99", "-ffp-contract=off", "-fno-builtin-sin", "-fno-builtin-cos"]
GCC_WARN = ["-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow", "-Werror"]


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
