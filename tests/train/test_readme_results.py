"""The README's result table is generated from a results.json by ``edh-train table``."""

from __future__ import annotations

from pathlib import Path

from edh_train.cli import main

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "docs" / "figures" / "physical-scenarios" / "results.json"


def test_readme_table_is_generated_from_the_shipped_results() -> None:
    readme = ROOT / "README.md"
    before = readme.read_bytes()
    code = main(["table", str(RESULTS), "--into", str(readme), "--level", "3", "--check"])
    assert readme.read_bytes() == before, "--check never writes"
    assert code == 0, (
        "README.md's results block differs from docs/figures/physical-scenarios/results.json; run "
        "edh-train table docs/figures/physical-scenarios/results.json --into README.md --level 3"
    )
