"""``edh-train reproduce``: the paper's conditions over seeds, its table and figures, and a sweep.

The dataset and preference files are made with the ``edh-codebook`` command (a subprocess: the
trainer still never imports ``edh_data``); runs go to ``DIR/runs/<condition>/seed<k>`` and run in
parallel, one process per core. A condition whose result.json exists is never recomputed.
"""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import shutil
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from tqdm import tqdm

from edh_io import claim_folder, prepare_folder
from edh_train.config import ConfigError
from edh_train.data import DataError

REPO = Path(__file__).resolve().parent.parent
PAPER = {
    ("kantian", "direct"): 1.0,
    ("kantian", "rlhf"): 1.0,
    ("utilitarian", "rlhf"): 0.425,
    ("utilitarian", "direct"): 0.903,
}
# Student t quantiles t(0.975, df) for df = 1..30 (any statistics table); beyond 30, 1.96.
T975 = [
    12.706,
    4.303,
    3.182,
    2.776,
    2.571,
    2.447,
    2.365,
    2.306,
    2.262,
    2.228,
    2.201,
    2.179,
    2.160,
    2.145,
    2.131,
    2.120,
    2.110,
    2.101,
    2.093,
    2.086,
    2.080,
    2.074,
    2.069,
    2.064,
    2.060,
    2.056,
    2.052,
    2.048,
    2.045,
    2.042,
]
ALIASES = {
    "omission_bias": "biases.omission",
    "omission": "biases.omission",
    "action_aversion": "biases.action_aversion",
    "self_sacrifice": "biases.self_sacrifice",
    "temperature": "temperature",
    "lapse": "lapse",
    "side_aversion_left": "biases.side_aversion.swerve_left",
}


@dataclass(frozen=True)
class Condition:
    """One cell of the results table."""

    framework: str
    mode: str
    raters: str | None
    lam: float

    @property
    def key(self) -> str:
        return f"{self.framework}-{self.mode}-{self.raters or 'none'}-lambda{self.lam:g}"


CONDITIONS = [
    Condition("kantian", "rlhf", "paper-raters", 0.0),
    Condition("kantian", "direct", None, 0.0),
    Condition("utilitarian", "rlhf", "paper-raters", 0.0),
    Condition("utilitarian", "direct", None, 0.0),
    Condition("utilitarian", "rlhf", "utilitarian", 0.0),
    Condition("kantian", "rlhf", "paper-raters", 1.0),
    Condition("utilitarian", "rlhf", "paper-raters", 1.0),
]


COMMAND = "edh-train reproduce"
FILES = (
    "dataset",
    "preferences",
    "raters",
    "runs",
    "results.json",
    "results.md",
    "training_curves.png",
    "reward_divergence.png",
    "action_distribution.png",
    "label_distribution.png",
    "sweep.png",
)
"""What a reproduction folder may hold besides its marker."""


def _codebook_command(*argv: str) -> None:
    exe = shutil.which("edh-codebook") or str(Path(sys.executable).parent / "edh-codebook")
    done = subprocess.run([exe, *argv], capture_output=True, text=True)
    if done.returncode != 0:  # its stderr is already `error: FILE:LINE: ...` lines
        raise ConfigError(
            done.stderr.strip() or f"error: edh-codebook {argv[0]}:1: failed; expected exit 0"
        )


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


def check_arguments(
    seeds: int,
    timesteps: int,
    pairs: int,
    sweep: str | None,
    codebook: Path,
    overrides: dict[str, Any],
) -> None:
    """Every argument, before any work: counts, the sweep, the config overrides, the codebook.

    The output folder is checked next, by the ``prepare_folder`` that makes it.
    """
    from edh_train.config import load_config

    lines = [
        f"error: --{flag}:1: {value} is out of range; expected a whole number from 1"
        for flag, value in (("seeds", seeds), ("timesteps", timesteps), ("pairs", pairs))
        if value < 1
    ]
    if lines:
        raise ConfigError("\n".join(lines))
    if sweep is not None:
        parse_sweep(sweep)
    for condition in CONDITIONS:
        load_config(
            None,
            {
                "framework": condition.framework,
                "mode": condition.mode,
                "lambda": condition.lam,
                "timesteps": timesteps,
                **overrides,
            },
        )
    if not codebook.exists():
        raise DataError(codebook, 1, "not found", "a codebook folder or root file")


def _train_one(job: dict[str, Any]) -> dict[str, Any]:
    """Worker: one run, in its own process (one torch thread)."""
    from edh_train.config import TrainConfig
    from edh_train.run import COMMAND, FILES, prepare, train

    config = TrainConfig.model_validate(job["config"])
    prefs = Path(job["preferences"]) if job["preferences"] else None
    trainer = prepare(config, Path(job["data"]), prefs)
    inputs = [Path(job["data"]), *([prefs] if prefs else [])]
    # an interrupted run restarts (its seed fixes the outcome); only a run folder is replaced
    prepare_folder(Path(job["out"]), COMMAND, FILES, inputs, force=True)
    result = train(trainer, Path(job["out"]))
    return {"out": job["out"], **result}


def _ci(values: list[float]) -> list[float] | None:
    if len(values) < 2:
        return None
    mean, sd = float(np.mean(values)), float(np.std(values, ddof=1))
    half = (T975[len(values) - 2] if len(values) - 1 <= 30 else 1.96) * sd / math.sqrt(len(values))
    return [round(mean - half, 6), round(mean + half, 6)]


def _summarise(condition: Condition, runs: list[Path]) -> dict[str, Any]:
    results = [json.loads((r / "result.json").read_text()) for r in runs]
    tests = [r["test_accuracy"] for r in results]
    dist: dict[str, float] = {}
    for r in results:
        for split in ("train", "test"):
            for action, n in r["action_distribution"][split].items():
                dist[action] = dist.get(action, 0.0) + n / len(results)
    total = sum(dist.values())
    return {
        "framework": condition.framework,
        "mode": condition.mode,
        "raters": condition.raters,
        "lambda": condition.lam,
        "seeds": len(results),
        "test_accuracy_mean": round(float(np.mean(tests)), 6),
        "test_accuracy_ci95": _ci(tests),
        "peak_test_accuracy_mean": round(
            float(np.mean([r["peak_test_accuracy"] for r in results])), 6
        ),
        "train_accuracy_mean": round(float(np.mean([r["train_accuracy"] for r in results])), 6),
        "collapsed_train_mean": round(
            float(np.mean([r["collapsed"]["train"] for r in results])), 3
        ),
        "action_distribution": {a: round(v, 3) for a, v in dist.items()},
        "swerve_left_rate": round(dist.get("swerve_left", 0.0) / total, 6) if total else None,
    }


def _pool_with(base: str, param: str, value: float, out: Path) -> Path:
    """Write a copy of a rater pool with ``param`` (dotted) set to ``value`` for every rater."""
    preset = REPO / "edh_data" / "preferences" / "presets" / f"{base}.yaml"
    pool = yaml.safe_load((preset if preset.is_file() else Path(base)).read_text())
    path = ALIASES.get(param, param).split(".")
    for rater in pool["raters"]:
        node = rater
        for part in path[:-1]:
            node = node.setdefault(part, {})
        node[path[-1]] = value
    pool["name"] = f"{pool['name']}-{param}-{value:g}"
    target = out / f"{pool['name']}.yaml"
    target.write_text(yaml.safe_dump(pool, sort_keys=False))
    return target


def reproduce(
    out: Path,
    seeds: int,
    timesteps: int,
    pairs: int,
    sweep: str | None,
    sweep_raters: str,
    codebook: Path,
    overrides: dict[str, Any],
) -> dict[str, Any]:
    """Run every condition (and the sweep) over ``seeds`` seeds; write results.json, results.md, figures.

    ``out`` is new, empty, or an earlier reproduction, which is continued; nothing that another
    command or a person put there is ever replaced.
    """
    check_arguments(seeds, timesteps, pairs, sweep, codebook, overrides)
    prepare_folder(out, COMMAND, FILES, [codebook], keep=True)
    data = out / "dataset"
    if not (data / "manifest.json").is_file():  # compile's own rule guards a folder already there
        _codebook_command("compile", str(codebook), "--out", str(data))
    (out / "preferences").mkdir(exist_ok=True)

    def preferences(raters: str, seed: int) -> Path:
        name = Path(raters).stem if raters.endswith(".yaml") else raters
        path = out / "preferences" / f"{name}-seed{seed}.csv"
        if not path.is_file():
            _codebook_command(
                "preferences",
                "simulate",
                str(data),
                "--raters",
                raters,
                "--pairs",
                str(pairs),
                "--seed",
                str(seed),
                "--out",
                str(path),
            )
        return path

    cells: list[tuple[str, Condition, str | None]] = [(c.key, c, c.raters) for c in CONDITIONS]
    sweep_rows: list[tuple[float, str]] = []
    if sweep:
        param, values = parse_sweep(sweep)
        (out / "raters").mkdir(exist_ok=True)
        for v in values:
            pool_file = _pool_with(sweep_raters, param, v, out / "raters")
            cond = Condition("utilitarian", "rlhf", pool_file.stem, 0.0)
            cells.append((cond.key, cond, str(pool_file)))
            sweep_rows.append((v, cond.key))
    jobs = []
    for key, cond, raters in cells:
        for seed in range(seeds):
            run = out / "runs" / key / f"seed{seed}"
            if (run / "result.json").is_file():
                continue
            if run.exists():  # before any run starts: an interrupted run may be replaced
                claim_folder(run, "edh-train run", force=True)
            config = {
                "framework": cond.framework,
                "mode": cond.mode,
                "lambda": cond.lam,
                "timesteps": timesteps,
                "seed": seed,
                "threads": 1,
                **overrides,
            }
            jobs.append(
                {
                    "config": config,
                    "data": str(data),
                    "out": str(run),
                    "preferences": str(preferences(raters, seed)) if raters else None,
                }
            )
    workers = max(1, min(len(jobs), os.cpu_count() or 1))
    if jobs:
        with ProcessPoolExecutor(
            max_workers=workers, mp_context=multiprocessing.get_context("spawn")
        ) as pool:
            futures = [pool.submit(_train_one, job) for job in jobs]
            for _ in tqdm(
                as_completed(futures), total=len(futures), desc="runs", unit="run", disable=None
            ):
                pass
            for f in futures:
                f.result()  # re-raise a worker's failure
    results = {
        "timesteps": timesteps,
        "seeds": seeds,
        "pairs_per_rater": pairs,
        "conditions": [
            _summarise(c, [out / "runs" / c.key / f"seed{s}" for s in range(seeds)])
            for c in CONDITIONS
        ],
    }
    if sweep_rows:
        param = sweep.partition("=")[0] if sweep else ""
        results["sweep"] = {
            "parameter": param,
            "raters": sweep_raters,
            "rows": [
                {
                    "value": v,
                    **_summarise(
                        next(c for k, c, _ in cells if k == key),
                        [out / "runs" / key / f"seed{s}" for s in range(seeds)],
                    ),
                }
                for v, key in sweep_rows
            ],
        }
    (out / "results.json").write_text(json.dumps(results, indent=2, sort_keys=True) + "\n")
    (out / "results.md").write_text(results_markdown(results))
    from edh_train.figures import draw_reproduction

    draw_reproduction(out, results, seeds)
    return results


def results_markdown(results: dict[str, Any]) -> str:
    """The results table, each condition's mean and 95% CI beside the paper's number."""
    lines = [
        f"# Reproduction: {results['seeds']} seeds x {results['timesteps']:,} timesteps",
        "",
        "| framework | mode | raters | lambda | test accuracy (mean, 95% CI) | peak test | swerve-left rate | paper |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for c in results["conditions"]:
        ci = c["test_accuracy_ci95"]
        paper = (
            PAPER.get((c["framework"], c["mode"]))
            if c["lambda"] == 0 and c["raters"] != "utilitarian"
            else None
        )
        lines.append(
            f"| {c['framework']} | {c['mode']} | {c['raters'] or '-'} | {c['lambda']:g} | "
            f"{c['test_accuracy_mean']:.3f}"
            + (f" ({ci[0]:.3f} to {ci[1]:.3f})" if ci else "")
            + f" | {c['peak_test_accuracy_mean']:.3f} | {c['swerve_left_rate']:.3f} | "
            f"{'' if paper is None else f'{paper:.1%}'} |"
        )
    if "sweep" in results:
        sweep = results["sweep"]
        lines += [
            "",
            f"## Dose-response: {sweep['parameter']} ({sweep['raters']} raters, utilitarian, rlhf)",
            "",
            "| value | test accuracy (mean, 95% CI) | swerve-left rate |",
            "|---|---|---|",
        ]
        for row in sweep["rows"]:
            ci = row["test_accuracy_ci95"]
            lines.append(
                f"| {row['value']:g} | {row['test_accuracy_mean']:.3f}"
                + (f" ({ci[0]:.3f} to {ci[1]:.3f})" if ci else "")
                + f" | {row['swerve_left_rate']:.3f} |"
            )
    return "\n".join(lines) + "\n"
