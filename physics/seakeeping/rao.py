"""Frequency-domain response amplitude operators from the hydrodynamic database.

The linear reference for the time-domain model: for a regular wave of frequency omega and
heading beta met at speed U, the encounter frequency is omega_e = omega - k U cos(beta) and
(e^{+i omega t} convention of the database)

    [-omega_e^2 (M + A(omega_e)) + i omega_e (B(omega_e) + B_visc) + C] x = X_exc(omega, beta),

with X_exc the Froude-Krylov plus diffraction excitation per unit amplitude at the wave
frequency (the encounter-frequency correction of :mod:`physics.hydro.bem`), C the restoring
matrix of the panel integration and B_visc the linear viscous roll damping. ``x`` is the
complex motion per unit wave amplitude [m/m, rad/m] at the CG, phase relative to the wave crest
at the CG's mean position, with the motion x(t) = Re(x e^{i omega_e t}).

A ship overtaking following waves meets them at a negative omega_e (the wave crests pass it
from bow to stern). A(omega) and B(omega) are even functions of the frequency and the system
above is that of a real time-domain system, so the matrix is taken at the signed omega_e with
A and B at |omega_e|: H(omega_e) = conj(H(|omega_e|)) for omega_e < 0, which mirrors the phase
of the response to a given excitation (for one uncoupled DOF the magnitude is unchanged and the
phase changes sign).
"""

from __future__ import annotations

import numpy as np

from physics.waves.realisation import dispersion_wavenumber

__all__ = ["frequency_domain_rao"]


def _at(db_var, w_tab, omega):
    return np.stack([[np.interp(omega, w_tab, db_var[:, i, j]) for j in range(6)]
                     for i in range(6)])


def frequency_domain_rao(db, mass_matrix: np.ndarray, stiffness: np.ndarray, omega, *,
                         heading: float = np.pi, speed: float = 0.0,
                         viscous_roll: float = 0.0) -> np.ndarray:
    """Complex RAOs (n, 6) at wave frequencies ``omega`` [rad/s].

    Parameters
    ----------
    db : xarray.Dataset
        The hydrodynamic database.
    mass_matrix, stiffness : ndarray (6, 6)
        Rigid-body mass matrix about the CG [kg, kg m^2] and restoring matrix [N/m ...].
    omega : array_like (n,)
        Wave frequencies [rad/s].
    heading : float
        Wave heading [rad] (pi = head seas).
    speed : float
        Ship speed [m/s].
    viscous_roll : float
        Linear viscous roll damping B1 [N m s] added to B44.
    """
    from physics.hydro.timedomain import excitation_for_components

    omega = np.atleast_1d(np.asarray(omega, dtype=np.float64))
    k = dispersion_wavenumber(omega)
    omega_e = omega - k * speed * np.cos(heading)  # signed: < 0 when overtaking waves
    w_tab = db.omega.values
    a_tab = db.added_mass.values
    b_tab = db.radiation_damping.values
    x_exc = excitation_for_components(db, omega, np.full_like(omega, heading))
    out = np.empty((len(omega), 6), dtype=complex)
    for n, (we, xe) in enumerate(zip(omega_e, x_exc, strict=True)):
        # A, B even in omega: tabulated at |omega_e|; the signed omega_e in the i omega_e B
        # term gives H(-w) = conj(H(w))
        a = _at(a_tab, w_tab, abs(we))
        b = _at(b_tab, w_tab, abs(we))
        b[3, 3] += viscous_roll
        h = -we**2 * (mass_matrix + a) + 1j * we * b + stiffness
        out[n] = np.linalg.solve(h, xe)
    return out
