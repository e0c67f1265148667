"""Shared fixtures: a writable copy of the shipped codebook, a compiled dataset, a CLI runner."""

from __future__ import annotations

import re
import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

from edh_data.cli import main

REPO = Path(__file__).resolve().parent.parent
CODEBOOK = REPO / "codebook"
ERROR_LINE = re.compile(r"^error: (?P<file>[^:]+):(?P<line>\d+): (?P<rest>.+); expected .+$")

Run = Callable[..., tuple[int, str, str]]


@pytest.fixture
def codebook(tmp_path: Path) -> Path:
    """A private copy of the shipped codebook folder, safe to edit."""
    target = tmp_path / "codebook"
    shutil.copytree(CODEBOOK, target)
    return target


@pytest.fixture(scope="session")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The shipped codebook, compiled once per session."""
    from edh_data.compile.dataset import compile_dataset

    out = tmp_path_factory.mktemp("compiled") / "edh"
    compile_dataset(CODEBOOK, out)
    return out


@pytest.fixture
def run(capsys: pytest.CaptureFixture[str]) -> Run:
    """Run ``edh-codebook`` in-process; returns (exit code, stdout, stderr)."""

    def call(*argv: str | Path) -> tuple[int, str, str]:
        code = main([str(a) for a in argv])
        captured = capsys.readouterr()
        return code, captured.out, captured.err

    return call


def error_lines(stderr: str) -> list[re.Match[str]]:
    """Parse stderr; every line must be a well-formed ``error: FILE:LINE: ...; expected ...``."""
    lines = [line for line in stderr.splitlines() if line]
    assert lines, "expected at least one error line"
    matches = [ERROR_LINE.match(line) for line in lines]
    bad = [line for line, m in zip(lines, matches, strict=True) if m is None]
    assert not bad, f"malformed error lines: {bad}"
    return [m for m in matches if m is not None]


def edit(path: Path, old: str, new: str, count: int = 1) -> None:
    """Replace ``old`` by ``new`` in a file, failing loudly if ``old`` is absent."""
    text = path.read_text("utf-8")
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, count), "utf-8")
