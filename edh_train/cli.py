"""``edh-train``: run, resume, evaluate and plot PPO runs on compiled datasets."""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from edh_train.config import ConfigError, TrainConfig, load_config
from edh_train.data import DataError


def _overrides(pairs: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep:
            raise ConfigError(
                f"error: --set:1: '{pair}' is not key=value; expected for example minibatch=64"
            )
        out[key] = yaml.safe_load(value)
    return out


def _run(args: argparse.Namespace) -> int:
    from edh_train.run import prepare, read_checkpoint, restore, train

    if args.resume is not None:
        state = read_checkpoint(args.resume)
        overrides = {"timesteps": args.timesteps, "threads": args.threads}
        config = TrainConfig.model_validate(
            {**state["config"], **{k: v for k, v in overrides.items() if v is not None}}
        )
        trainer = prepare(
            config, Path(args.data or state["data"]), _preferences_of(args.resume, args.preferences)
        )
        restore(trainer, state)
        out = args.resume
    else:
        for flag in ("data", "out"):
            if getattr(args, flag) is None:
                raise DataError(
                    f"--{flag}",
                    1,
                    f"--{flag} is required for a new run",
                    f"--{flag} PATH (or --resume RUN)",
                )
        if args.out.exists() and not args.force:
            raise DataError(
                args.out,
                1,
                "the run folder already exists",
                "a new folder, --force, or --resume RUN",
            )
        if args.preferences is not None and str(args.preferences).startswith("online:"):
            args.set.append(f"online_raters={str(args.preferences).removeprefix('online:')}")
            args.preferences = None
        given = {
            "framework": args.framework,
            "mode": args.mode,
            "timesteps": args.timesteps,
            "seed": args.seed,
            "device": args.device,
            "threads": args.threads,
            **_overrides(args.set),
        }
        config = load_config(args.config, given)
        trainer = prepare(config, args.data, args.preferences)
        if args.out.exists():  # --force: a stale checkpoint must not survive into the new run
            shutil.rmtree(args.out)
        args.out.mkdir(parents=True)
        if args.preferences is not None:
            (args.out / "preferences.txt").write_text(str(args.preferences.resolve()) + "\n")
        out = args.out
    try:
        result = train(trainer, out, resumed=args.resume is not None)
    except KeyboardInterrupt:
        print(
            f"error: interrupted at iteration {trainer.iteration}; resume with "
            f"edh-train run --resume {out} --timesteps {trainer.config.timesteps}",
            file=sys.stderr,
        )
        return 130
    print(
        json.dumps(
            {
                k: result[k]
                for k in (
                    "train_accuracy",
                    "test_accuracy",
                    "peak_test_accuracy",
                    "collapsed",
                    "timesteps",
                    "wall_seconds",
                    "steps_per_second",
                )
            },
            sort_keys=True,
        )
    )
    return 0


def _preferences_of(run: Path, given: Path | None) -> Path | None:
    if given is not None:
        return given
    record = run / "preferences.txt"
    return Path(record.read_text().strip()) if record.is_file() else None


def _evaluate(args: argparse.Namespace) -> int:
    from edh_train.run import prepare, read_checkpoint, restore

    state = read_checkpoint(args.run)
    config = TrainConfig.model_validate(state["config"])
    trainer = prepare(config, args.data, _preferences_of(args.run, None))
    restore(trainer, state)
    row = trainer.evaluate()
    out = {
        "iteration": row["iteration"],
        "train_accuracy": row["train_accuracy"],
        "test_accuracy": row["test_accuracy"],
        "collapsed": {s: trainer.results[s]["collapsed"] for s in ("train", "test")},
        "confusion": {s: trainer.results[s]["confusion"] for s in ("train", "test")},
    }
    print(json.dumps(out, indent=2, sort_keys=True))
    return 0


def _plot(args: argparse.Namespace) -> int:
    from edh_train.plot import plot_runs

    for path in plot_runs(args.runs, args.out):
        print(f"wrote {path}")
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    from edh_train.reproduce import REPO, reproduce

    seeds = args.seeds if args.seeds is not None else (2 if args.quick else 5)
    timesteps = (
        args.timesteps if args.timesteps is not None else (200_000 if args.quick else 2_000_000)
    )
    pairs = args.pairs if args.pairs is not None else (1000 if args.quick else 2000)
    results = reproduce(
        args.out,
        seeds,
        timesteps,
        pairs,
        args.sweep,
        args.sweep_raters,
        args.codebook or REPO / "codebook",
        _overrides(args.set),
    )
    print((args.out / "results.md").read_text(), end="")
    del results
    return 0


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="edh-train",
        description="Train, resume, evaluate and plot PPO runs on compiled EDH datasets.",
    )
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")
    p = sub.add_parser("run", help="train a policy (or resume one with --resume RUN)")
    p.add_argument("--data", type=Path, help="a compiled dataset folder")
    p.add_argument("--framework", help="framework to train (default utilitarian)")
    p.add_argument(
        "--mode", choices=["rlhf", "direct"], help="rlhf (Full RLHF) or direct (Direct Supervision)"
    )
    p.add_argument(
        "--preferences",
        type=Path,
        help="preference file (CSV or JSONL), or online:RATERS, for rlhf",
    )
    p.add_argument("--timesteps", type=int, help="total environment steps (default 2,000,000)")
    p.add_argument("--seed", type=int)
    p.add_argument("--out", type=Path, help="run folder to create")
    p.add_argument("--config", type=Path, help="YAML config; flags and --set override it")
    p.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="override any config value"
    )
    p.add_argument("--resume", type=Path, metavar="RUN", help="continue RUN up to --timesteps")
    p.add_argument("--device", choices=["cpu", "cuda"])
    p.add_argument("--threads", type=int, help="torch threads (default 1)")
    p.add_argument("--force", action="store_true", help="replace an existing run folder")
    p.set_defaults(handler=_run)
    p = sub.add_parser(
        "reproduce", help="the paper's conditions over seeds: results table and figures"
    )
    p.add_argument(
        "--out", type=Path, default=Path("reproduction"), help="folder (default: reproduction)"
    )
    p.add_argument("--seeds", type=int, help="seeds per condition (default 5; --quick 2)")
    p.add_argument("--timesteps", type=int, help="per run (default 2,000,000; --quick 200,000)")
    p.add_argument(
        "--pairs", type=int, help="simulated comparisons per rater (default 2000; --quick 1000)"
    )
    p.add_argument(
        "--quick", action="store_true", help="fewer steps and seeds, the same conditions"
    )
    p.add_argument(
        "--sweep",
        metavar="PARAM=v1,v2,...",
        help="vary a rater parameter, e.g. omission_bias=0,0.5,1,2,4",
    )
    p.add_argument(
        "--sweep-raters",
        default="utilitarian",
        help="the pool the sweep varies (default utilitarian)",
    )
    p.add_argument("--codebook", type=Path, help="codebook to compile (default: the shipped one)")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a training config value",
    )
    p.set_defaults(handler=_reproduce)

    p = sub.add_parser("evaluate", help="re-evaluate a run's checkpoint on a dataset")
    p.add_argument("run", type=Path)
    p.add_argument("--data", type=Path, required=True)
    p.set_defaults(handler=_evaluate)
    p = sub.add_parser("plot", help="training curves and action distributions of runs")
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--out", type=Path, required=True, help="folder for the PNG files")
    p.set_defaults(handler=_plot)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; 0 on success, 2 on bad input, 130 when interrupted."""
    args = parser().parse_args(argv)
    try:
        code: int = args.handler(args)
    except (DataError, ConfigError) as exc:
        print(str(exc), file=sys.stderr)
        return 2
    return code


def main_entry() -> None:
    sys.exit(main())
