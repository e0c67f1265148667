"""The error types of edh_io, and the base every error type of both tools shares: each renders one
``error: ...; expected ...`` line per problem, and each crosses a process boundary intact."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def _restore(cls: type[ToolError], args: tuple[Any, ...], state: dict[str, Any]) -> ToolError:
    """Rebuild a pickled :class:`ToolError` without calling its ``__init__``: the constructors
    take the problems, while ``args`` holds the rendered message."""
    exc = cls.__new__(cls)
    Exception.__init__(exc, *args)
    exc.__dict__.update(state)
    return exc


class ToolError(Exception):
    """A refusal the commands print as ``error: FILE:LINE: ...; expected ...`` lines and exit 2.

    Picklable, so a run that fails in a worker process (the local pool, a Ray task) gives the
    parent the same error, not a ``TypeError`` from unpickling it with the wrong arguments (the
    default pickling calls ``cls(*args)``, and ``args`` is the rendered message alone).
    """

    def __reduce__(self) -> tuple[Any, ...]:
        return (_restore, (type(self), self.args, dict(self.__dict__)))


class OutputError(ToolError):
    """An output path the rule refuses; rendered ``error: PATH:1: message; expected ...``, the
    ``FILE:LINE`` form of every other error (an output path has no line of its own: 1)."""

    def __init__(self, path: Path | str, message: str, expected: str) -> None:
        super().__init__(f"error: {path}:1: {message}; expected {expected}")
        self.path = path

    def lines(self) -> list[str]:
        return [str(self)]


class InputError(ToolError):
    """A file that does not read: one ``error: FILE:LINE: ...; expected ...`` per problem."""

    def __init__(self, problems: list[tuple[Path, int, str, str]]) -> None:
        problems = list(dict.fromkeys(problems))  # one line per problem, however often it was found
        super().__init__("\n".join(f"error: {f}:{n}: {m}; expected {e}" for f, n, m, e in problems))
        self.problems = problems

    def lines(self) -> list[str]:
        return str(self).splitlines()


def name_too_long(exc: OSError) -> str | None:
    """The ``error:`` line for a path the file system cannot name (ENAMETOOLONG: a part past
    NAME_MAX, 255 bytes on most, or the whole past PATH_MAX), or None for any other OSError.

    Any check of such a path raises it (``Path.exists`` too), so both command lines turn it into
    one line at the top; it is raised while the inputs are read, before anything is written."""
    import errno

    if exc.errno != errno.ENAMETOOLONG:
        return None
    return (
        f"error: {exc.filename}:1: the name is longer than the file system allows; expected a "
        "path of at most 4096 bytes whose parts are at most 255 bytes each"
    )
