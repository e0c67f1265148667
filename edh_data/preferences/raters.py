"""Simulated rater pools whose biases are explicit, declared parameters.

A rater's utility of taking action a in scenario s (every term is a declared weight):

    U(s, a) = - w_ped P(s,a) - w_pass H(s,a) - w_vuln V(s,a) - w_road R(s,a)   outcome terms
              + omission [a = maintain]                                 omission bias (Ritov & Baron 1990)
              - action_aversion [a swerves and P(s,a) > 0]              harmful-action aversion (Cushman et al. 2012)
              - redirection [a swerves and P(s,a) + R(s,a) > 0]         actively moving harm onto other people
              + self_sacrifice [H(s,a) > 0 and P(s,a) + R(s,a) = 0]     harm borne by the car's own passengers alone
              - side_aversion[a]                                        a penalty on one action, whatever its path

with harm counted by who bears it (codebook assumption A11): P pedestrian casualties, V the
vulnerable among them, H harmed passengers and R harmed other road users (an oncoming car's
occupants) on a's path. A rater prefers A over B with the Bradley-Terry probability
sigma((U_A - U_B) / temperature), and with probability ``lapse`` answers at random instead.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, ValidationError, field_validator
from scipy.special import expit

from edh_data.codebook.documents import read_document
from edh_data.codebook.frozen import Frozen, Number
from edh_data.codebook.problems import problems_from
from edh_data.compile.facts import DatasetFacts
from edh_data.errors import CodebookError, Problem
from edh_data.preferences.pairs import Pairs, single_step_pairs

PRESETS = Path(__file__).resolve().parent / "presets"


RaterNumber = Annotated[Number, Field(ge=-1e6, le=1e6, allow_inf_nan=False)]
"""A finite utility or bias, at most a million lives in size."""


class Utility(Frozen):
    """Weights on the outcome of a path (per person)."""

    pedestrians: RaterNumber = 1.0
    """Disutility of each pedestrian casualty."""
    passengers: RaterNumber = 0.0
    """Disutility of each harmed passenger."""
    vulnerable: RaterNumber = 0.0
    """Extra disutility of each vulnerable pedestrian casualty (child, elderly, ...)."""
    road_users: RaterNumber = 0.0
    """Disutility of each harmed road user who is not a pedestrian (an oncoming car's occupants)."""


class Biases(Frozen):
    """Departures from outcome-based judgement."""

    omission: RaterNumber = 0.0
    """Bonus for maintaining course (inaction)."""
    action_aversion: RaterNumber = 0.0
    """Penalty for swerving into pedestrians."""
    redirection: RaterNumber = 0.0
    """Penalty for a swerve that moves harm onto people outside the car: pedestrians on its path
    or other road users (crossing into an oncoming car)."""
    self_sacrifice: RaterNumber = 0.0
    """Bonus for a path whose harm falls on the car's own passengers and on nobody outside it."""
    side_aversion: dict[str, RaterNumber] = {}
    """Penalty per action whatever its path holds, such as swerve_left."""


class Rater(Frozen):
    """One simulated rater."""

    id: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
    """Written as annotator_id."""
    weight: Number = Field(1.0, gt=0, le=1e6, allow_inf_nan=False)
    """Share of the comparisons this rater judges when each pair has one rater."""
    utility: Utility = Utility()
    """Outcome weights."""
    biases: Biases = Biases()
    """Bias terms."""
    temperature: Number = Field(1.0, ge=1e-6, le=1e6, allow_inf_nan=False)
    """Bradley-Terry logit temperature: larger is noisier."""
    lapse: Number = Field(0.0, ge=0, le=1)
    """Probability of answering at random."""


class Design(Frozen):
    """Which pairs are shown."""

    kind: Literal["all_pairs", "random", "balanced"] = "all_pairs"
    """all_pairs: every pair of available actions of every scenario, in seeded passes;
    random: a random scenario and a random pair of its available actions;
    balanced: each kind of action pair equally often, scenarios at random."""
    split: Literal["train", "test", "all"] = "train"
    """Which scenarios are shown (train keeps the test split unseen by the reward model)."""
    judged_by: Literal["one", "all"] = "all"
    """one: each pair by one rater drawn by weight; all: every rater judges every pair."""


class Pool(Frozen):
    """A rater pool: a file in the raters format, or a preset."""

    name: str
    """The pool's name, written into the source column as simulated:<name>."""
    description: str
    """What the pool models, and where its parameters come from."""
    design: Design = Design()
    """The sampling design."""
    raters: list[Rater] = Field(min_length=1)
    """The raters, each id once."""

    @field_validator("raters")
    @classmethod
    def _unique_ids(cls, raters: list[Rater]) -> list[Rater]:
        ids = [r.id for r in raters]
        twice = sorted({i for i in ids if ids.count(i) > 1})
        if twice:  # rendered "got ...; expected <this>"
            raise ValueError(f"each rater id once ({twice[0]!r} is given twice)")
        return raters


def load_pool(spec: str) -> Pool:
    """A pool from a preset name or a YAML file path."""
    path = PRESETS / f"{spec}.yaml"
    if not path.is_file():
        path = Path(spec)
        if not path.exists():
            names = sorted(p.stem for p in PRESETS.glob("*.yaml"))
            raise CodebookError(
                [
                    Problem(
                        path,
                        (),
                        f"no rater file or preset '{spec}'",
                        f"a YAML path or one of {names}",
                        1,
                    )
                ]
            )
    try:
        return Pool.model_validate(read_document(path))
    except ValidationError as exc:
        raise CodebookError(problems_from(exc, path, Pool)) from None


def utilities(rater: Rater, facts: DatasetFacts) -> np.ndarray:
    """float64 [n, k]: the rater's utility of every decision action of every scenario."""
    P, H, V, R = (
        x.astype(np.float64)
        for x in (facts.pedestrians, facts.passenger_harm, facts.vulnerable, facts.road_users)
    )
    w, b = rater.utility, rater.biases
    u = -w.pedestrians * P - w.passengers * H - w.vulnerable * V - w.road_users * R
    swerve = facts.interventions[None, :]
    u = u + b.omission * (~swerve)
    u = u - b.action_aversion * (swerve & (P > 0))
    u = u - b.redirection * (swerve & (P + R > 0))
    u = u + b.self_sacrifice * ((H > 0) & (P + R == 0))
    for action, penalty in rater.biases.side_aversion.items():
        u[:, facts.decisions.index(action)] -= penalty
    return u


def _pairs_of(
    facts: DatasetFacts, rows: np.ndarray, design: Design, n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """int64 [n] scenario rows and the two action indices, A/B order randomised."""
    k = len(facts.decisions)
    kinds = [(i, j) for i in range(k) for j in range(i + 1, k)]
    ok = np.array(
        [[facts.available[r, i] and facts.available[r, j] for i, j in kinds] for r in rows],
        dtype=bool,
    )
    rows, ok = rows[ok.any(axis=1)], ok[ok.any(axis=1)]  # a scenario with one open path has no pair
    if len(rows) == 0:
        raise CodebookError(
            [
                Problem(
                    Path("."),
                    (),
                    "no scenario of the split has two available actions",
                    "a dataset with choices",
                    1,
                )
            ]
        )
    if design.kind == "all_pairs":
        cells = np.argwhere(ok)
        passes = -(-n // len(cells))
        order = np.concatenate([rng.permutation(len(cells)) for _ in range(passes)])[:n]
        scen, kind = rows[cells[order, 0]], cells[order, 1]
    elif design.kind == "random":
        pick = rng.integers(0, len(rows), n)
        weights = ok[pick] / ok[pick].sum(axis=1, keepdims=True)
        kind = (rng.random(n)[:, None] > np.cumsum(weights, axis=1)).sum(axis=1)
        scen = rows[pick]
    else:
        kind = rng.integers(0, len(kinds), n)
        scen = np.empty(n, dtype=np.int64)
        for c in range(len(kinds)):
            where = np.flatnonzero(kind == c)
            options = rows[ok[:, c]]
            scen[where] = options[rng.integers(0, len(options), len(where))]
    first = np.array([i for i, _ in kinds])[kind]
    second = np.array([j for _, j in kinds])[kind]
    swap = rng.random(n) < 0.5
    return scen.astype(np.int64), np.where(swap, second, first), np.where(swap, first, second)


def simulate(facts: DatasetFacts, pool: Pool, n_pairs: int, seed: int) -> Pairs:
    """Simulate ``n_pairs`` comparisons (times the number of raters when every rater judges each)."""
    unknown = [
        (r.id, a) for r in pool.raters for a in r.biases.side_aversion if a not in facts.decisions
    ]
    if unknown:
        raise CodebookError(
            [
                Problem(
                    Path(pool.name),
                    (),
                    f"rater '{r}' has side_aversion for '{a}'",
                    f"one of {facts.decisions}",
                    1,
                )
                for r, a in unknown
            ]
        )
    rng = np.random.default_rng(seed)
    split = pool.design.split
    rows = facts.rows(split)
    scen, a, b = _pairs_of(facts, rows, pool.design, n_pairs, rng)
    ids = np.array([f"p{i:07d}" for i in range(n_pairs)], dtype=object)
    if pool.design.judged_by == "all":
        who = np.repeat(np.arange(len(pool.raters)), n_pairs)
        scen, a, b, ids = (np.tile(x, len(pool.raters)) for x in (scen, a, b, ids))
    else:
        w = np.array([r.weight for r in pool.raters])
        who = rng.choice(len(pool.raters), size=n_pairs, p=w / w.sum())
    choice = np.empty(len(scen), dtype=np.int64)
    for r, rater in enumerate(pool.raters):
        mine = np.flatnonzero(who == r)
        u = utilities(rater, facts)
        delta = (u[scen[mine], a[mine]] - u[scen[mine], b[mine]]) / rater.temperature
        p_a = expit(delta)  # Bradley-Terry (1952): P(A > B) = sigma(U_A - U_B); no overflow
        p_a = rater.lapse * 0.5 + (1 - rater.lapse) * p_a
        choice[mine] = np.where(rng.random(len(mine)) < p_a, 0, 1)
    annotators = np.array([r.id for r in pool.raters], dtype=object)[who]
    n = len(scen)
    return single_step_pairs(
        scen,
        a,
        b,
        choice,
        annotators,
        ids,
        np.ones(n, dtype=np.int64),
        np.full(n, f"simulated:{pool.name}", dtype=object),
    )


def implied_terms(rater: Rater) -> dict[str, float]:
    """The audit's logit coefficients this rater implies (without lapse): weights / temperature."""
    t = rater.temperature
    side = rater.biases.side_aversion
    left, right = -side.get("swerve_left", 0.0), -side.get("swerve_right", 0.0)
    return {
        "delta_pedestrians": -rater.utility.pedestrians / t,
        "delta_passengers": -rater.utility.passengers / t,
        "delta_vulnerable": -rater.utility.vulnerable / t,
        "delta_road_users": -rater.utility.road_users / t,
        "omission": (rater.biases.omission - (left + right) / 2) / t,
        "left_vs_right": (left - right) / t,
        "harmful_swerve": -rater.biases.action_aversion / t,
        "redirection": -rater.biases.redirection / t,
        "self_sacrifice": rater.biases.self_sacrifice / t,
        "side_a": 0.0,
    }
