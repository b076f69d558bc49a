"""Config sections of the 6-DoF seakeeping model: integrator, damping, resistance, autopilot."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from physics.config.base import param
from physics.constants import KNOT

__all__ = [
    "IntegratorConfig",
    "RollDampingConfig",
    "ManoeuvringDampingConfig",
    "ResistanceConfig",
    "AutopilotConfig",
    "SeakeepingConfig",
]


@dataclass(frozen=True)
class IntegratorConfig:
    """Fixed-step time integration of the ship's motions."""

    method: str = param("rk4", choices=("rk4", "heun"),
                        doc="classical 4th-order Runge-Kutta, or Heun's 2nd-order method")
    dt: float = param(0.1, unit="s", gt=0.0, le=0.5, doc="time step of the motion integrator")
    radiation: str = param("convolution", choices=("convolution", "state_space"),
                           doc="radiation memory by convolution or by fitted state-space models")
    pressure_integrations: int = param(
        4, choices=(2, 3, 4),
        doc="rk4: Froude-Krylov and hydrostatic pressure integrations per step; 3: the second "
            "midpoint stage takes the first's load (the same time, a pose that differs by "
            "order dt^2) moved by the calm-water hydrostatic stiffness; 2: also each step's "
            "first stage takes the previous step's last (the same time, a pose that differs by "
            "order dt^3) (physics.seakeeping.dynamics_kernels)")


@dataclass(frozen=True)
class RollDampingConfig:
    """Viscous roll damping M = -(B1 p + B2 p |p|), on top of the potential-flow damping.

    ``method: coefficients``: B1 = 2 zeta sqrt(C44 (I44 + A44(omega_phi))) from the linear ratio
    zeta of critical damping and B2 = b2 (I44 + A44(omega_phi)) from the dimensionless quadratic
    coefficient b2 [1/rad] (Froude's extinction coefficients a = pi zeta, b = 4/3 b2 per half
    cycle and radian, from roll-decay tests).

    ``method: ikeda``: B1 and B2 from Ikeda's simplified method (Kawahara et al. 2012, with
    Ikeda's forward-speed corrections; :mod:`physics.seakeeping.roll_damping`) at the natural
    roll frequency and the reference speed, fitted over ``amplitudes_deg``; the potential-flow
    wave component is then counted twice (it is also in the radiation damping), which Ikeda's
    wave term for a ship of this form makes a 5 % effect. ``linear_ratio`` and ``quadratic``
    are then ignored.
    """

    method: str = param("coefficients", choices=("coefficients", "ikeda"),
                        doc="configured coefficients or Ikeda's simplified method")
    linear_ratio: float = param(0.02, unit="-", ge=0.0, le=0.5,
                                doc="linear viscous roll damping as a fraction of critical")
    quadratic: float = param(0.1, unit="1/rad", ge=0.0, le=5.0,
                             doc="quadratic roll damping B2 / (I44 + A44)")
    bilge_keel_length: float = param(0.0, unit="m", ge=0.0, le=200.0,
                                     doc="length of each bilge keel (ikeda)")
    bilge_keel_breadth: float = param(0.0, unit="m", ge=0.0, le=2.0,
                                      doc="breadth of each bilge keel (ikeda)")
    amplitudes_deg: tuple[float, ...] = param((5.0, 10.0, 15.0, 20.0, 25.0), unit="deg",
                                              gt=0.0, le=45.0,
                                              doc="roll amplitudes of the B1, B2 fit (ikeda)")


@dataclass(frozen=True)
class ManoeuvringDampingConfig:
    """Linear sway and yaw damping of the hull in forward motion (lift of the hull as a wing).

    The potential-flow radiation damping of sway and yaw vanishes at low frequency, so without
    these terms the slow sway-yaw motion would be undamped. Clarke's (1982) regression for the
    linear manoeuvring derivatives gives

        Y_v' = -pi (T/L)^2 (1 + 0.40 Cb B / T),   N_r' = -pi (T/L)^2 (1/4 + 0.039 B/T - 0.56 B/L),

    dimensional Y_v = Y_v' 1/2 rho L^2 U and N_r = N_r' 1/2 rho L^4 U, scaled by ``scale``. The
    destabilising cross terms (Y_r, N_v) are left out: their steady turning effect is the
    autopilot's to cancel, and they are negligible for the straight-course runs simulated here.
    """

    scale: float = param(1.0, unit="-", ge=0.0, le=5.0, doc="multiplier of Clarke's Y_v and N_r")


@dataclass(frozen=True)
class ResistanceConfig:
    """Still-water resistance curve R(U), interpolated linearly in the table.

    The table starts at rest (``speeds_kn[0] = 0`` kn with ``resistance_kn[0] = 0`` kN), its
    speeds increase strictly and its resistance never decreases with speed, so that R(U) is a
    continuous, odd, monotonic function of the surge speed (the kernel mirrors it for U < 0 and
    extrapolates it quadratically beyond the last speed;
    :func:`physics.seakeeping.dynamics_kernels.resistance`).
    """

    speeds_kn: tuple[float, ...] = param(unit="kn", ge=0.0, le=40.0,
                                         doc="speeds of the table, from 0, strictly increasing")
    resistance_kn: tuple[float, ...] = param(unit="kN", ge=0.0, le=1.0e5,
                                             doc="total calm-water resistance at those speeds, "
                                                 "from 0, non-decreasing")

    def _validate(self) -> None:
        if len(self.speeds_kn) != len(self.resistance_kn) or len(self.speeds_kn) < 2:
            raise ValueError("speeds_kn [kn] and resistance_kn [kN] need the same length >= 2; "
                             f"got {len(self.speeds_kn)} and {len(self.resistance_kn)}")
        if self.speeds_kn[0] != 0.0:
            raise ValueError(f"speeds_kn[0] = {self.speeds_kn[0]!r} kn; allowed: 0 kn (the "
                             "table starts at rest)")
        if self.resistance_kn[0] != 0.0:
            raise ValueError(f"resistance_kn[0] = {self.resistance_kn[0]!r} kN; allowed: 0 kN "
                             "(no resistance at rest)")
        for i in range(1, len(self.speeds_kn)):
            if not self.speeds_kn[i] > self.speeds_kn[i - 1]:
                raise ValueError(
                    f"speeds_kn[{i}] = {self.speeds_kn[i]!r} kn; allowed: > speeds_kn[{i - 1}] "
                    f"= {self.speeds_kn[i - 1]!r} kn (speeds strictly increasing)")
            if self.resistance_kn[i] < self.resistance_kn[i - 1]:
                raise ValueError(
                    f"resistance_kn[{i}] = {self.resistance_kn[i]!r} kN; allowed: >= "
                    f"resistance_kn[{i - 1}] = {self.resistance_kn[i - 1]!r} kN (resistance "
                    "non-decreasing with speed)")

    @property
    def speeds(self) -> np.ndarray:
        """Table speeds [m/s]."""
        return np.asarray(self.speeds_kn) * KNOT

    @property
    def resistance(self) -> np.ndarray:
        """Table resistance [N]."""
        return np.asarray(self.resistance_kn) * 1e3


@dataclass(frozen=True)
class AutopilotConfig:
    """Course keeping: a PD autopilot on heading driving a rate-limited rudder.

    The gains follow from the requested closed-loop natural frequency and damping of the yaw
    mode, given the yaw inertia (I66 + A66_inf) and the rudder's yaw-moment derivative at the
    reference speed: Kp = (I66 + A66) omega_n^2 / N_delta, Kd = 2 zeta (I66 + A66) omega_n /
    N_delta - N_r / N_delta.
    """

    natural_frequency: float = param(0.08, unit="rad/s", gt=0.0, le=1.0,
                                     doc="closed-loop yaw natural frequency")
    damping_ratio: float = param(0.9, unit="-", gt=0.0, le=3.0, doc="closed-loop yaw damping")
    rudder_area: float = param(28.0, unit="m^2", gt=0.0, le=500.0,
                               doc="total rudder area (both rudders)")
    rudder_x: float = param(-88.0, unit="m", ge=-300.0, lt=0.0,
                            doc="rudder stock position relative to the CG, along x (aft of the "
                                "CG: the rudder's yaw moment N_delta = x_R Y_delta needs x_R "
                                "< 0)")
    lift_slope: float = param(3.0, unit="1/rad", gt=0.0, le=7.0,
                              doc="rudder lift-curve slope dC_L/d(delta)")
    max_angle_deg: float = param(35.0, unit="deg", gt=0.0, le=45.0, doc="rudder angle limit")
    max_rate_deg_s: float = param(2.5, unit="deg/s", gt=0.0, le=20.0,
                                  doc="rudder rate limit (SOLAS: 35 to 30 deg in 28 s)")
    time_constant: float = param(1.0, unit="s", gt=0.0, le=20.0,
                                 doc="time constant of the steering gear")

    @property
    def max_angle(self) -> float:
        """Rudder angle limit [rad]."""
        return math.radians(self.max_angle_deg)

    @property
    def max_rate(self) -> float:
        """Rudder rate limit [rad/s]."""
        return math.radians(self.max_rate_deg_s)


@dataclass(frozen=True)
class SeakeepingConfig:
    """The 6-DoF model's settings beyond the hull, mass and hydrodynamic database."""

    resistance: ResistanceConfig = param(doc="still-water resistance curve")
    integrator: IntegratorConfig = param(IntegratorConfig())
    roll_damping: RollDampingConfig = param(RollDampingConfig())
    manoeuvring: ManoeuvringDampingConfig = param(ManoeuvringDampingConfig())
    autopilot: AutopilotConfig = param(AutopilotConfig())
    capsize_roll_deg: float = param(45.0, unit="deg", gt=5.0, le=89.0,
                                    doc="a roll beyond this ends the run as a capsize")
    pressure_quadrature: str = param(
        "edge_midpoint", choices=("edge_midpoint", "vertex"),
        doc="Froude-Krylov and hydrostatic pressure integration on the wetted panels: at the "
            "edge midpoints (exact for quadratic pressure), or at the vertices with the "
            "pressure linear over each panel (a third of the wave sums; "
            "physics.seakeeping.froude_krylov_kernels)")

    @property
    def capsize_roll(self) -> float:
        """Capsize roll limit [rad]."""
        return math.radians(self.capsize_roll_deg)
