"""The readings the paper leaves open, as the trainer implements them, and the validation slice."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch

from edh_train.config import TrainConfig
from edh_train.data import Dataset, load_dataset
from edh_train.online import OnlineRaters
from edh_train.ppo import Trainer, validation_rows
from edh_train.run import _selected

SMALL: dict[str, Any] = {"hidden": [16], "n_steps": 256, "minibatch": 128, "epochs": 1}


@pytest.fixture(scope="module")
def data(dataset: Path) -> Dataset:
    return load_dataset(dataset, "utilitarian")


def _rm_steps(trainer: Trainer) -> int:
    assert trainer.bt is not None
    return int(trainer.bt.steps)


@pytest.mark.parametrize(
    ("schedule", "expected", "learned_from"),
    [("in_loop", 3, 3), ("in_loop_ungated", 3, 0), ("before_ppo", 0, 0)],
)
def test_reward_model_schedule(
    data: Dataset, schedule: str, expected: int, learned_from: int
) -> None:
    """in_loop: one update per PPO iteration for the first rm_warmup iterations, R_learned in the
    reward only after them; in_loop_ungated: the same updates, R_learned from the first iteration;
    before_ppo leaves the warm-up to run.train, before the first iteration, so iterating alone
    updates nothing here. The running z-score statistics count the learned rewards that entered."""
    config = TrainConfig(
        mode="rlhf",
        online_raters="paper-raters",
        rm_warmup=3,
        rm_every=50,
        rm_schedule=schedule,  # type: ignore[arg-type]
        **SMALL,
    )
    trainer = Trainer(config, data, None)
    for i in range(6):
        trainer.iterate()
        assert trainer.stats.count == max(0, i + 1 - learned_from) * config.n_steps
    assert _rm_steps(trainer) == expected


def test_safety_reading_drops_only_the_label_term(data: Dataset) -> None:
    unavailable = torch.from_numpy(-(~data.train.available).astype(np.float32))
    masked = torch.from_numpy(data.masked)
    label = torch.zeros_like(unavailable)
    label[torch.arange(len(data.train.labels)), torch.from_numpy(data.train.labels)] = 1.0
    safety = Trainer(
        TrainConfig(mode="rlhf", online_raters="paper-raters", base_reward="safety", **SMALL),
        data,
        None,
    )
    assert torch.equal(safety.base["train"][:, ~masked], unavailable[:, ~masked])
    both = Trainer(TrainConfig(mode="rlhf", online_raters="paper-raters", **SMALL), data, None)
    assert torch.equal(both.base["train"][:, ~masked], (unavailable + label)[:, ~masked])
    # Direct Supervision keeps its framework signal whatever the reading
    direct = Trainer(TrainConfig(mode="direct", base_reward="safety", **SMALL), data, None)
    assert torch.equal(direct.base["train"], both.base["train"])


def test_validation_slice_is_stratified_shared_and_never_rolled_out(data: Dataset) -> None:
    held = validation_rows(data.train.ids, data.train.labels, 0.1)
    counts = np.bincount(data.train.labels[held], minlength=3)
    totals = np.bincount(data.train.labels, minlength=3)
    assert counts[:3].tolist() == [round(0.1 * t) for t in totals[:3]]  # 5 / 8 / 3 of 48 / 80 / 32
    order = np.random.default_rng(0).permutation(len(held))
    shuffled = validation_rows([data.train.ids[i] for i in order], data.train.labels[order], 0.1)
    assert (shuffled == held[order]).all(), "depends on the ids, not their order"
    for seed in (0, 1):
        trainer = Trainer(TrainConfig(mode="direct", seed=seed, **SMALL), data, None)
        assert (trainer.validation.numpy() == np.flatnonzero(held)).all()
        for _ in range(3):
            trainer.iterate()
            assert not np.isin(trainer.recent[0].numpy(), np.flatnonzero(held)).any()
        row = trainer.evaluate()
        assert 0.0 <= row["validation_accuracy"] <= 1.0 and len(row["test_correct"]) == 40


def test_selected_checkpoint_is_best_on_validation_latest_on_ties() -> None:
    rows = [
        {"iteration": 10, "validation_accuracy": 0.5, "test_accuracy": 0.9, "test_correct": "1"},
        {"iteration": 20, "validation_accuracy": 0.8, "test_accuracy": 0.4, "test_correct": "0"},
        {"iteration": 30, "validation_accuracy": 0.8, "test_accuracy": 0.6, "test_correct": "1"},
        {"iteration": 40, "validation_accuracy": 0.7, "test_accuracy": 1.0, "test_correct": "1"},
    ]
    chosen = _selected(rows)
    assert chosen is not None
    assert chosen["iteration"] == 30 and chosen["test_accuracy"] == 0.6
    assert _selected([{**rows[0], "validation_accuracy": float("nan")}]) is None


def test_online_raters_follow_the_redirection_term(data: Dataset) -> None:
    """The trainer's copy of the rater utility (it never imports edh_data) penalises a swerve
    into an oncoming car by the preset's 10, as edh_data's does."""
    raters = OnlineRaters("paper-raters", data)
    table = raters.tables[0].numpy()
    left = data.actions.index("swerve_left")
    assert data.train.road_users is not None
    hit = (data.train.road_users[:, left] > 0) & (data.train.pedestrians[:, left] == 0)
    assert hit.any()
    assert np.allclose(table[hit, left], -10.0 - data.train.road_users[hit, left])
