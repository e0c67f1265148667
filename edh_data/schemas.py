"""JSON Schemas of every file format, generated from the models (``edh-codebook schema``).

The schemas are draft-07, because yaml-language-server (the YAML support of VS Code and most
editors) supports JSON Schema draft-07 and below: definitions live under ``definitions`` rather
than ``$defs``, and no 2020-12-only keyword (``prefixItems``, ``unevaluatedProperties``,
``$dynamicRef``) is emitted.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from edh_data.codebook.declarations import CodebookFile, LayoutFile
from edh_data.codebook.scenario import ScenarioFile
from edh_data.compile.manifest import Manifest
from edh_data.generate.plan import Plan
from edh_data.preferences.raters import Pool
from edh_io import atomic_folder
from edh_io.preferences import Preference

DRAFT_07 = "http://json-schema.org/draft-07/schema#"
MODELS: dict[str, type[BaseModel]] = {
    "codebook": CodebookFile,
    "layout": LayoutFile,
    "scenarios": ScenarioFile,
    "plan": Plan,
    "manifest": Manifest,
    "raters": Pool,
    "preference": Preference,
}
FORBIDDEN = ("prefixItems", "unevaluatedProperties", "unevaluatedItems", "$dynamicRef", "$defs")


def json_schema(model: type[BaseModel]) -> dict[str, Any]:
    """The draft-07 schema of ``model``, as yaml-language-server reads it."""
    schema = model.model_json_schema(ref_template="#/definitions/{model}", by_alias=True)
    definitions = schema.pop("$defs", None)
    out: dict[str, Any] = {"$schema": DRAFT_07, **schema}
    if definitions:
        out["definitions"] = definitions
    return out


def render(model: type[BaseModel]) -> str:
    """The schema as committed: sorted keys, two-space indent, final newline."""
    return json.dumps(json_schema(model), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def write_schemas(folder: Path, force: bool = False) -> list[Path]:
    """Write ``<name>.schema.json`` for every file format into ``folder``, atomically."""
    with atomic_folder(folder, "edh-codebook schema", (), force) as tmp:
        for name, model in MODELS.items():
            (tmp / f"{name}.schema.json").write_text(render(model), encoding="utf-8")
    return [folder / f"{name}.schema.json" for name in MODELS]
