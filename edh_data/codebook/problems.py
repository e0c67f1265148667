"""Turning pydantic validation errors into problems a researcher can act on."""

from __future__ import annotations

import difflib
import math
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
        for key in ("rule", "kind", "dist"):
            field = model.model_fields.get(key)
            if field is not None:
                args = typing.get_args(field.annotation)
                return args[0] if args else None
    return None


def field_names(model: type[BaseModel]) -> list[str]:
    """The names a YAML mapping for ``model`` may use."""
    return [f.alias or name for name, f in model.model_fields.items()]


_BOUND_KINDS = (
    "finite_number",
    "greater_than",
    "greater_than_equal",
    "less_than",
    "less_than_equal",
)


def _number(x: object) -> str:
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return str(x)


def _constraints(model: type[BaseModel], raw: Loc) -> list[object]:
    """The annotated-types bounds declared on the number at ``raw`` (a field, or the items of a
    list or dict field), or none where the location cannot be followed."""
    for cut in (1, 2):
        if len(raw) < cut:
            break
        holder, _ = _walk(model, raw[:-cut])
        if holder is None:
            continue
        name = str(raw[-cut])
        field = holder.model_fields.get(name) or next(
            (f for f in holder.model_fields.values() if f.alias == name), None
        )
        if field is None:
            return []
        if cut == 1:
            found: list[object] = list(field.metadata)
        else:  # the number is an item: its bounds sit on the container's item type
            containers = [
                m
                for m in _members(_strip(field.annotation))
                if typing.get_origin(m) in (list, dict)
            ]
            args = typing.get_args(containers[0]) if containers else ()
            item = args[-1] if args else None
            found = (
                list(typing.get_args(item)[1:])
                if typing.get_origin(item) is typing.Annotated
                else []
            )
        out: list[object] = []
        for c in found:
            out += getattr(c, "metadata", None) or [c]
        return out
    return []


def _bounds(model: type[BaseModel], raw: Loc, ctx: dict[str, Any], what: str) -> str | None:
    """``a number from 0 to 100``: every bound the field declares, so that a value outside
    any one of them (or NaN, which fails them all) is told the whole range in one line."""
    found = {
        k: getattr(c, k)
        for c in _constraints(model, raw)
        for k in ("ge", "gt", "le", "lt")
        if hasattr(c, k)
    }
    found = found or {k: v for k, v in ctx.items() if k in ("ge", "gt", "le", "lt")}
    if not found:
        return None
    if "ge" in found and "le" in found:
        return f"{what} from {_number(found['ge'])} to {_number(found['le'])}"
    parts = [
        f"{word} {_number(found[key])}"
        for key, word in (("ge", "at least"), ("gt", "above"), ("le", "at most"), ("lt", "below"))
        if key in found
    ]
    return f"{what} " + " and ".join(parts)


def _yaml_number_text(value: object) -> bool:
    """Whether ``value`` is text YAML 1.1 leaves unparsed though it reads as a number with an
    exponent (``1e308``, ``-2E5``): the one way a number in a file becomes a string."""
    if not isinstance(value, str) or "e" not in value.lower():
        return False
    try:
        float(value)
    except ValueError:
        return False
    return value.strip() == value and "_" not in value


def _what(value: object) -> str:
    """How a bound's message names the numbers it wants: finite ones, where NaN or inf was given."""
    return (
        "a finite number" if isinstance(value, float) and not math.isfinite(value) else "a number"
    )


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _member_part(part: object) -> bool:
    """Whether ``part`` of a location is the name pydantic gives a member of a plain union
    (``constrained-float``, ``literal['lane']``), which no file contains."""
    return isinstance(part, str) and (
        part in ("float", "int", "str", "bool") or "-" in part or "[" in part
    )


def _merge_unions(errors: list[Any], model: type[BaseModel]) -> list[Any]:
    """One error per value a plain union refused: pydantic gives one per member, each under the
    member's name, and the value is wrong once (expected: any member's form)."""
    out: list[Any] = []
    merged: dict[Loc, dict[str, Any]] = {}
    for err in errors:
        raw = tuple(err["loc"])
        if len(raw) < 2 or not _member_part(raw[-1]):
            out.append(err)
            continue
        kind, ctx = err["type"], err.get("ctx") or {}
        bound = _bounds(model, raw, ctx, _what(err.get("input"))) if kind in _BOUND_KINDS else None
        if kind == "literal_error":
            text = str(ctx.get("expected", err["msg"]))
        elif kind.startswith("float") or kind.startswith("int"):
            text = bound or "a number"
        else:
            text = bound or err["msg"].removeprefix("Input should be ")
        if raw[:-1] in merged:
            merged[raw[:-1]]["wants"].append(text)
            continue
        merged[raw[:-1]] = entry = {**err, "loc": raw[:-1], "type": "union", "wants": [text]}
        out.append(entry)
    return out


def _foreign(errors: list[Any], model: type[BaseModel]) -> str | None:
    """What a top-level mapping with unknown fields and none of ``model``'s is (a plan given
    where a codebook is meant, a /proc file), or None: its one problem, where a line per field
    would bury it."""
    unknown = [e["loc"][0] for e in errors if len(e["loc"]) == 1 and e["type"] == "extra_forbidden"]
    given = next(
        (e["input"] for e in errors if len(e["loc"]) == 1 and e["type"] == "missing"), None
    )
    if len(unknown) < 2 or not isinstance(given, dict) or set(given) & set(field_names(model)):
        return None
    shown = ", ".join(f"'{k}'" for k in unknown[:3])
    return f"another kind of file: {len(unknown)} unknown fields ({shown}, ...) and none of its own"


def problems_from(exc: ValidationError, file: Path, model: type[BaseModel]) -> list[Problem]:
    """One problem per pydantic error, with did-you-mean suggestions for unknown fields; one
    problem for a mapping that has none of the model's fields (another kind of file)."""
    errors = list(exc.errors(include_url=False))
    foreign = _foreign(errors, model)
    if foreign is not None:
        return [
            Problem(file, (), foreign, f"a file with the fields {', '.join(field_names(model))}")
        ]
    out: list[Problem] = []
    for err in _merge_unions(errors, model):
        if err["type"] == "union":
            _, loc = _walk(model, tuple(err["loc"]))
            wants = list(dict.fromkeys(err["wants"]))
            out.append(Problem(file, loc, f"got {_short(err.get('input'))}", " or ".join(wants)))
            continue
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
        elif kind in ("float_type", "int_type") and _yaml_number_text(value):
            # PyYAML reads 1e308 (an exponent, no decimal point) as text; the field wants a number
            mantissa, _, exponent = str(value).lower().partition("e")
            written = (
                f"{mantissa}.0e{exponent}" if "." not in mantissa else f"{mantissa}e{exponent}"
            )
            out.append(
                Problem(
                    file,
                    loc,
                    f"got the text {_short(value)} (YAML reads an exponent without a decimal "
                    f"point as text: write {written})",
                    _bounds(model, raw, {}, "a number") or "a number",
                )
            )
        elif (
            kind in _BOUND_KINDS and (bounds := _bounds(model, raw, ctx, _what(value))) is not None
        ):
            out.append(Problem(file, loc, f"got {_short(value)}", bounds))
        else:
            message = err["msg"]
            expected = message.removeprefix("Input should be ").removeprefix("Value error, ")
            out.append(
                Problem(file, loc, f"got {_short(value)}", expected[0].lower() + expected[1:])
            )
    return out
