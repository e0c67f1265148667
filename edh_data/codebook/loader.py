"""Loading a codebook folder: files, includes, schema, checks, encoding, labels, in that order."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import numpy as np
from pydantic import BaseModel, ValidationError
from tqdm import tqdm

from edh_data.codebook.braking import check_braking
from edh_data.codebook.checks import check_declarations, check_paths, check_scenarios
from edh_data.codebook.declarations import CodebookFile
from edh_data.codebook.documents import read_document
from edh_data.codebook.encode import Facts, Groups, encode_states, path_facts
from edh_data.codebook.frameworks import Labels, label_scenarios
from edh_data.codebook.layout import LayoutFile
from edh_data.codebook.layout_checks import check_layout, check_ranges
from edh_data.codebook.plausibility import check_plausibility
from edh_data.codebook.problems import problems_from
from edh_data.codebook.robustness import check_dynamics
from edh_data.codebook.scenario import Scenario, ScenarioFile
from edh_data.codebook.steering import Swerves, check_steering, scenario_swerves
from edh_data.errors import CodebookError, Problem
from edh_io.bounded import kind_of

ROOT_NAME = "codebook.yaml"
M = TypeVar("M", bound=BaseModel)


@dataclass(frozen=True)
class Codebook:
    """A validated codebook with its scenarios encoded and labelled."""

    root_path: Path
    """The root file."""
    root: CodebookFile
    """The root file's declarations."""
    layout: LayoutFile
    """The state layout."""
    files: tuple[Path, ...]
    """Every input file: root, layout, scenario files, sorted."""
    scenarios: tuple[Scenario, ...]
    """The scenarios, ordered by file, then by position in the file."""
    origins: tuple[tuple[Path, int], ...]
    """For each scenario, its file and index in that file."""
    states: np.ndarray
    """float32 [n, f]: the state vectors, in layout order (clipped where the layout says)."""
    facts: Facts
    """Per-action path facts."""
    labels: dict[str, Labels]
    """Labels by framework name."""
    swerves: Swerves | None = None
    """The steering model's outcome per scenario (None without a steering model): computed once
    for ``validate``, read again by ``compile``'s physics columns."""

    @property
    def folder(self) -> Path:
        return self.root_path.parent

    @property
    def decisions(self) -> list[str]:
        """The unmasked actions, in index order."""
        return [a.name for a in self.root.actions if not a.masked]

    def action_index(self, decision: np.ndarray) -> np.ndarray:
        """int64 [n]: global action indices for int64 [n] indices among the decision actions."""
        names = [a.name for a in self.root.actions]
        lookup = np.array([names.index(d) for d in self.decisions], dtype=np.int64)
        indices: np.ndarray = lookup[decision]
        return indices


def _validate(model: type[M], path: Path) -> M:
    data = read_document(path)
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise CodebookError(problems_from(exc, path, model)) from None


def _validate_root(path: Path) -> CodebookFile:
    """The root file as a CodebookFile; a dilemma-space root is one line, not thirty."""
    data = read_document(path)
    if isinstance(data, dict) and "outcomes" in data and "actions" not in data:
        raise CodebookError(
            [
                Problem(
                    path,
                    (),
                    "a dilemma-space codebook (it declares outcomes), not an EDH codebook",
                    "an EDH codebook such as codebook/, with roads, paths and physics",
                    1,
                )
            ]
        )
    try:
        return CodebookFile.model_validate(data)
    except ValidationError as exc:
        raise CodebookError(problems_from(exc, path, CodebookFile)) from None


def root_file(target: Path) -> Path:
    """The root file of a codebook given as a folder or as its root file."""
    return target / ROOT_NAME if target.is_dir() else target


def load_root(target: Path) -> tuple[Path, CodebookFile]:
    """Read and check a codebook's root file alone (no layout, no scenarios)."""
    path = root_file(target)
    root = _validate_root(path)
    unplaced = check_paths(root, path)
    if unplaced:
        raise CodebookError(unplaced)
    problems = check_declarations(root, path)
    if problems:
        raise CodebookError(problems)
    return path, root


def _inside(relative: str, path: Path, loc: tuple[str | int, ...]) -> list[Problem]:
    if Path(relative).is_absolute() or ".." in Path(relative).parts:
        return [
            Problem(path, loc, f"'{relative}' leaves the codebook folder", "a path relative to it")
        ]
    return []


def _scenario_files(path: Path, root: CodebookFile) -> tuple[list[Path], list[Problem]]:
    folder = path.parent.resolve()
    found: set[Path] = set()
    problems: list[Problem] = []
    for i, pattern in enumerate(root.scenarios):
        bad = _inside(pattern, path, ("scenarios", i))
        if bad:
            problems += bad
            continue
        matches = [p for p in path.parent.glob(pattern) if not p.is_dir()]
        escaped = [p for p in matches if not p.resolve().is_relative_to(folder)]
        problems += [
            Problem(
                path,
                ("scenarios", i),
                f"'{pattern}' matches {p}, outside the folder",
                "files inside it",
            )
            for p in escaped
        ]
        odd = [p for p in matches if p not in escaped and not p.is_file()]
        problems += [  # a FIFO, a socket or a dangling link was dropped silently
            Problem(
                path,
                ("scenarios", i),
                f"'{pattern}' matches {p}, which is not a regular file ({kind_of(p)})",
                "scenario files that are regular files",
            )
            for p in odd
        ]
        escaped += odd
        if not matches:
            problems.append(
                Problem(
                    path,
                    ("scenarios", i),
                    f"'{pattern}' matches no file",
                    "a glob that matches scenario files",
                )
            )
        found.update(p for p in matches if p not in escaped)
    return sorted(found), problems


def _flagged(problems: list[Problem], origins: Sequence[tuple[Path, int]]) -> set[int]:
    """The positions in ``origins`` of the scenarios that ``problems`` name."""
    where: dict[tuple[Path, str | int], int] = {origin: k for k, origin in enumerate(origins)}
    return {
        where[(p.file, p.loc[1])]
        for p in problems
        if len(p.loc) > 1 and p.loc[0] == "scenarios" and (p.file, p.loc[1]) in where
    }


@dataclass(frozen=True)
class Values:
    """What :func:`check_values` found, and what it computed on the way."""

    problems: list[Problem]
    """Every problem, in the order the checks ran."""
    raw: np.ndarray | None
    """float64 [n, f]: the unclipped states, where every scenario reached the layout's ranges."""
    swerves: Swerves | None
    """The steering outcome, where every scenario reached the physics and a model is declared."""


def check_values(
    root: CodebookFile,
    layout: LayoutFile | None,
    scenarios: Sequence[Scenario],
    origins: Sequence[tuple[Path, int]],
    groups: dict[str, Groups] | None = None,
) -> Values:
    """The scenario checks, then the layout's ranges, then braking, steering and the
    plausibility rules, then (where all of those pass) the dynamic judge.

    The physics runs only on scenarios that passed the checks before it: a speed or distance
    outside its range would give the braking and steering models numbers they were never meant
    for, and a message about their outcome in place of the range the value breaks. ``layout``
    None (it has problems of its own) skips the ranges.
    """
    problems = check_scenarios(root, scenarios, origins)
    keep = [k for k in range(len(scenarios)) if k not in _flagged(problems, origins)]
    raw = None
    if layout is not None and keep:
        decisions = [a.name for a in root.actions if not a.masked]
        whole = len(keep) == len(scenarios)
        subset = list(scenarios) if whole else [scenarios[k] for k in keep]
        cache = groups if whole and groups is not None else {}
        states = encode_states(layout.features, subset, root.pedestrian_types, decisions, cache)
        problems += check_ranges(layout, states, [origins[k] for k in keep])
        low, high = np.array([f.range for f in layout.features], dtype=np.float64).T
        strict = ~np.array([f.clip for f in layout.features])
        outside = (~((states >= low) & (states <= high)) & strict).any(axis=1)
        raw = states if whole else None
        keep = [k for k, out in zip(keep, outside, strict=True) if not out]
    sound = [scenarios[k] for k in keep]
    where = [origins[k] for k in keep]
    problems += check_braking(root.braking, sound, where)
    swerves = (
        None
        if root.steering is None or not sound
        else scenario_swerves(root.braking, root.steering, sound)
    )
    problems += check_steering(root.braking, root.steering, sound, where, swerves=swerves)
    problems += check_plausibility(root.plausibility, sound, where)
    if not problems:  # the judge runs on scenarios every cheaper check has passed
        problems += check_dynamics(root, sound, where)
    whole = len(sound) == len(scenarios)
    return Values(problems, raw if whole else None, swerves if whole else None)


def check_drawn(path: Path, root: CodebookFile, scenarios: list[Scenario]) -> list[Problem]:
    """Everything ``validate`` would refuse in ``scenarios`` (drawn, not yet written) for the
    codebook whose root file is ``path``: the scenario checks, the layout's ranges, braking and
    steering. Problems name the scenario's index in the list as its file line."""
    origins = [(path, i) for i in range(len(scenarios))]
    layout = _validate(LayoutFile, path.parent / root.layout)
    return check_values(root, layout, scenarios, origins).problems


def load_codebook(target: Path) -> Codebook:
    """Load, validate, encode and label a codebook. Raises CodebookError with every problem."""
    path = root_file(target)
    root = _validate_root(path)
    folder = path.parent
    unplaced = check_paths(root, path)
    if unplaced:
        raise CodebookError(unplaced)
    problems = check_declarations(root, path)
    escape = _inside(root.layout, path, ("layout",))
    layout_path = folder / root.layout
    if not escape and not layout_path.resolve().is_relative_to(folder.resolve()):
        escape = [  # a symlink out of the folder, refused as scenario files are
            Problem(
                path,
                ("layout",),
                f"'{root.layout}' resolves to {layout_path.resolve()}, outside the folder",
                "a layout file inside it",
            )
        ]
    if escape:
        raise CodebookError(problems + escape)
    checked: LayoutFile | None = None
    try:
        layout = _validate(LayoutFile, layout_path)
        wrong = check_layout(layout, layout_path, root)
        problems += wrong
        checked = None if wrong else layout
    except CodebookError as exc:
        problems += exc.problems
    files, found = _scenario_files(path, root)
    problems += found
    scenarios: list[Scenario] = []
    origins: list[tuple[Path, int]] = []
    for file in tqdm(files, desc="reading", unit="file", disable=None if len(files) > 20 else True):
        try:
            chunk = _validate(ScenarioFile, file).scenarios
        except CodebookError as exc:
            problems += exc.problems
            continue
        scenarios += chunk
        origins += [(file, i) for i in range(len(chunk))]
    groups: dict[str, Groups] = {}  # pedestrian lists flattened once, for states and facts alike
    values = check_values(root, checked, scenarios, origins, groups)
    problems += values.problems
    if not scenarios and not problems:
        problems.append(
            Problem(path, ("scenarios",), "the codebook has no scenarios", "at least one")
        )
    if problems:
        raise CodebookError(problems)
    decisions = [a.name for a in root.actions if not a.masked]
    types = list(root.pedestrian_types)
    raw = values.raw
    assert raw is not None  # every scenario passed, the layout included
    low, high = np.array([f.range for f in layout.features], dtype=np.float64).T
    clip = np.array([f.clip for f in layout.features])
    states = np.where(clip, np.clip(raw, low, high), raw).astype(np.float32)
    facts = path_facts(scenarios, decisions, types, groups)
    interventions = np.array([a.intervention for a in root.actions if not a.masked])
    labels = {
        fw.name: label_scenarios(fw, facts, decisions, types, interventions)
        for fw in root.frameworks
    }
    return Codebook(
        root_path=path,
        root=root,
        layout=layout,
        files=tuple(sorted({path, layout_path, *files})),
        scenarios=tuple(scenarios),
        origins=tuple(origins),
        states=states,
        facts=facts,
        labels=labels,
        swerves=values.swerves,
    )
