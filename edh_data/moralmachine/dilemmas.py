"""The dilemma table: every distinct dilemma of an import, keyed by both outcomes' attributes.

A dilemma is the tuple of both outcomes' attributes (who is in each group, passengers or
pedestrians, the signal, the attribute level) and the dilemma's own fields (PedPed, the scenario
types, the default choice). Each outcome packs exactly into one int64: the 20 counts (0-5) as a
base-6 number (6^20 < 2^52), then Barrier, CrossingSignal and AttributeLevel; the dilemma fields
into a third. Ids are ``mm-NNNNNNN`` in order of first appearance, so one file gives one table whatever
its container or block boundaries.
Memory grows with the distinct dilemmas (three int64 and two counts each), not with the file.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from edh_data.codebook.dilemmas import DilemmaSpaceFile
from edh_data.moralmachine.columns import CHARACTERS, LEVELS, TYPES
from edh_data.moralmachine.pairing import CHARACTER_COLUMNS, COL, Rows

SIDES = ("stay", "swerve")
_BASE6 = 6 ** np.arange(len(CHARACTERS) - 1, -1, -1, dtype=np.int64)


def outcome_keys(rows: Rows) -> np.ndarray:
    """int64 [n]: each row's outcome packed (counts, Barrier, CrossingSignal, AttributeLevel)."""
    c = rows.codes.astype(np.int64)
    counts = c[:, CHARACTER_COLUMNS] @ _BASE6
    return ((counts * 2 + c[:, COL["Barrier"]]) * 3 + c[:, COL["CrossingSignal"]]) * 16 + c[
        :, COL["AttributeLevel"]
    ]


def context_keys(rows: Rows) -> np.ndarray:
    """int64 [n]: the dilemma's own fields packed (missing values code 0)."""
    c = rows.codes.astype(np.int64)
    key = c[:, COL["PedPed"]]
    for column, size in (
        ("ScenarioTypeStrict", 9),
        ("ScenarioType", 9),
        ("DefaultChoice", 13),
        ("NonDefaultChoice", 13),
        ("DefaultChoiceIsOmission", 3),
    ):
        key = key * size + c[:, COL[column]] + 1
    return key


def dilemma_id(index: np.ndarray) -> pa.Array:
    """The ids ``mm-NNNNNNN`` of int64 [n] dilemma indices."""
    import pyarrow.compute as pc

    digits = pc.utf8_lpad(pc.cast(pa.array(index + 1), pa.string()), 7, "0")
    return pc.binary_join_element_wise(pa.scalar("mm-"), digits, "")


class Dilemmas:
    """The distinct dilemmas seen so far, and how often each outcome was chosen."""

    def __init__(self) -> None:
        self.index: dict[bytes, int] = {}
        self.chosen = np.zeros((0, 2), np.int64)

    def add(self, stay: Rows, swerve: Rows, choice: np.ndarray) -> np.ndarray:
        """int64 [n]: the dilemma index of each response (stay rows and swerve rows, aligned;
        int64 [n] choice 0 = stay, 1 = swerve)."""
        keys = np.column_stack([outcome_keys(stay), outcome_keys(swerve), context_keys(stay)])
        keys = np.ascontiguousarray(keys)
        unique, first, inverse = np.unique(
            keys.view("V24").ravel(), return_index=True, return_inverse=True
        )
        local = np.empty(len(unique), np.int64)
        for u in np.argsort(first):  # new ids in order of first appearance
            raw = unique[u].tobytes()
            found = self.index.get(raw)
            if found is None:
                found = self.index[raw] = len(self.index)
            local[u] = found
        idx = local[inverse.ravel()]
        if len(self.index) > len(self.chosen):
            grown = np.zeros((max(len(self.index), 2 * len(self.chosen)), 2), np.int64)
            grown[: len(self.chosen)] = self.chosen
            self.chosen = grown
        np.add.at(self.chosen, (idx, choice), 1)
        return idx

    def table(self, space: DilemmaSpaceFile) -> pa.Table:
        """The dilemma table: one row per dilemma, in id order."""
        n = len(self.index)  # a dict keeps insertion order: the ids' order
        keys = np.frombuffer(b"".join(self.index), np.int64).reshape(n, 3)
        columns: dict[str, pa.Array] = {"dilemma_id": dilemma_id(np.arange(n))}
        context = keys[:, 2].copy()
        fields = {}
        for column, size in (
            ("default_choice_is_omission", 3),
            ("non_default_choice", 13),
            ("default_choice", 13),
            ("scenario_type", 9),
            ("scenario_type_strict", 9),
        ):
            fields[column] = context % size - 1
            context //= size
        columns["ped_ped"] = pa.array(context.astype(np.int8))
        names: dict[str, tuple[str, ...]] = {"scenario_type_strict": TYPES, "scenario_type": TYPES}
        names |= {"default_choice": LEVELS[1:], "non_default_choice": LEVELS[1:]}
        for column in (
            "scenario_type_strict",
            "scenario_type",
            "default_choice",
            "non_default_choice",
        ):
            values = np.array(["", *names[column]], dtype=object)[fields[column] + 1]
            columns[column] = pa.array(values.tolist(), pa.string())
        columns["default_choice_is_omission"] = pa.array(
            fields["default_choice_is_omission"].astype(np.int8)
        )
        design: dict[tuple[int, int, int, int], float] = {
            (d.intervention, d.barrier, d.ped_ped, d.signal): d.p for d in space.design
        }
        for s, side in enumerate(SIDES):
            key = keys[:, s].copy()
            level, key = key % 16, key // 16
            signal, key = key % 3, key // 3
            barrier, counts = key % 2, key // 2
            columns[f"{side}_barrier"] = pa.array(barrier.astype(np.int8))
            columns[f"{side}_signal"] = pa.array(signal.astype(np.int8))
            columns[f"{side}_level"] = pa.array(np.array(LEVELS, dtype=object)[level].tolist())
            columns[f"{side}_p"] = pa.array(
                [
                    design.get((s, int(b), int(p), int(g)), np.nan)
                    for b, p, g in zip(barrier, context, signal, strict=True)
                ],
                pa.float64(),
            )
            total = np.zeros(n, np.int64)
            for k, name in enumerate(CHARACTERS):
                count = (counts // _BASE6[k]) % 6
                total += count
                columns[f"{side}_{name}"] = pa.array(count.astype(np.int8))
            columns[f"{side}_characters"] = pa.array(total.astype(np.int8))
        columns["n_chose_stay"] = pa.array(self.chosen[:n, 0])
        columns["n_chose_swerve"] = pa.array(self.chosen[:n, 1])
        return pa.table(columns)


def write_table(table: pa.Table, path: Path) -> None:
    pq.write_table(table, path, compression="zstd")
