"""numba kernels of the battery: open-circuit voltage, internal resistance, SOC, power limits.

Equivalent circuit: open-circuit voltage linear in the state of charge,
V_oc(s) = V_0 + (V_1 - V_0) s, in series with an internal resistance R. For a terminal power P
(discharge positive) the current and the state of charge follow from P = V_oc I - R I^2:

    I = 2 P / (V_oc + sqrt(V_oc^2 - 4 R P)),      ds/dt = -I / Q_cap,

with the loss R I^2 (round-trip losses grow with power, as in a real pack). The circuit can
deliver at most P_max = V_oc^2 / (4 R), at I = V_oc / (2 R); a request above it is clamped there
(the current to V_oc / (2 R), the delivered terminal power to P_max, reported as the applied
power). The reference plant never gets there: the discharge limit below keeps P <= 0.9 P_max.
The chemical energy stored above s = 0 is E(s) = Q_cap (V_0 s + (V_1 - V_0) s^2 / 2), so that
exactly

    -dE/dt = V_oc I = P + R I^2        (energy out of the terminals + losses).

The state also integrates the terminal energy and the losses, so that the bookkeeping can be
checked and reported.

Power limits (terminal): P <= P_dis(s) = P_dis,max f(s - s_min) and -P <= P_ch(s) =
P_ch,max f(s_max - s), with f(d) = smoothstep(d / band) ramping from 0 at the SOC limit to 1 at
``band`` inside it; the discharge limit is also kept below 0.9 V_oc^2 / (4 R), the most the circuit
can deliver. The SOC limits are hence approached smoothly and never crossed in continuous time.
"""

from __future__ import annotations

import math

from physics._jit import njit

__all__ = ["open_circuit_voltage", "stored_energy", "soc_ramp", "discharge_limit",
           "charge_limit", "battery_derivatives", "N_PARAMS", "N_STATES", "N_OUTPUTS"]

P_CHARGE_CAPACITY = 0
"""Q_cap: charge between SOC 0 and 1 [C]"""
P_VOLTAGE_EMPTY = 1
"""V_0 [V]"""
P_VOLTAGE_FULL = 2
"""V_1 [V]"""
P_RESISTANCE = 3
"""R [ohm]"""
P_MAX_CHARGE = 4
"""P_ch,max [W]"""
P_MAX_DISCHARGE = 5
"""P_dis,max [W]"""
P_SOC_MIN = 6
"""s_min [-]"""
P_SOC_MAX = 7
"""s_max [-]"""
P_SOC_BAND = 8
"""band [-]"""
N_PARAMS = 9

S_SOC = 0
"""state of charge s [-]"""
S_TERMINAL_ENERGY = 1
"""energy delivered out of the terminals since start (charging counts negative) [J]"""
S_LOSS_ENERGY = 2
"""energy lost in the internal resistance since start [J]"""
N_STATES = 3

O_CURRENT = 0
"""current I, discharge positive [A]"""
O_OPEN_CIRCUIT_VOLTAGE = 1
"""V_oc [V]"""
O_TERMINAL_VOLTAGE = 2
"""V_oc - R I [V]"""
O_LOSS_POWER = 3
"""R I^2 [W]"""
O_STORED_ENERGY = 4
"""E(s) [J]"""
O_TERMINAL_POWER = 5
"""P as applied [W]"""
N_OUTPUTS = 6


@njit
def open_circuit_voltage(params, soc):
    """V_oc(s) [V] for state of charge ``soc`` [-]."""
    return params[P_VOLTAGE_EMPTY] + (params[P_VOLTAGE_FULL] - params[P_VOLTAGE_EMPTY]) * soc


@njit
def stored_energy(params, soc):
    """Chemical energy above s = 0, Q_cap (V_0 s + (V_1 - V_0) s^2 / 2) [J]."""
    v0 = params[P_VOLTAGE_EMPTY]
    return params[P_CHARGE_CAPACITY] * (v0 * soc
                                        + 0.5 * (params[P_VOLTAGE_FULL] - v0) * soc * soc)


@njit
def soc_ramp(distance, band):
    """Smoothstep f(distance / band) [-]: 0 at or beyond a SOC limit, 1 at ``band`` inside it."""
    s = distance / band
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        return 1.0
    return s * s * (3.0 - 2.0 * s)


@njit
def discharge_limit(params, soc):
    """Terminal discharge power limit P_dis(s) [W] (>= 0) and its SOC factor f [-]."""
    f = soc_ramp(soc - params[P_SOC_MIN], params[P_SOC_BAND])
    v = open_circuit_voltage(params, soc)
    circuit = 0.9 * v * v / (4.0 * params[P_RESISTANCE])
    lim = params[P_MAX_DISCHARGE]
    if circuit < lim:
        lim = circuit
    return lim * f, f


@njit
def charge_limit(params, soc):
    """Terminal charge power limit P_ch(s) [W] (>= 0, a magnitude) and its SOC factor f [-]."""
    f = soc_ramp(params[P_SOC_MAX] - soc, params[P_SOC_BAND])
    return params[P_MAX_CHARGE] * f, f


@njit
def battery_derivatives(params, state, p_terminal, dstate, out):
    """Derivatives of the battery state for a terminal power, and the battery's outputs.

    Parameters
    ----------
    params : float64[N_PARAMS]
        Battery parameters (``P_*``).
    state : float64[N_STATES]
        Battery state (``S_*``).
    p_terminal : float
        Terminal power P [W], discharge positive; the caller keeps it inside
        :func:`discharge_limit` / :func:`charge_limit`. Above the circuit's maximum
        V_oc^2 / (4 R) the current is taken at that maximum, I = V_oc / (2 R), and the terminal
        power actually delivered (``O_TERMINAL_POWER``, ``d S_TERMINAL_ENERGY / dt``) is
        V_oc^2 / (4 R), less than requested.
    dstate : float64[N_STATES]
        d(state)/dt, written [1/s, W, W].
    out : float64[N_OUTPUTS]
        Outputs (``O_*``), written.
    """
    soc = state[S_SOC]
    r = params[P_RESISTANCE]
    v = open_circuit_voltage(params, soc)
    disc = v * v - 4.0 * r * p_terminal
    if disc < 0.0:
        # above the circuit's maximum power V^2 / (4 R): clamp to it, I = V / (2 R)
        current = v / (2.0 * r)
    else:
        current = 2.0 * p_terminal / (v + math.sqrt(disc))
    loss = r * current * current
    dstate[S_SOC] = -current / params[P_CHARGE_CAPACITY]
    dstate[S_TERMINAL_ENERGY] = v * current - loss
    dstate[S_LOSS_ENERGY] = loss
    out[O_CURRENT] = current
    out[O_OPEN_CIRCUIT_VOLTAGE] = v
    out[O_TERMINAL_VOLTAGE] = v - r * current
    out[O_LOSS_POWER] = loss
    out[O_STORED_ENERGY] = stored_energy(params, soc)
    out[O_TERMINAL_POWER] = v * current - loss
