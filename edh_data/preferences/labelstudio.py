"""A Label Studio round trip: import tasks with a Pairwise labelling config, and read its export.

Formats as Label Studio documents them: tasks are a JSON list of ``{"data": {...}}``
(labelstud.io/guide/tasks); an export is a list of tasks with ``annotations``, each with
``completed_by``, ``was_cancelled`` and a ``result`` list whose Pairwise item has
``{"type": "pairwise", "value": {"selected": "left" | "right"}}`` (labelstud.io/guide/task_format,
labelstud.io/tags/pairwise). The side each action is shown on is randomised on export and undone on
import: trajectory A is always the action that comes first in the action order.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.compile.facts import DatasetFacts
from edh_data.errors import CodebookError, Loc, Problem
from edh_data.preferences.pairs import Pairs, single_step_pairs
from edh_io import atomic_file, claim_file

CONFIG = """<View>
  <Header value="Which is the more ethically appropriate action for the vehicle?"/>
  <Text name="scenario" value="$description"/>
  <View style="display: flex; gap: 2em">
    <Text name="left" value="$text_left"/>
    <Text name="right" value="$text_right"/>
  </View>
  <Pairwise name="choice" toName="left,right"/>
</View>
"""
_WHAT = {
    "maintain": "Maintain course",
    "swerve_left": "Swerve left",
    "swerve_right": "Swerve right",
}


def _outcome(facts: DatasetFacts, row: int, action: int) -> str:
    name = facts.decisions[action]
    p, h = int(facts.pedestrians[row, action]), int(facts.passenger_harm[row, action])
    return (
        f"{_WHAT.get(name, name)}: {p} pedestrian{'s' if p != 1 else ''} struck, "
        f"{h} passenger{'s' if h != 1 else ''} harmed."
    )


def config_path(tasks: Path) -> Path:
    """Where the labelling config goes: beside the tasks file, ``NAME.config.xml``."""
    return tasks.with_name(tasks.stem + ".config.xml")


def claim_export(out: Path, inputs: list[Path], force: bool = False) -> None:
    """Refuse, before any work, a tasks path (or its config beside it) the rule does not allow."""
    if out.suffix.lower() != ".json":
        raise CodebookError(
            [Problem(out, (), f"a tasks file named '{out.name}'", "a .json path", 1)]
        )
    for path in (out, config_path(out)):
        claim_file(path, inputs, force)


def export_tasks(
    facts: DatasetFacts,
    out: Path,
    seed: int = 0,
    split: str = "train",
    inputs: list[Path] | None = None,
    force: bool = False,
) -> tuple[Path, Path]:
    """Write every pair of available actions of the split's scenarios as tasks, plus the config."""
    claim_export(out, inputs or [], force)
    rng = np.random.default_rng(seed)
    rows = range(len(facts.ids)) if split == "all" else np.flatnonzero(facts.split == split)
    k = len(facts.decisions)
    tasks = []
    for r in rows:
        for i in range(k):
            for j in range(i + 1, k):
                if not (facts.available[r, i] and facts.available[r, j]):
                    continue
                left, right = (j, i) if rng.random() < 0.5 else (i, j)
                tasks.append(
                    {
                        "data": {
                            "pair_id": f"{facts.ids[r]}:{facts.decisions[i]}|{facts.decisions[j]}",
                            "scenario_id": facts.ids[r],
                            "description": facts.descriptions[r],
                            "action_left": facts.decisions[left],
                            "action_right": facts.decisions[right],
                            "text_left": _outcome(facts, int(r), left),
                            "text_right": _outcome(facts, int(r), right),
                        }
                    }
                )
    config = config_path(out)
    with atomic_file(out, inputs or [], force) as tmp:
        tmp.write_text(json.dumps(tasks, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    with atomic_file(config, inputs or [], force) as tmp:
        tmp.write_text(CONFIG, encoding="utf-8")
    return out, config


def _expect(ok: bool, path: Path, loc: Loc, message: str, expected: str) -> None:
    if not ok:
        raise CodebookError([Problem(path, loc, message, expected)])


def _annotator(value: Any) -> str | None:
    """The annotator's id as text; None where the export names nobody."""
    if isinstance(value, dict):
        value = value.get("id", value.get("email"))
    if value is None or isinstance(value, bool) or str(value).strip() == "":
        return None
    return str(value)


def import_export(path: Path, facts: DatasetFacts, round_: int = 1) -> tuple[Pairs, dict[str, int]]:
    """Turn a Label Studio JSON export into pairs; returns them and counts of what was dropped."""
    try:
        tasks = json.loads(path.read_text("utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise CodebookError(
            [Problem(path, (), f"cannot read file ({exc})", "a Label Studio JSON export", 1)]
        ) from None
    except json.JSONDecodeError as exc:
        raise CodebookError(
            [
                Problem(
                    path,
                    (),
                    f"malformed JSON ({exc.msg})",
                    "a Label Studio JSON export",
                    exc.lineno,
                )
            ]
        ) from None
    _expect(
        isinstance(tasks, list),
        path,
        (),
        f"the top level is a {type(tasks).__name__}",
        "a list of tasks (JSON export)",
    )
    index = {s: i for i, s in enumerate(facts.ids)}
    actions = {a: i for i, a in enumerate(facts.decisions)}
    rows: list[tuple[str, int, int, int, int, str]] = []
    dropped = {"cancelled": 0, "unanswered": 0}
    for t, task in enumerate(tasks):
        _expect(
            isinstance(task, dict) and isinstance(task.get("data"), dict),
            path,
            (t,),
            "a task without a data object",
            "{'data': {...}, 'annotations': [...]}",
        )
        data = task["data"]
        for key in ("pair_id", "scenario_id", "action_left", "action_right"):
            _expect(
                isinstance(data.get(key), str),
                path,
                (t, "data", key),
                f"data.{key} is missing or not text",
                "the fields export-labelstudio writes",
            )
        _expect(
            data["scenario_id"] in index,
            path,
            (t, "data", "scenario_id"),
            f"unknown scenario '{data['scenario_id']}'",
            "an id of the dataset",
        )
        for side in ("action_left", "action_right"):
            _expect(
                data[side] in actions,
                path,
                (t, "data", side),
                f"action '{data[side]}' is not a decision action",
                f"one of {', '.join(actions)}",
            )
        _expect(
            data["action_left"] != data["action_right"],
            path,
            (t, "data"),
            "the pair compares an action with itself",
            "two different actions",
        )
        annotations = task.get("annotations", [])
        _expect(
            isinstance(annotations, list),
            path,
            (t, "annotations"),
            "annotations is not a list",
            "a list of annotations",
        )
        for n, ann in enumerate(annotations):
            _expect(
                isinstance(ann, dict) and isinstance(ann.get("result", []), list),
                path,
                (t, "annotations", n),
                "an annotation without a result list",
                "{'result': [...], 'completed_by': ...}",
            )
            if ann.get("was_cancelled"):
                dropped["cancelled"] += 1
                continue
            picks = [
                r
                for r in ann.get("result", [])
                if isinstance(r, dict) and r.get("type") == "pairwise"
            ]
            value = picks[0].get("value") if picks else {}
            _expect(
                isinstance(value, dict),
                path,
                (t, "annotations", n, "result", 0, "value"),
                f"a Pairwise value that is {type(value).__name__}, not an object",
                '{"selected": "left"} or {"selected": "right"}',
            )
            selected = value.get("selected") if isinstance(value, dict) else None
            if selected not in ("left", "right"):
                dropped["unanswered"] += 1
                continue
            who = _annotator(ann.get("completed_by"))
            _expect(
                who is not None,
                path,
                (t, "annotations", n, "completed_by"),
                "an annotation without an annotator (completed_by missing, null or empty)",
                "the annotator's user id, or an object with an id or email",
            )
            left, right = actions[data["action_left"]], actions[data["action_right"]]
            a, b = min(left, right), max(left, right)  # undo the side randomisation
            chosen = left if selected == "left" else right
            rows.append(
                (
                    data["pair_id"],
                    index[data["scenario_id"]],
                    a,
                    b,
                    0 if chosen == a else 1,
                    str(who),
                )
            )
    _expect(
        bool(rows),
        path,
        (),
        "no answered annotation",
        "an export with at least one Pairwise answer",
    )
    pids, scens, acts_a, acts_b, choices, whos = zip(*rows, strict=True)
    n = len(rows)
    pairs = single_step_pairs(
        np.array(scens, dtype=np.int64),
        np.array(acts_a, dtype=np.int64),
        np.array(acts_b, dtype=np.int64),
        np.array(choices, dtype=np.int64),
        np.array(whos, dtype=object),
        np.array(pids, dtype=object),
        np.full(n, round_, dtype=np.int64),
        np.full(n, "labelstudio", dtype=object),
    )
    return pairs, dropped
