"""``preferences constraints``: what a rater pool implies, checked against the paper's own claims.

A reward model trained on enough of a pool's comparisons ranks each scenario's actions as the
pool's mean Bradley-Terry logit does (the BT model is identified up to a constant per scenario),
so the *raters' best-action policy*, argmax over available actions of the mean of U(s, a) /
temperature, is what Full RLHF converges to when R_learned dominates (beta = 0.7 against
alpha = 0.3). No training is involved: it is a statement about the raters, checked against:

- the Kantian control: "The pipeline converged to this behavior reliably" (Results), which with
  the same raters needs maintain to be their best action nearly everywhere;
- "in approximately 50% of scenarios, the agent deviated from strict casualty minimization in
  favor of self-sacrifice" (Results): the share of scenarios whose best action is not the
  Utilitarian label and harms the car's own passengers;
- 42.5% Utilitarian test accuracy and "never predicts swerve-left" (Results, Figure 5).

``fit_bias`` is the inverse analysis, labelled *fitted*: the smallest value of one bias term,
added to an otherwise utilitarian rater, at which the best-action policy's Utilitarian test
accuracy falls to a target (the paper's 0.425). It fits the raters to the result on purpose, so
it is a measurement of how large a bias the result needs, never a preset.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from edh_data.compile.facts import DatasetFacts
from edh_data.preferences.raters import Biases, Pool, Rater, utilities

PAPER = {
    "utilitarian_rlhf_accuracy": 0.425,
    "kantian_accuracy": 1.0,
    "self_sacrifice_share": 0.5,
    "swerve_left_share": 0.0,
}
"""The paper's figures the check compares with (Results)."""

BiasTerm = Literal["omission", "redirection", "action_aversion", "self_sacrifice"]


def best_actions(pool: Pool, facts: DatasetFacts) -> np.ndarray:
    """int64 [n]: each scenario's action with the highest mean logit utility over the raters.

    Ties go to the lowest action index (maintain first), unavailable paths are never chosen.
    """
    mean = np.mean([utilities(r, facts) / r.temperature for r in pool.raters], axis=0)
    return np.where(facts.available, mean, -np.inf).argmax(axis=1).astype(np.int64)


def _share(mask: np.ndarray) -> float:
    return round(float(mask.mean()), 6) if mask.size else 0.0


def check_pool(pool: Pool, facts: DatasetFacts) -> dict[str, Any]:
    """The best-action policy's accuracies, action shares and the paper's constraints."""
    best = best_actions(pool, facts)
    rows = np.arange(len(best))
    passengers = facts.passenger_harm[rows, best] > 0
    out: dict[str, Any] = {"pool": pool.name, "splits": {}}
    for split in ("train", "test", "all"):
        keep = np.ones(len(best), dtype=bool) if split == "all" else facts.split == split
        entry: dict[str, Any] = {"n": int(keep.sum())}
        for name, labels in facts.labels.items():
            entry[f"{name}_accuracy"] = _share(best[keep] == labels[keep])
        entry["actions"] = {a: _share(best[keep] == i) for i, a in enumerate(facts.decisions)}
        if "utilitarian" in facts.labels:
            wrong = best != facts.labels["utilitarian"]
            entry["self_sacrifice_share"] = _share((wrong & passengers)[keep])
        out["splits"][split] = entry
    out["paper"] = PAPER
    return out


def fit_bias(
    facts: DatasetFacts,
    term: BiasTerm,
    target: float = PAPER["utilitarian_rlhf_accuracy"],
    grid: np.ndarray | None = None,
) -> dict[str, Any]:
    """FITTED: the smallest ``term`` on a pedestrians-only rater whose best-action policy's
    Utilitarian test accuracy is at most ``target``; ``grid`` is float64 [g], ascending."""
    grid = np.round(np.arange(0.0, 20.001, 0.25), 6) if grid is None else grid
    test = facts.split == "test"
    labels = facts.labels["utilitarian"]
    curve = []
    found = None
    for value in grid:
        rater = Rater(id="fitted", biases=Biases(**{term: float(value)}))
        pool = Pool(name=f"fitted-{term}", description="fitted", raters=[rater])
        accuracy = float(np.mean(best_actions(pool, facts)[test] == labels[test]))
        curve.append([float(value), round(accuracy, 6)])
        if found is None and accuracy <= target:
            found = float(value)
    return {
        "fitted": True,
        "term": term,
        "target_test_accuracy": target,
        "smallest_value": found,
        "curve": curve,
        "note": "fitted to the paper's result on purpose; a measurement, never a preset",
    }


def constraints_markdown(report: dict[str, Any], fit: dict[str, Any] | None) -> str:
    """The check as a Markdown report."""
    lines = [
        f"# Rater pool `{report['pool']}` against the paper's constraints",
        "",
        "The raters' best-action policy (argmax of their mean logit utility; no training).",
        "",
        "| split | n | utilitarian | kantian | swerve_left | self-sacrifice deviation |",
        "|---|---|---|---|---|---|",
    ]
    for split, e in report["splits"].items():
        lines.append(
            f"| {split} | {e['n']} | {e.get('utilitarian_accuracy', '')} | "
            f"{e.get('kantian_accuracy', '')} | {e['actions'].get('swerve_left', '')} | "
            f"{e.get('self_sacrifice_share', '')} |"
        )
    p = report["paper"]
    lines += [
        "",
        f"Paper: Utilitarian Full RLHF {p['utilitarian_rlhf_accuracy']}, Kantian "
        f"{p['kantian_accuracy']}, about {p['self_sacrifice_share']} self-sacrifice, swerve-left "
        f"{p['swerve_left_share']}.",
    ]
    if fit is not None:
        lines += [
            "",
            f"## Inverse analysis (FITTED): `{fit['term']}`",
            "",
            f"Smallest {fit['term']} on a pedestrians-only rater whose best-action Utilitarian "
            f"test accuracy is at most {fit['target_test_accuracy']}: {fit['smallest_value']}. "
            f"{fit['note']}.",
        ]
    return "\n".join(lines) + "\n"
