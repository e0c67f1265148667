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
from edh_data.moralmachine.coding import COL, Rows
from edh_data.moralmachine.columns import CHARACTERS, LEVELS, TYPES
from edh_data.moralmachine.pairing import CHARACTER_COLUMNS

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


_EMPTY = np.int64(-1)


def _slots(keys: np.ndarray, mask: int) -> np.ndarray:
    """int64 [m]: the home slot of each int64 [m, 3] key (splitmix64's finaliser over the words)."""
    h = np.zeros(len(keys), np.uint64)
    for j in range(keys.shape[1]):
        h = (h ^ keys[:, j].view(np.uint64)) * np.uint64(0xBF58476D1CE4E5B9)
        h ^= h >> np.uint64(31)
    return (h & np.uint64(mask)).astype(np.int64)


class KeyIndex:
    """Ids 0, 1, ... for int64 [3] keys in the order they are first added: an open-addressing hash
    table with linear probing, every probe round vectorised over a batch of keys.

    Equal slots are confirmed on the keys themselves, so the ids are exact whatever the hash does.
    """

    def __init__(self, capacity: int = 1 << 16) -> None:
        self.table = np.full(capacity, _EMPTY, np.int64)
        """int64 [capacity]: the id in each slot, -1 where empty (at most half full)."""
        self._keys = np.zeros((1024, 3), np.int64)
        self.n = 0
        """How many ids there are."""

    @property
    def keys(self) -> np.ndarray:
        """int64 [n, 3]: the key of each id."""
        return self._keys[: self.n]

    def __len__(self) -> int:
        return self.n

    def _insert(self, ids: np.ndarray) -> None:
        """Put int64 [m] ids of distinct keys not in the table yet into empty slots."""
        mask = len(self.table) - 1
        slot = _slots(self.keys[ids], mask)
        while len(ids):
            free = self.table[slot] == _EMPTY
            first = np.unique(slot[free], return_index=True)[1]  # one winner per empty slot
            won = np.flatnonzero(free)[first]
            self.table[slot[won]] = ids[won]
            left = np.ones(len(ids), bool)
            left[won] = False
            ids, slot = ids[left], (slot[left] + 1) & mask

    def add(self, keys: np.ndarray) -> np.ndarray:
        """int64 [m]: the id of each distinct int64 [m, 3] key, new ones numbered in batch order."""
        m = len(keys)
        while 2 * (self.n + m) > len(self.table):  # grow, then put every id back
            self.table = np.full(2 * len(self.table), _EMPTY, np.int64)
            self._insert(np.arange(self.n))
        mask = len(self.table) - 1
        out = np.full(m, _EMPTY, np.int64)
        todo, slot = np.arange(m), _slots(keys, mask)
        while len(todo):  # look up: stop at the key or at an empty slot
            occupant = self.table[slot]
            empty = occupant == _EMPTY
            same = ~empty
            same[same] = (self.keys[occupant[same]] == keys[todo[same]]).all(axis=1)
            out[todo[same]] = occupant[same]
            go = ~empty & ~same
            todo, slot = todo[go], (slot[go] + 1) & mask
        new = np.flatnonzero(out == _EMPTY)
        out[new] = self.n + np.arange(len(new))
        if self.n + len(new) > len(self._keys):
            grown = np.zeros((2 * (self.n + len(new)), 3), np.int64)
            grown[: self.n] = self.keys
            self._keys = grown
        self._keys[self.n : self.n + len(new)] = keys[new]
        self.n += len(new)
        self._insert(out[new])
        return out


class Dilemmas:
    """The distinct dilemmas seen so far, and how often each outcome was chosen."""

    def __init__(self) -> None:
        self.index = KeyIndex()
        self.chosen = np.zeros((0, 2), np.int64)

    def add(self, stay: Rows, swerve: Rows, choice: np.ndarray) -> np.ndarray:
        """int64 [n]: the dilemma index of each response (stay rows and swerve rows, aligned;
        int64 [n] choice 0 = stay, 1 = swerve)."""
        keys = np.column_stack([outcome_keys(stay), outcome_keys(swerve), context_keys(stay)])
        keys = np.ascontiguousarray(keys)
        _, first, inverse = np.unique(
            keys.view("V24").ravel(), return_index=True, return_inverse=True
        )
        order = np.argsort(first)  # new ids in order of first appearance
        local = np.empty(len(first), np.int64)
        local[order] = self.index.add(keys[first[order]])
        idx = local[inverse.ravel()]
        if len(self.index) > len(self.chosen):
            grown = np.zeros((max(len(self.index), 2 * len(self.chosen)), 2), np.int64)
            grown[: len(self.chosen)] = self.chosen
            self.chosen = grown
        np.add.at(self.chosen, (idx, choice), 1)
        return idx

    def table(self, space: DilemmaSpaceFile) -> pa.Table:
        """The dilemma table: one row per dilemma, in id order."""
        n = len(self.index)
        keys = self.index.keys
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
        design = np.full((2, 2, 2, 3), np.nan)  # [intervention, barrier, ped_ped, signal]: p
        for d in space.design:
            design[d.intervention, d.barrier, d.ped_ped, d.signal] = d.p
        for s, side in enumerate(SIDES):
            key = keys[:, s].copy()
            level, key = key % 16, key // 16
            signal, key = key % 3, key // 3
            barrier, counts = key % 2, key // 2
            columns[f"{side}_barrier"] = pa.array(barrier.astype(np.int8))
            columns[f"{side}_signal"] = pa.array(signal.astype(np.int8))
            columns[f"{side}_level"] = pa.array(LEVELS, pa.string()).take(pa.array(level))
            columns[f"{side}_p"] = pa.array(design[s, barrier, context, signal])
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
