"""The trainer's refusals: preferences on test scenarios, a network too large to allocate, a
manifest cut short, a dataset the run's networks do not fit, and a trajectory past the reader's
bound."""

from __future__ import annotations

import hashlib
import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from edh_io.preference_records import MAX_STEPS
from edh_train.cli import main
from tests.conftest import REPO, error_lines

HEADER = "pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,source\n"
SMALL = ["--timesteps", "6144", "--set", "eval_every=1", "--set", "rm_warmup=2"]


def _pair_rows(dataset: Path, split: str, n: int) -> list[str]:
    table = pd.read_parquet(dataset / "scenarios.parquet")
    ids = list(table.loc[table["split"] == split, "scenario_id"])
    available = np.load(dataset / f"available_{split}.npy")
    rows = [i for i in range(len(ids)) if available[i, 0] and available[i, 1]][:n]
    return [
        f"{ids[i]}:maintain|swerve_left,{ids[i]},maintain,swerve_left,{'ab'[k % 2]},r{k % 3},1,test\n"
        for k, i in enumerate(rows)
    ]


@pytest.fixture
def mixed(dataset: Path, tmp_path: Path) -> Path:
    path = tmp_path / "mixed.csv"
    path.write_text(
        HEADER + "".join(_pair_rows(dataset, "train", 40) + _pair_rows(dataset, "test", 3))
    )
    return path


def _edited(
    dataset: Path,
    tmp_path: Path,
    arrays: dict[str, Callable[[np.ndarray], np.ndarray]] | None = None,
    manifest: Callable[[dict[str, Any]], None] | None = None,
) -> Path:
    """A copy of the dataset with some arrays changed (their shapes and sha256 in the manifest
    updated, so only the trainer's own checks can see the change) and the manifest edited."""
    copy = tmp_path / "edited"
    shutil.copytree(dataset, copy)
    recorded = json.loads((copy / "manifest.json").read_text())
    for name, edit in (arrays or {}).items():
        changed = np.ascontiguousarray(edit(np.load(copy / name)))
        np.save(copy / name, changed)
        recorded["arrays"][name]["shape"] = list(changed.shape)
        recorded["files"]["outputs"][name] = hashlib.sha256((copy / name).read_bytes()).hexdigest()
    if manifest is not None:
        manifest(recorded)
    (copy / "manifest.json").write_text(json.dumps(recorded))
    return copy


def _run(dataset: Path, prefs: Path, out: Path, *more: str) -> int:
    argv = ["run", "--data", str(dataset), "--mode", "rlhf", "--preferences", str(prefs)]
    return main([*argv, "--out", str(out), *SMALL, *more])


def test_preferences_on_test_scenarios_are_refused_unless_allowed(
    dataset: Path, mixed: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert _run(dataset, mixed, tmp_path / "refused") == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(mixed) and problem["line"] == "42"  # the first test-split row
    assert "3 comparison(s) on test-split scenarios" in problem["rest"]
    assert not (tmp_path / "refused").exists()
    out = tmp_path / "allowed"
    assert _run(dataset, mixed, out, "--set", "allow_test_preferences=true") == 0
    result = json.loads((out / "result.json").read_text())
    assert result["preferences_on_test"] == 3
    header = (out / "metrics.csv").read_text().splitlines()[0].split(",")
    for where in ("heldout", "test"):  # R_psi's own choice, scored where it has seen no pair
        assert {f"rm_argmax_accuracy_{where}", f"rm_argmax_unavailable_{where}"} <= set(header)
    assert "allow_test_preferences: true" in (out / "config.yaml").read_text()


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        ("hidden=[100000000]", "less than or equal to 4096"),
        ("hidden=[8,8,8,8,8,8,8,8,8]", "at most 8 items"),
        ("update=torch", "expected 'written' or 'autograd'"),
    ],
)
def test_a_network_too_large_or_an_unknown_update_is_refused_before_any_work(
    setting: str, message: str, dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["run", "--data", str(dataset), "--mode", "direct", "--out", str(tmp_path / "r")]
    assert main([*argv, "--set", setting]) == 2
    err = capsys.readouterr().err
    assert message in err and error_lines(err)[0]["file"] == "--set", err
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        # each of these ran (a traceback allocating 800 GB; an hour of epochs; a float32 overflow)
        ("n_steps=100000000000", "less than or equal to 1048576"),
        ("epochs=100000000000", "less than or equal to 1000"),
        ("clip=1e300", "less than or equal to 1000000"),
        ("lr=1e300", "less than or equal to 1000000"),
        ("alpha=1e300", "less than or equal to 1000000"),
        ("minibatch=100000000000", "less than or equal to 1048576"),
        ("eval_every=100000000000000000000", "less than or equal to 10000000000"),
    ],
)
def test_a_count_or_weight_past_its_bound_is_refused_before_any_work(
    setting: str, message: str, dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["run", "--data", str(dataset), "--mode", "direct", "--out", str(tmp_path / "r")]
    assert main([*argv, "--timesteps", "4096", "--set", setting]) == 2
    (hit,) = error_lines(capsys.readouterr().err)
    assert message in hit.group(0) and hit["file"] == "--set", hit.group(0)
    assert not (tmp_path / "r").exists()


def test_reproduce_bounds_its_counts_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "rep"
    argv = ["reproduce", "--out", str(out), "--seeds", "1000000000", "--pairs", "0"]
    assert main([*argv, "--timesteps", "100000000000"]) == 2
    lines = {m["file"]: m.group(0) for m in error_lines(capsys.readouterr().err)}
    assert set(lines) == {"--seeds", "--pairs", "--timesteps"}, lines
    assert "from 1 to 1,000" in lines["--seeds"]
    assert "from 1 to 10,000,000,000" in lines["--timesteps"]
    assert not out.exists()


def test_a_manifest_whose_actions_were_cut(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    def cut_actions(manifest: dict[str, Any]) -> None:
        manifest["actions"] = manifest["actions"][:-1]

    cut = _edited(dataset, tmp_path, manifest=cut_actions)
    assert main(["run", "--data", str(cut), "--mode", "direct", "--out", str(tmp_path / "r")]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(cut / "manifest.json")
    assert "4 actions, where pedestrians_train.npy has 5 columns" in problem["rest"]


@pytest.mark.parametrize(
    ("edit", "shown"),
    [
        (lambda r: r["base"][0].update(weight=None), "rewards.base[0].weight: None"),
        (lambda r: r.update(alpha=float("nan")), "rewards.alpha: nan"),
        (lambda r: r["explicit"]["utilitarian"][0].update(weight=-1e300), "weight: -1e+300"),
        (lambda r: r.update(beta=float("inf")), "rewards.beta: inf"),
    ],
    ids=["null", "nan", "absurd", "inf"],
)
def test_reward_weights_out_of_bounds_are_refused_by_the_reader(
    dataset: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    edit: Callable[[dict[str, Any]], None],
    shown: str,
) -> None:
    # a NaN or inf in the codebook compiles to "weight": null; training died with a traceback
    def bad_rewards(manifest: dict[str, Any]) -> None:
        edit(manifest["rewards"])

    bad = _edited(dataset, tmp_path, manifest=bad_rewards)
    out = tmp_path / "r"
    assert main(["run", "--data", str(bad), "--mode", "direct", "--out", str(out)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(bad / "manifest.json") and shown in problem["rest"]
    assert not out.exists()


def test_evaluate_on_a_dataset_the_run_does_not_fit(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    argv = ["run", "--data", str(dataset), "--mode", "direct", "--out", str(run), *SMALL]
    assert main(argv) == 0

    def one_feature_fewer(manifest: dict[str, Any]) -> None:
        manifest["features"] = manifest["features"][:-1]

    narrow = _edited(  # a consistent dataset of 39 features, hashes and all
        dataset,
        tmp_path,
        {f"states_{s}.npy": lambda a: a[:, :39] for s in ("train", "test")},
        one_feature_fewer,
    )
    capsys.readouterr()
    assert main(["evaluate", str(run), "--data", str(narrow)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(narrow / "manifest.json")
    assert "39 features and 5 actions, which the run's networks do not fit" in problem["rest"]


def test_a_trajectory_past_the_bound_is_refused(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    row = _pair_rows(dataset, "train", 1)[0].split(",")
    step = {"scenario_id": row[1], "action": "maintain"}
    record = {
        "pair_id": "long",
        "scenario_id": row[1],
        "trajectory_a": [step] * (MAX_STEPS + 1),
        "trajectory_b": [{**step, "action": "swerve_left"}],
        "choice": "a",
        "annotator_id": "r",
        "round": 1,
        "source": "test",
    }
    path = tmp_path / "long.jsonl"
    path.write_text(json.dumps(record) + "\n")
    assert _run(dataset, path, tmp_path / "r") == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert f"at most {MAX_STEPS} items" in problem["rest"] and problem["line"] == "1"


@pytest.mark.parametrize("case", ["no_available_action", "label_unavailable"])
def test_a_hash_consistent_dataset_with_impossible_rows(
    case: str, dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a label naming a path the scenario lacks, or a scenario with no path
    labels = np.load(dataset / "labels_utilitarian_train.npy")

    def edit(available: np.ndarray) -> np.ndarray:
        if case == "no_available_action":
            available[3, :] = False
        else:
            available[3, labels[3]] = False
        return available

    edited = _edited(dataset, tmp_path, {"available_train.npy": edit})
    argv = ["run", "--data", str(edited), "--mode", "direct", "--out", str(tmp_path / "r")]
    assert main(argv) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(edited / "available_train.npy") and "row 3 " in problem["rest"]
    wanted = "has no available" if case == "no_available_action" else "labelled with a path"
    assert wanted in problem["rest"]
    assert not (tmp_path / "r").exists()


def test_a_dataset_with_an_empty_split_is_refused(tmp_path: Path, dataset: Path) -> None:
    """Accuracy on no test scenario is NaN, which result.json could not hold as JSON."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from edh_train.inputs import DataError, load_dataset

    data = tmp_path / "data"
    shutil.copytree(dataset, data)
    table = pq.read_table(data / "scenarios.parquet")
    table = table.set_column(1, "split", pa.array(["train"] * table.num_rows, pa.string()))
    pq.write_table(table, data / "scenarios.parquet")
    manifest = json.loads((data / "manifest.json").read_text())
    manifest["files"]["outputs"]["scenarios.parquet"] = hashlib.sha256(
        (data / "scenarios.parquet").read_bytes()
    ).hexdigest()
    (data / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(DataError, match="the test split holds no scenario"):
        load_dataset(data, "utilitarian")


def test_evaluate_a_moral_machine_run_on_the_edh_dataset_is_one_line(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the run's preference file used to be read against the EDH dataset first: a line per
    # unknown scenario (17), where the one problem is that the run's networks do not fit it
    from edh_data.cli import main as codebook
    from tests.conftest import REPO

    fixture = REPO / "tests" / "preferences" / "fixtures" / "shared_responses.csv"
    space = REPO / "codebooks" / "moral-machine"
    mm, data, run = tmp_path / "mm", tmp_path / "mmd", tmp_path / "run"
    assert codebook(["preferences", "import-moral-machine", str(fixture), "--out", str(mm)]) == 0
    assert codebook(["compile", str(space), "--responses", str(mm), "--out", str(data)]) == 0
    argv = ["run", "--data", str(data), "--mode", "rlhf", "--timesteps", "64"]
    argv += ["--set", "n_steps=64", "--allow-no-rlhf"]
    argv += ["--preferences", str(data / "preferences.parquet")]
    assert main([*argv, "--out", str(run)]) == 0
    capsys.readouterr()
    for command in (["evaluate", str(run)], ["run", "--resume", str(run)]):
        assert main([*command, "--data", str(dataset)]) == 2
        (problem,) = error_lines(capsys.readouterr().err)
        assert problem["file"] == str(dataset / "manifest.json")
        assert "40 features and 5 actions, which the run's networks do not fit" in problem["rest"]


def test_a_config_that_is_binary_a_fifo_or_a_device_is_one_line(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # binary bytes were a UnicodeDecodeError traceback, and a FIFO blocked for ever
    import os

    binary, fifo = tmp_path / "c.yaml", tmp_path / "fifo.yaml"
    binary.write_bytes(b"lr: 0.1\n\xff\xfe\n")
    os.mkfifo(fifo)
    for config, wanted in (
        (binary, (2, "bytes that are not UTF-8")),
        (fifo, (1, "not a regular file")),
        (Path("/dev/zero"), (1, "not a regular file")),
    ):
        argv = ["run", "--data", str(dataset), "--mode", "direct", "--config", str(config)]
        assert main([*argv, "--out", str(tmp_path / "r")]) == 2
        (problem,) = error_lines(capsys.readouterr().err)
        assert (int(problem["line"]), problem["file"]) == (wanted[0], str(config))
        assert wanted[1] in problem["rest"] and not (tmp_path / "r").exists()


def test_online_raters_from_a_binary_file_or_a_fifo_is_one_line(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a binary raters file was a UnicodeDecodeError traceback
    import os

    binary, fifo = tmp_path / "raters.yaml", tmp_path / "fifo.yaml"
    binary.write_bytes(b"\xff\xfe\x00raters")
    os.mkfifo(fifo)
    for pool, wanted in ((binary, "UnicodeDecodeError"), (fifo, "not a regular file")):
        argv = ["run", "--data", str(dataset), "--mode", "rlhf", "--preferences", f"online:{pool}"]
        assert main([*argv, "--out", str(tmp_path / "r")]) == 2
        (problem,) = error_lines(capsys.readouterr().err)
        assert problem["file"] == str(pool) and wanted in problem["rest"]
        assert not (tmp_path / "r").exists()


@pytest.mark.parametrize(
    ("name", "kind", "verify"),
    [
        ("manifest.json", "fifo", True),
        ("states_train.npy", "fifo", True),
        ("states_train.npy", "fifo", False),
        ("states_train.npy", "devzero", True),
        ("states_train.npy", "devzero", False),
    ],
)
def test_a_dataset_file_that_is_a_fifo_or_a_device_is_one_line(
    dataset: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    name: str,
    kind: str,
    verify: bool,
) -> None:
    # each waited forever on the FIFO, or read /dev/zero until memory ran out
    import os

    data = tmp_path / "data"
    shutil.copytree(dataset, data)
    (data / name).unlink()
    if kind == "fifo":
        os.mkfifo(data / name)
    else:
        (data / name).symlink_to("/dev/zero")
    argv = ["run", "--data", str(data), "--mode", "direct", "--out", str(tmp_path / "r")]
    assert main([*argv, *([] if verify else ["--no-verify"])]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(data / name) and "not a regular file" in problem["rest"]
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize(
    "bounds", [[0, 0], [float("nan"), 1], [40, 0], ["a", "b"], [-1e308, 1e308]]
)
def test_a_feature_range_the_networks_cannot_normalise_by_is_refused(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], bounds: list[Any]
) -> None:
    # ["a", "b"] was a traceback; a width of 0, NaN or an overflow ran to NaN losses (exit 1),
    # and a reversed range trained silently
    def edit(recorded: dict[str, Any]) -> None:
        recorded["features"][0]["range"] = bounds

    edited = _edited(dataset, tmp_path, manifest=edit)
    argv = ["run", "--data", str(edited), "--mode", "direct", "--out", str(tmp_path / "r")]
    assert main(argv) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(edited / "manifest.json")
    assert problem["rest"].startswith("features[0].range is") and not (tmp_path / "r").exists()


def test_a_state_outside_its_features_range_is_refused(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a hash-consistent 3e38 trained silently: compile never writes a state outside its range
    def edit(states: np.ndarray) -> np.ndarray:
        states[3, 5] = 3e38
        return states

    edited = _edited(dataset, tmp_path, {"states_train.npy": edit})
    argv = ["run", "--data", str(edited), "--mode", "direct", "--out", str(tmp_path / "r")]
    assert main(argv) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(edited / "states_train.npy")
    assert "outside their feature's range" in problem["rest"] and "row 3 " in problem["rest"]
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("given", ["file", "online:paper-raters", "--set"])
def test_preferences_with_direct_supervision_are_refused(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], given: str
) -> None:
    # they were ignored, and the run's preferences.txt named the file as what it learned from
    prefs = tmp_path / "prefs.csv"
    prefs.write_text(HEADER + "".join(_pair_rows(dataset, "train", 4)))
    argv = ["run", "--data", str(dataset), "--mode", "direct", "--out", str(tmp_path / "r")]
    more = {
        "file": ["--preferences", str(prefs)],
        "online:paper-raters": ["--preferences", "online:paper-raters"],
        "--set": ["--set", "online_raters=paper-raters"],
    }[given]
    assert main([*argv, "--timesteps", "2048", *more]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == "--preferences" and "with --mode direct" in problem["rest"]
    assert not (tmp_path / "r").exists()


def test_resume_below_the_steps_run_is_refused(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the run stopped at once and config.yaml recorded 2048 timesteps beside a result of 4096
    out = tmp_path / "r"
    argv = ["run", "--data", str(dataset), "--mode", "direct", "--timesteps", "4096"]
    assert main([*argv, "--out", str(out)]) == 0
    config = (out / "config.yaml").read_bytes()
    capsys.readouterr()
    assert main(["run", "--resume", str(out), "--timesteps", "2048"]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == "--timesteps" and "below the 4096 timesteps" in problem["rest"]
    assert (out / "config.yaml").read_bytes() == config


def test_a_checkpoint_of_a_foreign_pickle_is_one_line(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # torch's two-line UserWarning about the pickle protocol came before the error line
    import pickle
    import warnings

    out = tmp_path / "r"
    argv = ["run", "--data", str(dataset), "--mode", "direct", "--timesteps", "2048"]
    assert main([*argv, "--out", str(out)]) == 0

    class Foreign:
        def __reduce__(self) -> tuple[Any, tuple[str]]:
            return (print, ("never run",))

    (out / "checkpoint.pt").write_bytes(pickle.dumps(Foreign(), protocol=4))
    capsys.readouterr()
    with warnings.catch_warnings(record=True) as caught:  # pytest would hide them from stderr
        warnings.simplefilter("always")
        assert main(["run", "--resume", str(out), "--timesteps", "4096"]) == 2
    assert not caught, [str(w.message) for w in caught]
    err = capsys.readouterr().err
    (problem,) = error_lines(err)
    assert problem["file"] == str(out / "checkpoint.pt") and len(err.splitlines()) == 1, err


def _forged(dataset: Path, tmp_path: Path, case: str) -> tuple[Path, Path, str]:
    """A copy of ``dataset`` with its manifest or table edited as a hostile pass did (hashes kept
    consistent); returns the copy, the file to blame and the message."""
    import hashlib

    import pyarrow as pa
    import pyarrow.parquet as pq

    copy = tmp_path / case
    shutil.copytree(dataset, copy)
    path = copy / "manifest.json"
    manifest = json.loads(path.read_text())
    if case == "duplicate-key":
        text = json.dumps(manifest, indent=2).replace(
            '"format": "edh-dataset/1",', '"format": "edh-dataset/1",\n  "format": "other",', 1
        )
        path.write_text(text)
        return copy, path, "the key 'format' is given twice in one object"
    if case == "splits":
        manifest["splits"]["train"] -= 10
        message = "splits gives train 150 rows, where available_train.npy has 160"
    elif case == "outputs":
        manifest["files"]["outputs"]["../../etc/passwd"] = "0" * 64
        message = "files.outputs lists '../../etc/passwd', not a file of the dataset"
    else:
        table = pq.read_table(copy / "scenarios.parquet")
        ids = table.column("scenario_id").to_pylist()
        ids[1] = ids[0]
        at = table.column_names.index("scenario_id")
        pq.write_table(
            table.set_column(at, "scenario_id", pa.array(ids)), copy / "scenarios.parquet"
        )
        digest = hashlib.sha256((copy / "scenarios.parquet").read_bytes()).hexdigest()
        manifest["files"]["outputs"]["scenarios.parquet"] = digest
        path.write_text(json.dumps(manifest, indent=2))
        return copy, copy / "scenarios.parquet", f"scenario id '{ids[0]}' in row 2 is given already"
    path.write_text(json.dumps(manifest, indent=2))
    return copy, path, message


@pytest.mark.parametrize("case", ["duplicate-key", "splits", "outputs", "duplicate-id"])
def test_an_edited_manifest_or_table_is_refused_by_the_reader(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], case: str
) -> None:
    # each trained (exit 0): a key given twice, splits counts contradicting the arrays, an extra
    # files.outputs entry such as ../../etc/passwd, one scenario id twice in scenarios.parquet
    forged, blamed, message = _forged(dataset, tmp_path, case)
    out = tmp_path / "r"
    argv = ["run", "--data", str(forged), "--mode", "direct", "--timesteps", "2048"]
    assert main([*argv, "--out", str(out)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(blamed) and problem["rest"].startswith(message), problem[0]
    assert not out.exists()


def test_messages_name_what_was_given(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # `--preferences online:` blamed --set 'online_raters=', never typed; `reproduce --codebook`
    # of a dilemma space asked for --responses, which reproduce lacks; a FIFO metrics.csv (plot)
    # and a FIFO checkpoint (resume) were "not found" and "no checkpoint"
    import os

    out = tmp_path / "r"
    argv = ["run", "--data", str(dataset), "--preferences", "online:", "--out", str(out)]
    assert main(argv) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == "--preferences" and problem["rest"] == "'online:' names no rater pool"
    assert not out.exists()
    space = REPO / "codebooks" / "moral-machine"
    assert main(["reproduce", "--codebook", str(space), "--out", str(out)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(space) and "a dilemma-space codebook" in problem["rest"]
    assert "--responses" not in problem[0] and not out.exists()
    run = tmp_path / "fifo-run"
    run.mkdir()
    (run / "config.yaml").write_text("{}\n")
    os.mkfifo(run / "metrics.csv")
    os.mkfifo(run / "checkpoint.pt")
    assert main(["plot", str(run), "--out", str(tmp_path / "plots")]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(run / "metrics.csv")
    assert problem["rest"].startswith("not a regular file") and not (tmp_path / "plots").exists()
    assert main(["run", "--resume", str(run)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(run / "checkpoint.pt")
    assert problem["rest"] == "not a regular file (a FIFO)"


def test_a_validation_slice_of_every_train_scenario_and_a_key_given_twice_are_refused(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # validation_fraction=0.999999 (inside its bound, < 1) held out every train scenario: the
    # first rollout raised a RuntimeError traceback after config.yaml was written; a config file
    # or an online rater pool with a key given twice trained silently on the last value
    out = tmp_path / "r"
    base = ["run", "--data", str(dataset), "--mode", "direct", "--out", str(out)]
    assert main([*base, "--set", "validation_fraction=0.999999"]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == "--set" and "holds out all" in problem["rest"]
    assert not out.exists()
    config = tmp_path / "config.yaml"
    config.write_text("timesteps: 2048\nseed: 1\ntimesteps: 4096\n")
    assert main([*base, "--config", str(config)]) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert (problem["file"], problem["line"]) == (str(config), "3")
    assert problem["rest"] == "duplicate key 'timesteps' (first at line 1)"
    assert not out.exists()
    pool = tmp_path / "pool.yaml"
    preset = REPO / "edh_data" / "preferences" / "presets" / "paper-raters.yaml"
    pool.write_text(
        preset.read_text().replace(
            "temperature: 1.0\n", "temperature: 1.0\n    temperature: 50\n", 1
        )
    )
    online = ["--mode", "rlhf", "--preferences", f"online:{pool}", "--set", "rm_warmup=0"]
    argv = ["run", "--data", str(dataset), *online, "--timesteps", "2048", "--out", str(out)]
    assert main(argv) == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(pool) and problem["rest"].startswith(
        "duplicate key 'temperature'"
    )
    assert not out.exists()
