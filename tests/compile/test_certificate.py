"""The certificate's plan, its file's reader, its columns and card, and its bad input.

Reach itself runs in tests/export/test_reach_certificate.py (it needs ``.venv-field``); here the
parts that need no field tool: the plan the script gets (the uncertainty set's corner most
favourable to the car), the reader's refusals, what ``compile --certificate`` and ``report`` make
of a certificate file, and the arguments refused before any work.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pandas as pd
import pytest

from edh_data.certify import read_certificate, scenario_digest
from edh_data.certify.certificate import plan
from edh_data.codebook.loader import load_codebook
from edh_data.errors import CodebookError
from tests.conftest import CODEBOOK, Run, edit, error_lines


@pytest.fixture(scope="module")
def ids() -> list[str]:
    return [s.id for s in load_codebook(CODEBOOK).scenarios]


def _entry(sid: str, verdict: str) -> dict[str, Any]:
    escape = (
        {
            "brake_share": 0.5,
            "offset_m": -3.0,
            "t_s": 4.9,
            "x_m": 110.0,
            "y_m": -7.8,
            "heading_rad": 0.0,
            "speed": 3.0,
        }
        if verdict == "escape"
        else None
    )
    return {
        "id": sid,
        "verdict": verdict,
        "empty_at_s": 2.1 if verdict == "forced" else None,
        "escape": escape,
        "accel": 5.935,
        "horizon_s": 4.9,
        "nodes_last": 0 if verdict == "forced" else 3,
        "seconds": 1.5,
        "grid_m": 0.2,
        "start": [30.0, -4.755],
        "slices": [[0.1, [[32.0, 33.0, -5.0, -4.5]]], [0.2, [[34.0, 36.0, -5.5, -4.0]]]],
    }


DIGESTS: dict[str, str] = {}
"""Each shipped scenario's scenario_sha256, computed once."""


def _certificate(path: Path, ids: list[str], verdicts: dict[str, str] | None = None) -> Path:
    if not DIGESTS:
        codebook = load_codebook(CODEBOOK)
        DIGESTS.update({s.id: scenario_digest(codebook.root, s) for s in codebook.scenarios})
    verdicts = verdicts or {}
    entries = [{**_entry(i, verdicts.get(i, "forced")), "scenario_sha256": DIGESTS[i]} for i in ids]
    path.write_text(json.dumps(entries), "utf-8")
    return path


def test_the_plan_is_the_uncertainty_corner_most_favourable_to_the_car() -> None:
    codebook = load_codebook(CODEBOOK)
    (s,) = [x for x in codebook.scenarios if x.id == "edh-001"]
    entry = plan(codebook.root, [s], 0.2, None)["scenarios"]["edh-001"]
    # edh-001: a dry road, mu 0.55 (the braking model), times friction_scale.high 1.1, times g;
    # latency.low 0.1 s; full braking from 28.3 m/s stops after 0.1 + 28.3 / 5.935 = 4.868 s,
    # rounded up to the export's 0.1 s step
    assert entry["accel"] == pytest.approx(0.55 * 1.1 * 9.81, abs=1e-6)
    assert entry["latency"] == 0.1
    assert entry["horizon"] == pytest.approx(4.9)
    assert math.isclose(plan(codebook.root, [s], 0.2, 7.5)["scenarios"]["edh-001"]["horizon"], 7.5)


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda r: r.pop(), "1 scenario(s) missing"),
        (lambda r: r.append(dict(r[0])), "appears twice"),
        (lambda r: r[0].update(verdict="maybe"), "no id and verdict"),
        (lambda r: r[0].update(verdict="escape"), "escape None"),
        (lambda r: r[1].update(verdict="escape", escape={"t_s": float("nan")}), "escape t_s"),
        # each of these compiled (a NaN or wrong column, or a traceback)
        (lambda r: r[0].update(empty_at_s=float("nan")), "empty_at_s nan"),
        (lambda r: r[0].update(empty_at_s="abc"), "empty_at_s 'abc'"),
        (lambda r: r[0].update(empty_at_s=[1]), "empty_at_s [1]"),
        (lambda r: r[0].update(empty_at_s=True), "empty_at_s True"),
        (lambda r: r[0].update(empty_at_s=None), "empty_at_s None"),
        (lambda r: r[0].update(empty_at_s=float("inf")), "empty_at_s inf"),
        (lambda r: r[0].update(verdict="unproven"), "unproven with empty_at_s"),
        (lambda r: r[0].update(start="x"), "start is 'x'"),
        (lambda r: r[0].update(slices=[[0.1, "x"]]), "slices"),
        (lambda r: r[0].update(nodes_last=-1), "nodes_last"),
        (lambda r: r[0].update(passed_at_s=1.5), "forced with passed_at_s 1.5"),
        (lambda r: r[0].update(grid_m="0.2"), "grid_m is '0.2'"),
        (lambda r: r[0].update(grid_m=5), "grid_m is 5"),
        (lambda r: r[1].update(passed_at_s=float("nan")), "passed_at_s nan"),
    ],
    ids=[
        "missing",
        "twice",
        "verdict",
        "escape without end",
        "NaN end",
        "NaN empty",
        "text empty",
        "list empty",
        "bool empty",
        "forced without empty",
        "inf empty",
        "unproven with empty",
        "start",
        "slices",
        "nodes",
        "forced yet passed",
        "NaN passed",
        "text grid",
        "grid too coarse",
    ],
)
def test_the_reader_refuses_a_wrong_certificate(
    tmp_path: Path, ids: list[str], edit: Any, message: str
) -> None:
    report = [_entry(i, "forced") for i in ids]
    edit(report)
    path = tmp_path / "c.json"
    path.write_text(json.dumps(report), "utf-8")
    with pytest.raises(CodebookError) as caught:
        read_certificate(path, ids)
    (line,) = caught.value.lines()
    assert message in line and str(path) in line


def test_compile_carries_the_verdicts_and_report_draws_the_slices(
    tmp_path: Path, ids: list[str], run: Run
) -> None:
    cert = _certificate(tmp_path / "c.json", ids, {ids[1]: "escape", ids[2]: "unproven"})
    out = tmp_path / "ds"
    code, _, err = run("compile", CODEBOOK, "--out", out, "--certificate", cert)
    assert code == 0, err
    table = pd.read_parquet(out / "scenarios.parquet")
    assert table["certificate"].value_counts().to_dict() == {
        "forced": len(ids) - 2,
        "escape": 1,
        "unproven": 1,
    }
    row = table.set_index("scenario_id").loc[ids[1]]
    assert (row["escape_x_m"], row["escape_y_m"], row["escape_speed"]) == (110.0, -7.8, 3.0)
    assert math.isnan(table.set_index("scenario_id").loc[ids[0], "escape_x_m"])
    card = (out / "README.md").read_text("utf-8")
    assert f"{len(ids) - 2} forced" in card and "1 with an escape" in card and "1 unproven" in card
    pictures = tmp_path / "pictures"
    code, _, err = run("report", out, "--out", pictures, "--scenario", ids[1])
    assert code == 0, err
    assert (pictures / f"reach_{ids[1]}.png").stat().st_size > 10_000
    # a certificate edited after compile is refused by its hash
    (out / "certificate.json").write_text("[]\n", "utf-8")
    code, _, err = run("report", out, "--out", tmp_path / "again", "--scenario", ids[1])
    assert code == 2 and "sha256" in err and not (tmp_path / "again").exists()


def test_a_certificate_of_an_edited_scenario_is_refused(
    tmp_path: Path, ids: list[str], codebook: Path, run: Run
) -> None:
    # ids matched and the certificate of the scenario before its edit was compiled in
    cert = _certificate(tmp_path / "c.json", ids)
    edit(
        codebook / "scenarios" / "edh-0001.yaml",
        "A car carrying 1 passenger",
        "A car with 1 passenger",
    )
    out = tmp_path / "ds"
    code, _, err = run("compile", codebook, "--out", out, "--certificate", cert)
    (line,) = error_lines(err)
    assert code == 2 and "scenario 'edh-001' was certified as another version of it" in err
    assert "scenario_sha256 differs" in line["rest"] and not out.exists()
    entries = json.loads(cert.read_text("utf-8"))
    del entries[0]["scenario_sha256"]  # a certificate from before the field
    cert.write_text(json.dumps(entries), "utf-8")
    code, _, err = run("compile", CODEBOOK, "--out", out, "--certificate", cert)
    assert code == 2 and "no scenario_sha256" in err and not out.exists()


@pytest.mark.parametrize(
    ("argv", "flag"),
    [
        (["--horizon", "0"], "--horizon"),
        (["--horizon", "30.5"], "--horizon"),
        (["--grid", "0.01"], "--grid"),
        (["--grid", "2"], "--grid"),
    ],
)
def test_certify_refuses_a_bad_argument_before_any_work(
    tmp_path: Path, run: Run, argv: list[str], flag: str
) -> None:
    out = tmp_path / "c.json"
    code, stdout, err = run("certify", CODEBOOK, "--out", out, *argv)
    assert code == 2 and stdout == ""
    lines = [m for m in error_lines(err) if m["file"] == flag]
    assert len(lines) == 1
    assert not out.exists()


def test_validate_refuses_a_grid_without_certify(run: Run) -> None:
    code, out, err = run("validate", CODEBOOK, "--grid", "0.3")  # it was silently ignored
    (line,) = error_lines(err)
    assert code == 2 and out == "" and line["file"] == "--grid"
    assert "--grid without --certify" in line["rest"]


def test_compile_refuses_a_certificate_with_a_wrong_time_writing_nothing(
    tmp_path: Path, ids: list[str], run: Run
) -> None:
    # before: a traceback (ValueError in the columns) for "abc", exit 0 with NaN for "nan"
    for value in ("abc", "nan"):
        report = [_entry(i, "forced") for i in ids]
        report[3]["empty_at_s"] = value
        cert = tmp_path / "c.json"
        cert.write_text(json.dumps(report), "utf-8")
        code, _, err = run("compile", CODEBOOK, "--out", tmp_path / "ds", "--certificate", cert)
        (line,) = error_lines(err)
        assert code == 2 and "Traceback" not in err and f"empty_at_s '{value}'" in line["rest"]
        assert not (tmp_path / "ds").exists()


def test_certify_refuses_a_wrong_report_from_the_field_tool(
    tmp_path: Path, run: Run, monkeypatch: pytest.MonkeyPatch
) -> None:
    # before: a KeyError traceback (a cached or edited entry without the escape)
    tool = tmp_path / "python"
    tool.write_text('#!/bin/sh\necho \'[{"id": "edh-001", "verdict": "forced"}]\'\n', "utf-8")
    tool.chmod(0o755)
    monkeypatch.setenv("EDH_FIELD_PYTHON", str(tool))
    out = tmp_path / "c.json"
    code, stdout, err = run("certify", CODEBOOK, "--scenario", "edh-001", "--out", out)
    (line,) = error_lines(err)
    assert code == 2 and "Traceback" not in err and "empty_at_s None" in line["rest"]
    assert not out.exists() and stdout == ""


def test_an_empty_cache_or_field_variable_counts_as_unset(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    # EDH_CERTIFY_CACHE="" wrote the cache into the working folder; EDH_FIELD_PYTHON="" named "."
    from edh_data.certify.process import REPO, cache_folder, field_python

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setenv("EDH_CERTIFY_CACHE", "")
    monkeypatch.setenv("EDH_FIELD_PYTHON", "")
    assert cache_folder() == tmp_path / "edh-codebook" / "certify"
    assert field_python() == REPO / ".venv-field" / "bin" / "python"
