"""The vectorised CSV reading gives the per-row reader's records, and never its own errors."""

from __future__ import annotations

from dataclasses import asdict

from hypothesis import given, settings
from hypothesis import strategies as st

from edh_io import InputError
from edh_io.preference_columns import plain_comparisons
from edh_io.preferences import _csv

HEADER = "pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,source,shown_left"
cell = st.one_of(
    st.sampled_from(
        ["p1", "edh-001", "maintain", "swerve_left", "a", "b", "tie", "1", "7", "r1", "human", ""]
    ),
    st.sampled_from([" a", "b ", "0", "1000001", "01", "x y", '"q"', "é", "\t1", "a\x1cb"]),
)
row = st.lists(cell, min_size=8, max_size=10)


@settings(max_examples=300, deadline=None)
@given(rows=st.lists(row, min_size=1, max_size=6), optional=st.booleans(), trailing=st.booleans())
def test_fast_and_per_row_readers_agree(
    rows: list[list[str]], optional: bool, trailing: bool
) -> None:
    header = HEADER if optional else HEADER.rsplit(",", 1)[0]
    text = "\n".join([header, *(",".join(r) for r in rows)]) + ("\n" if trailing else "")
    try:
        reference = asdict(_csv(__file__, text))  # type: ignore[arg-type]
    except InputError:
        reference = None
    fast = plain_comparisons(text.encode())
    if fast is not None:
        assert reference is not None and asdict(fast) == reference


def test_a_plain_file_takes_the_fast_path() -> None:
    text = (
        HEADER
        + "\np1,edh-001,maintain,swerve_left,a,r1,2,human,b\np2,edh-002,maintain,swerve_right,tie,r2,1,human,\n"
    )
    fast = plain_comparisons(text.encode())
    assert fast is not None and asdict(fast) == asdict(_csv(__file__, text))  # type: ignore[arg-type]
    assert fast.line == [2, 3] and fast.shown_left == [1, -1] and fast.choice == [0, 2]
