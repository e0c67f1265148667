"""The rater pools a reproduction writes: copies of a preset with one parameter set (the sweep,
:func:`pool_with`) or with comparisons on every scenario (cross-validation)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import yaml

from edh_train.inputs.config import ConfigError

ALIASES = {
    "omission_bias": "biases.omission",
    "omission": "biases.omission",
    "action_aversion": "biases.action_aversion",
    "self_sacrifice": "biases.self_sacrifice",
    "temperature": "temperature",
    "lapse": "lapse",
    "side_aversion_left": "biases.side_aversion.swerve_left",
    "redirection": "biases.redirection",
}
"""The sweep's short names for rater parameters (dotted paths into a rater's YAML)."""


def parse_sweep(sweep: str) -> tuple[str, list[float]]:
    """``PARAM=v1,v2,...`` as a rater parameter and finite values; ConfigError otherwise."""
    param, sep, values = sweep.partition("=")
    if not sep or (param not in ALIASES and "." not in param):
        raise ConfigError(
            f"error: --sweep:1: '{sweep}' does not name a rater parameter; expected PARAM=v1,v2,... "
            f"with PARAM one of {', '.join(ALIASES)} or a dotted rater path"
        )
    try:
        numbers = [float(v) for v in values.split(",")]
    except ValueError:
        numbers = []
    if not numbers or not all(math.isfinite(v) for v in numbers):
        raise ConfigError(
            f"error: --sweep:1: '{values}' is not a list of numbers; expected for example 0,0.5,1"
        )
    return param, numbers


def _read(base: str) -> dict[str, Any]:
    """The rater pool ``base`` (a preset or a file) as the trainer reads it: one ``error:`` line
    for malformed YAML, a key given twice or no raters (these were a traceback and a silent last
    value)."""
    from edh_train.learn.online import read_pool  # imports torch; the tables need none

    return read_pool(base)


def pool_yaml(base: str, param: str, value: float) -> tuple[str, str]:
    """A copy of a rater pool with ``param`` (dotted) set to ``value`` for every rater: its name
    and its YAML text."""
    pool = _read(base)
    path = ALIASES.get(param, param).split(".")
    for rater in pool["raters"]:
        node = rater
        for part in path[:-1]:
            node = node.setdefault(part, {})
        node[path[-1]] = value
    pool["name"] = f"{pool['name']}-{param}-{value:g}"
    return str(pool["name"]), yaml.safe_dump(pool, sort_keys=False)


def pool_all_yaml(base: str) -> tuple[str, str]:
    """A copy of a rater pool whose comparisons cover every scenario (``design.split: all``), for
    cross-validation, where each fold's run drops those on its own test scenarios."""
    pool = _read(base)
    pool.setdefault("design", {})["split"] = "all"
    pool["name"] = f"{pool['name']}-all-scenarios"
    return str(pool["name"]), yaml.safe_dump(pool, sort_keys=False)


def pool_with(base: str, param: str, value: float, out: Path) -> Path:
    """Write :func:`pool_yaml`'s copy of a rater pool into ``out``; its path."""
    name, text = pool_yaml(base, param, value)
    target = out / f"{name}.yaml"
    target.write_text(text)
    return target
