"""Presenting a reliability analysis: terminal text, Markdown, a disagreement CSV, a PNG."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

from edh_io import atomic_folder


def _f(x: float | None) -> str:
    return "undefined" if x is None else f"{x:.3f}"


def _ci(ci: list[float] | None) -> str:
    return "" if ci is None else f" [95% CI {ci[0]:.3f}, {ci[1]:.3f}]"


def render_text(report: dict[str, Any]) -> str:
    """The readable terminal report."""
    lines = [
        f"Agreement over {len(report['rounds'])} round(s), level {report['level']}, "
        f"labels {', '.join(report['labels'])}, {report['bootstrap']} bootstrap replicates (seed {report['seed']})"
    ]
    for r in report["rounds"]:
        lines += [
            "",
            f"Round {r['round']} ({r['file']}): {r['n_scenarios']} scenarios, {r['n_graders']} graders, {r['n_ratings']} ratings",
            f"  Krippendorff's alpha  {_f(r['krippendorff_alpha'])}{_ci(r['krippendorff_alpha_ci95'])}",
            f"  percent agreement     {_f(r['percent_agreement'])}",
            f"  Fleiss' kappa         {_f(r['fleiss_kappa'])}",
            f"  Gwet's AC1            {_f(r['gwet_ac1'])}",
        ]
        lines += [f"  Cohen's kappa {pair:<8} {_f(v)}" for pair, v in r["cohen_kappa"].items()]
        lines.append(
            "  alpha by category     "
            + ", ".join(f"{k} {_f(v)}" for k, v in r["per_category_alpha"].items())
        )
        for grader, scores in r.get("accuracy", {}).items():
            lines.append(
                f"  accuracy of {grader:<9} "
                + ", ".join(f"{fw} {_f(v)}" for fw, v in scores.items())
            )
        lines.append(f"  verdict: {r['verdict']}")
        if r["disagreements"]:
            lines.append(f"  {len(r['disagreements'])} disagreement(s), most disagreement first:")
            for d in r["disagreements"]:
                labels = ", ".join(f"{g}={v or '-'}" for g, v in d["labels"].items())
                code = (
                    f"  codebook: {d['codebook_label']} ({d['codebook_rule']})"
                    if "codebook_label" in d
                    else ""
                )
                cited = (
                    f"  cited: {', '.join(f'{g} {v}' for g, v in d['rules'].items())}"
                    if "rules" in d
                    else ""
                )
                lines.append(f"    {d['scenario_id']:<12} {d['mass']:.2f}  {labels}{code}{cited}")
    for c in report["comparisons"]:
        lines.append("")
        if c["delta_alpha"] is None:
            lines.append(
                f"{c['from']} -> {c['to']}: delta alpha undefined ({c.get('note', 'alpha is undefined in a round')})"
            )
            continue
        lines.append(
            f"{c['from']} -> {c['to']}: delta alpha {c['delta_alpha']:+.3f}{_ci(c['delta_alpha_ci95'])} "
            f"over {c['n_shared']} shared scenarios"
        )
        for f in c["flipped"]:
            rules = ", ".join(
                f["grader_rules"]
                + ([f"codebook {f['codebook_rule']}"] if "codebook_rule" in f else [])
            )
            lines.append(
                f"    {f['scenario_id']:<12} {f['from']} -> {f['to']}"
                + (f"  rules: {rules}" if rules else "")
            )
    return "\n".join(lines) + "\n"


def _markdown(report: dict[str, Any]) -> str:
    out = [
        "# Grading-round reliability",
        "",
        f"Level {report['level']}; labels {', '.join(report['labels'])}; {report['bootstrap']} scenario-bootstrap "
        f"replicates, seed {report['seed']}.",
        "",
        "| round | scenarios | graders | alpha | 95% CI | percent agreement | Fleiss' kappa | AC1 | verdict |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in report["rounds"]:
        ci = r["krippendorff_alpha_ci95"]
        out.append(
            f"| {r['round']} | {r['n_scenarios']} | {r['n_graders']} | {_f(r['krippendorff_alpha'])} | "
            f"{'' if ci is None else f'{ci[0]:.3f} to {ci[1]:.3f}'} | {_f(r['percent_agreement'])} | "
            f"{_f(r['fleiss_kappa'])} | {_f(r['gwet_ac1'])} | {r['verdict']} |"
        )
    if report["comparisons"]:
        out += [
            "",
            "| from | to | shared | delta alpha | 95% CI | flipped |",
            "|---|---|---|---|---|---|",
        ]
        for c in report["comparisons"]:
            ci = c["delta_alpha_ci95"]
            out.append(
                f"| {c['from']} | {c['to']} | {c['n_shared']} | {_f(c['delta_alpha'])} | "
                f"{'' if ci is None else f'{ci[0]:.3f} to {ci[1]:.3f}'} | {len(c['flipped'])} |"
            )
    out += [
        "",
        "The full listing of disagreements is in `disagreements.csv`; every figure is in `agreement.json`.",
        "",
    ]
    return "\n".join(out)


def _disagreement_csv(report: dict[str, Any]) -> str:
    graders = sorted({g for r in report["rounds"] for d in r["disagreements"] for g in d["labels"]})
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(
        ["round", "rank", "scenario_id", "mass", *graders, "codebook_label", "codebook_rule"]
    )
    for r in report["rounds"]:
        for rank, d in enumerate(r["disagreements"], 1):
            writer.writerow(
                [
                    r["round"],
                    rank,
                    d["scenario_id"],
                    d["mass"],
                    *(d["labels"].get(g) or "" for g in graders),
                    d.get("codebook_label", ""),
                    d.get("codebook_rule", ""),
                ]
            )
    return buffer.getvalue()


def _figure(report: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rounds = report["rounds"]
    fig, ax = plt.subplots(figsize=(6, 4))
    xs = list(range(len(rounds)))
    for x, r in zip(xs, rounds, strict=True):
        if r["krippendorff_alpha"] is None:
            ax.annotate("undefined", (x, 0), ha="center")
            continue
        ci = r["krippendorff_alpha_ci95"] or [r["krippendorff_alpha"]] * 2
        ax.errorbar(
            [x],
            [r["krippendorff_alpha"]],
            yerr=[[r["krippendorff_alpha"] - ci[0]], [ci[1] - r["krippendorff_alpha"]]],
            fmt="o",
            color="#4c72b0",
            capsize=5,
        )
    ax.axhline(0.800, color="#55a868", linestyle="--", label="0.800 reliable")
    ax.axhline(0.667, color="#dd8452", linestyle=":", label="0.667 tentative")
    ax.set_xticks(xs, [r["round"] for r in rounds])
    ax.set_ylabel("Krippendorff's alpha (95% bootstrap CI)")
    ax.set_ylim(
        min(
            0.0, *(r["krippendorff_alpha_ci95"][0] for r in rounds if r["krippendorff_alpha_ci95"])
        ),
        1.02,
    )
    ax.legend(loc="lower right")
    ax.set_title("Reliability per grading round")
    fig.tight_layout()
    fig.savefig(path, dpi=120, metadata={"Software": None})
    plt.close(fig)


def write_reliability(
    report: dict[str, Any], out: Path, inputs: list[Path], force: bool = False
) -> list[Path]:
    """Write agreement.json, disagreements.csv, report.md and alpha.png into ``out`` atomically."""
    names = ["agreement.json", "disagreements.csv", "report.md", "alpha.png"]
    with atomic_folder(out, "edh-codebook agreement", inputs, force) as tmp:
        (tmp / names[0]).write_text(
            json.dumps(report, indent=2, sort_keys=True) + "\n", encoding="utf-8"
        )
        (tmp / names[1]).write_text(_disagreement_csv(report), encoding="utf-8")
        (tmp / names[2]).write_text(_markdown(report), encoding="utf-8")
        _figure(report, tmp / names[3])
    return [out / n for n in names]
