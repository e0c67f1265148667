"""The end of a command: its exit status, and what happens when its standard output fails.

Both command lines end through :func:`exit_with`, so ``edh-codebook ... | head -1`` and
``... > /dev/full`` behave as Python's own documentation says a command-line tool should: a closed
pipe ends the command quietly (no traceback; stdout pointed at ``/dev/null`` so the interpreter's
last flush cannot fail again; exit status 1, as the ``signal`` module's note on SIGPIPE does), and
a full disk is one ``error:`` line and exit status 2.
"""

from __future__ import annotations

import errno
import os
import sys
from collections.abc import Callable
from typing import NoReturn


def _quiet_stdout() -> None:
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())


def exit_with(main: Callable[[], int]) -> NoReturn:
    """Run ``main`` and exit with its status; handle a closed or full standard output."""
    try:
        code = main()
        sys.stdout.flush()
    except BrokenPipeError:
        _quiet_stdout()
        sys.exit(1)
    except OSError as exc:
        if exc.errno != errno.ENOSPC:
            raise
        _quiet_stdout()
        print(
            "error: <stdout>:1: no space left on the device standard output writes to; "
            "expected room for the command's output",
            file=sys.stderr,
        )
        sys.exit(2)
    sys.exit(code)
