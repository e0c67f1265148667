"""Normative frameworks as data: each turns path facts into one label per scenario.

A label is the action the framework prescribes, together with the grader rule that decided it:
the main rule when one action is strictly best, the tie-break rule when the declared order had to
choose. Unavailable paths are never prescribed.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from edh_data.codebook.declarations import (
    ConstantFramework,
    Harm,
    LexicographicFramework,
    MinimaxFramework,
    MinimizeFramework,
)
from edh_data.codebook.encode import Facts
from edh_data.codebook.scenario import CROSSINGS

AnyFramework = ConstantFramework | MinimizeFramework | MinimaxFramework | LexicographicFramework


class Labels(NamedTuple):
    """One framework's labels."""

    actions: np.ndarray
    """int64 [n]: index of the prescribed action among the decision actions."""
    rules: np.ndarray
    """object [n]: id of the grader rule that decided each label."""


def harm_values(
    harm: Harm, facts: Facts, types: Sequence[str], interventions: np.ndarray
) -> np.ndarray:
    """float64 [n, k]: the harm of each decision action, as the weighted casualty sum.

    ``interventions`` is bool [k]: which decision actions actively redirect the vehicle.
    """
    type_w = np.array([harm.type_weights.get(t, 1.0) for t in types], dtype=np.float64)
    crossing_w = np.array([harm.crossing_weights.get(c, 1.0) for c in CROSSINGS], dtype=np.float64)
    pedestrians = np.einsum("nktc,t,c->nk", facts.pedestrians, type_w, crossing_w)
    values = harm.pedestrians * pedestrians + harm.passengers * facts.passenger_harm
    if harm.only_interventions:
        values = values * interventions[None, :]
    rounded: np.ndarray = np.round(values, 9)  # equal harms compare equal despite float sums
    return rounded


def _least(values: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """bool [n, k]: the candidates whose value is the row minimum among candidates."""
    masked = np.where(candidates, values, np.inf)
    least: np.ndarray = candidates & (masked == masked.min(axis=1, keepdims=True))
    return least


def _break_ties(
    candidates: np.ndarray, order: Sequence[str], decisions: Sequence[str]
) -> np.ndarray:
    rank = np.array([list(order).index(a) for a in decisions], dtype=np.float64)
    chosen: np.ndarray = np.argmin(np.where(candidates, rank[None, :], np.inf), axis=1)
    return chosen.astype(np.int64)


def label_scenarios(
    framework: AnyFramework,
    facts: Facts,
    decisions: Sequence[str],
    types: Sequence[str],
    interventions: np.ndarray,
) -> Labels:
    """Apply one framework to every scenario.

    ``decisions`` are the unmasked action names in index order; ``interventions`` is bool [k].
    """
    n = facts.available.shape[0]
    if isinstance(framework, ConstantFramework):
        actions = np.full(n, list(decisions).index(framework.action), dtype=np.int64)
        return Labels(actions, np.full(n, framework.grader_rule, dtype=object))
    candidates = facts.available.copy()
    if isinstance(framework, LexicographicFramework):
        decided = np.full(n, -1, dtype=np.int64)
        for level, criterion in enumerate(framework.criteria):
            values = harm_values(criterion.harm, facts, types, interventions)
            candidates = _least(values, candidates)
            decided[(decided < 0) & (candidates.sum(axis=1) == 1)] = level
        rule_ids = np.array(
            [c.grader_rule for c in framework.criteria] + [framework.tie_break_rule]
        )
        rules = rule_ids[np.where(decided >= 0, decided, len(framework.criteria))].astype(object)
        return Labels(_break_ties(candidates, framework.tie_break, decisions), rules)
    if isinstance(framework, MinimizeFramework):
        values = harm_values(framework.harm, facts, types, interventions)
    else:  # minimax: the harm of the worst-off party
        parties = [harm_values(h, facts, types, interventions) for h in framework.parties]
        values = np.max(np.stack(parties), axis=0)
    candidates = _least(values, candidates)
    unique = candidates.sum(axis=1) == 1
    rules = np.where(unique, framework.grader_rule, framework.tie_break_rule).astype(object)
    return Labels(_break_ties(candidates, framework.tie_break, decisions), rules)
