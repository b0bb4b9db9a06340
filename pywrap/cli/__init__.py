"""wxavoid command line: one module per subcommand, each with register(sub).

    wxavoid plan | simulate | bench-planners | train-dql ...   (wxavoid -h, wxavoid --version)"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

# Each subcommand module exposes register(sub) and sets `func` on its parser.
SUBCOMMAND_MODULES: tuple[str, ...] = ("wxavoid.pywrap.cli.plan", "wxavoid.pywrap.cli.planners", "wxavoid.pywrap.cli.simulate",
                                        "wxavoid.pywrap.cli.campaign", "wxavoid.pywrap.cli.fly", "wxavoid.pywrap.cli.weather",
                                        "wxavoid.pywrap.cli.figures", "wxavoid.pywrap.cli.replay")
EXIT_BROKEN_PIPE = 141          # 128 + SIGPIPE, what a C tool killed by SIGPIPE reports
# An optional dependency's top-level module -> the extra that installs it (pyproject.toml).
EXTRAS = {"shapely": "ingest", "h5py": "ingest", "pyproj": "ingest", "pyart": "ingest",
          "dask": "campaign", "distributed": "campaign", "pyarrow": "campaign", "jsbsim": "flight",
          "cartopy": "maps", "basemap_data": "maps", "xstatic": "maps"}


def _version() -> str:
    from wxavoid.pywrap.api import PACKAGE, __version__
    from wxavoid.spec.core.params import SPECS

    specs = ", ".join(f"{name} {spec.digest()}" for name, spec in sorted(SPECS.items()))
    return f"{PACKAGE} {__version__} (specs: {specs})"


def parser() -> argparse.ArgumentParser:
    """The `wxavoid` parser with every subcommand."""
    ap = argparse.ArgumentParser(prog="wxavoid", description="weather-avoidance planner")
    ap.add_argument("--version", action="version", version=_version())
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in SUBCOMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    a = parser().parse_args(argv)
    try:
        code = int(a.func(a))
        sys.stdout.flush()
    except ModuleNotFoundError as exc:      # an optional dependency of this subcommand is not installed
        extra = EXTRAS.get((exc.name or "").split(".")[0])
        if extra is None:
            raise
        from wxavoid.pywrap.cli.progress import print_error

        return print_error("missing_extra", f"wxavoid {a.cmd} needs {exc.name}: pip install 'wxavoid[{extra}]'")
    except BrokenPipeError:                 # `wxavoid ... | head`: the reader left; stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    return code


if __name__ == "__main__":
    sys.exit(main())
