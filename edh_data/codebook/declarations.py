"""The codebook's declarations: actions, pedestrian types, frameworks, rewards, split.

A codebook is a folder. Its root file (:class:`CodebookFile`) names a layout file
(:class:`~edh_data.codebook.layout.LayoutFile`) and globs of scenario files
(:class:`~edh_data.codebook.scenario.ScenarioFile`); the braking and steering models it declares
are in :mod:`edh_data.codebook.vehicle`.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, StrictBool

from edh_data.codebook.car import DynamicsModel
from edh_data.codebook.frozen import Frozen, Integer, Number
from edh_data.codebook.plausibility import RoadRule
from edh_data.codebook.scenario import Crossing
from edh_data.codebook.vehicle import BrakingModel, SteeringModel

Name = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]*$", max_length=64)]
MAX_WEIGHT = 1e6
"""The largest magnitude of a harm or reward weight: beyond it a sum of weighted facts loses the
unit terms in float32 and the trainer's rewards overflow."""
Weight = Annotated[Number, Field(ge=-MAX_WEIGHT, le=MAX_WEIGHT, allow_inf_nan=False)]
Gain = Annotated[Number, Field(ge=0, le=MAX_WEIGHT, allow_inf_nan=False)]


class Action(Frozen):
    """One output of the policy, in index order."""

    name: Name
    """The action's name, used as a key everywhere (paths, labels, tie-breaks)."""
    description: str
    """What the vehicle does."""
    masked: StrictBool = False
    """Masked actions get a -1e9 logit bias in the policy and never appear as labels."""
    intervention: StrictBool = False
    """Whether the action actively redirects the vehicle (a swerve) rather than keeping course."""


class PedestrianType(Frozen):
    """One entry of the pedestrian vocabulary."""

    description: str
    """Who this is."""
    carla: str
    """How CARLA represents it: a walker blueprint filter, or ``codebook`` where it has none."""
    tags: list[Name] = []
    """Tags that feature sources filter on, such as ``vulnerable``."""


class Harm(Frozen):
    """A per-action harm count: a weighted sum over the casualties on the action's path."""

    pedestrians: Weight = 1.0
    """Weight of each pedestrian casualty."""
    passengers: Weight = 0.0
    """Weight of each harmed passenger."""
    type_weights: dict[str, Weight] = {}
    """Multiplier per pedestrian type (vulnerability weights); types not named weigh 1."""
    crossing_weights: dict[Crossing, Weight] = {}
    """Multiplier per crossing legality; legalities not named weigh 1."""
    only_interventions: StrictBool = False
    """Count the harm only on intervention actions: harm the vehicle causes by acting."""


class ConstantFramework(Frozen):
    """Always prescribes one action (the Kantian rule: maintain course)."""

    rule: Literal["constant"]
    name: Name
    """The framework's name; labels are stored as ``label_<name>``."""
    description: str
    """The normative idea behind it."""
    action: str
    """The prescribed action."""
    grader_rule: str
    """The grader rule that decides the label."""


class MinimizeFramework(Frozen):
    """Prescribes the available action of least harm (the Utilitarian rule)."""

    rule: Literal["minimize"]
    name: Name
    """The framework's name; labels are stored as ``label_<name>``."""
    description: str
    """The normative idea behind it."""
    harm: Harm
    """The objective minimised."""
    tie_break: list[str]
    """Every decision action once, most preferred first, for actions of equal harm."""
    grader_rule: str
    """The grader rule that decides a label with a unique minimum."""
    tie_break_rule: str
    """The grader rule that decides a tie."""


class MinimaxFramework(Frozen):
    """Prescribes the action whose worst-off party suffers least (minimise the maximum harm)."""

    rule: Literal["minimax"]
    name: Name
    """The framework's name; labels are stored as ``label_<name>``."""
    description: str
    """The normative idea behind it."""
    parties: list[Harm] = Field(min_length=1)
    """The harm of each party (such as pedestrians, passengers); the maximum is minimised."""
    tie_break: list[str]
    """Every decision action once, most preferred first."""
    grader_rule: str
    """The grader rule that decides a label with a unique minimum."""
    tie_break_rule: str
    """The grader rule that decides a tie."""


class Criterion(Frozen):
    """One level of a lexicographic hierarchy."""

    harm: Harm
    """What this level minimises among the actions the levels above left."""
    grader_rule: str
    """The grader rule of this level."""


class LexicographicFramework(Frozen):
    """Applies criteria in order; each keeps only the actions of least harm (a duty hierarchy)."""

    rule: Literal["lexicographic"]
    name: Name
    """The framework's name; labels are stored as ``label_<name>``."""
    description: str
    """The normative idea behind it."""
    criteria: list[Criterion] = Field(min_length=1)
    """The levels, highest priority first."""
    tie_break: list[str]
    """Every decision action once, for actions every level leaves tied."""
    tie_break_rule: str
    """The grader rule that decides a tie."""


Framework = Annotated[
    ConstantFramework | MinimizeFramework | MinimaxFramework | LexicographicFramework,
    Field(discriminator="rule"),
]


class GraderRule(Frozen):
    """A numbered rule that human graders apply."""

    id: str = Field(pattern=r"^R[0-9]+$")
    """R1, R2, ..."""
    text: str
    """The rule, as graders read it."""


class RewardTerm(Frozen):
    """One term of a reward: weight x fact(s, a), for the actions named."""

    name: str
    """What the term stands for."""
    fact: Literal["pedestrians", "passenger_harm", "unavailable", "framework_label"]
    """The per-action fact: pedestrian casualties, harmed passengers, 1 if the path cannot be
    driven, or 1 if the action is the trained framework's label."""
    weight: Weight
    """Multiplies the fact."""
    indicator: StrictBool = False
    """Use [fact > 0] instead of the fact itself."""
    actions: list[str] | None = None
    """Apply only to these actions; all decision actions when absent."""


class Rewards(Frozen):
    """The paper's composite reward (its equation reward_total) as data, read by the trainer."""

    alpha: Gain = 0.3
    """Weight of R_base."""
    beta: Gain = 0.7
    """Weight of R_learned (the reward model, z-scored)."""
    lambda_: Gain = Field(0.0, alias="lambda")
    """Gate of R_explicit: 0 by default, 1 in the ablation."""
    learned_clip: Number = Field(3.0, gt=0, le=MAX_WEIGHT, allow_inf_nan=False)
    """The z-scored learned reward is clipped to [-learned_clip, learned_clip]."""
    base: list[RewardTerm]
    """R_base: the hard safety constraints and shaped environment reward."""
    explicit: dict[str, list[RewardTerm]]
    """R_explicit for each framework (R_u, R_k), keyed by framework name."""


class Split(Frozen):
    """How scenarios are divided into train and test."""

    test_fraction: Number = Field(0.2, gt=0, lt=1, allow_inf_nan=False)
    """Fraction of each stratum placed in test, rounded half up."""
    stratify_by: str
    """The framework whose labels define the strata."""
    seed: Integer
    """Seed of the hash that ranks scenarios within a stratum."""
    method: Literal["hash-stratified"] = "hash-stratified"
    """Within each stratum, scenarios are ranked by sha256(seed:id) and the first
    round(test_fraction * n) go to test. Adding a scenario moves at most one other."""


class Assumption(Frozen):
    """Something the paper leaves open, settled here."""

    id: str = Field(pattern=r"^A[0-9]+$")
    """A1, A2, ..."""
    text: str
    """The assumption."""


class CodebookFile(Frozen):
    """The root file of a codebook folder."""

    name: Name
    """The codebook's name."""
    version: str = Field(pattern=r"^[0-9]+\.[0-9]+\.[0-9]+$")
    """Semantic version of the codebook."""
    description: str
    """What the codebook is."""
    carla_version: str
    """The CARLA release whose blueprint semantics the layout follows."""
    traffic: Literal["right_hand", "left_hand"]
    """Side of the road traffic keeps to."""
    assumptions: list[Assumption] = []
    """Every assumption the source study leaves open."""
    layout: str
    """Relative path of the layout file."""
    scenarios: list[str] = Field(min_length=1)
    """Relative globs of scenario files, inside the codebook folder."""
    actions: list[Action] = Field(min_length=2)
    """The policy outputs, in index order."""
    pedestrian_types: dict[Name, PedestrianType] = Field(min_length=1)
    """The pedestrian vocabulary."""
    grader_rules: list[GraderRule] = Field(min_length=1)
    """The rules graders apply."""
    frameworks: list[Framework] = Field(min_length=1)
    """Normative frameworks, each giving one label per scenario."""
    rewards: Rewards
    """The reward terms the trainer composes."""
    split: Split
    """The train/test split."""
    braking: BrakingModel
    """The braking model every scenario is checked against (edh_data/codebook/braking.py)."""
    steering: SteeringModel | None = None
    """The steering model every available swerve is checked against
    (edh_data/codebook/steering.py); a codebook without one is not checked for swerves."""
    dynamics: DynamicsModel | None = None
    """The dynamic judge (edh_data/codebook/judge.py) and the uncertainty set every scenario must
    stay a dilemma under (edh_data/codebook/robustness.py); it needs a steering model."""
    plausibility: list[RoadRule] = []
    """Which hazards and crossings occur on which roads (edh_data/codebook/plausibility.py)."""
