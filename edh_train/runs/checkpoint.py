"""A run's checkpoint, written atomically: checkpoint.pt.

It holds the policy, critic, reward model, both optimisers, the reward normaliser's statistics,
every generator's state and the metrics so far, so ``--resume`` continues exactly where the
checkpoint was taken: a resumed run ends with the same metrics as an uninterrupted one.
"""

from __future__ import annotations

import io
import warnings
from pathlib import Path
from typing import Any

import torch

from edh_io import replace_bytes
from edh_io.bounded import kind_of
from edh_train.inputs.dataset import DataError, Dataset
from edh_train.learn.ppo import Trainer

CHECKPOINT = "checkpoint.pt"
FORMAT = "edh-run/3"
"""edh-run/3: both Adam states as plain tensors; edh-run/2 held torch.optim's for the reward
model, edh-run/1 for the actor-critic too."""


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
    if not path.exists() and not path.is_symlink():
        raise DataError(path, 1, "no checkpoint", "a run folder written by edh-train run")
    if not path.is_file():  # a FIFO or a device was "no checkpoint"
        what = kind_of(path)
        raise DataError(
            path, 1, f"not a regular file ({what})", "a checkpoint written by edh-train"
        )
    try:
        with warnings.catch_warnings():  # torch warns (two lines) of a foreign pickle's protocol
            warnings.simplefilter("ignore")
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


def check_fits(state: dict[str, Any], dataset: Dataset) -> None:
    """Refuse, before anything else is read for it, a dataset whose features or actions are not the
    ones the checkpoint's networks were built for: one line for the mismatch (a run's preference
    file read against a foreign dataset would otherwise give a line per unknown scenario)."""
    model = state.get("model")
    if not isinstance(model, dict) or "scale" not in model or "mask" not in model:
        return  # restore compares every tensor and names what differs
    features, actions = int(model["scale"].numel()), int(model["mask"].numel())
    if (features, actions) != (len(dataset.manifest["features"]), len(dataset.actions)):
        raise DataError(
            dataset.folder / "manifest.json",
            1,
            f"{len(dataset.manifest['features'])} features and {len(dataset.actions)} actions, "
            f"which the run's networks do not fit ({features} and {actions} in the run)",
            "a dataset compiled with the run's feature space and actions",
        )


def restore(trainer: Trainer, state: dict[str, Any]) -> None:
    """Load a checkpoint's state into a trainer built for it; a dataset whose features or actions
    differ from the run's is a DataError naming both, not a shape error deep inside torch."""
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
