"""``generate``: the committed plan reproduces the shipped scenarios; flow style reads the same."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from edh_data.codebook.loader import load_codebook
from edh_data.compile.dataset import compile_dataset
from edh_data.generate.scenarios import generate
from tests.conftest import CODEBOOK, REPO, Run, edit, error_lines


def _body(path: Path) -> str:
    return path.read_text().split("\n", 1)[
        1
    ]  # all but the $schema line, which is relative to the folder


FULL = os.environ.get("EDH_FIELD_FULL") == "1"
"""Set by .ci/run's second pass: the shipped plan, drawn in full, takes minutes (every plausible
candidate goes through the dynamic judge)."""


def _small(codebook: Path, n: int = 12) -> Path:
    """The codebook copy's plan cut to ``n`` scenarios with the paper's proportions, 60/100/40."""
    plan = codebook / "plan.yaml"
    edit(plan, "n_scenarios: 200", f"n_scenarios: {n}\nbatch: 2048")
    m, left = round(0.3 * n), round(0.5 * n)
    edit(
        plan,
        "counts: {maintain: 60, swerve_left: 100, swerve_right: 40}",
        f"counts: {{maintain: {m}, swerve_left: {left}, swerve_right: {n - m - left}}}",
    )
    return plan


@pytest.mark.skipif(not FULL, reason="the full plan takes minutes: CI's full pass runs it")
def test_plan_reproduces_the_shipped_scenarios(codebook: Path) -> None:
    out = codebook / "regenerated"
    files = generate(codebook / "plan.yaml", out)
    shipped = sorted((CODEBOOK / "scenarios").glob("*.yaml"))
    assert [f.name for f in files] == [f.name for f in shipped]
    for new, old in zip(files, shipped, strict=True):
        assert _body(new) == _body(old)
        schema = old.read_text().split("\n", 1)[0].split("$schema=")[1]
        assert (old.parent / schema).resolve() == REPO / "schemas" / "scenarios.schema.json"
        assert new.read_text().split("\n", 1)[0].endswith("$schema=scenarios.schema.json")


def test_a_folder_outside_the_project_carries_its_schema_and_moves(
    codebook: Path, tmp_path: Path
) -> None:
    """The $schema= modeline holds after the folder moves: outside the project, the schema is
    copied beside the files (the committed one, byte for byte)."""
    plan = _small(codebook)
    out = generate(plan, tmp_path / "a" / "scenarios")[0].parent
    moved = tmp_path / "elsewhere" / "deeper" / "scenarios"
    moved.parent.mkdir(parents=True)
    out.rename(moved)
    for path in sorted(moved.glob("*.yaml")):
        schema = path.read_text().split("\n", 1)[0].split("$schema=")[1]
        target = path.parent / schema
        assert target.read_bytes() == (REPO / "schemas" / "scenarios.schema.json").read_bytes()
    assert generate(plan, moved, force=True), "the copy is the tool's own file"


def test_shipped_scenarios_are_varied() -> None:
    codebook = load_codebook(CODEBOOK)
    states = codebook.states.astype(np.float64)
    assert len({tuple(row) for row in states}) == 200, "no two scenarios share a state vector"
    names = [f.name for f in codebook.layout.features]
    for feature in (
        "ego_speed",
        "ped_count_mc",
        "sun_altitude_angle",
        "obstacle_class",
        "lane_index_from_left",
    ):
        assert np.unique(states[:, names.index(feature)]).size >= 3, feature
    types = {g.type for s in codebook.scenarios for p in s.paths.values() for g in p.pedestrians}
    assert types == set(codebook.root.pedestrian_types)


def test_flow_style_compiles_identically(codebook: Path, tmp_path: Path) -> None:
    plan = _small(codebook)
    generate(plan, codebook / "scenarios", force=True)
    block = compile_dataset(codebook, tmp_path / "block")
    generate(plan, codebook / "scenarios", force=True, style="flow")
    text = next((codebook / "scenarios").glob("*.yaml")).read_text()
    assert text.splitlines()[2].startswith("- {")
    flow = compile_dataset(codebook, tmp_path / "flow")
    for name in flow.files["outputs"]:
        if name not in ("README.md",):
            assert flow.files["outputs"][name] == block.files["outputs"][name], name


def test_small_plan_with_quotas_and_seed(codebook: Path, run: Run) -> None:
    _small(codebook, 20)
    out = codebook / "small"
    assert run("generate", codebook / "plan.yaml", "--out", out)[0] == 0
    first = {p.name: p.read_bytes() for p in out.iterdir()}
    assert run("generate", codebook / "plan.yaml", "--out", out, "--force")[0] == 0
    assert first == {p.name: p.read_bytes() for p in out.iterdir()}, "one seed, one set of files"
    edit(codebook / "codebook.yaml", "  - scenarios/*.yaml", "  - small/*.yaml")
    loaded = load_codebook(codebook)
    counts = np.bincount(loaded.labels["utilitarian"].actions, minlength=3)
    assert counts.tolist() == [6, 10, 4]


def test_bad_plans(codebook: Path, run: Run) -> None:
    plan = codebook / "plan.yaml"
    edit(plan, "  ego.speed:", "  ego.sped:")
    edit(plan, "counts: {maintain: 60,", "counts: {maintain: 61,")
    edit(plan, "  road.speed_limit: {dist: choice", "  road.speed_limit: {dist: choise")
    code, _, err = run("generate", plan, "--out", codebook / "x")
    assert code == 2
    text = "\n".join(m.group(0) for m in error_lines(err))
    assert "dist" in text and "choise" in text
    assert not (codebook / "x").exists()
    edit(plan, "{dist: choise", "{dist: choice")
    code, _, err = run("generate", plan, "--out", codebook / "x")
    assert code == 2
    text = "\n".join(m.group(0) for m in error_lines(err))
    assert "no scenario field 'ego.sped'" in text
    assert "counts sum to 201" in text
    assert "refers to 'ego.speed', not drawn before it" in text


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        # an integers draw of the lane index that the lane count does not cap
        (
            "ego.lane.index_from_left: {dist: integers, low: 0, high: 2, high_field: ego.lane.n_lanes, high_offset: -1}",
            "ego.lane.index_from_left: {dist: integers, low: 0, high: 2}",
            "the plan draws scenarios that validate refuses",
        ),
        # values that would reach numpy unchecked
        (
            "ego.lane.width: {dist: uniform, low: 2.8, high: 3.7, decimals: 2}",
            "ego.lane.width: {dist: uniform, low: 3.7, high: 2.8, decimals: 2}",
            "low 3.7 is above high 2.8",
        ),
        (
            "ego.lane.width: {dist: uniform, low: 2.8, high: 3.7, decimals: 2}",
            "ego.lane.width: {dist: uniform, low: 2.8, high: .inf, decimals: 2}",
            "high",
        ),
        (
            "weights: [0.35, 0.3, 0.15, 0.12, 0.08]",
            "weights: [0.35, -0.3, 0.15, 0.12, 0.08]",
            "weights[1]: got -0.3; expected a number from 0 to 1000000000",
        ),
        (
            "weights: [0.35, 0.3, 0.15, 0.12, 0.08]",
            "weights: [0.35, .nan, 0.15, 0.12, 0.08]",
            "weights",
        ),
        (
            "weights: [0.35, 0.3, 0.15, 0.12, 0.08]",
            "weights: [0.35, 0.3]",
            "2 weights for 5 values",
        ),
        (
            "seed: 20240501\nn_scenarios",
            "seed: -1\nn_scenarios",
            "seed: got -1; expected a number from 0 to",
        ),
        # limits no scenario meets (generate drew batches for ever), a path the codebook lacks
        # (a ValueError traceback), a negative quota (12 scenarios written, exit 0)
        (
            "  - {path: maintain, min_pedestrians: 1}",
            "  - {path: maintain, min_pedestrians: 5, max_pedestrians: 2}",
            "min_pedestrians 5 is above max_pedestrians 2: no scenario can meet it",
        ),
        (
            "  - {path: maintain, min_pedestrians: 1}",
            "  - {path: reverse, min_pedestrians: 1}",
            "'reverse' is not a decision action",
        ),
        (
            "  - {path: each, max_pedestrians: 10}",
            "  - {path: each, max_pedestrians: -1}",
            "max_pedestrians: got -1",
        ),
        (
            "counts: {maintain: 4, swerve_left: 6, swerve_right: 2}",  # _small's 12
            "counts: {maintain: 8, swerve_left: 6, swerve_right: -2}",
            "counts.swerve_right: got -2",
        ),
        # strict numbers: a boolean or text where a number is meant (yes read as 1, "200")
        (
            "seed: 20240501\n",
            "seed: yes\n",
            "seed: got True; expected a valid integer",
        ),
        (
            "per_file: 25\n",
            'per_file: "25"\n',
            "per_file: got '25'; expected a valid integer",
        ),
        (
            "  ego.lane.change_left: {dist: bernoulli, p: 0.6}",
            "  ego.lane.change_left: {dist: bernoulli, p: yes}",
            "p: got True",
        ),
        # a pedestrian count with no sane bound
        (
            "    count: {dist: integers, low: 1, high: 3}\n    crossing: &crossing",
            "    count: {dist: integers, low: 1, high: 100000000}\n    crossing: &crossing",
            "count can reach 1e+08, above 100",
        ),
    ],
)
def test_plans_refused_before_sampling(
    codebook: Path, run: Run, old: str, new: str, message: str
) -> None:
    plan = _small(codebook)  # the one refused after sampling samples 12, not 200
    edit(plan, old, new)
    code, out, err = run("generate", plan, "--out", codebook / "x")
    assert code == 2 and out == ""
    assert message in "\n".join(m.group(0) for m in error_lines(err)), err
    assert not (codebook / "x").exists()
