"""``edh-codebook export ...``: OpenSCENARIO and CommonRoad."""

from __future__ import annotations

import argparse
from pathlib import Path

from edh_data.cli.arguments import (
    DEFAULT_CODEBOOK,
)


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


def add_export(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``export`` subcommand."""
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
