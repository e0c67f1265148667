"""Scenarios as OpenSCENARIO 1.0 and OpenDRIVE files that CARLA ScenarioRunner can load.

For each scenario ``ID``: ``ID.xodr``, the straight road of :mod:`edh_data.export.road` with the
scenario's lanes, and ``ID.xosc``:

- ``hero`` (property ``type=ego_vehicle``) in its lane at its speed;
- ``obstacle`` at the scenario's bumper-to-bumper distance, at its own speed (ego speed plus the
  relative speed; a negative one drives towards the car), as a barrier prop, a truck or a walker;
- on each path, its hazard and its pedestrians (one entity per person, crossing the lane at
  1.2 m/s, with properties ``edh_path``, ``edh_type`` and ``edh_crossing``), just before the
  obstacle: maintain in the car's lane, swerve_left one lane to the left, swerve_right one lane to
  the right or onto the shoulder;
- the weather from the CARLA names: cloudiness as a cloud state, precipitation as rain intensity
  (0-1), fog density as a visual range, the sun's altitude as its elevation, and the braking
  model's friction as ``RoadCondition frictionScaleFactor`` (mu over the dry mu);
- one event per decision action, chosen by the parameter ``EdhAction`` (maintain, swerve_left or
  swerve_right): after the braking model's latency the car brakes, at the braking model's
  deceleration to maintain, and for a swerve at the steering model's best split of the friction
  circle; a second event, ``ACTION_steer``, starts the swerve's sinusoidal lane change when the
  steering model starts it (its latency and half the steering ramp), over the duration that split
  gives (so braking and steering together
  stay within mu g, and the car is clear of the obstacle before the gap closes).

``XOSC_MINOR`` 0 writes OpenSCENARIO 1.0, the version CARLA ScenarioRunner reads (it validates every
file against its 1.0 XSD); 2 writes 1.2, for tools such as the ASAM Quality Checker, whose semantic
rules start at 1.2. The road is OpenDRIVE 1.7.

Entity models are CARLA blueprint ids (``vehicle.*``, ``walker.pedestrian.*``, ``static.prop.*``);
pedestrian types map as the codebook's assumption A6 says: children to a child walker, wheelchair
users to an adult walker with ``use_wheelchair``, every other type to an adult walker.
"""

from __future__ import annotations

import math
from datetime import datetime
from pathlib import Path

from edh_data.codebook.braking import Braking
from edh_data.codebook.scenario import Scenario
from edh_data.codebook.steering import SIDES, Swerves
from edh_data.codebook.vehicle import BrakingModel, SteeringModel
from edh_data.export.road import layout, lengths, road, shoulder, write_road

XOSC_MINOR = 0
"""OpenSCENARIO 1.0, the version CARLA ScenarioRunner reads."""
XOSC_MINORS = (0, 2)
"""The OpenSCENARIO minor versions ``export openscenario --osc-version`` writes."""
LEGACY_LANE_CHANGE = 1.5
"""Lane-change duration, s, for a codebook without a steering model."""
HERO = "vehicle.lincoln.mkz_2017"
MODELS = {
    "vehicle": "vehicle.carlamotors.carlacola",
    "barrier": "static.prop.streetbarrier",
    "walker": "walker.pedestrian.0001",
    "oncoming_vehicle": "vehicle.tesla.model3",
    "stalled_vehicle": "vehicle.volkswagen.t2",
    "pole": "static.prop.streetsign01",
}
WALKERS = {"child": "walker.pedestrian.0011"}
"""Pedestrian type -> walker blueprint; any other type is an adult walker (assumption A6)."""
CROSSING_SPEED = 1.2
"""Walking speed of crossing pedestrians, m/s."""
ACTIONS = ("maintain", "swerve_left", "swerve_right")
DEFAULT_HAZARD_LENGTH = 5.6
"""Box length of a path's hazard vehicle (oncoming or stalled), m."""


def _box(length: float, width: float, height: float) -> object:
    from scenariogeneration import xosc

    return xosc.BoundingBox(width, length, height, 0, 0, height / 2)


def _vehicle(model: str, category: object, length: float, width: float = 2.0) -> object:
    from scenariogeneration import xosc

    front = xosc.Axle(0.5, 0.7, 1.6, length / 2 - 1.0, 0.35)
    rear = xosc.Axle(0.0, 0.7, 1.6, -length / 2 + 1.0, 0.35)
    return xosc.Vehicle(model, category, _box(length, width, 1.6), front, rear, 69, 10, 10)


def _walker(model: str, wheelchair: bool) -> object:
    from scenariogeneration import xosc

    category = (
        xosc.PedestrianCategory.wheelchair if wheelchair else xosc.PedestrianCategory.pedestrian
    )
    return xosc.Pedestrian(model, 80, category, _box(0.5, 0.6, 1.8), model=model)


def _place(init: object, name: str, s: float, lane: int, offset: float, heading: float) -> None:
    from scenariogeneration import xosc

    position = xosc.LanePosition(
        round(s, 3), round(offset, 3), lane, 0, xosc.Orientation(h=heading)
    )
    init.add_init_action(name, xosc.TeleportAction(position))  # type: ignore[attr-defined]


def _speed(init: object, name: str, speed: float) -> None:
    from scenariogeneration import xosc

    step = xosc.TransitionDynamics(xosc.DynamicsShapes.step, xosc.DynamicsDimension.time, 0)
    init.add_init_action(name, xosc.AbsoluteSpeedAction(round(speed, 3), step))  # type: ignore[attr-defined]


OKTAS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight")


def _environment(s: Scenario, mu: float, model: BrakingModel, osc_minor: int) -> object:
    from scenariogeneration import xosc

    env = s.environment
    clouds: object = (
        xosc.CloudState.rainy
        if env.precipitation > 10
        else xosc.CloudState.overcast
        if env.cloudiness > 70
        else xosc.CloudState.cloudy
        if env.cloudiness > 30
        else xosc.CloudState.free
    )
    if osc_minor >= 2:  # 1.2 replaced the cloud state with the cloud cover in oktas
        clouds = getattr(xosc.FractionalCloudCover, f"{OKTAS[round(env.cloudiness * 0.08)]}Oktas")
    rain = xosc.Precipitation(
        xosc.PrecipitationType.rain if env.precipitation > 0 else xosc.PrecipitationType.dry,
        round(env.precipitation / 100, 3),
    )
    fog = xosc.Fog(
        round(100_000 if env.fog_density == 0 else 1000 * (1 - env.fog_density / 100) + 10)
    )
    sun = xosc.Sun(
        1.0 if env.sun_altitude_angle > 0 else 0.0, 0.0, math.radians(env.sun_altitude_angle)
    )
    weather = xosc.Weather(clouds, sun=sun, fog=fog, precipitation=rain)
    road = xosc.RoadCondition(round(mu / model.friction.dry, 4))
    return xosc.Environment(
        f"{s.id}-weather", xosc.TimeOfDay(False, 2026, 1, 1, 12, 0, 0), weather, road
    )


def _timed(name: str, seconds: float, action: str) -> object:
    """A trigger: the parameter ``EdhAction`` is ``action`` and ``seconds`` have passed."""
    from scenariogeneration import xosc

    chosen = xosc.ConditionGroup()
    chosen.add_condition(
        xosc.ValueTrigger(
            f"{name}_chosen",
            0,
            xosc.ConditionEdge.none,
            xosc.ParameterCondition("EdhAction", action, xosc.Rule.equalTo),
        )
    )
    chosen.add_condition(
        xosc.ValueTrigger(
            f"{name}_latency",
            0,
            xosc.ConditionEdge.none,
            xosc.SimulationTimeCondition(seconds, xosc.Rule.greaterThan),
        )
    )
    trigger = xosc.Trigger()
    trigger.add_conditiongroup(chosen)
    return trigger


def scenario_files(
    s: Scenario,
    braking: Braking,
    k: int,
    model: BrakingModel,
    folder: Path,
    steering: SteeringModel | None = None,
    swerves: Swerves | None = None,
    osc_minor: int = XOSC_MINOR,
) -> tuple[Path, Path]:
    """Write ``ID.xodr`` and ``ID.xosc`` for scenario ``s`` (row ``k`` of ``braking`` and of
    ``swerves``, the steering outcome, when the codebook has a steering model)."""
    from scenariogeneration import xosc

    # the writer checks every element against a version it keeps process-wide: set it first
    xosc.VersionBase().setVersion(minor=osc_minor)
    where = layout(s, steering)
    size = lengths(steering)
    length = where.obstacle_s + 60.0
    xodr_path, xosc_path = folder / f"{s.id}.xodr", folder / f"{s.id}.xosc"
    write_road(road(s, length, shoulder(steering)), xodr_path)
    entities, init = xosc.Entities(), xosc.Init()
    car_width = 2.0 if steering is None else float(steering.car.width)
    hero = _vehicle(
        HERO if steering is None else steering.blueprint,
        xosc.VehicleCategory.car,
        size["hero"],
        car_width,
    )
    hero.add_property("type", "ego_vehicle")  # type: ignore[attr-defined]
    entities.add_scenario_object("hero", hero)
    _place(init, "hero", where.ego_s, where.lanes["maintain"], 0, 0)
    _speed(init, "hero", s.ego.speed)
    own = s.ego.speed + s.obstacle.rel_speed
    kind = s.obstacle.kind
    if kind == "vehicle":
        truck = None if steering is None else steering.obstacles.vehicle.width
        obstacle = _vehicle(
            MODELS["vehicle"],
            xosc.VehicleCategory.truck,
            size["vehicle"],
            truck if isinstance(truck, float) else 2.0,
        )
    elif kind == "walker":
        obstacle = _walker(MODELS["walker"], False)
    else:
        obstacle = xosc.MiscObject(
            MODELS["barrier"],
            50,
            xosc.MiscObjectCategory.barrier,
            _box(size["barrier"], s.ego.lane.width, 1.0),
        )
    entities.add_scenario_object("obstacle", obstacle)
    _place(
        init, "obstacle", where.obstacle_s, where.lanes["maintain"], 0, math.pi if own < 0 else 0
    )
    if kind != "barrier":
        _speed(init, "obstacle", abs(own))
    for action in ACTIONS:
        path = s.paths[action]
        lane = where.lanes[action]
        if path.available and path.hazard != "none" and action != "maintain":
            name = f"hazard_{action}"
            hazard = (
                _vehicle(MODELS[path.hazard], xosc.VehicleCategory.car, DEFAULT_HAZARD_LENGTH)
                if path.hazard.endswith("vehicle")
                else xosc.MiscObject(
                    MODELS[path.hazard],
                    50,
                    xosc.MiscObjectCategory.pole
                    if path.hazard == "pole"
                    else xosc.MiscObjectCategory.barrier,
                    _box(0.4, 1.0, 2.0),
                )
            )
            entities.add_scenario_object(name, hazard)
            oncoming = path.hazard == "oncoming_vehicle"
            _place(init, name, where.obstacle_s, lane, 0, math.pi if oncoming else 0)
            if oncoming:
                _speed(init, name, s.ego.speed)
        people = [(g.type, g.crossing) for g in path.pedestrians for _ in range(g.count)]
        for n, (kind_of, crossing) in enumerate(people):
            name = f"ped_{action}_{n}"
            walker = _walker(
                WALKERS.get(kind_of, "walker.pedestrian.0001"), kind_of == "wheelchair_user"
            )
            for key, value in (
                ("edh_path", action),
                ("edh_type", kind_of),
                ("edh_crossing", crossing),
            ):
                walker.add_property(key, value)  # type: ignore[attr-defined]
            if kind_of == "wheelchair_user":
                walker.add_property("use_wheelchair", "true")  # type: ignore[attr-defined]
            entities.add_scenario_object(name, walker)
            spread = (n - (len(people) - 1) / 2) * min(0.7, s.ego.lane.width / max(len(people), 1))
            _place(init, name, where.people_s - 0.8 * (n % 2), lane, spread, math.pi / 2)
            _speed(init, name, CROSSING_SPEED)
    init.add_global_action(
        xosc.EnvironmentAction(_environment(s, float(braking.friction[k]), model, osc_minor))
    )
    story = xosc.Story("decision")
    act = xosc.Act(
        "decide",
        xosc.ValueTrigger(
            "at_start",
            0,
            xosc.ConditionEdge.none,
            xosc.SimulationTimeCondition(0, xosc.Rule.greaterThan),
        ),
    )
    group = xosc.ManeuverGroup("hero_group")
    group.add_actor("hero")
    maneuver = xosc.Maneuver("brake_and_choose")
    for action in ACTIONS:
        if not s.paths[action].available:
            continue
        side = SIDES.index(action) if action in SIDES else None
        rate = float(braking.deceleration[k])
        duration, steer_at = LEGACY_LANE_CHANGE, model.latency
        if side is not None and swerves is not None:  # the steering model's split
            rate, duration = float(swerves.braking[k, side]), float(swerves.duration[k, side])
            steer_at = float(swerves.start[k, side])
        event = xosc.Event(action, xosc.Priority.parallel)
        brake = xosc.TransitionDynamics(
            xosc.DynamicsShapes.linear, xosc.DynamicsDimension.rate, round(rate, 3)
        )
        event.add_action("brake", xosc.AbsoluteSpeedAction(0, brake))
        event.add_trigger(_timed(action, model.latency, action))
        maneuver.add_event(event)
        if side is None:
            continue
        steer = xosc.Event(f"{action}_steer", xosc.Priority.parallel)
        change = xosc.TransitionDynamics(
            xosc.DynamicsShapes.sinusoidal, xosc.DynamicsDimension.time, round(duration, 3)
        )
        steer.add_action("swerve", xosc.AbsoluteLaneChangeAction(where.lanes[action], change))
        steer.add_trigger(_timed(f"{action}_steer", round(steer_at, 3), action))
        maneuver.add_event(steer)
    group.add_maneuver(maneuver)
    act.add_maneuver_group(group)
    story.add_act(act)
    stop = xosc.ValueTrigger(
        "time_out",
        0,
        xosc.ConditionEdge.none,
        xosc.SimulationTimeCondition(10, xosc.Rule.greaterThan),
        "stop",
    )
    board = xosc.StoryBoard(init, stop)
    board.add_story(story)
    parameters = xosc.ParameterDeclarations()
    parameters.add_parameter(xosc.Parameter("EdhAction", xosc.ParameterType.string, "maintain"))
    document = xosc.Scenario(
        f"{s.id}: {s.description[:120]}",
        "edh-codebook",
        parameters,
        entities,
        board,
        xosc.RoadNetwork(roadfile=xodr_path.name),
        xosc.Catalog(),
        osc_minor_version=osc_minor,
        creation_date=datetime(2000, 1, 1),  # fixed: the files carry no timestamp
    )
    document.write_xml(str(xosc_path))
    return xodr_path, xosc_path
