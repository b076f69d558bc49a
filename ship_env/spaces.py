"""Observation table and action scaling of the ship environments.

Observations are measured quantities of the plant outputs (:mod:`physics.plant.layout`), each
scaled as ``(value - reference) / scale`` to order one, then clipped to ``[-clip, clip]``.
References are the calm-water settled values (or zero); scales are stated in
:data:`OBSERVATIONS`. An optional wave-radar preview adds the incident-wave elevation at
given distances ahead of the bow, divided by :data:`WAVE_SCALE`.
"""

from __future__ import annotations

import numpy as np

from physics.plant import layout as L
from ship_env import kernels as K

__all__ = ["OBSERVATIONS", "WAVE_SCALE", "observation_arrays", "action_scale", "action_names"]

WAVE_SCALE = 3.0
"""Scale of the wave-preview observations [m]."""


def _side(col: int, side: int) -> int:
    return L.O_SIDE + side * L.N_SIDE + col


# name: (output column, reference kind, scale kind, scale factor, unit, description)
# reference kinds: "settled" (calm-water settled output), "zero", or ("mean", aux column): the
# moving mean (time constant of the reward's load part, 30 s) the env keeps of that output;
# scale kinds: "settled" (factor x |settled value|), "mcr" (factor x engine rated power),
# "machine" (factor x machine rated torque), "abs" (the factor itself, in the unit).
OBSERVATIONS: dict[str, tuple[int, str, str, float, str, str]] = {}
for _s, _n in ((0, "port"), (1, "stbd")):
    OBSERVATIONS.update({
        f"engine_speed_{_n}": (_side(L.S_ENGINE_SPEED, _s), "settled", "settled", 0.05, "rad/s",
                               "engine speed"),
        f"fuel_rack_{_n}": (_side(L.S_RACK, _s), "settled", "abs", 0.2, "-",
                            "governor fuel rack"),
        f"brake_power_{_n}": (_side(L.S_ENGINE_POWER, _s), "settled", "mcr", 0.2, "W",
                              "engine brake power"),
        f"charge_air_{_n}": (_side(L.S_P_CHARGE, _s), "settled", "settled", 0.2, "Pa",
                             "charge-air pressure (absolute)"),
        f"tc_speed_{_n}": (_side(L.S_TC_SPEED, _s), "settled", "settled", 0.1, "rad/s",
                           "turbocharger speed"),
        f"machine_torque_{_n}": (_side(L.S_MACHINE_TORQUE, _s), "zero", "machine", 1.0, "N m",
                                 "PTO/PTI machine torque delivered (PTI > 0)"),
        f"shaft_torque_{_n}": (_side(L.S_PROP_TORQUE, _s), "settled", "settled", 0.1, "N m",
                               "propeller shaft torque (shaft torque meter)"),
        f"brake_power_fluctuation_{_n}": (
            _side(L.S_ENGINE_POWER, _s), ("mean", K.X_P_MEAN + _s), "mcr", 0.05, "W",
            "brake power minus its moving mean (the load part's fluctuation)"),
        f"engine_speed_fluctuation_{_n}": (
            _side(L.S_ENGINE_SPEED, _s), ("mean", K.X_W_MEAN + _s), "settled", 0.01, "rad/s",
            "engine speed minus its moving mean"),
        f"shaft_torque_fluctuation_{_n}": (
            _side(L.S_PROP_TORQUE, _s), ("mean", K.X_Q_MEAN + _s), "settled", 0.05, "N m",
            "propeller shaft torque minus its moving mean"),
    })
OBSERVATIONS.update({
    "soc": (L.O_BATTERY + L.B_SOC, "settled", "abs", 0.35, "-", "battery state of charge"),
    "ship_speed": (L.O_U, "settled", "settled", 0.1, "m/s", "ship speed (surge)"),
    "heave": (L.O_Z, "settled", "abs", 2.0, "m", "heave of the CG from its calm-water level"),
    "roll": (L.O_ROLL, "zero", "abs", 0.2, "rad", "roll angle"),
    "pitch": (L.O_PITCH, "zero", "abs", 0.05, "rad", "pitch angle"),
    "heave_velocity": (L.O_W_HEAVE, "zero", "abs", 2.0, "m/s", "earth-frame heave velocity"),
    "roll_rate": (L.O_P, "zero", "abs", 0.1, "rad/s", "roll rate"),
    "pitch_rate": (L.O_Q, "zero", "abs", 0.05, "rad/s", "pitch rate"),
})


def observation_arrays(names, settled_out: np.ndarray, rated_power: float,
                       machine_torque: float):
    """(names, src, ref, mref, scale) of the observations ``names`` (None: all, table order).

    ``mref`` (int) is -1 for a fixed reference ``ref``, else the aux column of the moving mean
    the observation is taken from (``ref`` then holds the settled value, unused).

    Parameters
    ----------
    names : sequence of str or None
        Observation names, keys of :data:`OBSERVATIONS`.
    settled_out : ndarray (N_OUTPUTS,)
        Plant outputs at the calm-water settled state.
    rated_power : float
        Engine rated brake power [W].
    machine_torque : float
        PTO/PTI machine rated torque [N m].
    """
    names = tuple(OBSERVATIONS) if names is None else tuple(names)
    if len(names) == 0:
        raise ValueError("observations = () selects nothing; allowed: a non-empty subset of "
                         + ", ".join(OBSERVATIONS))
    src, ref, mref, scale = [], [], [], []
    for name in names:
        if name not in OBSERVATIONS:
            raise ValueError(f"observations: unknown name {name!r}; allowed: "
                             + ", ".join(OBSERVATIONS))
        col, ref_kind, scale_kind, factor, _unit, _doc = OBSERVATIONS[name]
        src.append(col)
        ref.append(0.0 if ref_kind == "zero" else settled_out[col])
        mref.append(ref_kind[1] if isinstance(ref_kind, tuple) else -1)
        if scale_kind == "settled":
            s = factor * abs(settled_out[col])
        elif scale_kind == "mcr":
            s = factor * rated_power
        elif scale_kind == "machine":
            s = factor * machine_torque
        else:
            s = factor
        if not s > 0:
            raise ValueError(f"observation {name!r}: scale {s!r} is not positive")
        scale.append(s)
    return (names, np.array(src, np.int64), np.array(ref, float), np.array(mref, np.int64),
            np.array(scale, float))


def action_names(mode: str) -> tuple[str, ...]:
    """Names of the action components of ``mode``."""
    pto = ("machine_torque_port", "machine_torque_stbd")
    sp = ("setpoint_offset_port", "setpoint_offset_stbd")
    return {"pto_pti": pto, "setpoint": sp, "both": pto + sp}[mode]


def action_scale(mode: str, machine_torque: float, setpoint_offset: float):
    """(control columns, physical value of action +1) of the actions of ``mode``.

    ``machine_torque`` [N m] and ``setpoint_offset`` [rad/s] are the values of action 1.
    """
    cols, scale = [], []
    if mode in ("pto_pti", "both"):
        cols += [L.C_MACHINE, L.C_MACHINE + 1]
        scale += [machine_torque, machine_torque]
    if mode in ("setpoint", "both"):
        cols += [L.C_SETPOINT, L.C_SETPOINT + 1]
        scale += [setpoint_offset, setpoint_offset]
    return np.array(cols, np.int64), np.array(scale, float)
