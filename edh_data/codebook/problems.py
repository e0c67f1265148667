"""Turning pydantic validation errors into problems a researcher can act on."""

from __future__ import annotations

import difflib
import types
import typing
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from edh_data.errors import Loc, Problem


def _strip(tp: Any) -> Any:
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    return tp


def _members(tp: Any) -> tuple[Any, ...]:
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        return tuple(_strip(a) for a in typing.get_args(tp))
    return (tp,)


def _walk(model: type[BaseModel], loc: Loc) -> tuple[type[BaseModel] | None, Loc]:
    """Follow ``loc`` through lists, dicts and tagged unions.

    Returns the model class holding the last part (or None) and ``loc`` without the union tags
    pydantic inserts, which the YAML file does not contain.
    """
    tp: Any = model
    shown: list[str | int] = []
    lost = False
    for part in loc:
        if lost:
            shown.append(part)
            continue
        tp = _strip(tp)
        options = [m for m in _members(tp) if m is not type(None)]
        if len(options) > 1:  # a tagged union: pydantic puts the tag in the location
            tagged = [m for m in options if _tag(m) == part]
            if tagged:
                tp = tagged[0]
                continue
            lost = True
            shown.append(part)
            continue
        tp = options[0]
        shown.append(part)
        origin = typing.get_origin(tp)
        if origin is list:
            tp = typing.get_args(tp)[0]
        elif origin is dict:
            tp = typing.get_args(tp)[1]
        elif isinstance(tp, type) and issubclass(tp, BaseModel):
            field = tp.model_fields.get(str(part))
            if field is None:
                field = next((f for f in tp.model_fields.values() if f.alias == part), None)
            if field is None:
                lost = True
                continue
            tp = field.annotation
        else:
            lost = True
    if lost:
        return None, tuple(shown)
    tp = _strip(tp)
    options = [m for m in _members(tp) if m is not type(None)]
    found = options[0] if len(options) == 1 else None
    holder = found if isinstance(found, type) and issubclass(found, BaseModel) else None
    return holder, tuple(shown)


def _tag(model: Any) -> object:
    if isinstance(model, type) and issubclass(model, BaseModel):
        for key in ("rule", "kind"):
            field = model.model_fields.get(key)
            if field is not None:
                args = typing.get_args(field.annotation)
                return args[0] if args else None
    return None


def field_names(model: type[BaseModel]) -> list[str]:
    """The names a YAML mapping for ``model`` may use."""
    return [f.alias or name for name, f in model.model_fields.items()]


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def problems_from(exc: ValidationError, file: Path, model: type[BaseModel]) -> list[Problem]:
    """One problem per pydantic error, with did-you-mean suggestions for unknown fields."""
    out: list[Problem] = []
    for err in exc.errors(include_url=False):
        raw: Loc = tuple(err["loc"])
        kind, ctx, value = err["type"], err.get("ctx") or {}, err.get("input")
        _, loc = _walk(model, raw)
        if kind == "extra_forbidden":
            holder, _ = _walk(model, raw[:-1])
            names = field_names(holder) if holder else []
            close = difflib.get_close_matches(str(loc[-1]), names, n=1, cutoff=0.6)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            expected = "one of: " + ", ".join(names) if names else "no such field"
            out.append(Problem(file, loc, f"unknown field '{loc[-1]}'{hint}", expected))
        elif kind == "json_invalid":
            out.append(
                Problem(file, loc, f"malformed JSON ({ctx.get('error', 'invalid')})", "valid JSON")
            )
        elif kind == "missing":
            out.append(Problem(file, loc, "required field is missing", "it to be given"))
        elif kind == "union_tag_invalid":
            out.append(
                Problem(
                    file,
                    loc,
                    f"unknown {ctx.get('discriminator', 'tag')} {_short(ctx.get('tag'))}",
                    f"one of {ctx.get('expected_tags')}",
                )
            )
        else:
            message = err["msg"]
            expected = message.removeprefix("Input should be ").removeprefix("Value error, ")
            out.append(
                Problem(file, loc, f"got {_short(value)}", expected[0].lower() + expected[1:])
            )
    return out
