"""What the annotator saw: ``shown_left`` in the preference format, and the audit's position term."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from edh_data.compile.facts import read_dataset
from edh_data.preferences.audit import audit
from edh_data.preferences.pairs import load_preferences, write_preferences
from edh_data.preferences.raters import load_pool, simulate
from edh_io import InputError

OLD = """pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,source
p1,edh-001,maintain,swerve_left,a,r1,1,human
"""


def test_files_without_the_column_still_read(dataset: Path, tmp_path: Path) -> None:
    path = tmp_path / "old.csv"
    path.write_text(OLD)
    pairs = load_preferences(path, read_dataset(dataset))
    assert pairs.shown_left.tolist() == [-1]


@pytest.mark.parametrize("suffix", [".csv", ".jsonl", ".parquet"])
def test_shown_left_round_trips(dataset: Path, tmp_path: Path, suffix: str) -> None:
    facts = read_dataset(dataset)
    pairs = simulate(facts, load_pool("utilitarian"), 30, seed=0)
    pairs = pairs._replace(shown_left=np.resize(np.array([0, 1, -1]), len(pairs.pair_id)))
    path = tmp_path / f"p{suffix}"
    write_preferences(pairs, facts, path)
    assert load_preferences(path, facts).shown_left.tolist() == pairs.shown_left.tolist()


def test_a_bad_side_is_refused(dataset: Path, tmp_path: Path) -> None:
    path = tmp_path / "bad.csv"
    path.write_text(
        OLD.replace("source\n", "source,shown_left\n").replace("human\n", "human,left\n")
    )
    with pytest.raises(
        InputError, match=r"bad.csv:2: shown_left 'left'; expected a, b or an empty"
    ):
        load_preferences(path, read_dataset(dataset))


def _sided(dataset: Path, pull: float, seed: int = 3) -> dict[str, object]:
    """Simulated choices shown on random sides; with probability ``pull`` the rater takes the
    left one instead of choosing."""
    facts = read_dataset(dataset)
    pairs = simulate(facts, load_pool("utilitarian"), 4000, seed=seed)
    rng = np.random.default_rng(seed)
    left = rng.integers(0, 2, len(pairs.pair_id))
    grab = rng.random(len(pairs.pair_id)) < pull
    choice = np.where(grab & (pairs.choice != 2), left, pairs.choice)
    return audit(pairs._replace(shown_left=left, choice=choice), facts)["pooled"]["terms"]


def test_audit_finds_a_position_bias_and_no_false_one(dataset: Path) -> None:
    biased = _sided(dataset, 0.3)["shown_left"]
    assert biased is not None and biased["ci95"][0] > 0.3, biased
    assert 0.05 < biased["delta_p"] < 0.5
    fair = _sided(dataset, 0.0)["shown_left"]
    # no false one at the 99% level: a 95% interval misses 0 one time in 20 by design, and on the
    # regenerated scenarios this seed's did (estimate 0.160, se 0.079, p 0.04)
    assert fair is not None and abs(fair["estimate"]) < 2.576 * fair["se"], fair


def test_simulated_raters_saw_no_screen(dataset: Path) -> None:
    facts = read_dataset(dataset)
    terms = audit(simulate(facts, load_pool("utilitarian"), 500, seed=0), facts)["pooled"]["terms"]
    assert terms["shown_left"] is None, "not identified without recorded sides"
