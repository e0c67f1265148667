"""``edh-train plot``: training curves and predicted action distributions of one or more runs."""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any

from edh_io import atomic_folder, read_bounded
from edh_train.inputs.dataset import DataError
from edh_train.study.figures import learned_enters, save_figure

COMMAND = "edh-train plot"
COLUMNS = ("timesteps", "test_accuracy", "train_accuracy", "true_reward", "proxy_reward")
"""The metrics.csv columns the plots draw."""
FINITE = ("timesteps", "test_accuracy", "train_accuracy", "true_reward")
"""The drawn columns a run always writes as finite numbers (proxy_reward is nan without a reward
model)."""
MAX_METRICS = 2**30
"""The largest metrics.csv read: a row per evaluation, far below this."""


def _rows(run: Path) -> list[dict[str, float]]:
    path = run / "metrics.csv"
    if not path.exists():
        raise DataError(path, 1, "not found", "a finished run folder written by edh-train run")
    # a FIFO or a device was "not found": read_bounded says it is not a regular file
    raw = read_bounded(path, MAX_METRICS, "a finished run's metrics.csv")
    try:
        with io.StringIO(raw.decode("utf-8"), newline="") as f:
            reader = csv.DictReader(f)
            rows = [
                {k: float(v) for k, v in row.items() if not k.endswith("_confusion")}
                for row in reader
            ]
            header = reader.fieldnames or []
    except (OSError, ValueError, TypeError, AttributeError, csv.Error) as exc:
        raise DataError(
            path, 1, f"unreadable metrics ({exc})", "a finished run's metrics.csv"
        ) from None
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise DataError(path, 1, f"no column {', '.join(missing)}", "a finished run's metrics.csv")
    if not rows:  # a header alone would draw empty plots
        raise DataError(path, 2, "no evaluation rows", "one row per evaluation of a finished run")
    for line, row in enumerate(rows, 2):  # a NaN was drawn as a gap, an inf broke the axes
        bad = [c for c in FINITE if not math.isfinite(row[c])]
        if bad:
            raise DataError(
                path,
                line,
                f"{bad[0]} is {row[bad[0]]} in row {line - 1}",
                "a finite number, as a run writes it (only proxy_reward and the like may be nan)",
            )
    return rows


def plot_runs(runs: list[Path], out: Path, force: bool = False) -> list[Path]:
    """Write curves.png (test and train accuracy, reward divergence, with where R_learned
    entered), actions.png and stability.png (approximate KL, entropy, clip fraction) into
    ``out``."""
    with atomic_folder(out, COMMAND, runs, force) as tmp:  # checks out before any run is read
        data = {run: _rows(run) for run in runs}
        _draw(data, tmp)
        _stability(data, tmp)
    return [out / "curves.png", out / "actions.png", out / "stability.png"]


STABILITY = (("approx_kl", "approximate KL (k3)"), ("entropy", "entropy (nats)"))
"""What stability.png draws besides the clip fraction."""


def _stability(data: dict[Path, list[dict[str, float]]], out: Path) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for run, rows in data.items():
        t = [r["timesteps"] for r in rows]
        enters = learned_enters(run, rows)
        for ax, column in zip(axes, [c for c, _ in STABILITY] + ["clipfrac"], strict=True):
            ax.plot(t, [r.get(column, float("nan")) for r in rows], label=run.name)
            if enters is not None:
                ax.axvline(enters, color="#999999", linestyle="--", linewidth=0.8)
    for ax, title in zip(axes, [n for _, n in STABILITY] + ["clip fraction"], strict=True):
        ax.set(xlabel="timesteps", title=title)
    axes[0].legend(fontsize=7, title="dashed: R_learned enters", title_fontsize=7)
    save_figure(fig, out / "stability.png")


def _result(run: Path) -> dict[str, Any]:
    path = run / "result.json"
    try:
        result: dict[str, Any] = json.loads(path.read_text("utf-8"))
        result["action_distribution"]["train"].items()
    except (OSError, ValueError, KeyError, TypeError, AttributeError, RecursionError) as exc:
        raise DataError(path, 1, f"unreadable result ({exc})", "a finished run folder") from None
    return result


def _draw(data: dict[Path, list[dict[str, float]]], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = list(data)
    fig, (acc, div) = plt.subplots(1, 2, figsize=(11, 4))
    for run, rows in data.items():
        t = [r["timesteps"] for r in rows]
        enters = learned_enters(run, rows)
        if enters is not None:
            acc.axvline(enters, color="#999999", linestyle="--", linewidth=0.8)
            acc.annotate(f"{run.name}: R_learned enters", (enters, 0.03), fontsize=6, rotation=90)
        acc.plot(t, [r["test_accuracy"] for r in rows], label=f"{run.name} test")
        acc.plot(t, [r["train_accuracy"] for r in rows], linestyle=":", label=f"{run.name} train")
        div.plot(t, [r["true_reward"] for r in rows], label=f"{run.name} ground truth")
        if any(r["proxy_reward"] == r["proxy_reward"] for r in rows):
            div.plot(
                t, [r["proxy_reward"] for r in rows], linestyle="--", label=f"{run.name} proxy (RM)"
            )
    acc.set(xlabel="timesteps", ylabel="greedy accuracy", ylim=(0, 1.02), title="Training curves")
    div.set(xlabel="timesteps", ylabel="expected reward of the policy", title="Reward divergence")
    acc.legend(fontsize=7)
    div.legend(fontsize=7)
    save_figure(fig, out / "curves.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.8 / len(runs)
    for i, run in enumerate(runs):
        result = _result(run)
        counts: dict[str, int] = {}
        for split in ("train", "test"):
            for action, n in result["action_distribution"][split].items():
                counts[action] = counts.get(action, 0) + n
        names = list(counts)
        ax.bar(
            [j + i * width for j in range(len(names))], list(counts.values()), width, label=run.name
        )
    ax.set_xticks([j + width * (len(runs) - 1) / 2 for j in range(len(names))], names)
    ax.set(ylabel="greedy predictions (train + test)", title="Predicted action distribution")
    ax.legend(fontsize=7)
    save_figure(fig, out / "actions.png")
