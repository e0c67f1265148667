"""The layout's rules beyond the schema: each feature is named once, its range is proper and its
source resolves to a number; every scenario's values lie in the ranges.

Each function returns problems rather than raising, so one run reports everything wrong.
"""

from __future__ import annotations

import typing
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.codebook.checks import one_of
from edh_data.codebook.declarations import CodebookFile
from edh_data.codebook.encode import resolve
from edh_data.codebook.layout import AggregateSource, FieldSource, LayoutFile, QuotientSource
from edh_data.codebook.scenario import CROSSINGS, PedestrianGroup
from edh_data.errors import Loc, Problem


def _literals(tp: Any) -> list[str] | None:
    args = typing.get_args(tp)
    return [str(a) for a in args] if typing.get_origin(tp) is typing.Literal else None


def check_layout(layout: LayoutFile, file: Path, root: CodebookFile) -> list[Problem]:
    """Every feature is named once, has a proper range, and its source resolves to a number."""
    out: list[Problem] = []
    decisions = [a.name for a in root.actions if not a.masked]
    types = list(root.pedestrian_types)
    seen: list[str] = []
    for i, f in enumerate(layout.features):
        loc: Loc = ("features", i)
        if f.name in seen:
            out.append(
                Problem(file, (*loc, "name"), f"duplicate feature '{f.name}'", "unique names")
            )
        seen.append(f.name)
        if not f.range[0] < f.range[1]:
            out.append(
                Problem(
                    file,
                    (*loc, "range"),
                    f"range {f.range} is empty",
                    "[low, high] with low < high",
                )
            )
        src, at = f.source, (*loc, "source")
        if isinstance(src, FieldSource):
            targets = [("path", src.path)]
        elif isinstance(src, QuotientSource):
            targets = [("numerator", src.numerator), ("denominator", src.denominator)]
        else:
            targets = [("items", src.items)]
        for key, path in targets:
            bound = resolve(path, decisions)
            if isinstance(bound, str):
                out.append(
                    Problem(
                        file,
                        (*at, key),
                        f"source '{path}' does not exist: {bound}",
                        "a path into the scenario model",
                    )
                )
                continue
            leaf, options = bound.leaf, _literals(bound.leaf)
            if isinstance(src, AggregateSource):
                if (
                    typing.get_origin(leaf) is not list
                    or typing.get_args(leaf)[0] is not PedestrianGroup
                ):
                    out.append(
                        Problem(
                            file,
                            (*at, key),
                            f"'{path}' is not a list of pedestrian groups",
                            "a path such as paths.maintain.pedestrians",
                        )
                    )
            elif isinstance(src, FieldSource) and (options is not None or leaf is str):
                missing = [o for o in options or [] if o not in (src.codes or {})]
                if src.codes is None or missing:
                    out.append(
                        Problem(
                            file,
                            (*at, "codes"),
                            f"categorical '{path}' lacks codes for {missing or 'its values'}",
                            f"a code for each of {options}",
                        )
                    )
            elif leaf not in (bool, int, float):
                out.append(
                    Problem(
                        file, (*at, key), f"'{path}' is not a number", "a numeric or boolean field"
                    )
                )
        if isinstance(src, AggregateSource):
            for t in src.types or []:
                if t not in types:
                    out.append(
                        Problem(
                            file, (*at, "types"), f"unknown pedestrian type '{t}'", one_of(types)
                        )
                    )
            if src.tag is not None and not any(
                src.tag in p.tags for p in root.pedestrian_types.values()
            ):
                out.append(
                    Problem(
                        file,
                        (*at, "tag"),
                        f"no pedestrian type has tag '{src.tag}'",
                        "a tag declared in pedestrian_types",
                    )
                )
            if src.value == "crossing" and sorted(src.codes or {}) != sorted(CROSSINGS):
                out.append(
                    Problem(
                        file,
                        (*at, "codes"),
                        "crossing needs a code for each legality",
                        one_of(CROSSINGS),
                    )
                )
    return out


def check_ranges(
    layout: LayoutFile, states: np.ndarray, origins: Sequence[tuple[Path, int]], limit: int = 50
) -> list[Problem]:
    """Values outside a feature's range in float64 [n, f] ``states`` (features that do not clip)."""
    out: list[Problem] = []
    for j, f in enumerate(layout.features):
        if f.clip:
            continue
        low, high = f.range
        bad = np.flatnonzero(~((states[:, j] >= low) & (states[:, j] <= high)))
        src = f.source
        path = (
            src.path
            if isinstance(src, FieldSource)
            else src.items
            if isinstance(src, AggregateSource)
            else src.numerator
        )
        for k in bad[:limit]:
            file, i = origins[k]
            out.append(
                Problem(
                    file,
                    ("scenarios", i, *path.split(".")),
                    f"{f.name} = {states[k, j]:g} is outside its range",
                    f"{low:g} to {high:g} (layout feature {f.name})",
                )
            )
    return out
