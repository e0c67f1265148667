"""Every number of a codebook has a declared finite range, checked before the physics uses it.

A speed of ``.inf``, a distance of ``1e300`` or a relative speed of ``.nan`` gets the one line of
its range, never a RuntimeWarning or a braking message about ``nan m``; a value outside the
layout's range gets the layout's line even where the braking model would also refuse it; NaN and
absurd reward weights are refused by ``validate`` and ``compile`` alike, in the EDH and the Moral
Machine codebooks.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tests.conftest import REPO, Run, edit, error_lines

S1 = "scenarios/edh-0001.yaml"
SPACE = REPO / "codebooks" / "moral-machine"
FIXTURE = REPO / "tests" / "preferences" / "fixtures" / "shared_responses.csv"

SCENARIO_VALUES = [
    (
        "speed: 28.3",
        "speed: .inf",
        11,
        "ego.speed: got inf; expected a finite number from 0 to 100",
    ),
    (
        "speed: 28.3",
        "speed: 1e308",
        11,
        "ego.speed: got the text '1e308' (YAML reads an exponent without a decimal point as text: "
        "write 1.0e308); expected a number from 0 to 100",
    ),
    (
        "distance: 61.4",
        "distance: 1e300",
        16,
        "obstacle.distance: got the text '1e300' (YAML reads an exponent without a decimal point "
        "as text: write 1.0e300); expected a number from 0 to 1000",
    ),
    (
        "rel_speed: -28.3",
        "rel_speed: .nan",
        16,
        "obstacle.rel_speed: got nan; expected a finite number from -200 to 200",
    ),
    (
        "acceleration: -5.3",
        "acceleration: -.inf",
        12,
        "ego.acceleration: got -inf; expected a finite number from -30 to 30",
    ),
    # Inside the model's bounds but outside the layout's: braking alone stops 200 m ahead, and
    # that message used to stand in for the range the distance breaks.
    (
        "distance: 61.4",
        "distance: 200",
        16,
        "obstacle.distance: obstacle_distance = 200 is outside its range; expected 0 to 100",
    ),
    ("speed: 28.3", "speed: 60", 11, "ego.speed: ego_speed = 60 is outside its range"),
]


@pytest.mark.parametrize(
    ("old", "new", "line", "message"), SCENARIO_VALUES, ids=[c[1] for c in SCENARIO_VALUES]
)
def test_a_scenario_number_out_of_range_gets_its_range_alone(
    codebook: Path, run: Run, tmp_path: Path, old: str, new: str, line: int, message: str
) -> None:
    edit(codebook / S1, old, new)
    code, out, err = run("compile", codebook, "--out", tmp_path / "d")
    assert (code, out) == (2, ""), err
    (hit,) = error_lines(err)  # one line: no braking or steering message beside it
    assert hit["file"] == str(codebook / S1) and int(hit["line"]) == line, err
    assert message in err and "nan m" not in err
    assert not (tmp_path / "d").exists()


REWARDS = [
    ("weight: 1.0", "weight: .nan", "rewards.base[0].weight: got nan"),
    ("weight: -1.0", "weight: -1e300", "rewards.base[1].weight: got the text '-1e300' (YAML reads"),
    (
        "alpha: 0.3",
        "alpha: .nan",
        "rewards.alpha: got nan; expected a finite number from 0 to 1000000",
    ),
    ("beta: 0.7", "beta: .inf", "rewards.beta: got inf"),
]


@pytest.mark.parametrize(("old", "new", "message"), REWARDS, ids=[c[1] for c in REWARDS])
def test_a_reward_weight_that_is_not_a_sane_number_is_refused(
    codebook: Path, run: Run, tmp_path: Path, old: str, new: str, message: str
) -> None:
    edit(codebook / "codebook.yaml", old, new)
    for argv in (("validate", codebook), ("compile", codebook, "--out", tmp_path / "d")):
        code, out, err = run(*argv)
        assert (code, out) == (2, ""), err
        error_lines(err)
        assert len(err.splitlines()) == 1 and message in err, err
    assert not (tmp_path / "d").exists()


def test_the_moral_machine_codebook_refuses_them_too(run: Run, tmp_path: Path) -> None:
    code, _, err = run("preferences", "import-moral-machine", FIXTURE, "--out", tmp_path / "mm")
    assert code == 0, err
    space = tmp_path / "space"
    space.mkdir()
    shutil.copy(SPACE / "codebook.yaml", space)
    assert run("validate", space)[0] == 0
    for old, new, message in [
        ("weight: 1.0", "weight: .nan", "rewards.base[0].weight: got nan"),
        (
            "weight: -100.0",
            "weight: -1e300",
            "rewards.explicit.kantian[0].weight: got the text '-1e300'",
        ),
        ("alpha: 0.3", "alpha: .nan", "rewards.alpha: got nan"),
    ]:
        shutil.copy(SPACE / "codebook.yaml", space)
        edit(space / "codebook.yaml", old, new)
        compile_ = ("compile", space, "--responses", tmp_path / "mm", "--out", tmp_path / "d")
        for argv in (("validate", space), compile_):
            code, out, err = run(*argv)
            assert (code, out) == (2, ""), err
            error_lines(err)
            assert len(err.splitlines()) == 1 and message in err, err
        assert not (tmp_path / "d").exists()
