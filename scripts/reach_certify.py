"""A reachability certificate per exported scenario: CommonRoad-Reach on the CommonRoad export.

Run with the field tools' interpreter (``.venv-field/bin/python``), as ``edh-codebook certify``
does, on a folder that ``edh-codebook export commonroad`` wrote and the plan it writes beside it:

    .venv-field/bin/python scripts/reach_certify.py EXPORT_DIR PLAN.json [--shard K/N] [--cache DIR]

PLAN.json: ``{"grid": m, "scenarios": {ID: {"accel": m/s^2, "latency": s, "horizon": s}}}``, and
optionally ``"escape": false`` to skip the escape search (``generate``'s gate needs only
``forced``; a scenario whose set does not empty is then ``unproven``). Each scenario is first
put to a cheaper test that can only rule ``forced`` out: if one of the escape search's
manoeuvres keeps the car's inscribed circle off every obstacle and the road's edge at every
step, that trajectory lies in Reach's set (its accelerations within the box, its speeds within
the bounds), so the set cannot empty. Reach is then not run (``circle_free`` names the
manoeuvre; ``slices`` holds one empty step), and the escape search alone says ``escape`` or
``unproven``. ``"circle_check": false`` skips that test: Reach on every scenario, its set
kept for each. For each
scenario it computes the ego's reachable set with CommonRoad-Reach's public API (polytopic
propagation, C++ backend, curvilinear frame along the car's lane) with:

- the exported car's box, under-approximated by its inscribed circle (Reach's inflation mode 1),
  so a state Reach removes collides for every heading of the real box. Reach drops a cell that
  still meets an obstacle once its diagonal is below ``radius_terminal_split`` (0.7 m by
  default), free points and all, so the circle Reach is given is ``SPLIT`` smaller than the
  inscribed one and the split stops at ``SPLIT`` (0.1 m): every point of a dropped cell then lies
  within the inscribed radius of an obstacle (Reach's inflated obstacles lie within the exact
  Minkowski sum: Boost's round buffer puts its vertices on the circle);
- every obstacle in the file (people, vehicles, barriers, blocked sides) as a harm, and the road
  boundary; a dynamic obstacle keeps its last speed after its exported trajectory ends;
- accelerations in [-accel, accel] along and across the road (the friction circle's bounding box)
  and Reach's ``a_max`` 0.1% above ``accel``: with an axis bound equal to ``a_max`` Reach 2025.2
  propagates the braking bound as if it were about 11.5 m/s^2 (found here: 1.0 m short of exact
  braking after 0.6 s), and a larger ``a_max`` only widens the over-approximation;
- the latency as a delay: the car keeps its speed for the latency's whole steps, then the
  reachable set starts (a shorter delay only widens the set, as keeping the speed is one of its
  trajectories);
- Reach's Python backend (its polytopic propagation, ``mode_computation`` 1): its set follows
  exact braking at ``accel`` (edh-001: its slowest centre 0.03 m behind at 2.0 s), where the
  C++ backend's (mode 2) trails it by 11.5 m at 2.0 s and stops 35 m short (measured
  2026-12-18, docs/physics.md), so that sets holding only such states never emptied;
- the computation stops, the set not empty, once a cell of it lies wholly past every object's
  farthest reach over the horizon (its nearest centre beyond each obstacle's farthest point,
  at any step, by more than the inscribed circle; the blocked sides along the road count as
  its edge): the car's speed along the road is never negative (``v_lon_min`` 0), so that cell
  meets no object later. Such a scenario is not ``forced`` (one whose set would still empty
  at the road's edge alone is called not forced too: conservative, never a false proof).

Verdicts: ``forced`` when the collision-free reachable set is empty at a step within the horizon
(Reach over-approximates, so every trajectory meets an obstacle or leaves the road); otherwise
``escape`` when a candidate manoeuvre (braking at a share of ``accel`` while changing lane by a
cycloid whose lateral acceleration takes the rest of the friction circle) meets no obstacle and
stays on the road under CommonRoad's collision checker with the full box, and is feasible for
the kinematic single-track model (vehicle parameter set 2, commonroad_dc's feasibility checker);
``unproven`` when neither. It prints one JSON object per scenario (a list), with the reachable
set's position rectangles per step (``slices``, Cartesian x0, x1, y0, y1). Bad input (an
argument, a file, a plan value, a scenario whose obstacles overlap the car at the start): one
``error: FILE:LINE: ...; expected ...`` line each and exit 2, before any computation.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import math
import os
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from commonroad_check import BadInput, _bounded, emit, parse_shard, read_scenario

GRID = (0.05, 1.0)
"""Reach's grid sizes accepted (m): its second, finer grid is 0.05 m, and above 1 m a cell is
wider than the gap between a person and the road's edge."""
SPLIT = 0.1
"""Reach's ``radius_terminal_split`` (m), and how much smaller than the inscribed circle the
circle it inflates obstacles by is."""
HORIZON = (0.0, 30.0)
"""Horizons accepted (s): above 0 and at most 30."""
BRAKE_SHARES = (1.0, 0.9, 0.75, 0.5, 0.25, 0.0)
"""The escape candidates' braking, as shares of ``accel``."""
OFFSET_STEP = 0.25
"""The escape candidates' lateral targets, every this many metres across the road."""
FEASIBILITY_TRIES = 8
"""Collision-free candidates put to the feasibility checker (about 1 s each) before giving up."""


def read_plan(path: Path, ids: list[str]) -> dict[str, Any]:
    """The plan, every value within its bounds, or BadInput."""
    expected = "the plan edh-codebook certify writes"
    try:
        plan = json.loads(_bounded(path, expected).decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise BadInput(f"error: {path}:1: not JSON ({type(exc).__name__}); {expected}") from None
    if not isinstance(plan, dict) or not isinstance(plan.get("scenarios"), dict):
        raise BadInput(f"error: {path}:1: no scenarios; expected {expected}")
    for key in ("escape", "circle_check"):
        if not isinstance(plan.get(key, True), bool):
            raise BadInput(f"error: {path}:1: {key} {plan[key]!r}; expected true or false")
    grid = plan.get("grid")
    if not isinstance(grid, int | float) or not GRID[0] <= grid <= GRID[1]:
        raise BadInput(
            f"error: {path}:1: grid {grid!r}; expected Reach's grid size, {GRID[0]} to {GRID[1]} m"
        )
    for sid in ids:
        entry = plan["scenarios"].get(sid)
        if not isinstance(entry, dict):
            raise BadInput(f"error: {path}:1: no entry for {sid}; expected one per scenario")
        for key, (low, high) in {
            "accel": (0.5, 20.0),
            "latency": (0.0, 2.0),
            "horizon": HORIZON,
        }.items():
            v = entry.get(key)
            ok = isinstance(v, int | float) and math.isfinite(v) and low < v <= high
            if key == "latency":
                ok = isinstance(v, int | float) and math.isfinite(v) and low <= v <= high
            if not ok:
                raise BadInput(
                    f"error: {path}:1: {sid}: {key} {v!r}; expected a number in ({low}, {high}]"
                )
    return plan


def _ks(states: list[tuple[float, ...]]) -> list[Any]:
    """KSStates of (step, x, y, heading, speed) rows (the steering angle, unknown, 0)."""
    from commonroad.scenario.state import KSState

    return [
        KSState(
            time_step=int(t),
            position=np.array([x, y]),
            orientation=h,
            velocity=v,
            steering_angle=0.0,
        )
        for t, x, y, h, v in states
    ]


def _ego_obstacle(box: tuple[float, float], states: list[tuple[float, ...]], ident: int) -> Any:
    """A DynamicObstacle with the car's box along ``states`` (step, x, y, heading, speed)."""
    from commonroad.geometry.shape import Rectangle
    from commonroad.prediction.prediction import TrajectoryPrediction
    from commonroad.scenario.obstacle import DynamicObstacle, ObstacleType
    from commonroad.scenario.state import InitialState
    from commonroad.scenario.trajectory import Trajectory

    shape = Rectangle(*box)
    t0, x0, y0, h0, v0 = states[0]
    initial = InitialState(
        time_step=int(t0),
        position=np.array([x0, y0]),
        orientation=h0,
        velocity=v0,
        acceleration=0.0,
        yaw_rate=0.0,
        slip_angle=0.0,
    )
    ks = _ks(states[1:])
    prediction = TrajectoryPrediction(Trajectory(int(t0) + 1, ks), shape) if ks else None
    return DynamicObstacle(ident, ObstacleType.CAR, shape, initial, prediction)


def _overlaps_at_start(scenario: Any, planning: Any, box: tuple[float, float]) -> list[int]:
    """The ids of the obstacles the car's box meets at time 0."""
    import commonroad_dc.pycrcc as pycrcc
    from commonroad_dc.collision.collision_detection.pycrcc_collision_dispatch import (
        create_collision_object,
    )

    s = planning.initial_state
    x, y = (float(c) for c in s.position)
    ego = pycrcc.RectOBB(box[0] / 2, box[1] / 2, float(s.orientation), x, y)
    out = []
    for obstacle in scenario.obstacles:
        occupancy = obstacle.occupancy_at_time(0)
        if occupancy is not None and ego.collide(create_collision_object(occupancy.shape)):
            out.append(obstacle.obstacle_id)
    return out


def _extend(scenario: Any, last_step: int) -> None:
    """Every dynamic obstacle keeps its last speed until ``last_step``."""
    from commonroad.scenario.state import KSState

    for obstacle in scenario.dynamic_obstacles:
        trajectory = obstacle.prediction.trajectory
        states = trajectory.state_list
        last = states[-1] if states else obstacle.initial_state
        v = float(getattr(last, "velocity", 0.0) or 0.0)
        h = float(last.orientation)
        dt = scenario.dt
        for step in range(int(last.time_step) + 1, last_step + 1):
            k = step - int(last.time_step)
            position = np.asarray(last.position) + v * k * dt * np.array([math.cos(h), math.sin(h)])
            states.append(KSState(time_step=step, position=position, orientation=h, velocity=v))
        obstacle.prediction = type(obstacle.prediction)(
            type(trajectory)(trajectory.initial_time_step, states), obstacle.obstacle_shape
        )


def _reach(
    scenario: Any, planning: Any, box: tuple[float, float], entry: dict[str, float], grid: float
) -> tuple[Any, int, int, float, int | None, int]:
    """Reach's interface computed step by step: (interface, first step, last step computed,
    the lateral speed bound, the step at which a cell passed every object or None, the
    horizon's last step); the computation stops at the first empty step, or at that cell."""
    from commonroad_reach.data_structure.configuration import Configuration
    from commonroad_reach.data_structure.configuration_builder import ConfigurationBuilder
    from commonroad_reach.data_structure.reach.reach_interface import ReachableSetInterface
    from omegaconf import OmegaConf

    dt = scenario.dt
    accel, v0 = float(entry["accel"]), float(planning.initial_state.velocity)
    steps = max(
        1, math.ceil((entry["horizon"] - planning.initial_state.time_step * dt) / dt - 1e-9)
    )
    v_lat = _lateral_bound(scenario, box, accel, v0)
    overrides = OmegaConf.create(
        {
            "general": {"name_scenario": str(scenario.scenario_id)},
            "vehicle": {
                "ego": {
                    "length": box[0],
                    "width": min(box) - 2.0 * SPLIT,  # Reach inflates by half the smaller side
                    "a_lon_min": -accel,
                    "a_lon_max": accel,
                    "a_lat_min": -accel,
                    "a_lat_max": accel,
                    "a_max": accel * 1.001,
                    "v_lon_min": 0.0,
                    "v_lon_max": v0 + accel * entry["horizon"],
                    "v_lat_min": -v_lat,
                    "v_lat_max": v_lat,
                    "v_max": v0 + accel * entry["horizon"],
                }
            },
            "planning": {"dt": dt, "steps_computation": steps, "coordinate_system": "CVLN"},
            "reachable_set": {
                "mode_computation": 1,
                "mode_inflation": 1,
                "size_grid": grid,
                "radius_terminal_split": SPLIT,
                "num_threads": 1,
                "prune_nodes_not_reaching_final_step": False,
            },
            "debug": {"save_plots": 0, "save_config": 0, "verbose_info": 0, "verbose_debug": 0},
        }
    )
    builder = ConfigurationBuilder(path_root=str(Path.cwd()))
    config = Configuration(OmegaConf.merge(builder.config_default, overrides))
    config.update(scenario=scenario, planning_problem=planning)
    reach = ReachableSetInterface(config)
    first = reach.step_start
    last = first
    clear = _clear_x(scenario, first + steps) + min(box) / 2
    cartesian = _frame(reach)
    passed = None
    for step in range(first + 1, first + steps + 1):
        try:
            reach.compute_reachable_sets(step_start=step, step_end=step, verbose=False)
        except Exception as exc:
            if "ProjectionDomain" not in type(exc).__name__:
                raise
            break  # the set reaches the end of the exported road: past every object
        last = step
        nodes = reach.reachable_set_at_step(step)
        if not nodes:
            break
        if any(
            min(cartesian(n.p_lon_min, n.p_lat_min)[0], cartesian(n.p_lon_min, n.p_lat_max)[0])
            > clear
            for n in nodes
        ):
            passed = step
            break  # a cell past every object's farthest reach: the set cannot empty
    return reach, first, last, v_lat, passed, first + steps


def _lateral_bound(scenario: Any, box: tuple[float, float], accel: float, v0: float) -> float:
    """Reach's lateral speed bound (m/s): what accelerating across the road's whole span at
    ``accel`` reaches, at most the start speed."""
    ys = [
        y
        for lanelet in scenario.lanelet_network.lanelets
        for y in (*lanelet.left_vertices[:, 1], *lanelet.right_vertices[:, 1])
    ]
    span = float(max(ys) - min(ys)) - box[1]
    return min(v0, math.sqrt(2.0 * accel * max(span, 0.1)))


def _clear_x(scenario: Any, last_step: int) -> float:
    """The farthest x any obstacle's occupancy reaches from step 0 to ``last_step``, m; the
    blocked sides (road-boundary obstacles along the road) count as the road's edge does, not
    as objects to pass."""
    from commonroad.scenario.obstacle import ObstacleType

    far = -math.inf
    for obstacle in scenario.obstacles:
        if obstacle.obstacle_type == ObstacleType.ROAD_BOUNDARY:
            continue
        for step in range(last_step + 1):
            occupancy = obstacle.occupancy_at_time(step)
            if occupancy is not None:
                far = max(far, float(occupancy.shape.shapely_object.bounds[2]))
    return far


def _frame(reach: Any) -> Any:
    """The map from Reach's curvilinear (p_lon, p_lat) to Cartesian (x, y).

    The exported road is straight, so the curvilinear frame is the Cartesian one moved and
    turned: mapped through two points of the reference path, so that a cell past the path's
    end (where the frame's own projection refuses) maps too."""
    clcs = reach.config.planning.CLCS
    path = np.asarray(clcs.reference_path())
    (s1, _), (s2, _) = (clcs.convert_to_curvilinear_coords(*path[k]) for k in (1, -2))
    a, b = (np.asarray(clcs.convert_to_cartesian_coords(p, 0.0)) for p in (s1, s2))
    along = (b - a) / float(np.linalg.norm(b - a))
    left = np.array([-along[1], along[0]])

    def cartesian(p_lon: float, p_lat: float) -> np.ndarray:
        return np.asarray(a + (p_lon - s1) * along + p_lat * left)

    return cartesian


def _slices(reach: Any, first: int, last: int, dt: float) -> list[list[Any]]:
    """[[t, [[x0, x1, y0, y1], ...]], ...]: the reachable set's position rectangles per step
    (Cartesian, through :func:`_frame`)."""
    cartesian = _frame(reach)
    out = []
    for step in range(first, last + 1):
        rects = []
        for node in reach.reachable_set_at_step(step):
            c = cartesian(node.p_lon_min, node.p_lat_min)
            d = cartesian(node.p_lon_max, node.p_lat_max)
            rects.append(
                [
                    round(float(min(c[0], d[0])), 3),
                    round(float(max(c[0], d[0])), 3),
                    round(float(min(c[1], d[1])), 3),
                    round(float(max(c[1], d[1])), 3),
                ]
            )
        out.append([round(step * dt, 3), rects])
    return out


def _candidate(
    x0: float,
    y0: float,
    v0: float,
    step0: int,
    steps: int,
    dt: float,
    accel: float,
    share: float,
    offset: float,
) -> list[tuple[float, ...]]:
    """(step, x, y, heading, speed) of braking at ``share`` * accel while moving ``offset``
    across by a cycloid whose peak lateral acceleration is the friction circle's rest."""
    a_x = share * accel
    a_y = accel * math.sqrt(max(0.0, 1.0 - share * share))
    duration = math.sqrt(2.0 * math.pi * abs(offset) / a_y) if offset and a_y > 0 else 0.0
    if offset and a_y <= 0:
        return []
    out = []
    for k in range(steps + 1):
        t = k * dt
        stop = v0 / a_x if a_x > 0 else math.inf
        tt = min(t, stop)
        vx = v0 - a_x * tt
        x = x0 + v0 * tt - 0.5 * a_x * tt * tt
        if duration and t < duration:
            u = t / duration
            y = y0 + offset * (u - math.sin(2 * math.pi * u) / (2 * math.pi))
            vy = offset / duration * (1 - math.cos(2 * math.pi * u))
        else:
            y, vy = y0 + offset, 0.0
        if vx <= 1e-6 and abs(vy) > 1e-6:
            return []  # moving sideways at a standstill: no car does that
        out.append((step0 + k, x, y, math.atan2(vy, max(vx, 1e-9)), math.hypot(vx, vy)))
    return out


def _manoeuvres(
    scenario: Any, planning: Any, entry: dict[str, float], half_width: float, last: int
) -> tuple[Any, Iterator[tuple[float, float, list[tuple[float, ...]]]]]:
    """The collision checker of every obstacle and the road's edge, and the escape search's
    manoeuvres to step ``last`` as (brake share, lateral offset, states): every share, and
    for each every offset (m across from the start, nearest first) that keeps ``half_width``
    on the road."""
    from commonroad_dc.boundary import boundary
    from commonroad_dc.collision.collision_detection.pycrcc_collision_dispatch import (
        create_collision_checker,
        create_collision_object,
    )

    checker = create_collision_checker(scenario)
    road, _ = boundary.create_road_boundary_obstacle(scenario, method="obb_rectangles")
    checker.add_collision_object(create_collision_object(road))
    s = planning.initial_state
    x0, y0 = (float(c) for c in s.position)
    v0, step0, dt = float(s.velocity), int(s.time_step), scenario.dt
    ys = [
        y
        for lanelet in scenario.lanelet_network.lanelets
        for y in (*lanelet.left_vertices[:, 1], *lanelet.right_vertices[:, 1])
    ]
    low, high = min(ys) + half_width - y0, max(ys) - half_width - y0
    ks = np.arange(math.ceil(low / OFFSET_STEP), math.floor(high / OFFSET_STEP) + 1)
    offsets = sorted((float(k) * OFFSET_STEP for k in ks), key=abs)

    def each() -> Iterator[tuple[float, float, list[tuple[float, ...]]]]:
        for share in BRAKE_SHARES:
            for offset in offsets:
                states = _candidate(
                    x0, y0, v0, step0, last - step0, dt, entry["accel"], share, offset
                )
                if states:
                    yield share, offset, states

    return checker, each()


def _escape(
    scenario: Any, planning: Any, box: tuple[float, float], entry: dict[str, float], last: int
) -> dict[str, Any] | None:
    """The first candidate manoeuvre that meets no obstacle, stays on the road and is feasible
    for the kinematic single-track model, as its end state; None when none is."""
    from commonroad.common.solution import VehicleType
    from commonroad.scenario.trajectory import Trajectory
    from commonroad_dc.collision.collision_detection.pycrcc_collision_dispatch import (
        create_collision_object,
    )
    from commonroad_dc.feasibility.feasibility_checker import trajectory_feasibility
    from commonroad_dc.feasibility.vehicle_dynamics import VehicleDynamics

    checker, manoeuvres = _manoeuvres(scenario, planning, entry, box[1] / 2, last)
    step0, dt = int(planning.initial_state.time_step), scenario.dt
    dynamics = VehicleDynamics.KS(VehicleType.BMW_320i)
    tries = FEASIBILITY_TRIES
    for share, offset, states in manoeuvres:
        ego = create_collision_object(_ego_obstacle(box, states, 5001))
        if checker.collide(ego):
            continue
        if tries == 0:
            return None
        tries -= 1
        feasible, _ = trajectory_feasibility(Trajectory(step0, _ks(states)), dynamics, dt)
        if not feasible:
            continue
        t, x, y, h, v = states[-1]
        return {
            "brake_share": share,
            "offset_m": round(float(offset), 3),
            "t_s": round(t * dt, 3),
            "x_m": round(x, 3),
            "y_m": round(y, 3),
            "heading_rad": round(h, 4),
            "speed": round(v, 3),
        }
    return None


def _circle_free(
    scenario: Any, planning: Any, box: tuple[float, float], entry: dict[str, float], end: int
) -> dict[str, float] | None:
    """The first escape-search manoeuvre whose inscribed circle meets no obstacle and stays off
    the road's edge at every step to ``end``, within Reach's speed bounds (so it is one of
    the trajectories in Reach's set): (brake share, offset); None when every one meets
    something."""
    import commonroad_dc.pycrcc as pycrcc

    radius = min(box) / 2
    checker, manoeuvres = _manoeuvres(scenario, planning, entry, radius, end)
    v0, dt = float(planning.initial_state.velocity), scenario.dt
    v_lat = _lateral_bound(scenario, box, entry["accel"], v0)
    for share, offset, states in manoeuvres:
        speeds = np.diff(np.array([st[2] for st in states])) / dt
        if speeds.size and float(np.abs(speeds).max()) > v_lat:
            continue  # beyond Reach's lateral speed bound: maybe not in its set
        circles = pycrcc.TimeVariantCollisionObject(int(states[0][0]))
        for _, x, y, _, _ in states:
            circles.append_obstacle(pycrcc.Circle(radius, x, y))
        if not checker.collide(circles):
            return {"brake_share": share, "offset_m": round(float(offset), 3)}
    return None


def certify(
    xml: Path,
    entry: dict[str, float],
    grid: float,
    box: tuple[float, float],
    search: bool = True,
    circle_check: bool = True,
) -> dict[str, Any]:
    """One scenario's certificate."""
    from commonroad.common.file_reader import CommonRoadFileReader

    start = time.perf_counter()
    scenario, problems = CommonRoadFileReader(str(xml)).open()
    planning = next(iter(problems.planning_problem_dict.values()))
    dt = scenario.dt
    delay = math.floor(entry["latency"] / dt + 1e-9)
    s = planning.initial_state
    start_xy = [round(float(c), 4) for c in s.position]
    s.position = np.asarray(s.position) + float(s.velocity) * delay * dt * np.array(
        [math.cos(s.orientation), math.sin(s.orientation)]
    )
    s.time_step = delay
    _extend(scenario, delay + math.ceil(entry["horizon"] / dt) + 1)
    end = delay + max(1, math.ceil((entry["horizon"] - delay * dt) / dt - 1e-9))
    free = _circle_free(scenario, planning, box, entry, end) if circle_check else None
    if free is not None:  # never forced: Reach is not run, and no set is kept
        escape = _escape(scenario, planning, box, entry, end) if search else None
        return {
            "id": xml.stem,
            "verdict": "escape" if escape else "unproven",
            "empty_at_s": None,
            "passed_at_s": None,
            "circle_free": free,
            "horizon_s": entry["horizon"],
            "latency_s": round(delay * dt, 3),
            "accel": entry["accel"],
            "v_lat_max": 0.0,
            "grid_m": grid,
            "nodes_last": 0,
            "start": start_xy,
            "escape": escape,
            "seconds": round(time.perf_counter() - start, 3),
            "slices": [[round(delay * dt, 3), []]],
        }
    reach, first, last, v_lat, passed, horizon = _reach(scenario, planning, box, entry, grid)
    empty = not reach.reachable_set_at_step(last)
    slices = _slices(reach, first, last, dt)
    end = last if passed is None else horizon  # an escape holds to the horizon
    escape = None if empty or not search else _escape(scenario, planning, box, entry, end)
    verdict = "forced" if empty else ("escape" if escape else "unproven")
    return {
        "id": xml.stem,
        "verdict": verdict,
        "empty_at_s": round(last * dt, 3) if empty else None,
        "passed_at_s": None if passed is None else round(passed * dt, 3),
        "horizon_s": entry["horizon"],
        "latency_s": round(delay * dt, 3),
        "accel": entry["accel"],
        "v_lat_max": round(v_lat, 3),
        "grid_m": grid,
        "nodes_last": len(slices[-1][1]),
        "start": start_xy,
        "escape": escape,
        "seconds": round(time.perf_counter() - start, 3),
        "slices": slices,
    }


def cached(
    cache: Path | None,
    xml: Path,
    entry: dict[str, float],
    grid: float,
    box: tuple[float, float],
    search: bool = True,
    circle_check: bool = True,
) -> dict[str, Any]:
    """:func:`certify`, or its earlier result from ``cache``: one file per scenario, named by
    the sha256 of what it depends on (the scenario's files, its plan entry, the grid and this
    script), so a killed run resumes where it stopped and a changed input is computed anew."""
    if cache is None:
        return certify(xml, entry, grid, box, search, circle_check)
    digest = hashlib.sha256()
    for part in (xml, xml.with_name(xml.stem + ".trajectories.json"), Path(__file__)):
        digest.update(part.read_bytes())
    digest.update(json.dumps([entry, grid, search, circle_check], sort_keys=True).encode())
    path = cache / f"{xml.stem}-{digest.hexdigest()[:32]}.json"
    if path.is_file():
        try:
            found = json.loads(path.read_text("utf-8"))
        except (ValueError, RecursionError):
            found = None  # a torn file: computed again
        # an edited or foreign entry is computed again too (certify checks every field)
        if isinstance(found, dict) and found.get("id") == xml.stem and "verdict" in found:
            return found
    result = certify(xml, entry, grid, box, search, circle_check)
    cache.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(json.dumps(result), encoding="utf-8")
    os.replace(tmp, path)
    return result


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    try:
        shard, cache = "0/1", None
        while len(args) >= 4 and args[-2] in ("--shard", "--cache"):
            if args[-2] == "--shard":
                shard = args[-1]
            else:
                cache = Path(args[-1])
            args = args[:-2]
        if len(args) != 2:
            raise BadInput(
                f"error: <argv>:1: {len(args)} argument(s) {' '.join(args)[:80]!r}; expected "
                "EXPORT_DIR PLAN.json [--shard K/N] [--cache DIR]: the folder export commonroad "
                "wrote and the plan certify writes"
            )
        k, n = parse_shard(shard)
        folder, plan_path = Path(args[0]), Path(args[1])
        files = sorted(folder.glob("*.xml"))[k::n]
        if not files:
            raise BadInput(f"error: {folder}:1: no CommonRoad .xml files; expected an export")
        figures = {f.stem: read_scenario(f) for f in files}
        plan = read_plan(plan_path, list(figures))
    except BadInput as exc:
        print(str(exc), file=sys.stderr)
        return 2
    logging.disable(logging.CRITICAL)
    warnings.simplefilter("ignore")
    from commonroad.common.file_reader import CommonRoadFileReader

    boxes = {
        sid: (float(f["vehicle"]["length"]), float(f["vehicle"]["width"]))
        for sid, f in figures.items()
    }
    errors = []
    for f in files:  # every scenario's start, before any computation
        try:
            scenario, problems = CommonRoadFileReader(str(f)).open()
            planning = next(iter(problems.planning_problem_dict.values()))
        except Exception as exc:
            errors.append(
                f"error: {f}:1: CommonRoad cannot read it ({type(exc).__name__}: "
                f"{str(exc)[:200]}); expected the files export commonroad wrote"
            )
            continue
        met = _overlaps_at_start(scenario, planning, boxes[f.stem])
        if met:
            x, y = (float(c) for c in planning.initial_state.position)
            errors.append(
                f"error: {f}:1: obstacle(s) {', '.join(map(str, met))} overlap the car's "
                f"{boxes[f.stem][0]:g} x {boxes[f.stem][1]:g} m box at ({x:.2f}, {y:.2f}) at "
                "the start; expected every object clear of the car at time 0"
            )
    if errors:
        print("\n".join(errors), file=sys.stderr)
        return 2
    report = []
    with contextlib.redirect_stdout(sys.stderr):  # Reach prints its own progress
        for f in files:
            entry = plan["scenarios"][f.stem]
            try:
                report.append(
                    cached(
                        cache,
                        f,
                        entry,
                        float(plan["grid"]),
                        boxes[f.stem],
                        bool(plan.get("escape", True)),
                        bool(plan.get("circle_check", True)),
                    )
                )
            except Exception as exc:  # Reach's own failure on a file it cannot take
                print(
                    f"error: {f}:1: CommonRoad-Reach cannot certify it ({type(exc).__name__}: "
                    f"{str(exc)[:200]}); expected the files export commonroad wrote",
                    file=sys.stderr,
                )
                return 2
            print(f"certified {f.stem}: {report[-1]['verdict']}", file=sys.stderr)
    written = emit(json.dumps(report))
    return 0 if written is None else written


if __name__ == "__main__":
    raise SystemExit(main())
