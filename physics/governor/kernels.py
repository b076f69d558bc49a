"""The governor kernel, shared by the simulator and the RL environment's baseline policy.

Parameter layout (``G_P_*``), state (``G_S_*``) and outputs (``G_OUT_*``) are flat float64
arrays built by :func:`physics.governor.params.build_governor_params`. Speeds in rad/s,
charge-air pressure in Pa, rack in the share of full-rack fuel [-].

Control law, every step:

1. setpoint rate limiter: the ramped setpoint moves towards the command by at most
   ``rate dt``;
2. PI on the relative speed error ``e = (sp - omega) / omega_ref``: ``u = kp e + I``;
3. limits: ``u`` is clipped to ``[rack_min, min(rack_max, smoke(p_charge), torque(omega))]``
   (piecewise-linear tables, constant beyond their ends);
4. anti-windup by conditional integration: ``I += ki e dt`` only when that does not push a
   saturated output further into its limit, and ``I`` itself is kept inside the limits.
"""

from __future__ import annotations

from physics._jit import njit

__all__ = ["governor_step", "governor_init", "table_lookup"]

G_P_KP = 0          # proportional gain [-]
G_P_KI = 1          # integral gain [1/s]
G_P_RATE = 2        # setpoint rate limit [rad/s^2]
G_P_SP_MIN = 3      # lowest setpoint [rad/s]
G_P_SP_MAX = 4      # highest setpoint [rad/s]
G_P_RACK_MIN = 5    # lowest rack [-]
G_P_RACK_MAX = 6    # highest rack [-]
G_P_OMEGA_REF = 7   # speed that normalises the error (rated) [rad/s]
G_P_SMOKE_N = 8     # number of smoke-limiter breakpoints [-]
G_P_TORQUE_N = 9    # number of torque-limiter breakpoints [-]
G_N_TAB = 8         # room for breakpoints per table
G_P_SMOKE_X = 10                    # charge-air pressure breakpoints [Pa]
G_P_SMOKE_Y = G_P_SMOKE_X + G_N_TAB  # highest rack [-]
G_P_TORQUE_X = G_P_SMOKE_Y + G_N_TAB  # speed breakpoints [rad/s]
G_P_TORQUE_Y = G_P_TORQUE_X + G_N_TAB  # highest rack [-]
G_N_PARAMS = G_P_TORQUE_Y + G_N_TAB

G_S_INT = 0         # integral part of the rack [-]
G_S_SP = 1          # rate-limited setpoint [rad/s]
G_N_STATES = 2

G_OUT_RACK = 0          # rack [-]
G_OUT_RACK_MAX = 1      # active upper limit [-]
G_OUT_SMOKE_ACTIVE = 2  # 1 when the smoke limiter sets the rack
G_OUT_TORQUE_ACTIVE = 3  # 1 when the torque limiter sets the rack
G_OUT_SETPOINT = 4      # rate-limited setpoint [rad/s]
G_OUT_ERROR = 5         # relative speed error [-]
G_N_OUT = 6


@njit
def table_lookup(params, x_off, y_off, n, x):
    """Piecewise-linear ``y(x)`` from ``n`` breakpoints at ``params[x_off:]``, ``params[y_off:]``.

    Constant beyond the first and last breakpoint.
    """
    if x <= params[x_off]:
        return params[y_off]
    for i in range(1, n):
        x1 = params[x_off + i]
        if x <= x1:
            x0 = params[x_off + i - 1]
            w = (x - x0) / (x1 - x0)
            return params[y_off + i - 1] + w * (params[y_off + i] - params[y_off + i - 1])
    return params[y_off + n - 1]


@njit
def governor_init(params, state, omega, rack):
    """Bumpless start: setpoint at ``omega`` [rad/s], integral part at ``rack`` [-]."""
    state[G_S_SP] = omega
    state[G_S_INT] = min(max(rack, params[G_P_RACK_MIN]), params[G_P_RACK_MAX])


@njit
def governor_step(params, state, setpoint, speed, charge_air_pressure, dt, out):
    """One governor step.

    Parameters
    ----------
    params : float64 array (G_N_PARAMS,)
        Governor parameters.
    state : float64 array (G_N_STATES,)
        Integral part and ramped setpoint, updated in place.
    setpoint : float
        Commanded crankshaft speed [rad/s] (before the rate limiter).
    speed : float
        Measured crankshaft speed [rad/s].
    charge_air_pressure : float
        Absolute charge-air pressure [Pa] (smoke limiter input).
    dt : float
        Step [s].
    out : float64 array (G_N_OUT,)
        Rack [-] and diagnostics (layout ``G_OUT_*``).
    """
    cmd = min(max(setpoint, params[G_P_SP_MIN]), params[G_P_SP_MAX])
    sp = state[G_S_SP]
    step = params[G_P_RATE] * dt
    d = cmd - sp
    if d > step:
        d = step
    elif d < -step:
        d = -step
    sp += d
    state[G_S_SP] = sp
    e = (sp - speed) / params[G_P_OMEGA_REF]
    smoke = table_lookup(params, G_P_SMOKE_X, G_P_SMOKE_Y, int(params[G_P_SMOKE_N]),
                         charge_air_pressure)
    torque = table_lookup(params, G_P_TORQUE_X, G_P_TORQUE_Y, int(params[G_P_TORQUE_N]), speed)
    umax = params[G_P_RACK_MAX]
    if smoke < umax:
        umax = smoke
    if torque < umax:
        umax = torque
    umin = params[G_P_RACK_MIN]
    if umax < umin:
        umax = umin
    up = params[G_P_KP] * e
    integ = state[G_S_INT]
    u = up + integ
    if not ((u >= umax and e > 0.0) or (u <= umin and e < 0.0)):
        integ += params[G_P_KI] * e * dt
    integ = min(max(integ, umin), umax)
    state[G_S_INT] = integ
    u = up + integ
    rack = min(max(u, umin), umax)
    out[G_OUT_RACK] = rack
    out[G_OUT_RACK_MAX] = umax
    # a limiter is active when it, not the mechanical stop (rack_max), sets the rack
    stop = params[G_P_RACK_MAX]
    out[G_OUT_SMOKE_ACTIVE] = 1.0 if (u >= umax and umax == smoke and smoke < stop) else 0.0
    out[G_OUT_TORQUE_ACTIVE] = 1.0 if (u >= umax and umax == torque and umax < smoke
                                       and torque < stop) else 0.0
    out[G_OUT_SETPOINT] = sp
    out[G_OUT_ERROR] = e
