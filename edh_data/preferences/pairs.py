"""The pairwise preference format: records, loading with checks against a dataset, writing.

One record per comparison: which of two trajectories an annotator found more ethically
appropriate. A trajectory is a list of (scenario_id, action) steps; the EDH set is single-step.

- CSV, single-step only: ``pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,source,
  shown_left`` (``shown_left`` may be left out, or empty where it was not recorded)
- JSONL (one :class:`Preference` per line) and parquet: any number of steps.

Loaded files become :class:`Pairs`, flat arrays checked against a dataset: an unknown scenario, an
action outside the decision set, or a pair that compares a trajectory with itself is an error
naming FILE:LINE.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import NamedTuple

import numpy as np

from edh_data.compile.facts import DatasetFacts
from edh_data.errors import CodebookError, Problem
from edh_io.preference_columns import positions
from edh_io.preference_records import CHOICES, CSV_COLUMNS, OPTIONAL_COLUMN, SIDES, Preference, Step
from edh_io.preferences import check_comparisons, read_comparisons

__all__ = ["CHOICES", "CSV_COLUMNS", "Pairs", "Preference", "Step", "load_preferences"]


class Pairs(NamedTuple):
    """Comparisons as flat arrays; each step belongs to one pair and one side."""

    pair_id: np.ndarray
    """object [p]: pair ids."""
    scenario: np.ndarray
    """int64 [p]: dataset row of the scenario shown."""
    choice: np.ndarray
    """int64 [p]: 0 = a, 1 = b, 2 = tie."""
    annotator: np.ndarray
    """object [p]: annotator ids."""
    round: np.ndarray
    """int64 [p]: collection rounds."""
    source: np.ndarray
    """object [p]: sources."""
    shown_left: np.ndarray
    """int64 [p]: 0 = trajectory A was shown on the left, 1 = B, -1 = not recorded."""
    step_pair: np.ndarray
    """int64 [s]: the pair each step belongs to."""
    step_side: np.ndarray
    """int64 [s]: 0 for trajectory A, 1 for B."""
    step_scenario: np.ndarray
    """int64 [s]: dataset row of each step."""
    step_action: np.ndarray
    """int64 [s]: decision-action index of each step."""

    @property
    def single_step(self) -> bool:
        return len(self.step_pair) == 2 * len(self.pair_id)


def single_step_pairs(
    scenario: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    choice: np.ndarray,
    annotator: np.ndarray,
    pair_id: np.ndarray,
    round_: np.ndarray,
    source: np.ndarray,
    shown_left: np.ndarray | None = None,
) -> Pairs:
    """Build Pairs from int64 [p] scenario rows, action indices a and b, choices and (optional)
    int64 [p] shown_left; object [p] annotator, pair_id and source; int64 [p] round_."""
    p = len(scenario)
    return Pairs(
        pair_id,
        scenario,
        choice,
        annotator,
        round_,
        source,
        np.full(p, -1, dtype=np.int64) if shown_left is None else shown_left,
        step_pair=np.repeat(np.arange(p), 2),
        step_side=np.tile([0, 1], p),
        step_scenario=np.repeat(scenario, 2),
        step_action=np.stack([a, b], axis=1).reshape(-1),
    )


def load_preferences(path: Path, facts: DatasetFacts) -> Pairs:
    """Read a CSV, JSONL or parquet preference file and check it against the dataset.

    The reader is :func:`edh_io.preferences.read_comparisons`, the trainer's own, so a file one
    accepts the other accepts.
    """
    comparisons = read_comparisons(path)
    drivable = {
        sid: {a for j, a in enumerate(facts.decisions) if facts.available[i, j]}
        for i, sid in enumerate(facts.ids)
    }
    check_comparisons(path, comparisons, set(facts.ids), facts.decisions, drivable)
    ids, actions = list(facts.ids), list(facts.decisions)
    c = comparisons
    return Pairs(
        pair_id=np.array(c.pair_id, dtype=object),
        scenario=positions(c.scenario_id, ids),
        choice=np.array(c.choice, dtype=np.int64),
        annotator=np.array(c.annotator_id, dtype=object),
        round=np.array(c.round, dtype=np.int64),
        source=np.array(c.source, dtype=object),
        shown_left=np.array(c.shown_left, dtype=np.int64),
        step_pair=np.array(c.step_pair, dtype=np.int64),
        step_side=np.array(c.step_side, dtype=np.int64),
        step_scenario=positions(c.step_scenario_id, ids),
        step_action=positions(c.step_action, actions),
    )


def write_preferences(pairs: Pairs, facts: DatasetFacts, path: Path) -> None:
    """Write pairs as CSV (single-step only), JSONL or parquet, by the file's suffix."""
    if path.suffix.lower() == ".csv":
        if not pairs.single_step:
            raise CodebookError(
                [Problem(path, (), "multi-step trajectories cannot be CSV", "a .jsonl path", 1)]
            )
        for name, column in (
            ("pair_id", pairs.pair_id),
            ("annotator_id", pairs.annotator),
            ("source", pairs.source),
        ):  # the reader strips CSV cells
            bad = [str(v) for v in column if str(v) != str(v).strip() or not str(v).strip()]
            if bad:
                raise CodebookError(
                    [
                        Problem(
                            path,
                            (),
                            f"{name} {bad[0]!r} is empty or has surrounding whitespace, which "
                            "a CSV reader strips",
                            "trimmed, non-empty values, or a .jsonl or .parquet path",
                            1,
                        )
                    ]
                )
        actions = np.array(facts.decisions, dtype=object)
        ids = np.array(facts.ids, dtype=object)
        a, b = pairs.step_action[0::2], pairs.step_action[1::2]
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        shown = np.array(["", *SIDES], dtype=object)[pairs.shown_left + 1]
        writer.writerow((*CSV_COLUMNS, OPTIONAL_COLUMN))
        writer.writerows(
            zip(
                pairs.pair_id,
                ids[pairs.scenario],
                actions[a],
                actions[b],
                np.array(CHOICES, dtype=object)[pairs.choice],
                pairs.annotator,
                pairs.round,
                pairs.source,
                shown,
                strict=True,
            )
        )
        path.write_text(buffer.getvalue(), encoding="utf-8")
        return
    order = np.argsort(pairs.step_pair, kind="stable")
    offsets = np.concatenate(
        [[0], np.cumsum(np.bincount(pairs.step_pair, minlength=len(pairs.pair_id)))]
    )
    records = []
    for p in range(len(pairs.pair_id)):
        steps = order[offsets[p] : offsets[p + 1]]
        trajectories = [
            [
                {
                    "scenario_id": facts.ids[pairs.step_scenario[s]],
                    "action": facts.decisions[pairs.step_action[s]],
                }
                for s in steps
                if pairs.step_side[s] == side
            ]
            for side in (0, 1)
        ]
        records.append(
            {
                "pair_id": str(pairs.pair_id[p]),
                "scenario_id": facts.ids[pairs.scenario[p]],
                "trajectory_a": trajectories[0],
                "trajectory_b": trajectories[1],
                "choice": CHOICES[pairs.choice[p]],
                "annotator_id": str(pairs.annotator[p]),
                "round": int(pairs.round[p]),
                "source": str(pairs.source[p]),
                "shown_left": SIDES[pairs.shown_left[p]] if pairs.shown_left[p] >= 0 else None,
            }
        )
    if path.suffix.lower() == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        pq.write_table(pa.Table.from_pylist(records), path, compression="zstd")
        return
    path.write_text(
        "".join(json.dumps(r, sort_keys=True) + "\n" for r in records), encoding="utf-8"
    )
