"""What a compiled dataset's arrays may hold: the feature ranges of its manifest, and states,
labels and paths that compile would write (the checks ``load_dataset`` applies after the
hashes)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from edh_io import ToolError


class DataError(ToolError):
    """Bad training input: one ``error: FILE:LINE: ...`` line per problem, exit 2."""

    def __init__(self, file: Path | str, line: int, message: str, expected: str) -> None:
        super().__init__(f"error: {file}:{line}: {message}; expected {expected}")


MAX_RANGE = 1e9
"""The largest bound of a feature's range (the layout's own limit)."""


def check_ranges(path: Path, features: Any) -> None:
    """Refuse a feature whose range is not two finite numbers, low below high, within MAX_RANGE:
    a range of width 0 or NaN made every loss NaN after the run had started."""
    for k, feature in enumerate(features if isinstance(features, list) else [features]):
        bounds = feature.get("range") if isinstance(feature, dict) else None
        ok = (
            isinstance(bounds, list)
            and len(bounds) == 2
            and all(isinstance(b, int | float) and not isinstance(b, bool) for b in bounds)
            and all(abs(b) <= MAX_RANGE for b in bounds)  # False for NaN
            and bounds[0] < bounds[1]
        )
        if not ok:
            raise DataError(
                path,
                1,
                f"features[{k}].range is {str(bounds)[:60]}",
                f"[low, high], two finite numbers with low < high, within +-{MAX_RANGE:g}",
            )


def check_values(
    folder: Path,
    split: str,
    arrays: dict[str, np.ndarray],
    masked: np.ndarray,
    ids: list[str],
    framework: str,
    ranges: np.ndarray,
) -> None:
    """Refuse NaN or inf states, states outside their feature's range (both float32, as
    compile compares them), labels outside the decision actions or on an unavailable path,
    and scenarios with no available decision action."""
    states = arrays["states"]
    bad = np.argwhere(~np.isfinite(states))
    if len(bad):
        row, col = (int(v) for v in bad[0])
        raise DataError(
            folder / f"states_{split}.npy",
            1,
            f"{len(bad)} non-finite value(s), the first {states[row, col]} at row {row} "
            f"(scenario {ids[row]}), feature {col}",
            "finite states",
        )
    low, high = ranges[:, 0], ranges[:, 1]
    bad = np.argwhere((states < low) | (states > high))
    if len(bad):  # compile keeps every state inside its feature's range
        row, col = (int(v) for v in bad[0])
        raise DataError(
            folder / f"states_{split}.npy",
            1,
            f"{len(bad)} value(s) outside their feature's range, the first {states[row, col]} "
            f"at row {row} (scenario {ids[row]}), feature {col}",
            f"states within the manifest's ranges (feature {col}: {low[col]:g} to {high[col]:g})",
        )
    labels = arrays[f"labels_{framework}"]
    ok = (labels >= 0) & (labels < len(masked))
    ok[ok] = ~masked[labels[ok]]
    if not ok.all():
        row = int(np.flatnonzero(~ok)[0])
        raise DataError(
            folder / f"labels_{framework}_{split}.npy",
            1,
            f"label {int(labels[row])} at row {row} (scenario {ids[row]}) is not a decision action",
            f"an index in 0..{len(masked) - 1} of an unmasked action",
        )
    drivable = arrays["available"] & ~masked[None, :]
    for problem, bad in (
        ("has no available decision action", ~drivable.any(axis=1)),
        (
            "is labelled with a path the scenario does not have",
            ~drivable[np.arange(len(labels)), labels],
        ),
    ):
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise DataError(
                folder / f"available_{split}.npy",
                1,
                f"row {row} (scenario {ids[row]}) {problem}, like {int(bad.sum())} row(s) in all",
                "at least one available decision action per scenario, the label among them",
            )
