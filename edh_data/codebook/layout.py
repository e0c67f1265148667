"""The state layout's declarations: the ordered features and how the compiler computes each.

A codebook's layout file (:class:`LayoutFile`) lists the features of the state vector; each reads
one scenario field, reduces a list of pedestrian groups, or divides two fields.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, StrictBool

from edh_data.codebook.declarations import Name
from edh_data.codebook.frozen import Frozen, Number
from edh_data.codebook.scenario import Crossing

MAX_VALUE = 1e9
"""The largest magnitude of a layout number: a range, a code or a constant."""
Value = Annotated[Number, Field(ge=-MAX_VALUE, le=MAX_VALUE, allow_inf_nan=False)]


class FieldSource(Frozen):
    """A feature read from one scenario field."""

    kind: Literal["field"]
    path: str = Field(pattern=r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$")
    """Dotted path into the scenario, such as ``ego.speed`` or ``paths.maintain.available``."""
    codes: dict[str, Value] | None = None
    """Numeric codes for a categorical field; every value the field can take needs one."""


class AggregateSource(Frozen):
    """A feature reduced over a list in the scenario, such as the pedestrians on a path."""

    kind: Literal["aggregate"]
    items: str = Field(pattern=r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$")
    """Dotted path to a list of pedestrian groups, such as ``paths.swerve_left.pedestrians``."""
    value: Literal["count", "crossing"]
    """The group field reduced."""
    op: Literal["sum", "min", "max"] = "sum"
    """How the values of the groups combine."""
    types: list[str] | None = None
    """Keep only groups of these pedestrian types."""
    tag: str | None = None
    """Keep only groups whose pedestrian type carries this tag."""
    codes: dict[Crossing, Value] | None = None
    """Numeric codes when ``value`` is categorical."""
    empty: Value = 0.0
    """The value when no group is kept."""


class QuotientSource(Frozen):
    """A feature derived as a ratio, such as time to collision = distance / closing speed."""

    kind: Literal["quotient"]
    numerator: str = Field(pattern=r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$")
    """Dotted path to the numerator."""
    denominator: str = Field(pattern=r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$")
    """Dotted path to the denominator."""
    denominator_scale: Value = 1.0
    """Multiplies the denominator first (-1 turns a negative closing speed positive)."""
    epsilon: Number = Field(1e-6, gt=0, le=MAX_VALUE, allow_inf_nan=False)
    """The denominator is raised to at least this, so the ratio stays finite."""


Source = Annotated[AggregateSource | FieldSource | QuotientSource, Field(discriminator="kind")]


class Feature(Frozen):
    """One entry of the state vector."""

    name: Name
    """Column name in the dataset."""
    unit: str
    """Unit, or ``bool``, ``count``, ``enum``."""
    range: list[Value] = Field(min_length=2, max_length=2)
    """[low, high]: the values a scenario may take, and the trainer's normalisation range."""
    description: str
    """What the feature means, with its codes for enums."""
    carla: str
    """The CARLA API call it aligns with, or ``codebook`` where CARLA has no such field."""
    source: Source
    """How the compiler computes it from a scenario."""
    clip: StrictBool = False
    """Clip to the range instead of rejecting values outside it (for derived features)."""


class LayoutFile(Frozen):
    """The ordered state layout: the compiler writes features in exactly this order."""

    feature_space: str
    """Version tag of the layout; change it whenever the layout changes."""
    features: list[Feature] = Field(min_length=1)
    """The features, in state-vector order."""
