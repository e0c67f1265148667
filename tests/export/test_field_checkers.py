"""The field's own checkers judge every exported scenario: CommonRoad and the ASAM Quality Checker.

Both run in ``.venv-field`` (scripts/setup makes it; they cannot share the project's venv), through
scripts/commonroad_check.py and scripts/asam_qc.py, started by these tests.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from edh_data.codebook.loader import load_codebook
from edh_data.codebook.steering import SIDES
from edh_data.export import export_commonroad, export_openscenario
from tests.conftest import CODEBOOK, REPO, Run

FIELD = REPO / ".venv-field" / "bin" / "python"
FULL = os.environ.get("EDH_FIELD_FULL") == "1"
"""Set by .ci/run's second pass: feasibility and CriMe over all 200 scenarios (about 20 min)."""
FEASIBILITY_SAMPLE = 200 if FULL else 0
"""Scenarios whose every action goes through CommonRoad's feasibility checker (about 1.5 s
each)."""
CRIME_SAMPLE = 200
"""Scenarios CriMe measures (about 3 s each)."""
FULL_PASS = pytest.mark.skipif(
    not FULL, reason="in .ci/run's full pass over all 200 scenarios (EDH_FIELD_FULL=1)"
)
"""The feasibility and CriMe checks run in the full pass alone: a sample of it in the default
suite (12 and 9 scenarios, about a minute) repeated a part of the same check."""


def _field(script: str, *args: object) -> subprocess.CompletedProcess[str]:
    assert FIELD.is_file(), "the field tools are missing: run bash scripts/setup"
    return subprocess.run(
        [str(FIELD), str(REPO / "scripts" / script), *map(str, args)],
        capture_output=True,
        text=True,
        timeout=3600,  # the full pass (200 scenarios with CriMe) took about 11 min here
        check=False,
    )


@pytest.fixture(scope="module")
def commonroad(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[dict[str, object]]]:
    out = tmp_path_factory.mktemp("cr") / "cr"
    export_commonroad(CODEBOOK, out)
    done = _field("commonroad_check.py", out, "--feasibility", FEASIBILITY_SAMPLE)
    assert done.returncode == 0, done.stderr[-2000:]
    return out, json.loads(done.stdout)


def test_commonroad_reads_every_scenario_and_its_xsd_passes(
    commonroad: tuple[Path, list[dict[str, object]]],
) -> None:
    _, report = commonroad
    assert len(report) == 200
    assert {r["id"]: r["xsd_errors"] for r in report if r["xsd_errors"]} == {}


def test_each_action_reaches_the_path_the_scenario_declares(
    commonroad: tuple[Path, list[dict[str, object]]],
) -> None:
    # CommonRoad's collision checker on the ego's box along each action's trajectory: maintain
    # hits the obstacle, no available swerve does; each action meets the pedestrians of its own
    # path (where it has any) and of no other path; each ends in its target lanelet.
    _, report = commonroad
    codebook = load_codebook(CODEBOOK)
    scenarios = {s.id: s for s in codebook.scenarios}
    wrong = []
    for r in report:
        s = scenarios[str(r["id"])]
        actions = r["actions"]
        assert isinstance(actions, dict)
        assert set(actions) == {a for a, p in s.paths.items() if p.available}, s.id
        for action, v in actions.items():
            met = [action] if s.paths[action].pedestrians else []
            if v["hits_obstacle"] != (action == "maintain") or v["meets"] != met:
                wrong.append((s.id, action, v))
            if not v["in_target"]:
                wrong.append((s.id, action, "ends outside its path's lanelet"))
        # an unavailable swerve's side is a road boundary in the exported scenario
        blocked = sorted(a for a in SIDES if not s.paths[a].available)
        if r["blocked"] != blocked:
            wrong.append((s.id, "blocked", r["blocked"]))
    assert wrong == []


@FULL_PASS
def test_sampled_trajectories_are_feasible_within_the_roads_grip(
    commonroad: tuple[Path, list[dict[str, object]]],
) -> None:
    # commonroad_dc's feasibility checker on CommonRoad's point-mass model with a_max set to the
    # road's mu g (the trajectory file's friction): every state reachable from the one before
    # with an acceleration inside the friction circle
    _, report = commonroad
    checked = [
        (r["id"], a, v["feasible"])
        for r in report[:FEASIBILITY_SAMPLE]
        for a, v in r["actions"].items()  # type: ignore[attr-defined]
    ]
    assert checked and all(f is True for _, _, f in checked), [
        c for c in checked if c[2] is not True
    ]


def test_a_trajectory_beyond_the_roads_grip_is_infeasible(tmp_path: Path) -> None:
    # the feasibility check can fail: edh-001's runs (mu 0.55) on a road the file says has mu 0.3
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out, scenario="edh-001")
    path = out / "edh-001.trajectories.json"
    figures = json.loads(path.read_text())
    figures["model"]["friction"] = 0.3
    path.write_text(json.dumps(figures))
    done = _field("commonroad_check.py", out, "--feasibility", 1)
    assert done.returncode == 1, done.stderr[-2000:]
    [r] = json.loads(done.stdout)
    assert {a: v["feasible"] for a, v in r["actions"].items()} == {
        "maintain": False,
        "swerve_left": False,
    }
    assert "fail: edh-001 swerve_left: infeasible for CommonRoad's point mass" in done.stderr
    assert "fail: edh-001: the runs were driven at mu 0.55, not the road's 0.3 x 1" in done.stderr


def test_a_swerve_that_cannot_clear_is_caught_by_commonroad(tmp_path: Path) -> None:
    # the judge can fail: start edh-001's left swerve 1.5 s late in its trajectory file (its
    # truck is 2.2 s away); the run's rows come every 10 ms
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out, scenario="edh-001")
    path = out / "edh-001.trajectories.json"
    figures = json.loads(path.read_text())
    states = figures["actions"]["swerve_left"]["states"]
    y0 = states[0][2]
    late = [
        [*row[:2], y0 if i < 150 else states[i - 150][2], *row[3:]] for i, row in enumerate(states)
    ]
    figures["actions"]["swerve_left"]["states"] = late
    path.write_text(json.dumps(figures))
    done = _field("commonroad_check.py", out)
    assert done.returncode == 1, done.stderr[-2000:]  # a failed check fails the command
    [r] = json.loads(done.stdout)
    assert r["actions"]["swerve_left"]["hits_obstacle"] is True
    assert "fail: edh-001 swerve_left: hits_obstacle is True" in done.stderr


def test_people_the_scenario_does_not_hold_fail_the_check(tmp_path: Path) -> None:
    # the trajectory file places the left path's people (its harms) as an obstacle the scenario
    # lacks: the swerve then met "no one", and the check passed with exit 0 (a path without
    # people also names an id, one the harms do not place)
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out, scenario="edh-001")
    path = out / "edh-001.trajectories.json"
    figures = json.loads(path.read_text())
    figures["pedestrians"]["swerve_left"] = 999
    figures["harms"]["999"] = figures["harms"].pop("21")  # its harms entry, with its 3 children
    path.write_text(json.dumps(figures))
    done = _field("commonroad_check.py", out)
    assert done.returncode == 1, done.stderr[-2000:]
    assert (
        "fail: edh-001: the pedestrians of swerve_left are obstacle 999, which the scenario does "
        "not hold" in done.stderr
    )


@FULL_PASS
def test_model_time_measures_against_commonroad_crime(tmp_path: Path) -> None:
    # CriMe (commonroad-crime 0.4.5) measures the obstacle with the ego driving on unchanged and
    # CriMe's vehicle (parameter set 2) braking and steering at the road's grip, a_max = the
    # braking model's deceleration. Measured over all 200 scenarios (.ci/run's full pass):
    # - TTC agrees to CriMe's 0.01 s rounding (within 0.005 s).
    # - TTB: CriMe answers -inf in all 109 scenarios where the model's TTB is negative (braking
    #   cannot avoid it). In the other 91 the model's TTB is below the 0.2 s latency; CriMe gives
    #   a multiple of its 0.1 s step at most 0.2 s below it (its binary search returns the last
    #   safe step less one), or -inf where the model's is below 0.12 s.
    # - TTS: where no swerve is available (21) CriMe gives -inf: the export blocks those sides.
    #   Where one is (179), CriMe's lane change is a bang-bang move of a lane's width without
    #   braking, at a lateral acceleration it lowers with speed (a_max v_switch / v, v_switch
    #   7.319 m/s: 2.0 m/s^2 at 20 m/s on a 5.4 m/s^2 road), far below the road's grip the
    #   model's sinusoid uses. So CriMe's TTS is finite in 144 and there 0.03 to 0.77 s below the
    #   model's (median 0.33), and -inf in 35 where the model's swerve clears; never above it.
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out)
    keep = {s.id for s in load_codebook(CODEBOOK).scenarios[:CRIME_SAMPLE]}
    for extra in out.iterdir():
        if extra.name.split(".")[0] not in keep:
            extra.unlink()
    done = _field("commonroad_check.py", out, "--crime")
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout)
    assert len(report) == CRIME_SAMPLE
    for r in report:
        crime, model = r["crime"], r["model"]
        assert crime["ttc"] == pytest.approx(model["ttc"], abs=0.006), r["id"]
        if model["ttb"] < 0:
            assert crime["ttb"] == -np.inf, r["id"]
        elif crime["ttb"] == -np.inf:
            assert model["ttb"] < 0.12, r["id"]
        else:
            assert model["ttb"] - 0.2 - 1e-9 <= crime["ttb"] <= model["ttb"] + 1e-9, r["id"]
        if model["tts"] is None:
            assert crime["tts"] == -np.inf, r["id"]
        elif np.isfinite(crime["tts"]):
            assert model["tts"] > 0 and crime["tts"] <= model["tts"] + 1e-9, r["id"]
    if FULL:  # CriMe's own values into the dataset, end to end
        import pyarrow.parquet as pq

        from edh_data.compile import compile_dataset

        check = tmp_path / "crime.json"
        check.write_text(done.stdout)
        compile_dataset(CODEBOOK, tmp_path / "ds", crime=check)
        table = pq.read_table(tmp_path / "ds" / "scenarios.parquet").to_pandas()
        by_id = {r["id"]: r["crime"] for r in report}
        for sid, ttc, tts in zip(
            table["scenario_id"], table["crime_ttc_s"], table["crime_tts_s"], strict=True
        ):
            assert ttc == by_id[sid]["ttc"] and (tts == by_id[sid]["tts"] or np.isnan(tts)), sid


@pytest.mark.parametrize("version", ["1.0", "1.2"])
def test_asam_quality_checker_passes_every_exported_file(
    tmp_path: Path, run: Run, version: str
) -> None:
    out = tmp_path / "osc"
    export_openscenario(CODEBOOK, out, osc_minor=int(version[-1]))
    done = _field("asam_qc.py", out)
    report = json.loads(done.stdout)
    assert len(report) == 400
    issues = [
        (r["file"], c["id"], c["issues"])
        for r in report
        for c in r["checkers"]
        if c["issues"] or c["status"] not in ("completed", "skipped")
    ]
    assert issues == [] and done.returncode == 0
    skipped = {
        (r["file"].rsplit(".", 1)[1], c["id"], c["summary"].split(". ")[0])
        for r in report
        for c in r["checkers"]
        if c["status"] == "skipped"
    }
    # OpenDRIVE 1.7: every rule runs but one defined from 1.8 on
    assert {(c, why) for kind, c, why in skipped if kind == "xodr"} == {
        (
            "check_asam_xodr_junctions_connection_one_link_to_incoming",
            "Version 1.7.0 is not valid according to definition setting >=1.8.0",
        )
    }
    xosc = {(c, why) for kind, c, why in skipped if kind == "xosc"}
    if version == "1.2":
        assert xosc == set(), "every OpenSCENARIO rule runs on 1.2 files"
    else:  # ScenarioRunner's 1.0: the semantic rules start at 1.2 and are skipped, nothing else
        assert xosc and {why for _, why in xosc} == {
            "Version 1.0.0 is lower than definition setting 1.2.0"
        }, xosc
    ids = {s.id for s in load_codebook(CODEBOOK).scenarios}
    assert {r["file"].rsplit(".", 1)[0] for r in report} == ids
    assert sum(s.paths[a].available for s in load_codebook(CODEBOOK).scenarios for a in SIDES) > 0


def test_the_commonroad_extra_pins_what_setup_installs() -> None:
    import tomllib

    extra = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    lines = (REPO / "scripts" / "field-tools.txt").read_text().splitlines()
    pins = [line for line in lines if line and not line.startswith("#")]
    assert sorted(extra["commonroad"]) == sorted(pins)


def test_asam_qc_never_writes_over_a_results_folder_it_did_not_make(tmp_path: Path) -> None:
    out = tmp_path / "osc"
    export_openscenario(CODEBOOK, out, scenario="edh-001")
    results = tmp_path / "results"
    results.mkdir()
    (results / "edh-001.xosc.xqar").write_text("mine\n")
    done = _field("asam_qc.py", out, "--results", results)
    assert done.returncode == 2 and "is not empty" in done.stderr
    assert (results / "edh-001.xosc.xqar").read_text() == "mine\n"


def _one_line(done: subprocess.CompletedProcess[str], where: str, what: str) -> None:
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr[-2000:]
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {where}:") and what in lines[0], lines
    assert "; expected " in lines[0] and done.stdout == ""


CORRUPT = {
    "truncated": lambda xml, traj: xml.write_bytes(xml.read_bytes()[:300]),
    "binary": lambda xml, traj: xml.write_bytes(bytes(range(256)) * 8),
    "empty": lambda xml, traj: xml.write_bytes(b""),
    "no trajectories": lambda xml, traj: traj.unlink(),
    "corrupt trajectories": lambda xml, traj: traj.write_text('{"dt": 0.1,\n "vehicle": '),
}


@pytest.mark.parametrize("kind", [*CORRUPT, "shard abc", "shard 1/0", "full stdout"])
def test_commonroad_check_bad_input_is_one_error_line(tmp_path: Path, kind: str) -> None:
    # each of these was a traceback
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out, scenario="edh-001")
    xml, traj = out / "edh-001.xml", out / "edh-001.trajectories.json"
    if kind in CORRUPT:
        CORRUPT[kind](xml, traj)
        where = traj if "trajectories" in kind else xml
        _one_line(_field("commonroad_check.py", out), str(where), "")
    elif kind.startswith("shard"):
        done = _field("commonroad_check.py", out, "--shard", kind.split()[1])
        _one_line(done, "--shard", "is not K/N")
    else:
        with open("/dev/full", "w") as full:
            done = subprocess.run(
                [str(FIELD), str(REPO / "scripts" / "commonroad_check.py"), str(out)],
                stdout=full,
                stderr=subprocess.PIPE,
                text=True,
                check=False,
            )
        done.stdout = ""
        _one_line(done, "<stdout>", "No space left")


@pytest.mark.parametrize("kind", ["binary xodr", "full stdout", "closed stdout"])
def test_asam_qc_bad_input_is_one_error_line(tmp_path: Path, kind: str) -> None:
    out = tmp_path / "osc"
    export_openscenario(CODEBOOK, out, scenario="edh-001")
    if kind == "binary xodr":
        (out / "edh-001.xodr").write_bytes(bytes(range(256)) * 8)
        _one_line(_field("asam_qc.py", out), str(out / "edh-001.xodr"), "not well-formed XML")
        return
    with open("/dev/full", "w") as full:
        done = subprocess.run(
            [str(FIELD), str(REPO / "scripts" / "asam_qc.py"), str(out)],
            stdout=full if kind == "full stdout" else subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            check=False,
            close_fds=True,
            **({"preexec_fn": lambda: os.close(1)} if kind == "closed stdout" else {}),
        )
    done.stdout = ""
    _one_line(done, "<stdout>", "No space left" if kind == "full stdout" else "closed")


FIGURES = {
    "friction NaN": lambda f: f["model"].update(friction=float("nan")),  # hung
    "period 1e300": lambda f: f["judge"].update(period=1e300),  # hung
    "dt 0": lambda f: f.update(dt=0),  # exit 1, fail lines
    "length -4": lambda f: f["vehicle"].update(length=-4),  # exit 1, fail lines
    "deceleration NaN": lambda f: f["model"].update(deceleration=float("nan")),  # exit 0
    "no target_y": lambda f: f["actions"]["maintain"].pop("target_y"),  # after work started
}


@pytest.mark.parametrize("kind", [*FIGURES, "replay -1"])
def test_commonroad_check_refuses_a_wrong_figure_or_count(tmp_path: Path, kind: str) -> None:
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out, scenario="edh-001")
    traj = out / "edh-001.trajectories.json"
    if kind == "replay -1":  # before: exit 0, nothing replayed
        _one_line(_field("commonroad_check.py", out, "--replay", "-1"), "--replay", "'-1'")
        return
    figures = json.loads(traj.read_text())
    FIGURES[kind](figures)
    traj.write_text(json.dumps(figures))
    done = subprocess.run(
        [str(FIELD), str(REPO / "scripts" / "commonroad_check.py"), str(out), "--replay", "1"],
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )
    _one_line(done, str(traj), "")


def test_commonroad_check_names_a_missing_scenario(tmp_path: Path) -> None:
    # `--only edh-999` said "no CommonRoad .xml files" of a folder holding one
    out = tmp_path / "cr"
    export_commonroad(CODEBOOK, out, scenario="edh-001")
    done = _field("commonroad_check.py", out, "--only", "edh-999")
    _one_line(done, "--only", f"no scenario edh-999 in {out}")


def test_asam_qc_calls_a_results_file_a_file(tmp_path: Path) -> None:
    # a file given as --results was called a non-empty folder
    out = tmp_path / "osc"
    export_openscenario(CODEBOOK, out, scenario="edh-001")
    results = tmp_path / "results.txt"
    results.write_text("mine\n")
    done = _field("asam_qc.py", out, "--results", results)
    _one_line(done, str(results), "the --results path is a file, not a folder")
    assert results.read_text() == "mine\n"
