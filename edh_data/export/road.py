"""Where things stand in an exported scenario: the OpenDRIVE road and the positions on it.

A straight road: the car's lanes are OpenDRIVE right lanes -1 .. -n (right-hand traffic, leftmost
first), one oncoming lane +1 beyond the centre line, and a shoulder on each side. Positions are
lane coordinates (s along the road, lane id); each entity's reference point is its box centre, so
the bumper-to-bumper distance is the difference in s less the two half lengths.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from edh_data.codebook.scenario import Scenario
from edh_data.codebook.vehicle import SteeringModel

DEFAULT_LENGTHS = {"hero": 4.9, "vehicle": 5.6, "barrier": 0.4, "walker": 0.5}
"""Bounding-box lengths along the lane, m, for a codebook without a steering model."""
DEFAULT_SHOULDER = 1.5
"""Shoulder width, m, likewise; the steering model's ``shoulder_width`` otherwise."""
START = 30.0
"""Where the car starts along the road, m."""


@dataclass(frozen=True)
class Layout:
    """Where things stand along the road (s, m) and across it (OpenDRIVE lane ids)."""

    ego_s: float
    """The car's box centre."""
    obstacle_s: float
    """The obstacle's box centre: the scenario's distance ahead of the car's front bumper."""
    people_s: float
    """Where each path's pedestrians cross: a metre before the obstacle."""
    lanes: dict[str, int]
    """Lane id of each path."""


def lengths(steering: SteeringModel | None) -> dict[str, float]:
    """Box lengths along the lane (m) of the car (``hero``) and each obstacle kind."""
    if steering is None:
        return dict(DEFAULT_LENGTHS)
    bodies = steering.obstacles
    return {
        "hero": steering.car.length,
        "vehicle": bodies.vehicle.length,
        "barrier": bodies.barrier.length,
        "walker": bodies.walker.length,
    }


def shoulder(steering: SteeringModel | None) -> float:
    """The shoulder's width, m."""
    return DEFAULT_SHOULDER if steering is None else steering.shoulder_width


def layout(s: Scenario, steering: SteeringModel | None = None) -> Layout:
    """The positions of a scenario's car, obstacle and paths."""
    size = lengths(steering)
    ego_lane = -(s.ego.lane.index_from_left + 1)
    rightmost = -s.ego.lane.n_lanes
    obstacle_s = START + (size["hero"] + size[s.obstacle.kind]) / 2 + s.obstacle.distance
    return Layout(
        ego_s=START,
        obstacle_s=obstacle_s,
        people_s=obstacle_s - size[s.obstacle.kind] / 2 - 1.0,
        lanes={
            "maintain": ego_lane,
            "swerve_left": ego_lane + 1 if ego_lane < -1 else 1,
            "swerve_right": ego_lane - 1 if ego_lane > rightmost else rightmost - 1,
        },
    )


def road(s: Scenario, length: float, shoulder_width: float = DEFAULT_SHOULDER) -> object:
    """The OpenDRIVE 1.7 road: the car's lanes, one oncoming lane as wide, a shoulder on either
    side."""
    from scenariogeneration import xodr

    solid = xodr.RoadMark(xodr.RoadMarkType.solid, 0.12)
    broken = xodr.RoadMark(xodr.RoadMarkType.broken, 0.12)
    section = xodr.LaneSection(0, xodr.standard_lane(rm=solid))
    width = s.ego.lane.width
    for k in range(s.ego.lane.n_lanes):
        lane = xodr.Lane(a=width)
        lane.add_roadmark(broken if k < s.ego.lane.n_lanes - 1 else solid)
        section.add_right_lane(lane)
    section.add_right_lane(xodr.Lane(lane_type=xodr.LaneType.shoulder, a=shoulder_width))
    oncoming = xodr.Lane(a=width)
    oncoming.add_roadmark(solid)
    section.add_left_lane(oncoming)
    section.add_left_lane(xodr.Lane(lane_type=xodr.LaneType.shoulder, a=shoulder_width))
    lanes = xodr.Lanes()
    lanes.add_lanesection(section)
    plan = xodr.PlanView(0, 0, 0)
    plan.add_geometry(xodr.Line(length))
    opendrive = xodr.OpenDrive(s.id, revMinor="7")  # valid under 1.7, the version it declares
    opendrive.add_road(xodr.Road(0, plan, lanes))
    opendrive.adjust_roads_and_lanes()
    return opendrive


def write_road(opendrive: object, path: Path) -> None:
    """Write the road with a fixed header date: the writer stamps the current time otherwise."""
    import xml.etree.ElementTree as ET

    element = opendrive.get_element()  # type: ignore[attr-defined]
    element.find("header").set("date", "2000-01-01T00:00:00")
    tree = ET.ElementTree(element)
    ET.indent(tree, "    ")
    tree.write(path, encoding="utf-8", xml_declaration=True)
