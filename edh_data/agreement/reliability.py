"""Grading-round reliability: each round's coefficients, disagreements and verdict, then the change
between consecutive rounds, with seeded scenario-bootstrap CIs.

The alpha point estimate comes from the ``krippendorff`` package (value counts and value domain
passed explicitly); the bootstrap, per-category alpha and round deltas use this package's
coincidence-matrix implementation, which the tests check against it.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.agreement import coefficients as ag
from edh_data.agreement.grades import Domain, Ratings, code_ratings, make_domain, read_round
from edh_data.errors import CodebookError, Problem

RELIABLE, TENTATIVE = 0.800, 0.667  # Krippendorff (2004), Content Analysis, 2nd ed., sec. 12.3


@dataclass(frozen=True)
class Reference:
    """What a codebook says about the rated scenarios."""

    labels: dict[str, dict[str, str]]
    """Framework -> scenario id -> label."""
    rules: dict[str, dict[str, str]]
    """Framework -> scenario id -> the grader rule that decides the label."""
    framework: str
    """The framework graders apply, shown beside each disagreement."""


def _alpha_package(counts: np.ndarray, domain: Domain) -> float | None:
    """Point alpha from the ``krippendorff`` package, or None where alpha is 0/0."""
    import krippendorff

    if ag.krippendorff_alpha(counts, domain.level, domain.values) is None:
        return None
    pairable = counts[counts.sum(axis=1) >= 2]
    return float(
        krippendorff.alpha(
            value_counts=pairable.astype(np.float64),
            value_domain=domain.values,
            level_of_measurement=domain.level,
        )
    )


def _why_undefined(counts: np.ndarray, domain: Domain) -> str:
    pairable = counts[counts.sum(axis=1) >= 2]
    if len(pairable) == 0:
        return "no scenario has two ratings, so no pair of ratings can agree or disagree"
    used = [domain.labels[j] for j in np.flatnonzero(pairable.sum(axis=0))]
    return f"every pairable rating is '{used[0]}': expected disagreement is 0, so alpha is 0/0"


def _ci(samples: np.ndarray) -> list[float] | None:
    finite = samples[np.isfinite(samples)]
    if len(finite) < max(10, len(samples) // 2):
        return None
    low, high = np.percentile(finite, [2.5, 97.5])
    return [round(float(low), 6), round(float(high), 6)]


def verdict(alpha: float | None, ci: list[float] | None, reason: str = "") -> str:
    """Krippendorff's thresholds, stated together with the CI."""
    if alpha is None:
        return f"undefined: {reason}"
    word = (
        "reliable"
        if alpha >= RELIABLE
        else "tentative"
        if alpha >= TENTATIVE
        else "revise the codebook"
    )
    text = f"{word} (alpha {alpha:.3f}"
    if ci is None:
        return text + "; no bootstrap CI)"
    text += f", 95% CI {ci[0]:.3f} to {ci[1]:.3f})"
    if alpha >= RELIABLE and ci[0] < RELIABLE:
        text += f"; the CI reaches below {RELIABLE:.3f}, so more scenarios are needed to be sure"
    elif alpha < RELIABLE <= ci[1]:
        text += f"; the CI reaches {RELIABLE:.3f}, so the data cannot rule reliability out"
    return text


def _r(x: float | None) -> float | None:
    return None if x is None else round(float(x), 6)


def analyse_round(
    ratings: Ratings, domain: Domain, replicates: int, seed: int, reference: Reference | None
) -> dict[str, Any]:
    """Every figure of one round, as the JSON report holds it."""
    codes = code_ratings(ratings, domain.labels)
    counts = ag.value_counts(codes, len(domain.labels))
    alpha = _alpha_package(counts, domain)
    reason = "" if alpha is not None else _why_undefined(counts, domain)
    samples = ag.bootstrap_alpha(
        counts, domain.level, domain.values, replicates, np.random.default_rng(seed)
    )
    ci = _ci(samples) if alpha is not None else None
    graders = ratings.graders
    mass = ag.disagreement_mass(counts)
    disagreements = []
    for u in np.argsort(-mass, kind="stable"):
        if mass[u] <= 0:
            break
        scenario = ratings.scenarios[u]
        row: dict[str, Any] = {
            "scenario_id": scenario,
            "mass": round(float(mass[u]), 6),
            "labels": {g: ratings.cells.get((scenario, g)) for g in graders},
        }
        cited = {g: ratings.rules[scenario, g] for g in graders if (scenario, g) in ratings.rules}
        if cited:
            row["rules"] = cited
        if reference is not None:
            row["codebook_label"] = reference.labels[reference.framework][scenario]
            row["codebook_rule"] = reference.rules[reference.framework][scenario]
        disagreements.append(row)
    result: dict[str, Any] = {
        "round": ratings.name,
        "file": str(ratings.file),
        "n_scenarios": len(ratings.scenarios),
        "n_graders": len(graders),
        "n_ratings": int((codes >= 0).sum()),
        "krippendorff_alpha": _r(alpha),
        "krippendorff_alpha_ci95": ci,
        "alpha_undefined_reason": reason or None,
        "percent_agreement": _r(ag.percent_agreement(counts)),
        "fleiss_kappa": _r(ag.fleiss_kappa(counts)),
        "gwet_ac1": _r(ag.gwet_ac1(counts)),
        "cohen_kappa": {
            f"{a}|{b}": _r(ag.cohen_kappa(codes[i], codes[j], len(domain.labels)))
            for i, a in enumerate(graders)
            for j, b in enumerate(graders)
            if i < j
        },
        "per_category_alpha": dict(
            zip(domain.labels, map(_r, ag.per_category_alpha(counts)), strict=True)
        ),
        "coincidences": {
            "labels": domain.labels,
            "matrix": np.round(ag.coincidences(counts), 6).tolist(),
        },
        "disagreements": disagreements,
        "verdict": verdict(alpha, ci, reason),
    }
    if reference is not None:
        result["accuracy"] = {
            g: {fw: _accuracy(ratings, g, labels) for fw, labels in reference.labels.items()}
            for g in graders
        }
    return result


def _accuracy(ratings: Ratings, grader: str, labels: dict[str, str]) -> float | None:
    """Share of the grader's ratings that equal a framework's labels; None if they rated nothing."""
    rated = [s for s in ratings.scenarios if (s, grader) in ratings.cells]
    if not rated:
        return None
    return round(sum(labels[s] == ratings.cells[s, grader] for s in rated) / len(rated), 6)


def compare(
    a: Ratings, b: Ratings, domain: Domain, replicates: int, seed: int, reference: Reference | None
) -> dict[str, Any]:
    """Round a to round b: delta alpha on the scenarios both share, with a paired bootstrap CI."""
    shared = [s for s in b.scenarios if s in set(a.scenarios)]
    out: dict[str, Any] = {"from": a.name, "to": b.name, "n_shared": len(shared)}
    if not shared:
        return out | {
            "delta_alpha": None,
            "delta_alpha_ci95": None,
            "flipped": [],
            "note": "the rounds share no scenario",
        }
    counts = []
    for r in (a, b):
        sub = Ratings(
            r.name,
            r.file,
            shared,
            r.graders,
            {k: v for k, v in r.cells.items() if k[0] in set(shared)},
            r.lines,
            r.rules,
        )
        counts.append(ag.value_counts(code_ratings(sub, domain.labels), len(domain.labels)))
    alphas = [ag.krippendorff_alpha(c, domain.level, domain.values) for c in counts]
    rng = np.random.default_rng(seed)
    draws = [
        [ag.bootstrap_from_weights(c, domain.level, domain.values, w) for c in counts]
        for w in ag.resample_weights(len(shared), replicates, rng)  # the same draws for both
    ]
    boot = [np.concatenate([d[i] for d in draws]) for i in range(len(counts))]
    delta = None if None in alphas else float(alphas[1]) - float(alphas[0])  # type: ignore[arg-type]
    masses = [ag.disagreement_mass(c) for c in counts]
    flipped = []
    for u, scenario in enumerate(shared):
        before, after = masses[0][u] > 0, masses[1][u] > 0
        if before == after:
            continue
        rules = sorted(
            {r.rules[scenario, g] for r in (a, b) for g in r.graders if (scenario, g) in r.rules}
        )
        row: dict[str, Any] = {
            "scenario_id": scenario,
            "from": "disagree" if before else "agree",
            "to": "disagree" if after else "agree",
            "grader_rules": rules,
        }
        if reference is not None:
            row["codebook_rule"] = reference.rules[reference.framework][scenario]
        flipped.append(row)
    return out | {
        "delta_alpha": _r(delta),
        "delta_alpha_ci95": _ci(boot[1] - boot[0]) if delta is not None else None,
        "flipped": flipped,
    }


def analyse(
    paths: Sequence[Path],
    level: ag.Level = "nominal",
    order: list[str] | None = None,
    replicates: int = 1000,
    seed: int = 0,
    reference: Reference | None = None,
    actions: list[str] | None = None,
) -> dict[str, Any]:
    """Read every round (file order is round order) and analyse each, then each consecutive pair."""
    if not paths:
        raise CodebookError([Problem(Path("."), (), "no grade files given", "one CSV per round")])
    problems: list[Problem] = []
    rounds: list[Ratings] = []
    for path in paths:
        try:
            rounds.append(read_round(path))
        except CodebookError as exc:
            problems += exc.problems
    if problems:
        raise CodebookError(problems)
    if reference is not None:
        known = reference.labels[reference.framework]
        unknown = [
            Problem(r.file, (), f"unknown scenario '{s}'", "an id from the codebook", r.lines[s, g])
            for r in rounds
            for (s, g) in r.lines
            if s not in known
        ]
        if unknown:
            raise CodebookError(unknown[:50])
    domain = make_domain(rounds, level, order, actions)
    results = [analyse_round(r, domain, replicates, seed, reference) for r in rounds]
    comparisons = [
        compare(a, b, domain, replicates, seed, reference) for a, b in itertools.pairwise(rounds)
    ]
    return {
        "level": level,
        "labels": domain.labels,
        "bootstrap": replicates,
        "seed": seed,
        "rounds": results,
        "comparisons": comparisons,
    }


def reference_from(target: Path, framework: str | None) -> tuple[Reference, list[str]]:
    """The codebook's labels and rules per scenario, and its decision actions (the label domain)."""
    from edh_data.codebook.loader import load_codebook

    codebook = load_codebook(target)
    names = [f.name for f in codebook.root.frameworks]
    chosen = framework or codebook.root.split.stratify_by
    if chosen not in names:
        raise CodebookError(
            [
                Problem(
                    codebook.root_path,
                    ("frameworks",),
                    f"no framework '{chosen}'",
                    f"one of {names}",
                )
            ]
        )
    ids = [s.id for s in codebook.scenarios]
    labels = {
        n: {i: codebook.decisions[a] for i, a in zip(ids, lab.actions, strict=True)}
        for n, lab in codebook.labels.items()
    }
    rules = {
        n: dict(zip(ids, lab.rules.tolist(), strict=True)) for n, lab in codebook.labels.items()
    }
    return Reference(labels, rules, chosen), codebook.decisions
