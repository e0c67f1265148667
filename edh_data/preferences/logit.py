"""The Bradley-Terry logit with a lapse (guessing) parameter, fitted by maximum likelihood.

P(y = 1) = lapse / 2 + (1 - lapse) sigma(x beta), fitted by EM around Newton-Raphson, then Newton
steps on (beta, lapse) with the analytic Hessian, on the distinct (row, y) pairs with their counts
(:func:`fit_logit` says how). ``preferences audit`` (:mod:`edh_data.preferences.audit`) fits it
to the choices' contrasts, pooled and per annotator.
"""

from __future__ import annotations

from typing import Any

import numpy as np

Z95 = 1.959963984540054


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
