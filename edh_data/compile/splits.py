"""The train/test split: stratified, seeded, and stable when scenarios are added.

Within each stratum (one label of the ``stratify_by`` framework), scenarios are ranked by
``sha256(f"{seed}:{scenario_id}")`` and the first ``floor(test_fraction * n + 1/2)`` go to test.
A scenario's rank depends only on its own id, so adding one scenario to a stratum moves at most one
other scenario of that stratum (the one pushed across the cut, or pulled over it when the stratum's
test count rises), and none of any other stratum.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Sequence

import numpy as np


def rank_keys(ids: Sequence[str], seed: int) -> list[str]:
    """The hex sha256 of ``seed:id`` for each id: the order within a stratum."""
    return [hashlib.sha256(f"{seed}:{i}".encode()).hexdigest() for i in ids]


def test_mask(
    ids: Sequence[str], strata: np.ndarray, test_fraction: float, seed: int
) -> np.ndarray:
    """bool [n]: True for the scenarios placed in test.

    ``strata`` is int64 [n], the stratum (label index) of each scenario.
    """
    keys = rank_keys(ids, seed)
    test = np.zeros(len(ids), dtype=bool)
    for stratum in np.unique(strata):
        members = np.flatnonzero(strata == stratum)
        ordered = sorted(members, key=lambda i: keys[i])
        take = math.floor(test_fraction * len(members) + 0.5)
        test[ordered[:take]] = True
    return test
