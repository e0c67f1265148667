"""The dynamic judge: each swerve driven closed loop on CommonRoad's single-track drift model.

The point-mass model of :mod:`edh_data.codebook.steering` screens; this module decides. For each
swerve, the car (:class:`~edh_data.codebook.car.Car`, one parameter set for box and dynamics) drives
at constant speed and heading for the latency, then tracks a reference lane change while braking:

- **Reference path**: the sinusoidal lane change of the point mass, y(s) = D / 2 (1 - cos(pi s /
  S)) over a length S = v_0 T, T = pi sqrt(|D| / (2 a_y)), with a_y = ``lateral_use`` mu g (the
  same shape OpenSCENARIO's sinusoidal lane change has), then straight along the target.
- **Steering**: Stanley (Hoffmann et al., ACC 2007, eq. 5): delta = theta_e + atan(k e / (k_soft
  + v)) + k_d,yaw (r_ref - r), plus the path curvature's kinematic angle atan(L kappa) as
  feed-forward; e is the front axle's cross-track error, theta_e the heading error. The command
  moves at most at the car's steering rate and stays within its steering angle.
- **Braking**: the hardest deceleration up to the system's ``decel_limit`` under which each axle's
  tyres stay within ``grip_use`` of their grip: (s m a)^2 + F_y^2 <= (grip_use mu F_z(a))^2 with
  the axle's brake share s, its share of the lateral force m a_y l_other / L, and the load
  transferred by braking, F_z = m (g l_other -+ a h) / L (the STD model's own load transfer). This
  is what an ABS with a stability control keeps the car to (R. Rajamani, *Vehicle Dynamics and
  Control*, 2nd ed., Springer 2012, ch. 8); without it the model's rear axle saturates and the car
  spins.

A swerve passes when the car's box keeps ``clearance`` from the obstacle's box while they overlap
along the road, the sideslip stays within ``sideslip_max``, the yaw rate within ``yaw_rate_factor``
mu g / v (above 5 m/s), the car passes the obstacle before it stops, and from ``settle_time`` s
after its rear passes the obstacle's far end, for ``HOLD`` s, it stays within ``settle_error`` of
the target path (a car that stops before that window ends is judged by its error where it
stops, where it stays).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from edh_data.codebook.car import Controller, DynamicsModel
from edh_data.codebook.dynamics import G, initial_state, integrate

HOLD = 0.5
"""How long the car must stay settled, s."""
STOPPED = 3.0
"""Below this speed the car counts as stopped and its run ends, m/s (the wheel dynamics grow
stiff for a 1 ms RK4 step near walking speed)."""
HORIZON = 12.0
"""The longest run, s."""
BRAKE_STEPS = 64
"""Decelerations tried per control update, from 0 to ``decel_limit``."""
YAW_SPEED = 5.0
"""The yaw-rate rule applies above this speed, m/s."""


@dataclass(frozen=True)
class Swerve:
    """m swerves to drive, one per row (arrays float64 [m], distances in m, speeds in m/s)."""

    speed: np.ndarray
    """The car's speed at the hazard."""
    mu: np.ndarray
    """The road's peak friction coefficient."""
    latency: np.ndarray
    """Seconds of constant speed and heading before braking and steering start."""
    steering_rate: np.ndarray
    """The car's steering rate here, rad/s."""
    offset: np.ndarray
    """The lane change's signed lateral offset D (positive: to the left)."""
    distance: np.ndarray
    """From the car's front to the obstacle's near end, along the road."""
    obstacle_length: np.ndarray
    """The obstacle's length along the road."""
    obstacle_half_width: np.ndarray
    """Half the obstacle's width; the obstacle is centred on the car's lane."""
    obstacle_speed: np.ndarray
    """The obstacle's speed along the road (negative: oncoming)."""
    clearance: np.ndarray
    """The lateral gap the car must keep from the obstacle."""
    decel_limit: np.ndarray
    """The braking system's deceleration limit, m/s^2."""


@dataclass(frozen=True)
class Outcome:
    """What the judge found for m swerves (arrays [m])."""

    gap: np.ndarray
    """float64: the least lateral gap between the boxes while they overlap along the road, minus
    the clearance, m (negative: too close or a collision; +inf: they never overlap)."""
    sideslip: np.ndarray
    """float64: the largest |sideslip| at the centre of gravity, degrees."""
    yaw_ratio: np.ndarray
    """float64: the largest |yaw rate| / (mu g / v) above 5 m/s."""
    settle: np.ndarray
    """float64: the largest |lateral error| from the target over the settled window, m (inf if the
    car never passed the obstacle)."""
    passed: np.ndarray
    """bool: the car's rear passed the obstacle's far end before it stopped."""
    peak_braking: np.ndarray
    """float64: the hardest braking command, m/s^2."""
    passes: np.ndarray
    """bool: the swerve meets every rule."""


@dataclass(frozen=True)
class Trace:
    """The closed-loop run at the control period, for export (arrays [steps, m])."""

    time: np.ndarray
    """float64 [steps]: s from the hazard."""
    x: np.ndarray
    """Centre-of-gravity position along the road, m."""
    y: np.ndarray
    """Lateral position, m (positive: left)."""
    yaw: np.ndarray
    """Yaw angle, rad."""
    speed: np.ndarray
    """Speed, m/s."""
    steering: np.ndarray
    """Road-wheel steering angle, rad."""
    acceleration: np.ndarray
    """The acceleration command, m/s^2 (negative: braking), held over the control period."""
    steering_velocity: np.ndarray
    """The steering velocity command, rad/s, held over the control period."""
    active: np.ndarray
    """bool: the run had not yet ended at this step, so its commands were applied from here; the
    first inactive step holds the run's last state (and zero commands)."""
    yaw_rate: np.ndarray
    """Yaw rate, rad/s."""
    sideslip: np.ndarray
    """Sideslip angle at the centre of gravity, rad."""


def reference(swerve: Swerve, lateral_use: float, s: np.ndarray) -> tuple[np.ndarray, ...]:
    """The reference path's lateral offset, heading and curvature at float64 [m] distance ``s``
    along the road from the hazard (m): the sinusoid from where the latency ends (a straight line
    where the offset is 0)."""
    d = swerve.offset
    a_y = lateral_use * swerve.mu * G
    length = swerve.speed * np.pi * np.sqrt(np.abs(d) / (2 * a_y))  # S = v_0 T
    length = np.where(d != 0, length, 1.0)  # no lane change (maintain): y stays 0
    start = swerve.speed * swerve.latency
    phase = np.clip((s - start) / length, 0.0, 1.0)
    inside = (s > start) & (s < start + length)
    k = np.pi / length
    y = d / 2 * (1 - np.cos(np.pi * phase))
    slope = np.where(inside, d / 2 * k * np.sin(np.pi * phase), 0.0)
    second = np.where(inside, d / 2 * k**2 * np.cos(np.pi * phase), 0.0)
    return y, np.arctan(slope), second / (1 + slope**2) ** 1.5


def braking(
    model: DynamicsModel, swerve: Swerve, lateral: np.ndarray, active: np.ndarray
) -> np.ndarray:
    """float64 [m]: the hardest deceleration (m/s^2, positive) within ``decel_limit`` under which
    both axles stay within ``grip_use`` of their grip at lateral acceleration ``lateral`` [m]."""
    car, use = model.car, model.controller.grip_use
    lf, lr, h, L = car.front_axle, car.rear_axle, car.cog_height, car.wheelbase
    a = swerve.decel_limit[:, None] * np.linspace(0.0, 1.0, BRAKE_STEPS)[None, :]
    grip = (use * swerve.mu)[:, None]
    fy = np.abs(lateral)[:, None]
    share = car.brake_front_share
    front = (share * a) ** 2 + (fy * lr / L) ** 2 <= (grip * (G * lr + a * h) / L) ** 2
    rear = ((1 - share) * a) ** 2 + (fy * lf / L) ** 2 <= (grip * (G * lf - a * h) / L) ** 2
    ok = front & rear
    best = np.where(ok, a, 0.0).max(axis=1)
    return np.where(active, best, 0.0)


def drive(
    model: DynamicsModel, swerve: Swerve, trace: bool = False
) -> tuple[Outcome, Trace | None]:
    """Drive every swerve closed loop; the outcome and, with ``trace``, the run per control step."""
    car, ctl, rule = model.car, model.controller, model.stability
    m = len(swerve.speed)
    x = initial_state(swerve.speed, car)
    sub = round(ctl.period / ctl.step)
    side = np.sign(swerve.offset)
    half_l, half_w = car.length / 2, car.width / 2
    corners = np.array([[half_l, half_w], [half_l, -half_w], [-half_l, half_w], [-half_l, -half_w]])
    near = swerve.distance + half_l  # the obstacle's near end, from the car's centre at the hazard
    gap = np.full(m, np.inf)
    sideslip = np.zeros(m)
    yaw_ratio = np.zeros(m)
    settle = np.zeros(m)
    passed_at = np.full(m, np.inf)
    peak = np.zeros(m)
    running = np.ones(m, dtype=bool)
    rows: list[tuple[np.ndarray, ...]] = []
    steps = int(np.ceil(HORIZON / ctl.period))
    fields = [getattr(swerve, f.name) for f in dataclasses.fields(Swerve)]
    for k in range(steps):
        t = k * ctl.period
        act = np.flatnonzero(running)
        if not len(act):
            break
        sw = Swerve(*(f[act] for f in fields))  # only the runs still going are integrated
        xa = x[act]
        u, accel = _control(model, ctl, sw, xa, t)
        peak[act] = np.maximum(peak[act], -accel)
        if trace:
            full = np.zeros((m, 2))
            full[act] = u
            rows.append(_row(x, full, running))
        xa = integrate(xa, u, sw.mu, car, ctl.step, sub)
        x[act] = xa
        t += ctl.period
        # the boxes: the car's corners against the obstacle, both along the road
        c, s = np.cos(xa[:, 4]), np.sin(xa[:, 4])
        px = xa[:, 0:1] + c[:, None] * corners[:, 0] - s[:, None] * corners[:, 1]
        py = xa[:, 1:2] + s[:, None] * corners[:, 0] + c[:, None] * corners[:, 1]
        o_near = near[act] + sw.obstacle_speed * t
        o_far = o_near + sw.obstacle_length
        front, back = px.max(axis=1), px.min(axis=1)
        overlap = (front >= o_near) & (back <= o_far)
        inner = np.where(side[act, None] >= 0, py, -py).min(axis=1)  # the side facing it
        lateral = inner - sw.obstacle_half_width - sw.clearance
        gap[act] = np.where(overlap, np.minimum(gap[act], lateral), gap[act])
        sideslip[act] = np.maximum(sideslip[act], np.degrees(np.abs(xa[:, 6])))
        ratio = np.abs(xa[:, 5]) * xa[:, 3] / (sw.mu * G)
        yaw_ratio[act] = np.where(
            xa[:, 3] > YAW_SPEED, np.maximum(yaw_ratio[act], ratio), yaw_ratio[act]
        )
        newly = (back > o_far) & ~np.isfinite(passed_at[act])
        passed_at[act] = np.where(newly, t, passed_at[act])
        settling = t >= passed_at[act] + rule.settle_time
        error = np.abs(xa[:, 1] - sw.offset)
        settle[act] = np.where(settling, np.maximum(settle[act], error), settle[act])
        going = (xa[:, 3] > STOPPED) & (t < passed_at[act] + rule.settle_time + HOLD)
        # a car that stops before its settled window ends stays where it stopped: that error
        # holds for the rest of the window (else a run ending early was never checked)
        stopped = (xa[:, 3] <= STOPPED) & np.isfinite(passed_at[act])
        settle[act] = np.where(stopped, np.maximum(settle[act], error), settle[act])
        if not trace:  # a run that has failed a rule ends there
            going &= (gap[act] >= 0) & (sideslip[act] <= rule.sideslip_max)
            going &= yaw_ratio[act] <= rule.yaw_rate_factor
        going &= sideslip[act] < 90  # a spun car's run ends
        running[act] = going
    passed = np.isfinite(passed_at)
    settle = np.where(passed, settle, np.inf)
    passes = (
        passed
        & (gap >= 0)
        & (sideslip <= rule.sideslip_max)
        & (yaw_ratio <= rule.yaw_rate_factor)
        & (settle <= rule.settle_error)
    )
    outcome = Outcome(gap, sideslip, yaw_ratio, settle, passed, peak, passes)
    if not trace:
        return outcome, None
    rows.append(_row(x, np.zeros((m, 2)), np.zeros(m, dtype=bool)))  # each run's last state
    cols = [np.stack(c) for c in zip(*rows, strict=True)]
    time = np.arange(len(rows)) * ctl.period
    return outcome, Trace(time, *cols)


def _row(x: np.ndarray, u: np.ndarray, running: np.ndarray) -> tuple[np.ndarray, ...]:
    """One step of a :class:`Trace` from float64 [m, 9] states and [m, 2] commands, in its field
    order (copies: the states are written in place)."""
    columns = (x[:, 0], x[:, 1], x[:, 4], x[:, 3], x[:, 2], u[:, 1], u[:, 0])
    return (*(c.copy() for c in columns), running.copy(), x[:, 5].copy(), x[:, 6].copy())


def _control(
    model: DynamicsModel, ctl: Controller, swerve: Swerve, x: np.ndarray, t: float
) -> tuple[np.ndarray, np.ndarray]:
    """float64 [m, 2] inputs (steering velocity, acceleration) and [m] acceleration at time t."""
    car = model.car
    on = t >= swerve.latency
    v = np.maximum(x[:, 3], 0.1)
    xf = x[:, 0] + car.front_axle * np.cos(x[:, 4])
    yf = x[:, 1] + car.front_axle * np.sin(x[:, 4])
    y_ref, heading, curvature = reference(swerve, ctl.lateral_use, xf)
    error = (y_ref - yf) * np.cos(heading)
    delta = (
        (heading - x[:, 4])
        + np.arctan(ctl.gain * error / (ctl.softening + v))
        + np.arctan(car.wheelbase * curvature)
        + ctl.yaw_damping * (v * curvature - x[:, 5])
    )  # Stanley, Hoffmann et al. 2007, eq. 5, with the path's kinematic angle as feed-forward
    delta = np.clip(delta, -car.steering_max, car.steering_max)
    rate = np.clip((delta - x[:, 2]) / ctl.period, -swerve.steering_rate, swerve.steering_rate)
    lateral = np.maximum(np.abs(v * x[:, 5]), v**2 * np.abs(curvature))
    accel = -braking(model, swerve, lateral, np.asarray(on))
    u = np.stack([np.where(on, rate, 0.0), accel], axis=1)
    return u, accel
