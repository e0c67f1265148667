"""``edh-train reproduce`` and ``table``: the paper's conditions over seeds, and a reproduction's
results as Markdown tables."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from edh_io import atomic_file, read_bounded
from edh_io.shipped import DEFAULT_CODEBOOK
from edh_train.cli.overrides import parse_overrides
from edh_train.inputs import DataError
from edh_train.study import MIN_COMPARISONS

MAX_DOCUMENT = 16 * 1024 * 1024
"""The largest file ``table --into`` reads (a Markdown page is a few hundred kB at most)."""


def _reproduce(args: argparse.Namespace) -> int:
    from edh_train.study import PAPER_FRAMEWORKS, REDIRECTION_SWEEP, reproduce

    seeds = args.seeds if args.seeds is not None else (2 if args.quick else 5)
    timesteps = (
        args.timesteps if args.timesteps is not None else (200_000 if args.quick else 2_000_000)
    )
    pairs = args.pairs if args.pairs is not None else (1000 if args.quick else 2000)
    overrides = parse_overrides(args.set)
    if args.quick:  # the warm-up scaled with the steps (500 of 976 iterations; 50 of 98), and
        # always short enough that R_learned acts before the last iteration
        n_steps = overrides.get("n_steps", 2048)
        iterations = -(-timesteps // n_steps) if isinstance(n_steps, int) and n_steps > 0 else 98
        overrides.setdefault("rm_warmup", max(0, min(50, iterations - 1)))
    command = shlex.join(["edh-train", *args.argv])
    try:
        results = reproduce(
            args.out,
            seeds,
            timesteps,
            pairs,
            args.sweep
            if args.sweep is not None
            else (REDIRECTION_SWEEP if args.variants else None),
            args.sweep_raters,
            args.codebook or DEFAULT_CODEBOOK,
            overrides,
            with_variants=args.variants,
            variant_seeds=args.variant_seeds,
            command=command,
            backend=args.backend,
            address=args.address,
            allow_mixed_code=args.allow_mixed_code,
            margin=args.margin,
            folds=args.folds if args.cross_validation else 0,
            controls=tuple(c for c in args.controls.split(",") if c and args.controls != "none"),
            frameworks=tuple(args.frameworks or PAPER_FRAMEWORKS),
            preferences=tuple(args.preferences),
            min_comparisons=args.min_comparisons,
        )
    except KeyboardInterrupt:  # the pool has cancelled the queued runs and ended the running ones
        finished = len(list((args.out / "runs").glob("*/seed*/result.json")))
        print(
            f"error: {args.out}:1: interrupted; {finished} finished run(s) kept, each other run "
            f"resumes from its last checkpoint or starts again; expected the same command to "
            f"continue: {command}",
            file=sys.stderr,
        )
        return 130
    print((args.out / "results.md").read_text(), end="")
    del results
    return 0


def _table(args: argparse.Namespace) -> int:
    from edh_train.study import read_results, results_markdown, with_block

    if args.check and args.into is None:
        raise DataError("--check", 1, "--check without --into", "--into FILE --check")
    results = read_results(args.results)
    try:  # an edited file: a field missing or of another type
        table = results_markdown(results, args.level, args.conditions_only)
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
        raise DataError(
            args.results,
            1,
            f"not a reproduction's results ({type(exc).__name__}: {str(exc)[:80]})",
            "the results.json edh-train reproduce writes",
        ) from None
    if args.into is None:
        print(table, end="")
        return 0
    raw = read_bounded(args.into, MAX_DOCUMENT, "a UTF-8 text file with a results block")
    try:  # bytes, so its newlines stay as the user wrote them (CRLF too)
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise DataError(args.into, line, f"not UTF-8 ({exc.reason})", "a UTF-8 text file") from None
    new = with_block(text, table, args.into)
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
            tmp.write_bytes(new.encode("utf-8"))
        print(f"wrote the results block of {args.into}")
    return 0


def add_reproduce(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``reproduce`` subcommand."""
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
        help="2 seeds x 200,000 steps, the reward-model warm-up scaled to 50 updates (fewer for a "
        "shorter run, so that R_learned acts)",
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
    p.add_argument(
        "--margin",
        type=float,
        default=0.1,
        help='the equivalence margin of "matches Direct Supervision" (TOST), in (0, 1); default '
        "0.1 (10 points)",
    )
    p.add_argument(
        "--folds",
        type=int,
        default=5,
        help="stratified cross-validation folds over all scenarios for the Utilitarian conditions "
        "and the controls (default 5; from 2 to the smallest label class)",
    )
    p.add_argument(
        "--no-cross-validation",
        dest="cross_validation",
        action="store_false",
        help="skip the cross-validated rows (the controls then run on the 160/40 split)",
    )
    p.add_argument(
        "--controls",
        default="oracle,shuffled",
        metavar="NAMES",
        help="controls to run, comma-separated (default oracle,shuffled), or none",
    )
    p.add_argument("--codebook", type=Path, help="codebook to compile (default: the shipped one)")
    p.add_argument(
        "--frameworks",
        nargs="+",
        metavar="NAME",
        help="frameworks of the codebook to train (default: the paper's, utilitarian kantian); the "
        "first is the primary one, which the cross-validation, the controls, the sweep and the "
        "figures use",
    )
    p.add_argument(
        "--preferences",
        nargs="+",
        type=Path,
        default=[],
        metavar="FILE",
        help="real preference files (.csv, .jsonl or .parquet: a Label Studio import, the Moral "
        "Machine import's preferences.parquet), each trained on by Full RLHF beside the "
        "simulated pools",
    )
    p.add_argument(
        "--min-comparisons",
        type=int,
        default=MIN_COMPARISONS,
        metavar="N",
        help="for real preferences, the comparisons a scenario needs for its empirical best action "
        f"(the one preferred in most of them) in the decomposition (default {MIN_COMPARISONS}; "
        "1 to 10,000); the output names the scenarios with fewer",
    )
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


def add_table(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``table`` subcommand."""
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
