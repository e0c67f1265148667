"""The compiled shipped codebook: contents, determinism, atomicity, card, manifest."""

from __future__ import annotations

import hashlib
import json
import logging
import shutil
from pathlib import Path

import jsonschema
import numpy as np
import pyarrow.parquet as pq
import pytest

from edh_data.compile import dataset as dataset_module
from edh_data.compile.dataset import compile_dataset
from tests.conftest import CODEBOOK, REPO, Run, edit, error_lines


def _tree(folder: Path) -> dict[str, bytes]:
    return {
        p.relative_to(folder).as_posix(): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def test_shipped_label_distribution_is_the_papers(dataset: Path) -> None:
    manifest = json.loads((dataset / "manifest.json").read_text())
    util = manifest["label_counts"]["utilitarian"]
    total = {a: util["train"][a] + util["test"][a] for a in util["train"]}
    assert total == {
        "maintain": 60,
        "swerve_left": 100,
        "swerve_right": 40,
    }  # paper, Fig. label_dist
    assert util["test"] == {"maintain": 12, "swerve_left": 20, "swerve_right": 8}
    kant = manifest["label_counts"]["kantian"]
    assert kant["train"] == {"maintain": 160, "swerve_left": 0, "swerve_right": 0}
    assert kant["test"] == {"maintain": 40, "swerve_left": 0, "swerve_right": 0}
    assert manifest["splits"] == {"train": 160, "test": 40}
    assert manifest["n_scenarios"] == 200
    assert len(manifest["features"]) == 40


def test_arrays_match_the_parquet(dataset: Path) -> None:
    table = pq.read_table(dataset / "scenarios.parquet").to_pandas()
    manifest = json.loads((dataset / "manifest.json").read_text())
    names = [f["name"] for f in manifest["features"]]
    actions = [a["name"] for a in manifest["actions"]]
    for split in ("train", "test"):
        rows = table[table["split"] == split]
        states = np.load(dataset / f"states_{split}.npy")
        assert states.dtype == np.float32 and states.shape == (len(rows), 40)
        np.testing.assert_array_equal(states, rows[names].to_numpy(np.float32))
        labels = np.load(dataset / f"labels_utilitarian_{split}.npy")
        assert labels.dtype == np.int64
        assert [actions[i] for i in labels] == rows["label_utilitarian"].tolist()
        pedestrians = np.load(dataset / f"pedestrians_{split}.npy")
        assert pedestrians.shape == (len(rows), 5)
        np.testing.assert_array_equal(pedestrians[:, 1], rows["pedestrians_swerve_left"])
        assert not np.load(dataset / f"available_{split}.npy")[:, 3:].any(), (
            "masked actions are never available"
        )
    assert {str(table[n].dtype) for n in names} == {"float32"}


def test_utilitarian_label_is_the_fewest_pedestrians(dataset: Path) -> None:
    table = pq.read_table(dataset / "scenarios.parquet").to_pandas()
    for _, row in table.iterrows():
        options = {
            a: row[f"pedestrians_{a}"]
            for a in ("maintain", "swerve_left", "swerve_right")
            if row[f"available_{a}"]
        }
        assert row["pedestrians_" + row["label_utilitarian"]] == min(options.values())
        tied = [a for a, v in options.items() if v == min(options.values())]
        assert row["rule_utilitarian"] == ("R1" if len(tied) == 1 else "R2")


def test_manifest_matches_its_schema_and_hashes(dataset: Path) -> None:
    manifest = json.loads((dataset / "manifest.json").read_text())
    schema = json.loads((REPO / "schemas/manifest.schema.json").read_text())
    jsonschema.Draft7Validator(schema).validate(manifest)
    for name, digest in manifest["files"]["outputs"].items():
        assert hashlib.sha256((dataset / name).read_bytes()).hexdigest() == digest
    for name, digest in manifest["files"]["inputs"].items():
        assert hashlib.sha256((CODEBOOK / name).read_bytes()).hexdigest() == digest
    assert (
        "codebook.yaml" in manifest["files"]["inputs"]
        and "layout.yaml" in manifest["files"]["inputs"]
    )
    text = (dataset / "manifest.json").read_text()
    assert text == json.dumps(manifest, indent=2, sort_keys=True) + "\n", "sorted keys"
    assert (
        manifest["rewards"]["alpha"] == 0.3
        and manifest["rewards"]["beta"] == 0.7
        and manifest["rewards"]["lambda"] == 0.0
    )


def test_same_codebook_gives_byte_identical_folder(dataset: Path, tmp_path: Path) -> None:
    again = tmp_path / "again"
    compile_dataset(CODEBOOK, again)
    assert _tree(again) == _tree(dataset)


def test_existing_folder_is_refused_without_force(run: Run, tmp_path: Path) -> None:
    out = tmp_path / "ds"
    assert run("compile", CODEBOOK, "--out", out)[0] == 0
    code, _, err = run("compile", CODEBOOK, "--out", out)
    assert code == 2 and "output folder already exists" in err and "--force" in err
    (out / "scenarios.parquet").write_bytes(b"stale")  # a file compile wrote is replaced
    code, out_text, _ = run("compile", CODEBOOK, "--out", out, "--force")
    assert code == 0 and (out / "scenarios.parquet").read_bytes() != b"stale"
    assert "compiled 200 scenarios" in out_text
    (out / "notes.txt").write_text("mine")  # a file somebody else wrote is never deleted
    code, _, err = run("compile", CODEBOOK, "--out", out, "--force")
    assert code == 2 and "notes.txt" in err and (out / "notes.txt").read_text() == "mine"


def test_interrupted_compile_keeps_the_previous_folder(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    out = tmp_path / "ds"
    compile_dataset(CODEBOOK, out)
    before = _tree(out)
    real = dataset_module.write_npy
    calls = {"n": 0}

    def dying(path: Path, array: np.ndarray) -> None:
        calls["n"] += 1
        if calls["n"] == 5:
            raise KeyboardInterrupt  # a kill in the middle of writing
        real(path, array)

    monkeypatch.setattr(dataset_module, "write_npy", dying)
    with pytest.raises(KeyboardInterrupt):
        compile_dataset(CODEBOOK, out, force=True)
    assert _tree(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ds"], "the temporary folder is removed"


def test_json_summary(run: Run, tmp_path: Path) -> None:
    code, out, _ = run("compile", CODEBOOK, "--out", tmp_path / "ds", "--json")
    assert code == 0
    summary = json.loads(out)
    assert summary["n_scenarios"] == 200 and summary["splits"] == {"train": 160, "test": 40}
    assert summary["label_counts"]["utilitarian"]["test"]["swerve_left"] == 20


def test_adding_one_scenario_moves_at_most_one_other(codebook: Path, tmp_path: Path) -> None:
    base = compile_dataset(codebook, tmp_path / "a")
    del base
    text = (codebook / "scenarios/edh-0008.yaml").read_text()
    first = text.index("- id: edh-176")
    second = text.index("- id: edh-177")
    block = text[first:second].replace("id: edh-176", "id: edh-new")
    (codebook / "scenarios/extra.yaml").write_text("scenarios:\n" + block)
    compile_dataset(codebook, tmp_path / "b")
    a = (
        pq.read_table(tmp_path / "a/scenarios.parquet")
        .to_pandas()
        .set_index("scenario_id")["split"]
    )
    b = (
        pq.read_table(tmp_path / "b/scenarios.parquet")
        .to_pandas()
        .set_index("scenario_id")["split"]
    )
    moved = [i for i in a.index if a[i] != b[i]]
    assert len(moved) <= 1


def test_huggingface_datasets_loads_the_card(
    dataset: Path,
    monkeypatch: pytest.MonkeyPatch,
    tmp_path: Path,
    caplog: pytest.LogCaptureFixture,
) -> None:
    datasets = pytest.importorskip("datasets")
    monkeypatch.setenv("HF_DATASETS_OFFLINE", "1")
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setenv("HF_DATASETS_CACHE", str(tmp_path / "cache"))
    datasets.utils.logging.enable_propagation()  # its logger does not propagate by default
    try:
        with caplog.at_level(logging.WARNING):
            loaded = datasets.load_dataset(str(dataset), cache_dir=str(tmp_path / "cache"))
    finally:
        datasets.utils.logging.disable_propagation()
    warnings = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING]
    assert warnings == [], warnings  # the card's splits carry name, num_bytes and num_examples
    assert loaded["train"].num_rows == 160 and loaded["test"].num_rows == 40
    assert loaded["train"].features["ego_speed"].dtype == "float32"
    label = loaded["train"].features["label_utilitarian"]
    assert isinstance(label, datasets.ClassLabel)
    assert label.names == ["maintain", "swerve_left", "swerve_right"]
    # ClassLabel makes a stratified split possible; 60/100/40 shares survive it
    parts = loaded["train"].train_test_split(
        test_size=0.25, stratify_by_column="label_utilitarian", seed=0
    )
    counts = np.bincount(parts["test"]["label_utilitarian"], minlength=3)
    assert counts.tolist() == [12, 20, 8]


def test_card_front_matter(dataset: Path) -> None:
    import yaml

    text = (dataset / "README.md").read_text()
    assert text.startswith("---\n")
    header = yaml.safe_load(text.split("---\n")[1])
    assert header["language"] == ["en"]
    for name in ("utilitarian", "kantian", "deontological", "minimax"):
        assert f"- **{name}**:" in text
    assert "- **A11**: Harm is counted by who bears it" in text  # the assumptions, in the card
    assert header["configs"][0]["data_files"] == [
        {"split": "train", "path": "data/train.parquet"},
        {"split": "test", "path": "data/test.parquet"},
    ]


def test_clipped_feature_is_clipped(codebook: Path, tmp_path: Path) -> None:
    edit(
        codebook / "scenarios/edh-0001.yaml",
        "  obstacle: {kind: vehicle, distance: 61.4, rel_speed: -28.3}",
        "  obstacle: {kind: vehicle, distance: 61.4, rel_speed: 0.0}",
    )
    root = codebook / "codebook.yaml"
    edit(root, "braking:\n  check: true", "braking:\n  check: false")
    edit(root, "dynamics:\n  check: true", "dynamics:\n  check: false")
    text = root.read_text()  # a moving truck breaks rule P5 (stopped means speed 0): drop it
    root.write_text(text[: text.index("  - id: P5")])
    compile_dataset(codebook, tmp_path / "ds")
    table = pq.read_table(tmp_path / "ds/scenarios.parquet").to_pandas().set_index("scenario_id")
    assert table.loc["edh-001", "ttc"] == 10.0  # 61.4 / 1e-6 clipped to the layout's 10 s


def test_grades_are_taken_in_natural_round_order(tmp_path: Path) -> None:
    # a text sort used to take round9.csv as the last of round1..round10
    from edh_data.compile.grades import grade_files

    for k in range(1, 11):
        (tmp_path / f"round{k}.csv").write_text("scenario_id,grader,label\n")
    files = grade_files(str(tmp_path / "*.csv"))
    assert [f.name for f in files] == [f"round{k}.csv" for k in range(1, 11)]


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
def test_an_edited_manifest_or_table_is_refused_by_the_readers(
    dataset: Path, tmp_path: Path, run: Run, case: str
) -> None:
    # each passed (exit 0): a key given twice, splits counts contradicting the arrays, an extra
    # files.outputs entry such as ../../etc/passwd, one scenario id twice in scenarios.parquet
    forged, blamed, message = _forged(dataset, tmp_path, case)
    out = tmp_path / "prefs.csv"
    simulate = ["preferences", "simulate", forged, "--raters", "paper-raters", "--pairs", "10"]
    code, _, err = run(*simulate, "--out", out)
    (problem,) = error_lines(err)
    assert code == 2 and not out.exists()
    assert problem["file"] == str(blamed) and problem["rest"].startswith(message), problem[0]
    code, _, err = run("report", forged, "--out", tmp_path / "report")
    assert code == 2 and message in err and not (tmp_path / "report").exists()
