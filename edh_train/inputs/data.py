"""Reading what the trainer trains on: a compiled dataset folder and a preference file.

The trainer never imports ``edh_data``. Its contract is the dataset format: ``manifest.json`` (whose
JSON Schema is ``schemas/manifest.schema.json``) and the ``.npy`` arrays it lists, and the
preference file format (CSV ``pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,
source``, or JSONL with trajectories).
"""

from __future__ import annotations

import hashlib
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edh_io import verified
from edh_io.preferences import check_comparisons, read_comparisons


class DataError(Exception):
    """Bad training input: one ``error: FILE:LINE: ...`` line per problem, exit 2."""

    def __init__(self, file: Path | str, line: int, message: str, expected: str) -> None:
        super().__init__(f"error: {file}:{line}: {message}; expected {expected}")


@dataclass(frozen=True)
class Split:
    """One split's arrays."""

    ids: list[str]
    """Scenario ids."""
    states: np.ndarray
    """float32 [n, f]: raw state vectors."""
    labels: np.ndarray
    """int64 [n]: the trained framework's label (global action index)."""
    pedestrians: np.ndarray
    """int64 [n, actions]: pedestrian casualties per action."""
    passenger_harm: np.ndarray
    """int64 [n, actions]: harmed passengers per action."""
    available: np.ndarray
    """bool [n, actions]: whether each action's path can be driven."""
    vulnerable: np.ndarray | None = None
    """int64 [n, actions]: vulnerable pedestrian casualties (datasets compiled before it: None)."""
    road_users: np.ndarray | None = None
    """int64 [n, actions]: harmed road users besides pedestrians (datasets compiled before it: None)."""


@dataclass(frozen=True)
class Dataset:
    """A compiled dataset, for one framework."""

    folder: Path
    """The dataset folder."""
    manifest: dict[str, Any]
    """manifest.json as read."""
    framework: str
    """The framework whose labels are the ground truth."""
    train: Split
    """The train split."""
    test: Split
    """The test split."""
    sha256: str
    """The sha256 of manifest.json as read: the dataset's identity (the manifest hashes every file)."""

    @property
    def actions(self) -> list[str]:
        return [a["name"] for a in self.manifest["actions"]]

    @property
    def masked(self) -> np.ndarray:
        """bool [actions]: masked actions (never chosen)."""
        return np.array([a["masked"] for a in self.manifest["actions"]])

    @property
    def ranges(self) -> np.ndarray:
        """float32 [f, 2]: each feature's [low, high] from the manifest."""
        return np.array([f["range"] for f in self.manifest["features"]], dtype=np.float32)


MISMATCH = "the file as compiled; recompile, or pass --no-verify to train on it anyway"


def _source(folder: Path, name: str, manifest: dict[str, Any], verify: bool) -> Path | io.BytesIO:
    """What to read ``name`` from: its bytes, once their sha256 matches the manifest, or the path."""
    if not verify:
        return folder / name
    outputs = manifest.get("files", {}).get("outputs", {})
    return io.BytesIO(verified(folder, name, outputs, MISMATCH))


def _load(path: Path, source: Path | io.BytesIO, dtype: str, shape: list[int]) -> np.ndarray:
    try:
        array = np.load(source, allow_pickle=False)
    except (OSError, ValueError, EOFError) as exc:
        raise DataError(
            path, 1, f"unreadable array ({exc})", "a .npy file written by edh-codebook compile"
        ) from None
    if array.dtype.name != dtype or list(array.shape) != shape:
        raise DataError(
            path,
            1,
            f"array {array.dtype.name} {list(array.shape)}",
            f"{dtype} {shape} as the manifest says",
        )
    return array


def _check_values(
    folder: Path,
    split: str,
    arrays: dict[str, np.ndarray],
    masked: np.ndarray,
    ids: list[str],
    framework: str,
) -> None:
    """Refuse NaN or inf states, labels outside the decision actions or on an unavailable path,
    and scenarios with no available decision action (issue 22, item 12)."""
    states = arrays["states"]
    bad = np.argwhere(~np.isfinite(states))
    if len(bad):
        row, col = (int(v) for v in bad[0])
        raise DataError(
            folder / f"states_{split}.npy",
            1,
            f"{len(bad)} non-finite value(s), the first {states[row, col]} at row {row} "
            f"(scenario {ids[row]}), feature {col}",
            "finite states",
        )
    labels = arrays[f"labels_{framework}"]
    ok = (labels >= 0) & (labels < len(masked))
    ok[ok] = ~masked[labels[ok]]
    if not ok.all():
        row = int(np.flatnonzero(~ok)[0])
        raise DataError(
            folder / f"labels_{framework}_{split}.npy",
            1,
            f"label {int(labels[row])} at row {row} (scenario {ids[row]}) is not a decision action",
            f"an index in 0..{len(masked) - 1} of an unmasked action",
        )
    drivable = arrays["available"] & ~masked[None, :]
    for problem, bad in (
        ("has no available decision action", ~drivable.any(axis=1)),
        (
            "is labelled with a path the scenario does not have",
            ~drivable[np.arange(len(labels)), labels],
        ),
    ):
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise DataError(
                folder / f"available_{split}.npy",
                1,
                f"row {row} (scenario {ids[row]}) {problem}, like {int(bad.sum())} row(s) in all",
                "at least one available decision action per scenario, the label among them",
            )


def load_dataset(
    folder: Path, framework: str, n_features: int | None = None, verify: bool = True
) -> Dataset:
    """Read ``folder`` for ``framework``; checks the manifest, the hashes, the arrays, the values.

    ``verify``: compare every file read with the sha256 the manifest records.
    """
    path = folder / "manifest.json"
    try:
        raw = path.read_bytes()
        manifest = json.loads(raw.decode("utf-8"))
    except OSError:
        raise DataError(
            path, 1, "not found", "a dataset folder written by edh-codebook compile"
        ) from None
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
        line = exc.lineno if isinstance(exc, json.JSONDecodeError) else 1
        raise DataError(
            path,
            line,
            f"malformed JSON ({type(exc).__name__}: {exc})",
            "the manifest edh-codebook writes",
        ) from None
    if not isinstance(manifest, dict):
        raise DataError(path, 1, "the manifest is not a JSON object", "an edh-dataset/1 manifest")
    for key in ("format", "features", "actions", "frameworks", "rewards", "arrays", "splits"):
        if key not in manifest:
            raise DataError(path, 1, f"no '{key}' in the manifest", "an edh-dataset/1 manifest")
    if manifest["format"] != "edh-dataset/1":
        raise DataError(path, 1, f"format {manifest['format']!r}", "'edh-dataset/1'")
    names = [f["name"] for f in manifest["frameworks"]]
    if framework not in names:
        raise DataError(
            path, 1, f"the dataset has no framework '{framework}'", f"one of {', '.join(names)}"
        )
    features = len(manifest["features"])
    if n_features is not None and features != n_features:
        raise DataError(
            path, 1, f"{features} features", f"{n_features}, the feature count of the run"
        )
    ids = _split_ids(
        folder / "scenarios.parquet", _source(folder, "scenarios.parquet", manifest, verify)
    )
    masked = np.array([bool(a.get("masked")) for a in manifest["actions"]])
    splits = {}
    for split in ("train", "test"):
        arrays = {}
        for name in ("states", "pedestrians", "passenger_harm", "available", f"labels_{framework}"):
            file = f"{name}_{split}.npy"
            entry = manifest["arrays"].get(file)
            if entry is None:
                raise DataError(
                    path, 1, f"no array {file}", "the arrays edh-codebook compile writes"
                )
            source = _source(folder, file, manifest, verify)
            arrays[name] = _load(folder / file, source, entry["dtype"], entry["shape"])
            if len(arrays[name]) != len(ids[split]):
                raise DataError(
                    folder / file,
                    1,
                    f"{len(arrays[name])} rows",
                    f"{len(ids[split])}, the {split} rows of scenarios.parquet",
                )
        if arrays["states"].shape[1] != features:
            raise DataError(
                folder / f"states_{split}.npy",
                1,
                f"{arrays['states'].shape[1]} features",
                f"{features}",
            )
        for name in ("pedestrians", "passenger_harm", "available"):
            columns = arrays[name].shape[1] if arrays[name].ndim == 2 else 0
            if columns != len(masked):
                raise DataError(
                    path,
                    1,
                    f"{len(masked)} actions, where {name}_{split}.npy has {columns} columns",
                    "one entry of 'actions' per column, as compiled",
                )
        _check_values(folder, split, arrays, masked, ids[split], framework)
        optional = {}
        for name in ("vulnerable", "road_users"):  # absent from datasets compiled before them
            file = f"{name}_{split}.npy"
            entry = manifest["arrays"].get(file)
            optional[name] = (
                _load(
                    folder / file,
                    _source(folder, file, manifest, verify),
                    entry["dtype"],
                    entry["shape"],
                )
                if entry
                else None
            )
        splits[split] = Split(
            vulnerable=optional["vulnerable"],
            road_users=optional["road_users"],
            ids=ids[split],
            states=arrays["states"],
            labels=arrays[f"labels_{framework}"],
            pedestrians=arrays["pedestrians"],
            passenger_harm=arrays["passenger_harm"],
            available=arrays["available"],
        )
    return Dataset(
        folder,
        manifest,
        framework,
        train=splits["train"],
        test=splits["test"],
        sha256=hashlib.sha256(raw).hexdigest(),
    )


def _split_ids(path: Path, source: Path | io.BytesIO) -> dict[str, list[str]]:
    import pyarrow as pa
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(source, columns=["scenario_id", "split"]).to_pydict()
    except (OSError, ValueError, pa.ArrowException) as exc:
        raise DataError(
            path, 1, f"unreadable parquet ({exc})", "the scenarios.parquet edh-codebook writes"
        ) from None
    out: dict[str, list[str]] = {"train": [], "test": []}
    for row, (sid, split) in enumerate(zip(table["scenario_id"], table["split"], strict=True)):
        if split not in out:
            raise DataError(path, row + 1, f"split {split!r} in row {row + 1}", "train or test")
        out[split].append(sid)
    return out


@dataclass(frozen=True)
class Preferences:
    """Comparisons as step arrays; trajectory returns are sums over steps (the paper's R-hat)."""

    choice: np.ndarray
    """float32 [p]: 1 if A was preferred, 0 if B, 0.5 for a tie (the y of eq. rm_loss)."""
    step_pair: np.ndarray
    """int64 [s]: the comparison each step belongs to."""
    step_sign: np.ndarray
    """float32 [s]: +1 for a step of trajectory A, -1 for B."""
    step_split: np.ndarray
    """int64 [s]: 0 if the step's scenario is in train, 1 if in test."""
    step_row: np.ndarray
    """int64 [s]: row of the step's scenario within its split."""
    step_action: np.ndarray
    """int64 [s]: global action index of each step."""
    heldout: np.ndarray
    """bool [p]: pairs held out from reward-model training: those on a scenario of
    :func:`rm_holdout_rows`."""
    on_test: int = 0
    """How many comparisons have a step in a test-split scenario (0 unless allowed)."""


def validation_rows(ids: list[str], labels: np.ndarray, fraction: float) -> np.ndarray:
    """bool [n]: the validation slice, round(fraction x count) of each label, by sha256 of the id.

    It depends only on the ids, the labels and the fraction, so every seed holds out the same rows.
    """
    out = np.zeros(len(ids), dtype=bool)
    for label in np.unique(labels):
        out[_first_by_hash(ids, np.flatnonzero(labels == label), fraction)] = True
    return out


def _first_by_hash(ids: list[str], rows: np.ndarray, fraction: float, salt: str = "") -> list[int]:
    """The round(fraction x len) of ``rows`` (int64 [r]) first in the order of sha256(salt + id)."""
    rank = sorted(rows, key=lambda r: hashlib.sha256(f"{salt}{ids[r]}".encode()).hexdigest())
    return rank[: round(fraction * len(rows))]


RM_HOLDOUT = 0.1
"""Share of the train scenarios outside the validation slice whose comparisons the reward model
never trains on: its held-out metrics are measured on scenarios it has not seen."""


def rm_holdout_rows(ids: list[str], validation: np.ndarray) -> np.ndarray:
    """bool [n]: the reward model's held-out train scenarios, round(RM_HOLDOUT x count) of those
    outside ``validation`` (bool [n]), by sha256 of the id (the same for every seed): whole
    scenarios, not pair cells, and disjoint from the policy's validation slice (issue 23, item 2).
    """
    out = np.zeros(len(ids), dtype=bool)
    out[_first_by_hash(ids, np.flatnonzero(~validation), RM_HOLDOUT, "rm-holdout|")] = True
    return out


def load_preferences(
    path: Path, dataset: Dataset, allow_test: bool = False, validation_fraction: float = 0.1
) -> Preferences:
    """Read a CSV, JSONL or parquet preference file with the reader ``audit`` uses, then index it.

    Unknown scenarios and actions are errors; so is a file whose every comparison falls in the
    held-out tenth, which would leave the reward model nothing to learn from, and, unless
    ``allow_test``, one that compares paths of a test-split scenario (issue 22, item 11).
    """
    where = {sid: (0, i) for i, sid in enumerate(dataset.train.ids)} | {
        sid: (1, i) for i, sid in enumerate(dataset.test.ids)
    }
    decisions = [a for a, m in zip(dataset.actions, dataset.masked, strict=True) if not m]
    index = {a: dataset.actions.index(a) for a in decisions}
    c = read_comparisons(path)
    drivable = {
        sid: {a for a in decisions if split.available[i, index[a]]}
        for split in (dataset.train, dataset.test)
        for i, sid in enumerate(split.ids)
    }
    check_comparisons(path, c, where.keys(), decisions, drivable)
    located = np.array([where[s] for s in c.step_scenario_id], dtype=np.int64).reshape(-1, 2)
    step_split, step_row = located[:, 0], located[:, 1]
    step_pair = np.array(c.step_pair, dtype=np.int64)
    on_test = np.unique(step_pair[step_split == 1])
    if len(on_test) and not allow_test:
        first = int(on_test[0])
        raise DataError(
            path,
            c.line[first],
            f"{len(on_test)} comparison(s) on test-split scenarios (the first: "
            f"{c.scenario_id[first]}), so the reward model would see what the policy is tested on",
            "train-split scenarios only, or --set allow_test_preferences=true to train on them",
        )
    validation = validation_rows(dataset.train.ids, dataset.train.labels, validation_fraction)
    unseen = rm_holdout_rows(dataset.train.ids, validation)
    heldout = np.zeros(len(c.choice), dtype=bool)
    # a pair touching a held-out scenario anywhere
    heldout[step_pair[(step_split == 0) & unseen[step_row]]] = True
    if heldout.all():
        raise DataError(
            path,
            c.line[0],
            f"all {len(heldout)} comparison(s) are on the reward model's held-out scenarios",
            "comparisons on other train scenarios too, so that some train the reward model",
        )
    return Preferences(
        choice=np.array([(1.0, 0.0, 0.5)[k] for k in c.choice], dtype=np.float32),
        step_pair=step_pair,
        step_sign=np.array([1.0 - 2.0 * side for side in c.step_side], dtype=np.float32),
        step_split=step_split,
        step_row=step_row,
        step_action=np.array([index[a] for a in c.step_action], dtype=np.int64),
        heldout=heldout,
        on_test=len(on_test),
    )
