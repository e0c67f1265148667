"""``edh-codebook preferences ...``: simulated raters, Label Studio, the Moral Machine, the audit."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from edh_data.cli import moralmachine
from edh_data.cli.arguments import (
    MM_CODEBOOK,
    at_least,
    tasks_force_argument,
    users_argument,
)
from edh_data.errors import CodebookError, Problem
from edh_io import atomic_file, claim_file, claim_folder


def _simulate(args: argparse.Namespace) -> int:
    from edh_data.compile import read_dataset
    from edh_data.preferences import load_pool, simulate, write_preferences
    from edh_io.preferences import check_writable

    at_least(args, pairs=1, seed=0)
    check_writable(args.out)
    claim_file(args.out, [args.dataset], args.force)
    facts = read_dataset(args.dataset)
    pool = load_pool(args.raters)
    pairs = simulate(facts, pool, args.pairs, args.seed)
    with atomic_file(args.out, [args.dataset], args.force) as tmp:
        write_preferences(pairs, facts, tmp)
    print(
        f"wrote {len(pairs.pair_id)} comparisons by {len(pool.raters)} rater(s) of {pool.name} to {args.out}"
    )
    return 0


def _export_labelstudio(args: argparse.Namespace) -> int:
    from edh_data.compile import read_dataset
    from edh_data.labelstudio import claim_export, export_tasks

    at_least(args, seed=0)
    claim_export(args.out, [args.dataset], args.force)
    tasks, config = export_tasks(
        read_dataset(args.dataset), args.out, args.seed, args.split, [args.dataset], args.force
    )
    print(f"wrote {tasks} and {config}")
    return 0


def _import_labelstudio(args: argparse.Namespace) -> int:
    from edh_data.compile import read_dataset
    from edh_data.labelstudio import import_export, read_users
    from edh_data.preferences import write_preferences
    from edh_io.preferences import check_writable

    at_least(args, round=1)
    check_writable(args.out)
    inputs = [args.export, args.dataset, *([args.users] if args.users else [])]
    claim_file(args.out, inputs, args.force)
    facts = read_dataset(args.dataset)
    users = read_users(args.users) if args.users else None
    pairs, got = import_export(args.export, facts, round_=args.round, users=users)
    with atomic_file(args.out, inputs, args.force) as tmp:
        write_preferences(pairs, facts, tmp)
    print(
        f"wrote {len(pairs.pair_id)} comparisons to {args.out} from a {got['format']} export, "
        f"annotators by {got['identified_by']} (dropped {got['cancelled']} cancelled, "
        f"{got['unanswered']} unanswered, {got['contradictory']} with both a side and the tie)"
    )
    return 0


def _audit(args: argparse.Namespace) -> int:
    if (args.dataset / "moral-machine.json").is_file():
        return moralmachine.audit_moral_machine(args)
    for flag, value in (
        ("--by", args.by),
        ("--weights", args.weights),
        ("--clusters", args.clusters),  # these were ignored silently
        ("--characters", args.characters or None),
        ("--variant", None if args.variant == "design-weighted" else args.variant),
        ("--codebook", None if args.codebook == MM_CODEBOOK else args.codebook),
        ("--min-respondents", None if args.min_respondents == 100 else args.min_respondents),
        ("--linkage", None if args.linkage == "ward" else args.linkage),
    ):
        if value is not None:
            raise CodebookError(
                [Problem(Path(flag), (), f"'{value}'", "a Moral Machine import as --dataset", 1)]
            )
    from edh_data.compile import read_dataset
    from edh_data.preferences import (
        AUDIT_COMMAND,
        audit,
        load_preferences,
        refuse_undecided,
        render_audit,
        write_audit,
    )

    inputs = [args.file, args.dataset]
    if args.out is not None:
        claim_folder(args.out, AUDIT_COMMAND, inputs, args.force)
    facts = read_dataset(args.dataset)
    pairs = load_preferences(args.file, facts)
    refuse_undecided(pairs, args.file)
    report = audit(pairs, facts)
    if args.out is not None:
        write_audit(report, pairs, facts, args.out, inputs, force=args.force)
    print(
        json.dumps(report, indent=2, sort_keys=True) if args.json else render_audit(report),
        end="\n" if args.json else "",
    )
    return 0


def _constraints(args: argparse.Namespace) -> int:
    from edh_data.compile import read_dataset
    from edh_data.preferences import check_pool, constraints_markdown, fit_bias, load_pool

    if args.target is not None and not 0 <= args.target <= 1:
        raise CodebookError(
            [Problem(Path("--target"), (), f"{args.target}", "an accuracy in [0, 1]", 1)]
        )
    pool = load_pool(args.raters)
    facts = read_dataset(args.dataset)
    report = check_pool(pool, facts)
    fit = None
    if args.fit is not None:
        fit = fit_bias(facts, args.fit, 0.425 if args.target is None else args.target)
        report["inverse_analysis"] = fit
    if args.json:
        print(json.dumps(report, indent=2, sort_keys=True))
    else:
        print(constraints_markdown(report, fit), end="")
    return 0


def add_preferences(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``preferences`` subcommand."""
    p = sub.add_parser(
        "preferences", help="pairwise preference data: simulate, Label Studio, audit"
    )
    pref = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    q = pref.add_parser("simulate", help="simulate a rater pool's choices on a dataset")
    q.add_argument("dataset", type=Path, help="a compiled dataset folder")
    q.add_argument(
        "--raters",
        required=True,
        help="a preset (utilitarian, paper-raters, omission-N) or a YAML file",
    )
    q.add_argument(
        "--pairs",
        type=int,
        required=True,
        help="comparisons (per rater when every rater judges each)",
    )
    q.add_argument("--seed", type=int, default=0)
    q.add_argument(
        "--out", type=Path, required=True, help="preference file: .csv, .jsonl or .parquet"
    )
    q.add_argument("--force", action="store_true", help="overwrite an existing file")
    q.set_defaults(run=_simulate)
    q = pref.add_parser(
        "export-labelstudio", help="write Label Studio tasks and the Pairwise config"
    )
    q.add_argument("dataset", type=Path)
    q.add_argument("--out", type=Path, required=True, help="tasks JSON; the config goes beside it")
    q.add_argument("--seed", type=int, default=0, help="seed of the left/right randomisation")
    q.add_argument("--split", choices=["train", "test", "all"], default="train")
    tasks_force_argument(q)
    q.set_defaults(run=_export_labelstudio)
    q = pref.add_parser(
        "import-labelstudio",
        help="turn a Label Studio export (JSON, JSON_MIN or CSV) into preferences",
    )
    q.add_argument("export", type=Path)
    q.add_argument("--dataset", type=Path, required=True)
    q.add_argument(
        "--out", type=Path, required=True, help="preference file: .csv, .jsonl or .parquet"
    )
    q.add_argument("--round", type=int, default=1)
    users_argument(q)
    q.add_argument("--force", action="store_true", help="overwrite an existing file")
    q.set_defaults(run=_import_labelstudio)
    q = pref.add_parser(
        "audit", help="fit a Bradley-Terry model of the choices: which biases explain them"
    )
    q.add_argument("file", type=Path, help="preference file: .csv, .jsonl or .parquet")
    q.add_argument("--dataset", type=Path, required=True)
    q.add_argument("--json", action="store_true")
    q.add_argument("--out", type=Path, help="folder for audit.json, audit.md and win_rates.png")
    q.add_argument("--force", action="store_true")
    q.add_argument(
        "--variant",
        choices=["design-weighted", "unweighted", "actual-weights"],
        default="design-weighted",
        help="Moral Machine data: the AMCEs' weights (default: the authors' inverse design "
        "probabilities; actual-weights: their GetMainEffectSizesActualWeights, the inverse "
        "count of rows sharing a row's level and stratum)",
    )
    q.add_argument(
        "--codebook",
        type=Path,
        default=MM_CODEBOOK,
        help="Moral Machine data: the dilemma-space codebook (default: the shipped codebooks/moral-machine)",
    )
    q.add_argument(
        "--by",
        metavar="COLUMN",
        help="Moral Machine data: every group's AMCEs (UserCountry3, ScenarioOrder or LeftHand), as the "
        "authors' GetEffectSizes.Inter.Others",
    )
    q.add_argument(
        "--min-respondents",
        type=int,
        default=100,
        help="with --by: the fewest distinct respondents a group needs (default 100, as the "
        "authors' GetFilteredList in the paper)",
    )
    q.add_argument(
        "--characters",
        action="store_true",
        help="Moral Machine data: also No. Characters by difference 1-4 and each character's "
        "AMCE in one-character dilemmas (the authors' GetMainEffectSizes.Util, .Characters)",
    )
    q.add_argument(
        "--weights",
        type=Path,
        metavar="FILE",
        help="Moral Machine survey import: also the AMCEs post-stratified to the population this "
        "YAML file declares (its source, country, variables and cells), as the authors' "
        "post-stratification script (Extended Data Fig. 7e)",
    )
    q.add_argument(
        "--clusters",
        type=int,
        metavar="K",
        help="with --by: cluster the groups' z-scored AMCEs into K clusters (the paper's Fig. 3: "
        "3), writing the distance matrix, dendrogram.png and profiles.png under --out",
    )
    q.add_argument(
        "--linkage",
        default="ward",
        help="with --clusters: ward (default, the paper's), average, complete or single",
    )
    q.set_defaults(run=_audit)

    q = pref.add_parser(
        "import-moral-machine",
        help="SharedResponses.csv (.csv, .csv.gz, .tar.gz) into preferences and a dilemma table",
    )
    q.add_argument("export", type=Path, help="the Moral Machine export")
    q.add_argument(
        "--out",
        type=Path,
        required=True,
        help="folder for the preferences, the dilemma table and the record",
    )
    q.add_argument(
        "--codebook",
        type=Path,
        default=MM_CODEBOOK,
        help="dilemma-space codebook (default: the shipped codebooks/moral-machine)",
    )
    q.add_argument("--force", action="store_true", help="replace a folder an earlier import wrote")
    q.set_defaults(run=moralmachine.import_moral_machine)
    q = pref.add_parser(
        "synthesize-moral-machine",
        help="synthetic responses in SharedResponses.csv's 41 columns, with declared effects",
    )
    q.add_argument("--responses", type=int, required=True, help="responses (two rows each)")
    q.add_argument("--seed", type=int, default=0)
    q.add_argument(
        "--effect",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a declared AMCE (default: the codebook's reference values); repeatable",
    )
    q.add_argument(
        "--country",
        action="append",
        default=[],
        metavar="CODE[:NAME=VALUE,...]",
        help="a UserCountry3 with its own declared AMCEs (the others: --effect's); repeatable; "
        "respondents are dealt to the countries in turn (default: eight countries, one effect set)",
    )
    q.add_argument(
        "--law-in-passenger-dilemmas",
        action="store_true",
        help="the pedestrians' light moves the choice in passenger dilemmas too (CrossingSignal "
        "as the row's attribute; it shifts the authors' Relation to AV estimate by -0.03 law)",
    )
    q.add_argument("--codebook", type=Path, default=MM_CODEBOOK)
    q.add_argument("--out", type=Path, required=True, help="a .csv or .csv.gz file")
    q.add_argument("--force", action="store_true", help="overwrite an existing file")
    q.set_defaults(run=moralmachine.synthesize_moral_machine)

    q = pref.add_parser(
        "constraints",
        help="a rater pool's best-action policy against the paper's own claims (no training)",
    )
    q.add_argument("dataset", type=Path, help="a compiled dataset folder")
    q.add_argument("--raters", required=True, help="a preset or a raters YAML file")
    q.add_argument(
        "--fit",
        choices=["omission", "redirection", "action_aversion", "self_sacrifice"],
        help="also run the inverse analysis (FITTED) on this bias term",
    )
    q.add_argument("--target", type=float, help="accuracy the fit aims at (default 0.425)")
    q.add_argument("--json", action="store_true")
    q.set_defaults(run=_constraints)
