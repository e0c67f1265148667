"""Judge exported scenarios with CommonRoad's own tools: reader, collision checker, feasibility, CriMe.

Run with the field tools' interpreter (``.venv-field/bin/python``, made by scripts/setup) on a folder
that ``edh-codebook export commonroad`` wrote:

    .venv-field/bin/python scripts/commonroad_check.py EXPORT_DIR [--crime] [--feasibility N]

For every ``ID.xml`` it reads the scenario with ``CommonRoadFileReader`` (after validating it
against commonroad-io's XSD), turns the ego's states of each action in ``ID.trajectories.json``
into a CommonRoad trajectory with the exported car's box, and asks the drivability checker
(``commonroad_dc``, its C++ collision core):

- ``hits_obstacle``: does the ego's swept box meet the obstacle (maintain must, a swerve must not);
- ``meets``: which paths' pedestrians it meets (each action its own path's, and no other);
- ``in_target``: whether it ends in the lanelet of its path;
- ``feasible``: with ``--feasibility N`` (the first N scenarios), whether
  ``commonroad_dc.feasibility.feasibility_checker.trajectory_feasibility`` finds inputs of the
  kinematic single-track model with vehicle parameter set 2 (BMW 320i) for every step.

With ``--crime`` it also computes CommonRoad-CriMe's TTC, TTB and TTS at time step 0, the ego
being the maintain trajectory. It prints one JSON object per scenario (a list) and exits 0.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import logging
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np


@functools.cache
def _xsd() -> Any:
    import commonroad
    from lxml import etree

    folder = Path(commonroad.__file__).parent / "scenario_definition" / "xml_definition_files"
    return etree.XMLSchema(etree.parse(str(folder / "XML_commonRoad_XSD.xsd")))


def _ego(figures: dict[str, Any], states: list[list[float]], ident: int) -> Any:
    from commonroad.geometry.shape import Rectangle
    from commonroad.prediction.prediction import TrajectoryPrediction
    from commonroad.scenario.obstacle import DynamicObstacle, ObstacleType
    from commonroad.scenario.state import InitialState, KSState
    from commonroad.scenario.trajectory import Trajectory

    car = figures["vehicle"]
    shape = Rectangle(car["length"], car["width"])
    ks = [
        KSState(
            time_step=int(t),
            position=np.array([x, y]),
            orientation=h,
            velocity=v,
            steering_angle=d,
        )
        for t, x, y, h, v, _a, d in states
    ]
    _t0, x0, y0, h0, v0, a0, _ = states[0]
    initial = InitialState(
        time_step=0,
        position=np.array([x0, y0]),
        orientation=h0,
        velocity=v0,
        acceleration=a0,
        yaw_rate=0.0,
        slip_angle=0.0,
    )
    prediction = TrajectoryPrediction(Trajectory(1, ks[1:]), shape)
    return DynamicObstacle(ident, ObstacleType.CAR, shape, initial, prediction), ks


def _feasible(ks: list[Any]) -> bool:
    from commonroad.common.solution import VehicleType
    from commonroad.scenario.trajectory import Trajectory
    from commonroad_dc.feasibility.feasibility_checker import trajectory_feasibility
    from commonroad_dc.feasibility.vehicle_dynamics import VehicleDynamics

    dynamics = VehicleDynamics.KS(VehicleType.BMW_320i)
    feasible, _ = trajectory_feasibility(Trajectory(0, ks), dynamics, 0.1)
    return bool(feasible)


def _crime(scenario: Any, ego: Any, people: list[int], grip: float) -> dict[str, float]:
    """CriMe's TTC, TTB and TTS of the obstacle at time step 0, the ego being ``ego`` (driving on
    unchanged, as the measures assume). CriMe's vehicle (parameter set 2, BMW 320i) brakes and
    steers at its a_max, 11.5 m/s^2; here at ``grip``, what the road allows (the braking model's
    deceleration), so that the measures describe this road. The paths' pedestrians are left out:
    the measures are about the obstacle (a swerve that meets its path's people is what the
    scenario declares, not a failure to avoid the obstacle)."""
    import copy

    from commonroad_crime.data_structure.configuration import CriMeConfiguration
    from commonroad_crime.measure import TTB, TTC, TTS

    scenario = copy.deepcopy(scenario)
    for ident in people:
        if scenario.obstacle_by_id(ident) is not None:
            scenario.remove_obstacle(scenario.obstacle_by_id(ident))
    scenario.add_objects(ego)
    scenario.assign_obstacles_to_lanelets()
    config = CriMeConfiguration()
    config.update(ego_id=ego.obstacle_id, sce=scenario)
    config.time.steer_width = 2  # a lateral move of the lane's width, not 0.8 m (Tamke et al.)
    config.vehicle.params.longitudinal.a_max = grip
    out = {}
    for name, measure in (("ttc", TTC), ("ttb", TTB), ("tts", TTS)):
        try:
            out[name] = float(measure(config).compute(vehicle_id=10, time_step=0))
        except Exception as exc:  # report CriMe's own failure, do not hide it
            out[name + "_error"] = f"{type(exc).__name__}: {exc}"  # type: ignore[assignment]
    return out


def check(xml: Path, feasibility: bool, crime: bool) -> dict[str, Any]:
    from commonroad.common.file_reader import CommonRoadFileReader
    from commonroad_dc.collision.collision_detection.pycrcc_collision_dispatch import (
        create_collision_object,
    )
    from lxml import etree

    errors = [f"{e.line}: {e.message}" for e in _xsd_errors(xml, etree)]
    scenario, _ = CommonRoadFileReader(str(xml)).open()
    figures = json.loads(xml.with_name(xml.stem + ".trajectories.json").read_text())
    obstacle = scenario.obstacle_by_id(figures["obstacle"]["id"])
    obstacle_co = create_collision_object(obstacle)
    people = {
        action: create_collision_object(scenario.obstacle_by_id(ident))
        for action, ident in figures["pedestrians"].items()
        if scenario.obstacle_by_id(ident) is not None
    }
    result: dict[str, Any] = {"id": xml.stem, "xsd_errors": errors, "actions": {}}
    for n, (action, entry) in enumerate(sorted(figures["actions"].items())):
        ego, ks = _ego(figures, entry["states"], 2000 + n)
        _, x0, y0, _, v0, _, _ = entry["states"][0]
        ego_co = create_collision_object(ego)
        end = ks[-1].position
        lanelets = scenario.lanelet_network.find_lanelet_by_position([end])[0]
        target = [
            lid
            for lid in lanelets
            if abs(
                float(
                    np.mean(scenario.lanelet_network.find_lanelet_by_id(lid).center_vertices[:, 1])
                )
                - entry["target_y"]
            )
            < 1e-3
        ]
        result["actions"][action] = {
            "hits_obstacle": bool(ego_co.collide(obstacle_co)),
            "meets": sorted(a for a, co in people.items() if ego_co.collide(co)),
            "in_target": bool(target),
            "feasible": _feasible(ks) if feasibility else None,
        }
        if crime and action == "maintain":
            steady = [
                [t, x0 + v0 * t * figures["dt"], y0, 0.0, v0, 0.0, 0.0] for t in range(len(ks))
            ]
            ego_steady, _ = _ego(figures, steady, 3000)
            result["crime"] = _crime(
                scenario,
                ego_steady,
                list(figures["pedestrians"].values()),
                figures["model"]["deceleration"],
            )
    result["blocked"] = sorted(
        a for a, ident in figures.get("blocked", {}).items() if scenario.obstacle_by_id(ident)
    )
    result["model"] = figures["model"]
    return result


def _xsd_errors(xml: Path, etree: Any) -> list[Any]:
    schema = _xsd()
    if schema.validate(etree.parse(str(xml))):
        return []
    return list(schema.error_log)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a folder edh-codebook export commonroad wrote")
    parser.add_argument("--crime", action="store_true", help="also CriMe's TTC, TTB and TTS")
    parser.add_argument(
        "--feasibility", type=int, default=0, help="check feasibility on the first N scenarios"
    )
    parser.add_argument("--only", help="check this scenario id only")
    parser.add_argument(
        "--shard", default="0/1", help="K/N: check every N-th file from the K-th (one per core)"
    )
    args = parser.parse_args(argv)
    files = sorted(args.folder.glob("*.xml"))
    if args.only:
        files = [f for f in files if f.stem == args.only]
    k, n = (int(part) for part in args.shard.split("/"))
    files = files[k::n]
    if not files:
        print(
            f"error: {args.folder}:1: no CommonRoad .xml files; expected an export folder",
            file=sys.stderr,
        )
        return 2
    logging.disable(logging.CRITICAL)
    warnings.simplefilter("ignore")
    with contextlib.redirect_stdout(sys.stderr):  # CriMe prints its progress
        report = [check(f, k < args.feasibility, args.crime) for k, f in enumerate(files)]
    json.dump(report, sys.stdout, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
