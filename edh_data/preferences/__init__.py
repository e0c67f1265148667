"""Pairwise preference data: simulate raters, audit the choices.

Takes a compiled dataset and a rater pool, or a preference file. Gives preference files (CSV,
JSONL, parquet) that the trainer reads (Label Studio's round trip is :mod:`edh_data.labelstudio`),
a Bradley-Terry audit of which biases explain the choices, and a pool's best-action policy
checked against the paper's own claims.
"""

from edh_data.preferences.audit import audit, refuse_undecided
from edh_data.preferences.constraints import check_pool, constraints_markdown, fit_bias
from edh_data.preferences.pairs import Pairs, load_preferences, write_preferences
from edh_data.preferences.raters import load_pool, simulate
from edh_data.preferences.report import AUDIT_COMMAND, render_audit, write_audit

__all__ = [
    "AUDIT_COMMAND",
    "Pairs",
    "audit",
    "check_pool",
    "constraints_markdown",
    "fit_bias",
    "load_pool",
    "load_preferences",
    "refuse_undecided",
    "render_audit",
    "simulate",
    "write_audit",
    "write_preferences",
]
