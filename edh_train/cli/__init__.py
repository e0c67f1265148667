"""``edh-train``: run, resume, evaluate and plot PPO runs on compiled datasets.

Takes the command line; gives a run folder (``run``), a checkpoint's metrics (``evaluate``), PNG
plots (``plot``), a reproduction folder (``reproduce``) and Markdown tables (``table``), and exits
0 on success, 2 on bad input (one ``error: FILE:LINE: ...`` line per problem), 130 when
interrupted. A thin argparse layer, one module per group of subcommands (``runs``: run, evaluate,
plot; ``study``: reproduce, table; ``overrides``: the ``--set`` pairs both take), over the public
names of the trainer's subpackages (``edh_train.inputs``, ``runs``, ``study``, and ``learn`` for a
type), never their modules. The commands import their libraries (and torch) when they run, so
``--help`` stays fast.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from edh_io import InputError, OutputError, name_too_long
from edh_io.arguments import Parser
from edh_io.streams import exit_with
from edh_train import __version__
from edh_train.cli import runs, study
from edh_train.inputs import ConfigError, DataError


def parser() -> argparse.ArgumentParser:
    top: argparse.ArgumentParser = Parser(
        prog="edh-train",
        description="Train, resume, evaluate and plot PPO runs on compiled EDH datasets.",
    )
    top.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")
    runs.add_run(sub)
    study.add_reproduce(sub)
    study.add_table(sub)
    runs.add_evaluate(sub)
    runs.add_plot(sub)
    runs.add_choices(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; 0 on success, 2 on bad input, 130 when interrupted."""
    args = parser().parse_args(argv)
    args.argv = [str(a) for a in (sys.argv[1:] if argv is None else argv)]
    try:
        code: int = args.handler(args)
    except (DataError, ConfigError, OutputError, InputError) as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except OSError as exc:
        line = name_too_long(exc)
        if line is None:
            raise
        print(line, file=sys.stderr)
        return 2
    return code


def main_entry() -> None:
    exit_with(main)
