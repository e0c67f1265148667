"""The bytes of a dataset's files: each file's sha256, arrays written the same way every time, and
the manifest that records them."""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path

import numpy as np

from edh_data.compile.manifest import Manifest


def sha256_of(path: Path) -> str:
    """The hex sha256 of a file's bytes."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write_npy(path: Path, array: np.ndarray) -> None:
    """Write ``array`` as a .npy file, C-ordered, without pickles (the same bytes every time)."""
    buffer = io.BytesIO()
    np.save(buffer, np.ascontiguousarray(array), allow_pickle=False)
    path.write_bytes(buffer.getvalue())


def write_manifest(manifest: Manifest, folder: Path, inputs: dict[str, str]) -> Manifest:
    """Write ``folder/manifest.json`` (sorted keys, no timestamps): ``manifest`` with the sha256 of
    every input (``inputs``: name -> sha256) and of every file already in ``folder``."""
    outputs = sorted(p for p in folder.rglob("*") if p.is_file())
    files = {
        "inputs": inputs,
        "outputs": {p.relative_to(folder).as_posix(): sha256_of(p) for p in outputs},
    }
    manifest = manifest.model_copy(update={"files": files})
    text = json.dumps(manifest.model_dump(mode="json"), indent=2, sort_keys=True) + "\n"
    (folder / "manifest.json").write_text(text, encoding="utf-8")
    return manifest
