"""Natural roll period with the roll added inertia from the database, and the kxx that gives one.

Free roll of the floating ship (sway and yaw free, no restoring in them) has the effective
inertia

    I_eff(omega) = I44 + A44 - a^T Q^{-1} a,  a = (A42, A46),
    Q = [[m + A22, A26], [A62, I66 + A66]],

(the Schur complement of the antisymmetric sway-roll-yaw block of M + A(omega): the sway-roll
coupling makes the ship roll about a point below the CG and lowers the inertia), and

    T_roll = 2 pi sqrt(I_eff(omega_roll) / (m g GM)),  omega_roll = 2 pi / T_roll,

solved by fixed-point iteration on omega (A interpolated linearly in the table). With
``coupled=False`` the classical uncoupled estimate ``I44 + A44`` is used. Viscous and bilge-keel
contributions to the roll inertia are not in A (potential flow only).
"""

from __future__ import annotations

import math

import numpy as np

from physics.constants import G

__all__ = ["natural_roll_period", "kxx_for_roll_period", "effective_roll_added_inertia"]


def _a(db, omega: float) -> np.ndarray:
    w = db.omega.values
    a = db.added_mass.values
    out = np.empty((6, 6))
    for i in range(6):
        for j in range(6):
            out[i, j] = np.interp(omega, w, a[:, i, j])
    return out


def effective_roll_added_inertia(db, omega: float, mass: float, kzz: float | None) -> float:
    """Roll added inertia [kg m^2] at ``omega`` [rad/s], sway-yaw coupling included if ``kzz``.

    Parameters
    ----------
    db : xarray.Dataset
        Hydrodynamic database (rotations about the CG).
    omega : float
        Frequency [rad/s].
    mass : float
        Ship mass [kg].
    kzz : float or None
        Yaw radius of gyration [m]; None gives the uncoupled A44.
    """
    a = _a(db, omega)
    if kzz is None:
        return float(a[3, 3])
    q = np.array([[mass + a[1, 1], a[1, 5]], [a[5, 1], mass * kzz**2 + a[5, 5]]])
    c = np.array([a[1, 3], a[5, 3]])
    return float(a[3, 3] - c @ np.linalg.solve(q, c))


def natural_roll_period(db, mass: float, kxx: float, gm: float, *, kzz: float | None = None,
                        g: float = G, iterations: int = 50) -> tuple[float, float]:
    """Undamped natural roll period [s] and the roll added inertia used [kg m^2].

    Parameters
    ----------
    db : xarray.Dataset
        Hydrodynamic database (roll added mass about the CG).
    mass : float
        Ship mass [kg].
    kxx : float
        Roll radius of gyration of the ship's mass [m].
    gm : float
        Transverse metacentric height [m] (> 0).
    kzz : float, optional
        Yaw radius of gyration [m]: given, sway and yaw are free (coupled free roll); omitted,
        the uncoupled estimate with A44.
    g : float
        Gravitational acceleration [m/s^2].
    iterations : int
        Fixed-point iterations on the roll frequency [-].
    """
    if not gm > 0:
        raise ValueError(f"gm = {gm!r} m must be > 0 for a natural roll period")
    period = 2 * math.pi * kxx / math.sqrt(g * gm)
    a44 = 0.0
    for _ in range(iterations):
        a44 = effective_roll_added_inertia(db, 2 * math.pi / period, mass, kzz)
        period = 2 * math.pi * math.sqrt((mass * kxx**2 + a44) / (mass * g * gm))
    return period, a44


def kxx_for_roll_period(db, mass: float, gm: float, period: float, *,
                        kzz: float | None = None, g: float = G) -> float:
    """Roll radius of gyration [m] that gives the natural roll ``period`` [s] at ``gm`` [m].

    ``kzz`` [m] as in :func:`natural_roll_period` (given: coupled free roll).
    """
    a44 = effective_roll_added_inertia(db, 2 * math.pi / period, mass, kzz)
    total = (period / (2 * math.pi)) ** 2 * mass * g * gm
    if total <= a44:
        raise ValueError(f"a roll period of {period} s at GM {gm} m needs less inertia than the "
                         f"added inertia A44 = {a44:.4g} kg m^2 alone")
    return math.sqrt((total - a44) / mass)
