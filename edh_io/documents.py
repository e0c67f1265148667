"""YAML read safely and strictly, by both packages: a mapping key given twice is an error, where
``yaml.safe_load`` keeps the last value silently."""

from __future__ import annotations

from typing import Any

import yaml
from yaml.nodes import MappingNode

_Parser: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class DuplicateKey(Exception):
    """A mapping key given twice: the key, the line it is given again on and the line it was
    first given on (1-based)."""

    def __init__(self, key: object, line: int, first: int) -> None:
        super().__init__(f"duplicate key {key!r}")
        self.key, self.line, self.first = key, line, first


class UniqueKeyLoader(_Parser):  # type: ignore[misc, valid-type]
    """The safe loader (libyaml's where installed), with a mapping key given twice an error."""

    def construct_mapping(self, node: MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                if key in seen:
                    raise DuplicateKey(key, key_node.start_mark.line + 1, seen[key])
            except TypeError:
                continue  # an unhashable key: the base constructor reports it
            seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)


def load_yaml(text: str) -> Any:
    """``yaml.safe_load``, refusing a mapping key given twice (:class:`DuplicateKey`)."""
    return yaml.load(text, Loader=UniqueKeyLoader)  # a safe loader: no tag runs code
