"""The walk-throughs run as written, in a fresh folder, on the shipped codebook:
README's study and its Moral Machine block, and the tutorial page (docs/tutorial.md: it draws
a new sample through every judge, about 100 s of CPU, so it runs in CI's full pass,
``EDH_FIELD_FULL=1``, keeping the default suite under 10 minutes). Only the training budgets
shrink, by the substitutions below; every command must exit 0.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

FULL = os.environ.get("EDH_FIELD_FULL") == "1"
REPO = Path(__file__).resolve().parents[2]
BLOCK = r"<!-- {name}:begin -->\n```bash\n(?P<body>.*?)```\n<!-- {name}:end -->"
SMALLER = {
    "--timesteps 200000": "--timesteps 4096",
    "--set rm_warmup=50": "--set rm_warmup=1",  # so the learned reward still enters
    "--quick": "--quick --no-variants --seeds 1 --timesteps 4096 --pairs 150 --folds 2",
}
"""What the test changes: the runs' budgets, so the walk-through takes seconds, not minutes."""


def commands(name: str = "walkthrough", page: str = "README.md") -> list[str]:
    text = (REPO / page).read_text(encoding="utf-8")
    match = re.search(BLOCK.format(name=name), text, re.S)
    assert match, f"{page} has no {name} block"
    lines = [line.split("  #")[0].strip() for line in match["body"].splitlines()]
    return [line for line in lines if line]


def _run_all(steps: list[str], folder: Path) -> None:
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    for step in steps:
        command = step
        for big, small in SMALLER.items():
            command = command.replace(big, small)
        done = subprocess.run(
            ["bash", "-c", command], cwd=folder, env=env, capture_output=True, text=True
        )
        assert done.returncode == 0, f"{step}\n{done.stderr[-2000:]}"


def test_the_walkthrough_runs(tmp_path: Path) -> None:
    shutil.copytree(REPO / "codebook", tmp_path / "codebook")
    shutil.copytree(REPO / "examples", tmp_path / "examples")
    steps = commands()
    assert len(steps) >= 12 and steps[0].startswith("edh-codebook validate")
    _run_all(steps, tmp_path)
    assert (tmp_path / "build" / "edh" / "manifest.json").is_file()
    assert (tmp_path / "build" / "reproduction" / "results.json").is_file()
    _learned_reward_acted(
        tmp_path / "build" / "runs" / "rlhf", tmp_path / "build" / "runs" / "direct"
    )


def _learned_reward_acted(rlhf: Path, direct: Path) -> None:
    """The walk-through's Full RLHF run used R_learned before it ended, and is not the Direct
    Supervision run under another name."""
    result = json.loads((rlhf / "result.json").read_text())
    window = result["selection_window"]
    assert window["learned_reward_from_iteration"] < result["iterations"]
    assert window["from_iteration"] <= window["to_iteration"]
    assert (rlhf / "metrics.csv").read_text() != (direct / "metrics.csv").read_text()
    assert result["selected"] is not None


def test_the_moral_machine_walkthrough_runs(tmp_path: Path) -> None:
    shutil.copytree(REPO / "codebooks", tmp_path / "codebooks")
    steps = commands("walkthrough-mm")
    assert len(steps) == 5 and steps[-1].startswith("edh-train run")
    _run_all(steps, tmp_path)
    assert (tmp_path / "mm-data" / "manifest.json").is_file()
    assert (tmp_path / "runs" / "mm" / "result.json").is_file()
    window = json.loads((tmp_path / "runs" / "mm" / "result.json").read_text())["selection_window"]
    assert window["learned_reward_from_iteration"] < window["to_iteration"]


@pytest.mark.skipif(not FULL, reason="about 100 s: CI's full pass (EDH_FIELD_FULL=1)")
def test_the_tutorial_runs(tmp_path: Path) -> None:
    shutil.copytree(REPO / "codebook", tmp_path / "codebook")
    steps = commands("walkthrough-tutorial", "docs/tutorial.md")
    assert len(steps) >= 12 and steps[0].startswith("cp -r codebook mine")
    _run_all(steps, tmp_path)
    manifest = (tmp_path / "build" / "mine" / "manifest.json").read_text()
    shipped = (REPO / "codebook" / "scenarios").glob("*.yaml")
    mine = sorted(p.read_bytes() for p in (tmp_path / "mine" / "scenarios").glob("*.yaml"))
    assert mine != sorted(p.read_bytes() for p in shipped)  # the new seed drew new scenarios
    assert '"deontological"' in manifest
    assert (tmp_path / "build" / "mine-study" / "results.json").is_file()
    runs = tmp_path / "build" / "mine-runs"
    _learned_reward_acted(runs / "rlhf", runs / "direct")
