"""What the time-domain seakeeping model reads from the database, as flat float64 arrays.

- :func:`radiation_model`: A_inf, the truncated retardation functions of the significant pairs
  on the model's time step (convolution form) and, optionally, their state-space fit;
- :func:`excitation_for_components` and :func:`interpolate_transfer`: the excitation
  (Froude-Krylov plus diffraction) or the diffraction transfer functions X_c interpolated to a
  set of wave components (absolute frequency omega_c, heading). For the sea
  ``eta = sum_c a_c cos(k_c . x - omega_c t + phi_c)`` (:mod:`physics.waves.realisation`) the
  seakeeping kernel superposes ``F(t) = Re sum_c a_c X_c exp(i (omega_c t - k_c . x_s(t) -
  phi_c))`` at the ship's instantaneous horizontal position x_s(t)
  (:func:`physics.seakeeping.dynamics_kernels.diffraction_force`): the phase is the wave's own
  at x_s, so the encounter frequency follows from the ship's motion, not from an omega_e in the
  formula (project phase convention ``eta(t) = a cos(omega t + phi)`` ->
  ``F(t) = a |X| cos(omega t + phi + arg X)``, see :mod:`physics.hydro.bem`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from physics.constants import G
from physics.hydro.retardation import RetardationFunctions, retardation_functions
from physics.hydro.statespace import StateSpaceRadiation, fit_statespace

__all__ = ["RadiationModel", "radiation_model", "excitation_for_components", "interpolate_transfer",
           "ANTISYMMETRIC",
           "encounter_frequency"]

ANTISYMMETRIC = np.array([False, True, False, True, False, True])
"""Modes (sway, roll, yaw) whose excitation changes sign when the heading is mirrored."""


@dataclass(frozen=True)
class RadiationModel:
    """Radiation arrays for the coupled step.

    Read by :mod:`physics.seakeeping.radiation_kernels` (the state-space fit converted by
    :func:`physics.seakeeping.ship.state_space_matrices`).

    Attributes
    ----------
    added_mass_inf : ndarray (6, 6)
        A_inf [kg, kg m, kg m^2].
    dt : float
        Time step of ``kernel`` and of the velocity history [s].
    kernel : ndarray (n_pairs, n_t)
        K of the significant pairs on k dt [kg/s^2, ...].
    pairs : ndarray (n_pairs, 2) of int64
        (i, j) of each row.
    retardation : RetardationFunctions
        The full (6, 6, n_t) table and truncation data.
    statespace : StateSpaceRadiation or None
        The fitted alternative.
    """

    added_mass_inf: np.ndarray
    dt: float
    kernel: np.ndarray
    pairs: np.ndarray
    retardation: RetardationFunctions
    statespace: StateSpaceRadiation | None


def radiation_model(db, *, dt: float = 0.05, t_max: float = 120.0, tol: float = 0.01,
                    statespace: bool = False, ss_tol: float = 0.02,
                    ss_max_order: int = 16) -> RadiationModel:
    """Build the radiation arrays from a database (:func:`physics.hydro.database.load_database`).

    Parameters
    ----------
    db : xarray.Dataset
        The hydrodynamic database.
    dt : float
        Time step of the tables [s] (the seakeeping step, 0.05-0.1 s).
    t_max : float
        Longest retardation time considered [s].
    tol : float
        Truncation tolerance relative to each pair's peak |K| [-].
    statespace : bool
        Also fit the state-space model.
    ss_tol, ss_max_order
        Target normalised RMS error [-] and largest order per pair [-] of the fit.
    """
    ret = retardation_functions(db.omega.values, db.radiation_damping.values,
                                db.added_mass_inf.values, dt=dt, t_max=t_max, tol=tol)
    pairs = ret.pairs
    kernel = np.ascontiguousarray(ret.kernel[pairs[:, 0], pairs[:, 1]])
    ss = fit_statespace(ret, tol=ss_tol, max_order=ss_max_order) if statespace else None
    return RadiationModel(added_mass_inf=ret.added_mass_inf, dt=float(dt), kernel=kernel,
                          pairs=pairs, retardation=ret, statespace=ss)


def encounter_frequency(omega, heading, speed: float, *, g: float = G) -> np.ndarray:
    """Encounter frequency ``omega_e = omega - k U cos(beta)`` in deep water [rad/s].

    Parameters
    ----------
    omega : array_like
        Wave (absolute) frequencies [rad/s].
    heading : array_like
        Wave headings relative to the ship [rad] (pi = head seas: omega_e > omega).
    speed : float
        Ship speed [m/s].
    g : float
        Gravitational acceleration [m/s^2].
    """
    omega = np.asarray(omega, dtype=np.float64)
    return omega - omega**2 / g * speed * np.cos(np.asarray(heading, dtype=np.float64))


def interpolate_transfer(w_tab, h_tab, table, omega, heading, *,
                         clamp: bool = False) -> np.ndarray:
    """Bilinear interpolation of a complex table (n_w, n_h, 6) at (omega_c, heading_c).

    Headings outside 0..pi are mirrored (beta -> 2 pi - beta, with sway, roll and yaw
    reversed: port-starboard symmetry). Frequencies outside the table are refused, or with
    ``clamp`` taken at the table's ends (for the short-wave tail of a realised sea, whose
    excitation the end values overstate slightly).

    Parameters
    ----------
    w_tab, h_tab : ndarray
        Frequencies [rad/s] and headings [rad] of the table, increasing.
    table : ndarray (n_w, n_h, 6) complex
        Transfer functions per unit wave amplitude [N/m, N m/m].
    omega, heading : array_like (n,)
        Wave frequencies [rad/s] and headings relative to the ship [rad] (pi = head seas).
    clamp : bool
        Clamp out-of-range frequencies instead of refusing them.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=np.float64))
    heading = np.broadcast_to(np.asarray(heading, dtype=np.float64), omega.shape)
    w = np.asarray(w_tab, dtype=np.float64)
    if not clamp and (omega.min() < w[0] - 1e-12 or omega.max() > w[-1] + 1e-12):
        raise ValueError(f"wave frequencies {omega.min():.4g}..{omega.max():.4g} rad/s lie "
                         f"outside the database range {w[0]:.4g}..{w[-1]:.4g} rad/s")
    beta = np.mod(heading, 2.0 * np.pi)
    mirrored = beta > np.pi
    beta = np.where(mirrored, 2.0 * np.pi - beta, beta)
    hs = np.asarray(h_tab, dtype=np.float64)
    iw = np.clip(np.searchsorted(w, omega) - 1, 0, len(w) - 2)
    fw = np.clip((omega - w[iw]) / (w[iw + 1] - w[iw]), 0.0, 1.0)
    if len(hs) > 1:
        ih = np.clip(np.searchsorted(hs, beta) - 1, 0, len(hs) - 2)
        fh = np.clip((beta - hs[ih]) / (hs[ih + 1] - hs[ih]), 0.0, 1.0)
        jh = ih + 1
    else:
        ih = jh = np.zeros(len(omega), dtype=int)
        fh = np.zeros(len(omega))
    x = table
    out = ((1 - fw) * (1 - fh))[:, None] * x[iw, ih] + (fw * (1 - fh))[:, None] * x[iw + 1, ih]
    out += ((1 - fw) * fh)[:, None] * x[iw, jh] + (fw * fh)[:, None] * x[iw + 1, jh]
    out[mirrored] *= np.where(ANTISYMMETRIC, -1.0, 1.0)
    return out


def excitation_for_components(db, omega, heading) -> np.ndarray:
    """Excitation per unit amplitude of wave components, complex (n, 6) [N/m, N m/m].

    Linear interpolation in frequency and heading of the stored table
    (:func:`interpolate_transfer`); frequencies outside the table are refused.

    Parameters
    ----------
    db : xarray.Dataset
        The hydrodynamic database.
    omega : array_like (n,)
        Wave (absolute) frequencies [rad/s].
    heading : array_like (n,)
        Wave headings relative to the ship [rad] (pi = head seas).
    """
    table = db.excitation_re.values + 1j * db.excitation_im.values  # (n_w, n_h, 6)
    return interpolate_transfer(db.omega.values, db.heading.values, table, omega, heading)
