"""Hostile imports, import folders and dilemma-space codebooks: one error line each, never a
traceback, never wrong data written (a hostile pass over the new commands found each of these)."""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest

from edh_data.moralmachine.coding import MAX_TEXT
from edh_data.moralmachine.columns import COLUMNS
from edh_data.moralmachine.manifest import write_import_manifest
from tests.conftest import REPO, Run, edit, error_lines

SPACE = REPO / "codebooks" / "moral-machine"
FIXTURE = Path(__file__).parent / "fixtures" / "shared_responses.csv"
STRING = pa.string()


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A clean import of 300 synthetic responses."""
    from edh_data.cli import main

    tmp = tmp_path_factory.mktemp("mm")
    assert main(["preferences", "synthesize-moral-machine", "--responses", "300", "--seed", "2", "--out", str(tmp / "s.csv")]) == 0  # fmt: skip
    assert main(["preferences", "import-moral-machine", str(tmp / "s.csv"), "--out", str(tmp / "mm")]) == 0  # fmt: skip
    return tmp / "mm"


def _table_edit(column: str, value: object, row: int = 0) -> Callable[[pa.Table], pa.Table]:
    def change(table: pa.Table) -> pa.Table:
        values = table.column(column).to_pylist()
        values[row] = value
        i = table.column_names.index(column)
        return table.set_column(i, column, pa.array(values, table.schema.field(column).type))

    return change


TABLE_EDITS = {
    "a count column dropped": lambda t: t.drop_columns(["stay_Man"]),
    "a count emptied": _table_edit("stay_Man", None),
    "a count of 99": _table_edit("stay_Man", 99),
    "a barrier of 7": _table_edit("stay_barrier", 7),
    "a signal of 9": _table_edit("swerve_signal", 9),
    "an id emptied": _table_edit("dilemma_id", None),
    "a probability NaN": _table_edit("stay_p", float("nan")),
    "a probability 0": _table_edit("swerve_p", 0.0),
    "a choice count changed": _table_edit("n_chose_stay", 99),
    "a level unknown": _table_edit("stay_level", "Martians"),
}


@pytest.mark.parametrize("change", sorted(TABLE_EDITS))
@pytest.mark.parametrize("command", ["compile", "audit"])
def test_a_tampered_dilemma_table_is_one_error_line(
    tmp_path: Path, run: Run, synthetic: Path, change: str, command: str
) -> None:
    folder = tmp_path / "mm"
    shutil.copytree(synthetic, folder)
    table = TABLE_EDITS[change](pq.read_table(folder / "dilemmas.parquet"))
    pq.write_table(table, folder / "dilemmas.parquet")
    write_import_manifest(folder)  # re-hashed: the table's own checks must still refuse it
    if command == "compile":
        code, _, err = run("compile", SPACE, "--responses", folder, "--out", tmp_path / "d")
    else:
        code, _, err = run("preferences", "audit", folder / "preferences.parquet", "--dataset", folder)  # fmt: skip
    assert code == 2 and len(error_lines(err)) == 1, err
    assert not (tmp_path / "d").exists()


def test_a_record_that_disagrees_with_its_table_is_refused(
    tmp_path: Path, run: Run, synthetic: Path
) -> None:
    folder = tmp_path / "mm"
    shutil.copytree(synthetic, folder)
    record = json.loads((folder / "moral-machine.json").read_text())
    record["dilemmas"] = 5
    (folder / "moral-machine.json").write_text(json.dumps(record))
    write_import_manifest(folder)
    code, _, err = run("compile", SPACE, "--responses", folder, "--out", tmp_path / "d")
    assert code == 2 and "5 dilemmas" in error_lines(err)[0]["rest"]


def _ids(
    values: Callable[[list[object]], list[object]], kind: pa.DataType = STRING
) -> Callable[[pa.Table], pa.Table]:
    def change(table: pa.Table) -> pa.Table:
        i = table.column_names.index("scenario_id")
        return table.set_column(
            i, pa.field("scenario_id", kind), pa.array(values(table.column(i).to_pylist()), kind)
        )

    return change


def _set(row: int, value: object) -> Callable[[list[object]], list[object]]:
    def change(ids: list[object]) -> list[object]:
        ids[row] = value
        return ids

    return change


PREFERENCE_EDITS = {
    "no scenario_id": lambda t: t.drop_columns(["scenario_id"]),
    "an empty scenario_id": _ids(_set(2, None)),
    "an id past int64": _ids(_set(2, "mm-99999999999999999999999")),
    "Arabic-Indic digits": _ids(_set(2, "mm-\u0661\u0662")),
    "a superscript digit": _ids(_set(2, "mm-\u00b2")),
    "ids stored as numbers": _ids(lambda ids: list(range(len(ids))), pa.int64()),
    "a row moved to another dilemma": _ids(_set(2, "mm-0000001")),
}


@pytest.mark.parametrize("change", sorted(PREFERENCE_EDITS))
def test_tampered_import_preferences_are_one_error_line(
    tmp_path: Path, run: Run, synthetic: Path, change: str
) -> None:
    folder = tmp_path / "mm"
    shutil.copytree(synthetic, folder)
    table = PREFERENCE_EDITS[change](pq.read_table(folder / "preferences.parquet"))
    pq.write_table(table, folder / "preferences.parquet")
    write_import_manifest(folder)
    code, _, err = run("compile", SPACE, "--responses", folder, "--out", tmp_path / "d")
    assert code == 2 and len(error_lines(err)) == 1, err
    assert not (tmp_path / "d").exists()


def _rows(cells: list[dict[str, str]]) -> str:
    base = FIXTURE.read_text().split("\n")
    header, first, second = base[0], base[1].split(","), base[2].split(",")
    lines = [header]
    for edit_ in cells:
        for row in (first, second):
            r = list(row)
            for column, value in edit_.items():
                r[COLUMNS.index(column)] = value
            lines.append(",".join(r))
    return "\n".join(lines) + "\n"


def test_nul_bytes_never_merge_ids(tmp_path: Path, run: Run) -> None:
    cells = [{}, {"ResponseID": "ab\0cd"}, {"ResponseID": "ab\0xy"}, {"UserID": "777\0"}]
    (tmp_path / "s.csv").write_text(_rows(cells))
    code, _, err = run(
        "preferences", "import-moral-machine", tmp_path / "s.csv", "--out", tmp_path / "o"
    )
    assert code == 0, err
    record = json.loads((tmp_path / "o" / "moral-machine.json").read_text())
    assert record["responses"] == 1 and record["problems"]["out_of_range"]["rows"] == 6
    assert "NUL" in record["problems"]["out_of_range"]["samples"][0]
    ids = pq.read_table(tmp_path / "o" / "preferences.parquet").column("pair_id").to_pylist()
    assert ids == [FIXTURE.read_text().split("\n")[1].split(",")[0]]


def test_a_long_id_does_not_swallow_the_valid_one_beside_it(tmp_path: Path, run: Run) -> None:
    valid, long = "P" * MAX_TEXT, "P" * MAX_TEXT + "x"
    (tmp_path / "s.csv").write_text(_rows([{"ResponseID": valid}, {"ResponseID": long}]))
    code, _, err = run(
        "preferences", "import-moral-machine", tmp_path / "s.csv", "--out", tmp_path / "o"
    )
    assert code == 0, err
    record = json.loads((tmp_path / "o" / "moral-machine.json").read_text())
    assert record["responses"] == 1 and record["problems"]["out_of_range"]["rows"] == 2
    assert record["problems"]["duplicate"]["rows"] == 0
    assert pq.read_table(tmp_path / "o" / "preferences.parquet").column("pair_id").to_pylist() == [
        valid
    ]


def test_a_header_without_a_newline_is_one_error_line(tmp_path: Path, run: Run) -> None:
    (tmp_path / "h.csv").write_bytes(FIXTURE.read_bytes().split(b"\n", 1)[0])
    code, _, err = run(
        "preferences", "import-moral-machine", tmp_path / "h.csv", "--out", tmp_path / "o"
    )
    assert code == 2 and "header line and no rows" in error_lines(err)[0]["rest"]


def test_too_few_dilemmas_for_a_test_split_is_refused(tmp_path: Path, run: Run) -> None:
    lines = FIXTURE.read_text().split("\n")
    (tmp_path / "few.csv").write_text("\n".join(lines[:5]) + "\n")  # two responses
    assert (
        run("preferences", "import-moral-machine", tmp_path / "few.csv", "--out", tmp_path / "mm")[
            0
        ]
        == 0
    )
    code, _, err = run("compile", SPACE, "--responses", tmp_path / "mm", "--out", tmp_path / "d")
    assert code == 2 and "split empty" in error_lines(err)[0]["rest"]
    assert not (tmp_path / "d").exists()


@pytest.mark.parametrize("weight", [".inf", "1e7", "-1"])
def test_a_casualty_weight_out_of_bounds_is_refused(tmp_path: Path, run: Run, weight: str) -> None:
    space = tmp_path / "space"
    shutil.copytree(SPACE, space)
    edit(
        space / "codebook.yaml",
        "casualties: {pedestrians: 1.0, passengers: 0.0",
        f"casualties: {{pedestrians: {weight}, passengers: 0.0",
    )
    code, _, err = run(
        "preferences", "import-moral-machine", FIXTURE, "--codebook", space, "--out", tmp_path / "o"
    )
    assert code == 2 and error_lines(err)[0]["file"].endswith("codebook.yaml")
    assert pc is not None


CODEBOOK_EDITS = {
    "an unknown tie-break outcome": (
        ("    tie_break: [stay, swerve]\n", "    tie_break: [stay, fly]\n"),
        "frameworks[0].tie_break",
        "tie_break: [stay, fly]",
    ),
    "a tie-break on a constant rule": (
        ("    rule: constant\n", "    rule: constant\n    tie_break: [stay, swerve]\n"),
        "frameworks[2].tie_break",
        "    rule: constant",
    ),
    "a reward term on an unknown outcome": (
        ("        actions: [swerve]\n", "        actions: [hover]\n"),
        "rewards.explicit.kantian[0].actions",
        "actions: [hover]",
    ),
    "a framework name twice": (
        ("  - name: kantian\n", "  - name: utilitarian\n"),
        "frameworks[2].name",
        "  - name: utilitarian\n    rule: constant",
    ),
}


@pytest.mark.parametrize("change", sorted(CODEBOOK_EDITS))
def test_a_cross_field_problem_names_its_own_line(tmp_path: Path, run: Run, change: str) -> None:
    (old, new), field, marker = CODEBOOK_EDITS[change]
    space = tmp_path / "space"
    shutil.copytree(SPACE, space)
    edit(space / "codebook.yaml", old, new)
    code, _, err = run("preferences", "import-moral-machine", FIXTURE, "--codebook", space, "--out", tmp_path / "o")  # fmt: skip
    assert code == 2
    lines = error_lines(err)  # one line per problem (a renamed framework also orphans its rewards)
    line = next((m for m in lines if m["rest"].startswith(field)), None)
    assert line is not None, err
    text = (space / "codebook.yaml").read_text()
    first = text[: text.index(marker)].count("\n") + 1  # the marker's first line
    assert first <= int(line["line"]) <= first + marker.count("\n") + 1, (line["line"], first)


@pytest.mark.parametrize("kind", ["devzero", "fifo"])
def test_a_dilemma_table_that_is_not_a_regular_file_is_named_so(
    synthetic: Path, tmp_path: Path, run: Run, kind: str
) -> None:
    # a /dev/zero link or a FIFO as dilemmas.parquet was reported as "no such file"
    import os

    folder = tmp_path / "mm"
    shutil.copytree(synthetic, folder)
    (folder / "dilemmas.parquet").unlink()
    if kind == "devzero":
        (folder / "dilemmas.parquet").symlink_to("/dev/zero")
    else:
        os.mkfifo(folder / "dilemmas.parquet")
    out = tmp_path / "ds"
    space = REPO / "codebooks" / "moral-machine"
    code, _, err = run("compile", space, "--responses", folder, "--out", out)
    (problem,) = error_lines(err)
    what = "a device" if kind == "devzero" else "a FIFO"
    assert code == 2 and not out.exists()
    assert problem["file"] == str(folder / "dilemmas.parquet")
    assert problem["rest"] == f"not a regular file ({what})"
