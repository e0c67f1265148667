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
from edh_data.errors import CodebookError

DEFAULT_CODEBOOK = Path("codebook")


def _validate(args: argparse.Namespace) -> int:
    from edh_data.loader import load_codebook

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
    from edh_data.dataset import compile_dataset, summary

    manifest = compile_dataset(args.codebook, args.out, force=args.force, grades=args.grades)
    if args.json:
        print(json.dumps(summary(manifest, args.out), indent=2, sort_keys=True))
    else:
        print(
            f"compiled {manifest.n_scenarios} scenarios into {args.out} "
            f"(train {manifest.splits['train']}, test {manifest.splits['test']})"
        )
        for name, splits in manifest.label_counts.items():
            counts = ", ".join(
                f"{a} {splits['train'].get(a, 0) + splits['test'].get(a, 0)}"
                for a in manifest.decisions
            )
            print(f"  {name}: {counts}")
    return 0


def _agreement(args: argparse.Namespace) -> int:
    from edh_data.reliability import analyse, reference_from
    from edh_data.reliability_report import render_text, write_reliability

    reference, actions = None, None
    if args.codebook is not None:
        reference, actions = reference_from(args.codebook, args.framework)
    order = args.order.split(",") if args.order else None
    report = analyse(args.files, args.level, order, args.bootstrap, args.seed, reference, actions)
    if args.out is not None:
        write_reliability(report, args.out, force=args.force)
    if args.json:
        print(json.dumps(report, indent=2, sort_keys=True))
    else:
        print(render_text(report), end="")
    return 0


def _schema(args: argparse.Namespace) -> int:
    from edh_data.schemas import write_schemas

    for path in write_schemas(args.out):
        print(f"wrote {path}")
    return 0


def _report(args: argparse.Namespace) -> int:
    from edh_data.report import draw_report

    for path in draw_report(args.dataset, args.out, scenario=args.scenario, force=args.force):
        print(f"wrote {path}")
    return 0


def _codebook_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "codebook",
        nargs="?",
        type=Path,
        default=DEFAULT_CODEBOOK,
        help="folder or root file (default: codebook)",
    )


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="edh-codebook", description=__doc__.split("\n")[0])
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

    p = sub.add_parser("schema", help="write the JSON Schemas of every file format")
    p.add_argument("--out", type=Path, default=Path("schemas"), help="folder (default: schemas)")
    p.set_defaults(run=_schema)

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
        for line in exc.lines():
            print(line, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted; nothing was written", file=sys.stderr)
        return 130
    return code


def main_entry() -> None:
    sys.exit(main())
