"""``edh-codebook generate``: scenario files drawn from a sampling plan.

Sampling is vectorised: each field is drawn for a whole batch at once with one numpy Generator, the
batch is labelled with the same framework code the compiler uses, and scenarios are accepted in
draw order until every quota is full. One plan and seed give byte-identical files.
"""

from __future__ import annotations

import json
import os
import typing
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import ValidationError
from tqdm import tqdm

from edh_data.codebook.braking import brake
from edh_data.codebook.declarations import CodebookFile
from edh_data.codebook.documents import read_document
from edh_data.codebook.encode import Facts
from edh_data.codebook.frameworks import label_scenarios
from edh_data.codebook.loader import check_drawn, load_root
from edh_data.codebook.manoeuvre import obstacle_width, targets
from edh_data.codebook.problems import problems_from
from edh_data.codebook.scenario import CROSSINGS, Scenario, ScenarioFile
from edh_data.codebook.schema import render
from edh_data.codebook.steering import SIDES, steer
from edh_data.errors import CodebookError, Problem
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
from edh_data.generate.plan import BRAKING_FIELDS, STEERING_FIELDS, Plan, check_plan
from edh_io import atomic_folder, claim_folder

COMMAND = "edh-codebook generate"

SCHEMA_LINE = "# yaml-language-server: $schema={schema}\n"
MAX_BATCHES = 1000
SCHEMAS = Path(__file__).resolve().parent.parent.parent / "schemas"
SCHEMA_FILE = "scenarios.schema.json"


def schema_reference(out: Path) -> tuple[str, bool]:
    """The ``$schema=`` path of files written into ``out``, and whether a copy of the schema goes
    beside them. Inside the project that holds ``schemas/`` (the shipped codebook): the path to
    the committed schema, relative, so it holds wherever the project is moved. Elsewhere: the
    copy beside the files (``scenarios.schema.json``), so the folder can move on its own."""
    project = SCHEMAS.parent
    if (SCHEMAS / SCHEMA_FILE).is_file() and out.resolve().is_relative_to(project):
        return Path(os.path.relpath(SCHEMAS / SCHEMA_FILE, out.resolve())).as_posix(), False
    return SCHEMA_FILE, True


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


def _batch(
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


def _scenario(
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


def _swerve_margins(root: CodebookFile, drawn: dict[str, np.ndarray], n: int) -> np.ndarray:
    """float64 [n, 2]: each swerve's clearance margin (m) under the codebook's steering model,
    NaN where the swerve cannot clear the obstacle or its target cannot hold the car."""
    assert root.steering is not None
    lane, index, count, kind = (drawn[f] for f in STEERING_FIELDS)
    offset, width = targets(root.steering, index, count, lane)
    speed, rel_speed, distance, wetness, precipitation = (
        drawn[f].astype(np.float64) for f in BRAKING_FIELDS
    )
    out = steer(
        root.braking,
        root.steering,
        speed,
        rel_speed,
        distance,
        wetness,
        precipitation,
        lane.astype(np.float64),
        obstacle_width(root.steering, [str(k) for k in kind]),
        offset,
        width,
    )
    return np.where(out.clears, out.margin, np.nan)


def sample_scenarios(plan: Plan, plan_path: Path, root: CodebookFile) -> list[dict[str, Any]]:
    """Draw the plan's scenarios as mappings, in acceptance order, meeting every quota exactly."""
    check_plan(plan, plan_path, root)
    rng = np.random.default_rng(plan.seed)
    decisions = [a.name for a in root.actions if not a.masked]
    interventions = np.array([a.intervention for a in root.actions if not a.masked])
    framework = next(
        (f for f in root.frameworks if plan.quotas and f.name == plan.quotas.framework), None
    )
    left = dict(plan.quotas.counts) if plan.quotas else {}
    width = max(3, len(str(plan.n_scenarios)))
    out: list[dict[str, Any]] = []
    with tqdm(total=plan.n_scenarios, desc="sampling", unit="scenario", disable=None) as bar:
        for _ in range(MAX_BATCHES):
            need = plan.n_scenarios - len(out)
            if need == 0:
                return out
            n = max(64, 2 * need)
            drawn, groups, facts = _batch(plan, root, n, rng)
            keep = np.ones(n, dtype=bool)
            closing = margin = None
            if plan.collision_imminent:  # braking alone must not avoid the collision
                braking = brake(root.braking, *(drawn[f] for f in BRAKING_FIELDS))
                keep &= braking.imminent
                drawn["ego.acceleration"] = -np.floor(braking.deceleration * 10) / 10
                closing = braking.closing
                if root.steering is not None and root.steering.check:
                    margin = _swerve_margins(root, drawn, n)
                    open_ = np.stack(
                        [drawn.get(f"paths.{a}.available", np.ones(n, bool)) for a in SIDES], 1
                    ).astype(bool)
                    keep &= ~(open_ & np.isnan(margin)).any(axis=1)  # each open swerve clears
            totals = facts.pedestrians.sum(axis=(2, 3))
            for limit in plan.limits:
                cols = (
                    range(len(decisions)) if limit.path == "each" else [decisions.index(limit.path)]
                )
                for c in cols:
                    keep &= (totals[:, c] >= limit.min_pedestrians) & (
                        totals[:, c] <= limit.max_pedestrians
                    )
            if framework is not None:
                decided = label_scenarios(
                    framework, facts, decisions, list(root.pedestrian_types), interventions
                )
                labels = decided.actions
                tie_rule = getattr(framework, "tie_break_rule", None)
                if plan.quotas is not None and plan.quotas.unique and tie_rule is not None:
                    keep &= decided.rules != tie_rule
            for i in np.flatnonzero(keep):
                if framework is not None:
                    action = decisions[labels[i]]
                    if left.get(action, 0) == 0:
                        continue
                    left[action] -= 1
                ident = f"{plan.id_prefix}-{len(out) + 1:0{width}d}"
                needed = None if closing is None else float(closing[i])
                margins = (
                    None if margin is None else dict(zip(SIDES, margin[i].tolist(), strict=False))
                )
                out.append(_scenario(plan, ident, drawn, groups, int(i), needed, margins))
                bar.update()
                if len(out) == plan.n_scenarios:
                    break
    unmet = {a: k for a, k in left.items() if k}
    raise CodebookError(
        [
            Problem(
                plan_path,
                ("quotas",),
                f"{MAX_BATCHES} batches left quotas unmet: {unmet}",
                "distributions under which every quota label occurs",
            )
        ]
    )


def _render(chunk: list[dict[str, Any]], style: str, schema: str) -> str:
    head = SCHEMA_LINE.format(schema=schema)
    if style == "flow":
        lines = (f"- {json.dumps(s, separators=(', ', ': '))}\n" for s in chunk)
        return head + "scenarios:\n" + "".join(lines)
    Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
    body = yaml.dump(
        {"scenarios": chunk}, Dumper=Dumper, sort_keys=False, width=100, default_flow_style=None
    )
    return head + body


def generate(
    plan_path: Path, out: Path, force: bool = False, style: str | None = None
) -> list[Path]:
    """Write the plan's scenario files into ``out`` atomically; returns the files written.

    ``out`` is replaced only when it holds nothing but an earlier ``generate``'s files: a
    hand-written scenario file there is never deleted.
    """
    plan_data = read_document(plan_path)
    try:
        plan = Plan.model_validate(plan_data)
    except ValidationError as exc:
        raise CodebookError(problems_from(exc, plan_path, Plan)) from None
    root_path, root = load_root(plan_path.parent / plan.codebook)
    inputs = [plan_path, root_path]
    claim_folder(out, COMMAND, inputs, force)
    scenarios = sample_scenarios(plan, plan_path, root)
    try:
        models = ScenarioFile.model_validate({"scenarios": scenarios}).scenarios
    except ValidationError as exc:
        first = exc.errors(include_url=False)[0]
        raise CodebookError(
            [
                Problem(
                    plan_path,
                    ("fields",),
                    f"the plan draws invalid scenarios: {first['loc']}: {first['msg']}",
                    "distributions within the scenario schema",
                )
            ]
        ) from None
    refused = check_drawn(root_path, root, list(models))
    if refused:  # every generated file must pass validate
        bad = refused[0]
        k = bad.loc[1] if len(bad.loc) > 1 and isinstance(bad.loc[1], int) else 0
        raise CodebookError(
            [
                Problem(
                    plan_path,
                    ("fields",),
                    f"the plan draws scenarios that validate refuses ({len(refused)} problem(s); "
                    f"the first, in {scenarios[k]['id']}: {bad.message})",
                    "distributions whose every draw validate accepts",
                )
            ]
        )
    schema, copy = schema_reference(out)
    written: list[Path] = []
    with atomic_folder(out, COMMAND, inputs, force) as tmp:
        if copy:  # a folder outside the project carries its schema, so it can move anywhere
            (tmp / SCHEMA_FILE).write_text(render("scenarios", ScenarioFile), encoding="utf-8")
        chunks = range(0, len(scenarios), plan.per_file)
        for k, start in enumerate(tqdm(chunks, desc="writing", unit="file", disable=None)):
            name = f"{plan.id_prefix}-{k + 1:04d}.yaml"
            text = _render(
                scenarios[start : start + plan.per_file],
                style or plan.style,
                schema,
            )
            (tmp / name).write_text(text, encoding="utf-8")
            written.append(out / name)
    return written
