"""Write docs/cli.md, the command-line reference, from the two argparse parsers.

    .venv/bin/python scripts/cli_reference.py          # rewrite docs/cli.md
    .venv/bin/python scripts/cli_reference.py --check  # exit 1 when docs/cli.md differs

Every command and subcommand gets its ``--help`` text as argparse prints it at 100 columns, so the
reference cannot drift from the parsers (tests/docs/test_cli_reference.py runs ``--check``).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Iterator
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TARGET = REPO / "docs" / "cli.md"


def _commands(parser: argparse.ArgumentParser, path: str) -> Iterator[tuple[str, str]]:
    """(command line, help text) of ``parser`` and of every subcommand below it, depth first."""
    yield path, parser.format_help()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _commands(sub, f"{path} {name}")


def render() -> str:
    """The whole reference, deterministic whatever the terminal."""
    os.environ["COLUMNS"] = "100"
    sys.path.insert(0, str(REPO))
    from edh_data.cli import parser as codebook_parser
    from edh_train.cli import parser as train_parser

    lines = [
        "# Command-line reference",
        "",
        "Generated from the parsers by `scripts/cli_reference.py`; a test fails when it differs from",
        "`--help`. Every command reports bad input as one `error: FILE:LINE: ...; expected ...` line",
        "per problem on stderr and exits 2, writing nothing.",
        "",
    ]
    for top, name in ((codebook_parser(), "edh-codebook"), (train_parser(), "edh-train")):
        top.prog = name
        for command, text in _commands(top, name):
            lines += [f"## `{command}`", "", "```text", text.rstrip(), "```", ""]
    return "\n".join(lines)


def main() -> int:
    check = "--check" in sys.argv[1:]
    text = render()
    if check:
        if not TARGET.is_file() or TARGET.read_text(encoding="utf-8") != text:
            print(
                f"{TARGET} differs from the parsers; run scripts/cli_reference.py", file=sys.stderr
            )
            return 1
        return 0
    TARGET.write_text(text, encoding="utf-8")
    print(f"wrote {TARGET}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
