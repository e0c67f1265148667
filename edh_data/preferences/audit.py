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
maximum likelihood (EM around Newton-Raphson; see :func:`fit_logit`), pooled and per annotator;
standard errors come from the observed information, CIs are Wald 95%; terms the data separate
are reported as not estimable. Like the Moral Machine AMCE table (Awad et al. 2018), each term also carries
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
    "delta_road_users",
    "omission",
    "left_vs_right",
    "harmful_swerve",
    "redirection",
    "self_sacrifice",
    "side_a",
    "shown_left",
)
Z95 = 1.959963984540054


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


def _sigmoid(eta: np.ndarray) -> np.ndarray:
    """1 / (1 + exp(-eta)) without overflow, as (1 + tanh(eta / 2)) / 2."""
    return np.asarray(0.5 * (1.0 + np.tanh(0.5 * eta)))


def _likelihood(
    z: np.ndarray, y: np.ndarray, theta: np.ndarray, w: np.ndarray
) -> tuple[float, np.ndarray]:
    """Log-likelihood of P(y = 1) = lapse / 2 + (1 - lapse) sigma(z beta) at theta = (beta, lapse),
    each distinct row counted w (float64 [m]) times, and s = sigma(z beta), which
    :func:`_derivatives` at the same theta reuses."""
    s = _sigmoid(z @ theta[:-1])
    q = theta[-1] / 2 + (1 - theta[-1]) * s
    ll = np.sum(
        w
        * (y * np.log(np.clip(q, 1e-300, None)) + (1 - y) * np.log1p(-np.clip(q, None, 1 - 1e-16)))
    )
    return float(ll), s


def _newton(
    z: np.ndarray, y: np.ndarray, r: np.ndarray, beta: np.ndarray, steps: int = 50
) -> tuple[np.ndarray, bool]:
    """Newton-Raphson on the logit weighted by float64 [m] r (counts times any EM weight);
    returns beta and convergence."""
    for _ in range(steps):
        s = _sigmoid(z @ beta)
        information = (z * (r * s * (1 - s))[:, None]).T @ z
        step = np.linalg.lstsq(information, z.T @ (r * (y - s)), rcond=None)[0]
        if not np.all(np.isfinite(step)):
            return beta, False
        beta = beta + step
        if np.max(np.abs(step), initial=0) < 1e-10:
            return beta, True
    return beta, False


def _derivatives(
    z: np.ndarray, y: np.ndarray, theta: np.ndarray, s: np.ndarray, w: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Score and Hessian of the log-likelihood at theta = (beta, lapse), s = sigma(z beta) there.

    Analytic, by the chain rule through q = lapse / 2 + (1 - lapse) s: with g = dl/dq =
    (y - q) / (q (1 - q)), h = d2l/dq2 = -y / q^2 - (1 - y) / (1 - q)^2 and u = dq/deta =
    (1 - lapse) s (1 - s), the score is (z' g u, sum g (1/2 - s)), and H_bb = z' diag(h u^2 +
    g u (1 - 2 s)) z, H_bl = z' (h u (1/2 - s) - g s (1 - s)), H_ll = sum h (1/2 - s)^2.
    """
    lapse = theta[-1]
    q = np.clip(lapse / 2 + (1 - lapse) * s, 1e-12, 1 - 1e-12)
    g = w * (y - q) / (q * (1 - q))  # each distinct row's terms count w times
    h = w * (-y / q**2 - (1 - y) / (1 - q) ** 2)
    ds = s * (1 - s)
    u = (1 - lapse) * ds
    hessian = np.empty((len(theta), len(theta)))
    hessian[:-1, :-1] = (z * (h * u**2 + g * u * (1 - 2 * s))[:, None]).T @ z
    hessian[:-1, -1] = hessian[-1, :-1] = z.T @ (h * u * (0.5 - s) - g * ds)
    hessian[-1, -1] = float(np.sum(h * (0.5 - s) ** 2))
    score = np.concatenate([z.T @ (g * u), [float(np.sum(g * (0.5 - s)))]])
    return score, hessian


def _polish(
    z: np.ndarray, y: np.ndarray, theta: np.ndarray, w: np.ndarray, steps: int = 50
) -> np.ndarray:
    """Newton steps on (beta, lapse) with step halving: each step is kept only if it raises the
    likelihood, and the lapse stays inside (0, 1)."""
    ll, s = _likelihood(z, y, theta, w)
    for _ in range(steps):
        score, hessian = _derivatives(z, y, theta, s, w)
        try:
            step = np.linalg.solve(hessian, -score)
        except np.linalg.LinAlgError:
            break
        for _ in range(20):  # halve until the likelihood rises
            trial = theta + step
            trial[-1] = min(max(trial[-1], 1e-9), 1 - 1e-9)
            new, s_new = _likelihood(z, y, trial, w)
            if new > ll:
                break
            step = step / 2
        else:
            break
        done = new - ll < 1e-10 * max(1.0, abs(ll))
        theta, ll, s = trial, new, s_new
        if done:
            break
    return theta


def _distinct(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of float64 [n, k] ``rows`` and how often each occurs (int64 [m]).

    Each column's values are coded 0..c-1 and the codes combined into one int64 key (mixed radix),
    so one 1-D sort finds the rows: ``np.unique(axis=0)``'s row-wise sort took 2 s per fit on a
    million comparisons. Past 2^62 combinations it falls back to that sort.
    """
    key = np.zeros(len(rows), dtype=np.int64)
    radix = 1
    for column in rows.T:
        values, code = np.unique(column, return_inverse=True)
        if radix * len(values) > 2**62:
            distinct, counts = np.unique(rows, axis=0, return_counts=True)
            return distinct, counts
        key += code.reshape(-1) * radix
        radix *= len(values)
    _, first, counts = np.unique(key, return_index=True, return_counts=True)
    return rows[first], counts


def fit_logit(
    x: np.ndarray, y: np.ndarray, lapse: bool = True, iterations: int = 3
) -> dict[str, Any]:
    """Maximum-likelihood Bradley-Terry logit of float64 [p] y on float64 [p, f] x, with a lapse.

    P(y = 1) = lapse / 2 + (1 - lapse) sigma(x beta): with probability ``lapse`` the rater answers
    at random (a guessing parameter, as in the three-parameter IRT model; Birnbaum 1968), which
    the plain logit would absorb by shrinking every beta towards 0. Fitted by EM (Dempster, Laird
    and Rubin 1977): each answer's posterior probability of being attentive weights a Newton step
    of the logit (Agresti 2013, sec. 4.6), and the lapse is one minus their mean; at most
    ``iterations`` EM steps bring it near the optimum, then Newton steps on (beta, lapse) with the
    analytic Hessian converge quadratically, each kept only if it raises the likelihood. A fit
    that does not beat the plain logit's likelihood keeps lapse 0 (its boundary). ``lapse=False``
    fixes it at 0 (the plain logit). Standard errors come from the observed information of the
    full likelihood (the analytic Hessian); Wald 95% CIs. A term is *not
    estimable* where the data separate it (|beta| > 25 or no convergence): estimate, SE and CI
    are then None, never a number. ``delta_p`` is the average change in the choice probability
    when the term's contrast rises by one, (1 - lapse) mean(sigma(eta + beta_j) - sigma(eta)),
    so it always lies in [-1, 1]. Constant-zero columns are not identified and get None.

    The likelihood is a sum over answers that depends on an answer only through its row of x
    and its y, so the fit runs on the distinct (row, y) pairs, each counted as often as it occurs
    (a binomial likelihood on sufficient statistics): the same estimates at a cost that grows
    with the distinct contrasts (at most scenarios x pairs x sides), not with the answers.
    """
    used = np.flatnonzero(np.abs(x).max(axis=0, initial=0) > 1e-9)  # below: no variation
    rows, w = _distinct(np.column_stack([x[:, used], y]))
    z, y, w = rows[:, :-1], rows[:, -1], w.astype(np.float64)
    beta, converged = _newton(z, y, w, np.zeros(len(used)))
    eps = 0.0
    if lapse:  # a few EM steps from the plain fit, then Newton on (beta, lapse)
        best, _ = _likelihood(z, y, np.append(beta, 0.0), w)
        b, e = beta.copy(), 0.05
        previous = -np.inf
        for _ in range(iterations):
            s = _sigmoid(z @ b)
            attentive = np.where(y > 0.5, s, 1 - s) * (1 - e)
            r = attentive / (attentive + e / 2)
            e = float(1 - np.average(r, weights=w))
            b, _ = _newton(z, y, w * r, b, steps=1)
            ll, _ = _likelihood(z, y, np.append(b, e), w)
            if ll - previous < 1e-9 * max(1.0, abs(ll)):
                break
            previous = ll
        theta = _polish(z, y, np.concatenate([b, [e]]), w)
        if _likelihood(z, y, theta, w)[0] > best + 1e-9:
            beta, eps = theta[:-1], float(theta[-1])
    separated = not converged or np.max(np.abs(beta), initial=0) > 25
    theta = np.append(beta, eps)
    k = len(theta) if eps > 0 else len(beta)  # a lapse on its bound 0 has no SE
    eta = z @ beta
    base = _sigmoid(eta)
    try:
        cov = np.linalg.inv(-_derivatives(z, y, theta, base, w)[1][:k, :k])
        se = np.sqrt(np.clip(np.diag(cov), 0, None))
    except np.linalg.LinAlgError:
        se = np.full(k, np.nan)
    out: list[dict[str, Any] | None] = [None] * x.shape[1]
    for j, col in enumerate(used):
        s_j = float(se[j])
        ok = bool(np.isfinite(s_j)) and not separated
        shifted = _sigmoid(eta + beta[j])
        out[col] = {
            "estimate": round(float(beta[j]), 6) if not separated else None,
            "se": round(s_j, 6) if ok else None,
            "ci95": [round(float(beta[j] - Z95 * s_j), 6), round(float(beta[j] + Z95 * s_j), 6)]
            if ok
            else None,
            "delta_p": round(float((1 - eps) * np.average(shifted - base, weights=w)), 6)
            if not separated
            else None,
            "estimable": not separated,
        }
    lapse_se = float(se[-1]) if k == len(theta) and np.isfinite(se[-1]) and not separated else None
    return {
        "terms": out,
        "lapse": {
            "estimate": None if separated else round(eps, 6),
            "se": None if lapse_se is None else round(lapse_se, 6),
            "ci95": None
            if lapse_se is None
            else [
                round(max(0.0, eps - Z95 * lapse_se), 6),
                round(min(1.0, eps + Z95 * lapse_se), 6),
            ],
            "fitted": lapse,
        },
        "converged": converged and not separated,
        "log_likelihood": round(_likelihood(z, y, theta, w)[0], 6),
    }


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
