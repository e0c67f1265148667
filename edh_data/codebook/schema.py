"""The JSON Schema of a file model, as editors read it (``edh-codebook schema`` writes them all).

The schemas are draft-07, because yaml-language-server (the YAML support of VS Code and most
editors) supports JSON Schema draft-07 and below: definitions live under ``definitions`` rather
than ``$defs``, and no 2020-12-only keyword (``prefixItems``, ``unevaluatedProperties``,
``$dynamicRef``) is emitted. Each carries an ``$id``, ``urn:edh-codebook:schema:<name>``: a name
that stays the same wherever the file is copied (a URN, since the project publishes no URL).
"""

from __future__ import annotations

import json
from typing import Any

from pydantic import BaseModel

DRAFT_07 = "http://json-schema.org/draft-07/schema#"


def schema_id(name: str) -> str:
    """The ``$id`` of the schema of the ``name`` format."""
    return f"urn:edh-codebook:schema:{name}"


def json_schema(name: str, model: type[BaseModel]) -> dict[str, Any]:
    """The draft-07 schema of ``model``, as yaml-language-server reads it."""
    schema = model.model_json_schema(ref_template="#/definitions/{model}", by_alias=True)
    definitions = schema.pop("$defs", None)
    out: dict[str, Any] = {"$schema": DRAFT_07, "$id": schema_id(name), **schema}
    if definitions:
        out["definitions"] = definitions
    return out


def render(name: str, model: type[BaseModel]) -> str:
    """The schema as committed: sorted keys, two-space indent, final newline."""
    text = json.dumps(json_schema(name, model), indent=2, sort_keys=True, ensure_ascii=False)
    return text + "\n"
