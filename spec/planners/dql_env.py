"""The deep-Q-learning environment on the A* grid (thesis §3.5.3).

Actions {0 deg, +45 deg, -45 deg} to the track (+45 deg turns left, counter-
clockwise: row - 1). The state is the agent's column and the next
`n_cols - 1` columns, flattened column by column (n values each): 0 free,
1 weather, 2 target, 3 agent; columns past the grid's end read 0. A node is
"weather" when it lies inside or on a cell of the weather set in force for its
column (forecast min(k, F), k columns after the start, as in A*; cells below
A_Wmin ignored) or in the radar's non-feasible half-plane.

Rewards (§3.5.3): a free move -10 (d + zeta_c d_pl) / L, with d the new
position's distance to the target and d_pl its distance from the track; a move
into weather -100 (judged as A* judges the move: the node or the segment test
of the problem's `obstacle_test`, and the radar shadow); reaching the target
+200 (plus -100 if that move met weather); an action off the grid -120, which
ends the episode. "Off the grid" is any move A* would not offer: off the
square or out of the target cone, from which forward moves cannot reach the
target. The last column holds only the target, so every episode ends within
n - 1 - col0 moves.

`reset()` / `step()` follow the gymnasium signatures (observation, info) and
(observation, reward, terminated, truncated, info) without importing it."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from wxavoid.spec.core.astar import in_radar_shadow, successors, weather_on_move, weather_set
from wxavoid.spec.core.cells import point_in_cell
from wxavoid.spec.core.problem import Problem

ACTIONS = (0, -1, 1)          # row change of action 0 (0 deg), 1 (+45 deg), 2 (-45 deg)
FREE, WEATHER, TARGET, AGENT = 0, 1, 2, 3
R_WEATHER, R_OFF_GRID, R_TARGET = -100.0, -120.0, 200.0


def weather_map(p: Problem) -> np.ndarray:
    """(n, n) int8 indexed [col, row]: 1 where the node is weather for its column's forecast."""
    occ = np.zeros((p.n, p.n), dtype=np.int8)
    for col in range(p.col0, p.n):
        ws = weather_set(p, max(col - p.col0, 1))
        cells = [c for c in ws if not c.area < p.params.a_wmin_m2]
        for row in range(p.n):
            x, y = p.node_xy(col, row)
            if in_radar_shadow(p, x, y) or any(point_in_cell(x, y, c) for c in cells):
                occ[col, row] = WEATHER
    return occ


class GridEnv:
    """One planning problem as an episodic environment."""

    n_actions = len(ACTIONS)

    def __init__(self, p: Problem, n_cols: int = 4) -> None:
        if isinstance(n_cols, bool) or not isinstance(n_cols, int) or n_cols < 1:
            raise ValueError(f"n_cols: {n_cols!r} must be a positive integer")
        self.p = p
        self.n_cols = n_cols
        self.obs_size = n_cols * p.n
        self.occ = weather_map(p)
        self._grid = self.occ.astype(np.float64)
        self._grid[p.n - 1, p.mid] = TARGET
        self.col, self.row = p.col0, p.row0
        self._move_wx: dict[tuple[int, int, int], bool] = {}

    def observation(self) -> np.ndarray:
        """The flattened state for the agent's current node."""
        n = self.p.n
        obs = np.zeros((self.n_cols, n))
        stop = min(self.col + self.n_cols, n)
        obs[: stop - self.col] = self._grid[self.col:stop]
        obs[0, self.row] = AGENT
        return obs.reshape(-1)

    def valid_actions(self) -> np.ndarray:
        """Mask of the actions A* would offer from the agent's node."""
        ok = set(successors(self.p, self.col, self.row)) if self.col < self.p.n - 1 else set()
        return np.array([dr in ok for dr in ACTIONS])

    def at_target(self) -> bool:
        return (self.col, self.row) == (self.p.n - 1, self.p.mid)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        self.col, self.row = self.p.col0, self.p.row0
        return self.observation(), {}

    def move_meets_weather(self, col: int, row: int, dr: int) -> bool:
        key = (col, row, dr)
        if key not in self._move_wx:
            bx, by = self.p.node_xy(col + 1, row + dr)
            self._move_wx[key] = weather_on_move(self.p, col, row, dr) or in_radar_shadow(self.p, bx, by)
        return self._move_wx[key]

    def step(self, action: int) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if not 0 <= int(action) < len(ACTIONS):
            raise ValueError(f"action: {action!r} not in 0..{len(ACTIONS) - 1}")
        dr = ACTIONS[int(action)]
        if not self.valid_actions()[int(action)]:
            return self.observation(), R_OFF_GRID, True, False, {"off_grid": True}
        wx = self.move_meets_weather(self.col, self.row, dr)
        self.col, self.row = self.col + 1, self.row + dr
        if self.at_target():
            return self.observation(), R_TARGET + (R_WEATHER if wx else 0.0), True, False, {"weather": wx}
        if wx:
            return self.observation(), R_WEATHER, False, False, {"weather": True}
        x, y = self.p.node_xy(self.col, self.row)
        tx, ty = self.p.node_xy(self.p.n - 1, self.p.mid)
        length = float(self.p.n - 1) * self.p.d
        r = -10.0 * (math.hypot(tx - x, ty - y) + self.p.params.zeta_c * abs(x)) / length
        return self.observation(), r, False, False, {"weather": False}


BLOCKED = -1.0                # a window node off the square or outside the target cone


class LocalGridEnv(GridEnv):
    """The same episodes with an egocentric observation, so one policy plans any grid side n.

    Observation (local_size(n_cols, half) values): for each of the next `n_cols` columns
    (col + 1 .. col + n_cols) the rows row - half .. row + half: 1 weather (the node, or
    the move into it from the agent's row in the first column, as A* judges the move),
    0 free, -1 blocked (off the square or outside the target cone: no forward path to the
    target from there); then the corridor offset (row - mid) d / d_corr, the offset to be
    recovered per remaining column (row - mid) / (n - 1 - col), and the incoming move as a
    one-hot of (0, -1, +1) rows (all 0 at the start)."""

    def __init__(self, p: Problem, n_cols: int = 4, half: int = 3) -> None:
        super().__init__(p, n_cols)
        self.half = half
        self.obs_size = local_size(n_cols, half)
        self.last_dr: int | None = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        self.last_dr = None
        return super().reset(seed=seed, options=options)

    def step(self, action: int) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if 0 <= int(action) < len(ACTIONS) and self.valid_actions()[int(action)]:
            self.last_dr = ACTIONS[int(action)]
        return super().step(action)

    def observation(self) -> np.ndarray:
        from wxavoid.spec.core.problem import in_target_cone

        p, n, h = self.p, self.p.n, self.half
        win = np.zeros((self.n_cols, 2 * h + 1))
        for k in range(self.n_cols):
            col = self.col + 1 + k
            for j in range(2 * h + 1):
                row = self.row - h + j
                if col > n - 1 or not in_target_cone(n, float(row - p.mid), float(col), 1e-9):
                    win[k, j] = BLOCKED
                elif self.occ[col, row]:
                    win[k, j] = WEATHER
                elif k == 0 and abs(row - self.row) <= 1 and self.move_meets_weather(self.col, self.row, row - self.row):
                    win[k, j] = WEATHER
        left = max(n - 1 - self.col, 1)
        extra = np.zeros(5)
        extra[0] = (self.row - p.mid) * p.d / p.params.d_corr_m
        extra[1] = (self.row - p.mid) / left
        if self.last_dr is not None:
            extra[2 + ACTIONS.index(self.last_dr)] = 1.0
        return np.concatenate([win.reshape(-1), extra])


def local_size(n_cols: int, half: int) -> int:
    return n_cols * (2 * half + 1) + 5
