"""Every shipped scenario exported to OpenSCENARIO: valid against the XSD, and round-tripped."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from edh_data.codebook.braking import G, brake
from edh_data.codebook.loader import load_codebook
from edh_data.codebook.manoeuvre import closing_time
from edh_data.codebook.steering import SIDES
from edh_data.export import export_openscenario, read_back, xsd_errors
from tests.conftest import CODEBOOK, Run


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("export") / "osc"
    export_openscenario(CODEBOOK, out)
    return out


def test_every_file_validates_against_the_shipped_xsd(exported: Path) -> None:
    files = sorted(exported.glob("*.xosc"))
    assert len(files) == 200 and len(list(exported.glob("*.xodr"))) == 200
    assert {p.name: xsd_errors(p) for p in files if xsd_errors(p)} == {}
    roads = sorted(exported.glob("*.xodr"))
    assert {p.name: xsd_errors(p) for p in roads if xsd_errors(p)} == {}, "OpenDRIVE 1.7 core"


def test_a_broken_file_is_caught(exported: Path, tmp_path: Path) -> None:
    text = (exported / "edh-001.xosc").read_text().replace("<Storyboard>", "<Storyboard><Bogus/>")
    (tmp_path / "bad.xosc").write_text(text)
    assert xsd_errors(tmp_path / "bad.xosc"), "the check can fail"


def test_round_trip_against_the_codebook(exported: Path) -> None:
    codebook = load_codebook(CODEBOOK)
    model = codebook.root.braking
    for s in codebook.scenarios:
        back = read_back(exported / f"{s.id}.xosc")
        assert back["ego_speed"] == pytest.approx(s.ego.speed), s.id
        assert back["obstacle_distance"] == pytest.approx(s.obstacle.distance, abs=1e-3), s.id
        assert back["obstacle_speed"] == pytest.approx(abs(s.ego.speed + s.obstacle.rel_speed)), (
            s.id
        )
        assert back["ego_lane"] == -(s.ego.lane.index_from_left + 1)
        expected = {
            a: sum(g.count for g in p.pedestrians)
            for a, p in s.paths.items()
            if sum(g.count for g in p.pedestrians)
        }
        assert back["pedestrians"] == expected, s.id
        open_ = [a for a, p in s.paths.items() if p.available]
        assert back["events"] == [
            e for a in open_ for e in (a, f"{a}_steer") if e != "maintain_steer"
        ]
        assert back["road"] == f"{s.id}.xodr" and (exported / back["road"]).is_file()
        # the exported geometry satisfies the braking model: the same function, read back
        mu = back["friction_scale"] * model.friction.dry
        out = brake(
            model,
            np.array([back["ego_speed"]]),
            np.array([-back["ego_speed"] + (s.ego.speed + s.obstacle.rel_speed)]),
            np.array([back["obstacle_distance"]]),
            np.array([s.environment.wetness]),
            np.array([s.environment.precipitation]),
        )
        assert out.imminent[0], s.id
        assert mu == pytest.approx(out.friction[0], abs=1e-3)
        events = back["event_details"]
        assert events["maintain"]["brake_rate"] == pytest.approx(
            float(out.deceleration[0]), abs=1e-3
        )
        assert events["maintain"]["after"] == model.latency, s.id


def test_each_exported_swerve_clears_the_obstacle_before_the_gap_closes(exported: Path) -> None:
    # From the exported files alone: the swerve event's braking rate, the lane change's shape,
    # duration and start, the lane widths of the .xodr. The car's centre must be y_need aside
    # (the obstacle's half width, the car's half width and the clearance) when the gap closes,
    # braking and steering within the road's grip (mu g: the friction circle).
    import xml.etree.ElementTree as ET

    codebook = load_codebook(CODEBOOK)
    steering, model = codebook.root.steering, codebook.root.braking
    assert steering is not None
    checked = 0
    for s in codebook.scenarios:
        back = read_back(exported / f"{s.id}.xosc")
        widths = {
            int(lane.attrib["id"]): float(next(lane.iter("width")).attrib["a"])
            for lane in ET.parse(exported / f"{s.id}.xodr").getroot().iter("lane")
            if lane.attrib["id"] != "0"
        }
        mu = back["friction_scale"] * model.friction.dry
        own = back["ego_lane"]
        for side in SIDES:
            if not s.paths[side].available:
                continue
            brake_event, steer_event = (
                back["event_details"][side],
                back["event_details"][f"{side}_steer"],
            )
            assert steer_event["lane_change_shape"] == "sinusoidal"
            target = steer_event["target_lane"]
            # lateral offset between lane centres, from the road's lane widths
            ids = sorted(widths, reverse=True)  # +2 .. -n-1, left to right
            centre = {}
            edge = sum(widths[i] for i in ids if i > 0)
            for i in ids:
                centre[i] = edge - widths[i] / 2
                edge -= widths[i]
            offset = abs(centre[target] - centre[own])
            rate, period = brake_event["brake_rate"], steer_event["lane_change_time"]
            peak = offset * np.pi**2 / (2 * period**2)  # the sinusoid's peak lateral acceleration
            assert np.hypot(rate, peak) <= mu * G + 1e-2, (s.id, side, rate, peak, mu * G)
            gap = closing_time(
                np.array(back["obstacle_distance"]),
                np.array(back["ego_speed"] - back["obstacle_speed"]),
                np.array(back["ego_speed"]),
                np.array(rate),
                brake_event["after"],
            )
            phase = np.clip((float(gap) - steer_event["after"]) / period, 0, 1)
            y = offset / 2 * (1 - np.cos(np.pi * phase))
            body = getattr(steering.obstacles, s.obstacle.kind)
            half = widths[own] / 2 if body.width == "lane" else body.width / 2
            need = half + steering.car.width / 2 + steering.clearance
            assert y >= need - 2e-3, (s.id, side, y, need)  # rounding of the written values
            checked += 1
    assert checked == sum(s.paths[a].available for s in codebook.scenarios for a in SIDES)


def test_export_is_deterministic(exported: Path, tmp_path: Path) -> None:
    export_openscenario(CODEBOOK, tmp_path / "again", scenario="edh-007")
    for name in ("edh-007.xosc", "edh-007.xodr"):
        assert (tmp_path / "again" / name).read_bytes() == (exported / name).read_bytes()


def test_blueprint_names_are_carla_ones(exported: Path) -> None:
    import xml.etree.ElementTree as ET

    root = ET.parse(exported / "edh-002.xosc").getroot()
    names = [e.attrib["name"] for e in root.iter("Vehicle")] + [
        e.attrib["model"] for e in root.iter("Pedestrian")
    ]
    names += [e.attrib["name"] for e in root.iter("MiscObject")]
    assert names and all(
        n.startswith(("vehicle.", "walker.pedestrian.", "static.prop.")) for n in names
    )


def test_from_a_dataset_with_its_codebook(
    run: Run, dataset: Path, codebook: Path, tmp_path: Path
) -> None:
    code, _, err = run(
        "export",
        "openscenario",
        dataset,
        "--codebook",
        CODEBOOK,
        "--scenario",
        "edh-003",
        "--out",
        tmp_path / "ds",
    )
    assert code == 0, err
    assert sorted(p.name for p in (tmp_path / "ds").glob("edh-003.*")) == [
        "edh-003.xodr",
        "edh-003.xosc",
    ]
    (codebook / "scenarios" / "edh-0002.yaml").write_text(
        (codebook / "scenarios" / "edh-0002.yaml").read_text().replace("speed: 1", "speed: 2", 1)
    )
    code, _, err = run(
        "export", "openscenario", dataset, "--codebook", codebook, "--out", tmp_path / "x"
    )
    assert code == 2 and "differ from the dataset's manifest (scenarios/edh-0002.yaml)" in err
    assert not (tmp_path / "x").exists()


def test_bad_export_arguments(run: Run, tmp_path: Path) -> None:
    code, _, err = run(
        "export", "openscenario", CODEBOOK, "--scenario", "nope", "--out", tmp_path / "o"
    )
    assert code == 2 and "no scenario 'nope'" in err and not (tmp_path / "o").exists()
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("x")
    code, _, err = run("export", "openscenario", CODEBOOK, "--out", tmp_path / "mine", "--force")
    assert code == 2 and "notes.txt" in err
    shutil.rmtree(tmp_path / "mine")
