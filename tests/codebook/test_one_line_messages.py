"""One problem, one line: a value a plain union refuses, a NUL byte in YAML, a codebook of the
other kind, a raw newline in --scenario (each used to print several lines or pydantic's member
names)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from tests.conftest import CODEBOOK, REPO, Run, edit, error_lines


def test_a_value_no_member_of_a_union_takes_is_one_line(codebook: Path, run: Run) -> None:
    edit(
        codebook / "codebook.yaml",
        "barrier: {length: 0.4, width: lane}",
        "barrier: {length: 0.4, width: road}",
    )
    code, _, err = run("validate", codebook)
    assert code == 2
    (hit,) = error_lines(err)
    assert "steering.obstacles.barrier.width: got 'road'; expected a number or 'lane'" in err
    assert "constrained-float" not in err and "literal" not in err and int(hit["line"]) == 236


def test_a_nul_byte_in_yaml_is_one_line_at_its_line(codebook: Path, run: Run) -> None:
    path = codebook / "scenarios" / "edh-0001.yaml"
    text = path.read_text()
    path.write_text(text.replace("    speed: 28.3", "    speed: 28.3\x00"))
    code, _, err = run("validate", codebook)
    assert code == 2
    assert err.splitlines() == [
        f"error: {path}:11: a control character U+0000; expected YAML text without control characters"
    ]


def test_an_edh_codebook_given_as_a_dilemma_space_is_one_line(run: Run, tmp_path: Path) -> None:
    csv = REPO / "tests" / "preferences" / "fixtures" / "shared_responses.csv"
    out = tmp_path / "mm"
    code, _, err = run(
        "preferences", "import-moral-machine", csv, "--codebook", CODEBOOK, "--out", out
    )
    assert code == 2 and not out.exists()
    assert err.splitlines() == [
        f"error: {CODEBOOK / 'codebook.yaml'}:1: an EDH codebook (it declares actions), not a dilemma"
        " space; expected a dilemma-space codebook such as codebooks/moral-machine"
    ]


def test_a_newline_in_scenario_is_escaped(run: Run, dataset: Path, tmp_path: Path) -> None:
    code, _, err = run("report", dataset, "--out", tmp_path / "r", "--scenario", "edh-001\nx")
    assert code == 2 and len(err.splitlines()) == 1
    assert "no scenario 'edh-001\\nx'" in err


def test_another_kind_of_file_is_one_line(run: Run, tmp_path: Path) -> None:
    # a codebook given as a sampling plan was a line per field of the codebook (24), and
    # /proc/self/status given as a codebook a line per field of it (73)
    code, _, err = run("generate", CODEBOOK / "codebook.yaml", "--out", tmp_path / "o")
    (hit,) = error_lines(err)
    assert code == 2 and "another kind of file: 18 unknown fields ('name'," in hit["rest"]
    assert "expected a file with the fields codebook, seed, n_scenarios" in err
    assert not (tmp_path / "o").exists()
    status = Path("/proc/self/status")
    if status.is_file():  # in a process of its own: a pytest-xdist worker's title starts "[pytest"
        done = subprocess.run(
            [sys.executable, "-m", "edh_data.cli", "validate", str(status)],
            capture_output=True,
            text=True,
            cwd=REPO,
            timeout=120,
        )
        (hit,) = error_lines(done.stderr)
        assert done.returncode == 2 and "another kind of file" in hit["rest"], done.stderr
        assert "'Name'" in hit["rest"]


def test_a_dilemma_space_where_an_edh_codebook_is_read_is_one_line(
    run: Run, tmp_path: Path
) -> None:
    # physics, certify, export and grading read it as an EDH root: 30 lines of missing fields
    space = REPO / "codebooks" / "moral-machine"
    for argv in (
        ("physics", "sensitivity", space, "--points", "3"),
        ("export", "commonroad", space, "--out", tmp_path / "cr"),
        ("grading", "export-labelstudio", space, "--out", tmp_path / "t.json"),
    ):
        code, _, err = run(*argv)
        (problem,) = error_lines(err)
        assert code == 2 and problem["file"] == str(space / "codebook.yaml")
        assert problem["rest"].startswith("a dilemma-space codebook")
    assert list(tmp_path.iterdir()) == []
