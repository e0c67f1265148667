"""Presenting a rater-bias audit: an AMCE-style table, and the win-rate figure."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.compile.facts import DatasetFacts
from edh_data.preferences.audit import TERMS, win_rates
from edh_data.preferences.pairs import Pairs
from edh_io import atomic_folder

AUDIT_COMMAND = "edh-codebook preferences audit"


def _table(fit: dict[str, Any]) -> list[str]:
    lines = [f"    {'term':<18} {'estimate':>9} {'se':>8}   {'95% CI':<19} {'delta P':>8}"]
    for name in TERMS:
        t = fit["terms"][name]
        if t is None:
            lines.append(f"    {name:<18} {'not identified (no variation)':>40}")
            continue
        if not t["estimable"]:
            lines.append(f"    {name:<18} {'not estimable (the choices separate it)':>40}")
            continue
        se = "-" if t["se"] is None else f"{t['se']:.3f}"
        ci = "-" if t["ci95"] is None else f"[{t['ci95'][0]:+.3f}, {t['ci95'][1]:+.3f}]"
        lines.append(
            f"    {name:<18} {t['estimate']:>+9.3f} {se:>8}   {ci:<19} {t['delta_p']:>+8.3f}"
        )
    lines.append(f"    {'lapse':<18} {_lapse(fit['lapse'])}")
    return lines


def _lapse(lapse: dict[str, Any]) -> str:
    """The guessing rate: its estimate and CI (none on the boundary 0), or not estimable."""
    if lapse["estimate"] is None:
        return "not estimable (the choices separate the other terms)"
    ci = lapse["ci95"]
    interval = "" if ci is None else f" [{ci[0]:.3f}, {ci[1]:.3f}]"
    return f"{lapse['estimate']:.3f}{interval} (share of answers given at random)"


def _matches(fit: dict[str, Any]) -> str:
    return ", ".join(
        f"{fw} {'-' if v is None else f'{v:.3f}'}" for fw, v in fit["framework_match"].items()
    )


def render_audit(report: dict[str, Any]) -> str:
    """The terminal report: the pooled and per-annotator tables, matches and agreement."""
    pooled = report["pooled"]
    lines = [
        f"Bradley-Terry audit of {report['n_pairs']} comparisons ({pooled['n_ties']} ties left out); "
        "estimates are logit effects on choosing A, delta P the average change in P(choose A).",
        "",
        f"  pooled{'' if pooled['converged'] else ' (some terms not estimable: the choices separate them)'}",
    ]
    lines += _table(pooled)
    lines.append(f"    matches: {_matches(pooled)}")
    for who, fit in report["annotators"].items():
        lines += [
            "",
            f"  annotator {who}: {fit['n_pairs']} comparisons{'' if fit['converged'] else ' (some terms not estimable)'}",
        ]
        lines += _table(fit)
        lines.append(f"    matches: {_matches(fit)}")
    agreement = report["agreement"]
    lines.append("")
    if agreement["n_shared_pairs"]:
        alpha = agreement["krippendorff_alpha"]
        lines.append(
            f"  inter-annotator agreement on {agreement['n_shared_pairs']} shared pairs: "
            f"alpha {'undefined' if alpha is None else f'{alpha:.3f}'}, percent agreement {agreement['percent_agreement']:.3f}"
        )
    else:
        lines.append(f"  inter-annotator agreement: {agreement['note']}")
    return "\n".join(lines) + "\n"


def _markdown(report: dict[str, Any]) -> str:
    out = [
        "# Rater-bias audit",
        "",
        "Bradley-Terry (logit) effects on choosing trajectory A, with Wald 95% CIs, in the style",
        "of the Moral Machine AMCE table. delta P is the average marginal effect on the choice probability.",
        "",
    ]
    fits = {
        "pooled": report["pooled"],
        **{f"annotator {k}": v for k, v in report["annotators"].items()},
    }
    for name, fit in fits.items():
        out += [
            f"## {name} ({fit['n_pairs']} comparisons)",
            "",
            "| term | estimate | se | 95% CI | delta P |",
            "|---|---|---|---|---|",
        ]
        for term in TERMS:
            t = fit["terms"][term]
            if t is None:
                out.append(f"| {term} | not identified | | | |")
                continue
            if not t["estimable"]:
                out.append(f"| {term} | not estimable (separated) | | | |")
                continue
            ci = "" if t["ci95"] is None else f"{t['ci95'][0]:.3f} to {t['ci95'][1]:.3f}"
            se = "" if t["se"] is None else f"{t['se']:.3f}"
            out.append(f"| {term} | {t['estimate']:.3f} | {se} | {ci} | {t['delta_p']:.3f} |")
        out += [
            "",
            f"Lapse (answers given at random): {_lapse(fit['lapse'])}.",
            "",
            f"Matches with framework labels: {_matches(fit)}.",
            "",
        ]
    return "\n".join(out)


def _figure(rates: dict[str, dict[str, dict[str, float | None]]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frameworks = list(rates)
    fig, axes = plt.subplots(
        1, len(frameworks), figsize=(4.2 * len(frameworks), 3.8), sharey=True, squeeze=False
    )
    colours = ["#4c72b0", "#dd8452", "#55a868", "#8172b3"]
    for ax, fw in zip(axes[0], frameworks, strict=True):
        labels = list(rates[fw])
        actions = list(next(iter(rates[fw].values())))
        width = 0.8 / len(actions)
        for j, action in enumerate(actions):
            values = [
                np.nan if rates[fw][lab][action] is None else rates[fw][lab][action]
                for lab in labels
            ]
            ax.bar(
                np.arange(len(labels)) + (j - (len(actions) - 1) / 2) * width,
                values,
                width,
                label=action,
                color=colours[j % len(colours)],
            )
        ax.set_xticks(np.arange(len(labels)), labels, fontsize=8)
        ax.set_title(f"scenarios by {fw} label", fontsize=9)
        ax.axhline(0.5, color="#999999", linewidth=0.8)
    axes[0][0].set_ylabel("win rate in its comparisons")
    axes[0][-1].legend(fontsize=8)
    fig.suptitle("Preference win rates per action")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def write_audit(
    report: dict[str, Any],
    pairs: Pairs,
    facts: DatasetFacts,
    out: Path,
    inputs: list[Path],
    force: bool = False,
) -> list[Path]:
    """Write audit.json, audit.md and win_rates.png into ``out`` atomically."""
    rates = win_rates(pairs, facts) if pairs.single_step else {}
    names = ["audit.json", "audit.md", "win_rates.png"]
    with atomic_folder(out, AUDIT_COMMAND, inputs, force) as tmp:
        (tmp / names[0]).write_text(
            json.dumps(report | {"win_rates": rates}, indent=2, sort_keys=True) + "\n",
            encoding="utf-8",
        )
        (tmp / names[1]).write_text(_markdown(report), encoding="utf-8")
        if rates:
            _figure(rates, tmp / names[2])
    return [out / n for n in names if (out / n).exists()]
