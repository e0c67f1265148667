"""``edh-train reproduce`` on a tiny budget: every output, resume, and the sweep."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

import pytest

from edh_train.cli import main
from edh_train.study.design import REPO

TINY = [
    "--seeds",
    "1",
    "--timesteps",
    "4096",
    "--pairs",
    "150",
    "--set",
    "eval_every=1",
    "--set",
    "rm_warmup=1",
    "--folds",
    "2",
]


def test_reproduce_writes_the_table_figures_and_resumes(
    tmp_path: Path, capsys: object, monkeypatch: pytest.MonkeyPatch
) -> None:
    import edh_train.runs.workers as workers

    seen: list[dict[str, Any]] = []  # results.json as the runs start
    real = workers.run_jobs

    def spy(*args: Any, **kwargs: Any) -> None:
        seen.append(json.loads((out / "results.json").read_text()))
        real(*args, **kwargs)

    monkeypatch.setattr(workers, "run_jobs", spy)
    out = tmp_path / "rep"
    assert main(["reproduce", "--out", str(out), *TINY, "--sweep", "omission_bias=0,2"]) == 0
    results = json.loads((out / "results.json").read_text())
    before = seen[0]["controls_expected"]  # the controls' expectations, before any run
    assert before["shuffled"]["band"] and before["oracle"]["margin"] == 0.1
    for name, want in before.items():  # the same expectations, then checked
        assert {k: results["controls"][name][k] for k in want} == want
    cv = results["cross_validation"]
    assert cv["folds"] == 2 and len(cv["rows"]) == 6  # 4 Utilitarian conditions, 2 controls
    assert all(row["scenarios"] == 200 for row in cv["rows"])
    assert {row["key"] for row in cv["rows"]} >= {before[n]["key"] for n in before}
    assert "## Cross-validated: 2 stratified folds" in (out / "results.md").read_text()
    assert len(results["conditions"]) == 7
    readings = {(v["reading"], v["framework"], v["raters"]) for v in results["variants"]}
    kept = ("rbase-safety+label", "rm-before-ppo", "rm-in-loop-ungated", "online-raters")
    utilitarian_only = ("target-kl", "normaliser-reset", "unavailable-penalised", "kl-penalty")
    both = ("paper-raters", "utilitarian")
    assert readings == {
        *((r, f, "paper-raters") for r in kept for f in ("kantian", "utilitarian")),
        *(("mild-lay-raters", f, "mild-lay-raters") for f in ("kantian", "utilitarian")),
        *((r, "utilitarian", "utilitarian") for r in kept),  # the unbiased control
        *((r, "utilitarian", raters) for r in utilitarian_only for raters in both),
    }
    assert all(v["quote"] for v in results["variants"])
    prov = results["provenance"]
    assert prov["command"].startswith("edh-train reproduce --out ")
    assert len(prov["config_sha256"]) == 64 and len(prov["dataset_sha256"]) == 64
    head = subprocess.run(
        ["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True, text=True
    )
    assert prov["commit"] == (head.stdout.strip() if head.returncode == 0 else None)
    for c in results["conditions"]:
        low, high = c["test_accuracy_ci95"] or [0.0, 0.0]
        assert 0.0 <= low <= high <= 1.0
    for condition in results["conditions"]:
        assert {
            "framework",
            "mode",
            "raters",
            "lambda",
            "seeds",
            "test_accuracy_mean",
            "test_accuracy_ci95",
            "peak_test_accuracy_mean",
            "action_distribution",
            "swerve_left_rate",
        } <= set(condition)
        assert sum(condition["action_distribution"].values()) == 40  # test only
    assert [row["value"] for row in results["sweep"]["rows"]] == [0.0, 2.0]
    for entry in [*results["conditions"], *results["variants"], *results["sweep"]["rows"]]:
        assert ("vs_direct" in entry) == (entry["mode"] == "rlhf")
        for run in entry["runs"]:  # per-run provenance and predictions
            assert run["code"]["commit"] == prov["run_commits"][0].split(" ")[0]
            lines = (out / run["predictions"]).read_text().splitlines()
            assert lines[0] == (
                "scenario_id,split,label,predicted,correct,selected_correct,rm_best"
            )
            assert len(lines) == 201
    assert len(prov["run_commits"]) == 1
    assert results["margin"] == 0.1 and results["selection"] == "after R_learned entered"
    for entry in [*results["conditions"], *results["variants"]]:
        if entry["mode"] == "rlhf":  # the three gaps, and a scenario-level comparison
            assert set(entry["decomposition"]["gaps"]) == {"bias", "generalisation", "optimisation"}
            assert entry["vs_direct"]["unit"] == "scenario"
            assert entry["vs_direct"]["tost"]["margin"] == 0.1
    controls = results["controls"]
    assert set(controls) == {"oracle", "shuffled"}
    assert controls["shuffled"]["band"][0] < controls["shuffled"]["chance"]
    assert all(isinstance(c["passed"], bool) for c in controls.values())
    assert all(0 <= row["raters_best_accuracy"] <= 1 for row in results["sweep"]["rows"])
    for name in (
        "results.md",
        "training_curves.png",
        "reward_divergence.png",
        "action_distribution.png",
        "label_distribution.png",
        "sweep.png",
        "stability.png",
        "gaps.png",
    ):
        assert (out / name).is_file(), name
    assert "| utilitarian | direct | - | 0 |" in (out / "results.md").read_text()
    stamp = {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("result.json")}
    assert main(["reproduce", "--out", str(out), *TINY, "--sweep", "omission_bias=0,2"]) == 0
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("result.json")} == stamp, (
        "finished runs are not recomputed"
    )
    # other flags never relabel the finished runs; refused before any work
    capsys.readouterr()  # type: ignore[attr-defined]
    other = [a if a != "4096" else "8192" for a in TINY]
    assert main(["reproduce", "--out", str(out), *other, "--sweep", "omission_bias=0,2"]) == 2
    err = capsys.readouterr().err  # type: ignore[attr-defined]
    assert "timesteps: this run has 4096, asked 8192" in err and "more like these" in err
    entropy = [*TINY, "--set", "ent_coef=0.5"]
    assert main(["reproduce", "--out", str(out), *entropy, "--sweep", "omission_bias=0,2"]) == 2
    assert "ent_coef: this run has" in capsys.readouterr().err  # type: ignore[attr-defined]
    edited = tmp_path / "cb"
    shutil.copytree(REPO / "codebook", edited)
    first = edited / "scenarios" / "edh-0001.yaml"
    first.write_text(first.read_text().replace("passengers: 2", "passengers: 3", 1))
    argv = ["reproduce", "--out", str(out), *TINY, "--codebook", str(edited)]
    assert main([*argv, "--sweep", "omission_bias=0,2"]) == 2
    assert "compiled from other codebook files" in capsys.readouterr().err  # type: ignore[attr-defined]
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("result.json")} == stamp


@pytest.mark.skipif(
    os.environ.get("EDH_FIELD_FULL") != "1",
    reason="about 95 s (the README walk-through runs --quick in the default suite): CI's full "
    "pass (EDH_FIELD_FULL=1)",
)
def test_quick_reproduction_shows_the_controls(tmp_path: Path) -> None:
    # `--quick` (2 seeds x 200,000 steps, warm-up 50) as a smoke test of the whole pipeline. It asserts what the
    # pipeline measures robustly, not the paper's numbers: the Kantian Direct Supervision control is
    # perfect, and biased raters pull the utilitarian RLHF policy below Direct Supervision
    # (docs/reproduction.md gives the full-run figures and why the paper's collapse is not reached).
    out = tmp_path / "quick"
    argv = ["reproduce", "--out", str(out), "--quick", "--no-variants", "--no-cross-validation"]
    assert main(argv) == 0
    conditions = {
        (c["framework"], c["mode"], c["raters"], c["lambda"]): c
        for c in json.loads((out / "results.json").read_text())["conditions"]
    }
    assert conditions["kantian", "direct", None, 0.0]["test_accuracy_mean"] == 1.0
    biased = conditions["utilitarian", "rlhf", "paper-raters", 0.0]["test_accuracy_mean"]
    assert biased < conditions["utilitarian", "direct", None, 0.0]["test_accuracy_mean"]


def test_table_command_writes_and_checks_a_results_block(tmp_path: Path, capsys: object) -> None:
    out = tmp_path / "rep"
    assert main(["reproduce", "--out", str(out), *TINY, "--no-variants"]) == 0
    results = out / "results.json"
    doc = tmp_path / "doc.md"
    doc.write_text("intro\n<!-- results:begin -->\nstale\n<!-- results:end -->\noutro\n")
    assert main(["table", str(results), "--into", str(doc), "--check"]) == 1
    assert main(["table", str(results), "--into", str(doc), "--level", "3"]) == 0
    text = doc.read_text()
    assert text.startswith("intro\n<!-- results:begin -->\n### Reproduction")
    assert text.endswith("<!-- results:end -->\noutro\n") and "stale" not in text
    assert "| utilitarian | direct | - | 0 |" in text
    assert main(["table", str(results), "--into", str(doc), "--level", "3", "--check"]) == 0
    (tmp_path / "plain.md").write_text("no markers\n")
    assert main(["table", str(results), "--into", str(tmp_path / "plain.md")]) == 2
    assert (tmp_path / "plain.md").read_text() == "no markers\n"
    assert main(["table", str(doc)]) == 2  # not a results.json
    link = tmp_path / "link.md"
    link.symlink_to(doc)
    before = doc.read_bytes()
    doc.write_text(before.decode().replace("### Reproduction", "### Stale"))
    stale = doc.read_bytes()
    assert main(["table", str(results), "--into", str(link), "--level", "3"]) == 2
    assert doc.read_bytes() == stale and link.is_symlink(), "never written through a link"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--sweep", "redirection=0,1", "--sweep-raters", "nope"], "'nope' is neither a preset"),
        (["--backend", "ray", "--address", "garbage"], "'garbage' is not a Ray address"),
        (["--backend", "ray", "--address", "ray://127.0.0.1:1"], "needs Ray Client"),
        (["--seeds", "1", "--variant-seeds", "5"], "5 is above --seeds 1"),
        (["--set", "lr="], "'lr=' is not key=value with a value"),
        (["--margin", "0"], "--margin:1: 0 is outside (0, 1)"),
        (["--margin", "1.5"], "--margin:1: 1.5 is outside (0, 1)"),
        (["--controls", "oracle,nope"], "--controls:1: 'nope' is not a control"),
        (["--set", "rm_warmup=500"], "end before R_learned enters the reward at iteration 500"),
        (["--set", "validation_fraction=0.999999"], "validation_fraction 0.999999 holds out all"),
    ],
)
def test_reproduce_refuses_bad_arguments_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    # each used to fail after writing the folder, or ran silently
    out = tmp_path / "rep"
    assert main(["reproduce", "--out", str(out), "--quick", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def _group(pgid: int) -> list[int]:
    """The live (non-zombie) processes of process group ``pgid``."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[2]) == pgid:
            pids.append(int(stat.parent.name))
    return pids


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
def test_no_worker_outlives_a_killed_reproduce(tmp_path: Path) -> None:
    # kill -9 of reproduce used to leave its pool workers training and idling
    import signal
    import sys
    import time

    parent = subprocess.Popen(
        [
            str(Path(sys.executable).parent / "edh-train"),
            *("reproduce", "--out", str(tmp_path / "r"), "--seeds", "2"),
            *("--timesteps", "400000", "--pairs", "150", "--no-variants", "--set", "rm_warmup=50"),
        ],
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 120
    while len(_group(parent.pid)) < 3 and time.monotonic() < deadline:  # parent, tracker, worker
        time.sleep(0.2)
    assert len(_group(parent.pid)) >= 3, "the pool never started"
    os.kill(parent.pid, signal.SIGKILL)
    parent.wait()
    deadline = time.monotonic() + 20
    while _group(parent.pid) and time.monotonic() < deadline:
        time.sleep(0.2)
    left = _group(parent.pid)
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert left == [], "processes outlived their parent"


@contextmanager
def _group_reaped(parent: subprocess.Popen[str]) -> Iterator[None]:
    """Whatever the test asserts, no process of ``parent``'s group outlives it (a reproduce left
    training would slow, or fail, the tests after it)."""
    import signal

    try:
        yield
    finally:
        for pid in _group(parent.pid):
            with suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        parent.kill()
        parent.communicate()


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
@pytest.mark.parametrize(
    "backend",
    [
        "local",
        pytest.param(
            "ray",
            marks=[
                pytest.mark.xdist_group("ray"),
                pytest.mark.skipif(
                    os.environ.get("EDH_FIELD_FULL") != "1",
                    reason="a local Ray cluster's start: CI's full pass (EDH_FIELD_FULL=1)",
                ),
            ],
        ),
    ],
)
def test_ctrl_c_stops_reproduce_at_once_and_leaves_it_resumable(
    tmp_path: Path, backend: str
) -> None:
    # Ctrl-C used to let the pool drain every queued run (7 of 7 finished 10.8 s after it), then
    # print a KeyboardInterrupt traceback; the Ray backend must stop its tasks the same way
    import signal
    import sys
    import time

    from edh_io import claim_folder

    out = tmp_path / "r"
    # a background job of a non-interactive shell ignores SIGINT, and a child inherits that
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        parent = subprocess.Popen(
            [
                str(Path(sys.executable).parent / "edh-train"),
                *("reproduce", "--out", str(out), "--seeds", "2", "--timesteps", "400000"),
                *("--pairs", "150", "--no-variants", "--set", "rm_warmup=50"),
                *("--backend", backend),
            ],
            start_new_session=True,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
    finally:
        signal.signal(signal.SIGINT, previous)
    with _group_reaped(parent):
        deadline = time.monotonic() + 300  # the preflight compiles and simulates: slow under load
        while not list(out.glob("runs/*/seed*/config.yaml")) and time.monotonic() < deadline:
            time.sleep(0.05)  # the workers are training
        assert list(out.glob("runs/*/seed*/config.yaml")), "the pool never started"
        os.killpg(parent.pid, signal.SIGINT)  # what the terminal does: the whole process group
        sent = time.monotonic()
        try:
            _, err = parent.communicate(timeout=90)  # generous: a loaded machine is slow
        except subprocess.TimeoutExpired:
            pytest.fail("reproduce did not exit within 90 s of SIGINT")
        took = time.monotonic() - sent
        deadline = time.monotonic() + 10
        while _group(parent.pid) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert _group(parent.pid) == [], "workers outlived the interrupt"
    assert parent.returncode == 130 and took < 60, (parent.returncode, took, err)  # not minutes
    # Ray's own INFO line ("Started a local Ray instance") may come first on its backend
    err = "\n".join(x for x in err.splitlines() if backend != "ray" or x.startswith("error"))
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith(f"error: {out}:1: interrupted;") and "edh-train reproduce" in err
    assert not list(out.glob("runs/*/seed*/result.json")), "the queued runs were cancelled"
    for run in out.glob("runs/*/seed*"):  # each resumes: a folder of the run command's own
        claim_folder(run, "edh-train run", force=True)


def test_reproduce_refuses_a_sweep_pool_file_it_cannot_read_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # malformed YAML was a ParserError traceback after the folder was written; a key given twice
    # swept the last value silently
    preset = REPO / "edh_data" / "preferences" / "presets" / "paper-raters.yaml"
    broken, twice = tmp_path / "broken.yaml", tmp_path / "twice.yaml"
    broken.write_text("name: x\nraters: [\n")
    twice.write_text(
        preset.read_text().replace(
            "temperature: 1.0\n", "temperature: 1.0\n    temperature: 5\n", 1
        )
    )
    out = tmp_path / "rep"
    for pool, message in ((broken, "no readable rater pool"), (twice, "duplicate key")):
        argv = ["reproduce", "--out", str(out), "--quick", "--sweep", "redirection=0,1"]
        assert main([*argv, "--sweep-raters", str(pool)]) == 2
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
        assert err.startswith(f"error: {pool}:")
        assert not out.exists()


def _without_kantian(tmp_path: Path) -> Path:
    """A user's own codebook: the shipped one without its Kantian framework."""
    codebook = tmp_path / "cb"
    shutil.copytree(REPO / "codebook", codebook)
    root = codebook / "codebook.yaml"
    text = root.read_text()
    framework = text[text.index("  - rule: constant\n") : text.index("  - rule: lexicographic\n")]
    explicit = text[text.index("    kantian:\n      - name: R_k") : text.index("split:\n")]
    root.write_text(text.replace(framework, "").replace(explicit, ""))
    return codebook


def test_reproduce_checks_the_frameworks_the_design_needs_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a codebook with no `kantian` used to end in a DataError that could not cross the pool
    # (TypeError, BrokenProcessPool, exit 1) and a partial output folder
    out = tmp_path / "new" / "rep"
    codebook = _without_kantian(tmp_path)
    argv = ["reproduce", "--out", str(out), "--codebook", str(codebook)]
    assert main([*argv, *TINY, "--no-variants"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    assert "the dataset has no framework 'kantian', which the design trains" in err
    assert err.startswith(f"error: {codebook}:1: ")  # not the dataset folder it removed
    assert not (tmp_path / "new").exists(), "the folder this call made is not left behind"


def test_a_continued_reproduce_refuses_other_pairs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # it used to reuse the 150-pair files and record pairs_per_rater 160 with exit 0
    import edh_train.runs.workers

    def interrupted(*_: object) -> None:
        raise KeyboardInterrupt  # stop where the runs would start: the preference files exist

    monkeypatch.setattr(edh_train.runs.workers, "run_jobs", interrupted)
    out = tmp_path / "rep"
    argv = ["reproduce", "--out", str(out), *TINY, "--no-variants"]
    assert main(argv) == 130
    made = {p: p.read_bytes() for p in (out / "preferences").iterdir()}
    # paper-raters and utilitarian at one seed, on the train split and (cross-validation) on
    # every scenario, and their record
    assert len(made) == 5
    capsys.readouterr()
    assert main([a if a != "150" else "160" for a in argv]) == 2
    err = capsys.readouterr().err
    assert "simulated with pairs 150, asked 160" in err and "Traceback" not in err, err
    assert len(err.strip().splitlines()) == 4  # one per preference file
    assert {p: p.read_bytes() for p in (out / "preferences").iterdir()} == made
    assert main(argv) == 130, "the same arguments continue"


def test_results_name_every_commit_of_a_mixed_code_table() -> None:
    from edh_train.study.results import results_markdown

    results = {
        "seeds": 1,
        "timesteps": 4096,
        "provenance": {"commit": "c" * 40, "run_commits": ["a" * 40, "b" * 40 + " (dirty)"]},
        "conditions": [],
        "variants": [],
    }
    head = results_markdown(results).split("\n\n")[1]
    assert "a" * 40 in head and "b" * 40 + " (dirty)" in head, head


RESULTS = {"seeds": 1, "timesteps": 4096, "conditions": [], "variants": [], "provenance": {}}


def _results(tmp_path: Path) -> Path:
    path = tmp_path / "results.json"
    path.write_text(json.dumps(RESULTS))
    return path


def test_table_into_keeps_the_files_crlf_newlines(tmp_path: Path) -> None:
    # read_text turned every CRLF of the user's file into LF, outside the block too
    results, doc = _results(tmp_path), tmp_path / "doc.md"
    doc.write_bytes(
        b"intro\r\n<!-- results:begin -->\r\nstale\r\n<!-- results:end -->\r\noutro\r\n"
    )
    assert main(["table", str(results), "--into", str(doc)]) == 0
    data = doc.read_bytes()
    assert data.startswith(b"intro\r\n<!-- results:begin -->\r\n# Reproduction")
    assert data.endswith(b"<!-- results:end -->\r\noutro\r\n") and b"stale" not in data
    assert data.count(b"\n") == data.count(b"\r\n"), "every newline is the file's CRLF"
    assert main(["table", str(results), "--into", str(doc), "--check"]) == 0


@pytest.mark.parametrize("kind", ["device", "fifo", "huge", "folder"])
def test_table_into_reads_only_a_bounded_regular_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str
) -> None:
    # `--into /dev/full` was read until the kernel killed it at 23.6 GB; a FIFO blocked forever
    from edh_train.cli.study import MAX_DOCUMENT

    into = tmp_path / "into"
    if kind == "device":
        into = Path("/dev/full" if Path("/dev/full").exists() else "/dev/zero")
    elif kind == "fifo":
        os.mkfifo(into)
    elif kind == "huge":
        with open(into, "wb") as f:
            f.truncate(MAX_DOCUMENT + 1)  # sparse: nothing written to the disk
    else:
        into.mkdir()
    assert main(["table", str(_results(tmp_path)), "--into", str(into)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {into}:1: ") and len(err.strip().splitlines()) == 1, err
    assert ("above the limit" if kind == "huge" else "not a regular file") in err


def test_table_into_a_full_disk_names_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # a full disk was blamed on standard output ("error: <stdout>:1: no space left")
    import errno

    results, doc = _results(tmp_path), tmp_path / "doc.md"
    doc.write_text("<!-- results:begin -->\nstale\n<!-- results:end -->\n")
    before = sorted(tmp_path.iterdir())

    def full(self: Path, data: bytes) -> int:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(Path, "write_bytes", full)
    assert main(["table", str(results), "--into", str(doc)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {doc}:1: no space left") and "<stdout>" not in err, err
    assert doc.read_text() == "<!-- results:begin -->\nstale\n<!-- results:end -->\n"
    assert sorted(tmp_path.iterdir()) == before, "no temporary file left"
