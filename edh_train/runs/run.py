"""A training run on disk: config.yaml, metrics.csv, predictions.csv, result.json and an atomic
checkpoint (``edh_train/runs/checkpoint.py``), so ``--resume`` continues exactly where the
checkpoint was taken: a resumed run ends with the same metrics as an uninterrupted one.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

import torch
from tqdm import tqdm

from edh_io import replace_bytes
from edh_train.inputs.config import ConfigError, TrainConfig, dump_config
from edh_train.inputs.dataset import DataError, Dataset, load_dataset
from edh_train.inputs.folds import refold
from edh_train.inputs.holdout import validation_rows
from edh_train.inputs.preferences import load_preferences
from edh_train.learn.ppo import Trainer
from edh_train.runs.checkpoint import check_fits, save_checkpoint
from edh_train.runs.provenance import file_sha256
from edh_train.runs.result import learned_from, metrics_csv, predictions_csv, summarise

COMMAND = "edh-train run"
FILES = (
    "checkpoint.pt",
    "config.yaml",
    "metrics.csv",
    "predictions.csv",
    "preferences.txt",
    "result.json",
)
"""Everything a run folder may hold (with the marker): ``--force`` replaces nothing else."""


class NonFiniteLoss(Exception):
    """A loss became NaN or inf; the run stops and keeps its last good checkpoint."""


def check_learned_reward(config: TrainConfig, allow: bool) -> str | None:
    """Refuse (ConfigError) a Full RLHF run that would end before R_learned enters its reward,
    which would then be Direct Supervision's run under another name; with ``allow``, the warning
    to print instead. ``allow`` without Full RLHF is refused: there is no R_learned to wait for."""
    if allow and config.mode != "rlhf":
        raise ConfigError(
            f"error: --allow-no-rlhf:1: --allow-no-rlhf with --mode {config.mode}, which has no "
            "learned reward; expected --allow-no-rlhf only with --mode rlhf"
        )
    enters = learned_from(config)
    total = math.ceil(config.timesteps / config.n_steps)
    if config.mode != "rlhf" or total > enters:
        return None
    need = (enters + 1) * config.n_steps
    what = (
        f"{config.timesteps} timesteps are {total} iteration(s) of n_steps {config.n_steps}, "
        f"which end before R_learned enters the reward at iteration {enters} (rm_warmup), so the "
        "run would be Direct Supervision's"
    )
    if allow:
        return f"warning: --timesteps:1: {what}; the run goes on (--allow-no-rlhf)"
    raise ConfigError(
        f"error: --timesteps:1: {what}; expected at least --timesteps {need}, a smaller "
        "--set rm_warmup, or --allow-no-rlhf to run it anyway"
    )


def prepare(
    config: TrainConfig,
    data: Path,
    preferences: Path | None,
    verify: bool = True,
    state: dict[str, Any] | None = None,
) -> Trainer:
    """Check every input and build the trainer; nothing is written yet. ``state``, a checkpoint
    the trainer is for, is checked against the dataset before the preferences are read."""
    dataset: Dataset = load_dataset(data, config.framework, verify=verify)
    if state is not None:
        check_fits(state, dataset)
    if config.folds or config.fold:  # cross-validation: fold ``fold`` is the test split
        dataset = refold(dataset, config.folds, config.fold)
    held = validation_rows(dataset.train.ids, dataset.train.labels, config.validation_fraction)
    if held.all():  # a rollout would draw from no state
        raise DataError(
            "--set",
            1,
            f"validation_fraction {config.validation_fraction} holds out all {held.size} train "
            "scenarios, which leaves none to train on",
            "a validation_fraction that leaves train scenarios to roll out, such as 0.1",
        )
    if config.mode == "rlhf" and preferences is None and config.online_raters is None:
        raise DataError(
            "--preferences",
            1,
            "rlhf needs preference data",
            "--preferences FILE (or --mode direct)",
        )
    prefs = (
        load_preferences(
            preferences,
            dataset,
            config.allow_test_preferences,
            config.validation_fraction,
            drop_test=config.folds > 0,
        )
        if config.mode == "rlhf" and preferences is not None
        else None
    )
    if config.device == "cuda" and not torch.cuda.is_available():
        raise DataError("--device", 1, "cuda is not available on this machine", "--device cpu")
    trainer = Trainer(config, dataset, prefs)
    # what the run learns from, by content: a resume and a reproduction check it (result.json)
    trainer.preferences_sha256 = (  # type: ignore[attr-defined]
        None if prefs is None or preferences is None else file_sha256(preferences)
    )
    return trainer


def train(trainer: Trainer, out: Path, resumed: bool = False) -> dict[str, Any]:
    """Train up to ``config.timesteps``, checkpointing; write the outputs and return result.json."""
    cfg = trainer.config
    out.mkdir(parents=True, exist_ok=True)
    replace_bytes(out / "config.yaml", dump_config(cfg).encode())
    if trainer.bt is not None and not resumed and cfg.rm_schedule == "before_ppo":
        for _ in range(cfg.rm_warmup):  # warm-up on the preference data before PPO starts
            trainer.bt.update()
    total = trainer.total_iterations(cfg.timesteps)
    start, done_before = time.perf_counter(), trainer.iteration
    evaluated = -1  # the iteration this process last evaluated
    with tqdm(
        total=total,
        initial=trainer.iteration,
        desc="/".join(out.parts[-2:]),  # the run's own folder: a reproduction's bars differ
        unit="it",
        disable=None,
    ) as bar:
        while trainer.iteration < total:
            trainer.iterate()
            bar.update()
            losses = dict(trainer.last)
            if trainer.bt is not None and (cfg.rm_warmup > 0 or trainer.iteration > cfg.rm_every):
                # every schedule updates before or at the first iteration when rm_warmup > 0
                losses["rm_loss"] = trainer.bt.loss  # NaN only before the first update
            bad = {k: v for k, v in losses.items() if not math.isfinite(v)}
            if bad:
                kept = (trainer.iteration // cfg.checkpoint_every) * cfg.checkpoint_every
                raise NonFiniteLoss(
                    f"error: {out}:1: {', '.join(f'{k} {v}' for k, v in bad.items())} at "
                    f"iteration {trainer.iteration}; expected finite losses (lower lr, or check "
                    f"the inputs). The run stopped; its last good checkpoint"
                    + (f" (iteration {kept}) is kept" if kept else " does not exist yet")
                )
            if trainer.iteration % cfg.eval_every == 0:
                trainer.rows.append(trainer.evaluate())
                trainer.last["window_iterations"] = 0.0  # the next row's extremes start here
                evaluated = trainer.iteration
                bar.set_postfix(test=f"{trainer.rows[-1]['test_accuracy']:.3f}")
            if trainer.iteration % cfg.checkpoint_every == 0:
                save_checkpoint(trainer, out)
    wall = time.perf_counter() - start
    rows = trainer.rows
    if evaluated != trainer.iteration:  # the final state, unless the loop's last row holds it
        final = trainer.evaluate()
        if not rows or rows[-1]["iteration"] != trainer.iteration:
            rows = [*rows, final]
    save_checkpoint(trainer, out)
    replace_bytes(out / "metrics.csv", metrics_csv(rows, trainer.dataset.actions).encode())
    result = summarise(trainer, rows, wall, trainer.iteration - done_before)
    replace_bytes(out / "predictions.csv", predictions_csv(trainer, result["selected"]).encode())
    replace_bytes(
        out / "result.json", (json.dumps(result, indent=2, sort_keys=True) + "\n").encode()
    )
    return result
