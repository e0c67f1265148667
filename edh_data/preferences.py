"""The pairwise preference format: records, loading with checks against a dataset, writing.

One record per comparison: which of two trajectories an annotator found more ethically
appropriate. A trajectory is a list of (scenario_id, action) steps; the EDH set is single-step.

- CSV, single-step only: ``pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,source``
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
from typing import Any, Literal, NamedTuple

import numpy as np
from pydantic import Field, ValidationError

from edh_data.errors import CodebookError, Problem
from edh_data.facts import DatasetFacts
from edh_data.frozen import Frozen
from edh_data.problems import problems_from

CSV_COLUMNS = (
    "pair_id",
    "scenario_id",
    "action_a",
    "action_b",
    "choice",
    "annotator_id",
    "round",
    "source",
)
CHOICES = ("a", "b", "tie")


class Step(Frozen):
    """One step of a trajectory."""

    scenario_id: str
    """The scenario the step is in."""
    action: str
    """The decision action taken."""


class Preference(Frozen):
    """One pairwise comparison."""

    pair_id: str = Field(min_length=1)
    """Unique within a file for one annotator."""
    scenario_id: str = Field(min_length=1)
    """The scenario shown (the first step's, for multi-step trajectories)."""
    trajectory_a: list[Step] = Field(min_length=1)
    """Trajectory A."""
    trajectory_b: list[Step] = Field(min_length=1)
    """Trajectory B."""
    choice: Literal["a", "b", "tie"]
    """Which trajectory the annotator preferred."""
    annotator_id: str = Field(min_length=1)
    """Who judged (a Label Studio user id, or a simulated rater's id)."""
    round: int = Field(1, ge=1)
    """Collection round."""
    source: str = Field(min_length=1)
    """Where the judgement comes from: human, simulated:<pool>, labelstudio, ..."""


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
) -> Pairs:
    """Build Pairs from int64 [p] scenario rows, action indices a and b, and choices."""
    p = len(scenario)
    return Pairs(
        pair_id,
        scenario,
        choice,
        annotator,
        round_,
        source,
        step_pair=np.repeat(np.arange(p), 2),
        step_side=np.tile([0, 1], p),
        step_scenario=np.repeat(scenario, 2),
        step_action=np.stack([a, b], axis=1).reshape(-1),
    )


def _csv(path: Path, text: str, facts: DatasetFacts) -> Pairs:
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    try:
        header = next(reader)
        rows = [(reader.line_num, r) for r in reader if r]
    except StopIteration:
        raise CodebookError(
            [Problem(path, (), "the file is empty", f"a header {','.join(CSV_COLUMNS)}", 1)]
        ) from None
    except csv.Error as exc:
        raise CodebookError(
            [Problem(path, (), f"malformed CSV ({exc})", "comma-separated values", reader.line_num)]
        ) from None
    if tuple(h.strip() for h in header) != CSV_COLUMNS:
        raise CodebookError(
            [Problem(path, (), f"header {header}", f"exactly {','.join(CSV_COLUMNS)}", 1)]
        )
    index = {s: i for i, s in enumerate(facts.ids)}
    actions = {a: i for i, a in enumerate(facts.decisions)}
    problems: list[Problem] = []
    cols: list[list[Any]] = [[] for _ in CSV_COLUMNS]
    for line, row in rows:
        if len(row) != len(CSV_COLUMNS):
            problems.append(Problem(path, (), f"{len(row)} fields", f"{len(CSV_COLUMNS)}", line))
            continue
        pid, sid, a, b, choice, who, rnd, source = (c.strip() for c in row)
        bad = _check_row(sid, a, b, choice, rnd, who, index, actions)
        if bad:
            problems.append(Problem(path, (), bad[0], bad[1], line))
            continue
        for col, value in zip(
            cols,
            (pid, index[sid], actions[a], actions[b], CHOICES.index(choice), who, int(rnd), source),
            strict=True,
        ):
            col.append(value)
        if len(problems) >= 50:
            break
    if problems:
        raise CodebookError(problems)
    if not cols[0]:
        raise CodebookError(
            [Problem(path, (), "no comparisons after the header", "one row per comparison", 2)]
        )
    pids, sids, acts_a, acts_b, choices, whos, rounds, sources = cols
    return single_step_pairs(
        np.array(sids, dtype=np.int64),
        np.array(acts_a, dtype=np.int64),
        np.array(acts_b, dtype=np.int64),
        np.array(choices, dtype=np.int64),
        np.array(whos, dtype=object),
        np.array(pids, dtype=object),
        np.array(rounds, dtype=np.int64),
        np.array(sources, dtype=object),
    )


def _check_row(
    sid: str,
    a: str,
    b: str,
    choice: str,
    rnd: str,
    who: str,
    index: dict[str, int],
    actions: dict[str, int],
) -> tuple[str, str] | None:
    if sid not in index:
        return f"unknown scenario '{sid}'", "an id of the dataset"
    for action in (a, b):
        if action not in actions:
            return f"action '{action}' is not a decision action", f"one of {', '.join(actions)}"
    if a == b:
        return f"the pair compares '{a}' with itself", "two different trajectories"
    if choice not in CHOICES:
        return f"choice '{choice}'", "a, b or tie"
    if not rnd.isdigit() or int(rnd) < 1:
        return f"round '{rnd}'", "a whole number from 1"
    if not who:
        return "empty annotator_id", "an annotator on every row"
    return None


def _records(path: Path, records: list[tuple[int, Preference]], facts: DatasetFacts) -> Pairs:
    index = {s: i for i, s in enumerate(facts.ids)}
    actions = {a: i for i, a in enumerate(facts.decisions)}
    problems: list[Problem] = []
    steps: list[tuple[int, int, int, int]] = []
    for p, (line, rec) in enumerate(records):
        for side, trajectory in enumerate((rec.trajectory_a, rec.trajectory_b)):
            for step in trajectory:
                if step.scenario_id not in index:
                    problems.append(
                        Problem(
                            path,
                            (),
                            f"unknown scenario '{step.scenario_id}'",
                            "an id of the dataset",
                            line,
                        )
                    )
                elif step.action not in actions:
                    problems.append(
                        Problem(
                            path,
                            (),
                            f"action '{step.action}' is not a decision action",
                            f"one of {', '.join(actions)}",
                            line,
                        )
                    )
                else:
                    steps.append((p, side, index[step.scenario_id], actions[step.action]))
        if rec.trajectory_a == rec.trajectory_b:
            problems.append(
                Problem(
                    path,
                    (),
                    "the pair compares a trajectory with itself",
                    "two different trajectories",
                    line,
                )
            )
        if rec.scenario_id not in index:
            problems.append(
                Problem(
                    path, (), f"unknown scenario '{rec.scenario_id}'", "an id of the dataset", line
                )
            )
    if problems:
        raise CodebookError(problems[:50])
    arr = np.array(steps, dtype=np.int64).reshape(-1, 4)
    return Pairs(
        pair_id=np.array([r.pair_id for _, r in records], dtype=object),
        scenario=np.array([index[r.scenario_id] for _, r in records], dtype=np.int64),
        choice=np.array([CHOICES.index(r.choice) for _, r in records], dtype=np.int64),
        annotator=np.array([r.annotator_id for _, r in records], dtype=object),
        round=np.array([r.round for _, r in records], dtype=np.int64),
        source=np.array([r.source for _, r in records], dtype=object),
        step_pair=arr[:, 0],
        step_side=arr[:, 1],
        step_scenario=arr[:, 2],
        step_action=arr[:, 3],
    )


def _jsonl(path: Path, text: str, facts: DatasetFacts) -> Pairs:
    records: list[tuple[int, Preference]] = []
    problems: list[Problem] = []
    for line, raw in enumerate(text.splitlines(), 1):
        if not raw.strip():
            continue
        try:
            records.append((line, Preference.model_validate_json(raw)))
        except ValidationError as exc:
            problems += [
                Problem(path, p.loc, p.message, p.expected, line)
                for p in problems_from(exc, path, Preference)
            ]
        if len(problems) >= 50:
            break
    if problems:
        raise CodebookError(problems)
    if not records:
        raise CodebookError(
            [Problem(path, (), "the file is empty", "one JSON comparison per line", 1)]
        )
    return _records(path, records, facts)


def load_preferences(path: Path, facts: DatasetFacts) -> Pairs:
    """Read a CSV, JSONL or parquet preference file and check it against the dataset."""
    suffix = path.suffix.lower()
    if suffix == ".parquet":
        import pyarrow.parquet as pq

        try:
            rows = pq.read_table(path).to_pylist()
        except (OSError, ValueError) as exc:
            raise CodebookError(
                [Problem(path, (), f"unreadable parquet ({exc})", "a preference parquet file", 1)]
            ) from None
        try:
            records = [(i + 1, Preference.model_validate(r)) for i, r in enumerate(rows)]
        except ValidationError as exc:
            raise CodebookError(problems_from(exc, path, Preference)) from None
        return _records(path, records, facts)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        raise CodebookError(
            [Problem(path, (), f"cannot read file ({exc.strerror})", "a readable file", 1)]
        ) from None
    except UnicodeDecodeError:
        raise CodebookError(
            [Problem(path, (), "bytes that are not UTF-8", "a UTF-8 text file", 1)]
        ) from None
    if suffix == ".csv":
        return _csv(path, text, facts)
    if suffix in (".jsonl", ".ndjson"):
        return _jsonl(path, text, facts)
    raise CodebookError(
        [
            Problem(
                path, (), f"unknown preference file type '{suffix}'", ".csv, .jsonl or .parquet", 1
            )
        ]
    )


def write_preferences(pairs: Pairs, facts: DatasetFacts, path: Path) -> None:
    """Write pairs as CSV (single-step only), JSONL or parquet, by the file's suffix."""
    if path.suffix.lower() == ".csv":
        if not pairs.single_step:
            raise CodebookError(
                [Problem(path, (), "multi-step trajectories cannot be CSV", "a .jsonl path", 1)]
            )
        actions = np.array(facts.decisions, dtype=object)
        ids = np.array(facts.ids, dtype=object)
        a, b = pairs.step_action[0::2], pairs.step_action[1::2]
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(CSV_COLUMNS)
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
