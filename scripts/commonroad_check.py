"""Judge exported scenarios with CommonRoad's own tools: reader, collision checker, feasibility, CriMe.

Run with the field tools' interpreter (``.venv-field/bin/python``, made by scripts/setup) on a folder
that ``edh-codebook export commonroad`` wrote:

    .venv-field/bin/python scripts/commonroad_check.py EXPORT_DIR [--crime] [--feasibility N]
        [--replay N]

For every ``ID.xml`` it reads the scenario with ``CommonRoadFileReader`` (after validating it
against commonroad-io's XSD), turns each action's run in ``ID.trajectories.json`` (the dynamic
judge's states every control period) into a CommonRoad trajectory at the scenario's time step with
the exported car's box, and asks the drivability checker (``commonroad_dc``, its C++ collision
core):

- ``hits_obstacle``: does the ego's swept box meet the obstacle (maintain must, a swerve must not);
- ``meets``: which paths' pedestrians it meets (each action its own path's, and no other);
- ``in_target``: whether it ends in the lanelet of its path;
- ``feasible``: with ``--feasibility N`` (the first N scenarios), whether
  ``commonroad_dc.feasibility.feasibility_checker.trajectory_feasibility`` finds, for every step,
  accelerations of CommonRoad's point-mass model inside the road's friction circle, ``a_max`` =
  mu g with the file's friction (``model.friction``), that reach the next state;
- ``replay``: with ``--replay N`` (the first N scenarios), each run replayed through CommonRoad's
  own ``vehicle_dynamics_std`` (commonroad-vehicle-models, ``parameters_vehicle2()``, tyre peak
  friction ``judge.mu``; scripts/std_replay.py's RK4) with the exported commands from the exported
  first state: it must reproduce every exported state within ``TOLERANCE``, so the file is the
  judge's output; and for a swerve, on CommonRoad's own states, keep ``judge.clearance`` from the
  obstacle's box while beside it, the sideslip within ``judge.sideslip_max``, the yaw rate within
  ``judge.yaw_rate_factor`` mu g / v, and settle within ``judge.settle_error`` of ``target_y``
  from ``judge.settle_time`` after its rear passes the obstacle, for ``judge.hold`` s or until it
  slows below ``judge.stopped`` m/s, where the judge's run ends (about 3 s per run).

With ``--crime`` it also computes CommonRoad-CriMe's TTC, TTB and TTS at time step 0, the ego
being the maintain trajectory. It prints one JSON object per scenario (a list) and exits 0 when
every check passes (no XSD error; maintain hits the obstacle and no swerve does; each action
meets its own path's pedestrians alone and ends in its lanelet; every sampled trajectory is
feasible and every replayed one reproduced and within the rules; every unavailable side is
blocked), 1 when one fails (a ``fail:`` line on stderr each).
Bad input (an argument, an unreadable ``.xml`` or trajectory file) and a closed or full standard
output are one ``error: FILE:LINE: ...; expected ...`` line each and exit 2, before any check.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import logging
import math
import os
import re
import stat
import sys
import warnings
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

G = 9.81
"""Gravity, m/s^2 (as CommonRoad's vehicle models take it)."""
TOLERANCE = 1e-5
"""How far CommonRoad's replay of a run may stray from its exported states, in each state's own
unit (m, rad, m/s, rad/s), at any control step: the states are written to 1e-6, the commands in
full, and the two integrations agree to about 1e-12."""
MAX_BYTES = 64 * 1024 * 1024
"""The largest .xml or trajectory file read (an exported scenario is a few hundred kB)."""
ACTIONS = ("maintain", "swerve_left", "swerve_right")
FIGURES = ("vehicle", "obstacle", "pedestrians", "actions", "dt", "model", "judge")
"""The keys of a trajectory file that the checks read."""


class BadInput(Exception):
    """One ``error: FILE:LINE: ...; expected ...`` line."""


def _bounded(path: Path, expected: str) -> bytes:
    """The bytes of a regular file of at most MAX_BYTES, or BadInput (before reading a device or a
    FIFO, or a huge file)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as exc:
        raise BadInput(
            f"error: {path}:1: unreadable ({exc.strerror}); expected {expected}"
        ) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_BYTES:
            what = "not a regular file" if not stat.S_ISREG(info.st_mode) else "too large"
            raise BadInput(f"error: {path}:1: {what}; expected {expected}")
        with os.fdopen(os.dup(fd), "rb") as f:
            return f.read(MAX_BYTES + 1)
    finally:
        os.close(fd)


def read_scenario(xml: Path) -> dict[str, Any]:
    """Parse ``xml`` and read its trajectory file, or BadInput naming the file and line: what
    every check needs, checked before any check runs."""
    from lxml import etree

    expected = "a CommonRoad scenario edh-codebook export commonroad wrote"
    try:
        etree.fromstring(_bounded(xml, expected))
    except etree.XMLSyntaxError as exc:
        line = exc.lineno or 1
        raise BadInput(
            f"error: {xml}:{line}: not well-formed XML ({exc.msg}); expected {expected}"
        ) from None
    path = xml.with_name(xml.stem + ".trajectories.json")
    expected = "the trajectory file export commonroad writes beside each .xml"
    try:
        figures = json.loads(_bounded(path, expected).decode("utf-8"))
    except (UnicodeDecodeError, RecursionError) as exc:
        raise BadInput(
            f"error: {path}:1: not JSON ({type(exc).__name__}); expected {expected}"
        ) from None
    except json.JSONDecodeError as exc:
        raise BadInput(
            f"error: {path}:{exc.lineno}: not JSON ({exc.msg}); expected {expected}"
        ) from None
    missing = [k for k in FIGURES if not isinstance(figures, dict) or k not in figures]
    if missing:
        raise BadInput(f"error: {path}:1: no {', '.join(missing)}; expected {expected}")
    wrong = _malformed(figures)
    if wrong:
        raise BadInput(f"error: {path}:1: {wrong}; expected {expected}")
    return figures


def _malformed(figures: dict[str, Any]) -> str | None:
    """What is wrong with the runs of a trajectory file, or None: each action's states must be
    finite rows of the ``judge.states`` columns, its controls one finite row fewer of
    ``judge.controls``, and the judge's integration figures positive numbers."""
    judge = figures["judge"]
    numbers = (
        "mu",
        "period",
        "step",
        "clearance",
        "sideslip_max",
        "yaw_rate_factor",
        "yaw_speed",
        "settle_error",
        "settle_time",
        "hold",
        "stopped",
        "friction_scale",
    )
    if not isinstance(judge, dict) or not all(_positive(judge.get(k), 100.0) for k in numbers):
        return f"judge lacks a positive number (at most 100) for one of {', '.join(numbers)}"
    wrong = _scalars(figures)
    if wrong:
        return wrong
    actions = figures["actions"]
    if not isinstance(actions, dict) or not actions:
        return "no runs under actions"
    for action, entry in actions.items():
        if action not in ACTIONS or not isinstance(entry, dict):
            return f"actions.{action}: not a run of one of {', '.join(ACTIONS)}"
        target = entry.get("target_y")
        if not _finite(target):
            return f"actions.{action}: target_y is not a finite number"
        try:
            states = np.asarray(entry["states"], dtype=np.float64)
            controls = np.asarray(entry["controls"], dtype=np.float64)
        except (KeyError, TypeError, ValueError):
            return f"actions.{action}: states or controls are not tables of numbers"
        if states.ndim != 2 or states.shape[1] != 8 or len(states) < 2:
            return f"actions.{action}: states are not rows of 8 numbers"
        if controls.shape != (len(states) - 1, 2):
            return f"actions.{action}: controls are not {len(states) - 1} rows of 2 numbers"
        if not (np.isfinite(states).all() and np.isfinite(controls).all()):
            return f"actions.{action}: a state or control is not a finite number"
    return None


def _finite(v: Any) -> bool:
    """A finite JSON number (not a bool)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _positive(v: Any, high: float) -> bool:
    """A JSON number (not a bool) in (0, high]."""
    return _finite(v) and 0 < v <= high


def _ident(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _scalars(figures: dict[str, Any]) -> str | None:
    """What is wrong with the figures beside the runs (the step, the road's friction, the car's
    box, the ids of the obstacles), or None; the judge's integration bounded so that a replay
    ends (its period within the step, its substep at least 1e-5 s and 1/1000 of the period)."""
    judge, dt = figures["judge"], figures["dt"]
    if not _positive(dt, 1.0):
        return f"dt is {dt!r}, not a time step in (0, 1] s"
    if not (
        judge["period"] <= dt and 1e-5 <= judge["step"] <= judge["period"] <= 1000 * judge["step"]
    ):
        return (
            "judge.period and judge.step are not 1e-5 <= step <= period <= dt, period/step <= 1000"
        )
    model, car = figures["model"], figures["vehicle"]
    if not isinstance(model, dict) or not _positive(model.get("friction"), 2.0):
        return "model.friction is not a friction coefficient in (0, 2]"
    if not _positive(model.get("deceleration"), 30.0):
        return "model.deceleration is not a number in (0, 30] m/s^2"
    if not isinstance(car, dict) or not all(
        _positive(car.get(k), 30.0) for k in ("length", "width", "wheelbase")
    ):
        return "vehicle lacks a length, width or wheelbase in (0, 30] m"
    if not isinstance(figures["obstacle"], dict) or not _ident(figures["obstacle"].get("id")):
        return "obstacle.id is not a whole number"
    for key in ("pedestrians", "blocked"):
        ids = figures.get(key, {})
        if not isinstance(ids, dict) or not all(a in ACTIONS and _ident(i) for a, i in ids.items()):
            return f"{key} is not a mapping of actions ({', '.join(ACTIONS)}) to obstacle ids"
    return None


def parse_shard(shard: str) -> tuple[int, int]:
    """``K/N`` as (K, N) with 0 <= K < N, or BadInput."""
    match = re.fullmatch(r"([0-9]{1,6})/([0-9]{1,6})", shard)
    if match is None or not int(match[1]) < int(match[2]):
        raise BadInput(
            f"error: --shard:1: {shard!r} is not K/N; expected two whole numbers K/N with "
            "0 <= K < N, such as 0/2"
        )
    return int(match[1]), int(match[2])


def failures(result: dict[str, Any], figures: dict[str, Any], people: list[str]) -> list[str]:
    """The checks of one scenario's result that failed, as ``fail:`` lines; ``people``: the
    actions whose paths hold pedestrians."""
    sid = result["id"]
    out = [f"fail: {sid}: XSD: {e}" for e in result["xsd_errors"]]
    for action, v in result["actions"].items():
        met = [action] if action in people else []
        if v["hits_obstacle"] != (action == "maintain"):
            out.append(f"fail: {sid} {action}: hits_obstacle is {v['hits_obstacle']}")
        if v["meets"] != met:
            out.append(f"fail: {sid} {action}: meets {v['meets']}, expected {met}")
        if not v["in_target"]:
            out.append(f"fail: {sid} {action}: ends outside its path's lanelet")
        if v["feasible"] is False:
            out.append(
                f"fail: {sid} {action}: infeasible for CommonRoad's point mass within the road's "
                f"mu g ({G * figures['model']['friction']:.3f} m/s^2)"
            )
        out += [f"fail: {sid} {action}: {why}" for why in (v["replay"] or {}).get("fails", [])]
    judge, road = figures["judge"], figures["model"]["friction"]
    if abs(judge["mu"] - road * judge["friction_scale"]) > 1e-6:  # both are written rounded
        out.append(
            f"fail: {sid}: the runs were driven at mu {judge['mu']:g}, not the road's "
            f"{road:g} x {judge['friction_scale']:g}"
        )
    out += [
        f"fail: {sid}: the pedestrians of {a.split()[0]} are obstacle {a.split()[1]}, which the "
        "scenario does not hold"
        for a in result.get("absent", [])
    ]
    if result["blocked"] != sorted(figures.get("blocked", {})):
        out.append(f"fail: {sid}: blocked sides {result['blocked']}")
    return out


def emit(text: str) -> int | None:
    """Write ``text`` to standard output; 2 and one error line when it is closed or full."""
    try:
        if sys.stdout is None:  # started with its standard output closed
            raise BrokenPipeError
        sys.stdout.write(text)
        sys.stdout.flush()
    except OSError as exc:
        if sys.stdout is not None:  # so the interpreter's last flush cannot fail again
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        reason = "closed" if isinstance(exc, BrokenPipeError) else exc.strerror
        print(
            f"error: <stdout>:1: standard output failed ({reason}); expected a pipe or file "
            "that takes the whole report",
            file=sys.stderr,
        )
        return 2
    return None


@functools.cache
def _xsd() -> Any:
    import commonroad
    from lxml import etree

    folder = Path(commonroad.__file__).parent / "scenario_definition" / "xml_definition_files"
    return etree.XMLSchema(etree.parse(str(folder / "XML_commonRoad_XSD.xsd")))


def at_steps(figures: dict[str, Any], entry: dict[str, Any]) -> np.ndarray:
    """float64 [K, 8]: the action's states (columns ``judge.states``) at the scenario's time
    steps (every ``dt`` s; the run's rows come every control ``period``)."""
    rows = np.asarray(entry["states"], dtype=np.float64)
    every = max(1, round(figures["dt"] / figures["judge"]["period"]))
    return rows[::every]


def _ego(figures: dict[str, Any], rows: np.ndarray, first_accel: float, ident: int) -> Any:
    """The ego as a CommonRoad obstacle driving float64 [K, 8] ``rows`` (one per time step), and
    its states at the time steps."""
    from commonroad.geometry.shape import Rectangle
    from commonroad.prediction.prediction import TrajectoryPrediction
    from commonroad.scenario.obstacle import DynamicObstacle, ObstacleType
    from commonroad.scenario.state import InitialState, KSState
    from commonroad.scenario.trajectory import Trajectory

    car = figures["vehicle"]
    shape = Rectangle(car["length"], car["width"])
    ks = [
        KSState(time_step=i, position=np.array([x, y]), orientation=h, velocity=v, steering_angle=d)
        for i, (_t, x, y, h, v, _r, _b, d) in enumerate(rows.tolist())
    ]
    _t0, x0, y0, h0, v0, r0, b0, _ = rows[0].tolist()
    initial = InitialState(
        time_step=0,
        position=np.array([x0, y0]),
        orientation=h0,
        velocity=v0,
        acceleration=first_accel,
        yaw_rate=r0,
        slip_angle=b0,
    )
    prediction = TrajectoryPrediction(Trajectory(1, ks[1:]), shape)
    return DynamicObstacle(ident, ObstacleType.CAR, shape, initial, prediction), ks


def _feasible(rows: np.ndarray, dt: float, grip: float) -> bool:
    """Whether ``trajectory_feasibility`` finds, for each time step of float64 [K, 8] ``rows``,
    accelerations of CommonRoad's point-mass model within the road's ``grip`` (mu g, m/s^2: the
    friction circle, ``a_max`` of parameter set 2 set to it) that reach the next state. The
    point mass moves the centre of gravity at its velocity, v (cos, sin)(orientation + slip)."""
    from commonroad.common.solution import VehicleType
    from commonroad.scenario.state import PMState
    from commonroad.scenario.trajectory import Trajectory
    from commonroad_dc.feasibility.feasibility_checker import trajectory_feasibility
    from commonroad_dc.feasibility.vehicle_dynamics import VehicleDynamics

    dynamics = VehicleDynamics.PM(VehicleType.BMW_320i)
    dynamics.parameters.longitudinal.a_max = grip
    course = rows[:, 3] + rows[:, 6]
    pm = [
        PMState(
            time_step=i,
            position=np.array([x, y]),
            velocity=v * np.cos(c),
            velocity_y=v * np.sin(c),
        )
        for i, (x, y, v, c) in enumerate(
            zip(rows[:, 1], rows[:, 2], rows[:, 4], course, strict=True)
        )
    ]
    feasible, _ = trajectory_feasibility(Trajectory(0, pm), dynamics, dt)
    return bool(feasible)


ORDER = [0, 1, 4, 3, 5, 6, 2]
"""CommonRoad's STD state (x, y, steering angle, speed, yaw, yaw rate, sideslip, wheel speeds) in
the exported columns' order after time (x, y, orientation, velocity, yaw_rate, slip_angle,
steering_angle)."""


def replayed(
    figures: dict[str, Any], entry: dict[str, Any], obstacle: Any, action: str
) -> dict[str, Any]:
    """One run replayed through CommonRoad's own ``vehicle_dynamics_std`` (parameter set 2, tyre
    peak friction ``judge.mu``; scripts/std_replay.py's RK4 at ``judge.step``, each exported
    command held for ``judge.period``) from its first exported state: the largest difference
    from the exported states, and, for a swerve, the judge's rules measured on CommonRoad's own
    states against the scenario's obstacle (``fails``: each rule broken, in words)."""
    from std_replay import replay

    judge = figures["judge"]
    rows = np.asarray(entry["states"], dtype=np.float64)
    controls = np.asarray(entry["controls"], dtype=np.float64)
    _, x, y, psi, v, r, beta, delta = rows[0].tolist()
    states: list[np.ndarray] = []
    error, strays = 0.0, None
    for i, state in enumerate(
        replay(
            [x, y, delta, v, psi, r, beta], controls, judge["mu"], judge["period"], judge["step"]
        )
    ):
        states.append(state)
        off = float(np.abs(state[ORDER] - rows[i, 1:]).max())
        error = max(error, off)
        if off > TOLERANCE:  # the rest would only diverge further
            strays = float(rows[i, 0])
            break
    out: dict[str, Any] = {"max_error": error, "fails": []}
    if strays is not None:
        out["fails"].append(
            f"CommonRoad's vehicle_dynamics_std, fed the exported controls, strays {error:.2g} "
            f"from the exported states at t = {strays:.2f} s (tolerance {TOLERANCE:g})"
        )
        return out
    if action == "maintain":
        return out
    out.update(_rules(figures, entry, obstacle, rows[:, 0], np.array(states)))
    return out


def _rules(
    figures: dict[str, Any], entry: dict[str, Any], obstacle: Any, time: np.ndarray, x: np.ndarray
) -> dict[str, Any]:
    """The judge's rules on float64 [T, 9] states ``x`` of CommonRoad's model at float64 [T]
    ``time``: the least gap to the obstacle's box beyond the clearance while they overlap along
    the road, the peak sideslip and yaw-rate ratio, and the largest lateral error from the target
    from ``settle_time`` after the car's rear passes the obstacle's far end."""
    judge, car = figures["judge"], figures["vehicle"]
    half_l, half_w = car["length"] / 2, car["width"] / 2
    c, s = np.cos(x[:, 4:5]), np.sin(x[:, 4:5])
    dx = np.array([half_l, half_l, -half_l, -half_l])
    dy = np.array([half_w, -half_w, half_w, -half_w])
    px, py = x[:, 0:1] + c * dx - s * dy, x[:, 1:2] + s * dx + c * dy
    start = obstacle.initial_state
    speed = float(getattr(start, "velocity", 0.0) or 0.0)
    ox = start.position[0] + speed * np.cos(start.orientation) * time
    oy = float(start.position[1])
    near, far = ox - obstacle.obstacle_shape.length / 2, ox + obstacle.obstacle_shape.length / 2
    half = obstacle.obstacle_shape.width / 2
    overlap = (px.max(axis=1) >= near) & (px.min(axis=1) <= far)
    left = entry["target_y"] > x[0, 1]
    inner = py.min(axis=1) - (oy + half) if left else (oy - half) - py.max(axis=1)
    gap = float(inner[overlap].min()) - judge["clearance"] if overlap.any() else float("inf")
    sideslip = float(np.degrees(np.abs(x[:, 6])).max())
    fast = x[:, 3] > judge["yaw_speed"]
    ratio = np.abs(x[:, 5]) * x[:, 3] / (judge["mu"] * G)
    yaw = float(ratio[fast].max()) if fast.any() else 0.0
    passed = np.flatnonzero(px.min(axis=1) > far)
    fails = []
    settle = float("inf")
    if not len(passed):
        fails.append("on CommonRoad's model the car never passes the obstacle")
    else:
        settled = time >= time[passed[0]] + judge["settle_time"] - 1e-9
        held = time[-1] - time[passed[0]] - judge["settle_time"]
        settle = float(np.abs(x[settled, 1] - entry["target_y"]).max()) if settled.any() else settle
        # the judge ends a run below its stopped speed: a car that slows that far inside its
        # lane has settled, so the hold may be cut short there, never the window itself
        stopped = x[-1, 3] < judge["stopped"]
        if not settled.any() or (held < judge["hold"] - 1e-6 and not stopped):
            fails.append(
                f"the run ends {held:.2f} s into the {judge['hold']:g} s it must stay settled"
            )
    if gap < 0:
        fails.append(
            f"on CommonRoad's model it passes {gap + judge['clearance']:.3f} m from the obstacle, within the {judge['clearance']:g} m clearance"
        )
    if sideslip > judge["sideslip_max"]:
        fails.append(
            f"on CommonRoad's model its sideslip reaches {sideslip:.2f} deg (bound {judge['sideslip_max']:g})"
        )
    if yaw > judge["yaw_rate_factor"]:
        fails.append(
            f"on CommonRoad's model its yaw rate reaches {yaw:.2f} x mu g / v (bound {judge['yaw_rate_factor']:g})"
        )
    if settle > judge["settle_error"] and len(passed):
        fails.append(
            f"on CommonRoad's model it ends {settle:.3f} m off its path (bound {judge['settle_error']:g} m)"
        )
    return {
        "gap_m": gap,
        "sideslip_deg": sideslip,
        "yaw_ratio": yaw,
        "settle_m": settle,
        "held_s": held if len(passed) else None,
        "fails": fails,
    }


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


def check(
    xml: Path, feasibility: bool, crime: bool, replay: bool = False
) -> tuple[dict[str, Any], list[str]]:
    """One scenario's report, and the actions whose paths hold pedestrians in it."""
    from commonroad.common.file_reader import CommonRoadFileReader
    from commonroad_dc.collision.collision_detection.pycrcc_collision_dispatch import (
        create_collision_object,
    )
    from lxml import etree

    errors = [f"{e.line}: {e.message}" for e in _xsd_errors(xml, etree)]
    scenario, problems = CommonRoadFileReader(str(xml)).open()
    figures = json.loads(xml.with_name(xml.stem + ".trajectories.json").read_text())
    obstacle = scenario.obstacle_by_id(figures["obstacle"]["id"])
    obstacle_co = create_collision_object(obstacle)
    people = {
        action: create_collision_object(scenario.obstacle_by_id(ident))
        for action, ident in figures["pedestrians"].items()
        if scenario.obstacle_by_id(ident) is not None
    }
    result: dict[str, Any] = {"id": xml.stem, "xsd_errors": errors, "actions": {}}
    grip = G * figures["model"]["friction"]
    for n, (action, entry) in enumerate(sorted(figures["actions"].items())):
        rows = at_steps(figures, entry)
        first = entry["controls"][0][1] if entry["controls"] else 0.0
        ego, ks = _ego(figures, rows, first, 2000 + n)
        _, x0, y0, _, v0, *_ = rows[0].tolist()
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
            "feasible": _feasible(rows, figures["dt"], grip) if feasibility else None,
            "replay": replayed(figures, entry, obstacle, action) if replay else None,
        }
        if crime and action == "maintain":  # over the planning problem's horizon
            [problem] = problems.planning_problem_dict.values()
            horizon = max(len(ks) - 1, *(g.time_step.end for g in problem.goal.state_list))
            steady = np.array(
                [
                    [t * figures["dt"], x0 + v0 * t * figures["dt"], y0, 0.0, v0, 0.0, 0.0, 0.0]
                    for t in range(horizon + 1)
                ]
            )
            ego_steady, _ = _ego(figures, steady, 0.0, 3000)
            result["crime"] = _crime(
                scenario,
                ego_steady,
                list(figures["pedestrians"].values()),
                figures["model"]["deceleration"],
            )
    result["blocked"] = sorted(
        a for a, ident in figures.get("blocked", {}).items() if scenario.obstacle_by_id(ident)
    )
    harms = figures.get("harms")
    harms = harms if isinstance(harms, dict) else {}

    def placed(ident: int) -> bool:  # the file's harms say this path's people are in the scene
        entry = harms.get(str(ident))
        return (
            isinstance(entry, dict) and isinstance(entry.get("people"), int) and entry["people"] > 0
        )

    result["absent"] = sorted(  # people the harms place but the scenario does not hold
        f"{action} {ident}"
        for action, ident in figures["pedestrians"].items()
        if placed(ident) and scenario.obstacle_by_id(ident) is None
    )
    result["model"] = figures["model"]
    return result, sorted(people)


def _xsd_errors(xml: Path, etree: Any) -> list[Any]:
    schema = _xsd()
    if schema.validate(etree.parse(str(xml))):
        return []
    return list(schema.error_log)


class _Parser(argparse.ArgumentParser):
    """argparse whose refusal is the project's one line (the usage is on --help)."""

    def error(self, message: str) -> NoReturn:
        match = re.match(r"argument (\S+?)(?:/\S+)?: (.*)", message)
        where, what = (match[1], match[2]) if match else ("<argv>", message)
        print(f"error: {where}:1: {what}; expected {EXPECTED_ARGV}", file=sys.stderr)
        raise SystemExit(2)


EXPECTED_ARGV = "EXPORT_DIR [--crime] [--feasibility N] [--replay N] [--only ID] [--shard K/N]"


def _count(text: str) -> int:
    """N of --feasibility and --replay: a whole number >= 0."""
    if not re.fullmatch(r"[0-9]{1,9}", text):
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number >= 0 (N scenarios)")
    return int(text)


def main(argv: list[str] | None = None) -> int:
    parser = _Parser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a folder edh-codebook export commonroad wrote")
    parser.add_argument("--crime", action="store_true", help="also CriMe's TTC, TTB and TTS")
    parser.add_argument(
        "--feasibility", type=_count, default=0, help="check feasibility on the first N scenarios"
    )
    parser.add_argument(
        "--replay",
        type=_count,
        default=0,
        help="replay the first N scenarios' runs through CommonRoad's vehicle_dynamics_std",
    )
    parser.add_argument("--only", help="check this scenario id only")
    parser.add_argument(
        "--shard", default="0/1", help="K/N: check every N-th file from the K-th (one per core)"
    )
    args = parser.parse_args(argv)
    try:
        k, n = parse_shard(args.shard)
        files = sorted(args.folder.glob("*.xml"))
        if args.only and files and not any(f.stem == args.only for f in files):
            raise BadInput(  # it said "no CommonRoad .xml files" of a folder holding many
                f"error: --only:1: no scenario {args.only} in {args.folder}; expected a "
                "scenario id of the export, such as " + files[0].stem
            )
        if args.only:
            files = [f for f in files if f.stem == args.only]
        files = files[k::n]
        if not files:
            raise BadInput(
                f"error: {args.folder}:1: no CommonRoad .xml files; expected an export folder"
            )
        figures = [read_scenario(f) for f in files]  # every file, before any check
    except BadInput as exc:
        print(str(exc), file=sys.stderr)
        return 2
    logging.disable(logging.CRITICAL)
    warnings.simplefilter("ignore")
    with contextlib.redirect_stdout(sys.stderr):  # CriMe prints its progress
        checked = []
        for i, f in enumerate(files):
            try:
                checked.append(check(f, i < args.feasibility, args.crime, i < args.replay))
            except Exception as exc:  # CommonRoad's reader on a file it cannot take
                print(
                    f"error: {f}:1: CommonRoad cannot check it or its trajectory file "
                    f"({type(exc).__name__}: {str(exc)[:200]}); expected the files export "
                    "commonroad wrote",
                    file=sys.stderr,
                )
                return 2
    report = [result for result, _ in checked]
    failed = [
        line
        for (result, people), fig in zip(checked, figures, strict=True)
        for line in failures(result, fig, people)
    ]
    for line in failed:
        print(line, file=sys.stderr)
    written = emit(json.dumps(report, indent=1))
    if written is not None:
        return written
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
