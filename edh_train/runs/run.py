"""A training run on disk: config.yaml, metrics.csv, result.json and an atomic checkpoint.

The checkpoint holds the policy, critic, reward model, both optimisers, the reward normaliser's
statistics, every generator's state and the metrics so far, so ``--resume`` continues exactly
where the checkpoint was taken: a resumed run ends with the same metrics as an uninterrupted one.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import time
from pathlib import Path
from typing import Any

import torch
from tqdm import tqdm

from edh_io import replace_bytes
from edh_train.inputs.config import TrainConfig, dump_config
from edh_train.inputs.data import DataError, Dataset, load_dataset, load_preferences
from edh_train.learn.ppo import Trainer

CHECKPOINT = "checkpoint.pt"
FORMAT = "edh-run/3"
"""edh-run/3: both Adam states as plain tensors; edh-run/2 held torch.optim's for the reward
model, edh-run/1 for the actor-critic too."""
COMMAND = "edh-train run"
FILES = (
    "checkpoint.pt",
    "config.yaml",
    "metrics.csv",
    "predictions.csv",
    "preferences.txt",
    "result.json",
)
REPO = Path(__file__).resolve().parents[2]


def git(*argv: str) -> str | None:
    """``git -C REPO ARGV``'s output, or None outside a git checkout (or without git)."""
    import subprocess

    try:
        done = subprocess.run(["git", "-C", str(REPO), *argv], capture_output=True, text=True)
    except OSError:
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def code_commit() -> dict[str, Any]:
    """The training code's git commit, and whether tracked files differ from it (None for both
    outside a git checkout): each run records its own (issue 23, item 6)."""
    status = git("status", "--porcelain", "--untracked-files=no")
    return {"commit": git("rev-parse", "HEAD"), "dirty": None if status is None else bool(status)}


"""Everything a run folder may hold (with the marker): ``--force`` replaces nothing else."""


class NonFiniteLoss(Exception):
    """A loss became NaN or inf; the run stops and keeps its last good checkpoint."""


def save_checkpoint(trainer: Trainer, out: Path) -> None:
    state: dict[str, Any] = {
        "format": FORMAT,
        "config": trainer.config.model_dump(mode="json", by_alias=True),
        "data": str(trainer.dataset.folder.resolve()),
        "data_sha256": trainer.dataset.sha256,
        "preferences_sha256": getattr(trainer, "preferences_sha256", None),
        "iteration": trainer.iteration,
        "rows": trainer.rows,
        "last": getattr(trainer, "last", {}),
        "model": trainer.model.state_dict(),
        "optimizer": trainer.update.state_dict(),
        "stats": trainer.stats.state(),
        "gen": trainer.gen.get_state(),
    }
    if trainer.bt is not None:
        state |= trainer.bt.state()
        if trainer.bt.online is not None and trainer.recent is not None:
            state["recent"] = trainer.recent
    buffer = io.BytesIO()
    torch.save(state, buffer)
    replace_bytes(out / CHECKPOINT, buffer.getvalue())


def read_checkpoint(run: Path) -> dict[str, Any]:
    path = run / CHECKPOINT
    if not path.is_file():
        raise DataError(path, 1, "no checkpoint", "a run folder written by edh-train run")
    try:
        state: dict[str, Any] = torch.load(path, weights_only=True)
    except Exception as exc:  # a torn or foreign file: report it, never a traceback
        raise DataError(
            path,
            1,
            f"unreadable checkpoint ({type(exc).__name__})",
            "a checkpoint written by edh-train",
        ) from None
    if not isinstance(state, dict) or state.get("format") != FORMAT:
        found = state.get("format") if isinstance(state, dict) else None
        raise DataError(
            path,
            1,
            f"checkpoint format {found!r}",
            f"{FORMAT!r}, this version's (train the run again without --resume)",
        )
    return state


def restore(trainer: Trainer, state: dict[str, Any]) -> None:
    """Load a checkpoint's state into a trainer built for it; a dataset whose features or actions
    differ from the run's is a DataError naming both (issue 22, item 18)."""
    mine = trainer.model.state_dict()
    theirs = state["model"]
    wrong = [k for k in mine if k not in theirs or tuple(theirs[k].shape) != tuple(mine[k].shape)]
    if wrong:
        data = trainer.dataset
        raise DataError(
            data.folder / "manifest.json",
            1,
            f"{len(data.manifest['features'])} features and {len(data.actions)} actions, which "
            f"the run's networks do not fit ({wrong[0]}: {list(mine[wrong[0]].shape)} here, "
            f"{list(theirs[wrong[0]].shape) if wrong[0] in theirs else 'absent'} in the run)",
            "a dataset compiled with the run's feature space and actions",
        )
    trainer.iteration = state["iteration"]
    trainer.rows = list(state["rows"])
    trainer.last = dict(state["last"])
    trainer.model.load_state_dict(state["model"])
    trainer.update.load_state_dict(state["optimizer"])
    trainer.stats.load(state["stats"])
    trainer.gen.set_state(state["gen"])
    if trainer.bt is not None:
        trainer.bt.load(state)
        if "recent" in state:
            trainer.recent = tuple(state["recent"])


def metrics_csv(rows: list[dict[str, Any]]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(
        {k: repr(v) if isinstance(v, float) else v for k, v in row.items()} for row in rows
    )
    return buffer.getvalue()


def prepare(
    config: TrainConfig, data: Path, preferences: Path | None, verify: bool = True
) -> Trainer:
    """Check every input and build the trainer; nothing is written yet."""
    dataset: Dataset = load_dataset(data, config.framework, verify=verify)
    if config.mode == "rlhf" and preferences is None and config.online_raters is None:
        raise DataError(
            "--preferences",
            1,
            "rlhf needs preference data",
            "--preferences FILE (or --mode direct)",
        )
    prefs = (
        load_preferences(
            preferences, dataset, config.allow_test_preferences, config.validation_fraction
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


def file_sha256(path: Path) -> str:
    """The sha256 of a file's bytes, read in blocks."""
    digest = hashlib.sha256()
    with path.open("rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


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
        desc=f"{cfg.mode} {cfg.framework}",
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
                    f"error: {out}: {', '.join(f'{k} {v}' for k, v in bad.items())} at "
                    f"iteration {trainer.iteration}; expected finite losses (lower lr, or check "
                    f"the inputs). The run stopped; its last good checkpoint"
                    + (f" (iteration {kept}) is kept" if kept else " does not exist yet")
                )
            if trainer.iteration % cfg.eval_every == 0:
                trainer.rows.append(trainer.evaluate())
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
    replace_bytes(out / "metrics.csv", metrics_csv(rows).encode())
    result = summarise(trainer, rows, wall, trainer.iteration - done_before)
    replace_bytes(out / "predictions.csv", predictions_csv(trainer, result["selected"]).encode())
    replace_bytes(
        out / "result.json", (json.dumps(result, indent=2, sort_keys=True) + "\n").encode()
    )
    return result


def learned_from(config: TrainConfig) -> int:
    """The first iteration whose rollout R_learned enters: rm_warmup for Full RLHF's gated in-loop
    warm-up, else 0 (and 0 for Direct Supervision, which has none)."""
    gated = config.mode == "rlhf" and config.rm_schedule == "in_loop"
    return config.rm_warmup if gated else 0


def _selected(rows: list[dict[str, Any]], after: int = 0) -> dict[str, Any] | None:
    """The evaluation the validation slice selects among those from iteration ``after`` on (for
    Full RLHF, once R_learned is in the reward: before it, the policy is Direct Supervision's):
    best validation accuracy, latest on ties."""
    scored = [
        r
        for r in rows
        if math.isfinite(r.get("validation_accuracy", float("nan"))) and r["iteration"] >= after
    ]
    if not scored:
        return None
    best = max(scored, key=lambda r: (r["validation_accuracy"], r["iteration"]))
    keys = ("iteration", "validation_accuracy", "test_accuracy", "test_correct")
    return {**{k: best[k] for k in keys}, "from_iteration": after}


def predictions_csv(trainer: Trainer, selected: dict[str, Any] | None) -> str:
    """Every scenario's label and final prediction (action names), and on test whether the
    validation-selected checkpoint was right: what a paired analysis needs (issue 23, item 5)."""
    names = trainer.dataset.actions
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["scenario_id", "split", "label", "predicted", "correct", "selected_correct"])
    for split in ("train", "test"):
        part = getattr(trainer.dataset, split)
        predicted = trainer.results[split]["predicted"]
        bits = selected["test_correct"] if selected is not None and split == "test" else None
        for k, (sid, label) in enumerate(zip(part.ids, part.labels.tolist(), strict=True)):
            writer.writerow(
                [
                    sid,
                    split,
                    names[label],
                    names[predicted[k]],
                    int(predicted[k] == label),
                    "" if bits is None else bits[k],
                ]
            )
    return buffer.getvalue()


def summarise(
    trainer: Trainer, rows: list[dict[str, Any]], wall: float, iterations_run: int
) -> dict[str, Any]:
    names = trainer.dataset.actions
    res = trainer.results
    steps = iterations_run * trainer.config.n_steps
    return {
        "framework": trainer.config.framework,
        "mode": trainer.config.mode,
        "seed": trainer.config.seed,
        "train_accuracy": res["train"]["accuracy"],
        "test_accuracy": res["test"]["accuracy"],
        "peak_test_accuracy": max(r["test_accuracy"] for r in rows),  # selected on test (paper)
        "selected": _selected(rows, learned_from(trainer.config)),
        "test_correct": res["test"]["correct"],
        "collapsed": {s: res[s]["collapsed"] for s in ("train", "test")},
        "action_distribution": {
            s: dict(zip(names, res[s]["distribution"], strict=True)) for s in ("train", "test")
        },
        "confusion": {s: res[s]["confusion"] for s in ("train", "test")},
        "confusion_axes": {"rows": "label", "columns": "prediction", "actions": names},
        "timesteps": trainer.iteration * trainer.config.n_steps,
        "iterations": trainer.iteration,
        "wall_seconds": round(wall, 3),
        "steps_per_second": round(steps / wall, 1) if wall > 0 else None,
        "data_sha256": trainer.dataset.sha256,
        "preferences_sha256": getattr(trainer, "preferences_sha256", None),
        "preferences_on_test": None if trainer.preferences is None else trainer.preferences.on_test,
        "code": code_commit(),
        "predictions": "predictions.csv",
    }
