"""The base of every model read from a file: frozen, closed, documented."""

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Strict, StrictInt

Number = Annotated[float, Strict()]
"""A number read from a file: an int or a float, never a boolean (``yes`` read as 1) or a
string (``"1.0"``)."""
Integer = StrictInt
"""An integer read from a file: never a boolean (``yes`` read as 1), a string (``"2"``) or a
float."""


class Frozen(BaseModel):
    """A frozen pydantic model that rejects unknown fields and documents every field."""

    model_config = ConfigDict(
        frozen=True, extra="forbid", use_attribute_docstrings=True, validate_by_name=True
    )
