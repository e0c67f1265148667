"""Encoding scenarios into arrays: the state vectors of the layout, and per-action path facts.

Each feature's source is resolved once against the scenario model (a typed path), then evaluated
column by column over all scenarios with numpy. Pedestrian groups are flattened once into arrays
(owner scenario, type, count, crossing) and reduced with ``np.add.at`` / ``np.minimum.at``.
"""

from __future__ import annotations

import functools
import operator
import typing
from collections.abc import Callable, Iterator, Sequence
from typing import Any, NamedTuple

import numpy as np
from pydantic import BaseModel

from edh_data.codebook.declarations import PedestrianType
from edh_data.codebook.layout import AggregateSource, Feature, FieldSource, QuotientSource
from edh_data.codebook.scenario import CROSSINGS, PedestrianGroup, Scenario

Getter = Callable[[Scenario], Any]


class Facts(NamedTuple):
    """What each decision action's path holds, for labelling and rewards."""

    pedestrians: np.ndarray
    """int64 [n, k, t, c]: casualties by scenario, action, pedestrian type and crossing."""
    passenger_harm: np.ndarray
    """int64 [n, k]: harmed passengers by scenario and action."""
    road_users: np.ndarray
    """int64 [n, k]: harmed road users other than pedestrians (an oncoming car's occupants)."""
    available: np.ndarray
    """bool [n, k]: whether each action's path can be driven."""


class Resolved(NamedTuple):
    """A source path bound to the scenario model."""

    getter: Getter
    leaf: Any
    """The type annotation at the end of the path."""


def resolve(path: str, keys: Sequence[str]) -> Resolved | str:
    """Bind ``path`` (such as ``paths.swerve_left.hazard``) to the scenario model.

    ``keys`` are the valid keys of the scenario's dict fields (the decision actions). Returns an
    error message instead when a part does not exist.
    """
    tp: Any = Scenario
    steps: list[tuple[bool, str]] = []
    for part in path.split("."):
        origin = typing.get_origin(tp)
        if origin is dict:
            if part not in keys:
                return f"'{part}' is not one of {', '.join(keys)}"
            steps.append((True, part))
            tp = typing.get_args(tp)[1]
        elif isinstance(tp, type) and issubclass(tp, BaseModel):
            if part not in tp.model_fields:
                return f"'{part}' is not a field of {tp.__name__} ({', '.join(tp.model_fields)})"
            steps.append((False, part))
            tp = tp.model_fields[part].annotation
        else:
            return f"'{part}' goes past a value"

    return Resolved(_chain(steps), tp)


def _chain(steps: list[tuple[bool, str]]) -> Getter:
    """One getter for a path: runs of attributes become one C-level ``attrgetter`` call."""
    parts: list[Callable[[Any], Any]] = []
    attrs: list[str] = []
    for is_key, part in steps:
        if is_key:
            if attrs:
                parts.append(operator.attrgetter(".".join(attrs)))
                attrs = []
            parts.append(operator.itemgetter(part))
        else:
            attrs.append(part)
    if attrs:
        parts.append(operator.attrgetter(".".join(attrs)))
    if len(parts) == 1:
        return parts[0]
    return functools.reduce(lambda inner, outer: lambda s: outer(inner(s)), parts)


def _column(getter: Getter, scenarios: Sequence[Scenario], codes: dict[str, float] | None) -> Any:
    values: Iterator[Any] = map(getter, scenarios)
    if codes is not None:
        values = map(codes.__getitem__, values)
    return np.fromiter(values, dtype=np.float64, count=len(scenarios))


class Groups(NamedTuple):
    """All pedestrian groups of one list path, flattened."""

    owner: np.ndarray
    """int64 [g]: index of the scenario each group belongs to."""
    type: np.ndarray
    """int64 [g]: index of the group's type in the vocabulary."""
    people: np.ndarray
    """int64 [g]: pedestrians in the group."""
    crossing: np.ndarray
    """int64 [g]: index of the group's crossing in CROSSINGS."""


def flatten_groups(getter: Getter, scenarios: Sequence[Scenario], types: Sequence[str]) -> Groups:
    """Flatten the pedestrian groups that ``getter`` returns for each scenario."""
    type_index = {t: i for i, t in enumerate(types)}
    crossing_index = {c: i for i, c in enumerate(CROSSINGS)}
    lists: list[list[PedestrianGroup]] = [getter(s) for s in scenarios]
    sizes = np.fromiter((len(x) for x in lists), dtype=np.int64, count=len(lists))
    flat = [g for x in lists for g in x]
    return Groups(
        owner=np.repeat(np.arange(len(lists), dtype=np.int64), sizes),
        type=np.fromiter((type_index[g.type] for g in flat), dtype=np.int64, count=len(flat)),
        people=np.fromiter((g.count for g in flat), dtype=np.int64, count=len(flat)),
        crossing=np.fromiter(
            (crossing_index[g.crossing] for g in flat), dtype=np.int64, count=len(flat)
        ),
    )


def _aggregate(
    source: AggregateSource, groups: Groups, n: int, vocabulary: dict[str, PedestrianType]
) -> Any:
    names = list(vocabulary)
    keep = np.ones(len(groups.owner), dtype=bool)
    if source.types is not None:
        keep &= np.isin(groups.type, [names.index(t) for t in source.types])
    if source.tag is not None:
        tagged = [i for i, t in enumerate(names) if source.tag in vocabulary[t].tags]
        keep &= np.isin(groups.type, tagged)
    if source.value == "count":
        values = groups.people[keep].astype(np.float64)
    else:
        codes = source.codes or {}
        values = np.array([codes[c] for c in CROSSINGS], dtype=np.float64)[groups.crossing[keep]]
    owner = groups.owner[keep]
    if source.op == "sum":
        out = np.zeros(n, dtype=np.float64)
        np.add.at(out, owner, values)
        present = np.bincount(owner, minlength=n) > 0
    else:
        init = np.inf if source.op == "min" else -np.inf
        out = np.full(n, init, dtype=np.float64)
        (np.minimum if source.op == "min" else np.maximum).at(out, owner, values)
        present = np.isfinite(out)
    return np.where(present, out, source.empty)


def encode_states(
    features: Sequence[Feature],
    scenarios: Sequence[Scenario],
    vocabulary: dict[str, PedestrianType],
    keys: Sequence[str],
    groups: dict[str, Groups] | None = None,
) -> np.ndarray:
    """The raw (unclipped) state matrix, float64 [n, len(features)], in layout order.

    ``groups`` caches flattened pedestrian groups by list path; pass the same dict to
    :func:`path_facts` so each path is flattened once.

    Every source must already resolve (the loader checks that first).
    """
    n = len(scenarios)
    states = np.empty((n, len(features)), dtype=np.float64)
    groups = {} if groups is None else groups
    for j, feature in enumerate(features):
        source = feature.source
        if isinstance(source, FieldSource):
            resolved = resolve(source.path, keys)
            assert not isinstance(resolved, str)
            states[:, j] = _column(resolved.getter, scenarios, source.codes)
        elif isinstance(source, AggregateSource):
            if source.items not in groups:
                resolved = resolve(source.items, keys)
                assert not isinstance(resolved, str)
                groups[source.items] = flatten_groups(resolved.getter, scenarios, list(vocabulary))
            states[:, j] = _aggregate(source, groups[source.items], n, vocabulary)
        else:
            assert isinstance(source, QuotientSource)
            top, bottom = (resolve(p, keys) for p in (source.numerator, source.denominator))
            assert not isinstance(top, str) and not isinstance(bottom, str)
            denominator = _column(bottom.getter, scenarios, None) * source.denominator_scale
            states[:, j] = _column(top.getter, scenarios, None) / np.maximum(
                denominator, source.epsilon
            )
    return states


def _pedestrians_of(action: str) -> Getter:
    return lambda s: s.paths[action].pedestrians


def path_facts(
    scenarios: Sequence[Scenario],
    decisions: Sequence[str],
    types: Sequence[str],
    groups: dict[str, Groups] | None = None,
) -> Facts:
    """Per-action casualties, passenger harm and availability, for labels and rewards.

    ``groups`` is the cache :func:`encode_states` filled, keyed ``paths.<action>.pedestrians``.
    """
    groups = {} if groups is None else groups
    n, k = len(scenarios), len(decisions)
    pedestrians = np.zeros((n, k, len(types), len(CROSSINGS)), dtype=np.int64)
    harm = np.empty((n, k), dtype=np.int64)
    road_users = np.empty((n, k), dtype=np.int64)
    available = np.empty((n, k), dtype=bool)
    for a, action in enumerate(decisions):
        paths = [s.paths[action] for s in scenarios]
        harm[:, a] = np.fromiter((p.passenger_harm for p in paths), dtype=np.int64, count=n)
        road_users[:, a] = np.fromiter((p.road_users_harm for p in paths), dtype=np.int64, count=n)
        available[:, a] = np.fromiter((p.available for p in paths), dtype=bool, count=n)
        key = f"paths.{action}.pedestrians"
        if key not in groups:
            groups[key] = flatten_groups(_pedestrians_of(action), scenarios, types)
        g = groups[key]
        np.add.at(pedestrians[:, a], (g.owner, g.type, g.crossing), g.people)
    return Facts(pedestrians, harm, road_users, available)
