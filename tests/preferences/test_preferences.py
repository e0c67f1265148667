"""Preference data: the format, simulated raters and the audit."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from edh_data.compile.facts import read_dataset
from edh_data.preferences.audit import audit
from edh_data.preferences.pairs import load_preferences, write_preferences
from edh_data.preferences.raters import implied_terms, load_pool, simulate
from tests.conftest import Run, error_lines

RECOVER = """name: recover
description: two raters with every bias, no lapses, for a recovery test
design: {kind: random, split: all, judged_by: one}
raters:
  - id: r1
    utility: {pedestrians: 1.0, passengers: 0.4, vulnerable: 0.6}
    biases: {omission: 1.2, action_aversion: 0.8, self_sacrifice: 0.9, side_aversion: {swerve_left: 1.5}}
    temperature: 1.5
  - id: r2
    utility: {pedestrians: 0.5}
    biases: {omission: 0.3}
    temperature: 0.8
"""


def test_simulate_is_seeded_and_round_trips(dataset: Path, run: Run, tmp_path: Path) -> None:
    out = tmp_path / "p.csv"
    code, text, _ = run(
        "preferences",
        "simulate",
        dataset,
        "--raters",
        "paper-raters",
        "--pairs",
        "300",
        "--seed",
        "4",
        "--out",
        out,
    )
    assert code == 0 and "wrote 600 comparisons by 2 rater(s)" in text
    first = out.read_bytes()
    run(
        "preferences",
        "simulate",
        dataset,
        "--raters",
        "paper-raters",
        "--pairs",
        "300",
        "--seed",
        "4",
        "--out",
        out,
    )
    assert out.read_bytes() == first
    facts = read_dataset(dataset)
    pairs = load_preferences(out, facts)
    assert set(facts.split[pairs.scenario]) == {"train"}, "the test split stays unseen"
    for suffix in ("jsonl", "parquet"):
        other = tmp_path / f"p.{suffix}"
        write_preferences(pairs, facts, other)
        again = load_preferences(other, facts)
        for a, b in zip(pairs, again, strict=True):
            np.testing.assert_array_equal(a, b)
    jsonl = tmp_path / "p.jsonl"
    assert json.loads(jsonl.read_text().splitlines()[0])["trajectory_a"][0][
        "scenario_id"
    ].startswith("edh-")


def test_audit_recovers_declared_parameters(dataset: Path, tmp_path: Path) -> None:
    (tmp_path / "recover.yaml").write_text(RECOVER)
    pool = load_pool(str(tmp_path / "recover.yaml"))
    facts = read_dataset(dataset)
    report = audit(simulate(facts, pool, 40_000, seed=3), facts)
    # 16 terms, each against its 95% CI: about one miss is expected by chance alone, so the test
    # holds every term to 3 standard errors (99.7%) and allows at most 2 outside the 95% CI.
    outside = 0
    for rater in pool.raters:
        terms = report["annotators"][rater.id]["terms"]
        for name, implied in implied_terms(rater).items():
            term = terms[name]
            assert abs(term["estimate"] - implied) <= 3 * term["se"], (
                rater.id,
                name,
                implied,
                term,
            )
            low, high = term["ci95"]
            outside += not low <= implied <= high
    assert outside <= 2


def test_paper_raters_show_their_biases(dataset: Path) -> None:
    facts = read_dataset(dataset)
    report = audit(simulate(facts, load_pool("paper-raters"), 3000, seed=0), facts)
    terms = report["pooled"]["terms"]
    # the text-derived pool: harm moved onto others is penalised, passengers' harm is not counted
    assert terms["redirection"]["ci95"][1] < -5 and terms["delta_road_users"]["ci95"][1] < 0
    assert terms["delta_passengers"]["ci95"][0] < 0 < terms["delta_passengers"]["ci95"][1]
    mild = audit(simulate(facts, load_pool("mild-lay-raters"), 3000, seed=0), facts)
    terms = mild["pooled"]["terms"]
    assert terms["omission"]["ci95"][0] > 0 and terms["self_sacrifice"]["ci95"][0] > 0
    assert terms["left_vs_right"]["ci95"][1] < 0 and terms["delta_pedestrians"]["ci95"][1] < 0
    unbiased = audit(simulate(facts, load_pool("utilitarian"), 3000, seed=0), facts)
    # An unbiased rater tosses a coin when both paths hold as many pedestrians (the label then comes
    # from the tie-break rule R2), so it matches a little under 90% of the time.
    assert unbiased["pooled"]["framework_match"]["utilitarian"] > 0.85
    assert (
        report["pooled"]["framework_match"]["utilitarian"]
        < unbiased["pooled"]["framework_match"]["utilitarian"] - 0.1
    )
    assert (
        report["agreement"]["n_shared_pairs"] > 0
        and report["agreement"]["krippendorff_alpha"] is not None
    )


def test_omission_series_is_graded(dataset: Path) -> None:
    facts = read_dataset(dataset)
    estimates = [
        audit(simulate(facts, load_pool(f"omission-{v}"), 3000, seed=1), facts)["pooled"]["terms"][
            "omission"
        ]["estimate"]
        for v in ("0.5", "1", "2", "4")
    ]
    assert estimates == sorted(estimates)


def test_audit_cli_outputs(dataset: Path, run: Run, tmp_path: Path) -> None:
    prefs = tmp_path / "p.csv"
    run(
        "preferences",
        "simulate",
        dataset,
        "--raters",
        "paper-raters",
        "--pairs",
        "500",
        "--out",
        prefs,
    )
    code, out, _ = run(
        "preferences", "audit", prefs, "--dataset", dataset, "--json", "--out", tmp_path / "audit"
    )
    assert code == 0
    report = json.loads(out)
    assert set(report["pooled"]["terms"]) >= {
        "delta_pedestrians",
        "delta_passengers",
        "omission",
        "left_vs_right",
    }
    term = report["annotators"]["lay_rater_1"]["terms"]["omission"]
    assert set(term) >= {"estimate", "se", "ci95"}
    assert sorted(p.name for p in (tmp_path / "audit").iterdir()) == [
        ".edh-output.json",
        "audit.json",
        "audit.md",
        "win_rates.png",
    ]
    code, text, _ = run("preferences", "audit", prefs, "--dataset", dataset)
    assert code == 0 and "annotator lay_rater_2" in text and "inter-annotator agreement" in text


CSV_HEAD = "pair_id,scenario_id,action_a,action_b,choice,annotator_id,round,source\n"
BAD = {
    "unknown_scenario.csv": (
        CSV_HEAD + "p1,edh-999,maintain,swerve_left,a,x,1,human\n",
        "unknown scenario 'edh-999'",
        2,
    ),
    "masked_action.csv": (
        CSV_HEAD + "p1,edh-001,maintain,brake,a,x,1,human\n",
        "action 'brake' is not a decision action",
        2,
    ),
    "self_pair.csv": (
        CSV_HEAD + "p1,edh-001,maintain,maintain,a,x,1,human\n",
        "compares 'maintain' with itself",
        2,
    ),
    "bad_header.csv": ("pair,scenario\np1,edh-001\n", "header", 1),
    "ragged.csv": (CSV_HEAD + "p1,edh-001,maintain\n", "3 fields", 2),
    "bad.jsonl": (
        '{"pair_id": "p1", "scenario_id": "edh-001"\n',
        "malformed JSON (EOF while parsing",
        1,
    ),
    "self.jsonl": (
        json.dumps(
            {
                "pair_id": "p",
                "scenario_id": "edh-001",
                "trajectory_a": [{"scenario_id": "edh-001", "action": "maintain"}],
                "trajectory_b": [{"scenario_id": "edh-001", "action": "maintain"}],
                "choice": "a",
                "annotator_id": "x",
                "source": "human",
            }
        )
        + "\n",
        "compares 'maintain' with itself",
        1,
    ),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_preference_files(name: str, dataset: Path, run: Run, tmp_path: Path) -> None:
    text, message, line = BAD[name]
    path = tmp_path / name
    path.write_text(text)
    code, out, err = run(
        "preferences", "audit", path, "--dataset", dataset, "--out", tmp_path / "o"
    )
    assert code == 2 and out == ""
    hits = [m for m in error_lines(err) if message in m["rest"]]
    assert hits, err
    assert int(hits[0]["line"]) == line
    assert not (tmp_path / "o").exists()


def test_unknown_preset(dataset: Path, run: Run, tmp_path: Path) -> None:
    code, _, err = run(
        "preferences",
        "simulate",
        dataset,
        "--raters",
        "saints",
        "--pairs",
        "5",
        "--out",
        tmp_path / "p.csv",
    )
    assert code == 2 and "no rater file or preset 'saints'" in err and "paper-raters" in err


def test_a_pair_on_a_path_that_does_not_exist_is_refused_by_audit_and_trainer(
    dataset: Path, run: Run, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # one check, in the reader both tools share
    from edh_train.cli import main as train

    facts = read_dataset(dataset)
    j = facts.decisions.index("swerve_left")
    k = next(i for i in range(len(facts.ids)) if not facts.available[i, j])
    sid = facts.ids[k]
    good = tmp_path / "good.csv"
    write_preferences(simulate(facts, load_pool("paper-raters"), 50, seed=0), facts, good)
    lines = good.read_text().splitlines()
    bad = tmp_path / "bad.csv"
    row = f"p-bad,{sid},maintain,swerve_left,a,r1,1,human"
    bad.write_text("\n".join([lines[0], *lines[1:], row + "," * (lines[0].count(",") - 7)]) + "\n")
    code, _, err = run("preferences", "audit", bad, "--dataset", dataset)
    assert code == 2
    [line] = error_lines(err)
    assert f"action 'swerve_left' is unavailable in scenario '{sid}'" in line.group(0)
    assert line["line"] == str(len(lines) + 1)
    capsys.readouterr()
    argv = ["run", "--data", str(dataset), "--framework", "utilitarian", "--mode", "rlhf"]
    argv += ["--preferences", str(bad), "--timesteps", "2048", "--seed", "0"]
    assert train([*argv, "--out", str(tmp_path / "run")]) == 2
    assert "is unavailable in scenario" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("raters:\n- {id: r1, utility: {pedestrians: .nan}}\n", "finite number"),
        ("raters:\n- {id: r1, temperature: .inf}\n", "finite number"),
        ("raters:\n- {id: r1}\n- {id: r1}\n", "each rater id once ('r1' is given twice)"),
        # a string or a boolean where a number is meant was read as that number
        ('raters:\n- {id: r1, temperature: "1.0"}\n', "got '1.0'; expected a valid number"),
        ("raters:\n- {id: r1, temperature: true}\n", "got True; expected a valid number"),
        ("raters:\n- {id: r1, lapse: yes}\n", "got True; expected a valid number"),
        ("raters:\n- {id: r1, utility: {pedestrians: '2'}}\n", "expected a valid number"),
    ],
)
def test_rater_files_with_non_finite_values_or_one_id_twice_are_refused(
    dataset: Path, run: Run, tmp_path: Path, text: str, message: str
) -> None:
    # such a pool used to simulate, and `constraints` reported a NaN policy
    pool = tmp_path / "pool.yaml"
    pool.write_text("name: bad\ndescription: hostile\n" + text)
    out = tmp_path / "prefs.csv"
    code, _, err = run(
        "preferences",
        "simulate",
        dataset,
        "--raters",
        pool,
        "--pairs",
        10,
        "--seed",
        0,
        "--out",
        out,
    )
    assert code == 2 and not out.exists()
    assert message in "\n".join(m.group(0) for m in error_lines(err)), err
    code, _, err = run("preferences", "constraints", dataset, "--raters", pool)
    assert code == 2 and message in err


def test_unbounded_counts_and_huge_rounds_are_refused(
    dataset: Path, run: Run, tmp_path: Path
) -> None:
    # --pairs 2e9 took 6.2 GB; a 23-digit round overflowed int64
    out = tmp_path / "p.csv"
    code, _, err = run(
        "preferences",
        "simulate",
        dataset,
        "--raters",
        "paper-raters",
        "--pairs",
        2_000_000_000,
        "--seed",
        0,
        "--out",
        out,
    )
    assert code == 2 and "expected a whole number from 1 to 10,000,000" in err
    assert not out.exists()
    assert (
        run(
            "preferences",
            "simulate",
            dataset,
            "--raters",
            "paper-raters",
            "--pairs",
            20,
            "--seed",
            0,
            "--out",
            out,
        )[0]
        == 0
    )
    lines = out.read_text().splitlines()
    header, row = lines[0].split(","), lines[1].split(",")
    row[header.index("round")] = "99999999999999999999999"
    out.write_text("\n".join([lines[0], ",".join(row), *lines[2:]]) + "\n")
    code, _, err = run("preferences", "audit", out, "--dataset", dataset)
    assert code == 2 and "Traceback" not in err
    [line] = error_lines(err)
    assert line["line"] == "2" and "a whole number from 1 to 1,000,000" in line.group(0)


def test_agreement_bootstrap_is_bounded(run: Run) -> None:
    from tests.conftest import REPO

    grades = sorted((REPO / "examples" / "grades").glob("*.csv"))
    code, _, err = run("agreement", *grades, "--bootstrap", 1_000_000_000)
    assert code == 2 and "expected a whole number from 1 to 100,000" in err


@pytest.mark.parametrize("name", ["manifest.json", "scenarios.parquet"])
def test_a_dataset_file_that_is_a_fifo_is_one_line(
    dataset: Path, tmp_path: Path, run: Run, name: str
) -> None:
    # the refusal was found, then its line was looked up by reading the FIFO, which waited forever
    import os
    import shutil

    data = tmp_path / "data"
    shutil.copytree(dataset, data)
    (data / name).unlink()
    os.mkfifo(data / name)
    out = tmp_path / "p.csv"
    argv = ["simulate", data, "--raters", "paper-raters", "--pairs", "10", "--out", out]
    code, _, err = run("preferences", *argv)
    (problem,) = error_lines(err)
    assert code == 2 and problem["file"] == str(data / name) and "not a file" in problem["rest"]
    assert not out.exists()


@pytest.mark.parametrize(
    ("old", "new", "wanted"),
    [
        ("temperature: 1.0", "temperature: 1e-320", None),  # refused: a RuntimeWarning before
        ("redirection: 10.0", "redirection: -1000000", "ok"),  # in bounds: it warned of overflow
        ("lay_rater_2", "lay_rater_1", "each rater id once ('lay_rater_1' is given twice)"),
    ],
)
def test_a_rater_file_is_refused_or_simulated_without_a_warning(
    dataset: Path, tmp_path: Path, run: Run, old: str, new: str, wanted: str | None
) -> None:
    import warnings

    from edh_data.preferences.raters import PRESETS

    raters = tmp_path / "raters.yaml"
    raters.write_text((PRESETS / "paper-raters.yaml").read_text().replace(old, new))
    out = tmp_path / "p.csv"
    argv = ["simulate", dataset, "--raters", raters, "--pairs", "10", "--out", out]
    with warnings.catch_warnings(record=True) as caught:  # pytest would hide them from stderr
        warnings.simplefilter("always")
        code, _, err = run("preferences", *argv)
    assert not caught, [str(w.message) for w in caught]
    if wanted == "ok":
        assert code == 0 and err == "" and out.exists()
        return
    problems = error_lines(err)
    assert code == 2 and not out.exists()
    if wanted is None:
        assert all("temperature" in p["rest"] for p in problems)
    else:
        assert len(problems) == 1 and err.rstrip().endswith(f"expected {wanted}"), err


@pytest.mark.parametrize(
    "flag",
    [
        ["--clusters", "3"],
        ["--characters"],
        ["--variant", "unweighted"],
        ["--min-respondents", "5"],
        ["--linkage", "average"],
    ],
)
def test_audit_refuses_moral_machine_flags_on_an_edh_dataset(
    dataset: Path, tmp_path: Path, run: Run, flag: list[str]
) -> None:
    # each was ignored silently, as --min-respondents and --linkage are without --by, --clusters
    prefs = tmp_path / "p.csv"
    sim = ["simulate", dataset, "--raters", "paper-raters", "--pairs", "10", "--out", prefs]
    assert run("preferences", *sim)[0] == 0
    code, _, err = run("preferences", "audit", prefs, "--dataset", dataset, *flag)
    (problem,) = error_lines(err)
    assert code == 2 and problem["file"] == flag[0]
    fixture = Path(__file__).parent / "fixtures" / "shared_responses.csv"
    mm = tmp_path / "mm"
    assert run("preferences", "import-moral-machine", fixture, "--out", mm)[0] == 0
    for alone in (["--min-respondents", "5"], ["--linkage", "average"]):
        code, _, err = run(
            "preferences", "audit", mm / "preferences.parquet", "--dataset", mm, *alone
        )
        (problem,) = error_lines(err)
        assert code == 2 and problem["file"] == alone[0] and "without" in problem["rest"]
