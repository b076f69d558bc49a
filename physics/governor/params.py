"""Build the governor's flat parameter array from its config."""

from __future__ import annotations

import math

import numpy as np

from physics.config.governor import GovernorConfig
from physics.constants import BAR, RPM
from physics.governor import kernels as K

__all__ = ["build_governor_params", "with_gains"]

def _check_gain(name, value, unit):
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(
            f"governor {name} = {value!r} [{unit}] has the wrong sign: more fuel must answer a "
            f"speed below the setpoint, so {name} must be > 0 [{unit}]")


def build_governor_params(cfg: GovernorConfig, rated_speed: float) -> np.ndarray:
    """Flat governor parameters (layout ``G_P_*`` in :mod:`physics.governor.kernels`).

    Parameters
    ----------
    cfg : GovernorConfig
        Gains and limiters.
    rated_speed : float
        Engine rated speed [rad/s]; normalises the speed error.

    Raises
    ------
    ValueError
        For gains that are not positive (wrong sign) or a non-positive rated speed.
    """
    _check_gain("kp", cfg.kp, "-")
    _check_gain("ki", cfg.ki, "1/s")
    if not rated_speed > 0.0:
        raise ValueError(f"rated_speed = {rated_speed!r} [rad/s] must be > 0")
    p = np.zeros(K.G_N_PARAMS)
    p[K.G_P_KP] = cfg.kp
    p[K.G_P_KI] = cfg.ki
    p[K.G_P_RATE] = cfg.setpoint_rate_rpm_per_s * RPM
    p[K.G_P_SP_MIN] = cfg.setpoint_min_rpm * RPM
    p[K.G_P_SP_MAX] = cfg.setpoint_max_rpm * RPM
    p[K.G_P_RACK_MIN] = cfg.rack_min
    p[K.G_P_RACK_MAX] = cfg.rack_max
    p[K.G_P_OMEGA_REF] = rated_speed
    n_s = len(cfg.smoke_charge_air_bar)
    n_t = len(cfg.torque_speed_rpm)
    p[K.G_P_SMOKE_N] = n_s
    p[K.G_P_TORQUE_N] = n_t
    p[K.G_P_SMOKE_X:K.G_P_SMOKE_X + n_s] = np.asarray(cfg.smoke_charge_air_bar) * BAR
    p[K.G_P_SMOKE_Y:K.G_P_SMOKE_Y + n_s] = cfg.smoke_max_rack
    p[K.G_P_TORQUE_X:K.G_P_TORQUE_X + n_t] = np.asarray(cfg.torque_speed_rpm) * RPM
    p[K.G_P_TORQUE_Y:K.G_P_TORQUE_Y + n_t] = cfg.torque_max_rack
    return p


def with_gains(params: np.ndarray, kp: float, ki: float) -> np.ndarray:
    """A copy of governor ``params`` with other PI gains (checked like the config's)."""
    _check_gain("kp", kp, "-")
    _check_gain("ki", ki, "1/s")
    q = params.copy()
    q[K.G_P_KP] = kp
    q[K.G_P_KI] = ki
    return q
