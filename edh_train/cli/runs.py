"""``edh-train run``, ``evaluate`` and ``plot``: train a policy (or resume one), re-evaluate a run's
checkpoint, draw runs' curves."""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from pydantic import ValidationError

from edh_io import claim_folder, prepare_folder
from edh_train.cli.overrides import parse_overrides
from edh_train.inputs import ConfigError, DataError, TrainConfig, config_lines, load_config

if TYPE_CHECKING:
    from edh_train.learn import Trainer


FIXED_ON_RESUME = ("framework", "mode", "seed", "out", "config", "device", "threads", "preferences")


def _resume(args: argparse.Namespace) -> tuple[Trainer, Path]:
    from edh_train.runs import prepare, read_checkpoint, restore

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
    trainer = prepare(
        config, data, _preferences_of(args.resume, None), verify=args.verify, state=state
    )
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
    done = trainer.iteration * config.n_steps
    if trainer.total_iterations(config.timesteps) < trainer.iteration:
        raise ConfigError(  # the run would stop at once, and config.yaml would record the lower
            f"error: --timesteps:1: {config.timesteps} is below the {done} timesteps "
            f"{args.resume} has run; expected --timesteps {done} or more"
        )
    return trainer, args.resume


def _start(args: argparse.Namespace) -> tuple[Trainer, Path]:
    from edh_train.runs import COMMAND, FILES, check_learned_reward, prepare

    for flag in ("data", "out"):
        if getattr(args, flag) is None:
            raise DataError(
                f"--{flag}",
                1,
                f"--{flag} is required for a new run",
                f"--{flag} PATH (or --resume RUN)",
            )
    online = args.preferences is not None and str(args.preferences).startswith("online:")
    if online and not str(args.preferences).removeprefix("online:").strip():
        raise DataError(  # it was blamed on --set 'online_raters=', which was never typed
            "--preferences",
            1,
            "'online:' names no rater pool",
            "online:POOL, a preset such as online:paper-raters or a raters file",
        )
    if online:
        args.set.append(f"online_raters={str(args.preferences).removeprefix('online:')}")
        args.preferences = None
    inputs = [args.data, *([args.preferences] if args.preferences is not None else [])]
    claim_folder(args.out, COMMAND, inputs, args.force)  # before any work
    sets = parse_overrides(args.set)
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
    warning = check_learned_reward(config, args.allow_no_rlhf)  # still before anything is written
    if config.mode != "rlhf" and (args.preferences is not None or config.online_raters):
        raise DataError(  # they were ignored, and preferences.txt named them as the run's
            "--preferences",
            1,
            f"preferences with --mode {config.mode}, which learns no reward from them",
            "--preferences only with --mode rlhf",
        )
    if warning is not None:
        print(warning, file=sys.stderr)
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
    from edh_train.runs import NonFiniteLoss, train

    trainer, out = _resume(args) if args.resume is not None else _start(args)
    try:
        result = train(trainer, out, resumed=args.resume is not None)
    except KeyboardInterrupt:
        if (out / "checkpoint.pt").is_file():
            advice = f"edh-train run --resume {out} --timesteps {trainer.config.timesteps}"
        else:  # --resume needs a checkpoint: before the first, the run starts again
            again = [*args.argv, *([] if "--force" in args.argv else ["--force"])]
            advice = f"no checkpoint yet, so start again: {shlex.join(['edh-train', *again])}"
        print(
            f"error: interrupted at iteration {trainer.iteration}; resume with {advice}",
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
    from edh_train.runs import prepare, read_checkpoint, restore

    state = read_checkpoint(args.run)
    config = TrainConfig.model_validate(state["config"])
    trainer = prepare(config, args.data, _preferences_of(args.run, None), state=state)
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
    from edh_train.study import plot_runs

    for path in plot_runs(args.runs, args.out, force=args.force):
        print(f"wrote {path}")
    return 0


def add_run(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``run`` subcommand."""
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
        "--allow-no-rlhf",
        action="store_true",
        help="with --mode rlhf: warn instead of refusing a run that ends before R_learned enters",
    )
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


def add_evaluate(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``evaluate`` subcommand."""
    p = sub.add_parser("evaluate", help="re-evaluate a run's checkpoint on a dataset")
    p.add_argument("run", type=Path)
    p.add_argument("--data", type=Path, required=True)
    p.set_defaults(handler=_evaluate)


def add_choices(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``choices`` subcommand."""
    p = sub.add_parser(
        "choices",
        help="a Moral Machine run's reward model as a model of the respondents' choices: "
        "held-out log-likelihood and accuracy against the AMCE linear-probability model and a "
        "logistic regression, and the AMCEs it implies",
    )
    p.add_argument("run", type=Path, help="an rlhf run trained on the dataset's preferences")
    p.add_argument("--data", type=Path, required=True, help="the compiled Moral Machine dataset")
    p.add_argument("--json", action="store_true")
    p.set_defaults(handler=_choices)


def _choices(args: argparse.Namespace) -> int:
    from edh_train.study import evaluate_choices, render_choices

    report = evaluate_choices(args.run, args.data)
    print(json.dumps(report, indent=2, sort_keys=True) if args.json else render_choices(report), end="\n" if args.json else "")  # fmt: skip
    return 0


def add_plot(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``plot`` subcommand."""
    p = sub.add_parser("plot", help="training curves and action distributions of runs")
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--out", type=Path, required=True, help="folder for the PNG files")
    p.add_argument("--force", action="store_true", help="replace a folder an earlier plot wrote")
    p.set_defaults(handler=_plot)
