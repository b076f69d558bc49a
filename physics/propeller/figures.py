"""Figures of the propeller model: the open-water diagram and the loss factor against h/R.

Plotting only (matplotlib, imported lazily); the numbers come from
:mod:`physics.propeller.openwater` and :mod:`physics.propeller.propeller_kernels`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from physics.atomic import save_figure
from physics.propeller import propeller_kernels as pk
from physics.propeller.openwater import extended_blocks, open_water_efficiency, wageningen_kt_kq
from physics.propeller.openwater_kernels import E_J0

__all__ = ["plot_open_water", "plot_loss_factor", "loss_factor_curves"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_open_water(path: str | Path, area_ratio: float, blades: int,
                    pitch_ratios=(0.8, 1.0, 1.2), reynolds: float | None = None,
                    design: tuple[float, float] | None = None) -> Path:
    """Write the open-water diagram KT, 10 KQ, eta0 against J for several P/D to ``path``.

    Parameters
    ----------
    path : str or Path
        Output image file (PNG).
    area_ratio : float
        AE/A0 [-].
    blades : int
        Z [-].
    pitch_ratios : sequence of float
        P/D values [-] of the curves.
    reynolds : float, optional
        Reynolds number at 0.75 R [-] (None: the uncorrected table, fitted at Re = 2e6; not
        identical to ``reynolds=2e6``, whose correction has a small offset there).
    design : (float, float), optional
        (P/D [-], J [-]) of a design point to mark.
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 6))
    for i, pd in enumerate(pitch_ratios):
        et, _ = extended_blocks(pd, area_ratio, blades, reynolds)
        j = np.linspace(0.0, et[E_J0], 200)
        kt, kq = wageningen_kt_kq(j, pd, area_ratio, blades, reynolds)
        eta = open_water_efficiency(j, kt, kq)
        c = f"C{i}"
        ax.plot(j, kt, "-", color=c, label=f"KT  P/D={pd:g}")
        ax.plot(j, 10.0 * kq, "--", color=c, label=f"10KQ P/D={pd:g}")
        ax.plot(j, eta, ":", color=c, label=f"eta0 P/D={pd:g}")
        k = int(np.argmax(eta))
        ax.plot(j[k], eta[k], "o", color=c)
    if design is not None:
        pd, jd = design
        kt, kq = wageningen_kt_kq(jd, pd, area_ratio, blades, reynolds)
        ax.plot([jd, jd, jd], [kt, 10 * kq, open_water_efficiency(jd, kt, kq)], "kx",
                label=f"design point P/D={pd:g}, J={jd:.3f}")
    re = "uncorrected, Re = 2e6 table" if reynolds is None else f"Re = {reynolds:.2g}"
    ax.set_title(f"Wageningen B{blades}-{round(100 * area_ratio)} open water ({re})")
    ax.set_xlabel("J = Va / (n D) [-]")
    ax.set_ylabel("KT, 10 KQ, eta0 [-]")
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


def loss_factor_curves(params: np.ndarray, h_over_r: np.ndarray,
                       operating_points) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """beta_tv and beta_qv of a propeller (kernel parameters) against h/R at operating points.

    Parameters
    ----------
    params : ndarray
        Propeller kernel parameters (:func:`physics.propeller.params.build_propeller_params`).
    h_over_r : ndarray
        Relative submergences [-].
    operating_points : sequence of (float, float)
        (ship speed u [m/s], shaft speed n [rev/s]) pairs.

    Returns
    -------
    list of (J, beta_tv, beta_qv)
        Advance ratio [-] of each point and its loss factors [-] over ``h_over_r``.
    """
    radius = 0.5 * params[pk.P_DIAMETER]
    out = np.zeros(pk.N_OUTPUTS)
    curves = []
    for u, n in operating_points:
        bt = np.empty(h_over_r.shape)
        bq = np.empty(h_over_r.shape)
        for i, x in enumerate(h_over_r):
            pk.propeller_forces(params, u, n, 0.0, -x * radius, out)
            bt[i] = out[pk.O_BETA_T]
            bq[i] = out[pk.O_BETA_Q]
        curves.append((out[pk.O_J], bt, bq))
    return curves


def plot_loss_factor(path: str | Path, params: np.ndarray, operating_points,
                     onset: float = 1.5) -> Path:
    """Write beta_tv and beta_qv against h/R at several propeller loadings to ``path``.

    Parameters
    ----------
    path : str or Path
        Output image file (PNG).
    params : ndarray
        Propeller kernel parameters.
    operating_points : sequence of (float, float)
        (ship speed u [m/s], shaft speed n [rev/s]) pairs; lower J = heavier loading.
    onset : float
        Ventilation onset h/R [-] (marked).
    """
    plt = _pyplot()
    x = np.linspace(-1.5, 3.0, 451)
    fig, ax = plt.subplots(figsize=(7, 5))
    for i, (j, bt, bq) in enumerate(loss_factor_curves(params, x, operating_points)):
        ax.plot(x, bt, "-", color=f"C{i}", label=f"beta_tv, J = {j:.2f}")
        ax.plot(x, bq, "--", color=f"C{i}", label="beta_qv = beta_tv^m")
    ax.axvline(-1.0, color="k", lw=0.5)
    ax.axvline(onset, color="k", lw=0.5, ls=":")
    ax.set_xlabel("h / R [-] (h: shaft depth below the local free surface)")
    ax.set_ylabel("loss factor [-]")
    ax.set_title("Thrust / torque loss from emergence and ventilation (after Smogeli 2006)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path
