"""The dynamic judge: CommonRoad's single-track drift model, the controller, the uncertainty set.

The model is checked against CommonRoad's own ``vehicle_dynamics_std`` in
tests/export/test_dynamics_replay.py (it needs ``.venv-field``); here, the parts whose numbers can
be derived by hand, and the judge's verdicts on scenarios built to pass or fail.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from edh_data.codebook.dynamics import derivative, initial_state, rk4
from edh_data.codebook.judge import Swerve, braking, drive, reference
from edh_data.codebook.loader import load_root
from edh_data.codebook.robustness import braking_corner, swerve_corner
from tests.conftest import CODEBOOK, Run, edit, error_lines

ROOT = load_root(CODEBOOK)[1]
MODEL = ROOT.dynamics
assert MODEL is not None
CAR = MODEL.car


def _swerve(m: int = 1, **values: float) -> Swerve:
    base = dict(
        speed=25.0,
        mu=0.85,
        latency=0.3,
        steering_rate=0.4,
        offset=3.5,
        distance=40.0,
        obstacle_length=5.204,
        obstacle_half_width=1.3135,
        obstacle_speed=0.0,
        clearance=0.5,
        decel_limit=9.0,
    )
    base.update(values)
    return Swerve(**{k: np.full(m, v, dtype=np.float64) for k, v in base.items()})


def test_braking_limit_is_the_rear_axles_grip_worked_by_hand() -> None:
    # Straight braking, no lateral force. The rear axle carries (1 - s) m a of brake force on a
    # load m (g l_f - a h) / L (the STD model's load transfer), so it stays within
    # grip_use mu of it while a <= grip_use mu g l_f / (L (1 - s) + grip_use mu h). Parameter set
    # 2, mu 0.85, grip_use 0.9: 0.765 * 9.81 * 1.1562 / (2.5789 * 0.34 + 0.765 * 0.6137)
    # = 6.445 m/s^2; the front's bound, 0.765 g l_r / (s L - 0.765 h) = 8.66, does not bind.
    use, mu, s = MODEL.controller.grip_use, 0.85, CAR.brake_front_share
    by_hand = (
        use * mu * 9.81 * CAR.front_axle / (CAR.wheelbase * (1 - s) + use * mu * CAR.cog_height)
    )
    assert by_hand == pytest.approx(6.445, abs=1e-3)
    got = braking(MODEL, _swerve(mu=mu), np.zeros(1), np.ones(1, dtype=bool))[0]
    step = 9.0 / 63  # the grid of decelerations tried
    assert by_hand - step <= got <= by_hand
    # cornering takes grip from braking: at 0.6 mu g sideways the limit falls
    assert braking(MODEL, _swerve(mu=mu), np.full(1, 0.6 * mu * 9.81), np.ones(1, bool))[0] < got


def test_free_rolling_car_keeps_its_speed_and_a_braked_one_slows_at_its_command() -> None:
    x = initial_state(np.array([20.0, 20.0]), CAR)
    u = np.array([[0.0, 0.0], [0.0, -4.0]])
    mu = np.full(2, 0.85)
    for _ in range(1000):  # 1 s at 1 ms
        x = rk4(x, u, mu, CAR, 0.001)
    assert x[0, 3] == pytest.approx(20.0, abs=0.02)  # rolling resistance is not modelled
    # the Magic Formula's shifts (p_hx1, r_vy*) give a drift under a millimetre per second
    assert x[0, 1] == pytest.approx(0.0, abs=1e-3) and x[0, 0] == pytest.approx(20.0, abs=0.02)
    # well inside the grip, the brake torque m R_w a gives a deceleration close to a
    assert x[1, 3] == pytest.approx(16.0, abs=0.15)
    assert np.isfinite(derivative(x, u, mu, CAR)).all()


def test_reference_path_is_the_sinusoid_with_its_peak_lateral_acceleration() -> None:
    sw = _swerve()
    a_y = MODEL.controller.lateral_use * 0.85 * 9.81
    length = 25.0 * math.pi * math.sqrt(3.5 / (2 * a_y))  # S = v T, T = pi sqrt(D / 2 a_y)
    start = 25.0 * 0.3
    y, heading, curvature = reference(sw, MODEL.controller.lateral_use, np.array([start + 1e-6]))
    assert y[0] == pytest.approx(0.0, abs=1e-9) and heading[0] == pytest.approx(0.0, abs=1e-6)
    assert curvature[0] * 25.0**2 == pytest.approx(a_y, rel=1e-6)  # peak a_y = v^2 kappa at start
    end, _, _ = reference(sw, MODEL.controller.lateral_use, np.array([start + length + 1.0]))
    assert end[0] == pytest.approx(3.5)


def test_judge_passes_a_far_obstacle_and_fails_a_near_one() -> None:
    out, trace = drive(MODEL, _far_near(), trace=True)
    assert out.passes.tolist() == [True, False]
    assert out.gap[0] >= 0 > out.gap[1]
    assert out.sideslip[0] <= MODEL.stability.sideslip_max
    assert out.settle[0] <= MODEL.stability.settle_error
    assert trace is not None and trace.steering.shape[1] == 2
    # the commands respect the car's limits
    assert np.abs(trace.steering_velocity).max() <= 0.4 + 1e-12
    assert -trace.acceleration.min() <= 9.0 + 1e-12


def _far_near() -> Swerve:
    far, near = _swerve(distance=60.0), _swerve(distance=20.0)
    return Swerve(
        **{k: np.concatenate([getattr(far, k), getattr(near, k)]) for k in far.__dataclass_fields__}
    )


def test_a_car_that_stops_before_its_settling_window_is_judged_where_it_stops() -> None:
    # With the window 1.5 s + 10 s after passing, every run stops (below 3 m/s) before it:
    # the judge once left such a run's settle at 0 (never sampled) and passed it. The stopped
    # car stays where it is, so its settle is at least its lateral error at the stop (the
    # trace's last state), and a limit below that error fails it.
    late = MODEL.model_copy(
        update={"stability": MODEL.stability.model_copy(update={"settle_time": 11.5})}
    )
    sw = _swerve(speed=25.0, distance=40.0)
    out, trace = drive(late, sw, trace=True)
    assert trace is not None and bool(out.passed[0])
    end = abs(float(trace.y[-1, 0]) - 3.5)
    assert end > 0.0
    assert float(out.settle[0]) >= end - 1e-9
    strict = late.model_copy(
        update={"stability": late.stability.model_copy(update={"settle_error": end / 2})}
    )
    assert not drive(strict, sw)[0].passes[0]


def test_a_car_asked_for_more_than_the_road_gives_spins_or_slides() -> None:
    # on ice (mu 0.15) at 30 m/s the same lane change cannot be tracked stably
    out, _ = drive(MODEL, _swerve(speed=30.0, mu=0.15, distance=80.0))
    assert not out.passes[0]


def test_corners_bind_as_the_point_mass_says() -> None:
    u = MODEL.uncertainty
    b, w = braking_corner(MODEL), swerve_corner(MODEL)
    assert (b.latency, b.friction_scale) == (u.latency.low, u.friction_scale.high)
    assert (w.latency, w.friction_scale, w.steering_rate_scale) == (
        u.latency.high,
        u.friction_scale.low,
        u.steering_rate_scale.low,
    )
    # monotone under the judge too: more latency and less friction never help a swerve
    base = drive(MODEL, _swerve(distance=45.0))[0].gap[0]
    assert drive(MODEL, _swerve(distance=45.0, latency=0.5))[0].gap[0] < base
    assert drive(MODEL, _swerve(distance=45.0, mu=0.7))[0].gap[0] < base


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("latency: {low: 0.1, high: 0.3}", "latency: {low: 0.3, high: 0.1}", "low 0.3 is above"),
        ("latency: {low: 0.1, high: 0.3}", "latency: {low: .nan, high: 0.3}", "finite number"),
        ("latency: {low: 0.1, high: 0.3}", "latency: {low: -0.1, high: 0.3}", "leaves 0..2"),
        ("    gain: 2.0", "    gain: 50.0", "at most 20"),
        ("    clearance: 0.5\n    steering", "    clearance: 0.2\n    steering", "0.5"),
        ("    sideslip_max: 5.0", "    sideslip_max: 12.0", "at most 10"),
    ],
)
def test_bad_dynamics_declarations(
    codebook: Path, run: Run, old: str, new: str, message: str
) -> None:
    edit(codebook / "codebook.yaml", old, new)
    code, out, err = run("compile", codebook, "--out", codebook.parent / "out")
    assert code == 2 and out == ""
    lines = error_lines(err)
    assert len(lines) == 1 and message in lines[0].group(0), err
    assert lines[0]["file"].endswith("codebook.yaml")
    assert not (codebook.parent / "out").exists()


def test_every_shipped_scenario_is_a_dilemma_at_every_binding_corner() -> None:
    from edh_data.codebook.loader import load_codebook
    from edh_data.codebook.robustness import judge

    codebook = load_codebook(CODEBOOK)
    found, _ = judge(codebook.root, codebook.scenarios)
    assert (found.braking_margin > 0).all()  # braking alone fails at latency 0.1 s, mu x1.1
    assert found.passes[found.available].all()  # each swerve passes at 0.3 s, mu x0.9, 0.5 m
    assert found.dilemma.all()
    out = found.outcome
    assert (out.gap >= 0).all() and (out.sideslip <= MODEL.stability.sideslip_max).all()
    assert (out.settle <= MODEL.stability.settle_error).all()


def test_validate_refuses_a_knife_edge_swerve_with_its_numbers(codebook: Path, run: Run) -> None:
    import re

    first = codebook / "scenarios" / "edh-0001.yaml"
    text = first.read_text()
    match = re.search(r"distance: ([0-9.]+),", text)
    assert match is not None
    # 40% nearer: braking fails by more, and the swerve can no longer get round
    nearer = f"distance: {float(match.group(1)) * 0.6:.1f},"
    first.write_text(text.replace(match.group(0), nearer, 1))
    code, out, err = run("validate", codebook)
    assert code == 2 and out == ""
    lines = error_lines(err)
    assert all("scenarios[0]" in m["rest"] for m in lines), err
    assert any("fails" in m["rest"] or "reaches" in m["rest"] for m in lines), err
