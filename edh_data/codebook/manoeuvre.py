"""The swerve manoeuvre, as the steering model drives it: where it goes, when, and how.

Across the road: the target of each swerve (the neighbouring lane, or the shoulder beyond the
rightmost lane: :func:`targets`) and the obstacle's width (:func:`obstacle_width`). In time: when
the gap closes under braking (:func:`closing_time`), when the lane change's sinusoid starts after
the steering ramp (:func:`sinusoid_start`), the latest start of a swerve that still clears
(:func:`time_to_steer`), and the path the car traces (:func:`swerve_path`). The model these make,
with its sources, and its evaluation over the friction circle's splits and over scenarios, are in
:mod:`edh_data.codebook.steering`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from edh_data.codebook.vehicle import BrakingModel, SteeringModel

INF = 1e9
"""Stands for "never" (the gap never closes), s."""


def closing_time(
    gap: np.ndarray, c: np.ndarray, v: np.ndarray, a: np.ndarray, delay: float
) -> np.ndarray:
    """float64 [...]: when a gap closes, braking at a after ``delay`` s (arrays broadcast).

    Closing speed c, car speed v: braking lowers the closing speed until the car stops or matches
    the obstacle (after t_stop = min(c, v) / a); an oncoming obstacle then keeps closing at c - v.
    """
    c = np.maximum(c, 1e-9)
    left = gap - c * delay
    a = np.maximum(a, 1e-9)
    t_stop = np.minimum(c, v) / a
    closed = c * t_stop - a * t_stop**2 / 2  # the gap's fall while braking
    root = np.sqrt(np.maximum(c**2 - 2 * a * left, 0.0))
    during = (c - root) / a  # c t - a t^2 / 2 = left
    rest = c - v
    after = np.where(rest > 0, t_stop + (left - closed) / np.maximum(rest, 1e-9), INF)
    t = np.where(left <= closed, during, after)
    return np.where(left <= 0, gap / c, delay + t)


def sinusoid_start(
    braking: BrakingModel,
    steering: SteeringModel,
    speed: np.ndarray,
    a_x: np.ndarray,
    a_y: np.ndarray,
) -> np.ndarray:
    """float64 (broadcast): t_s, the start of the lane change's sinusoid, s after the hazard: the
    middle of the steering ramp to delta_0 = atan(L a_y / v^2) at ``steering_rate``, v being the
    speed then (braking at a_x from ``braking.latency``). Two fixed-point steps: t_s moves v."""
    start = np.full(np.broadcast(speed, a_x, a_y).shape, steering.latency)
    for _ in range(2):
        v = np.maximum(speed - a_x * np.maximum(start - braking.latency, 0.0), 0.1)
        delta = np.arctan(steering.wheelbase * a_y / v**2)
        start = steering.latency + delta / steering.steering_rate / 2
    return start


def time_to_steer(
    c: np.ndarray,
    v: np.ndarray,
    d: np.ndarray,
    a_x: np.ndarray,
    a_y: np.ndarray,
    periods: list[np.ndarray],
    offset: np.ndarray,
    need: np.ndarray,
    ramp: np.ndarray,
) -> np.ndarray:
    """float64 [n, 2]: the latest start, from now, of a swerve (braking and steering together
    under the best split, the sinusoid, of ``periods`` [n, K] per side, ``ramp`` [n, K] s after
    the steering starts) that still ends the gap ``need`` aside; -INF where the target cannot."""
    out = []
    for side in range(offset.shape[1]):
        big_d, y, period = offset[:, side : side + 1], need[:, side : side + 1], periods[side]
        ratio = np.clip(1 - 2 * y / big_d, -1.0, 1.0)
        t_y = ramp + period / np.pi * np.arccos(ratio)  # y(t_y) = y_need on the sinusoid
        t_y = np.where(y <= big_d, t_y, INF)
        stop = np.minimum(c, v)[:, None] / np.maximum(a_x, 1e-9)
        t = np.minimum(t_y, stop)
        closed = c[:, None] * t - a_x * t**2 / 2  # the gap's fall during the manoeuvre
        rest = np.maximum(c - v, 0.0)[:, None] * np.maximum(t_y - stop, 0.0)
        latest = (d[:, None] - closed - rest) / np.maximum(c, 1e-9)[:, None]
        steers = (t_y <= stop) & (a_y > 0)  # a swerve, not braking that matched speeds first
        out.append(np.where(steers, latest, -INF).max(axis=1))
    return np.stack(out, axis=1)


def swerve_path(
    speed: float,
    deceleration: float,
    latency: float,
    start: float,
    duration: float,
    offset: float,
    times: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """float64 [T] distance travelled and lateral offset (m) at float64 [T] ``times`` (s) of the
    model's swerve: braking at ``deceleration`` after ``latency`` until the car stops, and the
    sinusoid of ``offset`` m over ``duration`` s from ``start`` (``duration`` 0: no lane change)."""
    t = np.asarray(times, np.float64)
    braking = np.clip(t - latency, 0.0, speed / max(deceleration, 1e-9))
    x = speed * np.minimum(t, latency) + speed * braking - deceleration * braking**2 / 2
    if duration <= 0:
        return x, np.zeros_like(t)
    phase = np.clip((t - start) / duration, 0.0, 1.0)
    return x, offset / 2 * (1 - np.cos(np.pi * phase))


def targets(
    steering: SteeringModel, index_from_left: np.ndarray, n_lanes: np.ndarray, width: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """float64 [n, 2] lane-change offset and target width for int [n] lane index and count and
    float [n] lane width (m): the neighbouring lane (the oncoming lane, as wide, beyond the
    leftmost), or the shoulder beyond the rightmost lane."""
    w = np.asarray(width, np.float64)
    rightmost = np.asarray(index_from_left) == np.asarray(n_lanes) - 1
    shoulder = steering.shoulder_width
    right_offset = np.where(rightmost, w / 2 + shoulder / 2, w)
    right_width = np.where(rightmost, shoulder, w)
    return np.stack([w, right_offset], axis=1), np.stack([w, right_width], axis=1)


def obstacle_width(steering: SteeringModel, kinds: Sequence[str]) -> np.ndarray:
    """float64 [n]: each obstacle kind's width, NaN for a lane-wide one (or kind ``none``)."""
    out = []
    for kind in kinds:
        body = getattr(steering.obstacles, kind, None)
        out.append(np.nan if body is None or body.width == "lane" else float(body.width))
    return np.array(out, dtype=np.float64)
