"""The command-line parser of both tools: argparse's, with its refusals in the tools' own form.

argparse answers a bad argument with its usage block and a line of its own form (seven lines for
``--timesteps nan``); this parser prints one ``error: FLAG:1: what; expected ...`` line and exits
2, as every other refusal does. It also refuses an option that takes one value given twice
(``--seed 1 --seed 2``), which argparse settles silently by keeping the last.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

_TYPES = {"int": "a whole number", "float": "a number"}
"""What an argparse type error's value should have been."""


def usage_line(prog: str, message: str) -> str:
    """argparse's ``message`` about ``prog``'s command line as one error line."""
    form = f"the form {prog} --help shows"
    message = message or "not understood"
    argument = re.fullmatch(r"argument (\S+): (.*)", message, re.S)
    if argument is not None:
        flag, what = argument.group(1).split("/")[-1], argument.group(2) or "not understood"
        if "; expected " in what:  # a type function's own message
            return f"error: {flag}:1: {what}"
        typed = re.fullmatch(r"invalid (\w+) value: (.*)", what)
        choice = re.fullmatch(r"invalid choice: (.*?) \(choose from (.*)\)", what)
        if typed is not None:
            wanted = _TYPES.get(typed.group(1), f"a valid {typed.group(1)}")
            return f"error: {flag}:1: {typed.group(2)} is not {wanted}; expected {wanted}"
        if choice is not None:
            return f"error: {flag}:1: {choice.group(1)} is not a choice; expected one of {choice.group(2)}"
        if what.startswith("expected"):
            return f"error: {flag}:1: no value given; {what.replace('argument', 'value')}"
        return f"error: {flag}:1: {what}; expected {form}"
    required = re.fullmatch(r"the following arguments are required: (.*)", message)
    if required is not None:
        names = required.group(1)
        return f"error: {names.split(', ')[0]}:1: missing; expected {names} ({form})"
    unknown = re.fullmatch(r"unrecognized arguments: (.*)", message)
    if unknown is not None:
        first = unknown.group(1).split(" ")[0]
        return (
            f"error: {first}:1: unrecognized argument(s) {unknown.group(1)}; "
            f"expected only the arguments {prog} --help lists"
        )
    return f"error: {prog}:1: {message}; expected {form}"


class Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` (its subcommands' too) whose refusals are one ``error:`` line."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, usage_line(self.prog, " ".join(message.split())) + "\n")

    def parse_known_args(  # type: ignore[override]
        self, args: Sequence[str] | None = None, namespace: argparse.Namespace | None = None
    ) -> tuple[argparse.Namespace, list[str]]:
        given = list(sys.argv[1:] if args is None else args)
        single = {
            option: action
            for action in self._actions
            if type(action) is argparse._StoreAction
            for option in action.option_strings
        }
        seen: dict[int, str] = {}
        for arg in given:
            if arg == "--" or arg in self._subcommands():
                break  # the rest is a subcommand's, which checks its own
            action = single.get(arg.split("=", 1)[0]) if arg.startswith("-") else None
            if action is None:
                continue
            if id(action) in seen:
                self.error(
                    f"argument {arg.split('=', 1)[0]}: given twice (also as {seen[id(action)]}); "
                    "expected it once"
                )
            seen[id(action)] = arg.split("=", 1)[0]
        parsed, extra = super().parse_known_args(given, namespace)
        self._refuse_repeated_paths(parsed)
        return parsed, extra

    def _refuse_repeated_paths(self, parsed: argparse.Namespace) -> None:
        """Refuse a path given twice to an argument that takes several (``agreement r1.csv
        r1.csv`` reported a delta of 0, ``plot RUN RUN`` drew the run twice): the same resolved
        path, however spelled."""
        for action in self._actions:
            if action.nargs not in ("+", "*") or action.type is not Path:
                continue
            values = getattr(parsed, action.dest, None)
            if not isinstance(values, list):
                continue
            first: dict[Path, Path] = {}
            for value in values:
                key = Path(os.path.abspath(value)).resolve()
                if key in first:
                    again = "" if str(first[key]) == str(value) else f" (also as {first[key]})"
                    name = action.option_strings[-1] if action.option_strings else f"`{self.prog}`"
                    self.exit(
                        2,
                        f"error: {value}:1: the same path is given twice to {name}{again}; "
                        "expected each path once\n",
                    )
                first[key] = value

    def _subcommands(self) -> set[str]:
        return {
            name
            for action in self._actions
            if isinstance(action, argparse._SubParsersAction)
            for name in action.choices
        }
