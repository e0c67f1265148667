"""``edh-codebook``: a thin argparse layer over the library functions.

Heavy modules (pyarrow, matplotlib) are imported inside the commands, so ``--help`` stays fast and
never imports torch.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from edh_data import __version__
from edh_data.cli import certify, codebook, export, grading, physics, preferences
from edh_data.errors import CodebookError
from edh_io import InputError, OutputError, name_too_long
from edh_io.arguments import Parser
from edh_io.streams import exit_with


def parser() -> argparse.ArgumentParser:
    top: argparse.ArgumentParser = Parser(
        prog="edh-codebook",
        description="Validate and compile EDH codebooks; grading-round agreement; preference data.",
    )
    top.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")

    codebook.add_validate(sub)
    codebook.add_generate(sub)
    codebook.add_compile(sub)
    grading.add_agreement(sub)
    grading.add_grading(sub)
    preferences.add_preferences(sub)
    codebook.add_schema(sub)
    export.add_export(sub)
    codebook.add_report(sub)
    physics.add_physics(sub)
    certify.add_certify(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; 0 on success, 2 on bad input (one ``error:`` line per problem)."""
    args = parser().parse_args(argv)
    try:
        code: int = args.run(args)
    except CodebookError as exc:
        from edh_data.codebook import line_of

        print("\n".join(exc.lines(line_of)), file=sys.stderr)
        return 2
    except (OutputError, InputError) as exc:
        print("\n".join(exc.lines()), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted; nothing was written", file=sys.stderr)
        return 130
    except OSError as exc:
        line = name_too_long(exc)
        if line is None:
            raise
        print(line, file=sys.stderr)
        return 2
    return code


def main_entry() -> None:
    exit_with(main)
