"""``edh-codebook preferences import-moral-machine``, ``synthesize-moral-machine``, and the audit of an
imported folder: the Moral Machine's responses."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from edh_data.cli.arguments import (
    at_least,
)
from edh_data.errors import CodebookError, Problem
from edh_io import atomic_file, claim_folder


def import_moral_machine(args: argparse.Namespace) -> int:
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
    differ = {k: v.responses for k, v in record.row_fields_differ.items() if v.responses}
    if differ:
        print(
            "kept, with rows that differ in a row field: "
            + ", ".join(f"{k} {v:,}" for k, v in differ.items())
        )
    return 0


def _countries(
    items: list[str], effects: dict[str, float], problems: list[Problem]
) -> dict[str, dict[str, float]] | None:
    """``--country CODE[:NAME=VALUE,...]`` -> code -> its own effects; problems appended."""
    expected = (
        f"CODE or CODE:NAME=VALUE,..., CODE three capitals (each once), NAME one of "
        f"{', '.join(effects)} (each once), VALUE in [-1, 1]"
    )
    out: dict[str, dict[str, float]] = {}
    for item in items:
        code, _, rest = item.partition(":")
        own: dict[str, float] = {}
        ok = len(code) == 3 and code.isascii() and code.isupper() and code not in out
        for part in filter(None, rest.split(",")):
            name, _, value = part.partition("=")
            try:
                number = float(value)
            except ValueError:
                number = float("nan")
            ok = ok and name in effects and name not in own and -1 <= number <= 1
            own[name] = number
        if not ok:
            problems.append(Problem(Path("--country"), (), f"'{item[:80]}'", expected, 1))
        out[code] = own
    return out or None


def synthesize_moral_machine(args: argparse.Namespace) -> int:
    from edh_data.codebook import load_dilemma_space
    from edh_data.moralmachine import reference_effects, write_responses

    at_least(args, responses=1, seed=0)
    if not args.out.name.endswith((".csv", ".csv.gz")):
        raise CodebookError(
            [Problem(args.out, (), f"'{args.out.name}'", "a .csv or .csv.gz path", 1)]
        )
    space = load_dilemma_space(args.codebook)
    effects = reference_effects(space)
    problems = []
    seen: set[str] = set()
    for item in args.effect:
        name, _, value = item.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = float("nan")
        if name in seen:  # a second value would silently replace the first
            problems.append(
                Problem(Path("--effect"), (), f"'{name}' a second time", "each effect once", 1)
            )
            continue
        seen.add(name)
        if name not in effects:
            what = f"'{item}': no effect named '{name}'"
            problems.append(
                Problem(
                    Path("--effect"),
                    (),
                    what,
                    f"NAME=VALUE, NAME one of {', '.join(effects)}, VALUE in [-1, 1]",
                    1,
                )
            )
        elif not -1 <= number <= 1:  # NaN too: no comparison holds
            problems.append(
                Problem(
                    Path("--effect"),
                    (),
                    f"'{item}': the value '{value}' is not a number from -1 to 1"
                    if value
                    else f"'{item}': no =VALUE",
                    f"{name}=VALUE, VALUE a finite number in [-1, 1] (an AMCE)",
                    1,
                )
            )
        else:
            effects[name] = number
    countries = _countries(args.country, effects, problems)
    if problems:
        raise CodebookError(problems)
    with atomic_file(args.out, [args.codebook], args.force) as tmp:
        write_responses(
            space,
            tmp.with_name(tmp.name),
            args.responses,
            args.seed,
            effects,
            countries=countries,
            law_in_passenger_dilemmas=args.law_in_passenger_dilemmas,
        )
    print(
        f"wrote {args.responses:,} synthetic responses ({2 * args.responses:,} rows) to {args.out}"
    )
    return 0


def audit_moral_machine(args: argparse.Namespace) -> int:
    from edh_data.codebook import load_dilemma_space
    from edh_data.moralmachine import (
        audit_responses,
        check_by,
        check_clustering,
        cluster_groups,
        cluster_summary,
        render_responses,
        write_responses_audit,
    )
    from edh_data.preferences import AUDIT_COMMAND

    if args.variant == "actual-weights":
        # the authors compute actual weights for the nine main effects of the whole sample only
        for flag, given in (
            ("--by", args.by is not None),
            ("--characters", args.characters),
            ("--weights", args.weights is not None),
        ):
            if given:
                raise CodebookError(
                    [
                        Problem(
                            Path("--variant"),
                            (),
                            f"actual-weights with {flag}",
                            "actual-weights alone (GetMainEffectSizesActualWeights estimates the "
                            "nine main effects of the whole sample)",
                            1,
                        )
                    ]
                )
    for flag, given, needs in (  # each was ignored silently without the flag it qualifies
        ("--min-respondents", args.min_respondents != 100 and args.by is None, "--by COLUMN"),
        ("--linkage", args.linkage != "ward" and args.clusters is None, "--clusters K"),
    ):
        if given:
            raise CodebookError(
                [
                    Problem(
                        Path(flag),
                        (),
                        f"{flag} without {needs.split()[0]}",
                        f"{needs} beside it",
                        1,
                    )
                ]
            )
    if args.by is not None:
        check_by(args.by, args.min_respondents)
    if args.weights is not None and args.by is not None:
        raise CodebookError(
            [Problem(Path("--weights"), (), "with --by", "--weights or --by, not both", 1)]
        )
    population = None
    if args.weights is not None:
        from edh_data.moralmachine import load_population

        population = (load_population(args.weights), args.weights)
    if args.clusters is not None:
        if args.by is None:
            raise CodebookError(
                [Problem(Path("--clusters"), (), f"{args.clusters}", "--by COLUMN beside it", 1)]
            )
        check_clustering(args.linkage, args.clusters)
    inputs = [args.file, args.dataset, args.codebook, *([args.weights] if args.weights else [])]
    if args.out is not None:
        claim_folder(args.out, AUDIT_COMMAND, inputs, args.force)
    space = load_dilemma_space(args.codebook)
    by = None if args.by is None else (args.by, args.min_respondents)
    report = audit_responses(
        args.file, args.dataset, space, args.variant, by, args.characters, population
    )
    clusters = None
    if args.clusters is not None:
        names = list(report["effects"])
        clusters = cluster_groups(report["grouped"], names, args.linkage, args.clusters)
        report["grouped"]["clusters"] = cluster_summary(clusters)
    if args.out is not None:
        write_responses_audit(report, args.out, AUDIT_COMMAND, inputs, args.force, clusters)
    print(
        json.dumps(report, indent=2, sort_keys=True) if args.json else render_responses(report),
        end="\n" if args.json else "",
    )
    return 0
