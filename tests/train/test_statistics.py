"""The accuracy CIs of ``reproduce``: a two-stage bootstrap over seeds and test scenarios."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from edh_train.results import two_stage_bootstrap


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
