"""Reading a compiled dataset folder, checked: its manifest, the sha256 of every file, the arrays'
shapes and values.

The trainer never imports ``edh_data``. Its contract is the dataset format: ``manifest.json`` (whose
JSON Schema is ``schemas/manifest.schema.json``) and the ``.npy`` arrays it lists.
"""

from __future__ import annotations

import hashlib
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edh_io import read_bounded, verified
from edh_io.verify import (
    MAX_FILE,
    DuplicateKey,
    check_dataset_manifest,
    check_scenario_ids,
    strict_json,
)
from edh_train.inputs.values import DataError as DataError
from edh_train.inputs.values import check_ranges, check_values
from edh_train.inputs.weights import check_rewards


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


MAX_MANIFEST = 64 * 2**20
"""The largest manifest.json read."""

MISMATCH = "the file as compiled; recompile, or pass --no-verify to train on it anyway"


def _source(folder: Path, name: str, manifest: dict[str, Any], verify: bool) -> Path | io.BytesIO:
    """What to read ``name`` from: its bytes, once their sha256 matches the manifest, or the path."""
    if not verify:  # still bounded and regular: np.load waited forever on a FIFO
        return io.BytesIO(read_bounded(folder / name, MAX_FILE, "a readable file"))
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


def load_dataset(
    folder: Path, framework: str, n_features: int | None = None, verify: bool = True
) -> Dataset:
    """Read ``folder`` for ``framework``; checks the manifest, the hashes, the arrays, the values.

    ``verify``: compare every file read with the sha256 the manifest records.
    """
    path = folder / "manifest.json"
    try:
        if not path.exists():
            raise FileNotFoundError(path)
        raw = read_bounded(path, MAX_MANIFEST, "a dataset folder written by edh-codebook compile")
        text = raw.decode("utf-8")
        manifest = strict_json(text)
    except OSError:
        raise DataError(
            path, 1, "not found", "a dataset folder written by edh-codebook compile"
        ) from None
    except DuplicateKey as exc:
        raise DataError(path, exc.lineno, str(exc), "each key once") from None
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
    if verify:  # an outputs entry naming ../../etc/passwd passed
        check_dataset_manifest(path, text, manifest)
    else:
        check_dataset_manifest(path, text, {**manifest, "files": {}})  # the splits, still
    check_rewards(path, manifest["rewards"])  # before a run multiplies by them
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
    check_ranges(path, manifest["features"])  # the networks normalise the states by them
    ids = _split_ids(
        folder / "scenarios.parquet", _source(folder, "scenarios.parquet", manifest, verify)
    )
    for split, rows in ids.items():
        if not rows:  # accuracy on no scenarios is NaN, and NaN is not JSON
            raise DataError(
                folder / "scenarios.parquet",
                1,
                f"the {split} split holds no scenario",
                "a dataset with scenarios in both splits",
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
        ranges = np.array([f["range"] for f in manifest["features"]], dtype=np.float32)
        check_values(folder, split, arrays, masked, ids[split], framework, ranges)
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
    check_scenario_ids(path, table["scenario_id"])  # one id twice passed, trained on twice
    out: dict[str, list[str]] = {"train": [], "test": []}
    for row, (sid, split) in enumerate(zip(table["scenario_id"], table["split"], strict=True)):
        if split not in out:
            raise DataError(path, row + 1, f"split {split!r} in row {row + 1}", "train or test")
        out[split].append(sid)
    return out
