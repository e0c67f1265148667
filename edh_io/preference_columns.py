"""The vectorised reading of a preference CSV: pyarrow parses, numpy checks, no per-row Python.

:func:`edh_io.preferences.read_comparisons` tries it first and falls back to the per-row reader,
whose FILE:LINE errors are the reference, whenever a file is anything but plain: a quote, a control
character, non-ASCII text (whose whitespace Python and pyarrow strip differently), a blank line,
a ragged row, or any cell the rules refuse. A file this path accepts therefore gives the very
records the per-row reader gives, and a file it does not gives the per-row reader's errors.
"""

from __future__ import annotations

from typing import Any

from edh_io.preference_records import (
    CHOICES,
    CSV_COLUMNS,
    MAX_ROUND,
    OPTIONAL_COLUMN,
    SIDES,
    Comparisons,
)

_CONTROL = bytes(b for b in range(32) if b not in (10,))


def positions(values: list[str], names: list[str]) -> Any:
    """int64 [n]: the position of each of ``values`` in ``names`` (-1 where absent)."""
    import pyarrow as pa
    import pyarrow.compute as pc

    found = pc.index_in(pa.array(values, pa.string()), value_set=pa.array(names, pa.string()))
    return found.fill_null(-1).to_numpy().astype("int64")


def read_plain_csv(
    raw: bytes,
    columns: tuple[str, ...],
    choices: tuple[str, ...],
    sides: tuple[str, ...],
    max_round: int,
) -> dict[str, Any] | None:
    """The columns of a plain CSV as lists (None where the per-row reader must judge it).

    ``raw``: the file's bytes; ``columns``: the exact header."""
    import pyarrow as pa
    import pyarrow.compute as pc
    import pyarrow.csv as pacsv

    if not raw.isascii() or b'"' in raw or any(b in raw for b in _CONTROL):
        return None
    header, _, body = raw.partition(b"\n")
    names = tuple(h.strip() for h in header.decode().split(","))
    if names != columns[: len(names)] or len(names) < len(columns) - 1:
        return None
    rows = body.count(b"\n") + (0 if body.endswith(b"\n") or not body else 1)
    try:
        table = pacsv.read_csv(
            pa.py_buffer(body),
            read_options=pacsv.ReadOptions(column_names=list(names), use_threads=True),
            convert_options=pacsv.ConvertOptions(
                column_types=dict.fromkeys(names, pa.string()), strings_can_be_null=False
            ),
        )
    except pa.ArrowInvalid:
        return None
    if table.num_rows != rows or rows == 0:
        return None
    col = {n: table.column(n) for n in names}
    for n in names:
        if not pc.all(pc.equal(pc.utf8_trim_whitespace(col[n]), col[n])).as_py():
            return None  # surrounding spaces: the per-row reader strips them
    for n in ("pair_id", "annotator_id", "source"):
        if pc.any(pc.equal(pc.utf8_length(col[n]), 0)).as_py():
            return None
    if not pc.all(pc.is_in(col["choice"], value_set=pa.array(choices))).as_py():
        return None
    shown = col.get("shown_left", pa.chunked_array([pa.array([""] * rows)]))
    if not pc.all(pc.is_in(shown, value_set=pa.array(["", *sides]))).as_py():
        return None
    if not pc.all(pc.match_substring_regex(col["round"], r"^[0-9]{1,7}$")).as_py():
        return None
    rounds = pc.cast(col["round"], pa.int64())
    if not pc.all(pc.and_(pc.greater_equal(rounds, 1), pc.less_equal(rounds, max_round))).as_py():
        return None
    out = {
        n: col[n].to_pylist()
        for n in ("pair_id", "scenario_id", "action_a", "action_b", "annotator_id", "source")
    }
    out["choice"] = pc.index_in(col["choice"], value_set=pa.array(choices)).to_pylist()
    out["shown_left"] = [
        s - 1 for s in pc.index_in(shown, value_set=pa.array(["", *sides])).to_pylist()
    ]
    out["round"] = rounds.to_pylist()
    out["line"] = list(range(2, rows + 2))
    return out


def plain_comparisons(raw: bytes) -> Comparisons | None:
    """The comparisons of a plain CSV's bytes, read vectorised, or None to read row by row."""
    got = read_plain_csv(raw, (*CSV_COLUMNS, OPTIONAL_COLUMN), CHOICES, SIDES, MAX_ROUND)
    if got is None:
        return None
    n = len(got["line"])
    p = list(range(n))
    return Comparisons(
        line=got["line"],
        pair_id=got["pair_id"],
        scenario_id=got["scenario_id"],
        choice=got["choice"],
        annotator_id=got["annotator_id"],
        round=got["round"],
        source=got["source"],
        shown_left=got["shown_left"],
        step_pair=[q for q in p for _ in (0, 1)],
        step_side=[0, 1] * n,
        step_scenario_id=[s for s in got["scenario_id"] for _ in (0, 1)],
        step_action=[x for ab in zip(got["action_a"], got["action_b"], strict=True) for x in ab],
    )
