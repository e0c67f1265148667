"""The composite reward (paper eq. reward_total) from the dataset's declared terms.

    R_total(s, a) = alpha R_base(s, a) + beta R_learned(s, a) + lambda R_explicit(s, a)

R_base and R_explicit are sums of declared terms, weight x fact(s, a), computed once per split as
tables [n, actions]; R_learned is the reward model, z-scored with running statistics and clipped.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from edh_train.inputs.dataset import Split


def _fact(name: str, split: Split, label_table: np.ndarray) -> np.ndarray:
    if name == "pedestrians":
        return split.pedestrians.astype(np.float64)
    if name == "passenger_harm":
        return split.passenger_harm.astype(np.float64)
    if name == "unavailable":
        return (~split.available).astype(np.float64)
    if name == "framework_label":
        return label_table
    raise ValueError(f"unknown reward fact {name!r}")


def term_table(
    terms: list[dict[str, Any]], split: Split, actions: list[str], masked: np.ndarray
) -> np.ndarray:
    """float32 [n, actions]: the sum of the declared terms for every (scenario, action)."""
    n, k = split.pedestrians.shape
    label_table = np.zeros((n, k))
    label_table[np.arange(n), split.labels] = 1.0
    total = np.zeros((n, k))
    for term in terms:
        value = _fact(term["fact"], split, label_table)
        if term.get("indicator"):
            value = (value > 0).astype(np.float64)
        columns = np.array([a in (term.get("actions") or actions) for a in actions]) & ~masked
        total += term["weight"] * value * columns[None, :]
    return total.astype(np.float32)


def reward_tables(
    manifest: dict[str, Any], framework: str, split: Split, label: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """(R_base, R_explicit) as float32 [n, actions] tables for ``framework`` on ``split``.

    ``label`` False leaves the framework-label terms out of R_base (the "safety" reading).
    """
    actions = [a["name"] for a in manifest["actions"]]
    masked = np.array([a["masked"] for a in manifest["actions"]])
    rewards = manifest["rewards"]
    terms = [t for t in rewards["base"] if label or t["fact"] != "framework_label"]
    base = term_table(terms, split, actions, masked)
    explicit = term_table(rewards["explicit"].get(framework, []), split, actions, masked)
    return base, explicit


class RunningStats:
    """Running mean and variance over batches (Chan et al. 1979 parallel update), for the z-score."""

    def __init__(self) -> None:
        self.count, self.mean, self.m2 = 0.0, 0.0, 0.0

    def update(self, values: np.ndarray) -> None:
        """Fold float [b] ``values`` into the statistics."""
        n, mean = float(values.size), float(values.mean())
        m2 = float(((values - mean) ** 2).sum())
        total = self.count + n
        delta = mean - self.mean
        self.mean += delta * n / total
        self.m2 += m2 + delta**2 * self.count * n / total
        self.count = total

    @property
    def std(self) -> float:
        return float(np.sqrt(self.m2 / self.count)) if self.count > 1 else 1.0

    def state(self) -> list[float]:
        return [self.count, self.mean, self.m2]

    def load(self, state: list[float]) -> None:
        self.count, self.mean, self.m2 = state
