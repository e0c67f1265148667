"""The statistics of a reproduction: intervals that stay inside [0, 1] and are never degenerate at
its ends, and paired comparisons of conditions that share seeds and test scenarios.

Each function takes bool [seeds, scenarios] correctness (one row per seed, the test scenarios in
the dataset's order); scipy provides the exact tests (issue 23, item 5).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

BOOTSTRAP = 2000
"""Replicates of the two-stage bootstrap behind every accuracy CI."""


def two_stage_bootstrap(
    correct: np.ndarray, replicates: int = BOOTSTRAP, seed: int = 0
) -> list[float] | None:
    """95% percentile CI of mean accuracy from bool [seeds, scenarios] correctness.

    Each replicate resamples the seeds, then the test scenarios (the same draw for every seed,
    since the seeds share them), with replacement: a two-stage bootstrap over both sources of
    variation (Davison and Hinkley 1997, Bootstrap Methods, sec. 3.8). Accuracies lie in [0, 1],
    so the interval does too. None for fewer than 2 seeds.
    """
    s, n = correct.shape
    if s < 2 or n == 0:
        return None
    rng = np.random.default_rng(seed)
    seeds = rng.integers(0, s, (replicates, s))
    scenarios = rng.integers(0, n, (replicates, n))
    values = correct.astype(np.float64)
    stats = np.array([values[seeds[b]][:, scenarios[b]].mean() for b in range(replicates)])
    low, high = np.quantile(stats, [0.025, 0.975])
    return [round(float(low), 6), round(float(high), 6)]


def bits(text: str) -> list[bool]:
    return [c == "1" for c in text]


def exact_interval(correct: int, n: int) -> list[float]:
    """The Clopper-Pearson 95% interval of ``correct`` of ``n`` (scipy's exact binomial CI):
    never degenerate at 0 or 1 (40 of 40 gives 0.912 to 1)."""
    from scipy.stats import binomtest

    ci = binomtest(correct, n).proportion_ci(confidence_level=0.95, method="exact")
    return [round(float(ci.low), 6), round(float(ci.high), 6)]


def accuracy_interval(correct: np.ndarray) -> list[float] | None:
    """The 95% CI of a condition's mean accuracy from bool [seeds, scenarios]: the two-stage
    bootstrap, widened to hold the exact binomial interval of that mean on the n scenarios the
    seeds share (the scenarios are the sample; a bootstrap of 40/40 in every seed would say
    1.000 to 1.000). One seed: the exact interval alone."""
    n = correct.shape[1]
    if n == 0:
        return None
    exact = exact_interval(round(float(correct.mean()) * n), n)
    boot = two_stage_bootstrap(correct)
    if boot is None:
        return exact
    return [min(boot[0], exact[0]), max(boot[1], exact[1])]


def paired_comparison(a: np.ndarray, b: np.ndarray, seed: int = 0) -> dict[str, Any]:
    """Condition A against B on the same seeds and test scenarios, bool [seeds, scenarios] each
    (B's first seeds where A has fewer): the difference of mean accuracy with a paired two-stage
    bootstrap 95% CI (each replicate draws one set of seeds and scenarios for both), and per seed
    the exact McNemar test, the two-sided binomial test of the discordant scenarios (McNemar
    1947; scipy's binomtest)."""
    from scipy.stats import binomtest

    s, n = a.shape
    b = b[:s]
    diff = round(float(a.mean() - b.mean()), 6)
    rng = np.random.default_rng(seed)
    ci = None
    if s >= 2:
        seeds = rng.integers(0, s, (BOOTSTRAP, s))
        scenarios = rng.integers(0, n, (BOOTSTRAP, n))
        delta = a.astype(np.float64) - b.astype(np.float64)
        stats = np.array([delta[seeds[k]][:, scenarios[k]].mean() for k in range(BOOTSTRAP)])
        low, high = np.quantile(stats, [0.025, 0.975])
        ci = [round(float(low), 6), round(float(high), 6)]
    mcnemar = []
    for k in range(s):
        only_a, only_b = int((a[k] & ~b[k]).sum()), int((~a[k] & b[k]).sum())
        p = 1.0 if only_a + only_b == 0 else float(binomtest(only_a, only_a + only_b).pvalue)
        mcnemar.append({"only_a": only_a, "only_b": only_b, "p": round(p, 6)})
    return {"difference": diff, "ci95": ci, "mcnemar": mcnemar}


def test_matrix(runs: list[Path]) -> np.ndarray:
    """bool [seeds, scenarios]: each run's final test correctness."""
    return np.array(
        [bits(json.loads((r / "result.json").read_text())["test_correct"]) for r in runs]
    )
