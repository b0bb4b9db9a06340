"""The bench's paired timing: every function timed in every round, ratios taken within a round."""

from __future__ import annotations

from studies.bench import paired_ratio, paired_times


def test_paired_times_times_every_function_in_every_round_in_turn() -> None:
    order: list[str] = []
    fns = {"a": lambda: order.append("a"), "b": lambda: order.append("b")}
    out = paired_times(fns, rounds=3, budget_s=1e-9)          # one call per batch
    assert sorted(out) == ["a", "b"]
    assert all(len(v) == 3 and all(t > 0.0 for t in v) for v in out.values())
    assert order == ["a", "b"] + ["a", "b"] * 3              # the sizing calls, then a, b per round


def test_paired_ratio_is_the_median_of_the_per_round_ratios() -> None:
    # per-round ratios 2, 10, 3: median 3 (the ratio of the medians would be 4 / 1 = 4)
    text = paired_ratio([2.0, 10.0, 6.0], [1.0, 1.0, 2.0])
    assert text.split("x")[0].strip() == "3.00"
    assert "(rounds 2.00–10.00)" in text
