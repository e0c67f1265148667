"""Writing a folder atomically: build it beside the target, then swap it into place.

On Linux the swap is one ``renameat2(RENAME_EXCHANGE)`` call, so at every instant the target is
either the complete old folder or the complete new one. Elsewhere it falls back to two renames.
A failure or an interrupt removes the half-built folder and leaves the target untouched.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from edh_data.errors import CodebookError, Problem

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths; False where the platform cannot."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
        call = libc.renameat2
    except (OSError, AttributeError, TypeError):
        return False
    done = call(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    return bool(done == 0)


def refuse_existing(out: Path, force: bool) -> None:
    """Raise a CodebookError when ``out`` exists and ``force`` is not given."""
    if out.exists() and not force:
        raise CodebookError(
            [
                Problem(
                    out,
                    (),
                    "output folder already exists",
                    "a new folder, or --force to replace it",
                )
            ]
        )
    if out.exists() and not out.is_dir():
        raise CodebookError(
            [Problem(out, (), "output exists and is not a folder", "a folder path")]
        )


@contextmanager
def atomic_folder(out: Path, force: bool = False) -> Iterator[Path]:
    """Yield an empty temporary folder; on success it replaces ``out`` in one step."""
    refuse_existing(out, force)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    mask = os.umask(0)
    os.umask(mask)
    tmp.chmod(0o777 & ~mask)  # mkdtemp makes it private; the published folder is not
    try:
        yield tmp
        if out.exists():
            if not _exchange(tmp, out):
                old = tmp.with_name(tmp.name + "-old")
                out.rename(old)
                tmp.rename(out)
                tmp = old
        else:
            tmp.rename(out)
            return
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


@contextmanager
def atomic_file(out: Path) -> Iterator[Path]:
    """Yield a temporary path beside ``out``; on success it replaces ``out`` in one rename."""
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{out.name}.tmp-", suffix=out.suffix, dir=out.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        mask = os.umask(0)
        os.umask(mask)
        tmp.chmod(0o666 & ~mask)
        tmp.replace(out)
    finally:
        tmp.unlink(missing_ok=True)
