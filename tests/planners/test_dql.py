"""DQL (thesis §3.5): the environment's state and rewards, the numpy Q
network's gradients, seeded reproducibility, and the shipped policy."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from wxavoid.spec import WxaError
from wxavoid.spec.planners import dql
from wxavoid.spec.core.astar import astar, successors, weather_on_move, in_radar_shadow
from wxavoid.spec.planners.dql_env import ACTIONS, AGENT, R_OFF_GRID, R_TARGET, R_WEATHER, TARGET, WEATHER, GridEnv
from wxavoid.spec.core.params import SPECS
from wxavoid.spec.planners.registry import plan as plan_with
from wxavoid.spec.core.problem import prepare
from wxavoid.spec.core.scenario import parse_scenario
from tests.support.strategies import scenarios

SPEC = SPECS["default"]
DEEP = os.environ.get("HYPOTHESIS_PROFILE") == "deep"
D_CORR = 18520.0
legs = scenarios(SPEC, max_cells=5, max_length_m=12 * D_CORR)


def _problem(doc):
    try:
        return prepare(parse_scenario(doc, SPEC), SPEC)
    except WxaError:
        return None


# ------------------------------------------------------------ environment

@given(legs, st.lists(st.integers(0, 2), min_size=1, max_size=70), st.integers(1, 5))
def test_state_and_rewards_follow_the_thesis(doc, actions, n_cols):
    p = _problem(doc)
    assume(p is not None)
    env = GridEnv(p, n_cols)
    obs, _ = env.reset()
    length = (p.n - 1) * p.d
    for a in actions:
        assert obs.shape == (n_cols * p.n,)
        grid = obs.reshape(n_cols, p.n)
        assert set(np.unique(obs)) <= {0.0, 1.0, 2.0, 3.0}
        assert grid[0, env.row] == AGENT and np.count_nonzero(obs == AGENT) == 1
        for k in range(n_cols):                                    # column k ahead, as A* sees it
            col = env.col + k
            for row in range(p.n):
                if col >= p.n or (k == 0 and row == env.row):
                    continue
                want = TARGET if (col, row) == (p.n - 1, p.mid) else env.occ[col, row]
                assert grid[k, row] == want
        col, row, dr = env.col, env.row, ACTIONS[a]
        obs, r, done, truncated, info = env.step(a)
        assert not truncated
        if dr not in (successors(p, col, row) if col < p.n - 1 else []):
            assert r == R_OFF_GRID and done
            break
        bx, by = p.node_xy(col + 1, row + dr)
        wx = weather_on_move(p, col, row, dr) or in_radar_shadow(p, bx, by)
        if (col + 1, row + dr) == (p.n - 1, p.mid):
            assert r == R_TARGET + (R_WEATHER if wx else 0.0) and done
            break
        if wx:
            assert r == R_WEATHER
        else:
            want = -10.0 * (math.hypot(bx, by - length) + p.params.zeta_c * abs(bx)) / length
            assert math.isclose(r, want, rel_tol=1e-12)
        assert not done


def test_weather_map_marks_nodes_in_cells_for_their_column():
    L = 6 * D_CORR
    sq = lambda cx, cy, h: {"x": [cx - h, cx + h, cx + h, cx - h], "y": [cy - h, cy - h, cy + h, cy + h]}
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, L],
           "forecasts": [[sq(0.0, 2 * D_CORR, 0.3 * D_CORR)], [sq(D_CORR, 2 * D_CORR, 0.3 * D_CORR)]]}
    p = _problem(doc)
    env = GridEnv(p)
    assert env.occ[1].sum() == 0                                   # column 1: set 1, no node inside
    assert env.occ[2, p.mid + 1] == WEATHER and env.occ[2].sum() == 1   # column 2: set 2 at x = +d


# ------------------------------------------------------------ network and training

@settings(max_examples=300 if DEEP else 30)
@given(st.integers(0, 2**32 - 1))
def test_backprop_matches_finite_differences(seed):
    rng = np.random.default_rng(seed)
    net = dql.QNetwork((5, 4, 3, 3), rng)
    net.W = [w.astype(np.float64) for w in net.W]           # float64 for the difference quotient
    net.b = [b.astype(np.float64) for b in net.b]
    s, a, y = rng.normal(size=(6, 5)), rng.integers(3, size=6), rng.normal(size=6)
    loss, _, grads = net.gradients(s, a, y)
    params = net.W + net.b
    h = 1e-6
    for p, g in zip(params, grads):
        idx = tuple(int(rng.integers(k)) for k in p.shape)
        p[idx] += h
        up = net.gradients(s, a, y)[0]
        p[idx] -= 2 * h
        down = net.gradients(s, a, y)[0]
        p[idx] += h
        assert math.isclose(g[idx], (up - down) / (2 * h), rel_tol=1e-4, abs_tol=1e-8)
    e0 = loss
    for _ in range(200):
        net.train_batch(s, a, y)
    assert net.gradients(s, a, y)[0] < 0.99 * e0             # the Adam steps descend the batch error


def test_seeded_training_is_reproducible_and_seed_dependent():
    cfg = dql.DqlConfig(hidden=(16, 8), iterations=40, seed=3, log_every=20)
    (p1, l1), (p2, l2) = dql.train(cfg), dql.train(cfg)
    for w1, w2 in zip(p1.net.W + p1.net.b, p2.net.W + p2.net.b):
        assert np.array_equal(w1, w2)
    assert l1.mean_reward == l2.mean_reward and l1.episode_reward == l2.episode_reward
    p3, _ = dql.train(dql.DqlConfig(hidden=(16, 8), iterations=40, seed=4, log_every=20))
    assert not np.array_equal(p1.net.W[0], p3.net.W[0])


def test_policy_round_trips_through_npz(tmp_path):
    pol, _ = dql.train(dql.DqlConfig(hidden=(8,), iterations=5, seed=1))
    pol.save(tmp_path / "p.npz")
    back = dql.Policy.load(tmp_path / "p.npz")
    assert back.config == pol.config
    obs = np.arange(28, dtype=float) % 4
    assert np.array_equal(back.q(obs), pol.q(obs))


# ------------------------------------------------------------ the shipped policy

def test_shipped_policy_is_for_the_default_grid_and_beats_a_random_agent():
    pol = dql.load_policy()
    assert (pol.config.n, pol.config.n_cols) == (7, 4)
    ev = dql.evaluate(pol, 200, seed=424242)
    base = dql.random_policy_evaluation(7, 200, 424242)
    assert ev.eligible == base.eligible > 150
    assert ev.success_rate > base.success_rate + 0.2
    assert ev.success_rate >= 0.9


@settings(max_examples=400 if DEEP else 40)
@given(st.integers(0, 2**32 - 1))
def test_planner_entry_always_reaches_the_target(seed):
    doc = dql.random_scenario(np.random.default_rng(seed))
    res = plan_with(doc, "dql", SPEC)
    p = _problem(doc)
    nodes = [tuple(n) for n in res["path_nodes"]]
    assert nodes[0] == (p.col0, p.row0) and nodes[-1] == (p.n - 1, p.mid)
    assert all(c2 == c + 1 and abs(r2 - r) <= 1 for (c, r), (c2, r2) in zip(nodes, nodes[1:]))
    assert res["cost"] >= astar(p).cost * (1 - 1e-12)


def test_the_thesis_policy_refuses_other_grid_sizes_by_name():
    doc = {"frame": "local_m", "source": [0.0, 0.0], "target": [0.0, 20 * D_CORR], "forecasts": [[]]}
    with pytest.raises(WxaError) as exc:
        dql.rollout(dql.load_policy(), _problem(doc))
    assert exc.value.code == "unsupported" and exc.value.field == "grid.n"


@pytest.mark.parametrize("n", [7, 21, 65])
def test_the_local_policy_plans_any_grid_the_spec_allows(n):
    """One egocentric policy (shipped) plans n = 7, 21 (§4.11) and 65; the registry uses it off 7x7."""
    rng = np.random.default_rng(n)
    for _ in range(3):
        doc = dql.random_scenario(rng, n, cells=2)
        p = _problem(doc)
        res = dql.plan_problem(p, policy=dql.load_policy(str(dql.LOCAL_POLICY)))
        nodes = [tuple(x) for x in res["path_nodes"]]
        assert nodes[0] == (p.col0, p.row0) and nodes[-1] == (p.n - 1, p.mid) and len(nodes) == n
    if n != 7:
        assert plan_with(doc, "dql", SPEC)["path_nodes"] == res["path_nodes"]


def test_local_training_is_reproducible_and_plans_other_sides():
    cfg = dql.DqlConfig(obs="local", n_train=(7, 11), hidden=(16,), iterations=25, seed=4, max_cells=2)
    (p1, l1), (p2, l2) = dql.train(cfg), dql.train(cfg)
    assert l1.batch_error == l2.batch_error and l1.mean_reward == l2.mean_reward
    assert all(np.array_equal(a, b) for a, b in zip(p1.net.W, p2.net.W))
    doc = dql.random_scenario(np.random.default_rng(1), 15)
    assert dql.rollout(p1, _problem(doc)).nodes[-1] == (14, 7)


@pytest.mark.deep
@pytest.mark.skipif(not DEEP, reason="the §4.12 reproduction trains for minutes: HYPOTHESIS_PROFILE=deep")
def test_section_4_12_training_turns_the_reward_positive():
    """28 x 1000 x 500 x 3, 3000 iterations: the mean reward per move ends positive
    and the agent avoids weather on held-out scenarios wherever A* can."""
    from wxavoid.pywrap.cli.planners import turned_positive

    policy, log = dql.train(dql.DqlConfig())
    assert turned_positive(log.mean_reward) is not None
    assert sum(log.mean_reward[-10:]) > 0.0 > sum(log.mean_reward[:10])
    assert log.batch_error[-1] < log.batch_error[0]
    assert dql.evaluate(policy, 500).success_rate >= 0.95


@pytest.mark.deep
@pytest.mark.skipif(not DEEP, reason="retrains the shipped local policy (about a minute): HYPOTHESIS_PROFILE=deep")
def test_the_shipped_local_policy_is_train_of_local_config():
    policy, _ = dql.train(dql.LOCAL_CONFIG)
    shipped = dql.Policy.load(dql.LOCAL_POLICY)
    assert all(np.array_equal(a, b) for a, b in zip(policy.net.W, shipped.net.W))
