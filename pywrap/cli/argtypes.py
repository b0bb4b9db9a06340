"""argparse types for numeric flags: a bad value is an argparse error that names the flag the
user wrote, with the unit (exit 2), before anything runs."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable


def number(unit: str, lo: float = -math.inf, lo_open: bool = False) -> Callable[[str], float]:
    """A finite float >= lo (> lo when lo_open), `unit` named in the error."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number ({unit})") from None
        if not math.isfinite(v) or v < lo or (lo_open and v == lo):
            bound = "" if lo == -math.inf else f" {'>' if lo_open else '>='} {lo:g}"
            raise argparse.ArgumentTypeError(f"must be a finite number{bound} ({unit}), got {text}")
        return v
    return parse


def positive(unit: str) -> Callable[[str], float]:
    """A finite float > 0."""
    return number(unit, 0.0, lo_open=True)


def non_negative(unit: str) -> Callable[[str], float]:
    """A finite float >= 0."""
    return number(unit, 0.0)
