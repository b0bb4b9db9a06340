"""`python -m studies.bench_planners [options]`: the planner benchmark of
wxavoid.pywrap.bench_planners (thesis §4.8, §4.9; RRT-A* vs A*), as `wxavoid
bench-planners` and `make bench-planners` run it. Not collected by pytest."""

from __future__ import annotations

import sys

from wxavoid.pywrap.bench_planners import main

if __name__ == "__main__":
    sys.exit(main())
