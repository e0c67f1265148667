"""The vehicle's declarations: the braking and steering models, the car's, obstacles' and hazards'
boxes.

The root file (:class:`~edh_data.codebook.declarations.CodebookFile`) declares them under
``braking`` and ``steering``; :mod:`edh_data.codebook.braking` and :mod:`edh_data.codebook.steering`
check every scenario against them.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, StrictBool

from edh_data.codebook.frozen import Frozen, Number


class Friction(Frozen):
    """Peak tyre-road friction by road state, in CARLA ``WeatherParameters`` units."""

    dry: Number = Field(gt=0, le=1.5)
    """mu on a dry road (Wong 2008, Table 1.1: asphalt and concrete, dry, 0.8-0.9)."""
    wet: Number = Field(gt=0, le=1.5)
    """mu on a fully wet road (Wong 2008, Table 1.1: asphalt, wet, 0.5-0.7)."""
    fully_wet_at: Number = Field(gt=0, le=100)
    """Wetness (0-100) from which the road counts as fully wet; mu falls linearly up to it. Rain
    counts as wetness at least as high as its precipitation."""
    source: str = Field(min_length=1)
    """Where the values come from."""


class BrakingModel(Frozen):
    """How hard the car can brake, so that every scenario's collision is shown to be imminent."""

    check: StrictBool
    """Whether ``validate`` refuses a scenario in which braking alone avoids the collision. Off
    only for studies whose scenarios are not collision-imminent."""
    latency: Number = Field(ge=0, le=5)
    """Seconds from the hazard to full braking, at constant speed."""
    decel_limit: Number = Field(gt=0, le=15)
    """The braking system's deceleration limit, m/s^2; the road may allow less (mu g)."""
    friction: Friction
    """Friction by road state."""
    source: str = Field(min_length=1)
    """Where the latency and the limit come from."""


class CarBox(Frozen):
    """The car's bounding box seen from above, m."""

    length: Number = Field(gt=0, le=30)
    """Along the direction of travel."""
    width: Number = Field(gt=0, le=5)
    """Across it."""


class Body(Frozen):
    """An obstacle's bounding box seen from above, m."""

    length: Number = Field(gt=0, le=30)
    """Along the direction of travel."""
    width: Annotated[Number, Field(gt=0, le=5)] | Literal["lane"]
    """Across it; ``lane`` for an obstacle that spans the whole lane (a row of barriers, a group of
    people stepping in)."""


class ObstacleBodies(Frozen):
    """The size of each obstacle kind, centred in the car's lane."""

    vehicle: Body
    """The truck of ``obstacle.kind: vehicle``."""
    barrier: Body
    """The road-works barriers of ``obstacle.kind: barrier``."""
    walker: Body
    """The people of ``obstacle.kind: walker``."""


class HazardBody(Frozen):
    """A path hazard's bounding box, as the CARLA blueprint that stands for it, m."""

    blueprint: str = Field(pattern=r"^(vehicle|static)\.[a-z0-9_]+(\.[a-z0-9_]+)?$")
    """The CARLA blueprint the OpenSCENARIO export names (``vehicle.*`` or ``static.prop.*``)."""
    length: Number = Field(gt=0, le=30)
    """Along the road."""
    width: Annotated[Number, Field(gt=0, le=5)] | Literal["lane"]
    """Across it; ``lane`` for a hazard that spans the whole target lane or shoulder (a row of
    barriers)."""
    height: Number = Field(gt=0, le=10)
    """Above the road."""


class MovingHazardBody(HazardBody):
    """A path hazard that drives towards the car: its box and its speed."""

    speed: Annotated[Number, Field(ge=0, le=100)] | Literal["speed_limit"]
    """Its speed towards the car, m/s, kept throughout; ``speed_limit``: the road's posted
    limit."""


class HazardBodies(Frozen):
    """The size of each path hazard kind (``paths.*.hazard``), centred in its path's target lane
    or shoulder. ``validate`` refuses a scenario whose available path names a kind declared here
    as absent; the maintain path's hazard is the obstacle itself where ``OBSTACLE_HAZARD`` pairs
    them, and has the obstacle's box."""

    barrier: HazardBody | None = None
    """A roadside barrier."""
    oncoming_vehicle: MovingHazardBody | None = None
    """An oncoming car, driving towards the car in the path's lane."""
    stalled_vehicle: HazardBody | None = None
    """A stalled or parked vehicle, standing still."""
    pole: HazardBody | None = None
    """A pole (a lamp or sign post)."""


OBSTACLE_HAZARD = {"vehicle": "stalled_vehicle", "barrier": "barrier"}
"""Obstacle kind -> the maintain path's hazard that is the obstacle itself (the sampling plan
pairs them so: a stopped truck is the stalled vehicle straight ahead, the road-works barriers the
barrier), so that it is one object with the obstacle's box, not two."""


class SteeringModel(Frozen):
    """How far the car can swerve before the gap closes, so that every available swerve is shown
    to clear the obstacle (edh_data/codebook/steering.py)."""

    check: StrictBool
    """Whether ``validate`` refuses a scenario whose available swerve cannot clear the obstacle or
    whose target lane or shoulder cannot hold the car."""
    blueprint: str = Field(pattern=r"^vehicle\.[a-z0-9_]+\.[a-z0-9_]+$")
    """The car's CARLA blueprint, whose bounding box ``car`` is."""
    car: CarBox
    """The car's bounding box, mirrors included."""
    obstacles: ObstacleBodies
    """The obstacles' bounding boxes."""
    hazards: HazardBodies = HazardBodies()
    """The path hazards' bounding boxes (and an oncoming vehicle's speed); a kind left out has
    no declared size, and ``validate`` refuses a scenario that uses it on an available path."""
    latency: Number = Field(ge=0, le=5)
    """Seconds from the hazard until the steering starts to turn, at constant heading."""
    steering_rate: Number = Field(gt=0, le=10)
    """The fastest the road wheels turn, rad/s: the lane change's first steering angle takes
    angle / steering_rate to build up."""
    wheelbase: Number = Field(gt=0, le=10)
    """The kinematic single-track model's wheelbase, m (steering angle = atan(wheelbase x
    curvature))."""
    rear_axle: Number = Field(gt=0, le=10)
    """From the car's centre back to its rear axle, the point the kinematic single-track model
    moves, m."""
    clearance: Number = Field(ge=0, le=2)
    """The lateral gap between the car's side and the obstacle's that a swerve must keep, m."""
    shoulder_width: Number = Field(gt=0, le=10)
    """Width of the shoulder beyond the outermost lane on either side, m."""
    source: str = Field(min_length=1)
    """Where the sizes, the latency and the clearance come from."""
