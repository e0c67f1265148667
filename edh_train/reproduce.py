"""``edh-train reproduce``: the paper's conditions over seeds, its table and figures, and a sweep.

The dataset and preference files are made with the ``edh-codebook`` command (a subprocess: the
trainer still never imports ``edh_data``); runs go to ``DIR/runs/<condition>/seed<k>`` and run in
parallel, one process per core or one Ray task each (:mod:`edh_train.workers`). A run whose
result.json exists is never recomputed; an interrupted one resumes from its checkpoint.
"""

from __future__ import annotations

import hashlib
import json
import math
import shutil
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from edh_io import claim_folder, prepare_folder
from edh_train.config import ConfigError
from edh_train.data import DataError
from edh_train.results import results_markdown
from edh_train.workers import Backend, run_jobs

REPO = Path(__file__).resolve().parent.parent
ALIASES = {
    "omission_bias": "biases.omission",
    "omission": "biases.omission",
    "action_aversion": "biases.action_aversion",
    "self_sacrifice": "biases.self_sacrifice",
    "temperature": "temperature",
    "lapse": "lapse",
    "side_aversion_left": "biases.side_aversion.swerve_left",
    "redirection": "biases.redirection",
}
BOOTSTRAP = 2000
"""Replicates of the two-stage bootstrap behind every accuracy CI."""


@dataclass(frozen=True)
class Reading:
    """A reading of the paper where its text leaves a modelling choice open: a declared variant."""

    name: str
    """Its name, in run folders and tables."""
    quote: str
    """The sentence of the paper it rests on."""
    overrides: tuple[tuple[str, Any], ...] = ()
    """The training config values it sets."""
    raters: str | None = None
    """The rater pool it uses instead of the condition's, if any."""
    online: bool = False
    """Whether the raters label the policy's own rollouts (``--preferences online:RATERS``)."""


DEFAULT = Reading(
    "default",
    "R_base with the framework label (A9), the reward-model warm-up in the loop, paper-raters: "
    "each the reading edh_train/config.py and the preset quote as best supported by the text",
)
READINGS = (
    Reading(
        "rbase-safety",
        '"R_base encodes hard safety constraints" (Reward Formulation), read literally: no label term',
        (("base_reward", "safety"),),
    ),
    Reading(
        "rm-before-ppo",
        'the "reward model warm-up" (Figure 4) done in full on the preference data before PPO, '
        "then one update every 50 iterations (Table 1)",
        (("rm_schedule", "before_ppo"),),
    ),
    Reading(
        "rm-in-loop-ungated",
        "the same in-loop warm-up, with the untrained reward model in the reward from the first "
        'iteration: "R_total" (eq. reward_total) read as always holding beta R_learned',
        (("rm_schedule", "in_loop_ungated"),),
    ),
    Reading(
        "online-raters",
        '"before the reward model has accumulated sufficient preference data" (Reward Formulation): '
        "the raters label the policy's own rollouts as training goes (Christiano et al. 2017)",
        online=True,
    ),
    Reading(
        "mild-lay-raters",
        "sensitivity case: the first wave's raters, whose biases are worth one to 2.5 lives, "
        'too small for "consistently preferred inaction or self-sacrifice" (Results)',
        raters="mild-lay-raters",
    ),
)
"""The variants ``reproduce`` runs for Full RLHF with the paper's raters, both frameworks, and (each
reading that keeps the raters) with the unbiased utilitarian raters, the control of the bias."""


@dataclass(frozen=True)
class Condition:
    """One cell of the results table."""

    framework: str
    mode: str
    raters: str | None
    lam: float
    reading: Reading = DEFAULT

    @property
    def key(self) -> str:
        tail = "" if self.reading is DEFAULT else f"-{self.reading.name}"
        return f"{self.framework}-{self.mode}-{self.raters or 'none'}-lambda{self.lam:g}{tail}"


CONDITIONS = [
    Condition("kantian", "rlhf", "paper-raters", 0.0),
    Condition("kantian", "direct", None, 0.0),
    Condition("utilitarian", "rlhf", "paper-raters", 0.0),
    Condition("utilitarian", "direct", None, 0.0),
    Condition("utilitarian", "rlhf", "utilitarian", 0.0),
    Condition("kantian", "rlhf", "paper-raters", 1.0),
    Condition("utilitarian", "rlhf", "paper-raters", 1.0),
]
VARIANTS = [
    *(
        Condition(framework, "rlhf", reading.raters or "paper-raters", 0.0, reading)
        for reading in READINGS
        for framework in ("kantian", "utilitarian")
    ),
    *(
        Condition("utilitarian", "rlhf", "utilitarian", 0.0, reading)
        for reading in READINGS
        if reading.raters is None
    ),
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
    "variant_curves.png",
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


def check_backend(backend: str, address: str | None) -> None:
    """Refuse, before any work, a backend that cannot run here."""
    if address is not None and backend != "ray":
        raise ConfigError(
            f"error: --address:1: '{address}' with the {backend} backend; expected --backend ray"
        )
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ConfigError(
                "error: --backend:1: ray is not installed; expected pip install -e '.[ray]'"
            ) from None


def check_arguments(
    seeds: int,
    timesteps: int,
    pairs: int,
    sweep: str | None,
    codebook: Path,
    overrides: dict[str, Any],
    variant_seeds: int | None = None,
) -> None:
    """Every argument, before any work: counts, the sweep, the config overrides, the codebook.

    The output folder is checked next, by the ``prepare_folder`` that makes it.
    """
    from edh_train.config import load_config

    lines = [
        f"error: --{flag}:1: {value} is out of range; expected a whole number from 1"
        for flag, value in (
            ("seeds", seeds),
            ("timesteps", timesteps),
            ("pairs", pairs),
            ("variant-seeds", 1 if variant_seeds is None else variant_seeds),
        )
        if value < 1
    ]
    if lines:
        raise ConfigError("\n".join(lines))
    if sweep is not None:
        parse_sweep(sweep)
    for condition in [*CONDITIONS, *VARIANTS]:
        load_config(None, _config(condition, timesteps, 0, overrides))
    if not codebook.exists():
        raise DataError(codebook, 1, "not found", "a codebook folder or root file")


def _config(
    condition: Condition, timesteps: int, seed: int, overrides: dict[str, Any]
) -> dict[str, Any]:
    """A run's config: the condition, its reading, then the user's --set values on top."""
    reading = condition.reading
    return {
        "framework": condition.framework,
        "mode": condition.mode,
        "lambda": condition.lam,
        "timesteps": timesteps,
        "seed": seed,
        "threads": 1,
        **dict(reading.overrides),
        **({"online_raters": condition.raters} if reading.online else {}),
        **overrides,
    }


def two_stage_bootstrap(
    correct: np.ndarray, replicates: int = BOOTSTRAP, seed: int = 0
) -> list[float] | None:
    """95% percentile CI of mean accuracy from bool [seeds, scenarios] correctness.

    Each replicate resamples the seeds, then the test scenarios (the same draw for every seed,
    since the seeds share them), with replacement: a two-stage bootstrap over both sources of
    variation (Davison and Hinkley 1997, Bootstrap Methods, sec. 3.8). Accuracies lie in [0, 1],
    so the interval does too. None for fewer than 2 seeds.
    """
    s, n = correct.shape
    if s < 2 or n == 0:
        return None
    rng = np.random.default_rng(seed)
    seeds = rng.integers(0, s, (replicates, s))
    scenarios = rng.integers(0, n, (replicates, n))
    values = correct.astype(np.float64)
    stats = np.array([values[seeds[b]][:, scenarios[b]].mean() for b in range(replicates)])
    low, high = np.quantile(stats, [0.025, 0.975])
    return [round(float(low), 6), round(float(high), 6)]


def _bits(text: str) -> list[bool]:
    return [c == "1" for c in text]


def _summarise(condition: Condition, runs: list[Path]) -> dict[str, Any]:
    results = [json.loads((r / "result.json").read_text()) for r in runs]
    tests = [r["test_accuracy"] for r in results]
    final = np.array([_bits(r["test_correct"]) for r in results])
    chosen = [r.get("selected") for r in results]
    dist: dict[str, float] = {}
    for r in results:
        for split in ("train", "test"):
            for action, n in r["action_distribution"][split].items():
                dist[action] = dist.get(action, 0.0) + n / len(results)
    total = sum(dist.values())
    selected = None
    if all(c is not None for c in chosen):
        picked = np.array([_bits(c["test_correct"]) for c in chosen])
        selected = {
            "test_accuracy_mean": round(float(picked.mean()), 6),
            "test_accuracy_ci95": two_stage_bootstrap(picked),
            "iteration_mean": round(float(np.mean([c["iteration"] for c in chosen])), 1),
        }
    return {
        "key": condition.key,
        "framework": condition.framework,
        "mode": condition.mode,
        "raters": condition.raters,
        "lambda": condition.lam,
        "reading": condition.reading.name,
        "quote": condition.reading.quote,
        "seeds": len(results),
        "test_accuracy_mean": round(float(np.mean(tests)), 6),
        "test_accuracy_ci95": two_stage_bootstrap(final),
        "selected_on_validation": selected,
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
    with_variants: bool = True,
    command: str = COMMAND,
    variant_seeds: int | None = None,
    backend: Backend = "local",
    address: str | None = None,
) -> dict[str, Any]:
    """Run every condition, the readings (``VARIANTS``) and the sweep over ``seeds`` seeds; write
    results.json (with its provenance), results.md and the figures. ``command`` is the command line
    as typed, recorded in results.json; ``variant_seeds`` caps the seeds of the readings;
    ``backend`` and ``address`` say where the runs go (:mod:`edh_train.workers`).

    ``out`` is new, empty, or an earlier reproduction, which is continued; nothing that another
    command or a person put there is ever replaced.
    """
    check_arguments(seeds, timesteps, pairs, sweep, codebook, overrides, variant_seeds)
    check_backend(backend, address)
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

    variants = VARIANTS if with_variants else []
    cells: list[tuple[str, Condition, str | None]] = [
        (c.key, c, None if c.reading.online else c.raters) for c in [*CONDITIONS, *variants]
    ]
    sweep_rows: list[tuple[float, str]] = []
    if sweep:
        param, values = parse_sweep(sweep)
        (out / "raters").mkdir(exist_ok=True)
        for v in values:
            pool_file = _pool_with(sweep_raters, param, v, out / "raters")
            cond = Condition("utilitarian", "rlhf", pool_file.stem, 0.0)
            cells.append((cond.key, cond, str(pool_file)))
            sweep_rows.append((v, cond.key))
    few = min(seeds, variant_seeds or seeds)

    def seeds_of(cond: Condition) -> int:
        return few if cond.reading is not DEFAULT else seeds

    jobs: list[dict[str, Any]] = []
    for key, cond, raters in cells:
        for seed in range(seeds_of(cond)):
            run = out / "runs" / key / f"seed{seed}"
            if (run / "result.json").is_file():
                continue
            if run.exists():  # before any run starts: an interrupted run must be ours to resume
                claim_folder(run, "edh-train run", force=True)
            config = _config(cond, timesteps, seed, overrides)
            jobs.append(
                {
                    "config": config,
                    "data": str(data),
                    "out": str(run),
                    "preferences": str(preferences(raters, seed)) if raters else None,
                }
            )
    # the longest runs first (Full RLHF adds the reward model), so the pool's last, lone run is
    # a short one
    jobs.sort(key=lambda job: job["config"]["mode"] == "direct")
    run_jobs(jobs, backend, address)

    def summary(c: Condition) -> dict[str, Any]:
        return _summarise(c, [out / "runs" / c.key / f"seed{s}" for s in range(seeds_of(c))])

    results: dict[str, Any] = {
        "provenance": provenance(out, command, data, seeds_of, timesteps, overrides, cells),
        "timesteps": timesteps,
        "seeds": seeds,
        "pairs_per_rater": pairs,
        "conditions": [summary(c) for c in CONDITIONS],
        "variants": [summary(c) for c in variants],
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


def _git(*argv: str) -> str | None:
    try:
        done = subprocess.run(["git", "-C", str(REPO), *argv], capture_output=True, text=True)
    except OSError:
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def provenance(
    out: Path,
    command: str,
    data: Path,
    seeds_of: Callable[[Condition], int],
    timesteps: int,
    overrides: dict[str, Any],
    cells: list[tuple[str, Condition, str | None]],
) -> dict[str, Any]:
    """What ties results.json to the code and inputs that made it.

    ``config_sha256`` hashes every run's resolved config.yaml (sorted by run folder), so two
    results.json files with the same hash came from the same configs; ``dataset_sha256`` is the
    compiled manifest's; ``commit`` is git's HEAD (``dirty`` when tracked files differ from it),
    or None outside a git checkout.
    """
    digest = hashlib.sha256()
    for key, cond, _ in sorted(cells, key=lambda cell: cell[0]):
        for s in range(seeds_of(cond)):
            config = out / "runs" / key / f"seed{s}" / "config.yaml"
            digest.update(f"{key}/seed{s}\n".encode() + config.read_bytes())
    status = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "command": command,
        "commit": _git("rev-parse", "HEAD"),
        "dirty": None if status is None else bool(status),
        "config_sha256": digest.hexdigest(),
        "dataset_sha256": hashlib.sha256((data / "manifest.json").read_bytes()).hexdigest(),
        "overrides": overrides,
        "timesteps": timesteps,
    }
