"""What ``edh-train reproduce`` checks before any work: its arguments, the backend, the sweep's
rater pool, that the folder's dataset was compiled from this codebook, and that every finished run
it would reuse is exactly the run asked for (its config, dataset and preference file).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

from edh_io import ToolError
from edh_train.inputs.config import MAX_TIMESTEPS, ConfigError
from edh_train.inputs.dataset import DataError
from edh_train.study.design import ACTIONS, PAPER, PRESETS, Condition, Study, run_config
from edh_train.study.empirical import MIN_COMPARISONS, MIN_COMPARISONS_BOUNDS
from edh_train.study.pools import parse_sweep

MAX_SEEDS = 1000
"""The most seeds per condition (--seeds, --variant-seeds): the paper's 5, 200 times over; the
runs are planned up front, so 10^9 seeds would plan 10^9 runs before the first started."""
MAX_PAIRS = 10_000_000
"""The most pairs per rater (--pairs): ``edh-codebook preferences simulate``'s own bound."""


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def check_dataset_codebook(data: Path, codebook: Path) -> None:
    """Refuse a reproduction folder whose dataset was compiled from other codebook files than
    ``codebook``'s (a continued reproduction with another --codebook, or an edited one)."""
    manifest = json.loads((data / "manifest.json").read_text("utf-8"))
    folder = codebook if codebook.is_dir() else codebook.parent
    changed = [
        name
        for name, digest in sorted(manifest["files"]["inputs"].items())
        if not (folder / name).is_file() or _sha256(folder / name) != digest
    ]
    if changed:
        raise ConfigError(
            f"error: {data / 'manifest.json'}:1: this reproduction's dataset was compiled from "
            f"other codebook files than {codebook}'s ({len(changed)} differ: "
            f"{', '.join(changed[:3])}); expected the codebook it was compiled from, or a new --out"
        )


def differences(run: Path, asked: dict[str, Any], data: Path, prefs: Path | None) -> list[str]:
    """Why the finished ``run`` is not the run asked for: its config, dataset or preference
    file; [] when it is exactly that run."""
    import yaml

    from edh_train.inputs.config import TrainConfig

    wanted = TrainConfig.model_validate(asked).model_dump(mode="json", by_alias=True)
    try:
        had = yaml.safe_load((run / "config.yaml").read_text("utf-8"))
        result = json.loads((run / "result.json").read_text("utf-8"))
    except (OSError, ValueError, yaml.YAMLError, RecursionError) as exc:
        return [f"error: {run}:1: unreadable run ({type(exc).__name__}); expected a finished run"]
    lines = [
        f"error: {run / 'config.yaml'}:1: {k}: this run has {had.get(k)!r}, asked {v!r}; "
        "expected the same flags as the reproduction in this folder, or a new --out"
        for k, v in sorted(wanted.items())
        if isinstance(had, dict) and had.get(k) != v
    ]
    recorded = {"data_sha256": _sha256(data / "manifest.json")}
    if prefs is not None:
        recorded["preferences_sha256"] = _sha256(prefs)
    lines += [  # runs from before these were recorded carry none
        f"error: {run / 'result.json'}:1: {k}: trained on other inputs than this folder's; "
        "expected the same dataset and preference files, or a new --out"
        for k, digest in recorded.items()
        if result.get(k) is not None and result[k] != digest
    ]
    return lines


def _is_raters(raters: str) -> bool:
    return (PRESETS / f"{raters}.yaml").is_file() or Path(raters).is_file()


def _real_file_lines(
    data: Path, cells: list[tuple[str, Condition, str | None]], overrides: dict[str, Any]
) -> list[str]:
    """The problems of each real preference file, read as its runs will read it (the trainer's
    reader, against the dataset's scenarios, actions and split)."""
    from edh_train.inputs.config import load_config
    from edh_train.inputs.dataset import load_dataset
    from edh_train.inputs.preferences import load_preferences

    files = {(str(c.preferences), c.folds > 0) for _, c, _ in cells if c.preferences}
    if not files:
        return []
    manifest = json.loads((data / "manifest.json").read_text("utf-8"))
    framework = str(manifest["frameworks"][0]["name"])  # a file's checks need no labels
    config = load_config(None, {"framework": framework, **overrides})
    dataset = load_dataset(data, framework, verify=False)
    lines: list[str] = []
    for path, drop in sorted(files):
        try:
            load_preferences(
                Path(path),
                dataset,
                config.allow_test_preferences,
                config.validation_fraction,
                drop_test=drop,
            )
        except ToolError as exc:
            lines += [line for line in str(exc).splitlines() if line not in lines]
    return lines


def check_design(
    data: Path,
    cells: list[tuple[str, Condition, str | None]],
    overrides: dict[str, Any] | None = None,
    codebook: Path | None = None,
) -> None:
    """Refuse, before any run, a dataset, a rater pool or a preference file the design cannot use:
    every framework a condition trains (a user's codebook may have no ``kantian``), the actions
    the tables report, every rater pool a condition or reading names, and every real preference
    file against the dataset; one line each."""
    path = data / "manifest.json"
    try:
        manifest = json.loads(path.read_text("utf-8"))
        frameworks = {str(f["name"]) for f in manifest["frameworks"]}
        actions = {str(a["name"]) for a in manifest["actions"] if not a.get("masked")}
    except (OSError, ValueError, RecursionError, KeyError, TypeError) as exc:
        raise DataError(
            path, 1, f"unreadable ({type(exc).__name__})", "a compiled dataset"
        ) from None
    needed = sorted({c.framework for _, c, _ in cells})
    source = path if codebook is None else codebook  # the folder reproduce compiled it into goes
    lines = [
        f"error: {source}:1: the dataset has no framework '{name}', which the design trains (it "
        f"has {', '.join(sorted(frameworks)) or 'none'}); expected a codebook with the "
        f"frameworks {', '.join(needed)}"
        for name in needed
        if name not in frameworks
    ]
    lines += [
        f"error: {source}:1: the dataset has no decision action '{name}', which the results "
        f"report; expected the actions {', '.join(ACTIONS)}"
        for name in ACTIONS
        if name not in actions
    ]
    named = {
        str(raters or c.raters)
        for _, c, raters in cells
        if (raters or c.raters) and not c.preferences
    }
    lines += [
        f"error: --raters:1: '{raters}', which the design names, is neither a preset nor a "
        "file; expected a preset in edh_data/preferences/presets or a raters YAML file"
        for raters in sorted(named)
        if not _is_raters(raters)
    ]
    lines += _real_file_lines(data, cells, overrides or {})
    if lines:
        raise ConfigError("\n".join(lines))


def check_sweep_raters(sweep: str | None, raters: str) -> None:
    """Refuse, before any work, a sweep over a rater pool that is neither a preset nor a file."""
    presets = PRESETS
    if (
        sweep is not None
        and not (presets / f"{raters}.yaml").is_file()
        and not Path(raters).is_file()
    ):
        names = ", ".join(sorted(p.stem for p in presets.glob("*.yaml")))
        raise ConfigError(
            f"error: --sweep-raters:1: '{raters}' is neither a preset nor a file; expected one "
            f"of {names}, or a raters YAML file"
        )


def check_arguments(
    seeds: int,
    timesteps: int,
    pairs: int,
    sweep: str | None,
    codebook: Path,
    overrides: dict[str, Any],
    variant_seeds: int | None = None,
    study: Study = PAPER,
    min_comparisons: int = MIN_COMPARISONS,
) -> None:
    """Every argument, before any work: counts, the sweep, the config overrides, the codebook, the
    frameworks and the real preference files (that they exist; their contents are checked against
    the dataset by :func:`check_design`).

    The output folder is checked next, by the ``prepare_folder`` that makes it.
    """
    from edh_train.inputs.config import load_config

    lines = [
        f"error: --{flag}:1: {value} is out of range; expected a whole number from 1 to {high:,}"
        for flag, value, high in (
            ("seeds", seeds, MAX_SEEDS),
            ("timesteps", timesteps, MAX_TIMESTEPS),
            ("pairs", pairs, MAX_PAIRS),
            ("variant-seeds", 1 if variant_seeds is None else variant_seeds, MAX_SEEDS),
        )
        if not 1 <= value <= high
    ]
    low, high = MIN_COMPARISONS_BOUNDS
    if not low <= min_comparisons <= high:
        lines.append(
            f"error: --min-comparisons:1: {min_comparisons} is out of range; expected a whole "
            f"number from {low} to {high}"
        )
    lines += [
        f"error: --frameworks:1: '{name}' is named twice; expected each framework once"
        for name in sorted({f for f in study.frameworks if study.frameworks.count(f) > 1})
    ]
    lines += [
        f"error: --preferences:1: {path}: not a regular file; expected a preference file "
        "(.csv, .jsonl or .parquet)"
        for path in study.preferences
        if not path.is_file()
    ]
    names = [name for name, _ in study.real()]
    lines += [
        f"error: --preferences:1: {len([n for n in names if n == name])} files are named "
        f"{name}; expected preference files with different names (the name is the table's)"
        for name in sorted({n for n in names if names.count(n) > 1})
    ]
    if variant_seeds is not None and variant_seeds > seeds:
        lines.append(
            f"error: --variant-seeds:1: {variant_seeds} is above --seeds {seeds}; expected at "
            "most the seeds of the conditions (the readings run that many)"
        )
    if lines:
        raise ConfigError("\n".join(lines))
    if sweep is not None:
        parse_sweep(sweep)
    from edh_train.runs.run import check_learned_reward

    for condition in [*study.conditions(), *study.variants()]:
        check_learned_reward(
            load_config(None, run_config(condition, timesteps, 0, overrides)), False
        )
    if not codebook.exists():
        raise DataError(codebook, 1, "not found", "a codebook folder or root file")
    if _dilemma_space(codebook):  # compile's refusal named --responses, which reproduce lacks
        raise DataError(
            codebook,
            1,
            "a dilemma-space codebook (abstract dilemmas, no driving scenarios to train on)",
            "an EDH codebook such as codebook/ (--codebook; the shipped one by default)",
        )


def _dilemma_space(codebook: Path) -> bool:
    """Whether ``codebook`` (a folder or its root file) is a dilemma-space codebook: its root
    declares ``outcomes``, not ``actions``. Any file that does not read is left to compile."""
    import yaml

    from edh_io import read_bounded

    root = codebook / "codebook.yaml" if codebook.is_dir() else codebook
    try:
        data = yaml.safe_load(read_bounded(root, 2**20, "a codebook root file").decode("utf-8"))
    except (ToolError, OSError, ValueError, yaml.YAMLError, RecursionError):
        return False
    return isinstance(data, dict) and "outcomes" in data and "actions" not in data


def check_one_code(
    out: Path, cells: list[tuple[str, Condition, str | None]], seeds_of: Callable[[Condition], int]
) -> None:
    """Refuse, before any new run, finished runs that another version of the training code made
    (``--allow-mixed-code`` skips this)."""
    from edh_train.runs.provenance import code_commit  # the runs import torch; the tables do not

    now = code_commit()
    for key, cond, _ in cells:
        for seed in range(seeds_of(cond)):
            done = out / "runs" / key / f"seed{seed}" / "result.json"
            had = json.loads(done.read_text()).get("code") if done.is_file() else now
            if had != now:
                raise ConfigError(
                    f"error: {done}:1: trained by code {had}, while this is {now}; expected "
                    "one version of the code per table: a new --out, or --allow-mixed-code"
                )
