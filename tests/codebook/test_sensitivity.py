"""``edh-codebook physics sensitivity``: the dilemmas that survive as each assumption moves."""

from __future__ import annotations

from pathlib import Path

import yaml

from tests.conftest import Run, edit, error_lines


def _three(codebook: Path) -> Path:
    """The codebook copy cut to its first three scenarios."""
    files = sorted((codebook / "scenarios").glob("*.yaml"))
    for extra in files[1:]:
        extra.unlink()
    data = yaml.safe_load(files[0].read_text())
    files[0].write_text(yaml.safe_dump({"scenarios": data["scenarios"][:3]}, sort_keys=False))
    return codebook


def test_table_and_figure(codebook: Path, run: Run) -> None:
    out = codebook.parent / "sens"
    code, table, err = run(
        "physics", "sensitivity", _three(codebook), "--points", "3", "--out", out
    )
    assert code == 0, err
    rows = [line for line in table.splitlines() if line.startswith("| ") and "---" not in line]
    body = [r.split("|")[1:-1] for r in rows[1:]]
    assert {c[0].strip() for c in body} == {"latency", "friction_scale", "clearance"}
    # inside the declared set every shipped scenario stays a dilemma
    declared = [c for c in body if c[2].strip() == "yes"]
    assert declared and all(c[5].strip() == "3 of 3" for c in declared)
    # far outside it some stop being dilemmas: a latency of 0 lets braking stop in time somewhere
    # or a clearance of twice the declared one fails some swerve (the shipped set is not robust
    # to everything: the table must be able to show it)
    assert any(c[5].strip() != "3 of 3" for c in body if c[2].strip() != "yes")
    assert {p.name for p in out.iterdir()} >= {
        "sensitivity.md",
        "sensitivity.csv",
        "sensitivity.png",
    }
    assert (out / "sensitivity.md").read_text() == table


def test_bad_arguments(codebook: Path, run: Run) -> None:
    code, out, err = run("physics", "sensitivity", codebook, "--points", "2")
    (problem,) = error_lines(err)  # it named <argv>, not the flag
    assert code == 2 and out == "" and problem["file"] == "--points"
    assert problem["rest"] == "2 values per assumption"
    text = (codebook / "codebook.yaml").read_text()
    edit(
        codebook / "codebook.yaml", text[text.index("dynamics:") : text.index("plausibility:")], ""
    )
    code, out, err = run("physics", "sensitivity", codebook, "--out", codebook.parent / "x")
    assert code == 2 and "no dynamic judge" in error_lines(err)[0]["rest"]
    assert not (codebook.parent / "x").exists()
