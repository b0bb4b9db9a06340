"""wxavoid command line: one module per subcommand, each with register(sub).

    wxavoid plan | simulate | bench-planners | train-dql ...   (wxavoid -h)"""

from __future__ import annotations

import argparse
import importlib
import sys

# Each subcommand module exposes register(sub) and sets `func` on its parser.
SUBCOMMAND_MODULES: tuple[str, ...] = ("pywrap.cli.plan", "pywrap.cli.planners", "pywrap.cli.simulate", "pywrap.cli.figures")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="wxavoid", description="weather-avoidance planner")
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(name).register(sub)
    a = ap.parse_args(argv)
    return int(a.func(a))


if __name__ == "__main__":
    sys.exit(main())
