"""Reading a Label Studio export in any of the three formats that hold the annotations.

Label Studio 1.23 exports a project as (facts found by running it, ../shared/reference/real-tools.md,
and the converter that writes them, label-studio-sdk ``converter.py``):

- ``JSON``: a list of tasks, ``{"data": {...}, "annotations": [{"completed_by": ID or
  {"id", "email"}, "was_cancelled": bool, "result": [{"from_name": N, "type": T, "value": {...}}]}]}``;
- ``JSON_MIN``: a list of flat records, one per annotation: the task's data fields inline, then
  each control's value under its name (one choice as its text, one text as itself, a Pairwise
  as ``[{"selected": ...}]``), ``annotator``, ``annotation_id`` and timings. Cancelled
  annotations are left out of it, so they cannot be counted;
- ``CSV``: the JSON_MIN fields as columns, with lists and objects as JSON text in their cells.

:func:`read_export` detects the format from the content and gives every annotation in one shape,
its control values normalised: a Pairwise's ``selected`` text, a Choices list of texts, a
TextArea's text.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from edh_data.errors import Loc
from edh_data.labelstudio.documents import EXPECTED, fail, load_document, parse_cell

FORMATS = ("JSON", "JSON_MIN", "CSV")
"""The export formats :func:`read_export` reads."""
Control = Literal["pairwise", "choices", "textarea"]
_META = {
    "id",
    "annotator",
    "annotation_id",
    "created_at",
    "updated_at",
    "lead_time",
    "agreement",
    "history",
}
"""Fields JSON_MIN and CSV add to a record besides the task data and the control values."""


@dataclass(frozen=True)
class Annotation:
    """One annotation of one task, in whichever format it came."""

    loc: Loc
    """Where it is in the file (JSON and JSON_MIN), for error messages."""
    line: int | None
    """Its line (CSV); None for the JSON formats, whose line comes from ``loc``."""
    data: dict[str, Any]
    """The task's data fields, as imported."""
    annotator: str
    """A stable id of the annotator: the email where the export gives one for this user anywhere
    in the file, else the Label Studio user id."""
    cancelled: bool
    """Whether the annotator skipped the task (JSON only; JSON_MIN and CSV omit those)."""
    values: dict[str, str | list[str]]
    """Control name -> its value: a Pairwise's ``selected``, a Choices list, a TextArea's text.
    A control the annotator left blank is absent."""


@dataclass(frozen=True)
class Export:
    """An export as read."""

    format: str
    """One of FORMATS."""
    annotations: list[Annotation]
    """Every annotation, cancelled ones included where the format keeps them."""
    identified_by: str
    """How annotators are identified: "email", "Label Studio user id", or both, and which."""


def _who(value: Any) -> tuple[str | None, str | None]:
    """(user id, email) named by a completed_by or annotator value; None where absent;
    ValueError for an id that is not a number or a text (a nested object, a list)."""
    if isinstance(value, dict):
        uid, email = value.get("id"), value.get("email")
        if uid is not None and (isinstance(uid, bool) or not isinstance(uid, int | str)):
            raise ValueError(f"an annotator id that is a {type(uid).__name__}")
        if email is not None and not isinstance(email, str):
            raise ValueError(f"an annotator email that is a {type(email).__name__}")
        return (
            None if uid is None or not str(uid).strip() else str(uid),
            email if isinstance(email, str) and email.strip() else None,
        )
    if isinstance(value, list | float | bool):
        raise ValueError(f"an annotator that is a {type(value).__name__}")
    if value is None or not str(value).strip():
        return None, None
    text = str(value).strip()
    return (None, text) if "@" in text else (text, None)


def _normalise(kind: Control, value: Any) -> str | list[str] | None:
    """A control's value as the JSON_MIN/CSV converter or the full JSON gives it, normalised;
    None where left blank; ValueError where it is not a value of that control."""
    if isinstance(value, list) and len(value) == 1 and isinstance(value[0], dict):
        value = value[0]  # JSON_MIN wraps a Pairwise (and multi-choice) in a one-item list
    if kind == "pairwise":
        if not isinstance(value, dict):
            raise ValueError(
                f"a Pairwise value that is a {type(value).__name__}, not an object",
                '{"selected": "left"} or {"selected": "right"}',
            )
        if not isinstance(value.get("selected", ""), str):
            raise ValueError(
                f"a Pairwise selection of type {type(value['selected']).__name__}, not a text",
                '{"selected": "left"} or {"selected": "right"}',
            )
        return value.get("selected") or None
    inner = value.get(kind.replace("textarea", "text")) if isinstance(value, dict) else value
    items = [inner] if isinstance(inner, str) else inner
    if not isinstance(items, list) or not all(isinstance(x, str) for x in items):
        raise ValueError(
            f"a {kind} value that is {type(value).__name__}",
            '{"choices": [...]} or a text' if kind == "choices" else '{"text": [...]} or a text',
        )
    if kind == "choices":
        return list(items) or None
    return "\n".join(items).strip() or None


def read_users(path: Path) -> dict[str, str]:
    """User id -> email, from the JSON list ``GET /api/users/`` returns (Label Studio 1.23's
    exports name annotators by user id only)."""
    kind, parsed = load_document(path)
    ok = kind == "json" and isinstance(parsed, list)
    users: dict[str, str] = {}
    for n, user in enumerate(parsed if ok else []):
        try:
            uid, email = _who(user) if isinstance(user, dict) else (None, None)
        except ValueError as exc:
            fail(path, (n,), exc.args[0], "{'id': 1, 'email': ...}")
        if uid is None or email is None:
            fail(path, (n,), "a user without an id and an email", "{'id': 1, 'email': ...}")
        if uid in users:
            fail(path, (n,), f"user id {uid} listed twice", "each user once")
        if email in users.values():
            fail(path, (n,), f"two users with the email {email}", "one email per user")
        users[uid] = email
    if not users:
        fail(path, (), "no users", "the JSON list GET /api/users/ returns", 1)
    return users


def read_export(
    path: Path, controls: dict[str, Control], users: dict[str, str] | None = None
) -> Export:
    """Every annotation of a Label Studio export of a project whose config has ``controls``
    (name -> kind), annotators named by email where the export or ``users`` (user id -> email)
    gives one; raises CodebookError naming FILE:LINE for anything it cannot read."""
    kind, parsed = load_document(path)
    raw: list[tuple[Loc, int | None, dict[str, Any], Any, bool, dict[str, Any]]] = []
    if kind == "csv":
        fmt = "CSV"
        for line, row in parsed:
            record = {k: parse_cell(v) for k, v in row.items()}
            raw.append(_flat(record, (), line, controls))
    else:
        if not isinstance(parsed, list):
            fail(path, (), f"the top level is a {type(parsed).__name__}", EXPECTED + " (a list)", 1)
        full = any(isinstance(t, dict) and ("data" in t or "annotations" in t) for t in parsed)
        fmt = "JSON" if full else "JSON_MIN"
        tasks: set[Any] = set()
        for t, task in enumerate(parsed):
            if not isinstance(task, dict):
                fail(path, (t,), f"a {type(task).__name__} where a task belongs", EXPECTED)
            if fmt == "JSON_MIN":
                raw.append(_flat(task, (t,), None, controls))
                continue
            if isinstance(task.get("id"), int | str):
                if task["id"] in tasks:
                    fail(path, (t, "id"), f"task {task['id']} exported twice", "each task once")
                tasks.add(task["id"])
            if not isinstance(task.get("data"), dict):
                fail(path, (t,), "a task without a data object", EXPECTED)
            annotations = task.get("annotations", [])
            if not isinstance(annotations, list):
                fail(path, (t, "annotations"), "annotations is not a list", "a list")
            for n, ann in enumerate(annotations):
                where = (t, "annotations", n)
                if not isinstance(ann, dict) or not isinstance(ann.get("result", []), list):
                    fail(
                        path,
                        where,
                        "an annotation without a result list",
                        "{'result': [...], 'completed_by': ...}",
                    )
                cancelled = ann.get("was_cancelled", False)
                if not isinstance(cancelled, bool):
                    fail(
                        path,
                        (*where, "was_cancelled"),
                        f"was_cancelled is the {type(cancelled).__name__} {cancelled!r}",
                        "true or false",
                    )
                values = _results(path, where, ann.get("result", []), controls)
                raw.append((where, None, task["data"], ann.get("completed_by"), cancelled, values))
    emails: dict[str, str] = dict(users or {})
    named: list[tuple[str | None, str | None]] = []
    for loc, line, _, who, _, _ in raw:
        try:
            named.append(_who(who))
        except ValueError as exc:
            field = "completed_by" if fmt == "JSON" else "annotator"
            fail(path, (*loc, field), exc.args[0], "a Label Studio user id or email", line)
        uid, email = named[-1]
        if uid is not None and email is not None:
            emails.setdefault(uid, email)
    annotations, by = [], set()
    for (loc, line, data, _, cancelled, values), (uid, email) in zip(raw, named, strict=True):
        name = email or emails.get(uid or "") or uid
        if name is None:
            fail(
                path,
                (*loc, "completed_by" if fmt == "JSON" else "annotator"),
                "an annotation without an annotator",
                "a Label Studio user id, or an object with an id or email",
                line,
            )
        by.add("email" if "@" in str(name) else "Label Studio user id")
        normal = {}
        for k, v in values.items():
            try:
                normal[k] = _normalise(controls[k], v)
            except ValueError as exc:
                fail(path, (*loc, k), exc.args[0], exc.args[1], line)
        annotations.append(
            Annotation(
                loc, line, data, str(name), cancelled, {k: v for k, v in normal.items() if v}
            )
        )
    identified = " and ".join(sorted(by)) if by else "nobody"
    return Export(fmt, annotations, identified)


def _results(
    path: Path, where: Loc, results: list[Any], controls: dict[str, Control]
) -> dict[str, Any]:
    """A full-JSON annotation's control values by name. A result is matched by its control type
    where its ``from_name`` is not one of ``controls`` and one control has that type (a project
    whose Pairwise is named otherwise); a control answered twice in one annotation is refused."""
    values: dict[str, Any] = {}
    for k, r in enumerate(results):
        if not isinstance(r, dict):
            continue
        tag = str(r.get("type", "")).lower()
        only = [name for name, kind in controls.items() if kind == tag]
        name = r.get("from_name")
        if name not in controls and len(only) == 1:
            name = only[0]
        if name not in controls or tag != controls[name]:
            continue
        if name in values:
            fail(
                path,
                (*where, "result", k),
                f"a second {tag} result for '{name}' in one annotation",
                "one answer per control",
            )
        values[name] = r.get("value")
    return values


def _flat(
    record: dict[str, Any], loc: Loc, line: int | None, controls: dict[str, Control]
) -> tuple[Loc, int | None, dict[str, Any], Any, bool, dict[str, Any]]:
    """A JSON_MIN record or CSV row: (loc, line, data, annotator, cancelled, control values)."""
    values = {k: record[k] for k in controls if record.get(k) not in (None, "", [])}
    data = {k: v for k, v in record.items() if k not in controls and k not in _META}
    for key in [k for k in data if k.startswith("_data_")]:  # a data key named like a control
        data[key.removeprefix("_data_")] = data.pop(key)
    return loc, line, data, record.get("annotator"), False, values
