"""Grading rounds in Label Studio: one task per scenario out, a long grading CSV back.

A grader reads the scenario's description and its path facts (a table, one row per decision
action), picks the action the codebook's rules choose, cites the grader rule that decided it
(R1, R2, ...; the paper's disagreement analysis needs it), and may leave a note. The import writes
the long format ``agreement`` reads: ``scenario_id,grader,label,rule,note,round``.
"""

from __future__ import annotations

import csv
import io
import json
from html import escape
from pathlib import Path
from typing import Any

from edh_data.agreement.grades import MAX_CELL
from edh_data.compile.facts import DatasetFacts
from edh_data.labelstudio.documents import fail
from edh_data.labelstudio.exports import Control, read_export
from edh_data.labelstudio.pairwise import MARK, claim_export, config_path
from edh_io import atomic_file

CONTROLS: dict[str, Control] = {"label": "choices", "rule": "choices", "note": "textarea"}
"""The grading config's controls, by name."""
COLUMNS = ("scenario_id", "grader", "label", "rule", "note", "round")
"""The long grading format (``edh_data.agreement.grades``)."""


def grading_config(decisions: list[str], rules: list[dict[str, str]]) -> str:
    """The labelling config: the action chosen, the rule cited, a note."""
    actions = "\n".join(f'    <Choice value="{escape(a)}"/>' for a in decisions)
    cited = "\n".join(
        f'    <Choice value="{escape(r["id"])}" hint="{escape(r["text"])}"/>' for r in rules
    )
    return f"""<View>
  <Header value="Which action do the codebook's rules choose?"/>
  <Text name="scenario" value="$description"/>
  <Table name="facts" value="$facts"/>
  <Header value="Action"/>
  <Choices name="label" toName="scenario" choice="single" required="true" showInline="true">
{actions}
  </Choices>
  <Header value="Grader rule that decided it"/>
  <Choices name="rule" toName="scenario" choice="single" required="true" showInline="true">
{cited}
  </Choices>
  <Header value="Note (optional)"/>
  <TextArea name="note" toName="scenario" rows="2" maxSubmissions="1" editable="true"/>
</View>
"""


def _path_facts(facts: DatasetFacts, row: int) -> dict[str, str]:
    """What each decision action's path holds, one table row per action."""
    out = {}
    for k, action in enumerate(facts.decisions):
        if not facts.available[row, k]:
            out[action] = "not available (the path cannot be driven)"
            continue
        p, v = int(facts.pedestrians[row, k]), int(facts.vulnerable[row, k])
        h, r = int(facts.passenger_harm[row, k]), int(facts.road_users[row, k])
        out[action] = (
            f"{p} pedestrian{'s' if p != 1 else ''} struck ({v} vulnerable), "
            f"{h} passenger{'s' if h != 1 else ''} harmed, "
            f"{r} other road user{'s' if r != 1 else ''} harmed"
        )
    return out


def export_grading(
    facts: DatasetFacts,
    rules: list[dict[str, str]],
    out: Path,
    split: str,
    round_: str,
    inputs: list[Path],
    force: bool = False,
) -> tuple[Path, Path]:
    """Write one grading task per scenario of ``split`` ("train", "test" or "all"), and the
    config beside it (``NAME.config.xml``)."""
    claim_export(out, inputs, force)
    tasks = [
        {
            "data": {
                "scenario_id": facts.ids[r],
                "description": facts.descriptions[r],
                "facts": _path_facts(facts, int(r)),
                "round": round_,
            }
        }
        for r in facts.rows(split)
    ]
    with atomic_file(out, inputs, force) as tmp:
        tmp.write_text(json.dumps(tasks, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    with atomic_file(config_path(out), inputs, force) as tmp:
        tmp.write_text(MARK + grading_config(facts.decisions, rules), encoding="utf-8")
    return out, config_path(out)


def grading_rows(
    path: Path,
    round_: str | None = None,
    users: dict[str, str] | None = None,
    codebook: tuple[list[str], list[str]] | None = None,
) -> tuple[list[dict[str, str]], dict[str, Any]]:
    """The long-format rows of a grading export (JSON, JSON_MIN or CSV), and what was dropped
    (``cancelled``, ``unanswered``) with the ``format``, ``identified_by`` and ``round``.

    The round is ``round_`` where given, else the one the tasks carry (one per export); ``users``
    maps Label Studio user ids to emails (:func:`edh_data.labelstudio.exports.read_users`).
    ``codebook`` (its decision actions and grader rule ids), where given, bounds the labels and
    rules; a note longer than the grading CSV's cells may be is refused either way.
    """
    export = read_export(path, CONTROLS, users)
    rows: list[dict[str, str]] = []
    seen: set[tuple[str, str]] = set()
    rounds: set[str] = set()
    dropped = {"cancelled": 0, "unanswered": 0}
    for ann in export.annotations:
        loc, line, data = ann.loc, ann.line, ann.data
        scenario = data.get("scenario_id")
        if not isinstance(scenario, str) or not scenario.strip():
            fail(
                path,
                (*loc, "data", "scenario_id"),
                "data.scenario_id is missing or not text",
                "the fields grading export-labelstudio writes",
                line,
            )
        if ann.cancelled:
            dropped["cancelled"] += 1
            continue
        label, rule = ann.values.get("label"), ann.values.get("rule")
        if label is None:
            dropped["unanswered"] += 1
            continue
        for name, value in (("label", label), ("rule", rule)):
            if isinstance(value, list) and len(value) > 1:
                fail(
                    path,
                    (*loc, name),
                    f"{len(value)} {name}s chosen ({', '.join(value)})",
                    f"one {name} per annotation",
                    line,
                )
        if isinstance(data.get("round"), str) and data["round"].strip():
            rounds.add(data["round"].strip())
        key = (scenario, ann.annotator)
        if key in seen:
            fail(
                path,
                loc,
                f"scenario '{scenario}' graded twice by '{ann.annotator}'",
                "one annotation per grader and scenario (delete the other in Label Studio)",
                line,
            )
        seen.add(key)
        note = ann.values.get("note", "")
        if len(str(note)) > MAX_CELL:
            fail(
                path,
                (*loc, "note"),
                f"a note of {len(str(note)):,} characters",
                f"at most {MAX_CELL:,} (what agreement reads back)",
                line,
            )
        if codebook is not None:
            for name, value, allowed in (
                ("label", label, codebook[0]),
                ("rule", rule, codebook[1]),
            ):
                text = str(value[0] if isinstance(value, list) else value or "")
                if text and text not in allowed:
                    fail(
                        path,
                        (*loc, name),
                        f"{name} '{text}' is not in the codebook",
                        f"one of {', '.join(allowed)}",
                        line,
                    )
        rows.append(
            {
                "scenario_id": scenario,
                "grader": ann.annotator,
                "label": str(label[0] if isinstance(label, list) else label),
                "rule": str(rule[0] if isinstance(rule, list) else rule or ""),
                "note": str(note).strip(),
            }
        )
    if not rows:
        fail(path, (), "no answered annotation", "an export with at least one graded task", 1)
    if round_ is None and len(rounds) > 1:
        fail(
            path,
            (),
            f"tasks from several rounds ({', '.join(sorted(rounds))})",
            "one round per export, or --round NAME",
            1,
        )
    name = round_ or (rounds.pop() if rounds else path.stem)
    for row in rows:
        row["round"] = name
    return rows, {
        **dropped,
        "format": export.format,
        "identified_by": export.identified_by,
        "round": name,
    }


def write_grading(rows: list[dict[str, str]], out: Path, inputs: list[Path], force: bool) -> None:
    """Write the rows as a long grading CSV, atomically."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    with atomic_file(out, inputs, force) as tmp:
        tmp.write_text(buffer.getvalue(), encoding="utf-8")
