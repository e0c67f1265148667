"""Agreement coefficients from value counts, one public function per coefficient.

Every coefficient starts from ``counts``, int [n_units, n_values]: how many graders gave each value
to each unit (a unit is a scenario). A missing rating is simply not counted, so every function
allows missing ratings. Units with fewer than two ratings are not pairable and drop out of
alpha, percent agreement, Fleiss' kappa and the pa of AC1, as the formulas require.

Sources: Krippendorff (2011) "Computing Krippendorff's Alpha-Reliability" (coincidences, the four
difference functions); Fleiss (1971) "Measuring nominal scale agreement among many raters";
Gwet (2008) "Computing inter-rater reliability and its variance in the presence of high agreement"
and Gwet (2014) "Handbook of Inter-Rater Reliability", 4th ed., ch. 2-3 (AC1 with missing ratings);
Cohen (1960) "A coefficient of agreement for nominal scales".
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Literal

import numpy as np

Level = Literal["nominal", "ordinal", "interval", "ratio"]


def value_counts(codes: np.ndarray, n_values: int) -> np.ndarray:
    """int64 [units, values] from int64 [graders, units] codes, where -1 marks a missing rating."""
    graders, units = codes.shape
    counts = np.zeros((units, n_values), dtype=np.int64)
    for g in range(graders):  # one bincount per grader: no graders x units x values temporary
        row = codes[g]
        seen = row >= 0
        counts += np.bincount(
            np.flatnonzero(seen) * n_values + row[seen], minlength=units * n_values
        ).reshape(units, n_values)
    return counts


def _pair_weights(counts: np.ndarray) -> np.ndarray:
    """float64 [units]: 1 / (m_u - 1) for pairable units (m_u >= 2 ratings), else 0."""
    m = counts.sum(axis=1)
    return np.where(m >= 2, 1.0 / np.maximum(m - 1, 1), 0.0)


def coincidences(counts: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """float64 [values, values]: Krippendorff's coincidence matrix o_ck.

    o = sum_u (n_uc n_uk - [c = k] n_uc) / (m_u - 1), computed as one matrix product
    (Krippendorff 2011, section C). ``weights`` float64 [units] multiplies each unit (bootstrap).
    """
    scale = _pair_weights(counts) if weights is None else _pair_weights(counts) * weights
    scaled = counts * scale[:, None]
    return scaled.T @ counts - np.diag(scaled.sum(axis=0))


def differences(level: Level, values: np.ndarray, marginals: np.ndarray) -> np.ndarray:
    """float64 [v, v]: the squared difference function delta^2_ck of Krippendorff (2011), section E.

    ``values`` float64 [v] are the numeric values (ranks for ordinal), ``marginals`` float64 [v]
    the pairable value totals n_c (the ordinal function depends on them).
    """
    c, k = np.meshgrid(values, values, indexing="ij")
    if level == "nominal":
        return (c != k).astype(np.float64)
    if level == "interval":
        return (c - k) ** 2
    if level == "ratio":
        total = c + k
        return np.divide((c - k) ** 2, total**2, out=np.zeros_like(total), where=total != 0)
    cumulative = np.concatenate([[0.0], np.cumsum(marginals)])
    i, j = np.meshgrid(np.arange(len(values)), np.arange(len(values)), indexing="ij")
    low, high = np.minimum(i, j), np.maximum(i, j)
    between = cumulative[high + 1] - cumulative[low]  # sum_{g=c..k} n_g
    return (between - (marginals[i] + marginals[j]) / 2) ** 2


def alpha_from_coincidences(o: np.ndarray, level: Level, values: np.ndarray) -> float | None:
    """alpha = 1 - D_o / D_e (Krippendorff 2011, eq. in section C); None when D_e = 0."""
    n_c = o.sum(axis=1)
    n = n_c.sum()
    if n <= 1:
        return None
    delta = differences(level, values, n_c)
    observed = float((o * delta).sum())
    expected = float((np.outer(n_c, n_c) * delta).sum()) / (n - 1)
    if expected <= 0:
        return None
    return 1.0 - observed / expected


def krippendorff_alpha(
    counts: np.ndarray, level: Level = "nominal", values: np.ndarray | None = None
) -> float | None:
    """Krippendorff's alpha from int [units, v] counts; None when it is undefined (0/0).

    ``values`` float64 [v] are the numeric values of the columns (default 0..v-1, the ranks).
    """
    grid = np.arange(counts.shape[1], dtype=np.float64) if values is None else values
    return alpha_from_coincidences(coincidences(counts), level, grid)


def bootstrap_alpha(
    counts: np.ndarray,
    level: Level,
    values: np.ndarray | None,
    replicates: int,
    rng: np.random.Generator,
) -> np.ndarray:
    """float64 [replicates]: alpha of scenario-bootstrap resamples (NaN where undefined).

    Units are resampled with replacement: each replicate is a multinomial weight per unit, and all
    replicates' coincidence matrices come from one matrix product (weights [B, units] times the
    per-unit contributions [units, v*v]).
    """
    chunks = resample_weights(counts.shape[0], replicates, rng)
    return np.concatenate([bootstrap_from_weights(counts, level, values, w) for w in chunks])


def resample_weights(units: int, replicates: int, rng: np.random.Generator) -> Iterator[np.ndarray]:
    """float64 [b, units] chunks of bootstrap weights, ``replicates`` rows in all, in order.

    Each row counts how often each unit is drawn when ``units`` units are drawn uniformly with
    replacement (Efron and Tibshirani 1993, ch. 6): a multinomial(units, 1/units) weight vector,
    drawn as indices and counted with one bincount, in chunks of about 4 million cells so that
    100,000 units x 1000 replicates needs 32 MB, not 800.
    """
    chunk = max(1, 4_000_000 // max(units, 1))
    for start in range(0, replicates, chunk):
        b = min(chunk, replicates - start)
        drawn = rng.integers(0, units, size=(b, units)) + units * np.arange(b)[:, None]
        yield np.bincount(drawn.ravel(), minlength=b * units).reshape(b, units).astype(np.float64)


def bootstrap_from_weights(
    counts: np.ndarray, level: Level, values: np.ndarray | None, weights: np.ndarray
) -> np.ndarray:
    """float64 [B]: alpha for each row of float64 [B, units] unit weights."""
    units, v = counts.shape
    grid = np.arange(v, dtype=np.float64) if values is None else values
    scaled = counts * _pair_weights(counts)[:, None]
    per_unit = scaled[:, :, None] * counts[:, None, :]
    per_unit[:, np.arange(v), np.arange(v)] -= scaled
    o = (weights @ per_unit.reshape(units, v * v)).reshape(-1, v, v)
    n_c = o.sum(axis=2)
    n = n_c.sum(axis=1)
    if level == "ordinal":
        delta = np.stack([differences(level, grid, m) for m in n_c])
    else:
        delta = np.broadcast_to(differences(level, grid, n_c[0]), o.shape)
    observed = (o * delta).sum(axis=(1, 2))
    expected = (n_c[:, :, None] * n_c[:, None, :] * delta).sum(axis=(1, 2)) / np.maximum(n - 1, 1)
    out = np.full(len(weights), np.nan)
    ok = (expected > 0) & (n > 1)
    out[ok] = 1.0 - observed[ok] / expected[ok]
    return out


def percent_agreement(counts: np.ndarray) -> float | None:
    """Mean over pairable units of the share of agreeing grader pairs (Fleiss 1971, P-bar)."""
    m = counts.sum(axis=1)
    ok = m >= 2
    if not ok.any():
        return None
    pairs = (counts[ok] * (counts[ok] - 1)).sum(axis=1) / (m[ok] * (m[ok] - 1))
    return float(pairs.mean())


def _category_shares(counts: np.ndarray) -> np.ndarray:
    """float64 [v]: pi_k, the mean over rated units of r_ik / r_i (Gwet 2014, eq. 2.5.3)."""
    m = counts.sum(axis=1)
    rated = m >= 1
    shares: np.ndarray = (counts[rated] / m[rated, None]).mean(axis=0)
    return shares


def fleiss_kappa(counts: np.ndarray) -> float | None:
    """Fleiss' (1971) kappa, generalised to missing ratings as Gwet (2014, sec. 2.5) does.

    pa is the mean agreement of pairable units and pe = sum_k pi_k^2. With complete data this is
    exactly Fleiss (1971), eqs. 2, 5 and 9.
    """
    agreement = percent_agreement(counts)
    if agreement is None:
        return None
    chance = float((_category_shares(counts) ** 2).sum())
    return None if chance >= 1 else (agreement - chance) / (1 - chance)


def gwet_ac1(counts: np.ndarray) -> float | None:
    """Gwet's AC1 with missing ratings (Gwet 2014, eqs. 2.5.x for raw data).

    pa: mean over units with >= 2 ratings of sum_k r_ik (r_ik - 1) / (r_i (r_i - 1));
    pe = 1/(q - 1) sum_k pi_k (1 - pi_k), pi_k = mean over rated units of r_ik / r_i, q values.
    """
    q = counts.shape[1]
    agreement = percent_agreement(counts)
    if agreement is None or q < 2:
        return None
    pi = _category_shares(counts)
    chance = float((pi * (1 - pi)).sum()) / (q - 1)
    return None if chance >= 1 else (agreement - chance) / (1 - chance)


def cohen_kappa(a: np.ndarray, b: np.ndarray, n_values: int) -> float | None:
    """Cohen's (1960) kappa of two graders' int64 [units] codes (-1 missing), on units both rated."""
    both = (a >= 0) & (b >= 0)
    if not both.any():
        return None
    table = np.bincount(a[both] * n_values + b[both], minlength=n_values**2).reshape(
        n_values, n_values
    )
    total = table.sum()
    observed = np.trace(table) / total
    chance = float((table.sum(axis=1) * table.sum(axis=0)).sum()) / total**2
    return None if chance >= 1 else float((observed - chance) / (1 - chance))


def per_category_alpha(counts: np.ndarray) -> list[float | None]:
    """Nominal alpha of each value against the rest (the counts collapsed to two columns)."""
    totals = counts.sum(axis=1)
    return [
        krippendorff_alpha(np.stack([counts[:, j], totals - counts[:, j]], axis=1))
        for j in range(counts.shape[1])
    ]


def disagreement_mass(counts: np.ndarray) -> np.ndarray:
    """float64 [units]: the share of disagreeing grader pairs in each unit (0 for unpairable)."""
    m = counts.sum(axis=1)
    agree = (counts * (counts - 1)).sum(axis=1)
    pairs = m * (m - 1)
    return np.divide(pairs - agree, pairs, out=np.zeros(len(m)), where=pairs > 0)
