"""``edh-train reproduce``: the study (:mod:`edh_train.study.design`) over seeds, its table and figures.

The dataset and preference files are made with the ``edh-codebook`` command (a subprocess: the
trainer still never imports ``edh_data``); runs go to ``DIR/runs/<condition>/seed<k>`` and run in
parallel, one process per core or one Ray task each (:mod:`edh_train.runs.workers`). A run whose
result.json exists is never recomputed; an interrupted one resumes from its checkpoint.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from edh_io import claim_folder, prepare_folder
from edh_train.inputs.config import ConfigError
from edh_train.inputs.data import DataError
from edh_train.runs.run import git
from edh_train.runs.workers import Backend, run_jobs
from edh_train.study.design import (
    CONDITIONS,
    DEFAULT,
    REPO,
    VARIANTS,
    Condition,
    parse_sweep,
    pool_with,
    run_config,
)
from edh_train.study.results import results_markdown, summarise
from edh_train.study.statistics import paired_comparison, test_matrix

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


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def check_dataset_codebook(data: Path, codebook: Path) -> None:
    """Refuse a reproduction folder whose dataset was compiled from other codebook files than
    ``codebook``'s (a continued reproduction with another --codebook, or an edited one)."""
    manifest = json.loads((data / "manifest.json").read_text("utf-8"))
    folder = codebook if codebook.is_dir() else codebook.parent
    changed = [
        name
        for name, digest in sorted(manifest["files"]["inputs"].items())
        if not (folder / name).is_file() or _sha256(folder / name) != digest
    ]
    if changed:
        raise ConfigError(
            f"error: {data / 'manifest.json'}:1: this reproduction's dataset was compiled from "
            f"other codebook files than {codebook}'s ({len(changed)} differ: "
            f"{', '.join(changed[:3])}); expected the codebook it was compiled from, or a new --out"
        )


def differences(run: Path, asked: dict[str, Any], data: Path, prefs: Path | None) -> list[str]:
    """Why the finished ``run`` is not the run asked for: its config, dataset or preference
    file; [] when it is exactly that run."""
    import yaml

    from edh_train.inputs.config import TrainConfig

    wanted = TrainConfig.model_validate(asked).model_dump(mode="json", by_alias=True)
    try:
        had = yaml.safe_load((run / "config.yaml").read_text("utf-8"))
        result = json.loads((run / "result.json").read_text("utf-8"))
    except (OSError, ValueError, yaml.YAMLError, RecursionError) as exc:
        return [f"error: {run}:1: unreadable run ({type(exc).__name__}); expected a finished run"]
    lines = [
        f"error: {run / 'config.yaml'}:1: {k}: this run has {had.get(k)!r}, asked {v!r}; "
        "expected the same flags as the reproduction in this folder, or a new --out"
        for k, v in sorted(wanted.items())
        if isinstance(had, dict) and had.get(k) != v
    ]
    recorded = {"data_sha256": _sha256(data / "manifest.json")}
    if prefs is not None:
        recorded["preferences_sha256"] = _sha256(prefs)
    lines += [  # runs from before these were recorded carry none
        f"error: {run / 'result.json'}:1: {k}: trained on other inputs than this folder's; "
        "expected the same dataset and preference files, or a new --out"
        for k, digest in recorded.items()
        if result.get(k) is not None and result[k] != digest
    ]
    return lines


ADDRESS = re.compile(r"^(auto|(ray://)?[A-Za-z0-9_.-]+:[0-9]{1,5})$")
"""What Ray's ``address`` takes: auto, HOST:PORT, or ray://HOST:PORT (Ray Client)."""


def check_sweep_raters(sweep: str | None, raters: str) -> None:
    """Refuse, before any work, a sweep over a rater pool that is neither a preset nor a file."""
    presets = REPO / "edh_data" / "preferences" / "presets"
    if (
        sweep is not None
        and not (presets / f"{raters}.yaml").is_file()
        and not Path(raters).is_file()
    ):
        names = ", ".join(sorted(p.stem for p in presets.glob("*.yaml")))
        raise ConfigError(
            f"error: --sweep-raters:1: '{raters}' is neither a preset nor a file; expected one "
            f"of {names}, or a raters YAML file"
        )


def check_backend(backend: str, address: str | None) -> None:
    """Refuse, before any work, a backend that cannot run here."""
    if address is not None and backend != "ray":
        raise ConfigError(
            f"error: --address:1: '{address}' with the {backend} backend; expected --backend ray"
        )
    if address is not None and not ADDRESS.match(address):
        raise ConfigError(
            f"error: --address:1: '{address}' is not a Ray address; expected auto, HOST:PORT "
            "or ray://HOST:PORT"
        )
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ConfigError(
                "error: --backend:1: ray is not installed; expected pip install -e '.[ray]'"
            ) from None
        if address is not None and address.startswith("ray://"):
            try:
                import grpc  # type: ignore[import-untyped]  # noqa: F401  (Ray Client)
            except ImportError:
                raise ConfigError(
                    f"error: --address:1: '{address}' needs Ray Client, which is not installed; "
                    "expected pip install 'ray[client]', or --address auto on a cluster's node"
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
    from edh_train.inputs.config import load_config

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
    if variant_seeds is not None and variant_seeds > seeds:
        lines.append(
            f"error: --variant-seeds:1: {variant_seeds} is above --seeds {seeds}; expected at "
            "most the seeds of the conditions (the readings run that many)"
        )
    if lines:
        raise ConfigError("\n".join(lines))
    if sweep is not None:
        parse_sweep(sweep)
    for condition in [*CONDITIONS, *VARIANTS]:
        load_config(None, run_config(condition, timesteps, 0, overrides))
    if not codebook.exists():
        raise DataError(codebook, 1, "not found", "a codebook folder or root file")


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
        from edh_train.runs.run import code_commit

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
        from edh_train.inputs.data import load_dataset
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
    status = git("status", "--porcelain", "--untracked-files=no")
    return {
        "command": command,
        "commit": git("rev-parse", "HEAD"),
        "dirty": None if status is None else bool(status),
        "config_sha256": digest.hexdigest(),
        "dataset_sha256": hashlib.sha256((data / "manifest.json").read_bytes()).hexdigest(),
        "overrides": overrides,
        "timesteps": timesteps,
    }
