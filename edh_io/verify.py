"""Trust no file: a compiled dataset's files read only after their sha256 matches the manifest.

``compile`` records the sha256 of every output in ``manifest.json`` (``files.outputs``). Both the
preference tools and the trainer read a dataset through :func:`verified`, so an edited or torn
file is refused the same way on both sides, and each file is read once.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Mapping, Sequence
from pathlib import Path, PurePosixPath
from typing import Any

from edh_io.bounded import read_bounded
from edh_io.errors import InputError

MAX_FILE = 16 * 2**30
"""The largest dataset file read: far above what compile writes."""


def verified(folder: Path, name: str, outputs: Mapping[str, str], expected: str) -> bytes:
    """The bytes of ``folder/name``, once their sha256 is the one ``outputs`` records.

    ``expected`` says what to do about a mismatch (recompile, or a flag that skips the check).
    """
    path = folder / name
    recorded = outputs.get(name)
    if recorded is None:
        raise InputError(
            [
                (
                    folder / "manifest.json",
                    1,
                    f"no sha256 for {name}",
                    "a manifest listing every output",
                )
            ]
        )
    if not path.exists():
        raise InputError([(path, 1, "cannot read (No such file or directory)", "a readable file")])
    raw = read_bounded(path, MAX_FILE, "a readable file")  # a FIFO or /dev/zero read forever
    actual = hashlib.sha256(raw).hexdigest()
    if actual != recorded:
        raise InputError(
            [
                (
                    path,
                    1,
                    f"sha256 {actual[:12]}... differs from the manifest's {recorded[:12]}... "
                    "(edited or torn)",
                    expected,
                )
            ]
        )
    return raw


class DuplicateKey(ValueError):
    """A JSON object that gives one key twice: ``json`` keeps the last silently."""

    def __init__(self, key: str, line: int) -> None:
        super().__init__(f"the key '{key}' is given twice in one object")
        self.key = key
        self.lineno = line


def strict_json(text: str) -> Any:
    """``json.loads`` that refuses an object giving one key twice (DuplicateKey, with the line of
    the second) instead of keeping the last, as a hand-edited manifest did unnoticed."""

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in items:
            if key in out:
                raise DuplicateKey(key, _line_of_second(text, key))
            out[key] = value
        return out

    return json.loads(text, object_pairs_hook=pairs)


def _line_of_second(text: str, key: str) -> int:
    """The line of the second ``"key":`` in ``text`` (1 when it cannot be told)."""
    hits = [m.start() for m in re.finditer(re.escape(json.dumps(key)) + r"\s*:", text)]
    return text.count("\n", 0, hits[1]) + 1 if len(hits) > 1 else 1


def _line_of(text: str, needle: str) -> int:
    at = text.find(needle)
    return text.count("\n", 0, at) + 1 if at >= 0 else 1


def check_dataset_manifest(path: Path, text: str, manifest: Mapping[str, Any]) -> None:
    """Refuse a dataset manifest that contradicts itself: a ``files.outputs`` entry that is not a
    path inside the dataset folder (``../../etc/passwd``; what is there is checked as it is read,
    by :func:`verified`), or ``splits`` counts that are not the rows
    of the arrays. Both passed unchecked."""
    expected = "the manifest.json edh-codebook compile writes"
    files = manifest.get("files")
    outputs = files.get("outputs") if isinstance(files, Mapping) else None
    if isinstance(outputs, Mapping):
        for name, digest in outputs.items():
            parts = PurePosixPath(name).parts
            if (
                not name
                or name.startswith("/")
                or "\\" in name
                or any(p in ("..", ".") for p in name.split("/"))
                or name.split("/") != list(parts)
            ):
                line = _line_of(text, json.dumps(name))
                raise InputError(
                    [
                        (
                            path,
                            line,
                            f"files.outputs lists {name!r}, not a file of the dataset",
                            expected,
                        )
                    ]
                )
            if not isinstance(digest, str) or not re.fullmatch(r"[0-9a-f]{64}", digest):
                raise InputError(
                    [
                        (
                            path,
                            _line_of(text, json.dumps(name)),
                            f"files.outputs gives {name} the sha256 {digest!r}",
                            "64 hexadecimal digits",
                        )
                    ]
                )
    splits = manifest.get("splits")
    arrays = manifest.get("arrays")
    if not isinstance(splits, Mapping) or not isinstance(arrays, Mapping):
        return
    line = _line_of(text, '"splits"')
    if sorted(splits) != ["test", "train"] or not all(
        type(n) is int and n >= 0 for n in splits.values()
    ):
        raise InputError(
            [(path, line, f"splits {dict(splits)}", "a count of rows for train and test")]
        )
    for file, entry in sorted(arrays.items()):
        split = file.removesuffix(".npy").rsplit("_", 1)[-1]
        shape = entry.get("shape") if isinstance(entry, Mapping) else None
        if split in splits and isinstance(shape, list) and shape and shape[0] != splits[split]:
            raise InputError(
                [
                    (
                        path,
                        line,
                        f"splits gives {split} {splits[split]} rows, where {file} has {shape[0]}",
                        "the counts of the arrays, as compiled",
                    )
                ]
            )
    n = manifest.get("n_scenarios")
    if type(n) is int and n != splits["train"] + splits["test"]:
        raise InputError(
            [
                (
                    path,
                    line,
                    f"splits count {splits['train'] + splits['test']} scenarios, n_scenarios {n}",
                    "the same count",
                )
            ]
        )


def check_scenario_ids(path: Path, ids: Sequence[object]) -> None:
    """Refuse a scenarios table that gives one scenario id twice: it passed, trained on twice."""
    first: dict[object, int] = {}
    for row, sid in enumerate(ids, 1):
        if sid in first:
            raise InputError(
                [
                    (
                        path,
                        row,
                        f"scenario id {sid!r} in row {row} is given already in row {first[sid]}",
                        "each scenario id once",
                    )
                ]
            )
        first[sid] = row
