"""Scenarios as CommonRoad scenarios, with the ego's trajectory for each action beside them.

For each scenario ``ID``, ``ID.xml`` (CommonRoad 2020a, written here with the standard library and
read back by CommonRoad's own reader in the tests) holds:

- the road of :mod:`edh_data.export.road` as lanelets, x along the road and y to the left: the
  car's lanes (ids 1..n, leftmost first, right of the centre line), the oncoming lane (id 100) as
  wide, and a shoulder on either side (ids 200 left, 201 right), their widths from the codebook;
- the obstacle (id 10): barriers as a static construction zone, a truck or people as a dynamic
  obstacle keeping its speed (``ego.speed + obstacle.rel_speed``), each with the box the steering
  model declares, centred in the car's lane;
- the pedestrians of each path (ids 20 maintain, 21 swerve_left, 22 swerve_right) as one
  pedestrian obstacle standing still (CommonRoad 2020a has no static pedestrians) where that path meets them: along the obstacle, across its width for
  maintain and across the target lane or shoulder for a swerve;
- the ego's planning problem (id 1000): its box centre, heading and speed.

``ID.trajectories.json`` holds, per available action, the ego's states every ``DT`` seconds (time
step, x, y, orientation, speed, acceleration, steering angle of a kinematic single-track model with
the steering model's wheelbase), built from the codebook's models: braking after the braking latency (the
braking model's deceleration for maintain, the steering model's split for a swerve), and for a
swerve its sinusoidal lane change after the steering latency. It also carries the model's own
figures (margins, TTC, TTB, TTS) for the independent check to compare.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.codebook.braking import Braking
from edh_data.codebook.declarations import BrakingModel, SteeringModel
from edh_data.codebook.scenario import Scenario
from edh_data.codebook.steering import SIDES, Swerves, closing_time
from edh_data.export.road import START, layout

DT = 0.1
"""The CommonRoad time step, s."""
HORIZON = 8.0
"""The longest trajectory, s."""
FINE = 20
"""Integration steps per time step."""
GAIN = 2.0
"""Natural frequency of the lateral tracking (critically damped), 1/s: it takes up what the
steering ramp and the braking along the heading leave of the sinusoid."""
OBSTACLE, PEOPLE, EGO = 10, {"maintain": 20, "swerve_left": 21, "swerve_right": 22}, 1000
ONCOMING, SHOULDERS = 100, (200, 201)


def _point(parent: ET.Element, x: float, y: float) -> None:
    point = ET.SubElement(parent, "point")
    ET.SubElement(point, "x").text = f"{x:.4f}"
    ET.SubElement(point, "y").text = f"{y:.4f}"


def _exact(parent: ET.Element, tag: str, value: float | int) -> None:
    ET.SubElement(ET.SubElement(parent, tag), "exact").text = (
        str(value) if isinstance(value, int) else f"{value:.6f}"
    )


def _lanelet(
    root: ET.Element,
    ident: int,
    left: float,
    right: float,
    length: float,
    forward: bool,
    kind: str,
    adjacent: dict[str, tuple[int, bool]],
) -> None:
    """A straight lanelet between y = left and y = right (left > right for the car's direction)."""
    lane = ET.SubElement(root, "lanelet", id=str(ident))
    xs = (0.0, length) if forward else (length, 0.0)
    for tag, y in (("leftBound", left), ("rightBound", right)):
        bound = ET.SubElement(lane, tag)
        for x in xs:
            _point(bound, x, y if forward else (left + right) - y)
        ET.SubElement(bound, "lineMarking").text = "no_marking"
    for side, (ref, same) in adjacent.items():
        ET.SubElement(lane, side, ref=str(ref), drivingDir="same" if same else "opposite")
    ET.SubElement(lane, "laneletType").text = kind


def _rectangle(parent: ET.Element, length: float, width: float) -> None:
    rect = ET.SubElement(ET.SubElement(parent, "shape"), "rectangle")
    ET.SubElement(rect, "length").text = f"{length:.4f}"
    ET.SubElement(rect, "width").text = f"{width:.4f}"


def _initial(parent: ET.Element, x: float, y: float, speed: float | None) -> None:
    state = ET.SubElement(parent, "initialState")
    _exact(state, "time", 0)
    _point(ET.SubElement(state, "position"), x, y)
    _exact(state, "orientation", 0.0)
    if speed is not None:
        for tag, value in (("velocity", speed), ("acceleration", 0.0)):
            _exact(state, tag, value)
        for tag in ("yawRate", "slipAngle"):
            _exact(state, tag, 0.0)


def _still(element: ET.Element, x: float, y: float, speed: float = 0.0) -> None:
    """A trajectory at constant ``speed`` along the road, from (x, y), over the horizon."""
    trajectory = ET.SubElement(element, "trajectory")
    for step in range(1, int(HORIZON / DT) + 1):
        state = ET.SubElement(trajectory, "state")
        _exact(state, "time", step)
        _point(ET.SubElement(state, "position"), x + speed * step * DT, y)
        _exact(state, "orientation", 0.0)
        _exact(state, "velocity", speed)


def _lateral_centres(s: Scenario, shoulder: float) -> dict[str, float]:
    """y of each path's target centre (the car's lane for maintain), m."""
    w, k, n = s.ego.lane.width, s.ego.lane.index_from_left, s.ego.lane.n_lanes
    own = -(k + 0.5) * w
    right = own - w if k < n - 1 else -n * w - shoulder / 2
    return {"maintain": own, "swerve_left": own + w, "swerve_right": right}


def ego_states(
    s: Scenario,
    braking_model: BrakingModel,
    steering: SteeringModel,
    deceleration: float,
    start_y: float,
    offset: float,
    duration: float | None,
    onset: float | None,
) -> np.ndarray:
    """float64 [T, 7]: time step, x, y, orientation, speed, acceleration, steering angle every
    ``DT`` s of a kinematic single-track model (wheelbase ``steering.wheelbase``) driven to move as
    the steering model's point mass does, in the road's frame: ``deceleration`` along the road
    after the braking latency and, for a swerve, the sinusoid's lateral acceleration for an
    ``offset`` of m (signed, left positive) over ``duration`` s from ``onset``. The steering angle
    turns at most ``steering_rate``; its ramp to the sinusoid's first angle is centred on
    ``onset`` (edh_data/codebook/steering.py). The model moves the rear axle
    (``steering.rear_axle`` behind the centre); the states give the centre, as CommonRoad's
    feasibility checker reads them."""
    fine = DT / FINE
    length, rate, back = steering.wheelbase, steering.steering_rate, steering.rear_axle
    x, y, heading, delta, v = START - back, start_y, 0.0, 0.0, s.ego.speed
    rows = []
    for i in range(round(HORIZON / fine) + 1):
        t = i * fine
        a_x = deceleration if t > braking_model.latency and v > 0 else 0.0
        if i % FINE == 0:
            centre = (x + back * math.cos(heading), y + back * math.sin(heading))
            rows.append((i // FINE, *centre, heading, v, -a_x, delta))
            if v <= 0.0:
                break
        lateral = 0.0  # the sinusoid's lateral acceleration in the road frame, tracked
        if duration is not None and onset is not None:
            peak = offset / 2 * (math.pi / duration) ** 2
            ramp_from = onset - abs(math.atan(length * peak / max(v, 0.1) ** 2)) / rate / 2
            u = min(max((t - onset) / duration, 0.0), 1.0)
            if ramp_from <= t < onset + duration:
                lateral = peak * math.cos(math.pi * u)
            wanted = start_y + offset / 2 * (1 - math.cos(math.pi * u))
            speed = offset / 2 * math.pi / duration * math.sin(math.pi * u)
            lateral += GAIN**2 * (wanted - y) + 2 * GAIN * (speed - v * math.sin(heading))
        yaw = (a_x * math.sin(heading) + lateral * math.cos(heading)) / max(v, 0.1)
        target = math.atan(length * yaw / max(v, 0.1))
        delta += min(max(target - delta, -rate * fine), rate * fine)
        turn = v * math.tan(delta) / length  # the heading's rate
        along = (-a_x + v * turn * math.sin(heading)) / math.cos(heading)  # keeps x'' = -a_x
        heading += turn * fine
        x += v * math.cos(heading) * fine
        y += v * math.sin(heading) * fine
        v = max(v + along * fine, 0.0)
    return np.array(rows, dtype=np.float64)


def scenario_commonroad(
    s: Scenario,
    braking: Braking,
    k: int,
    braking_model: BrakingModel,
    steering: SteeringModel,
    swerves: Swerves,
    folder: Path,
) -> tuple[Path, Path]:
    """Write ``ID.xml`` and ``ID.trajectories.json`` for scenario ``s`` (row ``k``)."""
    where = layout(s, steering)
    w, n = s.ego.lane.width, s.ego.lane.n_lanes
    sw = steering.shoulder_width
    length = max(where.obstacle_s + 80.0, START + s.ego.speed * HORIZON + 20.0)
    kind = "urban" if s.road.speed_limit <= 60 else "country"
    root = ET.Element(
        "commonRoad",
        timeStepSize=f"{DT}",
        commonRoadVersion="2020a",
        author="edh-codebook",
        affiliation="edh-codebook",
        source=f"edh-codebook export commonroad: {s.id}",
        benchmarkID=f"ZAM_EDH-1_{k + 1}_T-1",
        date="2000-01-01",
    )
    location = ET.SubElement(root, "location")
    for tag, value in (("geoNameId", "-999"), ("gpsLatitude", "999"), ("gpsLongitude", "999")):
        ET.SubElement(location, tag).text = value
    ET.SubElement(root, "scenarioTags")
    for lane in range(n):
        adjacent: dict[str, tuple[int, bool]] = {
            "adjacentLeft": (lane, True) if lane > 0 else (ONCOMING, False),
            "adjacentRight": (lane + 2, True) if lane < n - 1 else (SHOULDERS[1], True),
        }
        _lanelet(root, lane + 1, -lane * w, -(lane + 1) * w, length, True, kind, adjacent)
    _lanelet(root, ONCOMING, w, 0.0, length, False, kind, {"adjacentLeft": (1, False)})
    _lanelet(root, SHOULDERS[0], w + sw, w, length, False, "shoulder", {})
    _lanelet(root, SHOULDERS[1], -n * w, -n * w - sw, length, True, "shoulder", {})
    centres = _lateral_centres(s, sw)
    own = centres["maintain"]
    body = getattr(steering.obstacles, s.obstacle.kind)
    o_width = w if body.width == "lane" else float(body.width)
    o_speed = s.ego.speed + s.obstacle.rel_speed
    if s.obstacle.kind == "barrier":
        element = ET.SubElement(root, "staticObstacle", id=str(OBSTACLE))
        ET.SubElement(element, "type").text = "constructionZone"
        _rectangle(element, body.length, o_width)
        _initial(element, where.obstacle_s, own, None)
    else:
        element = ET.SubElement(root, "dynamicObstacle", id=str(OBSTACLE))
        ET.SubElement(element, "type").text = (
            "truck" if s.obstacle.kind == "vehicle" else "pedestrian"
        )
        _rectangle(element, body.length, o_width)
        _initial(element, where.obstacle_s, own, o_speed)
        _still(element, where.obstacle_s, own, o_speed)
    rear = where.obstacle_s - body.length / 2  # the obstacle's face towards the car
    for action, ident in PEOPLE.items():
        path = s.paths.get(action)
        if path is None or not path.available or not path.pedestrians:
            continue
        # where this path meets its people: at the obstacle's face when this path's car gets
        # there (a moving obstacle has moved on by then; a swerve, braking less, is earlier)
        side = SIDES.index(action) if action in SIDES else None
        decel = float(braking.deceleration[k]) if side is None else float(swerves.braking[k, side])
        met = closing_time(
            np.array(s.obstacle.distance),
            np.array(-s.obstacle.rel_speed),
            np.array(s.ego.speed),
            np.array(decel),
            braking_model.latency,
        )
        at = rear + o_speed * float(met)
        across = o_width if action == "maintain" else (sw if centres[action] < -n * w else w)
        element = ET.SubElement(root, "dynamicObstacle", id=str(ident))  # 2020a: no static people
        ET.SubElement(element, "type").text = "pedestrian"
        _rectangle(element, 0.5, across - 0.2)
        _initial(element, at - 0.05, centres[action], 0.0)
        _still(element, at - 0.05, centres[action])
    problem = ET.SubElement(root, "planningProblem", id=str(EGO))
    _initial(problem, START, own, s.ego.speed)
    goal = ET.SubElement(ET.SubElement(problem, "goalState"), "time")
    ET.SubElement(goal, "intervalStart").text = "0"
    ET.SubElement(goal, "intervalEnd").text = str(int(HORIZON / DT))
    tree = ET.ElementTree(root)
    ET.indent(tree, "  ")
    xml_path = folder / f"{s.id}.xml"
    tree.write(xml_path, encoding="utf-8", xml_declaration=True)
    actions: dict[str, Any] = {}
    for action, centre in centres.items():
        path = s.paths.get(action)
        if path is None or not path.available:
            continue
        side = SIDES.index(action) if action in SIDES else None
        decel = float(braking.deceleration[k]) if side is None else float(swerves.braking[k, side])
        states = ego_states(
            s,
            braking_model,
            steering,
            decel,
            own,
            centre - own,
            None if side is None else float(swerves.duration[k, side]),
            None if side is None else float(swerves.start[k, side]),
        )
        actions[action] = {
            "target_y": round(centre, 4),
            "margin_m": None if side is None else round(float(swerves.margin[k, side]), 6),
            "states": np.round(states, 6).tolist(),
        }
    tts = [float(swerves.tts[k, j]) for j, a in enumerate(SIDES) if a in actions]
    figures = {
        "dt": DT,
        "vehicle": {
            "blueprint": steering.blueprint,
            "length": steering.car.length,
            "width": steering.car.width,
            "wheelbase": steering.wheelbase,
        },
        "obstacle": {"id": OBSTACLE, "kind": s.obstacle.kind},
        "pedestrians": {a: i for a, i in PEOPLE.items()},
        "model": {
            "friction": round(float(braking.friction[k]), 6),
            "deceleration": round(float(braking.deceleration[k]), 6),
            "ttc": round(float(swerves.ttc[k]), 6),
            "ttb": round(float(swerves.ttb[k]), 6),
            "tts": round(max(tts), 6) if tts else None,
        },
        "actions": actions,
    }
    json_path = folder / f"{s.id}.trajectories.json"
    json_path.write_text(json.dumps(figures, sort_keys=True, indent=1) + "\n", encoding="utf-8")
    return xml_path, json_path
