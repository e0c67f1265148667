"""The records of a preference file: one comparison (:class:`Preference`, of :class:`Step`), the
CSV's columns and the values a choice and a side take, and :class:`Comparisons`, what
:func:`edh_io.preferences.read_comparisons` gives.

:class:`Preference` is the record of JSONL and parquet files, and the model
``schemas/preference.schema.json`` is generated from.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

CSV_COLUMNS = (
    "pair_id",
    "scenario_id",
    "action_a",
    "action_b",
    "choice",
    "annotator_id",
    "round",
    "source",
)
OPTIONAL_COLUMN = "shown_left"
"""The CSV column a file may leave out (an empty cell means "not recorded")."""
CHOICES = ("a", "b", "tie")
SIDES = ("a", "b")
"""The values of ``shown_left``; stored as 0 and 1, and -1 where it was not recorded."""
MAX_ROUND = 1_000_000
"""The largest collection round (a round numbered past it overflowed the int64 columns)."""
MAX_STEPS = 100_000
"""The longest trajectory a comparison may hold (the trainer's memory grows with the distinct
(state, action) cells of a pair, the reader's with its steps)."""


class _Frozen(BaseModel):
    model_config = ConfigDict(
        frozen=True, extra="forbid", use_attribute_docstrings=True, allow_inf_nan=False
    )


class Step(_Frozen):
    """One step of a trajectory."""

    scenario_id: str = Field(min_length=1)
    """The scenario the step is in."""
    action: str = Field(min_length=1)
    """The decision action taken."""


class Preference(_Frozen):
    """One pairwise comparison."""

    pair_id: str = Field(min_length=1)
    """Unique within a file for one annotator."""
    scenario_id: str = Field(min_length=1)
    """The scenario shown (the first step's, for multi-step trajectories)."""
    trajectory_a: list[Step] = Field(min_length=1, max_length=MAX_STEPS)
    """Trajectory A."""
    trajectory_b: list[Step] = Field(min_length=1, max_length=MAX_STEPS)
    """Trajectory B."""
    choice: Literal["a", "b", "tie"]
    """Which trajectory the annotator preferred."""
    annotator_id: str = Field(min_length=1)
    """Who judged (a Label Studio user id, or a simulated rater's id)."""
    round: int = Field(1, ge=1, le=MAX_ROUND)
    """Collection round, 1 to ``MAX_ROUND``."""
    source: str = Field(min_length=1)
    """Where the judgement comes from: human, simulated:<pool>, labelstudio, ..."""
    shown_left: Literal["a", "b"] | None = None
    """Which trajectory the annotator saw on the left, where the interface had sides (Label
    Studio's Pairwise); None where it was not recorded (simulated raters see no screen)."""


@dataclass
class Comparisons:
    """Comparisons as read, before any dataset check: one entry per comparison, then per step."""

    line: list[int] = field(default_factory=list)
    """The line (CSV, JSONL) or row (parquet) of each comparison."""
    pair_id: list[str] = field(default_factory=list)
    scenario_id: list[str] = field(default_factory=list)
    choice: list[int] = field(default_factory=list)
    """0 = a, 1 = b, 2 = tie."""
    annotator_id: list[str] = field(default_factory=list)
    round: list[int] = field(default_factory=list)
    source: list[str] = field(default_factory=list)
    shown_left: list[int] = field(default_factory=list)
    """0 = trajectory A shown on the left, 1 = B, -1 = not recorded."""
    step_pair: list[int] = field(default_factory=list)
    """The comparison each step belongs to."""
    step_side: list[int] = field(default_factory=list)
    """0 for trajectory A, 1 for B."""
    step_scenario_id: list[str] = field(default_factory=list)
    step_action: list[str] = field(default_factory=list)

    def add(self, line: int, rec: Preference) -> None:
        p = len(self.pair_id)
        self.line.append(line)
        self.pair_id.append(rec.pair_id)
        self.scenario_id.append(rec.scenario_id)
        self.choice.append(CHOICES.index(rec.choice))
        self.annotator_id.append(rec.annotator_id)
        self.round.append(rec.round)
        self.source.append(rec.source)
        self.shown_left.append(-1 if rec.shown_left is None else SIDES.index(rec.shown_left))
        for side, trajectory in enumerate((rec.trajectory_a, rec.trajectory_b)):
            for step in trajectory:
                self.step_pair.append(p)
                self.step_side.append(side)
                self.step_scenario_id.append(step.scenario_id)
                self.step_action.append(step.action)
