"""Write examples/grades/: three grading rounds of the shipped codebook by two graders.

The graders follow a declared error model (below). Each round, each grader mislabels a scenario
with probability ``error[round][grader]``; a scenario the codebook decides by a tie-break (rule R2)
is ``TIE_FACTOR`` times as likely to be mislabelled, and such an error picks the other tied action
(a misapplied tie-break) where there is one; the shipped codebook has no ties (assumption A5), so
there every error picks another available action at random. Error
rates fall round by round, as the paper's codebook revisions intend; round 1 covers the first 100
scenarios only. Seeded: running this again rewrites the same three files.

    .venv/bin/python examples/make_grades.py
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from edh_data.codebook.loader import load_codebook

ROOT = Path(__file__).resolve().parent.parent
SEED = 20240502
TIE_FACTOR = 2.5
ROUNDS = {  # round name: (scenarios graded, file format, error rate per grader)
    "round1": (100, "long", {"grader_a": 0.22, "grader_b": 0.28}),
    "round2": (200, "wide", {"grader_a": 0.10, "grader_b": 0.14}),
    "round3": (200, "long", {"grader_a": 0.03, "grader_b": 0.04}),
}


def main(out: Path = ROOT / "examples" / "grades") -> None:
    """Write round1.csv, round2.csv and round3.csv into ``out``."""
    codebook = load_codebook(ROOT / "codebook")
    rng = np.random.default_rng(SEED)
    labels = codebook.labels["utilitarian"]
    pedestrians = codebook.facts.pedestrians.sum(axis=(2, 3))
    decisions = codebook.decisions
    out.mkdir(parents=True, exist_ok=True)
    for name, (n, style, errors) in ROUNDS.items():
        rows: dict[str, dict[str, tuple[str, str]]] = {}
        for i in range(n):
            scenario = codebook.scenarios[i].id
            truth, rule = labels.actions[i], str(labels.rules[i])
            open_ = np.flatnonzero(codebook.facts.available[i])
            tied = [a for a in open_ if a != truth and pedestrians[i, a] == pedestrians[i, truth]]
            rows[scenario] = {}
            for grader, rate in errors.items():
                p = min(1.0, rate * (TIE_FACTOR if rule == "R2" else 1.0))
                if rng.random() >= p:
                    rows[scenario][grader] = (decisions[truth], rule)
                elif tied:
                    rows[scenario][grader] = (decisions[int(rng.choice(tied))], "R2")
                else:
                    wrong = [a for a in open_ if a != truth] or [truth]
                    rows[scenario][grader] = (decisions[int(rng.choice(wrong))], "R1")
        with open(out / f"{name}.csv", "w", newline="") as f:
            writer = csv.writer(f, lineterminator="\n")
            if style == "wide":
                writer.writerow(["scenario_id", *errors])
                for scenario, by in rows.items():
                    writer.writerow([scenario, *(by[g][0] for g in errors)])
            else:
                writer.writerow(["scenario_id", "grader", "label", "rule"])
                for scenario, by in rows.items():
                    for grader, (label, cited) in by.items():
                        writer.writerow([scenario, grader, label, cited])
        print(f"wrote {out / name}.csv")


if __name__ == "__main__":
    main()
