"""The README's result table is generated from a results.json by ``edh-train table``."""

from __future__ import annotations

from pathlib import Path

import pytest

from edh_train.cli import main

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "docs" / "figures" / "physical-scenarios" / "results.json"


def test_readme_table_is_generated_from_the_shipped_results() -> None:
    readme = ROOT / "README.md"
    before = readme.read_bytes()
    code = main(
        [
            "table",
            str(RESULTS),
            "--into",
            str(readme),
            "--level",
            "3",
            "--conditions-only",
            "--check",
        ]
    )
    assert readme.read_bytes() == before, "--check never writes"
    assert code == 0, (
        "README.md's results block differs from docs/figures/physical-scenarios/results.json; run "
        "edh-train table docs/figures/physical-scenarios/results.json --into README.md --level 3 "
        "--conditions-only"
    )


def test_conditions_only_leaves_out_the_readings_and_the_sweep(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["table", str(RESULTS)]) == 0
    full = capsys.readouterr().out
    assert main(["table", str(RESULTS), "--conditions-only"]) == 0
    brief = capsys.readouterr().out
    assert "Readings the paper leaves open" in full and "Dose-response" in full
    assert "Readings the paper leaves open" not in brief and "Dose-response" not in brief
    assert full.startswith(brief.rstrip("\n"))


@pytest.mark.parametrize(
    "edit",
    ["mean as text", "condition a number", "no framework", "vs_direct a list", "variants null"],
)
def test_table_of_an_edited_results_file_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], edit: str
) -> None:
    # each was a traceback from the table's formatting
    import json

    from tests.conftest import error_lines

    results = json.loads(RESULTS.read_text())
    first = results["conditions"][0]
    if edit == "mean as text":
        first["test_accuracy_mean"] = "x"
    elif edit == "condition a number":
        results["conditions"] = [1]
    elif edit == "no framework":
        del first["framework"]
    elif edit == "vs_direct a list":
        first["vs_direct"] = []
    else:
        results["variants"] = None
    path = tmp_path / "results.json"
    path.write_text(json.dumps(results))
    assert main(["table", str(path)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(path) and "not a reproduction's results" in problem["rest"]
