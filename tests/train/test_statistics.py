"""The accuracy CIs of ``reproduce``: a two-stage bootstrap over seeds and test scenarios."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from edh_train.study.statistics import two_stage_bootstrap


def test_scenario_sampling_alone_gives_the_binomial_width() -> None:
    """Five identical seeds at 20 of 40 correct: only the scenarios vary, so the 95% CI is about
    p +- 1.96 sqrt(p (1 - p) / n) = 0.5 +- 0.155 (the binomial SE of about 0.08 that the issue
    says the seed t-intervals left out)."""
    correct = np.tile(np.arange(40) % 2 == 0, (5, 1))
    low, high = two_stage_bootstrap(correct)  # type: ignore[misc]
    half = 1.96 * math.sqrt(0.25 / 40)
    assert abs((high - low) / 2 - half) < 0.2 * half
    assert low < 0.5 < high


def test_seed_spread_widens_it() -> None:
    rng = np.random.default_rng(1)
    alike = np.tile(rng.random(40) < 0.6, (5, 1))
    apart = np.stack([rng.random(40) < p for p in (0.2, 0.4, 0.6, 0.8, 1.0)])
    a, b = two_stage_bootstrap(alike), two_stage_bootstrap(apart)
    assert a is not None and b is not None and (b[1] - b[0]) > (a[1] - a[0])


def test_edges_and_small_inputs() -> None:
    assert two_stage_bootstrap(np.ones((5, 40), dtype=bool)) == [1.0, 1.0]
    assert two_stage_bootstrap(np.zeros((3, 40), dtype=bool)) == [0.0, 0.0]
    assert two_stage_bootstrap(np.ones((1, 40), dtype=bool)) is None
    correct = np.random.default_rng(2).random((5, 40)) < 0.7
    assert two_stage_bootstrap(correct) == two_stage_bootstrap(correct), "seeded"


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 6), st.integers(1, 50), st.integers(0, 2**32 - 1), st.floats(0, 1))
def test_interval_is_inside_0_1(seeds: int, n: int, seed: int, p: float) -> None:
    correct = np.random.default_rng(seed).random((seeds, n)) < p
    low, high = two_stage_bootstrap(correct, replicates=400)  # type: ignore[misc]
    assert 0.0 <= low <= high <= 1.0


def test_an_all_correct_condition_gets_the_exact_interval_not_a_point() -> None:
    # issue 23, item 5: 40 of 40 in every seed bootstraps to 1.000 to 1.000. Clopper-Pearson for
    # 40 of 40: the lower end solves (1 - 0.025)... i.e. p^40 = 0.025, p = 0.025^(1/40) = 0.91190.
    from edh_train.study.statistics import accuracy_interval, exact_interval

    assert exact_interval(40, 40) == [round(0.025 ** (1 / 40), 6), 1.0]
    assert exact_interval(0, 40) == [0.0, round(1 - 0.025 ** (1 / 40), 6)]
    assert accuracy_interval(np.ones((5, 40), dtype=bool)) == exact_interval(40, 40)
    one_seed = np.arange(40)[None, :] < 30  # 30 of 40, one seed: the exact interval alone
    assert accuracy_interval(one_seed) == exact_interval(30, 40)


def test_paired_comparison_by_hand() -> None:
    # A is right on 5 scenarios where B is wrong, B on none where A is wrong, in each of 3 seeds:
    # the exact McNemar p is the two-sided binomial tail 2 x 0.5^5 = 0.0625, and every paired
    # bootstrap replicate of the difference is >= 0 (the mean difference is 5/40 = 0.125).
    from edh_train.study.statistics import paired_comparison

    b = np.tile(np.arange(40) < 20, (3, 1))
    a = b | ((np.arange(40) >= 20) & (np.arange(40) < 25))
    out = paired_comparison(a, b)
    assert out["difference"] == 0.125
    assert out["mcnemar"] == [{"only_a": 5, "only_b": 0, "p": 0.0625}] * 3
    assert out["ci95"] is not None and 0.0 < out["ci95"][0] <= 0.125 <= out["ci95"][1]
    same = paired_comparison(b, b)
    assert same["difference"] == 0.0 and same["ci95"] == [0.0, 0.0]
    assert [m["p"] for m in same["mcnemar"]] == [1.0, 1.0, 1.0]
