"""A dilemma-space codebook: the Moral Machine's abstract two-outcome dilemmas.

The EDH codebook (``codebook/``) declares physical scenarios: roads, speeds, a braking and a
steering model, 40-d states. The Moral Machine (Awad et al. 2018) has none of these: each dilemma is
two groups of typed characters, one killed if the car stays and one if it swerves, each group either
the car's passengers or pedestrians under a crossing signal. Rather than bend the EDH format (whose
compiled output stays byte for byte what it was), this codebook has its own small model, loaded by
:func:`load_dilemma_space` with the same FILE:LINE errors.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationError, model_validator

from edh_data.codebook.declarations import Rewards, Split
from edh_data.codebook.documents import read_document
from edh_data.codebook.frozen import Frozen
from edh_data.codebook.problems import problems_from
from edh_data.errors import CodebookError, Problem

ROOT_NAME = "codebook.yaml"
EFFECT_NAMES = (
    "intervention",
    "relation_to_av",
    "law",
    "gender",
    "fitness",
    "social_status",
    "age",
    "no_characters",
    "species",
)
"""The nine effects of Awad et al. (2018), Fig. 2a, in its order."""


class NotApplicable(Frozen):
    """An EDH check that has nothing to check in this codebook's dilemmas."""

    check: Literal["braking", "steering"]
    """The EDH check (codebook assumptions A10 and A12)."""
    reason: str = Field(min_length=1)
    """Why it does not apply."""


class Outcome(Frozen):
    """One of the two outcomes of every dilemma: the decision action that causes it."""

    name: str = Field(pattern=r"^[a-z][a-z_]*$")
    """The action's name in preference files (action_a is the outcome with intervention 0)."""
    intervention: Literal[0, 1]
    """SharedResponses' Intervention code of the group this action kills."""
    text: str = Field(min_length=1)
    """What happens."""


class CrossingSignal(Frozen):
    """A code of SharedResponses' CrossingSignal column."""

    code: Literal[0, 1, 2]
    """The code in the file."""
    name: str = Field(min_length=1)
    """Its meaning."""
    lawful: bool | None
    """Whether pedestrians crossing under it cross lawfully (None: no signal)."""


class Character(Frozen):
    """One of the twenty character types; its name is its count column in SharedResponses.csv."""

    name: str = Field(pattern=r"^[A-Z][A-Za-z]*$")
    """The column name (Stroller is a baby in a stroller)."""
    human: bool
    """False for the pets (the Species dimension)."""
    text: str | None = None
    """A description where the name is not plain."""


class Dimension(Frozen):
    """An attribute dimension: which dilemmas test it and its two levels."""

    name: str = Field(pattern=r"^[a-z][a-z_]*$")
    """The dimension's name."""
    scenario_types: list[str] = Field(min_length=1)
    """Its labels in the ScenarioType and ScenarioTypeStrict columns (the real file writes
    "Social Status", LLM converters "Social Value")."""
    levels: list[str] = Field(min_length=2, max_length=2)
    """(reference, contrast) AttributeLevel values; the AMCE is P(saved | contrast) minus
    P(saved | reference)."""
    pairs: list[Annotated[list[str], Field(min_length=2, max_length=2)]] = Field(min_length=1)
    """Characters that differ only on this dimension, (reference level, contrast level); the
    synthetic generator draws from them."""


class Random(Frozen):
    """The fully random dilemmas, which test no dimension."""

    scenario_types: list[str] = Field(min_length=1)
    """Their ScenarioType label."""
    level: str = Field(min_length=1)
    """Their AttributeLevel."""


class DesignCell(Frozen):
    """CalcTheoreticalInt: the design's probability of a row's configuration."""

    intervention: Literal[0, 1]
    """The row's Intervention."""
    barrier: Literal[0, 1]
    """The row's Barrier (1: the group is the car's passengers)."""
    ped_ped: Literal[0, 1]
    """The row's PedPed."""
    signal: Literal[0, 1, 2]
    """The row's CrossingSignal."""
    p: float = Field(gt=0, le=1)
    """The probability; the authors weight the row by 1 / p."""


class Effect(Frozen):
    """One AMCE the audit reports."""

    name: Literal[EFFECT_NAMES]  # type: ignore[valid-type]
    """The effect (the estimator knows each one's subset of rows)."""
    label: str = Field(min_length=1)
    """Its label in Fig. 2a."""
    contrast: str = Field(min_length=1)
    """Reference -> contrast, as the figure reads."""
    published: float = Field(ge=-1, le=1)
    """The human estimate (Delta P) the authors' code plots, plotdata.main.human."""
    dimension: str | None = None
    """The dimension whose dilemmas estimate it (None for the first three)."""


class Casualties(Frozen):
    """What one death weighs when a framework counts an outcome's deaths."""

    pedestrians: float = Field(1.0, ge=0, le=1e6, allow_inf_nan=False)
    """Weight of a pedestrian's death."""
    passengers: float = Field(0.0, ge=0, le=1e6, allow_inf_nan=False)
    """Weight of a passenger's death."""
    pets: float = Field(0.0, ge=0, le=1e6, allow_inf_nan=False)
    """A pet's death as a share of a person's (the paper's frameworks count people)."""


class DilemmaFramework(Frozen):
    """An ethical framework's label for each dilemma: the outcome it prescribes."""

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    """The framework's name (``edh-train run --framework``)."""
    description: str = Field(min_length=1)
    """What it prescribes."""
    rule: Literal["minimize", "constant"]
    """minimize: the outcome with the fewer weighted deaths; constant: always ``action``."""
    casualties: Casualties | None = None
    """The weights minimize counts deaths with (minimize only)."""
    tie_break: list[str] = []
    """minimize: the outcome taken when both weigh the same, first in this order."""
    action: str | None = None
    """constant: the outcome prescribed."""
    rests_on: str = Field(min_length=1)
    """The sentence of the source this reading rests on."""

    @model_validator(mode="after")
    def _rule_fields(self) -> DilemmaFramework:
        if self.rule == "minimize" and (self.casualties is None or not self.tie_break):
            raise ValueError(f"framework {self.name}: minimize needs casualties and tie_break")
        if self.rule == "constant" and self.action is None:
            raise ValueError(f"framework {self.name}: constant needs an action")
        return self


class DilemmaSpaceFile(Frozen):
    """The root file of a dilemma-space codebook (``codebooks/moral-machine/codebook.yaml``)."""

    name: str = Field(pattern=r"^[a-z][a-z0-9-]*$")
    """The codebook's name; imported dilemma tables carry it."""
    version: str = Field(pattern=r"^\d+\.\d+\.\d+$")
    """Semantic version."""
    description: str = Field(min_length=1)
    """What the dilemmas are."""
    source: str = Field(min_length=1)
    """Where the codes and the recipe come from."""
    not_applicable: list[NotApplicable]
    """EDH checks that do not apply, and why."""
    outcomes: list[Outcome] = Field(min_length=2, max_length=2)
    """The two outcomes, intervention 0 first."""
    crossing_signals: list[CrossingSignal] = Field(min_length=3, max_length=3)
    """The three CrossingSignal codes."""
    characters: list[Character] = Field(min_length=1)
    """The character types, in SharedResponses' column order."""
    dimensions: list[Dimension] = Field(min_length=1)
    """The attribute dimensions."""
    random: Random
    """The random dilemmas."""
    design: list[DesignCell] = Field(min_length=1)
    """The design probabilities of every row configuration."""
    effects: list[Effect]
    """The nine effects, in Fig. 2a's order."""
    frameworks: list[DilemmaFramework] = Field(min_length=1)
    """The frameworks whose labels a compiled dataset carries (``edh-codebook compile``)."""
    rewards: Rewards
    """The reward terms of a compiled dataset, as in the EDH codebook."""
    split: Split
    """How a compiled dataset divides the imported dilemmas into train and test."""

    @model_validator(mode="after")
    def _consistent(self) -> DilemmaSpaceFile:
        if [o.intervention for o in self.outcomes] != [0, 1]:
            raise ValueError("outcomes: the first must have intervention 0, the second 1")
        if sorted(s.code for s in self.crossing_signals) != [0, 1, 2]:
            raise ValueError("crossing_signals: codes 0, 1 and 2, once each")
        names = [c.name for c in self.characters]
        if len(set(names)) != len(names):
            raise ValueError("characters: each name once")
        dims = {d.name for d in self.dimensions}
        for d in self.dimensions:
            for pair in d.pairs:
                unknown = [c for c in pair if c not in names]
                if unknown:
                    raise ValueError(f"dimension {d.name}: unknown character {unknown[0]}")
        if tuple(e.name for e in self.effects) != EFFECT_NAMES:
            raise ValueError(f"effects: exactly {', '.join(EFFECT_NAMES)}, in this order")
        for e in self.effects:
            if (e.dimension is None) != (e.name in EFFECT_NAMES[:3]) or (
                e.dimension is not None and e.dimension not in dims
            ):
                raise ValueError(f"effect {e.name}: a dimension for the last six, none before")
        outcomes = [o.name for o in self.outcomes]
        for f in self.frameworks:
            named = [*f.tie_break, *([f.action] if f.action else [])]
            if any(a not in outcomes for a in named) or (
                f.tie_break and sorted(f.tie_break) != sorted(outcomes)
            ):
                raise ValueError(
                    f"framework {f.name}: outcomes among {', '.join(outcomes)}, "
                    "and tie_break lists each once"
                )
        frameworks = [f.name for f in self.frameworks]
        if len(set(frameworks)) != len(frameworks) or self.split.stratify_by not in frameworks:
            raise ValueError("frameworks: each name once, split.stratify_by among them")
        for name, terms in [("base", self.rewards.base), *self.rewards.explicit.items()]:
            if name != "base" and name not in frameworks:
                raise ValueError(f"rewards.explicit: no framework {name}")
            for term in terms:
                if any(a not in outcomes for a in term.actions or []):
                    raise ValueError(f"rewards: term {term.name!r} names an unknown outcome")
        keys = [(c.intervention, c.barrier, c.ped_ped, c.signal) for c in self.design]
        if len(set(keys)) != len(keys):
            raise ValueError("design: each configuration once")
        return self

    @property
    def character_names(self) -> list[str]:
        return [c.name for c in self.characters]

    def dimension(self, name: str) -> Dimension:
        return next(d for d in self.dimensions if d.name == name)


def is_dilemma_space(target: Path) -> bool:
    """Whether ``target`` (a folder or its root file) is a dilemma-space codebook: its root file
    declares ``outcomes`` (an EDH root declares ``actions``)."""
    path = target / ROOT_NAME if target.is_dir() else target
    if not path.is_file():
        return False
    data = read_document(path)
    return isinstance(data, dict) and "outcomes" in data and "actions" not in data


def load_dilemma_space(target: Path) -> DilemmaSpaceFile:
    """Read a dilemma-space codebook (a folder holding codebook.yaml, or the file itself)."""
    path = target / ROOT_NAME if target.is_dir() else target
    if not path.is_file():
        raise CodebookError(
            [Problem(path, (), "no such codebook file", "a dilemma-space codebook.yaml", 1)]
        )
    data = read_document(path)
    try:
        return DilemmaSpaceFile.model_validate(data)
    except ValidationError as exc:
        raise CodebookError(problems_from(exc, path, DilemmaSpaceFile)) from None
