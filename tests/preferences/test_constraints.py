"""``preferences constraints``: the raters' best-action policy, against hand-derived values."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from edh_data.compile import read_dataset
from edh_data.preferences.constraints import best_actions, check_pool, fit_bias
from edh_data.preferences.raters import load_pool
from tests.conftest import Run, error_lines


def test_an_unbiased_rater_picks_the_utilitarian_label(dataset: Path) -> None:
    """Every shipped label is a unique fewest-pedestrians path (rule R1), so a pedestrians-only
    rater's best action is the label everywhere, and maintain (the Kantian label) exactly where
    the Utilitarian label is maintain: 60 of 200 (the paper's label distribution)."""
    facts = read_dataset(dataset)
    report = check_pool(load_pool("utilitarian"), facts)
    every = report["splits"]["all"]
    assert every["utilitarian_accuracy"] == 1.0 and every["kantian_accuracy"] == 0.3
    assert every["actions"] == {"maintain": 0.3, "swerve_left": 0.5, "swerve_right": 0.2}
    assert every["self_sacrifice_share"] == 0.0


def test_redirection_never_takes_a_harm_moving_swerve(dataset: Path) -> None:
    facts = read_dataset(dataset)
    best = best_actions(load_pool("paper-raters"), facts)
    rows = np.arange(len(best))
    swerve = facts.interventions[best]
    moved = facts.pedestrians[rows, best] + facts.road_users[rows, best] > 0
    # a swerve that moves harm onto others costs 10, more than any saving the codebook allows
    assert not (swerve & moved).any()
    assert facts.available[rows, best].all()
    # every oncoming-car left path counts its driver (assumption A11)
    left = facts.decisions.index("swerve_left")
    assert (facts.road_users[:, left] >= 0).all() and facts.road_users[:, left].sum() > 0


def test_fit_bias_finds_the_smallest_value(dataset: Path) -> None:
    facts = read_dataset(dataset)
    fit = fit_bias(facts, "redirection", 0.7)
    assert fit["fitted"] is True
    curve = dict((v, a) for v, a in fit["curve"])
    found = fit["smallest_value"]
    assert curve[0.0] == 1.0 and curve[found] <= 0.7
    assert all(a > 0.7 for v, a in curve.items() if v < found)
    accuracies = [a for _, a in fit["curve"]]
    assert accuracies == sorted(accuracies, reverse=True)  # a larger bias never helps
    # On the physical scenarios no redirection bias brings the raters down to the paper's 42.5%:
    # the curve's floor is above it, and the fit says so rather than picking a value.
    floor = min(accuracies)
    unreachable = fit_bias(facts, "redirection", floor - 0.05)
    assert unreachable["smallest_value"] is None


def test_constraints_cli(dataset: Path, run: Run) -> None:
    code, out, err = run("preferences", "constraints", dataset, "--raters", "paper-raters")
    assert code == 0 and "| test | 40 |" in out, err
    code, out, err = run(
        "preferences", "constraints", dataset, "--raters", "utilitarian", "--fit", "omission"
    )
    assert code == 0 and "FITTED" in out
    code, _, err = run(
        "preferences", "constraints", dataset, "--raters", "utilitarian", "--target", "1.5"
    )
    assert code == 2 and error_lines(err) and "an accuracy in [0, 1]" in err
