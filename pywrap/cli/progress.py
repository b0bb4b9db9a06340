"""Progress bars (tqdm, on stderr) of the commands that can run for more than a few seconds,
and the CLI's shared error and warning lines. Bars are off when stderr is not a terminal
or with --quiet."""

from __future__ import annotations

import json
import sys

from tqdm import tqdm


def enabled(quiet: bool, force: bool | None = None) -> bool:
    """Show a bar? `force` (True/False) wins; else on when stderr is a terminal and not quiet."""
    if force is not None:
        return force
    return not quiet and sys.stderr.isatty()


BAR_FORMAT = "{desc} [{bar:40}] {percentage:5.1f}% ({elapsed} < {remaining})"
COUNT_FORMAT = "{desc}: {n_fmt} {unit} ({elapsed}, {rate_fmt})"


def bar(desc: str, total: float | None = None, show: bool = True, unit: str = "it") -> tqdm:
    """A tqdm bar on stderr, `desc [####....] 42.0%` (a counter when the total is unknown);
    a disabled one when `show` is False."""
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, disable=not show, leave=False, ascii=".#",
                mininterval=0.2, bar_format=BAR_FORMAT if total is not None else COUNT_FORMAT)


def finish(b: tqdm) -> None:
    """Fill a bar to its total and draw it once more."""
    if b.total is not None:
        b.update(b.total - b.n)
    b.refresh()


def print_warnings(warnings: list[dict[str, str]], quiet: bool = False) -> None:
    """One stderr line per result warning (none with --quiet)."""
    if quiet:
        return
    for w in warnings:
        print(f"wxavoid: warning: {w['code']}: {w['field']}: {w['message']}", file=sys.stderr)


def print_error(code: str, message: str, as_json: bool = True) -> int:
    """An error: its JSON on stdout (when the command prints JSON), one line on stderr; exit status 2."""
    if as_json:
        print(json.dumps({"status": code, "message": message}))
    print(f"wxavoid: {code}: {message}", file=sys.stderr)
    return 2
