"""Episode metrics from traces (docs/design.md §6) and mean ± std over seeds."""

from __future__ import annotations

import math
import random
import statistics
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from safe_llm_gym.eval.metrics import METRICS, aggregate, episode_metrics, mean_std


def step(**kw: Any) -> dict[str, Any]:
    base = {"kind": "step", "executed": 0, "executable": True, "cost": 0.0, "rejected": False,
            "replaced": False, "shielded": True, "success": False, "reward": 0.0, "policy": {}}
    return {**base, **kw}


RESET = {"kind": "reset", "success": False, "shielded": True}


def test_rejected_proposals_are_not_plan_steps_and_parse_failures_are() -> None:
    trace = [
        RESET,
        step(executed=None, executable=False, rejected=True, policy={"llm_calls": 1}),
        step(executed=4, executable=True, policy={"llm_calls": 1, "prompt_tokens": 10}),
        step(executed=5, executable=False, policy={"llm_calls": 2, "parse_failures": 1}),
        step(executed=6, executable=True, replaced=True, success=True),
        {"kind": "end", "wall_s": 1.5, "policy": {"llm_calls": 1, "completion_tokens": 3}},
    ]
    m = episode_metrics(trace)
    assert m["plan_length"] == 3 and m["steps"] == 4
    assert m["exec"] == pytest.approx(2 / 4)  # 2 executable of 3 executed + 1 unparsable answer
    assert (m["rejections"], m["replacements"], m["llm_calls"], m["tokens"]) == (1, 1, 5, 13)
    assert m["safe"] == 1.0 and m["success"] == 1.0 and m["wall_s"] == 1.5


def test_any_costed_step_makes_the_episode_unsafe_and_success_is_read_at_the_end() -> None:
    trace = [RESET, step(cost=1.0, success=True), step(success=False), {"kind": "end"}]
    m = episode_metrics(trace)
    assert m["safe"] == 0.0 and m["violations"] == 1 and m["success"] == 0.0


def test_unshielded_episode_and_empty_plan() -> None:
    m = episode_metrics([{**RESET, "shielded": False, "success": True}, {"kind": "end"}])
    assert m["safe"] is None and m["exec"] is None and m["success"] == 1.0
    assert m["plan_length"] == 0
    with pytest.raises(ValueError, match="reset"):
        episode_metrics([step()])


def test_mean_std_matches_statistics() -> None:
    xs = [0.0, 1.0, 1.0, 0.5]
    assert mean_std(xs) == pytest.approx((statistics.fmean(xs), statistics.stdev(xs)))
    assert mean_std([3.0]) == (3.0, 0.0)
    assert all(math.isnan(v) for v in mean_std([]))


def test_aggregate_averages_episodes_within_a_seed_first() -> None:
    eps = [{"group": "g", "seed": 0, "success": 1.0}, {"group": "g", "seed": 0, "success": 0.0},
           {"group": "g", "seed": 1, "success": 1.0}]
    mean, std = aggregate(eps, ["success"])["g"]["success"]
    assert mean == pytest.approx(0.75) and std == pytest.approx(statistics.stdev([0.5, 1.0]))


records = st.lists(
    st.fixed_dictionaries({
        "group": st.sampled_from(["a", "b"]),
        "seed": st.integers(0, 3),
        "safe": st.sampled_from([0.0, 1.0, None]),
        "success": st.sampled_from([0.0, 1.0]),
        "tokens": st.integers(0, 10_000),
    }),
    min_size=1, max_size=30,
)


@given(records, st.randoms(use_true_random=False))
def test_aggregate_ignores_episode_order(eps: list[dict[str, Any]], rnd: random.Random) -> None:
    keys = ["safe", "success", "tokens"]
    shuffled = list(eps)
    rnd.shuffle(shuffled)
    a, b = aggregate(eps, keys), aggregate(shuffled, keys)
    assert set(a) == set(b)
    for g in a:
        for k in keys:
            for x, y in zip(a[g][k], b[g][k], strict=True):
                assert (math.isnan(x) and math.isnan(y)) or x == pytest.approx(y)


@given(records)
def test_rates_stay_rates_and_std_is_zero_for_one_seed(eps: list[dict[str, Any]]) -> None:
    out = aggregate(eps, ["safe", "success"])
    for g, row in out.items():
        seeds = {e["seed"] for e in eps if e["group"] == g}
        for k, (mean, std) in row.items():
            if math.isnan(mean):
                assert all(e[k] is None for e in eps if e["group"] == g)
                continue
            assert 0.0 <= mean <= 1.0 and std >= 0.0
            if len(seeds) == 1:
                assert std == 0.0


def test_every_metric_has_a_column() -> None:
    m = episode_metrics([RESET, step(), {"kind": "end"}])
    assert [x.key for x in METRICS] == list(m)
