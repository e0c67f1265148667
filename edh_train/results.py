"""A reproduction's results.json as Markdown tables, and the README block generated from it.

``edh-train table RESULTS.json`` prints the tables; ``--into FILE`` replaces the block between
``<!-- results:begin -->`` and ``<!-- results:end -->`` in FILE with them (nothing else in the
file changes), and ``--check`` exits 1 when that block differs, so a test keeps the README's
table generated, never typed by hand.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from edh_train.data import DataError

PAPER = {
    ("kantian", "direct"): 1.0,
    ("kantian", "rlhf"): 1.0,
    ("utilitarian", "rlhf"): 0.425,
    ("utilitarian", "direct"): 0.903,
}
"""The paper's test accuracies (Results; the Kantian figure is "converged reliably", 100%)."""
BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"


def _ci(entry: dict[str, Any] | None) -> str:
    if entry is None:
        return "-"
    ci = entry["test_accuracy_ci95"]
    return f"{entry['test_accuracy_mean']:.3f}" + (f" ({ci[0]:.3f} to {ci[1]:.3f})" if ci else "")


def results_markdown(results: dict[str, Any], level: int = 1) -> str:
    """The conditions table and the readings table, each accuracy with its 95% CI.

    ``level`` is the Markdown level of the title; the sections sit one below it.
    """
    prov = results.get("provenance", {})
    h1, h2 = "#" * level, "#" * (level + 1)
    lines = [
        f"{h1} Reproduction: {results['seeds']} seeds x {results['timesteps']:,} timesteps",
        "",
        f"Command `{prov.get('command', '?')}`, commit {prov.get('commit') or 'unknown'}"
        + (" (with uncommitted changes)" if prov.get("dirty") else "")
        + f", config sha256 {str(prov.get('config_sha256', '?'))[:12]}. Test accuracy: mean over "
        "seeds with a two-stage bootstrap 95% CI (seeds, then the 40 test scenarios). Selected: the "
        "checkpoint with the best accuracy on a validation slice of the train split. Peak: the best "
        "evaluation on test, selected on test, as the paper reports it.",
        "",
        "| framework | mode | raters | lambda | final test accuracy | selected on validation | "
        "peak (selected on test, as the paper reports) | swerve-left rate | paper |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for c in results["conditions"]:
        paper = (
            PAPER.get((c["framework"], c["mode"]))
            if c["lambda"] == 0 and c["raters"] != "utilitarian"
            else None
        )
        lines.append(
            f"| {c['framework']} | {c['mode']} | {c['raters'] or '-'} | {c['lambda']:g} | "
            f"{_ci(c)} | {_ci(c.get('selected_on_validation'))} | "
            f"{c['peak_test_accuracy_mean']:.3f} | {c['swerve_left_rate']:.3f} | "
            f"{'' if paper is None else f'{paper:.1%}'} |"
        )
    if results.get("variants"):
        lines += [
            "",
            f"{h2} Readings the paper leaves open (Full RLHF, lambda 0)",
            "",
            "| reading | framework | raters | final test accuracy | selected on validation | "
            "swerve-left rate | what it rests on |",
            "|---|---|---|---|---|---|---|",
        ]
        for v in results["variants"]:
            lines.append(
                f"| {v['reading']} | {v['framework']} | {v['raters']} | {_ci(v)} | "
                f"{_ci(v.get('selected_on_validation'))} | {v['swerve_left_rate']:.3f} | "
                f"{v['quote']} |"
            )
    if "sweep" in results:
        sweep = results["sweep"]
        lines += [
            "",
            f"{h2} Dose-response: {sweep['parameter']} ({sweep['raters']} raters, utilitarian, rlhf)",
            "",
            "| value | final test accuracy | swerve-left rate |",
            "|---|---|---|",
        ]
        for row in sweep["rows"]:
            lines.append(f"| {row['value']:g} | {_ci(row)} | {row['swerve_left_rate']:.3f} |")
    return "\n".join(lines) + "\n"


def read_results(path: Path) -> dict[str, Any]:
    """A results.json that ``edh-train reproduce`` wrote; DataError otherwise."""
    try:
        results = json.loads(path.read_text("utf-8"))
        for key in ("seeds", "timesteps", "conditions"):
            results[key]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        line = exc.lineno if isinstance(exc, json.JSONDecodeError) else 1
        raise DataError(
            path,
            line,
            f"not a reproduction's results ({type(exc).__name__}: {exc})",
            "the results.json edh-train reproduce writes",
        ) from None
    return results


def with_block(text: str, table: str, path: Path) -> str:
    """``text`` with the block between the markers replaced by ``table``."""
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        raise DataError(
            path, 1, "no results block", f"one {BEGIN} line and one {END} line after it"
        )
    head, rest = text.split(BEGIN)
    _, tail = rest.split(END)
    return f"{head}{BEGIN}\n{table}{END}{tail}"
