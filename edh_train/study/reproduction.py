"""``edh-train reproduce``: the study (:mod:`edh_train.study.design`) over seeds, its table and figures.

The dataset and preference files are made with the ``edh-codebook`` command (a subprocess: the
trainer still never imports ``edh_data``); runs go to ``DIR/runs/<condition>/seed<k>`` and run in
parallel, one process per core or one Ray task each (:mod:`edh_train.runs.workers`). A run whose
result.json exists is never recomputed; an interrupted one resumes from its checkpoint. What it
checks before any work is :mod:`edh_train.study.preflight`'s.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from edh_io import claim_folder, prepare_folder
from edh_train.inputs.config import ConfigError
from edh_train.study.design import (
    CONDITIONS,
    DEFAULT,
    VARIANTS,
    Condition,
    parse_sweep,
    pool_with,
    run_config,
)
from edh_train.study.preflight import (
    check_arguments,
    check_backend,
    check_dataset_codebook,
    check_sweep_raters,
    differences,
)
from edh_train.study.provenance import provenance
from edh_train.study.results import results_markdown, summarise
from edh_train.study.statistics import paired_comparison, test_matrix

if TYPE_CHECKING:
    from edh_train.runs.workers import Backend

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
    allow_mixed_code: bool = False,
) -> dict[str, Any]:
    """Run every condition, the readings (``VARIANTS``) and the sweep over ``seeds`` seeds; write
    results.json (with its provenance), results.md and the figures. ``command`` is the command line
    as typed, recorded in results.json; ``variant_seeds`` caps the seeds of the readings;
    ``backend`` and ``address`` say where the runs go (:mod:`edh_train.runs.workers`).

    ``out`` is new, empty, or an earlier reproduction, which is continued; nothing that another
    command or a person put there is ever replaced.
    """
    from edh_train.runs.workers import run_jobs  # the runs import torch; the tables do not

    check_arguments(seeds, timesteps, pairs, sweep, codebook, overrides, variant_seeds)
    check_backend(backend, address)
    check_sweep_raters(sweep, sweep_raters)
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
            pool_file = pool_with(sweep_raters, param, v, out / "raters")
            cond = Condition("utilitarian", "rlhf", pool_file.stem, 0.0)
            cells.append((cond.key, cond, str(pool_file)))
            sweep_rows.append((v, cond.key))
    few = min(seeds, variant_seeds or seeds)
    swept = {key for _, key in sweep_rows}

    def seeds_of(cond: Condition) -> int:
        return few if cond.reading is not DEFAULT or cond.key in swept else seeds

    check_dataset_codebook(data, codebook)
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
            config = run_config(cond, timesteps, seed, overrides)
            jobs.append(
                {
                    "config": config,
                    "data": str(data),
                    "out": str(run),
                    "preferences": str(preferences(raters, seed)) if raters else None,
                }
            )
    if jobs and not allow_mixed_code:  # before any new work: the finished runs' code is this code
        from edh_train.runs.provenance import code_commit

        now = code_commit()
        for key, cond, _ in cells:
            for seed in range(seeds_of(cond)):
                done = out / "runs" / key / f"seed{seed}" / "result.json"
                had = json.loads(done.read_text()).get("code") if done.is_file() else now
                if had != now:
                    raise ConfigError(
                        f"error: {done}:1: trained by code {had}, while this is {now}; expected "
                        "one version of the code per table: a new --out, or --allow-mixed-code"
                    )
    # the longest runs first (Full RLHF adds the reward model), so the pool's last, lone run is
    # a short one
    jobs.sort(key=lambda job: job["config"]["mode"] == "direct")
    run_jobs(jobs, backend, address)

    def runs_of(c: Condition) -> list[Path]:
        return [out / "runs" / c.key / f"seed{s}" for s in range(seeds_of(c))]

    direct = {c.framework: test_matrix(runs_of(c)) for c in CONDITIONS if c.mode == "direct"}

    def summary(c: Condition) -> dict[str, Any]:
        entry = summarise(c, runs_of(c))
        if c.mode == "rlhf" and c.framework in direct:  # the same seeds and test scenarios
            entry["vs_direct"] = paired_comparison(test_matrix(runs_of(c)), direct[c.framework])
        return entry

    results: dict[str, Any] = {
        "provenance": provenance(out, command, data, seeds_of, timesteps, overrides, cells),
        "timesteps": timesteps,
        "seeds": seeds,
        "pairs_per_rater": pairs,
        "conditions": [summary(c) for c in CONDITIONS],
        "variants": [summary(c) for c in variants],
    }
    codes = sorted(
        {
            f"{run['code']['commit']}{' (dirty)' if run['code']['dirty'] else ''}"
            for entry in [*results["conditions"], *results["variants"]]
            for run in entry["runs"]
            if run.get("code")
        }
    )
    results["provenance"]["run_commits"] = codes
    if len(codes) > 1 and not allow_mixed_code:
        raise ConfigError(
            f"error: {out / 'runs'}:1: runs trained by {len(codes)} versions of the code "
            f"({', '.join(c[:12] for c in codes)}); expected one version per table: a new --out, "
            "or --allow-mixed-code to tabulate them anyway"
        )
    if sweep_rows:
        from edh_train.inputs.dataset import load_dataset
        from edh_train.learn.online import best_action_accuracy

        sweep_data = load_dataset(data, "utilitarian")
        param = sweep.partition("=")[0] if sweep else ""
        results["sweep"] = {
            "parameter": param,
            "raters": sweep_raters,
            "rows": [
                {
                    "value": v,
                    "raters_best_accuracy": best_action_accuracy(raters, sweep_data),
                    **summary(cond),
                }
                for v, key in sweep_rows
                for k, cond, raters in cells
                if k == key and raters is not None
            ],
        }
    (out / "results.json").write_text(json.dumps(results, indent=2, sort_keys=True) + "\n")
    (out / "results.md").write_text(results_markdown(results))
    from edh_train.study.figures import draw_reproduction

    draw_reproduction(out, results, seeds)
    return results
