"""The distributions a sampling plan draws scenario fields from: constant, uniform, integers,
choice, Bernoulli, and cases chosen by an earlier field.

A distribution may refer to a field listed before it in the plan (``times``, ``high_field``,
``cases.by``); :func:`largest` bounds what one can draw.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from edh_data.codebook.frozen import Frozen, Integer, Number

Scalar = bool | int | float | str
FieldPath = Annotated[str, Field(pattern=r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$")]


class Constant(Frozen):
    """Always the same value."""

    dist: Literal["constant"]
    value: Scalar
    """The value."""


BOUND = 1e9
"""The largest magnitude a plan's numbers may have."""
Finite = Annotated[Number, Field(ge=-BOUND, le=BOUND, allow_inf_nan=False)]


class Uniform(Frozen):
    """A float drawn uniformly from [low, high), optionally times an earlier field."""

    dist: Literal["uniform"]
    low: Finite
    """Lower bound."""
    high: Finite
    """Upper bound, at least ``low``."""
    times: FieldPath | None = None
    """Multiply the draw by this earlier field (for example ego.speed)."""
    decimals: Integer = Field(1, ge=0, le=6)
    """Decimals kept, so the YAML stays readable."""

    @model_validator(mode="after")
    def _ordered(self) -> Uniform:
        if self.low > self.high:
            raise ValueError(f"low {self.low:g} is above high {self.high:g}")
        return self


class Integers(Frozen):
    """An integer drawn uniformly from low to high inclusive."""

    dist: Literal["integers"]
    low: Integer = Field(ge=-BOUND, le=BOUND)
    """Smallest value."""
    high: Integer = Field(ge=-BOUND, le=BOUND)
    """Largest value, at least ``low``."""
    high_field: FieldPath | None = None
    """Cap high at this earlier field plus high_offset (for example ego.passengers)."""
    high_offset: Integer = Field(0, ge=-100, le=100)
    """Added to high_field."""

    @model_validator(mode="after")
    def _ordered(self) -> Integers:
        if self.low > self.high:
            raise ValueError(f"low {self.low} is above high {self.high}")
        return self


class Choice(Frozen):
    """One of a list of values, with optional weights."""

    dist: Literal["choice"]
    values: list[Scalar] = Field(min_length=1)
    """The values."""
    weights: list[Annotated[Number, Field(ge=0, le=BOUND, allow_inf_nan=False)]] | None = None
    """Relative weights, one per value, not all 0; equal when absent."""

    @model_validator(mode="after")
    def _weights(self) -> Choice:
        if self.weights is not None and len(self.weights) != len(self.values):
            raise ValueError(f"{len(self.weights)} weights for {len(self.values)} values")
        if self.weights is not None and sum(self.weights) <= 0:
            raise ValueError("the weights sum to 0")
        return self


class Bernoulli(Frozen):
    """True with probability p."""

    dist: Literal["bernoulli"]
    p: Number = Field(ge=0, le=1)
    """Probability of true."""


class Cases(Frozen):
    """A distribution chosen by the value of an earlier field."""

    dist: Literal["cases"]
    by: FieldPath
    """The earlier field."""
    cases: dict[str, Distribution]
    """Distribution by value (booleans are written true and false)."""
    default: Distribution
    """Distribution for values not listed."""


Distribution = Annotated[
    Constant | Uniform | Integers | Choice | Bernoulli | Cases, Field(discriminator="dist")
]
Cases.model_rebuild()


def largest(dist: Distribution) -> float:
    """The largest value ``dist`` can draw (inf where no bound is declared)."""
    if isinstance(dist, Constant):
        value = dist.value
        return float(value) if isinstance(value, int | float) else float("inf")
    if isinstance(dist, Uniform | Integers):
        return float("inf") if getattr(dist, "times", None) else float(dist.high)
    if isinstance(dist, Choice):
        numbers = [v for v in dist.values if isinstance(v, int | float)]
        return float(max(numbers)) if len(numbers) == len(dist.values) else float("inf")
    if isinstance(dist, Bernoulli):
        return 1.0
    return max([largest(dist.default), *(largest(c) for c in dist.cases.values())])
