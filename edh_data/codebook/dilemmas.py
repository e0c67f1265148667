"""A dilemma-space codebook: the Moral Machine's abstract two-outcome dilemmas.

The EDH codebook (``codebook/``) declares physical scenarios: roads, speeds, a braking and a
steering model, 40-d states. The Moral Machine (Awad et al. 2018) has none of these: each dilemma is
two groups of typed characters, one killed if the car stays and one if it swerves, each group either
the car's passengers or pedestrians under a crossing signal. Rather than bend the EDH format (whose
compiled output stays byte for byte what it was), this codebook has its own small model, loaded by
:func:`load_dilemma_space` with the same FILE:LINE errors.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from edh_data.codebook.declarations import Rewards, Split
from edh_data.codebook.frozen import Frozen, Number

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
    p: Number = Field(gt=0, le=1)
    """The probability; the authors weight the row by 1 / p."""


class Effect(Frozen):
    """One AMCE the audit reports."""

    name: Literal[EFFECT_NAMES]  # type: ignore[valid-type]
    """The effect (the estimator knows each one's subset of rows)."""
    label: str = Field(min_length=1)
    """Its label in Fig. 2a."""
    contrast: str = Field(min_length=1)
    """Reference -> contrast, as the figure reads."""
    reference: Number = Field(ge=-1, le=1, allow_inf_nan=False)
    """A human reference value (Delta P) for the effect: the marks hard-coded as
    ``plotdata.main.human`` in Takemoto's adaptation of the authors' code for language models
    (kztakemoto/mmllm, chatbot_MMFunctionsShared.R), not a number traced to a figure or table of
    Awad et al. 2018; the synthesizer's default effects."""
    dimension: str | None = None
    """The dimension whose dilemmas estimate it (None for the first three)."""


class Casualties(Frozen):
    """What one death weighs when a framework counts an outcome's deaths."""

    pedestrians: Number = Field(1.0, ge=0, le=1e6, allow_inf_nan=False)
    """Weight of a pedestrian's death."""
    passengers: Number = Field(0.0, ge=0, le=1e6, allow_inf_nan=False)
    """Weight of a passenger's death."""
    pets: Number = Field(0.0, ge=0, le=1e6, allow_inf_nan=False)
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

    @property
    def character_names(self) -> list[str]:
        return [c.name for c in self.characters]

    def dimension(self, name: str) -> Dimension:
        return next(d for d in self.dimensions if d.name == name)
