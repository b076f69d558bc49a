"""Rigid-body kinematics and dynamics of the ship (numba kernels).

Frames (docs/conventions.md): earth frame x along the mean course, y to port, z up; body
frame at the centre of gravity, x forward, y to port, z up. Euler angles roll phi, pitch
theta, yaw psi in z-y-x order, so that a body vector b is seen in the earth frame as R b with

    R = Rz(psi) Ry(theta) Rx(phi)

(:func:`physics.hull.panel_kernels.rotation_matrix`, the one implementation).

Note that with z up a positive pitch theta (rotation about +y, which points to port) moves the
bow DOWN, and a positive roll phi (about +x, forward) heels the ship to starboard (the port
side rises).

Kinematics:  d(x, y, z)/dt = R (u, v, w);   d(phi, theta, psi)/dt = T(phi, theta) (p, q, r) with

    T = [[1, sin(phi) tan(theta), cos(phi) tan(theta)],
         [0, cos(phi),            -sin(phi)          ],
         [0, sin(phi)/cos(theta),  cos(phi)/cos(theta)]]

(singular at theta = +-90 deg, far outside any ship state). The integrator does not check the
pitch: :func:`physics.seakeeping.dynamics_kernels.step` flags only a non-finite state and a roll
beyond the capsize limit, so a pitch near +-90 deg would show only as huge (or non-finite)
Euler rates.

Dynamics about the CG (Fossen 2011, Handbook of Marine Craft Hydrodynamics and Motion Control,
eq. 3.44 with r_g = 0): M_RB nu_dot + C_RB(nu) nu = tau, with M_RB = diag(m, m, m, I_cg) and

    C_RB(nu) nu = [ m (omega x v) ;  omega x (I_cg omega) ],  v = (u, v, w), omega = (p, q, r).
"""

from __future__ import annotations

import math

from physics._jit import njit


@njit
def euler_rates(phi, theta, p, q, r, out):
    """(phi_dot, theta_dot, psi_dot) [rad/s] from body rates (p, q, r) [rad/s] into ``out`` (3,)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct = math.cos(theta)
    tt = math.tan(theta)
    out[0] = p + (sf * q + cf * r) * tt
    out[1] = cf * q - sf * r
    out[2] = (sf * q + cf * r) / ct


@njit
def coriolis_centripetal(mass, inertia, nu, out):
    """C_RB(nu) nu [N, N m] for mass [kg], inertia I_cg (3, 3) [kg m^2] and nu (6,), into (6,)."""
    u, v, w, p, q, r = nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]
    out[0] = mass * (q * w - r * v)
    out[1] = mass * (r * u - p * w)
    out[2] = mass * (p * v - q * u)
    hx = inertia[0, 0] * p + inertia[0, 1] * q + inertia[0, 2] * r
    hy = inertia[1, 0] * p + inertia[1, 1] * q + inertia[1, 2] * r
    hz = inertia[2, 0] * p + inertia[2, 1] * q + inertia[2, 2] * r
    out[3] = q * hz - r * hy
    out[4] = r * hx - p * hz
    out[5] = p * hy - q * hx
