"""One certificate entry checked: every field that compile's columns, the card, ``report``'s
reachable-set picture and ``validate --certify`` read, so that an edited certificate file (or a
field tool's wrong output) is one error line rather than a traceback or a NaN column."""

from __future__ import annotations

import math
from typing import Any

VERDICTS = ("forced", "escape", "unproven")
ESCAPE_KEYS = ("t_s", "x_m", "y_m", "heading_rad", "speed")
"""The escape's end state, the dataset's ``escape_*`` columns."""
ESCAPE_FIGURES = (*ESCAPE_KEYS, "brake_share", "offset_m")
"""Every number of an escape (``validate --certify`` names the manoeuvre)."""
MOST_SLICES = 100_000
"""More time steps than any horizon (30 s) at any export step has."""


def _number(v: Any, low: float = -math.inf, high: float = math.inf) -> bool:
    """A finite JSON number (not a bool) in [low, high]."""
    return (
        isinstance(v, int | float)
        and not isinstance(v, bool)
        and math.isfinite(v)
        and low <= v <= high
    )


def _rectangle(r: Any) -> bool:
    return isinstance(r, list) and len(r) == 4 and all(_number(c) for c in r)


def _slices(slices: Any) -> bool:
    """A list of ``[t, [[x0, x1, y0, y1], ...]]`` with finite numbers."""
    return (
        isinstance(slices, list)
        and 0 < len(slices) <= MOST_SLICES
        and all(
            isinstance(s, list)
            and len(s) == 2
            and _number(s[0], 0.0)
            and isinstance(s[1], list)
            and all(_rectangle(r) for r in s[1])
            for s in slices
        )
    )


def entry_problem(entry: dict[str, Any]) -> tuple[str, str] | None:
    """What is wrong with one entry (whose ``id`` and ``verdict`` are known good), as (what is
    wrong, what was expected), or None."""
    sid, verdict = entry["id"], entry["verdict"]
    escape = entry.get("escape")
    if (verdict == "escape") != isinstance(escape, dict):
        return f"scenario '{sid}': escape {repr(escape)[:60]}", "an end state with escape"
    if isinstance(escape, dict):
        for key in ESCAPE_FIGURES:
            if not _number(escape.get(key)):
                return f"scenario '{sid}': escape {key} is {escape.get(key)!r}", "a number"
    empty = entry.get("empty_at_s")
    if verdict == "forced" and not _number(empty, 0.0):
        return f"scenario '{sid}': forced with empty_at_s {empty!r}", "a finite time >= 0 (s)"
    if verdict != "forced" and empty is not None:
        return f"scenario '{sid}': {verdict} with empty_at_s {empty!r}", "null unless forced"
    passed = entry.get("passed_at_s")
    if passed is not None and (verdict == "forced" or not _number(passed, 0.0)):
        return (
            f"scenario '{sid}': {verdict} with passed_at_s {passed!r}",
            "null, or for a set that did not empty the time (s >= 0) a cell passed every object",
        )
    for key, low in (("accel", 1e-9), ("horizon_s", 1e-9), ("seconds", 0.0)):
        if not _number(entry.get(key), low):
            return f"scenario '{sid}': {key} is {entry.get(key)!r}", "a finite positive number"
    if not _number(entry.get("grid_m"), 0.05, 1.0):
        return f"scenario '{sid}': grid_m is {entry.get('grid_m')!r}", "Reach's grid, 0.05 to 1 m"
    nodes = entry.get("nodes_last")
    if not isinstance(nodes, int) or isinstance(nodes, bool) or nodes < 0:
        return f"scenario '{sid}': nodes_last is {nodes!r}", "a whole number >= 0"
    start = entry.get("start")
    if not (isinstance(start, list) and len(start) == 2 and all(_number(c) for c in start)):
        return f"scenario '{sid}': start is {start!r}", "the car's start [x, y] (m)"
    if not _slices(entry.get("slices")):
        return (
            f"scenario '{sid}': slices are not a list of [t, rectangles]",
            "per step [t, [[x0, x1, y0, y1], ...]] with finite numbers",
        )
    return None
