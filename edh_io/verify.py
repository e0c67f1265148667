"""Trust no file: a compiled dataset's files read only after their sha256 matches the manifest.

``compile`` records the sha256 of every output in ``manifest.json`` (``files.outputs``). Both the
preference tools and the trainer read a dataset through :func:`verified`, so an edited or torn
file is refused the same way on both sides, and each file is read once.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from pathlib import Path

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
