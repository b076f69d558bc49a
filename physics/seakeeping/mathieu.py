"""Parametric roll against Mathieu's equation: a detuning sweep in regular head waves.

For each point of the sweep the ship sails in regular head waves of length Lpp at the speed
that puts the encounter frequency at a chosen ratio to the roll frequency, released with a
small heel. Its roll envelope's growth rate (a straight-line fit of log(envelope) over the
growth, while the roll is below 6 deg) is compared with the growth rate of the first
instability region of the damped Mathieu equation

    phi'' + 2 zeta w0 phi' + w0^2 (1 + h cos(omega_e t)) phi = 0,
    sigma = w0 sqrt((h/4)^2 - (omega_e / (2 w0) - 1)^2) - zeta w0   (first-order averaging),

with every coefficient taken from the same model, so that the check is of the roll dynamics
on the wave, not of a second estimate of the hull's stability:

- ``zeta`` and the calm-water roll frequency from a calm-water roll decay at the same speed
  (:func:`physics.seakeeping.validation.decay_test`); ``w0`` is that frequency scaled by the
  square root of the mean GM on the wave over the still-water GM;
- ``h`` (the amplitude of GM's harmonic at the encounter frequency over its mean: the
  equation's parametric term) from the righting moment, under the model's Froude-Krylov
  pressure, at the heave and pitch the model goes through on the wave
  (:func:`physics.hull.wave_stability.gm_at_pose`, sampled over two encounter periods of the run
  before the roll has grown).

The quasi-static GM swing (the hull balanced on a frozen wave, crest and trough amidships,
:func:`physics.hull.wave_stability.gm_on_wave`) is reported beside it.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from physics.constants import G

__all__ = ["mathieu_growth_rate", "mathieu_sweep", "plot_mathieu_sweep", "envelope_growth_rate",
           "band_edges", "mathieu_curve"]

EDGE_MARGIN = 0.05
"""Distance in encounter-frequency ratio [-] from a band edge of Mathieu's equation within which
a sweep point's growth rate is not judged: the rate changes sign there, and the edge itself is
uncertain by about this much (the roll frequency from a decay fit, GM's higher harmonics on
the wave). The edges are compared on their own (:func:`band_edges`)."""


def mathieu_growth_rate(omega_e: float, w0: float, h: float, zeta: float) -> float:
    """Growth rate [1/s] of the damped Mathieu equation's first region (module docstring)."""
    detune = omega_e / (2.0 * w0) - 1.0
    return w0 * math.sqrt(max((h / 4.0) ** 2 - detune**2, 0.0)) - zeta * w0


def mathieu_curve(ds: xr.Dataset, ratios: np.ndarray, h=None) -> np.ndarray:
    """Mathieu's growth rate [1/s] at ``ratios`` (encounter over roll frequency on the wave).

    The coefficients (``w0``, ``zeta``, and ``h`` unless given) are interpolated between the
    sweep's points, as they vary a little with the speed.
    """
    x = ds["ratio_wave"].values
    order = np.argsort(x)
    xs = x[order]
    w0 = np.interp(ratios, xs, ds["w0"].values[order])
    zeta = np.interp(ratios, xs, ds["zeta"].values[order])
    hh = np.interp(ratios, xs, ds["h"].values[order]) if h is None else np.broadcast_to(
        h, np.shape(ratios))
    return np.array([mathieu_growth_rate(r * w, w, a, z)
                     for r, w, a, z in zip(ratios, w0, hh, zeta, strict=True)])


def band_edges(ratios: np.ndarray, rates: np.ndarray) -> tuple[float, float]:
    """Lower and upper edge [-] of the unstable band: the zero crossings of ``rates`` [1/s].

    Linear interpolation between the points where the rate changes sign, around the largest
    rate; NaN for an edge with no sign change on its side.
    """
    order = np.argsort(ratios)
    x, y = np.asarray(ratios, float)[order], np.asarray(rates, float)[order]
    i = int(np.nanargmax(y))
    if not y[i] > 0:
        return math.nan, math.nan

    def cross(j0, j1):
        return float(x[j0] + (x[j1] - x[j0]) * y[j0] / (y[j0] - y[j1]))

    lo = next((cross(j, j + 1) for j in range(i - 1, -1, -1) if y[j] <= 0 < y[j + 1]),
              math.nan)
    hi = next((cross(j, j + 1) for j in range(i, x.size - 1) if y[j] > 0 >= y[j + 1]),
              math.nan)
    return lo, hi


def envelope_growth_rate(t: np.ndarray, roll: np.ndarray, period: float, *,
                         t_start: float = 40.0, roll_max: float = math.radians(6.0)) -> float:
    """Growth rate [1/s] of the roll envelope (maxima of |roll| over windows of ``period``).

    Fitted as a straight line of log(envelope) against time over the windows after ``t_start``
    [s] whose envelope is below ``roll_max`` [rad]; NaN with fewer than four windows.
    """
    edges = np.arange(0.0, t[-1], period)
    env = np.array([np.abs(roll[(t >= a) & (t < a + period)]).max() for a in edges[:-1]])
    mid = 0.5 * (edges[:-1] + edges[1:])
    use = (mid > t_start) & (env < roll_max) & (env > 0.0)
    if use.sum() < 4:
        return math.nan
    return float(np.polyfit(mid[use], np.log(env[use]), 1)[0])


def mathieu_sweep(ratios, *, ship=None, seakeeping=None, amplitude: float = 0.8,
                  duration: float = 300.0, mesh_scale: float = 1.0,
                  initial_roll: float = math.radians(0.5)) -> xr.Dataset:
    """The detuning sweep: model and Mathieu growth rates at each ``ratios`` [-].

    ``ratios`` are encounter frequencies over the calm-water roll frequency at zero speed (they
    set the speeds); ``ship``, ``seakeeping`` default to the reference ro-pax configs;
    ``amplitude`` [m] of the waves (length Lpp); ``duration`` [s] of each run; ``mesh_scale``
    scales the ship's panel resolution [-] (a mesh-file hull has only its file's: 1).
    """
    from physics.config import load
    from physics.config.hull import ShipConfig
    from physics.config.seakeeping import SeakeepingConfig
    from physics.hull.forms import hull_mesh, resolution_applies
    from physics.hull.panels import PanelIntegrator
    from physics.hull.wave_stability import gm_at_pose, gm_on_wave
    from physics.seakeeping.ship import build_ship_motions
    from physics.seakeeping.validation import (
        decay_test,
        harmonic_amplitude,
        parametric_roll_run,
    )

    ship = ship or load(ShipConfig, "ships/ropax.yaml")
    sk = seakeeping or load(SeakeepingConfig, "seakeeping/ropax.yaml")
    if mesh_scale != 1.0 and not resolution_applies(ship.hull):
        raise ValueError(f"mesh_scale = {mesh_scale}: ship '{ship.name}' has a mesh-file hull; "
                         "allowed: 1.0")
    res = ship.mesh if mesh_scale == 1.0 else ship.mesh.scaled(mesh_scale)
    mesh = hull_mesh(ship.hull, res, name=ship.name)
    mass, cg = ship.mass.mass, np.array(ship.mass.cg, dtype=np.float64)
    integ = PanelIntegrator(mesh, cg)
    lpp = ship.hull.lpp
    k = 2.0 * math.pi / lpp
    omega = math.sqrt(G * k)
    crest, trough = gm_on_wave(mesh, mass, cg, wavelength=lpp, height=2 * amplitude,
                               rho=ship.water_density)
    h_qs = (trough - crest) / (trough + crest)
    sm0, _ = build_ship_motions(ship, sk, speed=0.0, mesh=mesh)
    t_roll0, _, _ = decay_test(sm0, "roll", math.radians(2.0), 150.0)
    w_calm0 = 2.0 * math.pi / t_roll0
    rows = []
    for r in ratios:
        u = (float(r) * w_calm0 - omega) / k
        if u < 0.0:
            raise ValueError(f"ratio {r}: below the zero-speed encounter ratio "
                             f"{omega / w_calm0:.3f} of waves of length Lpp")
        sm, part = build_ship_motions(ship, sk, speed=u, mesh=mesh)
        t_roll, zeta, _ = decay_test(sm, "roll", math.radians(2.0), 150.0, speed=u)
        ds = parametric_roll_run(sm, wavelength=lpp, amplitude=amplitude, speed=u,
                                 duration=duration, initial_roll=initial_roll)
        t = ds["time"].values
        omega_e = omega + k * u
        te = 2.0 * math.pi / omega_e
        pick = np.flatnonzero((t > 60.0) & (t < 60.0 + 2.0 * te))[::3]
        if pick.size < 12:
            raise ValueError(f"ratio {r}: the run ended at {t[-1]:.0f} s "
                             f"({ds.attrs.get('stop_reason', 'completed')}), before the GM "
                             f"samples of 60 s + two encounter periods ({2 * te:.0f} s); "
                             f"duration = {duration} s")
        gms = np.array([gm_at_pose(integ, mass, [ds["x"].values[i], 0.0, ds["z"].values[i],
                                                 0.0, ds["pitch"].values[i], 0.0],
                                   wavelength=lpp, height=2 * amplitude,
                                   crest_x=-omega * t[i] / k, rho=ship.water_density)
                        for i in pick])
        gm_mean = float(gms.mean())
        h = abs(harmonic_amplitude(t[pick], gms, omega_e)) / gm_mean
        w0 = 2.0 * math.pi / t_roll * math.sqrt(gm_mean / part.gm)
        roll = ds["roll"].values
        rows.append((float(r), u, t_roll, zeta, gm_mean, h, w0, omega_e / w0,
                     mathieu_growth_rate(omega_e, w0, h, zeta),
                     mathieu_growth_rate(omega_e, w0, h_qs, zeta),
                     envelope_growth_rate(t, roll, 2.0 * math.pi / w0),
                     float(np.degrees(np.abs(roll).max()))))
    a = np.array(rows)
    names = ("speed", "roll_period", "zeta", "gm_mean", "h", "w0", "ratio_wave",
             "sigma_mathieu", "sigma_quasi_static", "sigma_model", "max_roll")
    units = ("m/s", "s", "-", "m", "-", "rad/s", "-", "1/s", "1/s", "1/s", "deg")
    return xr.Dataset({n: ("ratio", a[:, i + 1], {"units": un})
                       for i, (n, un) in enumerate(zip(names, units, strict=True))},
                      coords={"ratio": ("ratio", a[:, 0], {"units": "-"})},
                      attrs={"h_quasi_static": h_qs, "wave_amplitude_m": amplitude,
                             "wavelength_m": lpp, "duration_s": duration,
                             "edge_margin": EDGE_MARGIN, "mesh_scale": mesh_scale})


def plot_mathieu_sweep(ds: xr.Dataset, path) -> None:
    """Growth rates over the detuning: the model, Mathieu (dynamic and quasi-static GM)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from physics.atomic import save_figure

    x = ds["ratio_wave"].values
    order = np.argsort(x)
    xs = x[order]
    fine = np.linspace(xs[0] - 0.05, xs[-1] + 0.05, 301)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(fine, mathieu_curve(ds, fine), "-", color="C0",
            label="Mathieu, the model's GM swing and damping")
    ax.plot(fine, mathieu_curve(ds, fine, h=ds.attrs["h_quasi_static"]), "--", color="C0",
            alpha=0.6,
            label=f"Mathieu, quasi-static GM swing (h {ds.attrs['h_quasi_static']:.3f})")
    ax.plot(xs, ds["sigma_model"].values[order], "o", color="C3",
            label="6-DoF model, roll envelope")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("encounter frequency / roll frequency on the wave [-]")
    ax.set_ylabel("roll growth rate [1/s]")
    ax.set_title(f"Parametric roll, regular head waves lambda = Lpp, "
                 f"H = {2 * ds.attrs['wave_amplitude_m']:g} m")
    ax.grid(True, alpha=0.3)
    fig.legend(loc="upper center", ncol=1, fontsize=8, bbox_to_anchor=(0.5, 1.0))
    fig.tight_layout(rect=(0, 0, 1, 0.8))
    save_figure(fig, path, dpi=120)
    plt.close(fig)
