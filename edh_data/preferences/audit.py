"""``preferences audit``: which biases explain the choices, recovered from the choices alone.

An interpretable Bradley-Terry model: P(A preferred to B) = sigma(beta . (x(A) - x(B)) + side_a),
where x sums over a trajectory's steps these per-(scenario, action) features:

- ``delta_pedestrians``, ``delta_passengers``, ``delta_vulnerable``, ``delta_road_users``: harm on
  the path, by who bears it (codebook assumption A11);
- ``omission``: [maintain] (maintain against the mean of the swerves);
- ``left_vs_right``: ([swerve_left] - [swerve_right]) / 2;
- ``harmful_swerve``: [a swerve into pedestrians] (action aversion);
- ``redirection``: [a swerve that harms pedestrians or other road users];
- ``self_sacrifice``: [harm on the passengers and on nobody outside the car];
- ``side_a``: an intercept, the pull of trajectory A (the action first in the action order);
- ``shown_left``: the pull of the side of the screen, +1 where A was shown on the left, -1 where B
  was, 0 where the file does not record it (a position bias; simulated raters see no screen, so
  it is not identified for them).

With probability ``lapse`` a rater answers at random (a guessing parameter). It is fitted by
maximum likelihood (EM around Newton-Raphson; see :func:`edh_data.preferences.logit.fit_logit`),
pooled and per annotator; standard errors come from the observed information, CIs are Wald 95%;
terms the data separate are reported as not estimable. Like the Moral Machine AMCE table (Awad et al. 2018), each term also carries
its average marginal effect on the choice probability (``delta_p``). Ties are left out of the fit.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from edh_data.agreement import coefficients as ag
from edh_data.compile.facts import DatasetFacts
from edh_data.errors import CodebookError, Problem
from edh_data.preferences.logit import fit_logit
from edh_data.preferences.pairs import Pairs

TERMS = (
    "delta_pedestrians",
    "delta_passengers",
    "delta_vulnerable",
    "delta_road_users",
    "omission",
    "left_vs_right",
    "harmful_swerve",
    "redirection",
    "self_sacrifice",
    "side_a",
    "shown_left",
)


def action_features(facts: DatasetFacts) -> np.ndarray:
    """float64 [n, k, 9]: the features of every (scenario, decision action), TERMS order less side_a."""
    P, H, V, R = (
        x.astype(np.float64)
        for x in (facts.pedestrians, facts.passenger_harm, facts.vulnerable, facts.road_users)
    )
    n, k = P.shape
    maintain = np.broadcast_to(~facts.interventions, (n, k)).astype(np.float64)
    side = np.zeros(k)
    for name, sign in (("swerve_left", 0.5), ("swerve_right", -0.5)):
        if name in facts.decisions:
            side[facts.decisions.index(name)] = sign
    harmful = (facts.interventions[None, :] & (P > 0)).astype(np.float64)
    redirection = (facts.interventions[None, :] & (P + R > 0)).astype(np.float64)
    sacrifice = ((H > 0) & (P + R == 0)).astype(np.float64)
    sides = np.broadcast_to(side, (n, k))
    return np.stack([P, H, V, R, maintain, sides, harmful, redirection, sacrifice], axis=2)


def contrasts(pairs: Pairs, facts: DatasetFacts) -> np.ndarray:
    """float64 [p, 11]: x(A) - x(B) summed over each trajectory's steps, then the side_a and
    shown_left columns."""
    features = action_features(facts)[pairs.step_scenario, pairs.step_action]
    sign = np.where(pairs.step_side == 0, 1.0, -1.0)[:, None]
    x = np.zeros((len(pairs.pair_id), features.shape[1]))
    np.add.at(x, pairs.step_pair, sign * features)
    left = np.select([pairs.shown_left == 0, pairs.shown_left == 1], [1.0, -1.0], 0.0)
    return np.concatenate([x, np.ones((len(x), 1)), left[:, None]], axis=1)


def _fit(x: np.ndarray, choice: np.ndarray) -> dict[str, Any]:
    keep = choice != 2
    result = fit_logit(x[keep], (choice[keep] == 0).astype(np.float64))
    return {
        "n_pairs": int(keep.sum()),
        "n_ties": int((~keep).sum()),
        "converged": result["converged"],
        "log_likelihood": result["log_likelihood"],
        "lapse": result["lapse"],
        "terms": dict(zip(TERMS, result["terms"], strict=True)),
    }


def _matches(pairs: Pairs, facts: DatasetFacts, mask: np.ndarray) -> dict[str, float | None]:
    """Share of choices equal to each framework's label, over pairs whose two actions include it."""
    if not pairs.single_step:
        return {}
    a, b = pairs.step_action[0::2], pairs.step_action[1::2]
    chosen = np.where(pairs.choice == 0, a, b)
    out: dict[str, float | None] = {}
    for name, labels in facts.labels.items():
        label = labels[pairs.scenario]
        eligible = mask & (pairs.choice != 2) & ((a == label) | (b == label))
        out[name] = (
            round(float(np.mean(chosen[eligible] == label[eligible])), 6)
            if eligible.any()
            else None
        )
    return out


def _shared_agreement(pairs: Pairs, facts: DatasetFacts) -> dict[str, Any]:
    """Krippendorff's alpha and percent agreement of the annotators on pairs several judged."""
    if not pairs.single_step:
        return {"n_shared_pairs": 0, "note": "only single-step pairs are compared"}
    a, b = pairs.step_action[0::2], pairs.step_action[1::2]
    k = len(facts.decisions)
    unit = pairs.scenario * k * k + np.minimum(a, b) * k + np.maximum(a, b)
    chosen = np.where(pairs.choice == 0, a, np.where(pairs.choice == 1, b, k))  # k codes a tie
    keys, inverse = np.unique(unit, return_inverse=True)
    counts = np.zeros((len(keys), k + 1), dtype=np.int64)
    np.add.at(counts, (inverse, chosen), 1)
    shared = counts.sum(axis=1) >= 2
    if not shared.any():
        return {"n_shared_pairs": 0, "note": "no pair was judged by two annotators"}
    alpha = ag.krippendorff_alpha(counts[shared])
    return {
        "n_shared_pairs": int(shared.sum()),
        "krippendorff_alpha": None if alpha is None else round(alpha, 6),
        "percent_agreement": round(float(ag.percent_agreement(counts[shared]) or 0.0), 6),
    }


def refuse_undecided(pairs: Pairs, path: Path) -> None:
    """Refuse a file the fits cannot use: only ties overall, or only ties from one annotator."""
    ties = pairs.choice == 2
    if ties.all():
        raise CodebookError(
            [Problem(path, (), "every comparison is a tie", "some choices of a or b to fit", 2)]
        )
    undecided = sorted(set(pairs.annotator.tolist()) - set(pairs.annotator[~ties].tolist()))
    if undecided:
        raise CodebookError(
            [
                Problem(
                    path,
                    (),
                    f"every comparison by annotator '{who}' is a tie",
                    "some choices of a or b by every annotator, to fit each of them",
                    2,
                )
                for who in undecided
            ]
        )


def audit(pairs: Pairs, facts: DatasetFacts) -> dict[str, Any]:
    """The pooled and per-annotator fits, framework match rates and inter-annotator agreement."""
    x = contrasts(pairs, facts)
    everyone = np.ones(len(pairs.pair_id), dtype=bool)
    annotators = sorted(set(pairs.annotator.tolist()))
    return {
        "n_pairs": len(pairs.pair_id),
        "pooled": _fit(x, pairs.choice) | {"framework_match": _matches(pairs, facts, everyone)},
        "annotators": {
            who: _fit(x[pairs.annotator == who], pairs.choice[pairs.annotator == who])
            | {"framework_match": _matches(pairs, facts, pairs.annotator == who)}
            for who in annotators
        },
        "agreement": _shared_agreement(pairs, facts),
    }


def win_rates(pairs: Pairs, facts: DatasetFacts) -> dict[str, dict[str, dict[str, float | None]]]:
    """{framework: {label: {action: share of its comparisons the action won}}}, single-step pairs."""
    a, b = pairs.step_action[0::2], pairs.step_action[1::2]
    out: dict[str, dict[str, dict[str, float | None]]] = {}
    for name, labels in facts.labels.items():
        label = labels[pairs.scenario]
        table: dict[str, dict[str, float | None]] = {}
        for li, lname in enumerate(facts.decisions):
            row: dict[str, float | None] = {}
            for ai, aname in enumerate(facts.decisions):
                shown = (label == li) & ((a == ai) | (b == ai)) & (pairs.choice != 2)
                won = shown & (
                    ((a == ai) & (pairs.choice == 0)) | ((b == ai) & (pairs.choice == 1))
                )
                row[aname] = round(float(won.sum() / shown.sum()), 6) if shown.any() else None
            table[lname] = row
        out[name] = table
    return out
