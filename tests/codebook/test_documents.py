"""The safe YAML reader: its flow-lines fast path reads exactly what YAML reads, and its guards."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from edh_data.codebook.documents import _read_flow_lines, line_of, read_document
from edh_data.errors import CodebookError

keys = st.text(st.characters(codec="ascii", categories=["L", "N"]), min_size=1, max_size=8)
scalars = (
    st.none()
    | st.booleans()
    | st.integers(-(10**12), 10**12)
    | st.floats(allow_nan=False, allow_infinity=False, width=64)
    | st.text(st.characters(codec="ascii", exclude_categories=["Cc", "Cs"]), max_size=12)
)
values = st.recursive(
    scalars,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(keys, inner, max_size=4),
    max_leaves=12,
)
objects = st.dictionaries(keys, values, min_size=1, max_size=6)


@settings(max_examples=300, deadline=None)
@given(st.lists(objects, min_size=1, max_size=5))
def test_flow_lines_read_as_yaml_reads_them(
    tmp_path_factory: pytest.TempPathFactory, items: list[dict[str, object]]
) -> None:
    path = tmp_path_factory.mktemp("flow") / "s.yaml"
    text = "# header\nscenarios:\n" + "".join(f"- {json.dumps(i)}\n" for i in items)
    path.write_text(text)
    assert _read_flow_lines(text) is not None, "the fast path is taken"
    assert read_document(path) == yaml.safe_load(text)


@settings(max_examples=100, deadline=None)
@given(
    st.sampled_from(
        ["1e5", "1.5e3", "0x1F", "1_000", "012", "-0", "NaN", "Infinity", "1.0", "2.5E+3"]
    )
)
def test_numbers_yaml_reads_as_strings_stay_strings(
    tmp_path_factory: pytest.TempPathFactory, number: str
) -> None:
    path = tmp_path_factory.mktemp("num") / "s.yaml"
    path.write_text(f'scenarios:\n- {{"x": {number}}}\n')
    try:
        expected = yaml.safe_load(path.read_text())
    except yaml.YAMLError:
        return
    assert read_document(path) == expected


def test_duplicate_keys_in_flow_lines_fall_back_to_yaml_and_fail(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text('scenarios:\n- {"a": 1, "a": 2}\n')
    with pytest.raises(CodebookError) as info:
        read_document(path)
    assert "duplicate key 'a'" in info.value.lines()[0]


def test_merge_keys_are_not_duplicates(tmp_path: Path) -> None:
    path = tmp_path / "m.yaml"
    path.write_text("base: &b {x: 1, y: 2}\nderived:\n  <<: *b\n  y: 3\n")
    assert read_document(path)["derived"] == {"x": 1, "y": 3}


def test_unsafe_tags_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "u.yaml"
    path.write_text("a: !!python/object/apply:os.system ['true']\n")
    with pytest.raises(CodebookError) as info:
        read_document(path)
    assert "malformed YAML" in info.value.lines()[0]


def test_line_of_follows_the_location(tmp_path: Path) -> None:
    path = tmp_path / "l.yaml"
    path.write_text("top:\n  items:\n    - {a: 1}\n    - b: 2\n      c: 3\n")
    assert line_of(path, ("top", "items", 1, "c")) == 5
    assert line_of(path, ("top", "items", 0)) == 3
    assert line_of(path, ("top", "missing")) == 1
