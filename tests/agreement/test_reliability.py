"""``edh-codebook agreement``: formats, the shipped example rounds, outputs and bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.conftest import CODEBOOK, REPO, Run, error_lines

GRADES = sorted((REPO / "examples/grades").glob("*.csv"))
KEYS = {
    "round",
    "n_scenarios",
    "n_graders",
    "n_ratings",
    "krippendorff_alpha",
    "krippendorff_alpha_ci95",
    "percent_agreement",
    "fleiss_kappa",
    "gwet_ac1",
    "cohen_kappa",
    "per_category_alpha",
    "disagreements",
    "verdict",
}


def _write(tmp: Path, name: str, text: str) -> Path:
    path = tmp / name
    path.write_text(text)
    return path


def test_example_rounds_converge_to_reliable(run: Run) -> None:
    code, out, err = run(
        "agreement", *GRADES, "--codebook", CODEBOOK, "--json", "--bootstrap", "300"
    )
    assert code == 0, err
    report = json.loads(out)
    alphas = [r["krippendorff_alpha"] for r in report["rounds"]]
    assert alphas == sorted(alphas) and alphas[-1] >= 0.8
    last = report["rounds"][-1]
    assert set(last) >= KEYS and last["verdict"].startswith("reliable")
    assert set(last["cohen_kappa"]) == {"grader_a|grader_b"}
    assert last["accuracy"]["grader_a"]["utilitarian"] > 0.9
    masses = [d["mass"] for d in last["disagreements"]]
    assert masses == sorted(masses, reverse=True)
    assert all(
        d["codebook_label"] in ("maintain", "swerve_left", "swerve_right")
        for d in last["disagreements"]
    )
    comparison = report["comparisons"][-1]
    assert {"from", "to", "delta_alpha", "delta_alpha_ci95", "flipped"} <= set(comparison)
    assert comparison["delta_alpha_ci95"][0] > 0, "round 3 is reliably better than round 2"
    assert comparison["flipped"] and all("codebook_rule" in f for f in comparison["flipped"])


def test_long_and_wide_give_the_same_figures(run: Run, tmp_path: Path) -> None:
    wide = _write(
        tmp_path, "w.csv", "scenario_id,g1,g2,g3\ns1,a,a,b\ns2,b,b,b\ns3,a,,c\ns4,c,c,c\n"
    )
    long = _write(
        tmp_path,
        "l.csv",
        "scenario_id,grader,label\n"
        + "\n".join(
            [
                "s1,g1,a",
                "s1,g2,a",
                "s1,g3,b",
                "s2,g1,b",
                "s2,g2,b",
                "s2,g3,b",
                "s3,g1,a",
                "s3,g3,c",
                "s4,g1,c",
                "s4,g2,c",
                "s4,g3,c",
            ]
        )
        + "\n",
    )
    reports = []
    for path in (wide, long):
        code, out, _ = run("agreement", path, "--json", "--bootstrap", "50")
        assert code == 0
        reports.append(json.loads(out)["rounds"][0])
    for key in (
        "krippendorff_alpha",
        "krippendorff_alpha_ci95",
        "fleiss_kappa",
        "gwet_ac1",
        "cohen_kappa",
    ):
        assert reports[0][key] == reports[1][key], key


def test_outputs_folder(run: Run, tmp_path: Path) -> None:
    out = tmp_path / "rel"
    code, text, _ = run(
        "agreement", *GRADES, "--codebook", CODEBOOK, "--out", out, "--bootstrap", "200"
    )
    assert code == 0 and "verdict: reliable" in text
    assert sorted(p.name for p in out.iterdir()) == [
        ".edh-output.json",
        "agreement.json",
        "alpha.png",
        "disagreements.csv",
        "report.md",
    ]
    assert (
        (out / "disagreements.csv")
        .read_text()
        .startswith("round,rank,scenario_id,mass,grader_a,grader_b,")
    )
    assert "| round3 | 200 | 2 |" in (out / "report.md").read_text()
    first = (out / "agreement.json").read_bytes()
    run("agreement", *GRADES, "--codebook", CODEBOOK, "--out", out, "--bootstrap", "200", "--force")
    assert (out / "agreement.json").read_bytes() == first, "same seed, same report"


def test_degenerate_rounds(run: Run, tmp_path: Path) -> None:
    same = _write(tmp_path, "same.csv", "scenario_id,g1,g2\ns1,a,a\ns2,a,a\n")
    alone = _write(tmp_path, "alone.csv", "scenario_id,g1\nt1,a\nt2,b\n")
    code, out, err = run("agreement", same, alone, "--json", "--bootstrap", "50")
    assert code == 0, err
    report = json.loads(out)
    first, second = report["rounds"]
    assert first["krippendorff_alpha"] is None and "expected disagreement is 0" in first["verdict"]
    assert first["percent_agreement"] == 1.0 and first["gwet_ac1"] == 1.0
    assert (
        second["krippendorff_alpha"] is None and "no scenario has two ratings" in second["verdict"]
    )
    assert report["comparisons"][0]["delta_alpha"] is None
    assert report["comparisons"][0]["note"] == "the rounds share no scenario"
    code, text, _ = run("agreement", same, alone, "--bootstrap", "50")
    assert code == 0 and "undefined" in text


def test_round_column_and_numeric_levels(run: Run, tmp_path: Path) -> None:
    path = _write(
        tmp_path,
        "x.csv",
        "scenario_id,grader,label,round\ns1,a,1,R-A\ns1,b,2,R-A\ns2,a,3,R-A\ns2,b,3,R-A\ns3,a,1,R-A\ns3,b,1,R-A\n",
    )
    code, out, _ = run("agreement", path, "--level", "interval", "--json", "--bootstrap", "50")
    assert code == 0
    assert json.loads(out)["rounds"][0]["round"] == "R-A"
    code, out, _ = run(
        "agreement", path, "--level", "ordinal", "--order", "3,2,1", "--json", "--bootstrap", "50"
    )
    assert code == 0 and json.loads(out)["labels"] == ["3", "2", "1"]


BAD = {
    "unknown_column": (
        "scenario_id,grader,label,colour\ns1,a,x,red\n",
        "unknown columns ['colour']",
    ),
    "duplicate_row": (
        "scenario_id,grader,label\ns1,a,x\ns1,a,y\n",
        "duplicate rating of 's1' by 'a' (first at line 2)",
    ),
    "duplicate_wide": (
        "scenario_id,a,b\ns1,x,y\ns1,x,x\n",
        "duplicate row for scenario 's1' (first at line 2)",
    ),
    "empty": ("", "the file is empty"),
    "not_csv": ("\x00\x01\x02binary", "binary data, not CSV"),
    "ambiguous": ("scenario_id,label,other\ns1,x,y\n", "ambiguous format"),
    "ragged": ("scenario_id,a,b\ns1,x\n", "2 fields"),
    "no_id": ("id,a,b\ns1,x,y\n", "no scenario_id column"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_csv(case: str, run: Run, tmp_path: Path) -> None:
    text, message = BAD[case]
    path = _write(tmp_path, "bad.csv", text)
    code, out, err = run("agreement", path, "--out", tmp_path / "o")
    assert code == 2 and out == ""
    assert any(message in m["rest"] for m in error_lines(err)), err
    assert not (tmp_path / "o").exists()


def test_codebook_checks_ids_and_labels(run: Run, tmp_path: Path) -> None:
    path = _write(tmp_path, "r.csv", "scenario_id,g1,g2\nedh-001,maintain,reverse\n")
    code, _, err = run("agreement", path, "--codebook", CODEBOOK)
    assert code == 2
    assert "bad" not in err and f"{path}:2:" in err and "label 'reverse'" in err
    path = _write(tmp_path, "r.csv", "scenario_id,g1,g2\nedh-999,maintain,maintain\n")
    code, _, err = run("agreement", path, "--codebook", CODEBOOK)
    assert code == 2 and "unknown scenario 'edh-999'" in err


def test_non_numeric_label_at_interval_level(run: Run, tmp_path: Path) -> None:
    path = _write(tmp_path, "r.csv", "scenario_id,g1,g2\ns1,1,2\ns2,high,2\n")
    code, _, err = run("agreement", path, "--level", "interval")
    assert code == 2 and f"{path}:3:" in err and "non-numeric label 'high'" in err


def test_compile_records_the_last_round(run: Run, tmp_path: Path) -> None:
    code, out, err = run(
        "compile",
        CODEBOOK,
        "--out",
        tmp_path / "ds",
        "--grades",
        str(REPO / "examples/grades/*.csv"),
        "--json",
    )
    assert code == 0, err
    reliability = json.loads(out)["reliability"]
    assert reliability["round"] == "round3" and reliability["n_rounds"] == 3
    assert reliability["krippendorff_alpha"] >= 0.8
    manifest = json.loads((tmp_path / "ds/manifest.json").read_text())
    assert manifest["reliability"] == reliability
    code, _, err = run(
        "compile", CODEBOOK, "--out", tmp_path / "ds2", "--grades", str(tmp_path / "none*.csv")
    )
    assert code == 2 and "matches no file" in err


def test_example_script_reproduces_the_committed_rounds(tmp_path: Path) -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_grades", REPO / "examples/make_grades.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main(tmp_path)
    for path in GRADES:
        assert (tmp_path / path.name).read_text() == path.read_text()


def test_framework_and_order_refused_in_one_line(run: Run) -> None:
    # --framework without --codebook was ignored (exit 0); an --order that leaves out the rounds'
    # labels was a line per rating (50 shown)
    code, out, err = run("agreement", GRADES[0], "--framework", "nosuch")
    assert (code, out) == (2, "")
    assert [h["file"] for h in error_lines(err)] == ["--framework"]
    code, out, err = run("agreement", GRADES[0], "--level", "ordinal", "--order", "maintain,other")
    (hit,) = error_lines(err)
    assert (code, out, hit["file"]) == (2, "", "--order")
    assert "leaves out 2 label(s) the rounds use ('swerve_left', 'swerve_right')" in hit["rest"]


def test_the_same_round_given_twice_is_refused(
    run: Run, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # `agreement round1.csv round1.csv` compared the round with itself: a delta of 0
    out = tmp_path / "rel"
    again = GRADES[0].parent / ".." / "grades" / GRADES[0].name
    with pytest.raises(SystemExit) as stop:  # the parser's refusal, as argparse's own end
        run("agreement", GRADES[0], again, "--out", out)
    (problem,) = error_lines(capsys.readouterr().err)
    assert stop.value.code == 2 and not out.exists()
    assert problem["file"] == str(again)
    assert problem["rest"].startswith("the same path is given twice to `edh-codebook agreement`")
    assert f"(also as {GRADES[0]})" in problem["rest"]
