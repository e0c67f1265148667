"""The importer's vectorised parts against plain Python: text cells as fixed-width bytes, the
dilemma ids (a hash table probed a batch at a time), and the ResponseID hashes.

Each is checked, on hypothesis' inputs, against what a dict or a list comprehension gives.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from edh_data.moralmachine.coding import MAX_TEXT, fixed_width
from edh_data.moralmachine.dilemmas import KeyIndex
from edh_data.moralmachine.responses import id_hashes
from tests.conftest import Run

FIXTURE = Path(__file__).parent / "fixtures" / "shared_responses.csv"
cells = st.lists(st.one_of(st.text(max_size=80), st.text("abc_-.0123456789", max_size=20)))


@settings(max_examples=200, deadline=None)
@given(values=cells, start=st.integers(0, 3))
def test_fixed_width_cells_are_the_strings_cut_to_max_text_nul_flagged(
    values: list[str], start: int
) -> None:
    array = pa.array(["x"] * start + values, pa.string()).slice(start)  # an offset, as in a block
    out, long = fixed_width(array)
    expected = [v.encode()[:MAX_TEXT].rstrip(b"\0") for v in values]
    assert out.tolist() == expected
    assert long.tolist() == [len(v.encode()) > MAX_TEXT or "\0" in v for v in values]


@settings(max_examples=100, deadline=None)
@given(
    batches=st.lists(
        st.lists(st.tuples(*[st.integers(-3, 3)] * 3), max_size=300), min_size=1, max_size=6
    )
)
def test_key_ids_are_first_appearance_order(batches: list[list[tuple[int, int, int]]]) -> None:
    index, seen = KeyIndex(capacity=4), dict[tuple[int, int, int], int]()  # capacity 4: grows
    for batch in batches:
        distinct = list(dict.fromkeys(batch))
        keys = np.array(distinct, np.int64).reshape(-1, 3)
        got = index.add(keys)
        for key in distinct:
            seen.setdefault(key, len(seen))
        assert got.tolist() == [seen[k] for k in distinct]
    assert [tuple(k) for k in index.keys.tolist()] == list(seen)


def test_colliding_home_slots_still_get_their_own_ids() -> None:
    index = KeyIndex(capacity=1 << 20)
    keys = np.zeros((5000, 3), np.int64)
    keys[:, 0] = np.arange(5000) << 20  # differ only above the mask's bits: slots cluster
    assert index.add(keys).tolist() == list(range(5000))
    assert index.add(keys[::-1]).tolist() == list(range(4999, -1, -1))


@settings(max_examples=100, deadline=None)
@given(values=st.lists(st.text(max_size=MAX_TEXT // 4), min_size=1, max_size=50))
def test_equal_ids_hash_equal(values: list[str]) -> None:
    doubled = pa.array(values + values[::-1], pa.string())
    h = id_hashes(fixed_width(doubled)[0])
    assert h[: len(values)].tolist() == h[len(values) :][::-1].tolist()
    distinct = {v.encode().rstrip(b"\0") for v in values}
    assert len(set(h[: len(values)].tolist())) <= len(distinct)


def test_a_text_cell_over_max_text_is_out_of_range(tmp_path: Path, run: Run) -> None:
    rows = FIXTURE.read_text().split("\n")
    cells = rows[1].split(",")
    cells[0] = "R" * (MAX_TEXT + 1)  # a ResponseID
    rows[1] = ",".join(cells)
    (tmp_path / "s.csv").write_text("\n".join(rows))
    code, _, err = run(
        "preferences", "import-moral-machine", tmp_path / "s.csv", "--out", tmp_path / "o"
    )
    assert code == 0, err
    record = json.loads((tmp_path / "o" / "moral-machine.json").read_text())
    assert (
        f"line 2: a text cell over {MAX_TEXT} bytes"
        in record["problems"]["out_of_range"]["samples"][0]
    )
    assert 2 * record["responses"] + sum(p["rows"] for p in record["problems"].values()) == 32


def test_prefetching_keeps_order_raises_and_leaves_no_thread() -> None:
    import threading

    from edh_data.moralmachine.source import prefetched

    assert list(prefetched(iter(range(50)), depth=2)) == list(range(50))

    def failing() -> Iterator[int]:
        yield 1
        raise EOFError("truncated")

    got = []
    with pytest.raises(EOFError, match="truncated"):
        for item in prefetched(failing()):
            got.append(item)
    assert got == [1]
    early = prefetched(iter(range(1000)), depth=1)
    assert next(early) == 0
    early.close()  # the reader is blocked on a full queue: closing must still end it
    assert not [t for t in threading.enumerate() if t.name == "csv-prefetch"]


def test_each_dilemma_row_is_the_csv_rows_of_its_responses(tmp_path: Path, run: Run) -> None:
    """Every field of the dilemma table, unpacked from its integer keys, against the fixture's own
    cells for each response kept: the context (PedPed, the scenario types, the default choice) and
    each outcome's Barrier, CrossingSignal, AttributeLevel and 20 counts."""
    import csv

    import pyarrow.parquet as pq

    from edh_data.moralmachine.columns import CHARACTERS

    assert run("preferences", "import-moral-machine", FIXTURE, "--out", tmp_path / "mm")[0] == 0
    with FIXTURE.open(newline="") as f:
        rows = list(csv.DictReader(f))
    table = {
        r["dilemma_id"]: r for r in pq.read_table(tmp_path / "mm" / "dilemmas.parquet").to_pylist()
    }
    prefs = pq.read_table(tmp_path / "mm" / "preferences.parquet").to_pylist()
    assert len(prefs) == 12
    for pref in prefs:
        d = table[pref["scenario_id"]]
        mine = [r for r in rows if r["ResponseID"] == pref["pair_id"]]
        stay = next(r for r in mine if r["Intervention"] == "0")
        assert d["ped_ped"] == int(stay["PedPed"])
        assert (d["scenario_type_strict"], d["scenario_type"]) == (
            stay["ScenarioTypeStrict"],
            stay["ScenarioType"],
        )
        assert (d["default_choice"], d["non_default_choice"]) == (
            stay["DefaultChoice"],
            stay["NonDefaultChoice"],
        )
        omission = stay["DefaultChoiceIsOmission"]
        assert d["default_choice_is_omission"] == (
            int(float(omission)) if omission not in ("", "NA") else -1
        )
        for side, intervention in (("stay", "0"), ("swerve", "1")):
            r = next(x for x in mine if x["Intervention"] == intervention)
            assert (d[f"{side}_barrier"], d[f"{side}_signal"]) == (
                int(r["Barrier"]),
                int(r["CrossingSignal"]),
            )
            assert d[f"{side}_level"] == r["AttributeLevel"]
            assert [d[f"{side}_{c}"] for c in CHARACTERS] == [int(float(r[c])) for c in CHARACTERS]
