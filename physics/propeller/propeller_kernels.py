"""numba kernels of one propeller behind the hull in waves: thrust, torque and loss factors.

Parameter layout (``P_*``, built by :func:`physics.propeller.params.build_propeller_params`) and
output layout (``O_*``) are module-level constants. Port and starboard propellers are two
parameter vectors (they differ in their position) evaluated independently.
"""

from __future__ import annotations

import math

from physics._jit import njit
from physics.propeller.openwater_kernels import N_EXT, n2_k
from physics.propeller.ventilation_kernels import fully_ventilated_ratio, thrust_loss_factor

__all__ = ["propeller_forces", "propeller_position", "pose_trig", "body_point_earth",
           "N_PARAMS", "N_OUTPUTS"]

P_DIAMETER = 0
"""propeller diameter D [m]"""
P_RHO = 1
"""water density [kg/m^3]"""
P_WAKE = 2
"""wake fraction w [-]: Va = (1 - w) u"""
P_THRUST_DEDUCTION = 3
"""thrust deduction fraction t [-]: hull thrust (1 - t) T"""
P_AREA_RATIO = 4
"""AE/A0 [-]"""
P_GRAVITY = 5
"""g [m/s^2]"""
P_X = 6
"""propeller hub position in the body frame, from the CG, x forward [m]"""
P_Y = 7
"""... y to port [m]"""
P_Z = 8
"""... z up [m]"""
P_VENT_ONSET = 9
"""h/R at which ventilation starts [-]"""
P_VENT_WIDTH = 10
"""h/R interval over which ventilation becomes full [-]"""
P_TORQUE_EXPONENT = 11
"""m in beta_qv = beta_tv^m [-] (0.85 for open propellers)"""
P_KT = 12
"""start of the extended KT coefficient block (length N_EXT)"""
P_KQ = P_KT + N_EXT
"""start of the extended KQ coefficient block (length N_EXT)"""
N_PARAMS = P_KQ + N_EXT

O_THRUST = 0
"""propeller thrust T along the shaft, ahead positive [N]"""
O_HULL_THRUST = 1
"""effective thrust on the hull (1 - t) T [N]"""
O_TORQUE = 2
"""torque absorbed by the propeller Q (opposes ahead rotation when positive) [N m]"""
O_POWER = 3
"""delivered power 2 pi n Q [W]"""
O_J = 4
"""advance ratio J = Va / (n D) [-] (+-1e9 at n = 0)"""
O_KT_EFF = 5
"""KT* = beta_tv KT [-]"""
O_KQ_EFF = 6
"""KQ* = beta_qv KQ [-]"""
O_BETA_T = 7
"""thrust loss factor beta_tv [-]"""
O_BETA_Q = 8
"""torque loss factor beta_qv [-]"""
O_H_OVER_R = 9
"""relative submergence h/R [-]"""
O_VA = 10
"""advance speed Va [m/s]"""
O_BETA_V = 11
"""fully ventilated thrust ratio beta_V [-]"""
N_OUTPUTS = 12

J_AT_REST = 1.0e9
"""advance ratio reported when |n D| < 1e-12 (sign of Va) [-]"""


@njit
def propeller_forces(params, u_ship, n, eta_local, z_prop, out):
    """Thrust, torque and loss factors of one propeller.

    T = rho D^4 beta_tv (n^2 KT),  Q = rho D^5 beta_qv (n^2 KQ),  beta_qv = beta_tv^m,
    with the extended open-water characteristics and h = eta_local - z_prop.

    Parameters
    ----------
    params : float64[N_PARAMS]
        Propeller parameters (``P_*``).
    u_ship : float
        Ship surge velocity u [m/s] (body x, ahead positive).
    n : float
        Propeller shaft speed [rev/s] (ahead positive).
    eta_local : float
        Instantaneous free-surface elevation above the propeller hub, earth z [m].
    z_prop : float
        Instantaneous earth z of the propeller hub [m] (negative below the calm water plane).
    out : float64[N_OUTPUTS]
        Outputs (``O_*``), written.
    """
    d = params[P_DIAMETER]
    rho = params[P_RHO]
    va = (1.0 - params[P_WAKE]) * u_ship
    kt_block = params[P_KT:P_KT + N_EXT]
    kq_block = params[P_KQ:P_KQ + N_EXT]
    n2kt = n2_k(kt_block, n, va, d)
    n2kq = n2_k(kq_block, n, va, d)
    depth = eta_local - z_prop
    x = depth / (0.5 * d)
    v07_sq = va * va + (0.7 * math.pi * n * d) ** 2
    beta_v = fully_ventilated_ratio(params[P_AREA_RATIO], params[P_GRAVITY], depth, v07_sq,
                                    n2kt, n, 0.5 * d)
    beta_t = thrust_loss_factor(x, beta_v, params[P_VENT_ONSET], params[P_VENT_WIDTH])
    # beta_t^m; 1 exactly where there is no loss (most of the time), without the pow call
    if beta_t == 1.0:
        beta_q = 1.0
    else:
        beta_q = beta_t ** params[P_TORQUE_EXPONENT] if beta_t > 0.0 else 0.0
    thrust = rho * d ** 4 * beta_t * n2kt
    torque = rho * d ** 5 * beta_q * n2kq
    out[O_THRUST] = thrust
    out[O_HULL_THRUST] = (1.0 - params[P_THRUST_DEDUCTION]) * thrust
    out[O_TORQUE] = torque
    out[O_POWER] = 2.0 * math.pi * n * torque
    nd = n * d
    if abs(nd) > 1.0e-12:
        out[O_J] = va / nd
        out[O_KT_EFF] = beta_t * n2kt / (n * n)
        out[O_KQ_EFF] = beta_q * n2kq / (n * n)
    else:
        out[O_J] = J_AT_REST if va >= 0.0 else -J_AT_REST
        out[O_KT_EFF] = 0.0
        out[O_KQ_EFF] = 0.0
    out[O_BETA_T] = beta_t
    out[O_BETA_Q] = beta_q
    out[O_H_OVER_R] = x
    out[O_VA] = va
    out[O_BETA_V] = beta_v


@njit
def propeller_position(pose, rx, ry, rz, out):
    """Earth-frame position of a body-fixed point (the propeller hub) from the ship's pose.

    p = p_cg + R(roll, pitch, yaw) r, with R = Rz(yaw) Ry(pitch) Rx(roll) (z-y-x Euler angles,
    earth z up). The shaft depth below the instantaneous local free surface is then
    h = eta(out[0], out[1], t) - out[2], with eta evaluated by the caller from the waves.

    Parameters
    ----------
    pose : float64[6]
        CG position x, y, z [m] (earth frame) and roll, pitch, yaw [rad].
    rx, ry, rz : float
        Point in the body frame, relative to the CG [m].
    out : float64[3]
        Earth x, y, z of the point [m], written.
    """
    cphi, sphi, cth, sth, cpsi, spsi = pose_trig(pose)
    body_point_earth(pose, cphi, sphi, cth, sth, cpsi, spsi, rx, ry, rz, out)


@njit(inline="always")
def pose_trig(pose):
    """The cosines and sines of the pose's roll, pitch and yaw [rad], for body_point_earth.

    Returns (cphi, sphi, cth, sth, cpsi, spsi).
    """
    return (math.cos(pose[3]), math.sin(pose[3]), math.cos(pose[4]), math.sin(pose[4]),
            math.cos(pose[5]), math.sin(pose[5]))


@njit(inline="always")
def body_point_earth(pose, cphi, sphi, cth, sth, cpsi, spsi, rx, ry, rz, out):
    """Earth position of a body-fixed point from the pose and its cosines and sines.

    :func:`propeller_position` with the trigonometric values of :func:`pose_trig` given: a
    caller that places several points at one pose computes them once.
    """
    out[0] = pose[0] + cpsi * cth * rx + (cpsi * sth * sphi - spsi * cphi) * ry \
        + (cpsi * sth * cphi + spsi * sphi) * rz
    out[1] = pose[1] + spsi * cth * rx + (spsi * sth * sphi + cpsi * cphi) * ry \
        + (spsi * sth * cphi - cpsi * sphi) * rz
    out[2] = pose[2] - sth * rx + cth * sphi * ry + cth * cphi * rz
