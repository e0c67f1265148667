"""The dataset manifest: the contract between the compiler and every reader of a dataset.

``schemas/manifest.schema.json`` is generated from :class:`Manifest`; ``edh_train`` reads the
manifest against that schema and never imports this package.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from edh_data.codebook.frozen import Frozen


class FeatureEntry(Frozen):
    """One column of the state vector."""

    name: str
    """Column name in the parquet files."""
    unit: str
    """Unit, or bool, count, enum."""
    range: list[float] = Field(min_length=2, max_length=2)
    """[low, high]: the normalisation range."""
    carla: str
    """The CARLA API call it aligns with, or codebook."""


class ActionEntry(Frozen):
    """One policy output."""

    name: str
    """Action name."""
    index: int
    """Index in the policy's output (and in every label array)."""
    masked: bool
    """Masked actions get a -1e9 logit bias and are never labels."""
    intervention: bool
    """Whether the action actively redirects the vehicle."""


class ArrayEntry(Frozen):
    """One .npy file."""

    dtype: str
    """numpy dtype name."""
    shape: list[int]
    """Array shape."""


class Manifest(Frozen):
    """manifest.json of a compiled dataset folder (sorted keys, no timestamps)."""

    format: Literal["edh-dataset/1"] = "edh-dataset/1"
    """The dataset format version."""
    name: str
    """Codebook name."""
    version: str
    """Codebook version."""
    description: str
    """Codebook description."""
    feature_space: str
    """The layout's version tag."""
    carla_version: str
    """The CARLA release the layout follows."""
    features: list[FeatureEntry]
    """The state layout, in order."""
    actions: list[ActionEntry]
    """Every policy output, in index order."""
    frameworks: list[dict[str, Any]]
    """The frameworks as declared in the codebook."""
    rewards: dict[str, Any]
    """The reward terms and weights as declared in the codebook."""
    pedestrian_types: list[str]
    """The pedestrian vocabulary, in order."""
    split: dict[str, Any]
    """The split's method, seed, test fraction and stratifying framework."""
    n_scenarios: int
    """Scenarios in the dataset."""
    splits: dict[str, int]
    """Scenarios per split: {"train": n, "test": n}."""
    label_counts: dict[str, dict[str, dict[str, int]]]
    """{framework: {split: {action: count}}}."""
    arrays: dict[str, ArrayEntry]
    """Every .npy file with its dtype and shape."""
    files: dict[str, dict[str, str]]
    """sha256 of every input file ("inputs", relative to the codebook folder) and every other
    output file ("outputs", relative to the dataset folder)."""
    reliability: dict[str, Any] | None = None
    """The last grading round's agreement, when compiled with --grades."""
    assumptions: list[dict[str, str]] = []
    """The codebook's declared assumptions ({"id", "text"}), which the dataset card lists."""
    grader_rules: list[dict[str, str]] = []
    """The codebook's grader rules ({"id", "text"}), which grading tasks offer to cite."""

    @property
    def decisions(self) -> list[str]:
        """The unmasked actions, in index order."""
        return [a.name for a in self.actions if not a.masked]
