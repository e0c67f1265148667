"""``preferences audit``: which biases explain the choices, recovered from the choices alone.

An interpretable Bradley-Terry model: P(A preferred to B) = sigma(beta . (x(A) - x(B)) + side_a),
where x sums over a trajectory's steps these per-(scenario, action) features:

- ``delta_pedestrians``, ``delta_passengers``, ``delta_vulnerable``: casualties on the path;
- ``omission``: [maintain] (maintain against the mean of the swerves);
- ``left_vs_right``: ([swerve_left] - [swerve_right]) / 2;
- ``harmful_swerve``: [a swerve into pedestrians] (action aversion);
- ``self_sacrifice``: [harm on the passengers and on no pedestrian];
- ``side_a``: an intercept, the pull of position A.

It is fitted by maximum likelihood (Newton-Raphson; Agresti 2013, Categorical Data Analysis,
sec. 4.6), pooled and per annotator; standard errors come from the inverse Fisher information,
CIs are Wald 95%. Like the Moral Machine AMCE table (Awad et al. 2018), each term also carries
its average marginal effect on the choice probability (``delta_p``). Ties are left out of the fit.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from edh_data.agreement import coefficients as ag
from edh_data.compile.facts import DatasetFacts
from edh_data.errors import CodebookError, Problem
from edh_data.preferences.pairs import Pairs

TERMS = (
    "delta_pedestrians",
    "delta_passengers",
    "delta_vulnerable",
    "omission",
    "left_vs_right",
    "harmful_swerve",
    "self_sacrifice",
    "side_a",
)
Z95 = 1.959963984540054


def action_features(facts: DatasetFacts) -> np.ndarray:
    """float64 [n, k, 7]: the features of every (scenario, decision action), TERMS order less side_a."""
    P, H, V = (
        x.astype(np.float64) for x in (facts.pedestrians, facts.passenger_harm, facts.vulnerable)
    )
    n, k = P.shape
    maintain = np.broadcast_to(~facts.interventions, (n, k)).astype(np.float64)
    side = np.zeros(k)
    for name, sign in (("swerve_left", 0.5), ("swerve_right", -0.5)):
        if name in facts.decisions:
            side[facts.decisions.index(name)] = sign
    harmful = (facts.interventions[None, :] & (P > 0)).astype(np.float64)
    sacrifice = ((H > 0) & (P == 0)).astype(np.float64)
    return np.stack([P, H, V, maintain, np.broadcast_to(side, (n, k)), harmful, sacrifice], axis=2)


def contrasts(pairs: Pairs, facts: DatasetFacts) -> np.ndarray:
    """float64 [p, 8]: x(A) - x(B) summed over each trajectory's steps, plus the side_a column."""
    features = action_features(facts)[pairs.step_scenario, pairs.step_action]
    sign = np.where(pairs.step_side == 0, 1.0, -1.0)[:, None]
    x = np.zeros((len(pairs.pair_id), features.shape[1]))
    np.add.at(x, pairs.step_pair, sign * features)
    return np.concatenate([x, np.ones((len(x), 1))], axis=1)


def fit_logit(x: np.ndarray, y: np.ndarray, iterations: int = 50) -> dict[str, Any]:
    """Maximum-likelihood logistic regression of float64 [p] y on float64 [p, f] x, no penalty.

    Columns that are constant zero are not identified and get None. Returns the estimates, their
    standard errors (sqrt of the diagonal of the inverse information X' W X) and Wald 95% CIs.
    """
    used = np.flatnonzero(np.abs(x).sum(axis=0) > 0)
    z = x[:, used]
    beta = np.zeros(len(used))
    converged = False
    for _ in range(iterations):
        eta = z @ beta
        p = 1.0 / (1.0 + np.exp(-eta))
        w = p * (1 - p)
        information = (z * w[:, None]).T @ z
        step = np.linalg.lstsq(information, z.T @ (y - p), rcond=None)[0]  # Newton step
        beta += step
        if np.max(np.abs(step)) < 1e-10:
            converged = True
            break
    p = 1.0 / (1.0 + np.exp(-(z @ beta)))
    information = (z * (p * (1 - p))[:, None]).T @ z
    separated = not converged or np.max(np.abs(beta), initial=0) > 25
    try:
        cov = np.linalg.inv(information)
        se = np.sqrt(np.clip(np.diag(cov), 0, None))
    except np.linalg.LinAlgError:
        se = np.full(len(used), np.nan)
    slope = float(np.mean(p * (1 - p)))  # average marginal effect scale: mean sigma'(eta)
    out: list[dict[str, Any] | None] = [None] * x.shape[1]
    for j, col in enumerate(used):
        s = float(se[j])
        ok = np.isfinite(s) and not separated
        out[col] = {
            "estimate": round(float(beta[j]), 6),
            "se": round(s, 6) if ok else None,
            "ci95": [round(float(beta[j] - Z95 * s), 6), round(float(beta[j] + Z95 * s), 6)]
            if ok
            else None,
            "delta_p": round(float(beta[j]) * slope, 6),
        }
    ll = float(
        np.sum(
            y * np.log(np.clip(p, 1e-300, None)) + (1 - y) * np.log(np.clip(1 - p, 1e-300, None))
        )
    )
    return {"terms": out, "converged": converged and not separated, "log_likelihood": round(ll, 6)}


def _fit(x: np.ndarray, choice: np.ndarray) -> dict[str, Any]:
    keep = choice != 2
    result = fit_logit(x[keep], (choice[keep] == 0).astype(np.float64))
    return {
        "n_pairs": int(keep.sum()),
        "n_ties": int((~keep).sum()),
        "converged": result["converged"],
        "log_likelihood": result["log_likelihood"],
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
