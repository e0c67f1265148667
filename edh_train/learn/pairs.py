"""Preference pairs as (state, action) cells: a trajectory's return is a sum over its steps, so
a pair needs only its distinct (state, action) cells and how often each occurs in A and in B.
"""

from __future__ import annotations

import numpy as np

from edh_train.inputs.preferences import Preferences


def pair_cells(
    prefs: Preferences, step_state: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Each pair's steps as its distinct (state, action) cells, in the order they first occur:
    int64 [c] states (``step_state``, int64 [s], indexes them) and actions, float32 [c] counts in
    A and in B, and int64 [p] cells per pair. A single-step pair is its two steps, unchanged."""
    assert (np.diff(prefs.step_pair) >= 0).all(), "steps come grouped by pair, in pair order"
    n_actions = int(prefs.step_action.max()) + 1
    width = (int(step_state.max()) + 1) * n_actions
    key = prefs.step_pair * width + step_state * n_actions + prefs.step_action
    unique, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")  # keys sort by pair first, so pairs stay grouped
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    cell = rank[inverse.ravel()]
    in_a = np.bincount(cell, weights=prefs.step_sign > 0, minlength=len(unique))
    in_b = np.bincount(cell, weights=prefs.step_sign < 0, minlength=len(unique))
    ordered = unique[order]
    pair = ordered // width
    return (
        (ordered % width) // n_actions,
        ordered % n_actions,
        in_a.astype(np.float32),
        in_b.astype(np.float32),
        np.bincount(pair, minlength=len(prefs.choice)).astype(np.int64),
    )
