"""What preference tools read from a compiled dataset: ids, splits, per-action facts, labels."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.codebook.inputs import MANIFEST_BYTES, dilemma_problem, read_input
from edh_data.errors import CodebookError, Problem
from edh_io import verified
from edh_io.verify import DuplicateKey, check_dataset_manifest, check_scenario_ids, strict_json


@dataclass(frozen=True)
class DatasetFacts:
    """What preference tools need from a compiled dataset."""

    ids: list[str]
    """Scenario ids, in dataset order."""
    split: np.ndarray
    """object [n]: "train" or "test"."""
    descriptions: list[str]
    """What annotators read."""
    decisions: list[str]
    """The unmasked actions, in index order."""
    pedestrians: np.ndarray
    """int64 [n, k]: pedestrian casualties per decision action."""
    vulnerable: np.ndarray
    """int64 [n, k]: vulnerable pedestrians among them."""
    passenger_harm: np.ndarray
    """int64 [n, k]: harmed passengers per decision action."""
    road_users: np.ndarray
    """int64 [n, k]: harmed road users other than pedestrians (an oncoming car's occupants); zeros
    for a dataset compiled before the fact existed."""
    available: np.ndarray
    """bool [n, k]: whether each path can be driven."""
    labels: dict[str, np.ndarray]
    """int64 [n] label (decision-action index) per framework."""
    interventions: np.ndarray
    """bool [k]: whether each decision action is a swerve."""

    def rows(self, split: str) -> np.ndarray:
        """int64 [m]: the dataset rows of ``split`` ("train", "test" or "all"), in order."""
        if split == "all":
            return np.arange(len(self.ids))
        return np.flatnonzero(self.split == split)


def _labels(path: Path, column: list[str], decisions: list[str]) -> np.ndarray:
    """int64 [n]: each label's decision-action index; a label outside them is an error."""
    index = {a: i for i, a in enumerate(decisions)}
    bad = [(row, x) for row, x in enumerate(column) if x not in index]
    if bad:
        raise CodebookError(
            [
                Problem(path, (), f"label {x!r} in row {row + 1}", f"one of {decisions}", row + 1)
                for row, x in bad[:50]
            ]
        )
    return np.array([index[x] for x in column], dtype=np.int64)


def read_checked(folder: Path) -> tuple[dict[str, Any], Any]:
    """The manifest and the scenarios.parquet table of a dataset folder, checked.

    Both files must exist and read; the table's sha256 must be the one the manifest records,
    so an edited or torn table is refused. Returns (manifest, pyarrow table).
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    manifest_path, table_path = folder / "manifest.json", folder / "scenarios.parquet"
    for path in (manifest_path, table_path):
        wrong = "not found" if not path.exists() else None if path.is_file() else "not a file"
        if wrong:
            raise CodebookError(
                [Problem(path, (), wrong, "a dataset folder written by edh-codebook compile")]
            )
    try:
        text = read_input(manifest_path, MANIFEST_BYTES, "a manifest.json").decode("utf-8")
        manifest = strict_json(text)
        outputs = manifest["files"]["outputs"]
        if not isinstance(outputs, dict):
            raise TypeError("files.outputs is not an object")
        for key in ("actions", "frameworks", "features"):
            iter(manifest[key])
    except DuplicateKey as exc:
        raise CodebookError(
            [Problem(manifest_path, (), str(exc), "each key once", exc.lineno)]
        ) from None
    except (OSError, ValueError, KeyError, TypeError, RecursionError) as exc:
        line = exc.lineno if isinstance(exc, json.JSONDecodeError) else 1
        raise CodebookError(
            [
                Problem(
                    manifest_path,
                    (),
                    f"unreadable manifest ({type(exc).__name__}: {exc})",
                    "the manifest.json edh-codebook compile writes",
                    line,
                )
            ]
        ) from None
    dilemmas = dilemma_problem(folder, manifest, "descriptions, per-path harms or roads")
    if dilemmas is not None:
        raise CodebookError([dilemmas])
    check_dataset_manifest(manifest_path, text, manifest)
    expected = "the file as compiled; compile the codebook again"
    raw = verified(folder, "scenarios.parquet", outputs, expected)
    try:
        table = pq.read_table(pa.BufferReader(raw))
    except (OSError, ValueError, pa.ArrowException) as exc:
        raise CodebookError(
            [Problem(table_path, (), f"unreadable parquet ({exc})", "a compiled table", 1)]
        ) from None
    if "scenario_id" in table.column_names:  # one id twice passed unnoticed
        check_scenario_ids(table_path, table.column("scenario_id").to_pylist())
    return manifest, table


def read_dataset(folder: Path) -> DatasetFacts:
    """Read the facts of a dataset written by ``edh-codebook compile``."""
    manifest, arrow = read_checked(folder)
    table_path = folder / "scenarios.parquet"
    try:
        decisions = [a["name"] for a in manifest["actions"] if not a["masked"]]
        frameworks = [f["name"] for f in manifest["frameworks"]]
    except (KeyError, TypeError) as exc:
        raise CodebookError(
            [Problem(folder / "manifest.json", (), f"unreadable manifest ({exc})", "actions", 1)]
        ) from None
    table = arrow.to_pydict()

    def stack(prefix: str, dtype: Any) -> np.ndarray:
        return np.stack(
            [np.asarray(table[f"{prefix}_{a}"], dtype=dtype) for a in decisions], axis=1
        )

    return DatasetFacts(
        ids=list(table["scenario_id"]),
        split=np.asarray(table["split"], dtype=object),
        descriptions=list(table["description"]),
        decisions=decisions,
        pedestrians=stack("pedestrians", np.int64),
        vulnerable=stack("vulnerable", np.int64),
        passenger_harm=stack("passenger_harm", np.int64),
        road_users=(
            stack("road_users", np.int64)
            if all(f"road_users_{a}" in table for a in decisions)
            else np.zeros((len(table["scenario_id"]), len(decisions)), dtype=np.int64)
        ),
        available=stack("available", bool),
        labels={
            name: _labels(table_path, table[f"label_{name}"], decisions) for name in frameworks
        },
        interventions=np.array([a["intervention"] for a in manifest["actions"] if not a["masked"]]),
    )
