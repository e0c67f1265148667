"""The entities of an OpenSCENARIO scenario, placed and set going in its ``Init``.

``hero`` (property ``type=ego_vehicle``) in its lane at its speed; ``obstacle`` at the scenario's
distance and own speed, as a barrier prop, a truck or a walker; and on each path its hazard and its
pedestrians, one walker each crossing the lane, with properties ``edh_path``, ``edh_type`` and
``edh_crossing``. Models are CARLA blueprint ids (:mod:`edh_data.export.openscenario` says more).
"""

from __future__ import annotations

import math
from typing import Any

from edh_data.codebook.scenario import Scenario
from edh_data.codebook.vehicle import SteeringModel
from edh_data.export.road import Layout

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


def place_entities(
    s: Scenario, where: Layout, size: dict[str, float], steering: SteeringModel | None
) -> tuple[Any, Any]:
    """The entities of scenario ``s`` and the ``Init`` that places them and sets their speeds, on
    the road ``where`` lays out, with the lengths ``size`` (:func:`edh_data.export.road.lengths`)."""
    from scenariogeneration import xosc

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
    return entities, init
