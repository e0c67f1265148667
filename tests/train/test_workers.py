"""The Ray backend against a real local Ray, started here: the same results as the local pool,
and a killed worker retried by Ray, its run resumed from the checkpoint."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from edh_train.cli import main
from edh_train.runs.workers import run_jobs, train_one

ray = pytest.importorskip("ray", reason="the [ray] extra; scripts/setup installs it")
pytestmark = pytest.mark.xdist_group(
    "ray"
)  # one local Ray at a time, and its workers are found by title

TINY = ["--seeds", "1", "--timesteps", "4096", "--pairs", "150", "--no-variants"]
TINY += ["--set", "eval_every=1", "--set", "rm_warmup=1"]


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def _results(folder: Path) -> dict[str, Any]:
    results = json.loads((folder / "results.json").read_text())
    del results["provenance"]["command"]  # the one field that names the folder
    return results


@pytest.mark.skipif(
    os.environ.get("EDH_FIELD_FULL") != "1",
    reason="a reproduction on both backends, about 65 s: CI's full pass (EDH_FIELD_FULL=1)",
)
def test_ray_gives_the_local_results(local_ray: None, tmp_path: Path) -> None:
    local, remote = tmp_path / "local", tmp_path / "ray"
    assert main(["reproduce", "--out", str(local), *TINY]) == 0
    assert main(["reproduce", "--out", str(remote), *TINY, "--backend", "ray"]) == 0
    assert _results(local) == _results(remote)
    for run in (local / "runs").rglob("metrics.csv"):
        twin = remote / run.relative_to(local)
        assert twin.read_bytes() == run.read_bytes(), run


def _workers(name: str) -> list[int]:
    """PIDs of the processes whose title is ``ray::NAME`` (Ray titles a busy worker so)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                title = (entry / "cmdline").read_bytes().split(b"\0")[0].decode(errors="replace")
            except OSError:
                continue
            if title.startswith(f"ray::{name}"):
                found.append(int(entry.name))
    return found


def test_a_killed_worker_is_retried_and_resumes(
    local_ray: None, dataset: Path, tmp_path: Path
) -> None:
    config = {
        "framework": "utilitarian",
        "mode": "direct",
        "timesteps": 2048 * 30,
        "seed": 3,
        "threads": 1,
        "eval_every": 3,
        "checkpoint_every": 3,
    }
    job = {"config": config, "data": str(dataset), "preferences": None}
    out = tmp_path / "killed"
    got: dict[str, Any] = {}
    thread = threading.Thread(
        target=lambda: got.update(run_jobs([{**job, "out": str(out)}], "ray")[0])
    )
    thread.start()
    deadline = time.monotonic() + 120
    while not (out / "checkpoint.pt").is_file() and time.monotonic() < deadline:
        time.sleep(0.05)
    victims = _workers("train_one")
    assert victims, "a Ray worker runs the job"
    for pid in victims:
        os.kill(pid, signal.SIGKILL)
    thread.join(300)
    assert not thread.is_alive() and got, "Ray retried the run to the end"
    assert got["resumed_from"] is not None and got["resumed_from"] > 0, got["resumed_from"]
    whole = train_one({**job, "out": str(tmp_path / "whole")})  # uninterrupted, in this process
    assert whole["resumed_from"] is None
    assert (out / "metrics.csv").read_bytes() == (tmp_path / "whole" / "metrics.csv").read_bytes()
    a, b = (json.loads((d / "result.json").read_text()) for d in (out, tmp_path / "whole"))
    timing = ("wall_seconds", "steps_per_second")
    assert {k: v for k, v in a.items() if k not in timing} == {
        k: v for k, v in b.items() if k not in timing
    }


def test_bad_backend_arguments(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "r"
    assert main(["reproduce", "--out", str(out), "--address", "auto", *TINY]) == 2
    assert "expected --backend ray" in capsys.readouterr().err
    assert not out.exists()
