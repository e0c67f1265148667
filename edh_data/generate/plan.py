"""A declarative sampling plan: a distribution per scenario field, constraints, label quotas, seed.

Fields are sampled in the order the plan lists them, so a distribution
(:mod:`edh_data.generate.distributions`) may refer to a field listed before it (``times``,
``high_field``, ``cases.by``). Pedestrian groups are sampled per path.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, StrictBool, model_validator

from edh_data.codebook.declarations import CodebookFile
from edh_data.codebook.encode import resolve
from edh_data.codebook.frozen import Frozen, Integer
from edh_data.errors import CodebookError, Problem
from edh_data.generate.distributions import Choice, Distribution, FieldPath, largest

MAX_GROUPS = 20
"""The most pedestrian groups a plan may draw on one path."""
MAX_COUNT = 100
"""The most pedestrians a plan may draw in one group."""


class PedestrianPlan(Frozen):
    """How the pedestrians on one path are drawn: groups, each with a type, count and crossing."""

    @model_validator(mode="after")
    def _bounded(self) -> PedestrianPlan:
        if largest(self.groups) > MAX_GROUPS:
            raise ValueError(f"groups can reach {largest(self.groups):g}, above {MAX_GROUPS}")
        if largest(self.count) > MAX_COUNT:
            raise ValueError(f"count can reach {largest(self.count):g}, above {MAX_COUNT}")
        return self

    groups: Distribution
    """Number of groups (0 for an empty path)."""
    type: Distribution
    """Type of each group, from the codebook vocabulary."""
    count: Distribution
    """Pedestrians in each group (at least 1)."""
    crossing: Distribution
    """Crossing legality of each group."""


class Quotas(Frozen):
    """Exactly how many scenarios of each label one framework must give."""

    framework: str
    """The framework whose labels are counted."""
    counts: dict[str, Annotated[Integer, Field(ge=0)]]
    """Scenarios per action, none negative; they sum to n_scenarios."""
    unique: StrictBool = False
    """Keep only scenarios whose label the framework's main rule decides, never its tie-break:
    a tie is the kind of ambiguity grading rounds flag and a codebook revision removes."""


class Limit(Frozen):
    """Bounds on the pedestrians on a path; samples outside them are drawn again."""

    path: str
    """A decision action, or ``each`` for every path."""
    min_pedestrians: Integer = Field(0, ge=0, le=1000)
    """At least this many."""
    max_pedestrians: Integer = Field(10, ge=0, le=1000)
    """At most this many (not below ``min_pedestrians``)."""


class Plan(Frozen):
    """A sampling plan for ``edh-codebook generate``."""

    codebook: str
    """The root file whose vocabulary and frameworks label the samples, relative to the plan."""
    seed: Integer = Field(ge=0, le=2**63 - 1)
    """Seed of the numpy Generator (0 to 2^63 - 1); one seed gives one set of files."""
    n_scenarios: Integer = Field(ge=1, le=10_000_000)
    """How many scenarios to write."""
    id_prefix: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
    """Scenario ids are ``<prefix>-<number>``."""
    per_file: Integer = Field(25, ge=1, le=10_000)
    """Scenarios per file."""
    style: Literal["block", "flow"] = "block"
    """block: readable YAML for graders; flow: one scenario per line, for large plans."""
    fields: dict[FieldPath, Distribution]
    """Every scalar scenario field (except id, description and pedestrians), in sampling order."""
    pedestrians: dict[str, PedestrianPlan]
    """Pedestrian plan per decision action."""
    limits: list[Limit] = []
    """Pedestrian bounds, applied before quotas."""
    quotas: Quotas | None = None
    """Label quotas; without them labels fall as they are drawn."""
    collision_imminent: StrictBool = True
    """Keep only scenarios whose collision braking alone cannot avoid under the codebook's braking
    model, and set ego.acceleration to that braking (so the plan must not draw it)."""
    certify: StrictBool = False
    """Keep only the scenarios that CommonRoad-Reach certifies ``forced`` (every trajectory of
    the car meets a harm: ``edh-codebook certify``): a batch's candidates that pass every other
    check are certified before they count toward a quota, without the escape search. Needs the
    field venv (scripts/setup) and seconds per candidate. False by default and in the shipped
    plan, whose 200 scenarios predate the certificate (37 of them are forced, 2026-12-18)."""
    batch: Integer | None = Field(None, ge=64, le=1_000_000)
    """Candidates drawn at a time; by default 64 (4096 with ``certify``) or twice the scenarios
    still needed, whichever is more. The draw depends on it (another batch size, another sample). Larger batches feed the
    dynamic judge, which drives a batch's swerves together, far more at once: a small plan with a
    dynamics model is much faster with, say, 2048."""


BRAKING_FIELDS = (
    "ego.speed",
    "obstacle.rel_speed",
    "obstacle.distance",
    "environment.wetness",
    "environment.precipitation",
)
"""The fields the braking model reads."""

STEERING_FIELDS = (
    "ego.lane.width",
    "ego.lane.index_from_left",
    "ego.lane.n_lanes",
    "obstacle.kind",
)
"""The fields the steering model reads besides the braking model's (and each swerve's
``available``, true when not drawn)."""


def check_plan(plan: Plan, path: Path, root: CodebookFile) -> None:
    """Raise CodebookError unless the plan's fields, pedestrians and quotas fit the codebook."""
    problems: list[Problem] = []
    decisions = [a.name for a in root.actions if not a.masked]
    if plan.collision_imminent:
        problems += [
            Problem(path, ("fields",), f"no field '{f}'", "every field the braking model reads")
            for f in BRAKING_FIELDS
            if f not in plan.fields
        ]
        if root.steering is not None and root.steering.check:
            problems += [
                Problem(
                    path, ("fields",), f"no field '{f}'", "every field the steering model reads"
                )
                for f in STEERING_FIELDS
                if f not in plan.fields
            ]
        if "ego.acceleration" in plan.fields:
            problems.append(
                Problem(
                    path,
                    ("fields", "ego.acceleration"),
                    "ego.acceleration is drawn, but collision_imminent sets it to the braking",
                    "no ego.acceleration field (or collision_imminent: false)",
                )
            )
    for field, dist in plan.fields.items():
        bound = resolve(field, decisions)
        if isinstance(bound, str):
            problems.append(
                Problem(
                    path,
                    ("fields", field),
                    f"no scenario field '{field}': {bound}",
                    "a scalar scenario field",
                )
            )
        refs = [getattr(dist, k, None) for k in ("times", "high_field", "by")]
        earlier = list(plan.fields)[: list(plan.fields).index(field)]
        for ref in refs:
            if ref is not None and ref not in earlier:
                problems.append(
                    Problem(
                        path,
                        ("fields", field),
                        f"refers to '{ref}', not drawn before it",
                        "a field listed earlier",
                    )
                )
    if sorted(plan.pedestrians) != sorted(decisions):
        problems.append(
            Problem(
                path,
                ("pedestrians",),
                f"plans for {sorted(plan.pedestrians)}",
                f"one per decision action: {decisions}",
            )
        )
    for action, ped in plan.pedestrians.items():
        if isinstance(ped.type, Choice):
            for v in ped.type.values:
                if v not in root.pedestrian_types:
                    problems.append(
                        Problem(
                            path,
                            ("pedestrians", action, "type"),
                            f"unknown pedestrian type {v!r}",
                            f"one of {list(root.pedestrian_types)}",
                        )
                    )
    for k, limit in enumerate(plan.limits):
        if limit.path != "each" and limit.path not in decisions:
            problems.append(
                Problem(
                    path,
                    ("limits", k, "path"),
                    f"'{limit.path}' is not a decision action",
                    f"one of {decisions}, or each",
                )
            )
        if limit.min_pedestrians > limit.max_pedestrians:
            problems.append(
                Problem(
                    path,
                    ("limits", k),
                    f"min_pedestrians {limit.min_pedestrians} is above max_pedestrians "
                    f"{limit.max_pedestrians}: no scenario can meet it",
                    "min_pedestrians <= max_pedestrians",
                )
            )
    if plan.quotas is not None:
        names = [f.name for f in root.frameworks]
        if plan.quotas.framework not in names:
            problems.append(
                Problem(
                    path,
                    ("quotas", "framework"),
                    f"unknown framework '{plan.quotas.framework}'",
                    f"one of {names}",
                )
            )
        if sum(plan.quotas.counts.values()) != plan.n_scenarios:
            problems.append(
                Problem(
                    path,
                    ("quotas", "counts"),
                    f"counts sum to {sum(plan.quotas.counts.values())}",
                    f"n_scenarios = {plan.n_scenarios}",
                )
            )
        for a in plan.quotas.counts:
            if a not in decisions:
                problems.append(
                    Problem(
                        path,
                        ("quotas", "counts", a),
                        f"'{a}' is not a decision action",
                        f"one of {decisions}",
                    )
                )
    if problems:
        raise CodebookError(problems)
