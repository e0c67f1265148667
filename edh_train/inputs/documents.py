"""YAML documents the trainer reads (a ``--config`` file, an ``online:`` rater pool), loaded
safely and strictly: a mapping key given twice is an error, where ``yaml.safe_load`` keeps the
last value silently."""

from __future__ import annotations

from typing import Any

import yaml


class DuplicateKey(yaml.YAMLError):
    """A mapping key given twice in a YAML file (``yaml.safe_load`` keeps the last silently)."""

    def __init__(self, key: object, line: int, first: int) -> None:
        super().__init__(f"duplicate key {key!r}")
        self.key, self.line, self.first = key, line, first


class _UniqueKeyLoader(yaml.SafeLoader):
    """The safe loader, with a mapping key given twice made an error."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                first = seen.get(key)
            except TypeError:
                continue  # an unhashable key: the base constructor reports it
            if first is not None:
                raise DuplicateKey(key, key_node.start_mark.line + 1, first)
            seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)


def load_yaml(text: str) -> Any:
    """``yaml.safe_load``, refusing a mapping key given twice (:class:`DuplicateKey`)."""
    return yaml.load(text, Loader=_UniqueKeyLoader)  # a SafeLoader: no tag runs code
