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
