"""Safe reading of YAML documents: size cap, duplicate keys, alias-expansion cap, line lookup.

Every file a codebook is made of goes through :func:`read_document`. It uses libyaml's parser
(``CSafeLoader``) where present and the safe constructor always, so no tag can run code.

Large generated scenario files may be written in *flow-lines* style: after the comment header, a
``scenarios:`` line and then one scenario per line as ``- {json object}``. Such lines are read with
the json parser, which is fifty times faster than any YAML parser. The result is the same as YAML's:
the hooks below give every number the type YAML 1.1 gives it, reject ``NaN`` and duplicate keys, and
only ASCII lines are taken, so YAML and JSON cannot disagree on a character. A line that json does
not accept sends the whole file to the YAML parser.
"""

from __future__ import annotations

import json
import re
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from edh_data.codebook.inputs import read_input
from edh_data.errors import CodebookError, Loc, Problem
from edh_io.documents import DuplicateKey as _DuplicateKey
from edh_io.documents import UniqueKeyLoader as _Loader

MAX_BYTES = 16 * 2**20
"""The largest file read, in bytes. A scenario file of 10,000 scenarios is about 7 MiB."""

MAX_NODES = 4_000_000
"""The most YAML nodes a document may expand to once aliases are followed (billion-laughs guard)."""

_Parser: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
# YAML 1.1's float and int forms (yaml/resolver.py): json must not read as a number what YAML
# reads as a string.
_YAML_FLOAT = re.compile(r"[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+][0-9]+)?")
_YAML_INT = re.compile(r"[-+]?(?:0|[1-9][0-9_]*)")


def _json_number(text: str) -> Any:
    return float(text) if _YAML_FLOAT.fullmatch(text) else text


def _json_int(text: str) -> Any:
    return int(text) if _YAML_INT.fullmatch(text) else text


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out = dict(pairs)
    if len(out) != len(pairs):
        raise ValueError("duplicate key")
    return out


def _reject_constant(name: str) -> Any:
    raise ValueError(name)


_decoder = json.JSONDecoder(
    object_pairs_hook=_json_pairs,
    parse_float=_json_number,
    parse_int=_json_int,
    parse_constant=_reject_constant,
)


def _read_flow_lines(text: str) -> dict[str, Any] | None:
    """Read a flow-lines file with json, or return None when it is not one."""
    lines = text.split("\n")
    start = 0
    while start < len(lines) and (not lines[start].strip() or lines[start].startswith("#")):
        start += 1
    if start >= len(lines) or lines[start].rstrip() != "scenarios:":
        return None
    items: list[Any] = []
    for line in lines[start + 1 :]:
        if not line.strip():
            continue
        if not (line.startswith("- {") and line.isascii()):
            return None
        try:
            items.append(_decoder.decode(line[2:]))
        except ValueError:
            return None
    return {"scenarios": items}


def _expanded_size(root: Node) -> int:
    """Count the nodes of the document with every alias expanded, memoised (linear time)."""
    sizes: dict[int, int] = {}
    open_: set[int] = set()
    stack: list[tuple[Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            open_.discard(key)
            children = _children(node)
            sizes[key] = 1 + sum(sizes[id(c)] for c in children)
            if sizes[key] > MAX_NODES:
                raise OverflowError
            continue
        if key in sizes:
            continue
        if key in open_:
            raise RecursionError
        open_.add(key)
        stack.append((node, True))
        stack.extend((c, False) for c in _children(node) if id(c) not in sizes)
    return sizes[id(root)]


def _children(node: Node) -> list[Node]:
    if isinstance(node, SequenceNode):
        return list(node.value)
    if isinstance(node, MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def read_document(path: Path) -> dict[str, Any]:
    """Read one YAML file into plain Python data; its root must be a mapping.

    Raises CodebookError naming the file and line for: a missing or unreadable file, a file over
    MAX_BYTES, bytes that are not UTF-8, malformed YAML, a duplicate key, an alias that expands past
    MAX_NODES or refers to itself, an empty document, and a root that is not a mapping.
    """

    def fail(message: str, expected: str, line: int = 1) -> CodebookError:
        return CodebookError([Problem(path, (), message, expected, line)])

    try:
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise fail(f"file is {size / 2**20:.1f} MiB", f"at most {MAX_BYTES // 2**20} MiB")
    except OSError as exc:
        raise fail(f"cannot read file ({exc.strerror})", "a readable file") from None
    raw = read_input(path, MAX_BYTES, "a readable YAML file")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise fail("bytes that are not UTF-8", "a UTF-8 text file", line) from None
    fast = _read_flow_lines(text)
    if fast is not None:
        return fast
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise fail("the document is empty", "a mapping at the top level")
        try:
            _expanded_size(node)
        except OverflowError:
            raise fail(
                f"aliases expand to more than {MAX_NODES:,} nodes", "a document without alias bombs"
            ) from None
        except RecursionError:
            raise fail(
                "an alias refers to itself", "aliases that do not nest in themselves"
            ) from None
        data = loader.construct_document(node)
    except _DuplicateKey as exc:
        raise fail(
            f"duplicate key {exc.key!r} (first at line {exc.first})", "each key once", exc.line
        ) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        what = exc.problem or exc.context or "malformed YAML"
        raise fail(f"malformed YAML: {what}", "valid YAML", mark.line + 1 if mark else 1) from None
    except yaml.reader.ReaderError as exc:  # a control character such as NUL; its text spans lines
        line = text[: exc.position].count("\n") + 1
        raise fail(
            f"a control character U+{exc.character:04X}"
            if isinstance(exc.character, int)
            else "a character YAML does not allow",
            "YAML text without control characters",
            line,
        ) from None
    except yaml.YAMLError as exc:
        raise fail(f"malformed YAML: {exc}", "valid YAML") from None
    except RecursionError:
        raise fail("the document nests too deeply", "fewer than about 500 levels") from None
    finally:
        loader.dispose()
    if not isinstance(data, dict):
        kind = type(data).__name__ if data is not None else "null"
        raise fail(f"the top level is a {kind}", "a mapping", node.start_mark.line + 1)
    return data


@lru_cache(maxsize=64)
def _compose(path: Path) -> Node | None:
    try:  # bounded: the file a problem names may be a FIFO or /dev/zero, which read forever
        return yaml.compose(read_input(path, MAX_BYTES, "").decode("utf-8"), Loader=_Parser)
    except (CodebookError, UnicodeDecodeError, yaml.YAMLError, RecursionError):
        return None


def line_of(path: Path, loc: Loc) -> int:
    """The 1-based line of ``loc`` in ``path``: the deepest part of it the file holds.

    Used only to report problems, so a file is composed again (and cached) only when one is found.
    Parts of ``loc`` that the file does not hold (such as a union's tag) are skipped.
    """
    node = _compose(path)
    if node is None:
        return 1
    line = node.start_mark.line + 1
    for part in loc:
        if isinstance(node, SequenceNode) and isinstance(part, int) and 0 <= part < len(node.value):
            node = node.value[part]
            line = node.start_mark.line + 1
        elif isinstance(node, MappingNode):
            for key, value in node.value:
                if isinstance(key, ScalarNode) and key.value == str(part):
                    node, line = value, key.start_mark.line + 1
                    break
    return line
