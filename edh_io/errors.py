"""The two error types of edh_io; each renders one ``error: ...; expected ...`` line per problem."""

from __future__ import annotations

from pathlib import Path


class OutputError(Exception):
    """An output path the rule refuses; rendered ``error: PATH:1: message; expected ...``, the
    ``FILE:LINE`` form of every other error (an output path has no line of its own: 1)."""

    def __init__(self, path: Path | str, message: str, expected: str) -> None:
        super().__init__(f"error: {path}:1: {message}; expected {expected}")
        self.path = path

    def lines(self) -> list[str]:
        return [str(self)]


class InputError(Exception):
    """A file that does not read: one ``error: FILE:LINE: ...; expected ...`` per problem."""

    def __init__(self, problems: list[tuple[Path, int, str, str]]) -> None:
        problems = list(dict.fromkeys(problems))  # one line per problem, however often it was found
        super().__init__("\n".join(f"error: {f}:{n}: {m}; expected {e}" for f, n, m, e in problems))
        self.problems = problems

    def lines(self) -> list[str]:
        return str(self).splitlines()
