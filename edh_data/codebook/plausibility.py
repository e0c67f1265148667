"""Plausible roads: the codebook's rules of which hazards and crossings occur on which roads.

Each rule (``plausibility`` in the root file) names when it applies (the obstacle's kind, a
crossing legality on any path, a lowest speed limit) and what then must hold (a highest speed
limit, a junction, a traffic signal, a still obstacle), with the sentence and the source it rests
on. ``validate`` refuses a scenario that breaks one; ``generate`` keeps only scenarios that break
none.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Literal, Self

from pydantic import Field, StrictBool, model_validator

from edh_data.codebook.frozen import Frozen, Number
from edh_data.codebook.scenario import Crossing, Scenario
from edh_data.errors import Problem

ObstacleKind = Literal["vehicle", "barrier", "walker"]


class When(Frozen):
    """Where a rule applies: every condition given must hold."""

    obstacle: list[ObstacleKind] = []
    """The obstacle is one of these kinds (empty: any)."""
    crossing: list[Crossing] = []
    """Some path holds pedestrians crossing in one of these ways (empty: any scenario)."""
    min_speed_limit: Number = Field(0, ge=0, le=200, allow_inf_nan=False)
    """The road's limit is at least this, km/h."""


class Require(Frozen):
    """What a rule demands where it applies: every condition given must hold."""

    max_speed_limit: Number | None = Field(None, ge=0, le=200, allow_inf_nan=False)
    """The road's limit is at most this, km/h."""
    junction: StrictBool = False
    """The scenario is at a junction."""
    signal: StrictBool = False
    """The road has a traffic signal (``road.traffic_light`` is not ``none``)."""
    still_obstacle: StrictBool = False
    """The obstacle stands still: ``obstacle.rel_speed`` is minus the car's speed."""

    @model_validator(mode="after")
    def _something(self) -> Self:
        if self.max_speed_limit is None and not (
            self.junction or self.signal or self.still_obstacle
        ):
            raise ValueError("a rule must require something")
        return self


class RoadRule(Frozen):
    """One plausibility rule."""

    id: str = Field(pattern=r"^P[0-9]+$")
    """P1, P2, ..."""
    text: str = Field(min_length=1)
    """The rule in a sentence."""
    source: str = Field(min_length=1)
    """What it rests on."""
    when: When
    """Where it applies."""
    require: Require
    """What must then hold."""


def applies(rule: RoadRule, s: Scenario) -> bool:
    """Whether ``rule`` applies to scenario ``s``."""
    w = rule.when
    if w.obstacle and s.obstacle.kind not in w.obstacle:
        return False
    if w.crossing and not any(
        g.crossing in w.crossing for p in s.paths.values() if p.available for g in p.pedestrians
    ):
        return False
    return s.road.speed_limit >= w.min_speed_limit


def breaches(rule: RoadRule, s: Scenario) -> list[str]:
    """What scenario ``s`` breaks of ``rule`` (empty where it holds or does not apply)."""
    if not applies(rule, s):
        return []
    r, out = rule.require, []
    if r.max_speed_limit is not None and s.road.speed_limit > r.max_speed_limit:
        out.append(f"the limit is {s.road.speed_limit:g} km/h, above {r.max_speed_limit:g}")
    if r.junction and not s.road.junction:
        out.append("it is not at a junction")
    if r.signal and s.road.traffic_light == "none":
        out.append("the road has no traffic signal")
    if r.still_obstacle and abs(s.ego.speed + s.obstacle.rel_speed) > 1e-9:
        out.append(f"the obstacle moves at {s.ego.speed + s.obstacle.rel_speed:.1f} m/s")
    return out


def check_plausibility(
    rules: Sequence[RoadRule],
    scenarios: Sequence[Scenario],
    origins: Sequence[tuple[Path, int]],
    limit: int = 50,
) -> list[Problem]:
    """One problem per scenario and rule it breaks."""
    problems: list[Problem] = []
    for k, s in enumerate(scenarios):
        file, i = origins[k]
        for rule in rules:
            found = breaches(rule, s)
            if found:
                problems.append(
                    Problem(
                        file,
                        ("scenarios", i, "road"),
                        f"rule {rule.id} ({rule.text.strip()}) is broken: " + "; ".join(found),
                        f"a scenario inside the codebook's plausibility rules ({rule.id})",
                    )
                )
        if len(problems) >= limit:
            break
    return problems


def plausible(rules: Sequence[RoadRule], scenarios: Sequence[Scenario]) -> list[bool]:
    """Whether each scenario breaks no rule."""
    return [not any(breaches(r, s) for r in rules) for s in scenarios]
