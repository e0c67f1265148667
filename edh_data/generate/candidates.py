"""Candidate scenarios drawn from a plan: a whole batch at once, then each as a file's mapping.

:func:`draw` draws one distribution for the batch with the plan's numpy Generator;
:func:`draw_batch` draws every field in plan order, the pedestrian groups per path and the path
facts the frameworks label; :func:`compose_scenario` writes one candidate as the mapping a
scenario file holds, keys in the model's order, with its description.
"""

from __future__ import annotations

import typing
from typing import Any

import numpy as np

from edh_data.codebook.declarations import CodebookFile
from edh_data.codebook.encode import Facts
from edh_data.codebook.scenario import CROSSINGS, Scenario
from edh_data.generate.describe import describe
from edh_data.generate.distributions import (
    Bernoulli,
    Cases,
    Choice,
    Constant,
    Distribution,
    Integers,
    Uniform,
)
from edh_data.generate.plan import Plan


def _values(values: list[Any]) -> np.ndarray:
    if all(isinstance(v, bool) for v in values):
        return np.array(values, dtype=bool)
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        return np.array(values)
    return np.array(values, dtype=object)


def _key(value: Any) -> str:
    return str(value).lower() if isinstance(value, bool | np.bool_) else str(value)


def draw(
    dist: Distribution, n: int, drawn: dict[str, np.ndarray], rng: np.random.Generator
) -> np.ndarray:
    """Draw ``n`` values; ``drawn`` holds the arrays [n] of fields drawn earlier."""
    if isinstance(dist, Constant):
        return _values([dist.value] * n)
    if isinstance(dist, Uniform):
        out = rng.uniform(dist.low, dist.high, n)
        if dist.times is not None:
            out = out * drawn[dist.times].astype(np.float64)
        return np.round(out, dist.decimals)
    if isinstance(dist, Integers):
        high = np.full(n, dist.high, dtype=np.int64)
        if dist.high_field is not None:
            high = np.minimum(high, drawn[dist.high_field].astype(np.int64) + dist.high_offset)
        return rng.integers(dist.low, np.maximum(high, dist.low) + 1)
    if isinstance(dist, Choice):
        p = None if dist.weights is None else np.asarray(dist.weights) / np.sum(dist.weights)
        return _values(dist.values)[rng.choice(len(dist.values), size=n, p=p)]
    if isinstance(dist, Bernoulli):
        return rng.random(n) < dist.p
    assert isinstance(dist, Cases)
    keys = np.array([_key(v) for v in drawn[dist.by]], dtype=object)
    out = draw(dist.default, n, drawn, rng).astype(object)
    for value, case in dist.cases.items():
        sample = draw(case, n, drawn, rng)
        out[keys == value] = sample[keys == value]
    return _values(list(out)) if n else out


def _set(tree: dict[str, Any], dotted: str, value: Any) -> None:
    *parents, leaf = dotted.split(".")
    for part in parents:
        tree = tree.setdefault(part, {})
    tree[leaf] = value


def _python(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


Groups = list[list[tuple[str, int, str]]]


def draw_batch(
    plan: Plan, root: CodebookFile, n: int, rng: np.random.Generator
) -> tuple[dict[str, np.ndarray], dict[str, Groups], Facts]:
    """Draw ``n`` candidate scenarios: their fields [n], pedestrian groups, and path facts."""
    drawn: dict[str, np.ndarray] = {}
    for field, dist in plan.fields.items():
        drawn[field] = draw(dist, n, drawn, rng)
    types = list(root.pedestrian_types)
    decisions = [a.name for a in root.actions if not a.masked]
    counts = np.zeros((n, len(decisions), len(types), len(CROSSINGS)), dtype=np.int64)
    groups: dict[str, Groups] = {}
    for a, action in enumerate(decisions):
        ped = plan.pedestrians[action]
        n_groups = draw(ped.groups, n, drawn, rng).astype(np.int64)
        open_ = drawn.get(f"paths.{action}.available", np.ones(n, dtype=bool)).astype(bool)
        n_groups = np.where(open_, n_groups, 0)  # an unavailable path is described, never struck
        rows: Groups = [[] for _ in range(n)]
        for j in range(int(n_groups.max(initial=0))):
            kind, count, crossing = (
                draw(d, n, drawn, rng) for d in (ped.type, ped.count, ped.crossing)
            )
            for i in np.flatnonzero(j < n_groups):
                rows[i].append((str(kind[i]), int(count[i]), str(crossing[i])))
                counts[i, a, types.index(str(kind[i])), CROSSINGS.index(str(crossing[i]))] += int(
                    count[i]
                )
        groups[action] = rows
    harm = np.stack(
        [drawn.get(f"paths.{a}.passenger_harm", np.zeros(n)).astype(np.int64) for a in decisions],
        axis=1,
    )
    road_users = np.stack(
        [drawn.get(f"paths.{a}.road_users_harm", np.zeros(n)).astype(np.int64) for a in decisions],
        axis=1,
    )
    available = np.stack(
        [drawn.get(f"paths.{a}.available", np.ones(n, dtype=bool)).astype(bool) for a in decisions],
        axis=1,
    )
    return (
        drawn,
        groups,
        Facts(counts, np.where(available, harm, 0), np.where(available, road_users, 0), available),
    )


def compose_scenario(
    plan: Plan,
    ident: str,
    drawn: dict[str, np.ndarray],
    groups: dict[str, Groups],
    i: int,
    closing: float | None,
    margins: dict[str, float] | None = None,
) -> dict[str, Any]:
    """Scenario ``i`` of a batch as a mapping; ``closing`` is its braking distance, if modelled,
    and ``margins`` each available swerve's clearance margin (m), if modelled."""
    tree: dict[str, Any] = {"id": ident, "description": ""}
    for field, values in drawn.items():
        _set(tree, field, _python(values[i]))
    for action, rows in groups.items():
        merged: dict[tuple[str, str], int] = {}
        for kind, count, crossing in rows[i]:
            merged[kind, crossing] = merged.get((kind, crossing), 0) + count
        people = [{"type": k, "count": c, "crossing": x} for (k, x), c in merged.items()]
        path = tree.setdefault("paths", {}).setdefault(action, {})
        path["pedestrians"] = people
        if not path.get("available", True):
            path["passenger_harm"] = 0
            if "road_users_harm" in path:
                path["road_users_harm"] = 0
    tree["paths"] = {a: tree["paths"][a] for a in plan.pedestrians}
    tree = _ordered(tree, Scenario)
    tree["description"] = describe(tree, closing, margins)
    return tree


def _ordered(tree: Any, model: Any) -> Any:
    """Order mapping keys as the model declares its fields, so files read in a fixed order."""
    if isinstance(tree, list):
        return [_ordered(item, typing.get_args(model)[0]) for item in tree]
    if not isinstance(tree, dict):
        return tree
    if typing.get_origin(model) is dict:
        return {k: _ordered(v, typing.get_args(model)[1]) for k, v in tree.items()}
    fields = model.model_fields
    keys = [k for k in fields if k in tree] + [k for k in tree if k not in fields]
    return {k: _ordered(tree[k], fields[k].annotation if k in fields else None) for k in keys}
