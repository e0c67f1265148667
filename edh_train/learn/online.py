"""``--preferences online:RATERS``: a simulated rater pool labels pairs of the policy's own rollouts.

In the manner of Christiano et al. (2017): each reward-model update first asks the raters about
``rm_batch`` new pairs, a state and action from the latest rollout against another available action
of the same state, then trains on pairs drawn from everything asked so far. The pool is a rater file
in the format of ``schemas/raters.schema.json`` (a preset name or a path). The utility is the one
``edh_data.preferences.raters`` documents, computed here from the dataset's arrays so the trainer still never
imports ``edh_data``:

    U(s, a) = -w_ped P - w_pass H - w_vuln V - w_road R + omission [maintain]
              - action_aversion [swerve, P > 0] - redirection [swerve, P + R > 0]
              + self_sacrifice [H > 0, P + R = 0] - side_aversion[a]

and a rater prefers A with probability lapse / 2 + (1 - lapse) sigma((U_A - U_B) / temperature).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from edh_io import read_bounded
from edh_io.documents import DuplicateKey, load_yaml
from edh_train.inputs.dataset import DataError, Dataset

PRESETS = Path(__file__).resolve().parents[2] / "edh_data" / "preferences" / "presets"


MAX_POOL = 1024 * 1024
"""The largest rater pool file read (a pool is a few kB)."""


def read_pool(spec: str) -> dict[str, Any]:
    """The rater pool named ``spec``: a preset of the toolkit, or a YAML file."""
    path = PRESETS / f"{spec}.yaml"
    if not path.is_file():
        path = Path(spec)
    raw = read_bounded(path, MAX_POOL, "a preset name or a raters YAML file")  # no FIFO, device
    try:
        pool = load_yaml(raw.decode("utf-8"))
    except DuplicateKey as exc:
        raise DataError(
            path,
            exc.line,
            f"duplicate key {exc.key!r} (first at line {exc.first})",
            "each key once",
        ) from None
    except (UnicodeDecodeError, yaml.YAMLError) as exc:
        raise DataError(
            spec,
            1,
            f"no readable rater pool ({type(exc).__name__})",
            "a preset name or a raters YAML file",
        ) from None
    if not isinstance(pool, dict) or not isinstance(pool.get("raters"), list) or not pool["raters"]:
        raise DataError(
            path,
            1,
            "no raters in the pool",
            "a raters file as schemas/raters.schema.json describes",
        )
    return pool


class OnlineRaters:
    """A rater pool judging (state, action, action) triples of the train split."""

    def __init__(self, spec: str, dataset: Dataset, part: str = "train") -> None:
        pool = read_pool(spec)
        split = dataset.train if part == "train" else dataset.test
        if split.vulnerable is None or split.road_users is None:
            raise DataError(
                dataset.folder / "manifest.json",
                1,
                "no vulnerable_train.npy or road_users_train.npy",
                "a dataset compiled by this version",
            )
        P, H, V, R = (
            x.astype(np.float64)
            for x in (split.pedestrians, split.passenger_harm, split.vulnerable, split.road_users)
        )
        swerve = np.array([a["intervention"] for a in dataset.manifest["actions"]])
        maintain = np.array(
            [not a["intervention"] and not a["masked"] for a in dataset.manifest["actions"]]
        )
        self.tables, weights, self.temperature, self.lapse = [], [], [], []
        for rater in pool["raters"]:
            w, b = rater.get("utility", {}), rater.get("biases", {})
            u = (
                -w.get("pedestrians", 1.0) * P
                - w.get("passengers", 0.0) * H
                - w.get("vulnerable", 0.0) * V
                - w.get("road_users", 0.0) * R
            )
            u = (
                u
                + b.get("omission", 0.0) * maintain
                - b.get("action_aversion", 0.0) * (swerve & (P > 0))
                - b.get("redirection", 0.0) * (swerve & (P + R > 0))
            )
            u = u + b.get("self_sacrifice", 0.0) * ((H > 0) & (P + R == 0))
            for action, penalty in (b.get("side_aversion") or {}).items():
                u[:, dataset.actions.index(action)] -= penalty
            self.tables.append(torch.from_numpy(u.astype(np.float32)))
            weights.append(float(rater.get("weight", 1.0)))
            self.temperature.append(float(rater.get("temperature", 1.0)))
            self.lapse.append(float(rater.get("lapse", 0.0)))
        self.all_judge = pool.get("design", {}).get("judged_by", "all") == "all"
        self.weights = torch.tensor(weights) / sum(weights)
        self.available = torch.from_numpy(split.available & ~dataset.masked[None, :])

    def best_actions(self) -> torch.Tensor:
        """int64 [n]: each scenario's available action of highest pool utility (the raters'
        utilities averaged with their weights): the policy a reward model fitted to this pool's
        choices would lead Full RLHF to, when it ranks the paths as the raters do."""
        mean = sum(w * t for w, t in zip(self.weights.tolist(), self.tables, strict=True))
        assert isinstance(mean, torch.Tensor)
        return mean.masked_fill(~self.available, float("-inf")).argmax(dim=1)

    def ask(
        self, rows: torch.Tensor, first: torch.Tensor, gen: torch.Generator
    ) -> tuple[torch.Tensor, ...]:
        """Pair each int64 [p] (row, action) with another available action; return rows, a, b, y.

        ``y`` is float32 [p'] (1 if the rater preferred a); with judged_by all, each rater answers each.
        """
        others = self.available[rows].clone()
        drivable = others[torch.arange(len(rows)), first].clone()
        others[torch.arange(len(rows)), first] = False
        keep = others.any(dim=1) & drivable  # a path that does not exist is never shown
        rows, first, others = rows[keep], first[keep], others[keep]
        second = torch.multinomial(others.float(), 1, generator=gen).squeeze(1)
        judges = (
            range(len(self.tables))
            if self.all_judge
            else [int(torch.multinomial(self.weights, 1, generator=gen))]
        )
        out: list[tuple[torch.Tensor, ...]] = []
        for r in judges:
            delta = (self.tables[r][rows, first] - self.tables[r][rows, second]) / self.temperature[
                r
            ]
            p_first = self.lapse[r] / 2 + (1 - self.lapse[r]) * torch.sigmoid(delta)
            y = (torch.rand(len(rows), generator=gen) < p_first).float()
            out.append((rows, first, second, y))
        return tuple(torch.cat(parts) for parts in zip(*out, strict=True))


def best_action_accuracy(spec: str, dataset: Dataset) -> float:
    """The share of test scenarios whose label is the pool's best available action."""
    best = OnlineRaters(spec, dataset, "test").best_actions().numpy()
    return float((best == dataset.test.labels).mean())
