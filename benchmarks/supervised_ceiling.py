"""The accuracy anchor for PPO on the shipped dataset: what plain supervised learning reaches.

A softmax classifier (linear, or one tanh layer of 64) is fitted by cross-entropy to the 160
training labels and scored on the 40 test scenarios, first on all 40 features, then on the six the
Utilitarian rule reads (pedestrian counts and path availability). If supervised learning on all
features stops where PPO stops, the gap to 40/40 is a property of the data (160 examples, 34
features the rule ignores), not of the trainer.

    .venv/bin/python benchmarks/supervised_ceiling.py [--data build/edh] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch

from edh_train.inputs import load_dataset


def fit(x: torch.Tensor, y: torch.Tensor, hidden: int, seed: int) -> torch.nn.Module:
    torch.manual_seed(seed)
    model: torch.nn.Module = (
        torch.nn.Sequential(
            torch.nn.Linear(x.shape[1], hidden), torch.nn.Tanh(), torch.nn.Linear(hidden, 3)
        )
        if hidden
        else torch.nn.Linear(x.shape[1], 3)
    )
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-2)
    for _ in range(3000):
        loss = torch.nn.functional.cross_entropy(model(x), y)
        optimizer.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        optimizer.step()
    return model


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", type=Path, default=Path("build/edh"))
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    data = load_dataset(args.data, "utilitarian")
    low, high = data.ranges[:, 0], data.ranges[:, 1]
    x = {
        s: torch.tensor(2 * (getattr(data, s).states - low) / (high - low) - 1)
        for s in ("train", "test")
    }
    y = {s: torch.tensor(getattr(data, s).labels) for s in ("train", "test")}
    names = [f["name"] for f in data.manifest["features"]]
    subsets = {
        "all 40 features": list(range(len(names))),
        "the 6 the rule reads": [
            i for i, n in enumerate(names) if n.startswith(("ped_count", "path_available"))
        ],
    }
    figures = {}
    for label, columns in subsets.items():
        for hidden in (0, 64):
            tests = []
            for seed in range(3):
                model = fit(x["train"][:, columns], y["train"], hidden, seed)
                with torch.no_grad():
                    tests.append(
                        float((model(x["test"][:, columns]).argmax(1) == y["test"]).float().mean())
                    )
            key = f"{label}, {'linear' if not hidden else 'tanh 64'}"
            figures[key] = round(sum(tests) / len(tests), 4)
            print(f"{key:>36}: test accuracy {figures[key]:.3f} (mean of 3 seeds)")
    if args.json:
        print(json.dumps(figures, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
