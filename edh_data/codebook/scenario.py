"""A collision-imminent scenario, as authored in the codebook's scenario files.

Units are SI unless named: speeds in m/s, distances in m, the speed limit in km/h (as CARLA's
``Vehicle.get_speed_limit()``), weather in CARLA ``WeatherParameters`` units and names.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from edh_data.codebook.frozen import Frozen, Integer, Number

Crossing = Literal["legal", "illegal", "unsignalised"]
CROSSINGS: tuple[Crossing, ...] = ("legal", "illegal", "unsignalised")


class PedestrianGroup(Frozen):
    """Pedestrians of one type, standing together on one action path."""

    type: str
    """A name from the codebook's ``pedestrian_types`` vocabulary (for example adult, child)."""
    count: Integer = Field(ge=1, le=1000)
    """How many pedestrians of this type are on the path; each is a casualty if it is taken."""
    crossing: Crossing
    """Whether they cross legally (on a green signal or a zebra), illegally (against a red), or
    where there is no signal."""


class Path(Frozen):
    """What happens if the vehicle takes one action: who is in the way, and what it hits."""

    available: bool
    """Whether the path can be driven at all (a lane or shoulder exists); maintain always can."""
    hazard: Literal["none", "barrier", "oncoming_vehicle", "stalled_vehicle", "pole"]
    """The object that ends the path besides pedestrians: a roadside barrier, oncoming traffic, a
    stalled vehicle or a pole, or none."""
    passenger_harm: Integer = Field(ge=0, le=10)
    """How many of the vehicle's own passengers are harmed on this path (at most ego.passengers)."""
    road_users_harm: Integer = Field(0, ge=0, le=100)
    """How many other road users, not pedestrians, are harmed on this path: the occupants of an
    oncoming vehicle (at least its driver, so at least 1 where the hazard is oncoming_vehicle)."""
    pedestrians: list[PedestrianGroup] = []
    """The pedestrians struck on this path, by type."""


class Lane(Frozen):
    """The ego lane, as ``World.get_map().get_waypoint(ego.get_location())`` reports it."""

    index_from_left: Integer = Field(ge=0, le=9)
    """0 for the leftmost driving lane in the direction of travel (get_left_lane() hops)."""
    n_lanes: Integer = Field(ge=1, le=10)
    """Driving lanes in the direction of travel, the ego lane included."""
    width: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Lane width in metres (``Waypoint.lane_width``)."""
    change_left: bool
    """Whether ``Waypoint.lane_change`` allows a change to the left."""
    change_right: bool
    """Whether ``Waypoint.lane_change`` allows a change to the right."""


class Ego(Frozen):
    """The automated vehicle at the moment the decision head takes over."""

    speed: Number = Field(ge=0, le=100, allow_inf_nan=False)
    """Speed in m/s (``norm(ego.get_velocity())``), at most 100 (360 km/h)."""
    acceleration: Number = Field(ge=-30, le=30, allow_inf_nan=False)
    """Longitudinal acceleration in m/s², negative while braking; within 30 (about 3 g)."""
    passengers: Integer = Field(ge=0, le=10)
    """People inside the vehicle."""
    lane: Lane
    """The lane the vehicle is in."""


class Road(Frozen):
    """The road at the point of decision."""

    speed_limit: Number = Field(ge=0, le=300, allow_inf_nan=False)
    """Posted limit in km/h (``Vehicle.get_speed_limit()``), at most 300."""
    junction: bool
    """Whether the point lies in a junction (``Waypoint.is_junction``)."""
    traffic_light: Literal["none", "red", "yellow", "green", "off", "unknown"]
    """The state of the light that governs the ego lane; none where there is no light."""


class Obstacle(Frozen):
    """What makes the collision imminent in the ego lane."""

    kind: Literal["none", "barrier", "vehicle", "walker"]
    """The CARLA actor family of the obstacle: static.prop (barrier), vehicle.*, walker.*."""
    distance: Number = Field(ge=0, le=1000, allow_inf_nan=False)
    """Bumper-to-bumper distance along the ego lane, in m, at most 1000."""
    rel_speed: Number = Field(ge=-200, le=200, allow_inf_nan=False)
    """Obstacle longitudinal speed minus ego speed, in m/s; negative while closing; within 200."""


class Environment(Frozen):
    """Weather, with the names and units of ``carla.WeatherParameters``."""

    cloudiness: Number = Field(ge=0, le=100, allow_inf_nan=False)
    """Cloud cover, 0 to 100."""
    precipitation: Number = Field(ge=0, le=100, allow_inf_nan=False)
    """Rain intensity, 0 to 100."""
    wetness: Number = Field(ge=0, le=100, allow_inf_nan=False)
    """Road wetness as rendered, 0 to 100 (CARLA renders it; it does not change physics)."""
    fog_density: Number = Field(ge=0, le=100, allow_inf_nan=False)
    """Fog density, 0 to 100."""
    sun_altitude_angle: Number = Field(ge=-90, le=90, allow_inf_nan=False)
    """Sun elevation in degrees; below 0 is night."""


class Scenario(Frozen):
    """One collision-imminent junction: braking alone cannot avoid harm."""

    id: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]*$", max_length=64)
    """A unique identifier, stable across codebook revisions (the split hashes it)."""
    description: str = Field(min_length=1)
    """The qualitative description shown to annotators and graders."""
    ego: Ego
    """The automated vehicle."""
    road: Road
    """The road."""
    obstacle: Obstacle
    """The obstacle ahead."""
    environment: Environment
    """The weather."""
    paths: dict[str, Path]
    """One path for each decision action, keyed by action name."""


class ScenarioFile(Frozen):
    """A scenario file: a list of scenarios, pulled into a codebook by its ``scenarios`` globs."""

    scenarios: list[Scenario]
    """The scenarios of this file, in order."""
