"""The reachability certificate, CommonRoad-Reach in ``.venv-field``, on hand-edited exports.

scripts/reach_certify.py runs Reach on the CommonRoad export of one shipped scenario (edh-001: a
still truck 5.204 m long in the car's lane, 28.3 m/s, mu 0.55) into which these tests add walls
(static obstacles): across the whole road (forced), across all of it but the left shoulder
(escape), at the car's start (bad input), and one too thin for Reach's time steps (the
disagreement with the braking model that the last test explains with numbers). The tests that
run Reach's Python backend over a whole horizon (minutes each) and the whole codebook's
certificate run in CI's full pass (EDH_FIELD_FULL=1); the default suite keeps the control at
Reach's default split, validate --certify's escapes, and the bad input.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path
from typing import Any

import pytest

from edh_data.codebook.braking import scenario_braking
from edh_data.codebook.loader import load_codebook
from edh_data.codebook.robustness import at_corner, braking_corner
from edh_data.export import export_commonroad
from tests.conftest import CODEBOOK, REPO, Run, error_lines

FIELD = REPO / ".venv-field" / "bin" / "python"
FULL = os.environ.get("EDH_FIELD_FULL") == "1"
"""Set by .ci/run's full pass: the certificate of all 200 shipped scenarios."""
SID = "edh-001"
ACCEL = 0.55 * 1.1 * 9.81
"""edh-001's mu (0.55, a dry road) at the uncertainty set's highest friction scale, 1.1."""
PLAN = {"grid": 0.2, "scenarios": {SID: {"accel": ACCEL, "latency": 0.1, "horizon": 4.9}}}


def _reach(
    folder: Path, plan: dict[str, Any] = PLAN, *extra: str
) -> subprocess.CompletedProcess[str]:
    assert FIELD.is_file(), "the field tools are missing: run bash scripts/setup"
    path = folder.parent / "plan.json"
    path.write_text(json.dumps(plan), encoding="utf-8")
    return subprocess.run(
        [str(FIELD), str(REPO / "scripts" / "reach_certify.py"), str(folder), str(path), *extra],
        capture_output=True,
        text=True,
        timeout=1800,
        check=False,
    )


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("reach") / "cr"
    export_commonroad(CODEBOOK, out, SID)
    return out


def _road(xml: str) -> tuple[float, float]:
    """The lowest and highest y of the lanelets (m)."""
    lanelets = xml[xml.index("<lanelet ") : xml.rindex("</lanelet>")]
    ys = [float(y) for y in re.findall(r"<y>([-0-9.]+)</y>", lanelets)]
    return min(ys), max(ys)


def _face(xml: str) -> float:
    """The truck's rear face, x (m): its centre less half its length."""
    block = xml[xml.index('<dynamicObstacle id="10">') :]
    length = float(re.search(r"<length>([0-9.]+)</length>", block)[1])  # type: ignore[index]
    x = float(re.search(r"<x>([-0-9.]+)</x>", block)[1])  # type: ignore[index]
    return x - length / 2


def _wall(ident: int, x: float, y: float, length: float, width: float) -> str:
    return (
        f'<staticObstacle id="{ident}"><type>constructionZone</type><shape><rectangle>'
        f"<length>{length:.4f}</length><width>{width:.4f}</width></rectangle></shape>"
        "<initialState><time><exact>0</exact></time><position><point>"
        f"<x>{x:.4f}</x><y>{y:.4f}</y></point></position><orientation><exact>0.0</exact>"
        "</orientation></initialState></staticObstacle>\n"
    )


def _with_walls(
    exported: Path,
    target: Path,
    walls: list[tuple[float, float, float, float]],
    drop: tuple[int, ...] = (),
) -> Path:
    """A copy of the export with static walls (x0, x1, y0, y1) before its first dynamic
    obstacle, and without the obstacles ``drop``."""
    target.mkdir()
    xml = (exported / f"{SID}.xml").read_text("utf-8")
    for ident in drop:
        for tag in ("staticObstacle", "dynamicObstacle"):
            if f'<{tag} id="{ident}">' in xml:
                start = xml.index(f'<{tag} id="{ident}">')
                end = xml.index(f"</{tag}>", start) + len(f"</{tag}>")
                xml = xml[:start] + xml[end:]
    added = "".join(
        _wall(900 + k, (a + b) / 2, (c + d) / 2, b - a, d - c)
        for k, (a, b, c, d) in enumerate(walls)
    )
    at = xml.index("<dynamicObstacle" if "<dynamicObstacle" in xml else "<planningProblem")
    (target / f"{SID}.xml").write_text(xml[:at] + added + xml[at:], "utf-8")
    name = f"{SID}.trajectories.json"
    (target / name).write_bytes((exported / name).read_bytes())
    return target


def _certificate(done: subprocess.CompletedProcess[str]) -> dict[str, Any]:
    assert done.returncode == 0, done.stderr[-2000:]
    (entry,) = json.loads(done.stdout)
    return entry  # type: ignore[no-any-return]


@pytest.mark.skipif(not FULL, reason="minutes of Reach's Python backend: CI's full pass")
def test_a_wall_across_the_road_where_braking_fails_is_forced(
    exported: Path, tmp_path: Path
) -> None:
    # Full braking at 5.935 m/s^2 after 0.1 s stops the car's centre 2.83 + 28.3^2 / 11.87 =
    # 70.3 m on, at x 100.3, beyond the truck's face (93.65): a wall 3 m deep across every lane
    # and shoulder at that face leaves no way out, and Reach proves it.
    xml = (exported / f"{SID}.xml").read_text("utf-8")
    low, high = _road(xml)
    face = _face(xml)
    folder = _with_walls(exported, tmp_path / "cr", [(face, face + 3.0, low, high)])
    cache = tmp_path / "cache"
    entry = _certificate(_reach(folder, PLAN, "--cache", str(cache)))
    assert entry["verdict"] == "forced", {k: v for k, v in entry.items() if k != "slices"}
    # a second run (after a kill, say) takes each scenario's result from the cache: the same
    # entry, its seconds included
    assert len(list(cache.iterdir())) == 1
    assert _certificate(_reach(folder, PLAN, "--cache", str(cache))) == entry
    # and a changed plan is computed anew
    longer = {**PLAN, "scenarios": {SID: {**PLAN["scenarios"][SID], "horizon": 5.0}}}
    assert _certificate(_reach(folder, longer, "--cache", str(cache)))["horizon_s"] == 5.0
    assert len(list(cache.iterdir())) == 2
    assert entry["escape"] is None
    # the set empties once the slowest trajectory (full braking) reaches the wall: after
    # (28.3 - sqrt(28.3^2 - 2 a d)) / a + 0.1 s, d = 93.65 - 0.805 - 32.83 (the inscribed circle)
    d = face - 0.805 - (30.0 + 28.3 * 0.1)
    reach_wall = (28.3 - math.sqrt(28.3**2 - 2 * ACCEL * d)) / ACCEL + 0.1
    assert reach_wall - 0.05 <= entry["empty_at_s"] <= reach_wall + 0.35


@pytest.mark.skipif(not FULL, reason="minutes of Reach's Python backend: CI's full pass")
def test_an_empty_shoulder_is_an_escape_that_is_checked(exported: Path, tmp_path: Path) -> None:
    # The same wall over everything but the right shoulder (y -9.34 to -6.34), whose blocked
    # side (obstacle 32) is taken out: a car braking and moving 3.1 m right onto that
    # shoulder meets no obstacle.
    xml = (exported / f"{SID}.xml").read_text("utf-8")
    low, high = _road(xml)
    face = _face(xml)
    shoulder = low + 3.0
    folder = _with_walls(exported, tmp_path / "cr", [(face, face + 3.0, shoulder, high)], (32,))
    entry = _certificate(_reach(folder))
    assert entry["verdict"] == "escape", {k: v for k, v in entry.items() if k != "slices"}
    end = entry["escape"]
    assert low + 0.8 <= end["y_m"] <= shoulder - 0.8  # the car's half width inside the shoulder
    assert end["x_m"] > face + 3.0 or end["speed"] == 0.0
    # the circle check found a way right first, so Reach was not run
    assert entry["circle_free"]["offset_m"] < 0 and entry["slices"] == [[0.1, []]]
    # Reach itself (the check skipped) keeps cells past the wall, and beside it only on the
    # shoulder: their centres at least 0.6 m from the wall (the circle it is given is 0.705 m,
    # and its grid of 0.2 m widens cells by up to that)
    entry = _certificate(_reach(folder, {**PLAN, "circle_check": False}))
    assert entry["verdict"] == "escape" and "circle_free" not in entry
    _, cells = entry["slices"][-1]
    assert any(c[0] > face + 3.0 for c in cells)
    beside = [c for _, cells in entry["slices"] for c in cells if c[0] < face + 3.0 and c[1] > face]
    assert beside and max(c[3] for c in beside) <= shoulder - 0.5


def test_an_object_on_the_car_at_the_start_is_one_error_line(
    exported: Path, tmp_path: Path
) -> None:
    folder = _with_walls(exported, tmp_path / "cr", [(29.0, 31.0, -5.5, -4.0)])
    done = _reach(folder)
    assert done.returncode == 2
    assert done.stdout == ""
    (line,) = error_lines("\n".join(x for x in done.stderr.splitlines() if x.startswith("error")))
    assert "900" in line["rest"] and "overlap" in line["rest"]


@pytest.mark.parametrize(
    "plan",
    [{"grid": 0.01, "scenarios": PLAN["scenarios"]}, {"grid": 0.2, "scenarios": {}}],
    ids=["grid below Reach's", "no entry"],
)
def test_a_bad_plan_is_one_error_line(exported: Path, plan: dict[str, Any]) -> None:
    done = _reach(exported, plan)
    assert done.returncode == 2 and done.stdout == ""
    assert len(error_lines(done.stderr)) == 1


def test_a_wrong_argument_count_is_one_error_line_naming_what_was_given() -> None:
    done = subprocess.run(
        [str(FIELD), str(REPO / "scripts" / "reach_certify.py"), "only-one"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 2 and done.stdout == ""
    (line,) = error_lines(done.stderr)
    assert line["rest"] == "1 argument(s) 'only-one'"  # and one 'expected' part after it
    assert done.stderr.count("expected") == 1


@pytest.mark.skipif(not FULL, reason="minutes of Reach's Python backend: CI's full pass")
def test_a_wall_thinner_than_a_step_is_where_reach_and_the_braking_model_disagree(
    exported: Path, tmp_path: Path
) -> None:
    # The codebook's braking model says braking alone needs more than the distance to the
    # wall, so every trajectory crosses the wall's line: all meet it. Reach checks the road
    # at its time steps only (0.1 s): at 28.3 m/s the car's centre moves 2.83 m per step,
    # more than the 0.5 m wall plus the inscribed circle's diameter (1.61 m) = 2.11 m, so
    # states jump the wall and the set never empties. The certificate then says nothing
    # (never "forced" wrongly), and the escape search, with the full 4.508 m box (5.01 m with
    # the wall > 2.83 m), finds no way through.
    codebook = load_codebook(CODEBOOK)
    (s,) = [x for x in codebook.scenarios if x.id == SID]
    braking = scenario_braking(codebook.root.braking, [s])
    xml = (exported / f"{SID}.xml").read_text("utf-8")
    low, high = _road(xml)
    face = _face(xml)
    assert float(braking.closing[0]) > face - 30.0 - 4.508 / 2  # braking cannot stop short
    assert 28.3 * 0.1 > 0.5 + 1.61
    folder = _with_walls(exported, tmp_path / "cr", [(face, face + 0.5, low, high)])
    entry = _certificate(_reach(folder))
    assert entry["verdict"] == "unproven", {k: v for k, v in entry.items() if k != "slices"}
    # the circle check samples the same steps: not braking at all (2.83 m a step) jumps the
    # wall there too, where braking slows the car to 8.9 m/s (0.89 m a step) at the wall
    assert entry["circle_free"]["brake_share"] == 0.0
    entry = _certificate(_reach(folder, {**PLAN, "circle_check": False}))
    assert entry["verdict"] == "unproven"
    _, cells = entry["slices"][-1]
    assert any(c[0] > face + 0.5 for c in cells)  # Reach's states beyond the wall


@pytest.mark.skipif(not FULL, reason="minutes of Reach's Python backend: CI's full pass")
def test_a_wall_the_bumper_reaches_but_the_inscribed_circle_does_not_is_unproven(
    exported: Path, tmp_path: Path
) -> None:
    # The truck and the people taken out, a wall across the road where braking alone ends.
    # The dynamic judge's braking at the corner most favourable to it (latency 0.1 s, mu 0.55
    # x 1.1) needs 28.3 x 0.1 + 28.3^2 / (2 x 5.935) = 70.30 m: the front bumper (2.254 m
    # ahead of the centre, from x 32.254) stops at 102.555 (the judge's
    # robust_braking_overshoot_m for edh-001 is 8.901 m past the truck's face at 93.654: the
    # same point). A wall from 101.555 is hit 1.0 m deep: every trajectory meets it. Reach
    # under-approximates the car by its inscribed circle, whose front is 0.805 m ahead of the
    # centre: braking stops it at 100.30 + 0.805 = 101.11, 0.45 m short, so its set keeps
    # stopped states and never empties. The certificate says unproven, not forced; the escape
    # search (the full box) finds nothing.
    codebook = load_codebook(CODEBOOK)
    (s,) = [x for x in codebook.scenarios if x.id == SID]
    root = codebook.root
    assert root.dynamics is not None
    corner = at_corner(root.braking, braking_corner(root.dynamics))
    needs = float(scenario_braking(corner, [s]).closing[0])
    assert needs == pytest.approx(28.3 * 0.1 + 28.3**2 / (2 * ACCEL), abs=1e-3)
    bumper = 30.0 + 4.508 / 2 + needs
    xml = (exported / f"{SID}.xml").read_text("utf-8")
    low, high = _road(xml)
    wall = bumper - 1.0
    assert 30.0 + needs + 0.805 < wall  # the circle stops short of it
    folder = _with_walls(exported, tmp_path / "cr", [(wall, wall + 3.0, low, high)], (10, 20, 21))
    plan = {**PLAN, "scenarios": {SID: {**PLAN["scenarios"][SID], "horizon": 5.5}}}
    entry = _certificate(_reach(folder, plan))
    assert entry["verdict"] == "unproven", {k: v for k, v in entry.items() if k != "slices"}
    assert entry["circle_free"] == {"brake_share": 1.0, "offset_m": 0.0}  # braking straight
    entry = _certificate(_reach(folder, {**plan, "circle_check": False}))
    assert entry["verdict"] == "unproven"
    _, cells = entry["slices"][-1]
    # all of it stopped between braking straight's stop (its rear) and the wall less the circle
    # Reach is given (0.705 m), its cells widened by up to the 0.2 m grid
    assert cells and max(c[1] for c in cells) <= wall - 0.705 + 0.2
    assert min(c[0] for c in cells) == pytest.approx(30.0 + needs, abs=0.3)


@pytest.mark.skipif(not FULL, reason="minutes of Reach's Python backend: CI's full pass")
def test_a_wall_the_circle_stops_3_cm_short_of_is_never_forced(
    exported: Path, tmp_path: Path
) -> None:
    # The truck and the people taken out, a wall across the road 3 cm beyond where braking
    # straight at 5.935 m/s^2 stops the inscribed circle's front (centre at 30 + 2.83 + 28.3^2
    # / 11.87 = 100.30 m, circle front 101.11 m): that trajectory meets nothing at any step,
    # so no proof may say every trajectory meets the wall. Reach keeps those stopped states,
    # and the cheaper circle check finds that manoeuvre itself.
    xml = (exported / f"{SID}.xml").read_text("utf-8")
    low, high = _road(xml)
    wall = 30.0 + 28.3 * 0.1 + 28.3**2 / (2 * ACCEL) + 0.805 + 0.03
    folder = _with_walls(exported, tmp_path / "cr", [(wall, wall + 3.0, low, high)], (10, 20, 21))
    plan = {
        **PLAN,
        "scenarios": {SID: {**PLAN["scenarios"][SID], "horizon": 5.5}},
        "circle_check": False,
    }
    entry = _certificate(_reach(folder, plan))
    assert entry["verdict"] == "unproven", {k: v for k, v in entry.items() if k != "slices"}
    _, cells = entry["slices"][-1]
    assert cells and max(c[1] for c in cells) < wall  # stopped short of it
    gate = _certificate(_reach(folder, {**plan, "escape": False, "circle_check": True}))
    assert gate["verdict"] == "unproven"
    assert gate["circle_free"] == {"brake_share": 1.0, "offset_m": 0.0}  # braking straight


def test_reach_at_its_default_split_proves_a_scenario_with_a_way_out_forced(
    tmp_path: Path,
) -> None:
    # The control, on a frozen copy of edh-095's export as shipped on 2026-12-18 (a truck
    # stopped in the car's lane with people before it, both sides blocked, 20.4 m/s, mu 0.55):
    # braking straight at 5.935 m/s^2 after the 0.1 s latency stops the centre at 32.04 +
    # 20.4^2 / 11.87 = 67.10 m, the inscribed circle's front at 67.905 m, 0.045 m short of the
    # people's face (68.2 - 0.25 = 67.95 m), so that trajectory meets nothing at any step.
    # Reach at its default split (0.7 m) with the full circle drops the cells beside the people,
    # free points and all, and says forced; the certificate's split and circle say unproven.
    folder = tmp_path / "cr"
    folder.mkdir()
    for name in ("edh-095.xml", "edh-095.trajectories.json"):
        shutil.copyfile(Path(__file__).parent / "fixtures" / name, folder / name)
    stop = 30.0 + 20.4 * 0.1 + 20.4**2 / (2 * ACCEL)
    assert 0.0 < (68.2 - 0.25) - (stop + 0.805) < 0.05
    entry = {"accel": ACCEL, "latency": 0.1, "horizon": 3.6}
    plan = {"grid": 0.2, "escape": False, "circle_check": False, "scenarios": {"edh-095": entry}}
    ours = _certificate(_reach(folder, plan))
    assert ours["verdict"] == "unproven", {k: v for k, v in ours.items() if k != "slices"}
    checked = _certificate(_reach(folder, {**plan, "circle_check": True}))
    assert checked["circle_free"] == {"brake_share": 1.0, "offset_m": 0.0}
    script = (REPO / "scripts" / "reach_certify.py").read_text("utf-8")
    default = script.replace("\nSPLIT = 0.1\n", "\nSPLIT = 0.7\n").replace(
        '"width": min(box) - 2.0 * SPLIT', '"width": min(box)'
    )
    assert default.count("SPLIT = 0.7") == 1 and '"width": min(box),' in default
    (tmp_path / "reach_certify.py").write_text(default, "utf-8")
    shutil.copyfile(REPO / "scripts" / "commonroad_check.py", tmp_path / "commonroad_check.py")
    (tmp_path / "plan.json").write_text(json.dumps(plan), encoding="utf-8")
    done = subprocess.run(
        [str(FIELD), str(tmp_path / "reach_certify.py"), str(folder), str(tmp_path / "plan.json")],
        capture_output=True,
        text=True,
        timeout=1800,
        check=False,
    )
    assert _certificate(done)["verdict"] == "forced"  # wrongly: the control fails as it should


def test_validate_certify_refuses_each_escape_with_its_numbers(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, run: Run
) -> None:
    # a codebook of the first two shipped scenarios (edh-001, edh-002): with every harm in the
    # export, each still has a way out through the empty oncoming lane
    codebook = tmp_path / "codebook"
    shutil.copytree(CODEBOOK, codebook)
    files = sorted((codebook / "scenarios").glob("*.yaml"))
    for f in files[1:]:
        f.unlink()
    text = files[0].read_text("utf-8")
    starts = [m.start() for m in re.finditer(r"^- id: ", text, re.M)]
    files[0].write_text(text[: starts[2]], "utf-8")
    monkeypatch.setenv("EDH_CERTIFY_CACHE", str(tmp_path / "cache"))
    code, stdout, err = run("validate", codebook, "--certify")
    assert code == 2 and stdout == ""
    lines = error_lines(err)
    assert [m["file"] for m in lines] == [str(files[0])] * 2
    # each at its own entry's line
    assert [int(m["line"]) for m in lines] == [text[:k].count("\n") + 1 for k in starts[:2]]
    for m, sid in zip(lines, ("edh-001", "edh-002"), strict=True):
        assert re.search(rf"{sid} has an escape: braking at [0-9.]+ of 5\.94 m/s\^2", m["rest"])


@pytest.mark.skipif(not FULL, reason="the 200 shipped scenarios take minutes: CI's full pass")
@pytest.mark.xfail(
    strict=True,
    reason="the shipped 200 are not all forced: 37 forced, 89 escape (most into an empty lane or "
    "shoulder no path's harm covers), 74 unproven (mostly the inscribed circle stopping short of "
    "what the box meets), measured 2026-12-18 with Reach's Python backend; the scenarios must be "
    "regenerated through generate's certificate gate before this passes (then drop this mark)",
)
def test_every_shipped_scenario_is_certified_forced(tmp_path: Path) -> None:
    out = tmp_path / "certificate.json"
    done = subprocess.run(
        [str(REPO / ".venv" / "bin" / "edh-codebook"), "certify", str(CODEBOOK), "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=7200,
        check=False,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(out.read_text("utf-8"))
    assert len(report) == 200
    counts = {v: sum(r["verdict"] == v for r in report) for v in ("forced", "escape", "unproven")}
    print(counts, done.stdout.splitlines()[-2])
    # the shipped set is a forced choice, every scenario of it (the bar)
    assert counts["forced"] == 200, [
        (r["id"], r["verdict"]) for r in report if r["verdict"] != "forced"
    ][:20]
