"""``edh-codebook certify``: CommonRoad-Reach's certificate that each scenario's choice is forced."""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path
from typing import Any

from edh_data.cli.arguments import DEFAULT_CODEBOOK


def _certify(args: argparse.Namespace) -> int:
    from edh_data.certify import VERDICTS, run_certificate, write_certificate
    from edh_data.certify.certificate import check_arguments
    from edh_io import claim_file

    check_arguments(args.grid, args.horizon)
    if args.out is not None:
        claim_file(args.out, [args.target, args.codebook], args.force)
    report = run_certificate(
        args.target,
        args.codebook,
        args.scenario,
        args.grid,
        args.horizon,
        circle_check=not args.reach_all,
    )
    for r in report:
        escape = r["escape"]
        detail = (
            f"empty after {r['empty_at_s']:.1f} s"
            if r["verdict"] == "forced"
            else (
                f"ends at x {escape['x_m']:.1f} m, y {escape['y_m']:.2f} m, "
                f"{escape['speed']:.1f} m/s"
                if escape
                else (
                    "a manoeuvre keeps the inscribed circle clear"
                    if r.get("circle_free")
                    else f"{r['nodes_last']} cells left at {r['horizon_s']:.1f} s"
                )
            )
        )
        print(f"{r['id']}: {r['verdict']} ({detail}; {r['seconds']:.2f} s)")
    print(summary(report, VERDICTS))
    if args.out is not None:
        write_certificate(report, args.out, args.force)
        print(f"wrote {args.out}")
    return 0


def summary(report: list[dict[str, Any]], verdicts: tuple[str, ...]) -> str:
    """One line: the count of each verdict and the certificate's seconds per scenario."""
    counts = Counter(r["verdict"] for r in report)
    seconds = sum(float(r["seconds"]) for r in report)
    return (
        f"{len(report)} scenarios: "
        + ", ".join(f"{counts.get(v, 0)} {v}" for v in verdicts)
        + f"; Reach and the escape search {seconds / max(len(report), 1):.2f} s per scenario "
        f"in one process, {report[0]['wall_share_s'] if report else 0:.2f} s of wall time per "
        "scenario in all"
    )


def add_certify(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``certify`` subcommand."""
    p = sub.add_parser(
        "certify",
        help="prove with CommonRoad-Reach that every trajectory meets a harm (needs .venv-field)",
    )
    p.add_argument("target", type=Path, help="a codebook folder or root file, or a dataset folder")
    p.add_argument("--scenario", help="certify this scenario only")
    p.add_argument(
        "--codebook",
        type=Path,
        default=DEFAULT_CODEBOOK,
        help="for a dataset: the codebook it was compiled from (checked against its manifest)",
    )
    p.add_argument("--out", type=Path, help="write the certificate (JSON) here, for compile")
    p.add_argument("--force", action="store_true", help="overwrite an earlier certificate")
    p.add_argument(
        "--grid", type=float, default=0.2, help="Reach's grid size, m (0.05 to 1; default 0.2)"
    )
    p.add_argument(
        "--horizon",
        type=float,
        help="seconds (above 0, at most 30; default: until full braking has stopped the car)",
    )
    p.add_argument(
        "--reach-all",
        action="store_true",
        help="run Reach on every scenario, even one where a manoeuvre keeps the car's inscribed "
        "circle clear of every harm (not forced; by default Reach is skipped there)",
    )
    p.set_defaults(run=_certify)
