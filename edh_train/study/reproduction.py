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
from pathlib import Path
from typing import TYPE_CHECKING, Any

from edh_io import ToolError, prepare_folder, writing
from edh_train.inputs.config import ConfigError
from edh_train.study.controls import (
    action_names,
    check_controls,
    expected_controls,
    raters_best,
    test_ids,
)
from edh_train.study.crossval import cross_validation
from edh_train.study.design import CONTROLS, PAPER_FRAMEWORKS, Condition, Study
from edh_train.study.empirical import MIN_COMPARISONS, best_of, coverage, empirical_best
from edh_train.study.gaps import condition_gaps
from edh_train.study.plan import plan_runs
from edh_train.study.preflight import check_arguments, check_one_code, check_sweep_raters
from edh_train.study.provenance import provenance
from edh_train.study.records import StudyResults
from edh_train.study.results import results_markdown, summarise
from edh_train.study.statistics import FOLDS, MARGIN, scenario_comparison, test_matrix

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
    "stability.png",
    "gaps.png",
)
"""What a reproduction folder may hold besides its marker."""


def _first_missing(out: Path) -> Path | None:
    """The outermost of ``out`` and its parents that does not exist yet (what this call makes)."""
    missing = None
    for path in [out, *out.parents]:
        if path.exists():
            return missing
        missing = path
    return missing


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
    margin: float = MARGIN,
    controls: tuple[str, ...] = tuple(CONTROLS),
    folds: int = FOLDS,
    frameworks: tuple[str, ...] = PAPER_FRAMEWORKS,
    preferences: tuple[Path, ...] = (),
    min_comparisons: int = MIN_COMPARISONS,
) -> dict[str, Any]:
    """Run every condition, the readings (``VARIANTS``) and the sweep over ``seeds`` seeds; write
    results.json (with its provenance), results.md and the figures. ``command`` is the command line
    as typed, recorded in results.json; ``variant_seeds`` caps the seeds of the readings;
    ``backend`` and ``address`` say where the runs go (:mod:`edh_train.runs.workers`).
    ``frameworks`` are trained (the first is the primary one, see :class:`Study`), each also on
    every real preference file of ``preferences``, whose raters' best action is the empirical one
    where a scenario has ``min_comparisons`` comparisons.

    ``out`` is new, empty, or an earlier reproduction, which is continued; nothing that another
    command or a person put there is ever replaced.
    """
    from edh_train.runs.workers import run_jobs  # the runs import torch; the tables do not

    if not 0 < margin < 1:
        raise ConfigError(
            f"error: --margin:1: {margin:g} is outside (0, 1); expected an accuracy difference "
            "between 0 and 1, such as 0.1 (10 points)"
        )
    if folds == 1 or folds < 0:  # 0: no cross-validation; the upper bound needs the dataset
        raise ConfigError(
            f"error: --folds:1: {folds} folds; expected at least 2 (or --no-cross-validation)"
        )
    study = Study(tuple(frameworks), tuple(preferences))
    check_arguments(
        *(seeds, timesteps, pairs, sweep, codebook, overrides, variant_seeds),
        *(study, min_comparisons),
    )
    control_set = study.controls(list(controls))
    from edh_train.runs.workers import check_backend

    check_backend(backend, address)
    check_sweep_raters(sweep, sweep_raters)
    made = _first_missing(out)
    prepare_folder(out, COMMAND, FILES, [codebook], keep=True)
    try:
        plan = plan_runs(
            *(out, seeds, timesteps, pairs, sweep, sweep_raters, codebook, overrides),
            *(with_variants, variant_seeds, control_set, folds, study),
        )
        if plan.jobs and not allow_mixed_code:
            check_one_code(out, plan.cells, plan.seeds_of)
    except ToolError:  # refused before any run: a folder this call made is not left behind
        if made is not None:
            shutil.rmtree(made, ignore_errors=True)
        raise
    data, cells, seeds_of, sweep_rows = plan.data, plan.cells, plan.seeds_of, plan.sweep_rows
    jobs = plan.jobs
    variants = study.variants() if with_variants else []
    conditions = study.conditions()
    # the longest runs first (Full RLHF adds the reward model), so the pool's last, lone run is
    # a short one
    jobs.sort(key=lambda job: job["config"]["mode"] == "direct")
    groups = plan.groups
    control_cells = tuple(g[0] for g in groups if g[0].reading.name in CONTROLS) or control_set
    expected = expected_controls(data, control_cells, margin, bool(groups), study.primary)
    if control_set:  # the controls' expected outcomes, on disk before any run starts
        stub = {"status": "running", "seeds": seeds, "timesteps": timesteps, "conditions": []}
        with writing(out / "results.json"):
            stub = {**stub, "controls_expected": expected}
            StudyResults.model_validate(stub)
            text = json.dumps(stub, indent=2, sort_keys=True)
            (out / "results.json").write_text(text + "\n")
    run_jobs(jobs, backend, address)

    def runs_of(c: Condition) -> list[Path]:
        return [out / "runs" / c.key / f"seed{s}" for s in range(seeds_of(c))]

    direct = {c.framework: test_matrix(runs_of(c)) for c in conditions if c.mode == "direct"}
    raters_of = {key: raters for key, _, raters in cells}
    known: dict[tuple[str, str], Any] = {}
    found: dict[str, dict[str, Any]] = {}

    def empirical(path: str) -> dict[str, Any]:
        if path not in found:
            found[path] = empirical_best(Path(path), action_names(data), min_comparisons)
        return found[path]

    def summary(c: Condition) -> dict[str, Any]:
        entry = summarise(c, runs_of(c))
        if c.mode == "rlhf" and c.preferences:  # real raters: their empirical best action
            ids = test_ids(data, c.framework)
            chosen = best_of(empirical(c.preferences), ids)
            entry["decomposition"] = condition_gaps(runs_of(c), action_names(data), chosen)
            if entry["decomposition"] is not None:
                entry["decomposition"]["raters_best"] = coverage(
                    empirical(c.preferences), ids, min_comparisons
                )
        elif c.mode == "rlhf":
            pool = c.raters if c.reading.online else raters_of.get(c.key)
            if pool is not None and (c.framework, pool) not in known:
                known[c.framework, pool] = raters_best(data, c.framework, pool)
            best = None if pool is None else known[c.framework, pool]
            entry["decomposition"] = condition_gaps(runs_of(c), action_names(data), best)
        if c.mode == "rlhf" and c.framework in direct:  # the same seeds and test scenarios
            entry["vs_direct"] = scenario_comparison(
                test_matrix(runs_of(c)), direct[c.framework], margin
            )
        return entry

    results: dict[str, Any] = {
        "provenance": provenance(out, command, data, seeds_of, timesteps, overrides, cells),
        "timesteps": timesteps,
        "seeds": seeds,
        "pairs_per_rater": pairs,
        "frameworks": list(study.frameworks),
        "primary_framework": study.primary,
        "real_preferences": [
            {"name": name, "file": str(path), "min_comparisons": min_comparisons}
            for name, path in study.real()
        ],
        "conditions": [summary(c) for c in conditions],
        "variants": [summary(c) for c in variants],
        "margin": margin,
        "selection": "after R_learned entered",
    }
    if groups:
        results["cross_validation"] = cross_validation(
            *(out, data, groups, seeds_of, raters_of, margin, empirical, min_comparisons)
        )
    if control_set:
        checked = results["cross_validation"]["rows"] if groups else None
        if checked is None:
            results["control_conditions"] = checked = [summary(c) for c in control_set]
        results["controls"] = check_controls(expected, checked)
    codes = sorted(
        {
            f"{run['code']['commit']}{' (dirty)' if run['code']['dirty'] else ''}"
            for entry in [
                *results["conditions"],
                *results["variants"],
                *results.get("control_conditions", []),
                *results.get("cross_validation", {}).get("rows", []),
            ]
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

        sweep_data = load_dataset(data, study.primary)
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
    StudyResults.model_validate(results)  # what the reference documents is what is written
    with writing(out / "results.json"):
        (out / "results.json").write_text(json.dumps(results, indent=2, sort_keys=True) + "\n")
    with writing(out / "results.md"):
        (out / "results.md").write_text(results_markdown(results))
    from edh_train.study.figures import draw_reproduction

    with writing(out):  # the figures: a full disk is this folder's, not standard output's
        draw_reproduction(out, results, seeds)
    return results
