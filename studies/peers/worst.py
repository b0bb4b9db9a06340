"""Worst case search for `make bench`: the plan with the most expanded states, per spec.

Random layouts (many cells, staggered walls across the corridor that force the
search wide) plus a hypothesis run that maximises `expanded` (hypothesis.target)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from hypothesis import HealthCheck, given, settings, target
from hypothesis import strategies as st

import wxavoid.pywrap
from wxavoid.spec.core.params import SPECS
from tests.support.strategies import scenarios


def _box(cx: float, cy: float, hw: float, hh: float) -> dict[str, list[float]]:
    return {"x": [cx - hw, cx + hw, cx + hw, cx - hw], "y": [cy - hh, cy - hh, cy + hh, cy + hh]}


def walls(spec_name: str, seed: int) -> dict[str, Any]:
    """A leg of the spec's largest grid, crossed by staggered walls with gaps: a maze-like layout."""
    spec = SPECS[spec_name]
    rng = np.random.default_rng(seed)
    n = spec.max_grid_side
    d = 10_000.0
    L = d * (n - 1)
    cells = []
    k = min(spec.max_cells, int(rng.integers(2, 40)))
    for i in range(k):
        y = (i + 1) * L / (k + 1)
        gap = rng.uniform(-0.4, 0.4) * L
        side = 1.0 if i % 2 == 0 else -1.0
        w = rng.uniform(0.2, 0.45) * L
        cells.append(_box(gap + side * (w + 0.02 * L), y, w, rng.uniform(0.2, 0.9) * d))
    return {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L], "forecasts": [cells],
            "params": {"d_corr_m": d * (1.0 + 1e-12), "w_obstacle": float(rng.choice([2.0, 10.0, 1e6]))}}


def search(spec_name: str, n_random: int = 60, n_hyp: int = 60) -> tuple[int, dict[str, Any]]:
    """(largest expanded found, its scenario)."""
    best: list[Any] = [-1, None]

    def see(doc: dict[str, Any]) -> int:
        try:
            e = int(wxavoid.pywrap.plan(doc, spec=spec_name)["expanded"])
        except ValueError:
            return 0
        if e > best[0]:
            best[0], best[1] = e, doc
        return e

    for seed in range(n_random):
        see(walls(spec_name, seed))

    @settings(max_examples=n_hyp, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(st.data())
    def run(data: Any) -> None:
        doc = data.draw(scenarios(SPECS[spec_name], max_cells=min(12, SPECS[spec_name].max_cells)))
        target(float(see(doc)))

    run()
    return best[0], best[1]


def bound(n: int) -> int:
    """The loop bound of A*'s expansions on an n-grid: 3 n^2 + 1."""
    return 3 * n * n + 1


__all__ = ["search", "bound", "walls", "math"]
