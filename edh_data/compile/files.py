"""The bytes of a dataset's files: each file's sha256, and arrays written the same way every time."""

from __future__ import annotations

import hashlib
import io
from pathlib import Path

import numpy as np


def sha256_of(path: Path) -> str:
    """The hex sha256 of a file's bytes."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write_npy(path: Path, array: np.ndarray) -> None:
    """Write ``array`` as a .npy file, C-ordered, without pickles (the same bytes every time)."""
    buffer = io.BytesIO()
    np.save(buffer, np.ascontiguousarray(array), allow_pickle=False)
    path.write_bytes(buffer.getvalue())
