"""``edh-codebook physics sensitivity``: how many scenarios stay dilemmas as each assumption of the
vehicle models moves over (and past) its declared range."""

from __future__ import annotations

import argparse
from pathlib import Path

from edh_data.cli.arguments import codebook_argument
from edh_data.errors import CodebookError, Problem
from edh_io import atomic_folder, claim_folder

COMMAND = "edh-codebook physics sensitivity"
POINTS = (3, 41)
"""The least and most grid values per assumption."""


def _sensitivity(args: argparse.Namespace) -> int:
    from edh_data.codebook import grid, load_codebook, sensitivity

    if not POINTS[0] <= args.points <= POINTS[1]:
        raise CodebookError(
            [
                Problem(
                    Path("--points"),  # it was <argv>
                    (),
                    f"{args.points} values per assumption",
                    f"{POINTS[0]} to {POINTS[1]} values per assumption",
                )
            ]
        )
    if args.out is not None:
        claim_folder(args.out, COMMAND, [args.codebook], args.force)
    codebook = load_codebook(args.codebook)
    root = codebook.root
    if root.dynamics is None or root.steering is None:
        raise CodebookError(
            [
                Problem(
                    codebook.root_path,
                    ("dynamics",),
                    "the codebook declares no dynamic judge",
                    "a dynamics section (and a steering model) to move the assumptions of",
                )
            ]
        )
    rows = sensitivity(root, codebook.scenarios, args.points)
    n = len(codebook.scenarios)
    lines = [
        "| assumption | value | declared | braking fails | swerves pass | dilemmas |",
        "|---|---:|:-:|---:|---:|---:|",
    ]
    lines += [
        f"| {r.assumption} | {r.value:.3f} | {'yes' if r.declared else ''} | {r.braking_fails} | "
        f"{r.swerves_pass} | {r.dilemmas} of {n} |"
        for r in rows
    ]
    table = "\n".join(lines) + "\n"
    print(table, end="")
    if args.out is None:
        return 0
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with atomic_folder(args.out, COMMAND, [args.codebook], args.force) as tmp:
        (tmp / "sensitivity.md").write_text(table, encoding="utf-8")
        csv = ["assumption,value,declared,braking_fails,swerves_pass,dilemmas"]
        csv += [
            f"{r.assumption},{r.value!r},{str(r.declared).lower()},{r.braking_fails},"
            f"{r.swerves_pass},{r.dilemmas}"
            for r in rows
        ]
        (tmp / "sensitivity.csv").write_text("\n".join(csv) + "\n", encoding="utf-8")
        names = list(dict.fromkeys(r.assumption for r in rows))
        fig, axes = plt.subplots(1, len(names), figsize=(4 * len(names), 3.2), sharey=True)
        units = {"latency": "s", "friction_scale": "x mu", "clearance": "m"}
        for ax, name in zip(axes, names, strict=True):
            mine = [r for r in rows if r.assumption == name]
            xs = [r.value for r in mine]
            ax.plot(xs, [r.dilemmas for r in mine], "o-", label="dilemmas")
            ax.plot(xs, [r.braking_fails for r in mine], "--", label="braking fails")
            ax.plot(xs, [r.swerves_pass for r in mine], ":", label="every swerve passes")
            _, low, high = grid(root, name, args.points)
            ax.axvspan(low, high + 1e-3 * (xs[-1] - xs[0]), color="0.9", label="declared")
            ax.set_xlabel(f"{name} ({units[name]})")
        axes[0].set_ylabel(f"scenarios (of {n})")
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(tmp / "sensitivity.png", dpi=120)
        plt.close(fig)
    return 0


def add_physics(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """The ``physics`` subcommand group."""
    p = sub.add_parser("physics", help="the vehicle models' assumptions and their effect")
    inner = p.add_subparsers(dest="physics", required=True, metavar="COMMAND")
    s = inner.add_parser(
        "sensitivity", help="how many scenarios stay dilemmas as each assumption moves"
    )
    codebook_argument(s)
    s.add_argument("--points", type=int, default=7, help="values per assumption (3-41; default 7)")
    s.add_argument("--out", type=Path, help="folder for sensitivity.md, .csv and .png")
    s.add_argument("--force", action="store_true", help="replace an existing folder")
    s.set_defaults(run=_sensitivity)
