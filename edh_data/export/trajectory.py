"""The ego's trajectory for each action, as a kinematic single-track model drives it.

The steering model (:mod:`edh_data.codebook.steering`) is a point mass: braking at a_x along the
road after the braking latency and, for a swerve, a sinusoidal lateral offset. A car moves its rear
axle along its heading (kinematic single-track model, wheelbase L: heading rate v tan(delta) / L),
and turns its steering at most ``steering_rate``. :func:`ego_trajectories` drives such a model so
that, in the road's frame, it brakes as the point mass does (its speed along the heading keeps
x'' = -a_x) and steers for the sinusoid's lateral acceleration, with a critically damped tracking
term (``GAIN``) for what the steering ramp and the heading leave of it; the ramp to the first
angle is centred on the sinusoid's start, as the model counts it. Every trajectory of a batch is
integrated at once (``FINE`` steps per ``DT``), so thousands take a second.

:func:`scenario_trajectories` gives each scenario's, for every available action, in the frame of
``export commonroad`` (x along the road, y to the left of the centre line; :func:`lateral_centres`).
"""

from __future__ import annotations

import numpy as np

from edh_data.codebook.braking import Braking
from edh_data.codebook.scenario import Scenario
from edh_data.codebook.steering import SIDES, Swerves
from edh_data.codebook.vehicle import BrakingModel, SteeringModel
from edh_data.export.road import START

DT = 0.1
"""The time step of the states, s (CommonRoad's ``timeStepSize``)."""
HORIZON = 8.0
"""The longest trajectory, s."""
FINE = 20
"""Integration steps per time step."""
GAIN = 2.0
"""Natural frequency of the lateral tracking (critically damped), 1/s."""


def ego_trajectories(
    braking: BrakingModel,
    steering: SteeringModel,
    start_x: float,
    speed: np.ndarray,
    deceleration: np.ndarray,
    start_y: np.ndarray,
    offset: np.ndarray,
    duration: np.ndarray,
    onset: np.ndarray,
) -> list[np.ndarray]:
    """The states of m trajectories, each float64 [T_i, 7] (time step, x, y, orientation, speed,
    acceleration, steering angle of the car's centre every ``DT`` s, until it stops or the
    horizon), for float64 [m] initial speed, deceleration, lateral start and offset (m, left
    positive), lane-change duration and start (s; NaN duration: no lane change)."""
    v = np.asarray(speed, np.float64).copy()
    m = len(v)
    decel = np.asarray(deceleration, np.float64)
    y0 = np.asarray(start_y, np.float64)
    big_d = np.asarray(offset, np.float64)
    swerve = np.isfinite(duration)
    period = np.where(swerve, duration, 1.0)
    onset = np.where(swerve, onset, np.inf)
    length, rate, back = steering.wheelbase, steering.steering_rate, steering.rear_axle
    fine = DT / FINE
    x = np.full(m, start_x - back)  # the rear axle, which the model moves
    y = y0.copy()
    heading, delta = np.zeros(m), np.zeros(m)
    peak = np.where(swerve, big_d / 2 * (np.pi / period) ** 2, 0.0)
    samples = round(HORIZON / DT) + 1
    out = np.zeros((samples, m, 7))
    stopped = np.full(m, samples)
    for i in range(round(HORIZON / fine) + 1):
        t = i * fine
        a_x = np.where((t > braking.latency) & (v > 0), decel, 0.0)
        if i % FINE == 0:
            j = i // FINE
            out[j] = np.stack(
                [
                    np.full(m, j),
                    x + back * np.cos(heading),
                    y + back * np.sin(heading),
                    heading,
                    v,
                    -a_x,
                    delta,
                ],
                axis=1,
            )
            stopped = np.where((v <= 0) & (stopped == samples), j + 1, stopped)
        slow = np.maximum(v, 0.1)
        ramp_from = onset - np.abs(np.arctan(length * peak / slow**2)) / rate / 2
        u = np.clip((t - onset) / period, 0.0, 1.0)
        lateral = np.where((t >= ramp_from) & (t < onset + period), peak * np.cos(np.pi * u), 0.0)
        wanted = y0 + big_d / 2 * (1 - np.cos(np.pi * u))
        drift = big_d / 2 * np.pi / period * np.sin(np.pi * u) - v * np.sin(heading)
        lateral = lateral + np.where(swerve, GAIN**2 * (wanted - y) + 2 * GAIN * drift, 0.0)
        yaw = (a_x * np.sin(heading) + lateral * np.cos(heading)) / slow
        target = np.arctan(length * yaw / slow)
        delta = delta + np.clip(target - delta, -rate * fine, rate * fine)
        turn = v * np.tan(delta) / length  # the heading's rate
        along = (-a_x + v * turn * np.sin(heading)) / np.cos(heading)  # keeps x'' = -a_x
        heading = heading + turn * fine
        x = x + v * np.cos(heading) * fine
        y = y + v * np.sin(heading) * fine
        v = np.maximum(v + along * fine, 0.0)
    return [out[: max(int(stopped[k]), 2), k] for k in range(m)]


def lateral_centres(s: Scenario, shoulder: float) -> dict[str, float]:
    """y of each path's target centre (the car's lane for maintain), m."""
    w, k, n = s.ego.lane.width, s.ego.lane.index_from_left, s.ego.lane.n_lanes
    own = -(k + 0.5) * w
    right = own - w if k < n - 1 else -n * w - shoulder / 2
    return {"maintain": own, "swerve_left": own + w, "swerve_right": right}


def scenario_trajectories(
    scenarios: list[Scenario],
    braking: Braking,
    braking_model: BrakingModel,
    steering: SteeringModel,
    swerves: Swerves,
) -> list[dict[str, np.ndarray]]:
    """Per scenario, the ego's float64 [T, 7] states for each available action, integrated
    together (:func:`ego_trajectories`)."""
    rows: list[tuple[int, str, float, float, float, float, float, float]] = []
    for k, s in enumerate(scenarios):
        centres = lateral_centres(s, steering.shoulder_width)
        for action, centre in centres.items():
            path = s.paths.get(action)
            if path is None or not path.available:
                continue
            side = SIDES.index(action) if action in SIDES else None
            own = centres["maintain"]
            if side is None:
                rows.append(
                    (
                        k,
                        action,
                        s.ego.speed,
                        float(braking.deceleration[k]),
                        own,
                        0.0,
                        np.nan,
                        np.nan,
                    )
                )
            else:
                rows.append(
                    (
                        k,
                        action,
                        s.ego.speed,
                        float(swerves.braking[k, side]),
                        own,
                        centre - own,
                        float(swerves.duration[k, side]),
                        float(swerves.start[k, side]),
                    )
                )
    columns = np.array([r[2:] for r in rows], dtype=np.float64).reshape(-1, 6)
    paths = ego_trajectories(braking_model, steering, START, *columns.T) if rows else []
    out: list[dict[str, np.ndarray]] = [{} for _ in scenarios]
    for (k, action, *_), states in zip(rows, paths, strict=True):
        out[k][action] = states
    return out
