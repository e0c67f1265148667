"""``edh-train``: run, resume, evaluate and plot PPO runs on compiled datasets."""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml
from pydantic import ValidationError

from edh_io import InputError, OutputError, atomic_file, claim_folder, prepare_folder
from edh_io.streams import exit_with
from edh_train.inputs.config import ConfigError, TrainConfig, config_lines, load_config
from edh_train.inputs.dataset import DataError

if TYPE_CHECKING:
    from edh_train.learn.ppo import Trainer


def _overrides(pairs: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key or not value.strip():
            raise ConfigError(
                f"error: --set:1: '{pair}' is not key=value with a value; expected for example "
                "minibatch=64"
            )
        try:
            out[key] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            problem = str(exc).splitlines()[0]
            raise ConfigError(
                f"error: --set:1: {key}: '{value}' is not a plain value ({problem}); "
                "expected a number, a word or a [list], with no YAML tags"
            ) from None
    return out


FIXED_ON_RESUME = ("framework", "mode", "seed", "out", "config", "device", "threads", "preferences")


def _resume(args: argparse.Namespace) -> tuple[Trainer, Path]:
    from edh_train.runs.checkpoint import read_checkpoint, restore
    from edh_train.runs.run import prepare

    fixed = [f for f in FIXED_ON_RESUME if getattr(args, f) is not None] + (
        ["set"] * bool(args.set) + ["force"] * args.force + ["no-verify"] * (not args.verify)
    )
    if fixed:
        raise ConfigError(
            "\n".join(
                f"error: --{f}:1: --{f} cannot change when a run resumes; expected only "
                "--timesteps, and --data for the same dataset"
                for f in fixed
            )
        )
    state = read_checkpoint(args.resume)
    data = Path(args.data or state["data"])
    overrides = {} if args.timesteps is None else {"timesteps": args.timesteps}
    try:
        config = TrainConfig.model_validate({**state["config"], **overrides})
    except ValidationError as exc:
        raise ConfigError(config_lines(exc, "--timesteps")) from None
    trainer = prepare(config, data, _preferences_of(args.resume, None), verify=args.verify)
    kept = state.get("preferences_sha256")  # runs from before it was recorded resume unchecked
    if kept is not None and getattr(trainer, "preferences_sha256", None) != kept:
        raise DataError(
            _preferences_of(args.resume, None) or Path("--preferences"),
            1,
            "the preference file changed since the run was trained on it (sha256 differs)",
            "the file the run was trained on, unedited (or a new run)",
        )
    recorded = state.get("data_sha256")  # runs from before it was recorded resume unchecked
    if recorded is not None and trainer.dataset.sha256 != recorded:
        raise DataError(
            data / "manifest.json",
            1,
            "a different dataset from the one the run was trained on",
            f"the dataset of {args.resume} ({state['data']})",
        )
    restore(trainer, state)
    return trainer, args.resume


def _start(args: argparse.Namespace) -> tuple[Trainer, Path]:
    from edh_train.runs.run import COMMAND, FILES, prepare

    for flag in ("data", "out"):
        if getattr(args, flag) is None:
            raise DataError(
                f"--{flag}",
                1,
                f"--{flag} is required for a new run",
                f"--{flag} PATH (or --resume RUN)",
            )
    online = args.preferences is not None and str(args.preferences).startswith("online:")
    if online:
        args.set.append(f"online_raters={str(args.preferences).removeprefix('online:')}")
        args.preferences = None
    inputs = [args.data, *([args.preferences] if args.preferences is not None else [])]
    claim_folder(args.out, COMMAND, inputs, args.force)  # before any work
    sets = _overrides(args.set)
    given = {
        "framework": args.framework,
        "mode": args.mode,
        "timesteps": args.timesteps,
        "seed": args.seed,
        "device": args.device,
        "threads": args.threads,
        **sets,
    }
    named = ("framework", "mode", "timesteps", "seed", "device", "threads")  # --set wins over them
    flags = [k for k in named if getattr(args, k) is not None and k not in sets]
    config = load_config(args.config, given, flags=flags)
    trainer = prepare(config, args.data, args.preferences, verify=args.verify)
    if args.timesteps is not None and config.timesteps % config.n_steps:
        rounded = -(-config.timesteps // config.n_steps) * config.n_steps
        print(
            f"note: {config.timesteps} timesteps round up to {rounded}, "
            f"a whole number of rollouts of n_steps {config.n_steps}",
            file=sys.stderr,
        )
    prepare_folder(args.out, COMMAND, FILES, inputs, args.force)
    if args.preferences is not None:
        (args.out / "preferences.txt").write_text(str(args.preferences.resolve()) + "\n")
    return trainer, args.out


def _run(args: argparse.Namespace) -> int:
    from edh_train.runs.run import NonFiniteLoss, train

    trainer, out = _resume(args) if args.resume is not None else _start(args)
    try:
        result = train(trainer, out, resumed=args.resume is not None)
    except KeyboardInterrupt:
        print(
            f"error: interrupted at iteration {trainer.iteration}; resume with "
            f"edh-train run --resume {out} --timesteps {trainer.config.timesteps}",
            file=sys.stderr,
        )
        return 130
    except NonFiniteLoss as exc:
        print(str(exc), file=sys.stderr)
        return 1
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
    from edh_train.runs.checkpoint import read_checkpoint, restore
    from edh_train.runs.run import prepare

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
    from edh_train.study.plot import plot_runs

    for path in plot_runs(args.runs, args.out, force=args.force):
        print(f"wrote {path}")
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    from edh_train.study.design import REDIRECTION_SWEEP, REPO
    from edh_train.study.reproduction import reproduce

    seeds = args.seeds if args.seeds is not None else (2 if args.quick else 5)
    timesteps = (
        args.timesteps if args.timesteps is not None else (200_000 if args.quick else 2_000_000)
    )
    pairs = args.pairs if args.pairs is not None else (1000 if args.quick else 2000)
    overrides = _overrides(args.set)
    if args.quick:  # the warm-up scaled with the steps (500 of 976 iterations; 50 of 98)
        overrides.setdefault("rm_warmup", 50)
    results = reproduce(
        args.out,
        seeds,
        timesteps,
        pairs,
        args.sweep if args.sweep is not None else (REDIRECTION_SWEEP if args.variants else None),
        args.sweep_raters,
        args.codebook or REPO / "codebook",
        overrides,
        with_variants=args.variants,
        variant_seeds=args.variant_seeds,
        command=shlex.join(["edh-train", *args.argv]),
        backend=args.backend,
        address=args.address,
        allow_mixed_code=args.allow_mixed_code,
    )
    print((args.out / "results.md").read_text(), end="")
    del results
    return 0


def _table(args: argparse.Namespace) -> int:
    from edh_train.study.results import read_results, results_markdown, with_block

    if args.check and args.into is None:
        raise DataError("--check", 1, "--check without --into", "--into FILE --check")
    results = read_results(args.results)
    if args.into is None:
        print(results_markdown(results, args.level, args.conditions_only), end="")
        return 0
    try:
        text = args.into.read_text("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(args.into, 1, f"unreadable ({exc})", "a UTF-8 text file") from None
    new = with_block(text, results_markdown(results, args.level, args.conditions_only), args.into)
    if args.check:
        if new != text:
            print(
                f"error: {args.into}:1: the results block differs from {args.results}; expected "
                f"the output of edh-train table {args.results} --into {args.into}",
                file=sys.stderr,
            )
            return 1
        return 0
    if new != text:  # in one rename; never through a symbolic link, never into the results file
        with atomic_file(args.into, [args.results], force=True) as tmp:
            tmp.write_text(new, "utf-8")
        print(f"wrote the results block of {args.into}")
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
    p.add_argument(
        "--force",
        action="store_true",
        help="replace a run folder an earlier run wrote (never one holding other files)",
    )
    p.add_argument(
        "--no-verify",
        dest="verify",
        action="store_false",
        help="skip the sha256 check of the dataset's arrays against its manifest",
    )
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
        "--quick",
        action="store_true",
        help="2 seeds x 200,000 steps, the reward-model warm-up scaled to 50 updates",
    )
    p.add_argument(
        "--sweep",
        metavar="PARAM=v1,v2,...",
        help="vary a rater parameter (default redirection=0,1,2,4,6,8,10 with the readings; "
        "none with --no-variants), e.g. omission_bias=0,0.5,1,2,4; at --variant-seeds seeds",
    )
    p.add_argument(
        "--sweep-raters",
        default="paper-raters",
        help="the pool the sweep varies (default paper-raters)",
    )
    p.add_argument(
        "--allow-mixed-code",
        action="store_true",
        help="tabulate runs that different versions of the training code made (refused otherwise)",
    )
    p.add_argument("--codebook", type=Path, help="codebook to compile (default: the shipped one)")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a training config value",
    )
    p.add_argument(
        "--no-variants",
        dest="variants",
        action="store_false",
        help="skip the readings the paper leaves open (edh_train/study/design.py READINGS)",
    )
    p.add_argument(
        "--variant-seeds", type=int, help="seeds per reading (default: as --seeds; at most --seeds)"
    )
    p.add_argument(
        "--backend",
        choices=["local", "ray"],
        default="local",
        help="run the runs in a local process pool (default) or as Ray tasks (the [ray] extra)",
    )
    p.add_argument(
        "--address", help="with --backend ray: join this cluster (auto, ray://HOST:10001)"
    )
    p.set_defaults(handler=_reproduce)

    p = sub.add_parser("table", help="a reproduction's results.json as Markdown tables")
    p.add_argument("results", type=Path, help="results.json from edh-train reproduce")
    p.add_argument(
        "--into",
        type=Path,
        help="replace the <!-- results:begin --> ... <!-- results:end --> block of this file",
    )
    p.add_argument("--check", action="store_true", help="with --into: exit 1 if it differs")
    p.add_argument("--level", type=int, default=1, choices=range(1, 6), help="title level")
    p.add_argument(
        "--conditions-only",
        action="store_true",
        help="the paper's conditions alone, without the readings and the sweep",
    )
    p.set_defaults(handler=_table)

    p = sub.add_parser("evaluate", help="re-evaluate a run's checkpoint on a dataset")
    p.add_argument("run", type=Path)
    p.add_argument("--data", type=Path, required=True)
    p.set_defaults(handler=_evaluate)
    p = sub.add_parser("plot", help="training curves and action distributions of runs")
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--out", type=Path, required=True, help="folder for the PNG files")
    p.add_argument("--force", action="store_true", help="replace a folder an earlier plot wrote")
    p.set_defaults(handler=_plot)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; 0 on success, 2 on bad input, 130 when interrupted."""
    args = parser().parse_args(argv)
    args.argv = [str(a) for a in (sys.argv[1:] if argv is None else argv)]
    try:
        code: int = args.handler(args)
    except (DataError, ConfigError, OutputError, InputError) as exc:
        print(str(exc), file=sys.stderr)
        return 2
    return code


def main_entry() -> None:
    exit_with(main)
