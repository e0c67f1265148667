"""Preference tasks for Label Studio: the tasks and config out, all three export formats back.

The ``pairs-*`` fixtures are exports of one project by a real Label Studio 1.23.2 server
(``scripts/labelstudio_roundtrip.py --keep``, trimmed to ten tasks); ``handmade-JSON.json`` is the
first wave's hand-written export, with ``completed_by`` objects.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from tests.conftest import Run, error_lines

FIXTURES = Path(__file__).parent / "fixtures"
FIRST, SECOND = "first.annotator@edh-codebook.org", "second.annotator@edh-codebook.org"
# Read off the server's JSON export by hand: (pair_id, annotator, choice, shown_left). Trajectory A
# is the pair id's first action; shown_left says which the annotator saw on the left.
EXPECTED = {
    ("edh-004:maintain|swerve_left", FIRST, "b", "a"),  # right = swerve_left
    ("edh-004:maintain|swerve_left", SECOND, "a", "a"),
    ("edh-004:maintain|swerve_right", FIRST, "b", "b"),  # swerve_right shown left, chosen
    ("edh-004:maintain|swerve_right", SECOND, "b", "b"),
    ("edh-004:swerve_left|swerve_right", FIRST, "b", "b"),
    ("edh-004:swerve_left|swerve_right", SECOND, "b", "b"),
    ("edh-007:maintain|swerve_left", FIRST, "b", "b"),  # the second annotator cancelled
    ("edh-007:maintain|swerve_right", FIRST, "b", "a"),
    ("edh-007:maintain|swerve_right", SECOND, "b", "a"),
    ("edh-007:swerve_left|swerve_right", FIRST, "b", "a"),
    ("edh-007:swerve_left|swerve_right", SECOND, "a", "a"),
    ("edh-015:maintain|swerve_left", FIRST, "b", "a"),  # the second: "none" (unanswered)
    ("edh-015:maintain|swerve_right", FIRST, "b", "a"),  # the second: a side and the tie
    ("edh-015:swerve_left|swerve_right", FIRST, "b", "a"),
    ("edh-015:swerve_left|swerve_right", SECOND, "b", "a"),
    ("edh-072:maintain|swerve_right", FIRST, "tie", "b"),
    ("edh-072:maintain|swerve_right", SECOND, "tie", "b"),
}


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize(
    ("fixture", "cancelled"),
    [("pairs-JSON.json", 1), ("pairs-JSON_MIN.json", 0), ("pairs-CSV.csv", 0)],
)
def test_every_export_format_reads_the_same(
    fixture: str, cancelled: int, dataset: Path, run: Run, tmp_path: Path
) -> None:
    out = tmp_path / "p.csv"
    code, text, err = run(
        "preferences",
        "import-labelstudio",
        FIXTURES / fixture,
        "--dataset",
        dataset,
        "--out",
        out,
        "--users",
        FIXTURES / "users.json",
    )
    assert code == 0, err
    fmt = fixture.split("-")[1].split(".")[0]
    assert f"from a {fmt} export, annotators by email" in text
    assert f"dropped {cancelled} cancelled, 1 unanswered, 1 with both a side and the tie" in text
    rows = _rows(out)
    assert {
        (r["pair_id"], r["annotator_id"], r["choice"], r["shown_left"]) for r in rows
    } == EXPECTED
    assert len(rows) == len(EXPECTED)


def test_without_users_the_ids_are_label_studio_user_ids(
    dataset: Path, run: Run, tmp_path: Path
) -> None:
    out = tmp_path / "p.csv"
    code, text, _ = run(
        "preferences", "import-labelstudio", FIXTURES / "pairs-JSON_MIN.json", "--dataset", dataset,
        "--out", out,
    )  # fmt: skip
    assert code == 0 and "annotators by Label Studio user id" in text
    assert {r["annotator_id"] for r in _rows(out)} == {"1", "2"}


def test_tasks_and_config(dataset: Path, run: Run, tmp_path: Path) -> None:
    tasks_path = tmp_path / "tasks.json"
    code, _, _ = run("preferences", "export-labelstudio", dataset, "--out", tasks_path)
    assert code == 0
    tasks = json.loads(tasks_path.read_text())
    config = (tmp_path / "tasks.config.xml").read_text()
    assert '<Pairwise name="choice" toName="left,right"/>' in config
    assert '<Choices name="tie" toName="scenario"' in config, "a can't-decide answer"
    data = tasks[0]["data"]
    assert {"pair_id", "scenario_id", "action_left", "action_right", "description"} <= set(data)
    swapped = sum(
        t["data"]["pair_id"].split(":")[1].split("|")[0] != t["data"]["action_left"] for t in tasks
    )
    assert 0.3 < swapped / len(tasks) < 0.7, "sides are randomised"


def test_a_completed_by_object_names_its_user_everywhere(
    dataset: Path, run: Run, tmp_path: Path
) -> None:
    """User 3 appears as {"id": 3, "email": ...} on one annotation and as 3 on another: both are
    the email, so one annotator keeps one id."""
    out = tmp_path / "imported.csv"
    path = FIXTURES / "handmade-JSON.json"
    code, text, _ = run(
        "preferences", "import-labelstudio", path, "--dataset", dataset, "--out", out
    )
    assert code == 0 and "wrote 6 comparisons" in text
    assert "dropped 1 cancelled, 1 unanswered, 0 with both" in text
    rows = [
        (r["scenario_id"], r["action_a"], r["action_b"], r["choice"], r["annotator_id"])
        for r in _rows(out)
    ]
    assert rows == [
        ("edh-001", "maintain", "swerve_left", "a", "1"),
        ("edh-001", "maintain", "swerve_left", "b", "2"),
        ("edh-002", "maintain", "swerve_right", "a", "1"),
        ("edh-002", "maintain", "swerve_right", "a", "2"),
        ("edh-003", "swerve_left", "swerve_right", "a", "1"),
        ("edh-004", "maintain", "swerve_right", "b", "rater3@example.org"),
    ]
    assert {r["source"] for r in _rows(out)} == {"labelstudio"}


def test_audit_reads_the_imported_sides(dataset: Path, run: Run, tmp_path: Path) -> None:
    out = tmp_path / "p.jsonl"
    args = ("--dataset", dataset, "--out", out)
    assert run("preferences", "import-labelstudio", FIXTURES / "pairs-JSON.json", *args)[0] == 0
    assert {json.loads(line)["shown_left"] for line in out.read_text().splitlines()} == {"a", "b"}


LS_BAD = {
    "not_a_list": ('{"tasks": []}', "the top level is a dict"),
    "no_data": ('[{"id": 1, "annotations": []}]', "a task without a data object"),
    "missing_action": (
        '[{"data": {"pair_id": "p", "scenario_id": "edh-001", "action_left": "maintain"}, '
        '"annotations": [{"completed_by": 1, "result": []}]}]',
        "data.action_right is missing",
    ),
    "malformed": ('[{"data": ', "malformed JSON"),
    "bad_result": (
        '[{"data": {"pair_id": "p", "scenario_id": "edh-001", "action_left": "maintain", "action_right": "swerve_left"},'
        ' "annotations": [{"result": "left"}]}]',
        "an annotation without a result list",
    ),
    "bad_pairwise": (
        '[{"data": {"pair_id": "p", "scenario_id": "edh-001", "action_left": "maintain", "action_right": "swerve_left"},'
        ' "annotations": [{"completed_by": 1, "result": [{"from_name": "choice", "type": "pairwise", "value": "left"}]}]}]',
        "a Pairwise value that is a str, not an object",
    ),
    "no_annotator": (
        '[{"data": {"pair_id": "p", "scenario_id": "edh-001", "action_left": "maintain", "action_right": "swerve_left"},'
        ' "annotations": [{"result": []}]}]',
        "an annotation without an annotator",
    ),
    "not_an_export": (
        "pair_id,choice\np,a\n",
        "expected a Label Studio export in one of the formats JSON, JSON_MIN or CSV",
    ),
    "nan": ('[{"annotator": NaN}]', "NaN is not a JSON number"),
    "selection_not_text": (
        '[{"data": {"pair_id": "p", "scenario_id": "edh-001", "action_left": "maintain", "action_right": "swerve_left"},'
        ' "annotations": [{"completed_by": 1, "result": [{"from_name": "choice", "type": "pairwise", "value": {"selected": 5}}]}]}]',
        "a Pairwise selection of type int, not a text",
    ),
}


@pytest.mark.parametrize("name", list(LS_BAD))
def test_bad_labelstudio_exports(name: str, dataset: Path, run: Run, tmp_path: Path) -> None:
    text, message = LS_BAD[name]
    path = tmp_path / "export.json"
    path.write_text(text)
    out = tmp_path / "out.csv"
    code, _, err = run(
        "preferences", "import-labelstudio", path, "--dataset", dataset, "--out", out
    )
    assert code == 2 and len(error_lines(err)) == len(err.splitlines()) == 1, err
    assert message in err, err
    assert not out.exists() and list(tmp_path.iterdir()) == [path]
