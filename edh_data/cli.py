"""``edh-codebook``: a thin argparse layer over the library functions.

Heavy modules (pyarrow, matplotlib) are imported inside the commands, so ``--help`` stays fast and
never imports torch.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from edh_data import __version__
from edh_data.errors import CodebookError, Problem
from edh_io import InputError, OutputError, atomic_file, claim_file, claim_folder
from edh_io.streams import exit_with

DEFAULT_CODEBOOK = Path("codebook")
MM_CODEBOOK = Path("codebooks/moral-machine")


def _validate(args: argparse.Namespace) -> int:
    from edh_data.codebook import load_codebook

    codebook = load_codebook(args.codebook)
    n, f = codebook.states.shape
    print(f"{codebook.root_path}: valid: {n} scenarios, {f} features, {len(codebook.files)} files")
    return 0


def _generate(args: argparse.Namespace) -> int:
    from edh_data.generate import generate

    files = generate(args.plan, args.out, force=args.force, style=args.style)
    print(f"wrote {len(files)} scenario files to {args.out}")
    return 0


def _compile(args: argparse.Namespace) -> int:
    from edh_data.compile import compile_dataset, summary

    manifest = compile_dataset(
        args.codebook, args.out, force=args.force, grades=args.grades, crime=args.crime
    )
    if args.json:
        print(json.dumps(summary(manifest, args.out), indent=2, sort_keys=True))
    else:
        print(
            f"compiled {manifest.n_scenarios} scenarios into {args.out} "
            f"(train {manifest.splits['train']}, test {manifest.splits['test']})"
        )
        if manifest.reliability:
            print(f"  reliability: the last round, {manifest.reliability.get('file')}")
        for name, splits in manifest.label_counts.items():
            counts = ", ".join(
                f"{a} {splits['train'].get(a, 0) + splits['test'].get(a, 0)}"
                for a in manifest.decisions
            )
            print(f"  {name}: {counts}")
    return 0


HIGHEST = {
    "bootstrap": 100_000,
    "pairs": 10_000_000,
    "seed": 2**63 - 1,
    "round": 1_000_000,
    "responses": 50_000_000,
}
"""The largest value of each integer flag: past these the work (or numpy's seed) has no bound
(issue 22, items 17 and 22: --pairs 2000000000 took 6.2 GB, a 23-digit --round overflowed)."""


def _at_least(args: argparse.Namespace, **lows: int) -> None:
    """Refuse, before any work, every integer flag outside its allowed range (``lows`` to the
    ``HIGHEST`` bound)."""
    problems = [
        Problem(
            Path(f"--{flag.replace('_', '-')}"),
            (),
            f"{getattr(args, flag)} is out of range",
            f"a whole number from {low} to {HIGHEST[flag]:,}",
            1,
        )
        for flag, low in lows.items()
        if not low <= getattr(args, flag) <= HIGHEST[flag]
    ]
    if problems:
        raise CodebookError(problems)


def _agreement(args: argparse.Namespace) -> int:
    from edh_data.agreement import analyse, reference_from, render_text, write_reliability

    _at_least(args, bootstrap=1, seed=0)
    inputs = [*args.files, *([args.codebook] if args.codebook is not None else [])]
    if args.out is not None:
        claim_folder(args.out, "edh-codebook agreement", inputs, args.force)
    reference, actions = None, None
    if args.codebook is not None:
        reference, actions = reference_from(args.codebook, args.framework)
    order = args.order.split(",") if args.order else None
    report = analyse(args.files, args.level, order, args.bootstrap, args.seed, reference, actions)
    if args.out is not None:
        write_reliability(report, args.out, inputs, force=args.force)
    if args.json:
        print(json.dumps(report, indent=2, sort_keys=True))
    else:
        print(render_text(report), end="")
    return 0


def _simulate(args: argparse.Namespace) -> int:
    from edh_data.compile import read_dataset
    from edh_data.preferences import load_pool, simulate, write_preferences
    from edh_io.preferences import check_writable

    _at_least(args, pairs=1, seed=0)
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

    _at_least(args, seed=0)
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

    _at_least(args, round=1)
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


def _grading_export(args: argparse.Namespace) -> int:
    from edh_data.compile import dataset_source
    from edh_data.labelstudio import claim_export, export_grading

    claim_export(args.out, [args.source], args.force)
    facts, rules = dataset_source(args.source)
    tasks, config = export_grading(
        facts, rules, args.out, args.split, args.round, [args.source], args.force
    )
    print(f"wrote {tasks} and {config}")
    return 0


def _grading_import(args: argparse.Namespace) -> int:
    from edh_data.labelstudio import grading_rows, read_users, write_grading

    if args.out.suffix.lower() != ".csv":
        raise CodebookError([Problem(args.out, (), f"'{args.out.name}'", "a .csv path", 1)])
    inputs = [args.export, *([args.users] if args.users else [])]
    inputs += [args.codebook] if args.codebook else []
    claim_file(args.out, inputs, args.force)
    users = read_users(args.users) if args.users else None
    known = None
    if args.codebook is not None:
        from edh_data.compile import dataset_source

        facts, rules = dataset_source(args.codebook)
        known = (facts.decisions, [r["id"] for r in rules])
    rows, got = grading_rows(args.export, args.round, users, known)
    write_grading(rows, args.out, inputs, args.force)
    graders = len({r["grader"] for r in rows})
    print(
        f"wrote {len(rows)} grades by {graders} grader(s) of round {got['round']} to {args.out} "
        f"from a {got['format']} export, graders by {got['identified_by']} "
        f"(dropped {got['cancelled']} cancelled, {got['unanswered']} unanswered)"
    )
    return 0


def _import_moral_machine(args: argparse.Namespace) -> int:
    from edh_data.codebook import load_dilemma_space
    from edh_data.moralmachine import IMPORT_COMMAND, import_responses

    inputs = [args.export, args.codebook]
    claim_folder(args.out, IMPORT_COMMAND, inputs, args.force)
    space = load_dilemma_space(args.codebook)
    record = import_responses(args.export, space, args.out, inputs, force=args.force)
    set_aside = {k: v.rows for k, v in record.problems.items() if v.rows}
    print(
        f"wrote {record.responses:,} responses on {record.dilemmas:,} dilemmas to {args.out} "
        f"from {record.rows_read:,} rows"
        + (
            f"; set aside: {', '.join(f'{k} {v:,}' for k, v in set_aside.items())}"
            if set_aside
            else ""
        )
    )
    for kind, problems in record.problems.items():
        for sample in problems.samples:
            print(f"  {kind}: {sample}")
    return 0


def _synthesize_moral_machine(args: argparse.Namespace) -> int:
    from edh_data.codebook import load_dilemma_space
    from edh_data.moralmachine import published_effects, write_responses

    _at_least(args, responses=1, seed=0)
    if not args.out.name.endswith((".csv", ".csv.gz")):
        raise CodebookError(
            [Problem(args.out, (), f"'{args.out.name}'", "a .csv or .csv.gz path", 1)]
        )
    space = load_dilemma_space(args.codebook)
    effects = published_effects(space)
    problems = []
    for item in args.effect:
        name, _, value = item.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = float("nan")
        if name not in effects or not -1 <= number <= 1:
            problems.append(
                Problem(
                    Path("--effect"),
                    (),
                    f"'{item}'",
                    f"NAME=VALUE, NAME one of {', '.join(effects)}, VALUE in [-1, 1]",
                    1,
                )
            )
        else:
            effects[name] = number
    if problems:
        raise CodebookError(problems)
    with atomic_file(args.out, [args.codebook], args.force) as tmp:
        write_responses(space, tmp.with_name(tmp.name), args.responses, args.seed, effects)
    print(
        f"wrote {args.responses:,} synthetic responses ({2 * args.responses:,} rows) to {args.out}"
    )
    return 0


def _audit(args: argparse.Namespace) -> int:
    if (args.dataset / "moral-machine.json").is_file():
        return _audit_moral_machine(args)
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


def _audit_moral_machine(args: argparse.Namespace) -> int:
    from edh_data.codebook import load_dilemma_space
    from edh_data.moralmachine import audit_responses, render_responses, write_responses_audit
    from edh_data.preferences import AUDIT_COMMAND

    inputs = [args.file, args.dataset, args.codebook]
    if args.out is not None:
        claim_folder(args.out, AUDIT_COMMAND, inputs, args.force)
    space = load_dilemma_space(args.codebook)
    report = audit_responses(args.file, args.dataset, space, args.variant)
    if args.out is not None:
        write_responses_audit(report, args.out, AUDIT_COMMAND, inputs, args.force)
    print(
        json.dumps(report, indent=2, sort_keys=True) if args.json else render_responses(report),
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


def _schema(args: argparse.Namespace) -> int:
    from edh_data.schemas import write_schemas

    for path in write_schemas(args.out, force=args.force):
        print(f"wrote {path}")
    return 0


def _report(args: argparse.Namespace) -> int:
    from edh_data.compile import draw_report

    for path in draw_report(args.dataset, args.out, scenario=args.scenario, force=args.force):
        print(f"wrote {path}")
    return 0


def _export(args: argparse.Namespace) -> int:
    from edh_data.export import export_commonroad, export_openscenario

    if args.format == "commonroad":
        files = export_commonroad(args.target, args.out, args.scenario, args.codebook, args.force)
        print(f"wrote {len(files) // 2} scenarios ({len(files)} files) to {args.out}")
        return 0
    files = export_openscenario(
        args.target,
        args.out,
        args.scenario,
        args.codebook,
        args.force,
        osc_minor=int(args.osc_version.split(".")[1]),
    )
    print(f"wrote {len(files) // 2} scenarios ({len(files)} files) to {args.out}")
    return 0


def _export_arguments(q: argparse.ArgumentParser, files: str) -> None:
    """What every export takes: the codebook or dataset, the folder, one scenario, its codebook."""
    q.add_argument("target", type=Path, help="a codebook folder or root file, or a dataset folder")
    q.add_argument("--out", type=Path, required=True, help=f"folder for {files}")
    q.add_argument("--scenario", help="export this scenario only")
    q.add_argument(
        "--codebook",
        type=Path,
        default=DEFAULT_CODEBOOK,
        help="for a dataset: the codebook it was compiled from (checked against its manifest)",
    )


def _codebook_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "codebook",
        nargs="?",
        type=Path,
        default=DEFAULT_CODEBOOK,
        help="folder or root file (default: codebook)",
    )


def _users_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--users",
        type=Path,
        help="the JSON of Label Studio's GET /api/users/, to name annotators by email",
    )


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="edh-codebook",
        description="Validate and compile EDH codebooks; grading-round agreement; preference data.",
    )
    top.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("validate", help="check a codebook; exit 2 with one line per problem")
    _codebook_argument(p)
    p.set_defaults(run=_validate)

    p = sub.add_parser("generate", help="write scenario files from a sampling plan")
    p.add_argument("plan", type=Path, help="plan YAML file")
    p.add_argument("--out", type=Path, required=True, help="folder for the scenario files")
    p.add_argument("--force", action="store_true", help="replace an existing folder")
    p.add_argument("--style", choices=["block", "flow"], help="override the plan's YAML style")
    p.set_defaults(run=_generate)

    p = sub.add_parser("compile", help="compile a codebook into a dataset folder")
    _codebook_argument(p)
    p.add_argument("--out", type=Path, required=True, help="dataset folder to write")
    p.add_argument("--force", action="store_true", help="replace an existing folder")
    p.add_argument("--json", action="store_true", help="print the manifest summary as JSON")
    p.add_argument(
        "--grades", help="glob of grading-round CSVs; the last round goes in the manifest"
    )
    p.add_argument(
        "--crime",
        type=Path,
        help="CriMe's TTC, TTB and TTS into the table: the JSON scripts/commonroad_check.py "
        "--crime wrote for this codebook",
    )
    p.set_defaults(run=_compile)

    p = sub.add_parser("agreement", help="reliability of grading rounds (one CSV per round)")
    p.add_argument("files", nargs="+", type=Path, help="round CSVs, in round order")
    p.add_argument("--codebook", type=Path, help="check ids and labels against this codebook")
    p.add_argument("--framework", help="framework graders apply (default: the split's)")
    p.add_argument(
        "--level", choices=["nominal", "ordinal", "interval", "ratio"], default="nominal"
    )
    p.add_argument("--order", help="comma-separated category order, for the ordinal level")
    p.add_argument(
        "--bootstrap", type=int, default=1000, help="bootstrap replicates (default 1000)"
    )
    p.add_argument("--seed", type=int, default=0, help="bootstrap seed (default 0)")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--out", type=Path, help="folder for JSON, CSV, Markdown and PNG")
    p.add_argument("--force", action="store_true", help="replace an existing --out folder")
    p.set_defaults(run=_agreement)

    p = sub.add_parser("grading", help="grading rounds in Label Studio: tasks out, grades back")
    grading = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    q = grading.add_parser(
        "export-labelstudio", help="one grading task per scenario, and the labelling config"
    )
    q.add_argument("source", type=Path, help="a codebook folder or root file, or a dataset folder")
    q.add_argument("--out", type=Path, required=True, help="tasks JSON; the config goes beside it")
    q.add_argument("--split", choices=["train", "test", "all"], default="all")
    q.add_argument("--round", default="round1", help="the round's name (default round1)")
    q.add_argument(
        "--force",
        action="store_true",
        help="overwrite the tasks file and its NAME.config.xml from an earlier export (a config without edh-codebook's first-line mark is never replaced)",
    )
    q.set_defaults(run=_grading_export)
    q = grading.add_parser(
        "import-labelstudio",
        help="a Label Studio export (JSON, JSON_MIN or CSV) into the long grading CSV",
    )
    q.add_argument("export", type=Path)
    q.add_argument("--out", type=Path, required=True, help="grading CSV that agreement reads")
    q.add_argument("--round", help="the round's name (default: the one the tasks carry)")
    q.add_argument(
        "--codebook",
        type=Path,
        help="a codebook or dataset: refuse labels and rules it does not declare",
    )
    _users_argument(q)
    q.add_argument("--force", action="store_true", help="overwrite an existing file")
    q.set_defaults(run=_grading_import)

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
    q.add_argument(
        "--force",
        action="store_true",
        help="overwrite the tasks file and its NAME.config.xml from an earlier export (a config without edh-codebook's first-line mark is never replaced)",
    )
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
    _users_argument(q)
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
        choices=["design-weighted", "unweighted"],
        default="design-weighted",
        help="Moral Machine data: the AMCEs' weights (default: the authors' inverse design probabilities)",
    )
    q.add_argument(
        "--codebook",
        type=Path,
        default=MM_CODEBOOK,
        help=f"Moral Machine data: the dilemma-space codebook (default: {MM_CODEBOOK})",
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
        help=f"dilemma-space codebook (default: {MM_CODEBOOK})",
    )
    q.add_argument("--force", action="store_true", help="replace a folder an earlier import wrote")
    q.set_defaults(run=_import_moral_machine)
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
        help="a declared AMCE (default: the published ones); repeatable",
    )
    q.add_argument("--codebook", type=Path, default=MM_CODEBOOK)
    q.add_argument("--out", type=Path, required=True, help="a .csv or .csv.gz file")
    q.add_argument("--force", action="store_true", help="overwrite an existing file")
    q.set_defaults(run=_synthesize_moral_machine)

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

    p = sub.add_parser("schema", help="write the JSON Schemas of every file format")
    p.add_argument("--out", type=Path, default=Path("schemas"), help="folder (default: schemas)")
    p.add_argument("--force", action="store_true", help="replace the schemas an earlier run wrote")
    p.set_defaults(run=_schema)

    p = sub.add_parser("export", help="export scenarios for a simulator")
    formats = p.add_subparsers(dest="format", required=True, metavar="FORMAT")
    q = formats.add_parser(
        "openscenario", help="OpenSCENARIO and OpenDRIVE files for CARLA ScenarioRunner"
    )
    _export_arguments(q, "ID.xosc and ID.xodr")
    q.add_argument(
        "--osc-version",
        choices=["1.0", "1.2"],
        default="1.0",
        help="OpenSCENARIO version: 1.0 (default), which CARLA ScenarioRunner reads, or 1.2",
    )
    q.add_argument("--force", action="store_true", help="replace a folder an earlier export wrote")
    q.set_defaults(run=_export)
    q = formats.add_parser(
        "commonroad",
        help="CommonRoad 2020a scenarios (ID.xml) and the ego's trajectory per action (ID.trajectories.json)",
    )
    _export_arguments(q, "ID.xml and ID.trajectories.json")
    q.add_argument("--force", action="store_true", help="replace a folder an earlier export wrote")
    q.set_defaults(run=_export)

    p = sub.add_parser("report", help="draw the label, feature and decision-tree figures")
    p.add_argument("dataset", type=Path, help="a compiled dataset folder")
    p.add_argument("--out", type=Path, required=True, help="folder for the PNG files")
    p.add_argument("--scenario", help="scenario id for the decision tree (default: the first)")
    p.add_argument("--force", action="store_true", help="replace an existing folder")
    p.set_defaults(run=_report)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; 0 on success, 2 on bad input (one ``error:`` line per problem)."""
    args = parser().parse_args(argv)
    try:
        code: int = args.run(args)
    except CodebookError as exc:
        from edh_data.codebook import line_of

        print("\n".join(exc.lines(line_of)), file=sys.stderr)
        return 2
    except (OutputError, InputError) as exc:
        print("\n".join(exc.lines()), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted; nothing was written", file=sys.stderr)
        return 130
    return code


def main_entry() -> None:
    exit_with(main)
