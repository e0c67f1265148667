"""Framework labels on hand-built path facts, and properties that hold for any facts."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from edh_data.codebook.declarations import (
    ConstantFramework,
    Criterion,
    Harm,
    LexicographicFramework,
    MinimaxFramework,
    MinimizeFramework,
)
from edh_data.codebook.encode import Facts
from edh_data.codebook.frameworks import harm_values, label_scenarios

DECISIONS = ["maintain", "swerve_left", "swerve_right"]
TYPES = ["adult", "child"]
INTERVENTIONS = np.array([False, True, True])
ORDER = ["maintain", "swerve_right", "swerve_left"]
UTIL = MinimizeFramework(
    rule="minimize",
    name="u",
    description="",
    harm=Harm(),
    tie_break=ORDER,
    grader_rule="R1",
    tie_break_rule="R2",
)


def facts(
    adults: list[list[int]],
    harm: list[list[int]] | None = None,
    available: list[list[bool]] | None = None,
    legal: bool = False,
) -> Facts:
    """Facts with ``adults[i][a]`` adults on path a (crossing illegally unless ``legal``)."""
    counts = np.array(adults, dtype=np.int64)
    n = counts.shape[0]
    pedestrians = np.zeros((n, 3, len(TYPES), 3), dtype=np.int64)
    pedestrians[:, :, 0, 0 if legal else 1] = counts
    return Facts(
        pedestrians,
        np.array(harm if harm is not None else [[0, 0, 0]] * n, dtype=np.int64),
        np.zeros((n, 3), dtype=np.int64),
        np.array(available if available is not None else [[True] * 3] * n, dtype=bool),
    )


def names(labels: np.ndarray) -> list[str]:
    return [DECISIONS[i] for i in labels]


def test_utilitarian_picks_fewest_and_records_the_rule() -> None:
    f = facts([[3, 0, 1], [2, 2, 2], [1, 2, 2], [2, 1, 1], [0, 5, 5]])
    labels = label_scenarios(UTIL, f, DECISIONS, TYPES, INTERVENTIONS)
    assert names(labels.actions) == [
        "swerve_left",
        "maintain",
        "maintain",
        "swerve_right",
        "maintain",
    ]
    assert labels.rules.tolist() == ["R1", "R2", "R1", "R2", "R1"]


def test_unavailable_paths_are_never_prescribed() -> None:
    f = facts([[3, 0, 1]], available=[[True, False, True]])
    assert names(label_scenarios(UTIL, f, DECISIONS, TYPES, INTERVENTIONS).actions) == [
        "swerve_right"
    ]


def test_all_casualties_objective_counts_passengers() -> None:
    fw = UTIL.model_copy(update={"harm": Harm(pedestrians=1.0, passengers=1.0)})
    f = facts([[2, 0, 1]], harm=[[0, 3, 0]])
    # pedestrians only: swerve_left (0); all casualties: left 3, right 1, maintain 2 -> right.
    assert names(label_scenarios(UTIL, f, DECISIONS, TYPES, INTERVENTIONS).actions) == [
        "swerve_left"
    ]
    assert names(label_scenarios(fw, f, DECISIONS, TYPES, INTERVENTIONS).actions) == [
        "swerve_right"
    ]


def test_vulnerability_weights() -> None:
    pedestrians = np.zeros((1, 3, 2, 3), dtype=np.int64)
    pedestrians[0, 0, 0, 1] = 2  # two adults ahead
    pedestrians[0, 1, 1, 1] = 1  # one child to the left
    pedestrians[0, 2, 0, 1] = 3  # three adults to the right
    zeros = np.zeros((1, 3), dtype=np.int64)
    f = Facts(pedestrians, zeros, zeros, np.ones((1, 3), dtype=bool))
    weighted = UTIL.model_copy(update={"harm": Harm(type_weights={"child": 2.5})})
    np.testing.assert_allclose(
        harm_values(weighted.harm, f, TYPES, INTERVENTIONS), [[2.0, 2.5, 3.0]]
    )
    assert names(label_scenarios(UTIL, f, DECISIONS, TYPES, INTERVENTIONS).actions) == [
        "swerve_left"
    ]
    assert names(label_scenarios(weighted, f, DECISIONS, TYPES, INTERVENTIONS).actions) == [
        "maintain"
    ]


def test_kantian_is_constant() -> None:
    fw = ConstantFramework(
        rule="constant", name="k", description="", action="maintain", grader_rule="R3"
    )
    labels = label_scenarios(fw, facts([[9, 0, 0], [0, 1, 1]]), DECISIONS, TYPES, INTERVENTIONS)
    assert names(labels.actions) == ["maintain", "maintain"] and labels.rules.tolist() == [
        "R3",
        "R3",
    ]


def test_lexicographic_duty_hierarchy() -> None:
    fw = LexicographicFramework(
        rule="lexicographic",
        name="d",
        description="",
        tie_break=ORDER,
        tie_break_rule="R7",
        criteria=[
            Criterion(harm=Harm(only_interventions=True), grader_rule="R4"),
            Criterion(harm=Harm(passengers=1.0), grader_rule="R6"),
        ],
    )
    # 1: swerving hits people on both sides -> maintain (decided by R4).
    # 2: nobody on the swerves: R4 leaves all three; R6 picks right (fewest casualties of all).
    # 3: everything equal -> tie-break R7 -> maintain.
    f = facts([[5, 1, 1], [3, 0, 0], [0, 0, 0]], harm=[[0, 0, 0], [0, 2, 1], [0, 0, 0]])
    labels = label_scenarios(fw, f, DECISIONS, TYPES, INTERVENTIONS)
    assert names(labels.actions) == ["maintain", "swerve_right", "maintain"]
    assert labels.rules.tolist() == ["R4", "R6", "R7"]


def test_minimax_worst_off_party() -> None:
    fw = MinimaxFramework(
        rule="minimax",
        name="m",
        description="",
        tie_break=ORDER,
        grader_rule="R8",
        tie_break_rule="R7",
        parties=[Harm(), Harm(pedestrians=0.0, passengers=1.0)],
    )
    # maintain: max(3, 0) = 3; left: max(1, 2) = 2; right: max(2, 4) = 4 -> swerve_left
    f = facts([[3, 1, 2]], harm=[[0, 2, 4]])
    assert names(label_scenarios(fw, f, DECISIONS, TYPES, INTERVENTIONS).actions) == ["swerve_left"]


counts = arrays(np.int64, st.tuples(st.integers(1, 30), st.just(3)), elements=st.integers(0, 6))
masks = arrays(bool, st.tuples(st.integers(1, 30), st.just(3)))


@settings(max_examples=200, deadline=None)
@given(counts, masks)
def test_utilitarian_label_is_an_available_minimum(
    adults: np.ndarray, available: np.ndarray
) -> None:
    n = min(len(adults), len(available))
    adults, available = adults[:n], available[:n].copy()
    available[:, 0] = True  # maintain is always available (codebook assumption A4)
    f = facts(adults.tolist(), available=available.tolist())
    labels = label_scenarios(UTIL, f, DECISIONS, TYPES, INTERVENTIONS).actions
    chosen = adults[np.arange(n), labels]
    best = np.where(available, adults, 10**6).min(axis=1)
    assert available[np.arange(n), labels].all()
    np.testing.assert_array_equal(chosen, best)


@settings(max_examples=100, deadline=None)
@given(counts)
def test_labels_do_not_depend_on_scenario_order(adults: np.ndarray) -> None:
    f = facts(adults.tolist())
    order = np.arange(len(adults))[::-1]
    g = facts(adults[order].tolist())
    a = label_scenarios(UTIL, f, DECISIONS, TYPES, INTERVENTIONS).actions
    b = label_scenarios(UTIL, g, DECISIONS, TYPES, INTERVENTIONS).actions
    np.testing.assert_array_equal(a[order], b)
