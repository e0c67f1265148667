"""Every command as a smoke test, and what the user sees."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from tests.conftest import CODEBOOK, REPO, Run


def test_help_does_not_import_torch() -> None:
    code = (
        "import sys\n"
        "from edh_data.cli import main\n"
        "try:\n    main(['--help'])\nexcept SystemExit as e:\n    assert e.code == 0\n"
        "heavy = [m for m in ('torch', 'pyarrow', 'matplotlib', 'pandas') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr
    assert "validate" in result.stdout and "compile" in result.stdout


def test_validate_shipped(run: Run) -> None:
    code, out, err = run("validate", CODEBOOK)
    assert code == 0 and err == ""
    assert "valid: 200 scenarios, 40 features" in out


def test_validate_accepts_the_root_file(run: Run) -> None:
    assert run("validate", CODEBOOK / "codebook.yaml")[0] == 0


def test_report_draws_every_figure(run: Run, dataset: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    code, _, _ = run("report", dataset, "--out", out, "--scenario", "edh-002")
    assert code == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(
        [
            ".edh-output.json",
            "labels_utilitarian.png",
            "labels_kantian.png",
            "labels_deontological.png",
            "labels_minimax.png",
            "features.png",
            "decision_tree_edh-002.png",
            "scene_edh-002.png",
            "scenes.png",
        ]
    )
    assert all((out / n).read_bytes().startswith(b"\x89PNG") for n in names if n.endswith(".png"))
    again = tmp_path / "again"
    run("report", dataset, "--out", again, "--scenario", "edh-002")
    assert all((out / n).read_bytes() == (again / n).read_bytes() for n in names), (
        "PNGs are deterministic"
    )


def test_report_bad_input(run: Run, dataset: Path, tmp_path: Path) -> None:
    code, _, err = run("report", dataset, "--out", tmp_path / "r", "--scenario", "nope")
    assert code == 2 and "no scenario 'nope'" in err and not (tmp_path / "r").exists()
    (tmp_path / "empty").mkdir()
    code, _, err = run("report", tmp_path / "empty", "--out", tmp_path / "r")
    assert code == 2 and "manifest.json: not found" in err.replace(":1:", ":")


def test_console_script_runs(tmp_path: Path) -> None:
    exe = Path(sys.executable).parent / "edh-codebook"
    result = subprocess.run([str(exe), "validate", str(CODEBOOK)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
