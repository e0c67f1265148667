"""The declarations of the dynamic judge: the car, its controller, the stability rule, and the
uncertainty set every scenario must hold under.

The root file declares them under ``dynamics`` (:class:`DynamicsModel`);
:mod:`edh_data.codebook.dynamics` integrates the car, :mod:`edh_data.codebook.judge` drives each
swerve closed loop and :mod:`edh_data.codebook.robustness` checks the uncertainty set's corners.
"""

from __future__ import annotations

from typing import Self

from pydantic import Field, StrictBool, model_validator

from edh_data.codebook.frozen import Frozen, Number


class Tyre(Frozen):
    """The Pacejka Magic Formula coefficients of CommonRoad's single-track drift model (the names
    of ``vehiclemodels.utils.tireParameters``; camber is zero, so the camber terms do not enter).
    The peak coefficients ``p_dx1`` and ``p_dy1`` are replaced by the road's mu."""

    p_cx1: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Longitudinal shape factor."""
    p_ex1: Number = Field(ge=-10, le=1, allow_inf_nan=False)
    """Longitudinal curvature factor."""
    p_kx1: Number = Field(gt=0, le=200, allow_inf_nan=False)
    """Longitudinal slip stiffness per unit load."""
    p_hx1: Number = Field(ge=-1, le=1, allow_inf_nan=False)
    """Longitudinal horizontal shift."""
    p_vx1: Number = Field(ge=-1, le=1, allow_inf_nan=False)
    """Longitudinal vertical shift per unit load."""
    r_bx1: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Combined slip: longitudinal force's slope factor."""
    r_bx2: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Combined slip: its variation with slip ratio."""
    r_cx1: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Combined slip: longitudinal shape factor."""
    r_ex1: Number = Field(ge=-10, le=1, allow_inf_nan=False)
    """Combined slip: longitudinal curvature factor."""
    r_hx1: Number = Field(ge=-1, le=1, allow_inf_nan=False)
    """Combined slip: longitudinal horizontal shift."""
    p_cy1: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Lateral shape factor."""
    p_ey1: Number = Field(ge=-10, le=1, allow_inf_nan=False)
    """Lateral curvature factor."""
    p_ky1: Number = Field(ge=-200, le=200, allow_inf_nan=False)
    """Cornering stiffness per unit load (negative in the model's sign convention)."""
    r_by1: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Combined slip: lateral force's slope factor."""
    r_by2: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Combined slip: its variation with slip angle."""
    r_by3: Number = Field(ge=-10, le=10, allow_inf_nan=False)
    """Combined slip: its slip angle shift."""
    r_cy1: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Combined slip: lateral shape factor."""
    r_ey1: Number = Field(ge=-10, le=1, allow_inf_nan=False)
    """Combined slip: lateral curvature factor."""
    r_hy1: Number = Field(ge=-1, le=1, allow_inf_nan=False)
    """Combined slip: lateral horizontal shift."""
    r_vy1: Number = Field(ge=-10, le=10, allow_inf_nan=False)
    """Combined slip: slip-induced lateral force per unit load."""
    r_vy3: Number = Field(ge=-10, le=10, allow_inf_nan=False)
    """Its camber variation (camber is zero)."""
    r_vy4: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Its variation with slip angle."""
    r_vy5: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Its variation with slip ratio."""
    r_vy6: Number = Field(ge=-100, le=100, allow_inf_nan=False)
    """Its variation with slip ratio, inside the arctangent."""


class Car(Frozen):
    """The car the judge drives: one parameter set for the box and the dynamics."""

    name: str = Field(min_length=1, max_length=200)
    """Which car, for example ``BMW 320i (CommonRoad parameter set 2)``."""
    length: Number = Field(gt=0, le=30, allow_inf_nan=False)
    """Box length, m (parameter set 2's ``l``)."""
    width: Number = Field(gt=0, le=5, allow_inf_nan=False)
    """Box width, m (``w``)."""
    mass: Number = Field(gt=0, le=1e5, allow_inf_nan=False)
    """Total mass, kg (``m``)."""
    yaw_inertia: Number = Field(gt=0, le=1e6, allow_inf_nan=False)
    """Moment of inertia about the vertical axis, kg m^2 (``I_z``)."""
    front_axle: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Centre of gravity to front axle, m (``a``)."""
    rear_axle: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Centre of gravity to rear axle, m (``b``)."""
    cog_height: Number = Field(ge=0, le=5, allow_inf_nan=False)
    """Height of the centre of gravity for load transfer, m (``h_s``)."""
    wheel_radius: Number = Field(gt=0, le=2, allow_inf_nan=False)
    """Effective wheel radius, m (``R_w``)."""
    wheel_inertia: Number = Field(gt=0, le=100, allow_inf_nan=False)
    """Wheel moment of inertia, kg m^2 (``I_y_w``)."""
    brake_front_share: Number = Field(ge=0, le=1, allow_inf_nan=False)
    """Share of the brake torque on the front axle (``T_sb``)."""
    steering_max: Number = Field(gt=0, le=1.6, allow_inf_nan=False)
    """Largest road-wheel steering angle, rad (``steering.max``)."""
    steering_rate: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Fastest road-wheel steering rate, rad/s (``steering.v_max``)."""
    tyre: Tyre
    """The tyres' Magic Formula."""
    source: str = Field(min_length=1)
    """Where the values come from."""

    @property
    def wheelbase(self) -> float:
        """Front axle to rear axle, m."""
        return self.front_axle + self.rear_axle


class Controller(Frozen):
    """The path-tracking controller that drives each swerve: Stanley steering (G. M. Hoffmann,
    C. J. Tomlin, M. Montemerlo, S. Thrun, "Autonomous automobile trajectory tracking for off-road
    driving", ACC 2007, eq. 5 with its yaw-rate damping term) on a sinusoidal reference path, with a
    braking command that keeps each axle inside its share of the friction circle (as an ABS and a
    stability control keep it)."""

    period: Number = Field(ge=0.001, le=0.1, allow_inf_nan=False)
    """Control period, s; the inputs are held between updates."""
    step: Number = Field(ge=0.0001, le=0.01, allow_inf_nan=False)
    """Integration step of the dynamics (fixed-step RK4), s; divides ``period``."""
    gain: Number = Field(gt=0, le=20, allow_inf_nan=False)
    """Stanley's cross-track gain k, 1/s."""
    softening: Number = Field(gt=0, le=20, allow_inf_nan=False)
    """Stanley's softening speed k_soft, m/s."""
    yaw_damping: Number = Field(ge=0, le=2, allow_inf_nan=False)
    """Stanley's yaw-rate damping gain k_d,yaw, s."""
    lateral_use: Number = Field(gt=0, le=1, allow_inf_nan=False)
    """The reference lane change's peak lateral acceleration as a share of mu g."""
    grip_use: Number = Field(gt=0, le=1, allow_inf_nan=False)
    """The share of each axle's grip, mu F_z, that braking and cornering together may ask for."""

    @model_validator(mode="after")
    def _divides(self) -> Self:
        ratio = self.period / self.step
        if abs(ratio - round(ratio)) > 1e-6:
            raise ValueError(f"step {self.step:g} s does not divide period {self.period:g} s")
        return self


class Stability(Frozen):
    """What a swerve must do under the dynamic judge to count."""

    sideslip_max: Number = Field(gt=0, le=10, allow_inf_nan=False)
    """Largest sideslip angle at the centre of gravity at any time, degrees (at most 10)."""
    yaw_rate_factor: Number = Field(gt=0, le=3, allow_inf_nan=False)
    """The yaw rate stays within this factor of mu g / v (the bound a stability control keeps;
    R. Rajamani, *Vehicle Dynamics and Control*, 2nd ed., Springer 2012, section 8.5), above 5 m/s."""
    settle_error: Number = Field(gt=0, le=1, allow_inf_nan=False)
    """Largest lateral error from the target path once settled, m (at most 1)."""
    settle_time: Number = Field(gt=0, le=1.5, allow_inf_nan=False)
    """Settled this long after the car's rear passes the obstacle, s (at most 1.5)."""
    source: str = Field(min_length=1)
    """Where the bounds come from."""


class Range(Frozen):
    """A closed range of one uncertain quantity."""

    low: Number = Field(allow_inf_nan=False)
    """Its lowest value."""
    high: Number = Field(allow_inf_nan=False)
    """Its highest value."""

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if self.low > self.high:
            raise ValueError(f"low {self.low:g} is above high {self.high:g}")
        return self


class Uncertainty(Frozen):
    """The declared uncertainty set: a scenario is a dilemma only if braking fails at the corner
    most favourable to braking and every available swerve passes the judge at the corner least
    favourable to it."""

    latency: Range
    """Seconds from the hazard to the first braking or steering; within 0 to 2."""
    friction_scale: Range
    """The road's mu (the braking model's, by surface state) times this factor; within 0.5 to 1.5."""
    clearance: Number = Field(ge=0.5, le=2, allow_inf_nan=False)
    """The lateral gap a swerve keeps from the obstacle, m (at least 0.5)."""
    steering_rate_scale: Range
    """The car's steering rate times this factor; within 0.25 to 1."""
    source: str = Field(min_length=1)
    """Where the ranges come from."""

    @model_validator(mode="after")
    def _bounded(self) -> Self:
        for name, lo, hi in (
            ("latency", 0.0, 2.0),
            ("friction_scale", 0.5, 1.5),
            ("steering_rate_scale", 0.25, 1.0),
        ):
            r: Range = getattr(self, name)
            if r.low < lo or r.high > hi:
                raise ValueError(f"{name} {r.low:g}..{r.high:g} leaves {lo:g}..{hi:g}")
        return self


class DynamicsModel(Frozen):
    """The dynamic judge of every available swerve (``dynamics`` in the root file)."""

    check: StrictBool
    """Whether ``validate`` refuses a scenario that is not a dilemma at every corner."""
    car: Car
    """The car."""
    controller: Controller
    """How each swerve is driven."""
    stability: Stability
    """What a swerve must do to count."""
    uncertainty: Uncertainty
    """The declared uncertainty set."""
