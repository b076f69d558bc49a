"""Figures of a wave realisation: target spectrum vs periodogram, and an elevation trace."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from physics.atomic import save_figure

__all__ = ["plot_waves"]


def plot_waves(ds: xr.Dataset, path: str | Path, *, trace_seconds: float = 600.0) -> Path:
    """Write a two-panel PNG: spectrum (target, components, Welch estimate) and eta(t)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy import signal

    t = ds["time"].values
    eta = ds["eta"].values
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), constrained_layout=True)
    ax1.plot(ds["omega_grid"], ds["spectrum"], "k-", lw=2, label="target JONSWAP")
    # each component's own width (log-spaced bins or the wavenumber grid are not uniform in
    # omega: a mean spacing would put the points off the spectrum)
    dw = ds["d_omega"].values
    ax1.plot(ds["omega"], ds["amplitude"] ** 2 / (2 * dw), ".", ms=4,
             label="components $a_j^2/(2\\Delta\\omega_j)$")
    if len(t) > 256:
        dt = t[1] - t[0]
        nper = min(len(t), int(round(256.0 / dt)))
        f, pxx = signal.welch(eta, fs=1.0 / dt, nperseg=nper)
        ax1.plot(2 * np.pi * f, pxx / (2 * np.pi), "r-", lw=1,
                 label=f"Welch estimate of the {t[-1] - t[0]:.0f} s trace")
    ax1.set_xlim(0, min(float(ds["omega_grid"].max()), 4.0 * 2 * np.pi / ds.attrs["tp_s"]))
    ax1.set_xlabel("angular frequency $\\omega$ [rad/s]")
    ax1.set_ylabel("$S(\\omega)$ [m$^2$ s/rad]")
    a = ds.attrs
    ax1.set_title(f"JONSWAP  Hs {a['hs_m']:.2f} m, Tz {a['tz_s']:.2f} s, Tp {a['tp_s']:.2f} s, "
                  f"gamma {a['gamma']:.2f}, heading {a['heading_deg']:.0f} deg, "
                  f"{ds.sizes['component']} components, seed {a['seed']}")
    ax1.legend()
    mask = t <= t[0] + trace_seconds
    ax2.plot(t[mask], eta[mask], "b-", lw=0.8)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("$\\eta$ [m]")
    ax2.set_title(f"Elevation at x = {ds['eta'].attrs.get('point_x_m', 0)} m "
                  f"(4 std = {4 * eta.std():.2f} m)")
    ax2.grid(alpha=0.3)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path
