"""Reading a file whose size is known before it is read: a regular file, no larger than a limit.

A path given where a file is meant may be a FIFO (which blocks until a writer comes), a device
(``/dev/zero`` and ``/dev/full`` never end) or a huge file; each is refused from its ``fstat``,
before one byte is read, and a file that grows while it is read is cut at the limit and refused.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from edh_io.errors import InputError


def read_bounded(path: Path, limit: int, expected: str) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them; InputError otherwise."""
    try:  # O_NONBLOCK: a FIFO opens without waiting for a writer, and is then refused
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as exc:
        raise InputError([(path, 1, f"unreadable ({exc.strerror})", expected)]) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            kind = "a folder" if stat.S_ISDIR(info.st_mode) else "a device, FIFO or socket"
            raise InputError([(path, 1, f"not a regular file ({kind})", expected)])
        if info.st_size > limit:
            raise InputError(
                [(path, 1, f"{info.st_size:,} bytes, above the limit of {limit:,}", expected)]
            )
        with os.fdopen(os.dup(fd), "rb") as f:
            data = f.read(limit + 1)
    except OSError as exc:
        raise InputError([(path, 1, f"unreadable ({exc.strerror})", expected)]) from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise InputError([(path, 1, f"grew past the limit of {limit:,} bytes", expected)])
    return data


def kind_of(path: Path) -> str:
    """What ``path``, which is not a regular file, is, in words: so that a FIFO or a link to
    /dev/zero is not reported as missing."""
    if not path.exists():
        return "a dangling symbolic link" if path.is_symlink() else "missing"
    mode = path.stat().st_mode
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "not a file"
