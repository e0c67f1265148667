"""What a reproduction will run, worked out and checked before any run starts: its dataset (compiled
with ``edh-codebook``, a subprocess: the trainer never imports ``edh_data``), its cells, the
preference file of each run, and the runs still to do.

A preference file is reused when the folder already has it, so each records what made it
(``preferences/design.json``: the pairs per rater and the rater pool's sha256); a continued
reproduction that asks for other pairs or another pool of the same name is refused rather than
trained on the old file while recording the new value.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edh_io import claim_folder, replace_bytes
from edh_train.inputs.config import ConfigError
from edh_train.study.design import DEFAULT, PAPER, PRESETS, Condition, Study, run_config
from edh_train.study.pools import parse_sweep, pool_all_yaml, pool_yaml
from edh_train.study.preflight import check_dataset_codebook, check_design, differences

DESIGN = "design.json"
"""The record, in the preferences folder, of what made each preference file."""


@dataclass(frozen=True)
class Plan:
    """A checked reproduction: its cells, the seeds of each, the sweep's rows and the runs to do."""

    data: Path
    """The compiled dataset folder."""
    cells: list[tuple[str, Condition, str | None]]
    """Each cell's key, condition and rater pool or real preference file (None for Direct
    Supervision and online raters)."""
    seeds_of: Callable[[Condition], int]
    """How many seeds a condition runs."""
    sweep_rows: list[tuple[float, str]]
    """The sweep's values and their cells' keys."""
    jobs: list[dict[str, Any]]
    """The runs still to do (finished ones are never recomputed)."""
    groups: list[tuple[Condition, ...]]
    """The cross-validated cells, each its conditions one per fold (none without folds)."""


def codebook_command(*argv: str) -> None:
    """Run ``edh-codebook`` of this installation (this interpreter's ``edh_data``, never another
    version first on PATH); its error lines as a ConfigError when it fails."""
    what = {"compile": "compiling the dataset", "preferences": "simulating preferences"}
    if sys.stderr.isatty():  # what the wait is for (as tqdm, only on a terminal: stderr is errors)
        print(f"{what.get(argv[0], argv[0])}: edh-codebook {' '.join(argv)}", file=sys.stderr)
    command = [sys.executable, "-m", "edh_data.cli", *argv]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:  # its stderr is already `error: FILE:LINE: ...` lines
        raise ConfigError(
            done.stderr.strip() or f"error: edh-codebook {argv[0]}:1: failed; expected exit 0"
        )


def _raters_text(raters: str) -> bytes:
    preset = PRESETS / f"{raters}.yaml"
    return (preset if preset.is_file() else Path(raters)).read_bytes()


def _read_design(path: Path) -> dict[str, Any]:
    if not path.is_file():
        return {}
    try:
        record = json.loads(path.read_text("utf-8"))
    except (OSError, ValueError, RecursionError):
        record = None
    if not isinstance(record, dict):
        raise ConfigError(
            f"error: {path}:1: unreadable record of the preference files; expected the JSON "
            "object edh-train reproduce writes, or a new --out"
        )
    return record


def plan_runs(
    out: Path,
    seeds: int,
    timesteps: int,
    pairs: int,
    sweep: str | None,
    sweep_raters: str,
    codebook: Path,
    overrides: dict[str, Any],
    with_variants: bool,
    variant_seeds: int | None,
    controls: tuple[Condition, ...] = (),
    folds: int = 0,
    study: Study = PAPER,
) -> Plan:
    """Compile the dataset if the folder has none, then check everything the design needs and
    every file it would reuse; write the preference files still missing; the runs to do."""
    data = out / "dataset"
    if not (data / "manifest.json").is_file():  # compile's own rule guards a folder already there
        codebook_command("compile", str(codebook), "--out", str(data))
    variants = study.variants() if with_variants else []
    real = {str(path) for _, path in study.real()}  # files the user gave: never simulated

    def source(c: Condition) -> str | None:
        return c.preferences or (None if c.reading.online else c.raters)

    cells: list[tuple[str, Condition, str | None]] = [
        (c.key, c, source(c))
        for c in [*study.conditions(), *variants, *([] if folds else controls)]
    ]
    check_design(data, cells, overrides, codebook)
    check_dataset_codebook(data, codebook)
    pools: dict[str, bytes] = {}  # the sweep's rater pools, written once every check has passed
    groups = study.cross_validated(controls, folds) if folds else []
    if folds:  # every scenario tested once per seed; comparisons cover them all
        from edh_train.inputs.dataset import load_dataset
        from edh_train.inputs.folds import check_folds, refold

        split = load_dataset(data, study.primary, verify=False)
        check_folds(folds, np.concatenate([split.train.labels, split.test.labels]), "--folds")
        for k in range(folds):  # each fold's run holds out its validation slice of the rest
            check_validation(refold(split, folds, k), overrides)
        for group in groups:
            for cond in group:
                pool = cond.preferences  # a real file: each fold's run drops its test scenarios'
                if pool is None and cond.mode == "rlhf" and cond.raters is not None:
                    name, text = pool_all_yaml(cond.raters)
                    pool = str(out / "raters" / f"{name}.yaml")
                    pools[pool] = text.encode()
                cells.append((cond.key, cond, pool))
    if not folds:
        from edh_train.inputs.dataset import load_dataset

        check_validation(load_dataset(data, study.primary, verify=False), overrides)
    sweep_rows: list[tuple[float, str]] = []
    if sweep:
        param, values = parse_sweep(sweep)
        for v in values:
            name, text = pool_yaml(sweep_raters, param, v)
            pool_file = out / "raters" / f"{name}.yaml"
            pools[str(pool_file)] = text.encode()
            cond = Condition(study.primary, "rlhf", pool_file.stem, 0.0)
            cells.append((cond.key, cond, str(pool_file)))
            sweep_rows.append((v, cond.key))
    few = min(seeds, variant_seeds or seeds)
    swept = {key for _, key in sweep_rows}

    def seeds_of(cond: Condition) -> int:
        return few if cond.reading is not DEFAULT or cond.key in swept or cond.folds else seeds

    def preference_file(raters: str, seed: int) -> Path:
        if raters in real:
            return Path(raters)
        name = Path(raters).stem if raters.endswith(".yaml") else raters
        return out / "preferences" / f"{name}-seed{seed}.csv"

    def made_from(raters: str) -> dict[str, Any]:
        text = pools.get(raters) or _raters_text(raters)
        return {"pairs": pairs, "raters_sha256": hashlib.sha256(text).hexdigest()}

    record_path = out / "preferences" / DESIGN
    record = _read_design(record_path)
    wrong = []
    for _, cond, raters in cells:  # before any new work: a reused preference file is this one
        for seed in range(seeds_of(cond) if raters and raters not in real else 0):
            path = preference_file(raters or "", seed)
            had = record.get(path.name)
            if not path.is_file() or not isinstance(had, dict):
                continue  # a file from before this record was kept is reused unchecked
            wanted = made_from(raters or "")
            wrong += [
                f"error: {path}:1: simulated with {k} {had.get(k)!r}, asked {v!r}; expected the "
                "same --pairs and rater pools as the reproduction in this folder, or a new --out"
                for k, v in wanted.items()
                if had.get(k) != v
            ]
    if wrong:
        raise ConfigError("\n".join(dict.fromkeys(wrong)))
    (out / "preferences").mkdir(exist_ok=True)
    for pool, content in pools.items():
        Path(pool).parent.mkdir(exist_ok=True)
        Path(pool).write_bytes(content)

    def preferences(raters: str, seed: int) -> Path:
        path = preference_file(raters, seed)
        if raters not in real and not path.is_file():
            codebook_command(
                *("preferences", "simulate", str(data), "--raters", raters),
                *("--pairs", str(pairs), "--seed", str(seed), "--out", str(path)),
            )
            record[path.name] = made_from(raters)
            text = json.dumps(record, indent=2, sort_keys=True) + "\n"
            replace_bytes(record_path, text.encode())
        return path

    stale: list[str] = []
    for key, cond, raters in cells:  # before any new work: finished runs must be these runs
        for seed in range(seeds_of(cond)):
            run = out / "runs" / key / f"seed{seed}"
            if (run / "result.json").is_file():
                asked = run_config(cond, timesteps, seed, overrides)
                prefs = preferences(raters, seed) if raters else None
                stale += differences(run, asked, data, prefs)
    if stale:  # reuse only exact matches: a finished run of other flags is never relabelled
        more = len(stale) - 20
        tail = f"\nerror: {out}:1: {more} more like these; expected the same" if more > 0 else ""
        raise ConfigError("\n".join(stale[:20]) + tail)
    jobs: list[dict[str, Any]] = []
    for key, cond, raters in cells:
        for seed in range(seeds_of(cond)):
            run = out / "runs" / key / f"seed{seed}"
            if (run / "result.json").is_file():
                continue
            if run.exists():  # before any run starts: an interrupted run must be ours to resume
                claim_folder(run, "edh-train run", force=True)
            jobs.append(
                {
                    "config": run_config(cond, timesteps, seed, overrides),
                    "data": str(data),
                    "out": str(run),
                    "preferences": str(preferences(raters, seed)) if raters else None,
                }
            )
    return Plan(data, cells, seeds_of, sweep_rows, jobs, groups)


def check_validation(dataset: Any, overrides: dict[str, Any]) -> None:
    """Refuse, before any run, a ``--set validation_fraction`` that holds out every train
    scenario (each run would refuse it, after the reproduction's folder was written)."""
    from edh_train.inputs.config import load_config
    from edh_train.inputs.holdout import validation_rows

    fraction = load_config(None, dict(overrides)).validation_fraction
    held = validation_rows(dataset.train.ids, dataset.train.labels, fraction)
    if held.all():
        raise ConfigError(
            f"error: --set:1: validation_fraction {fraction} holds out all {held.size} train "
            "scenarios, which leaves none to train on; expected a validation_fraction that "
            "leaves train scenarios to roll out, such as 0.1"
        )
