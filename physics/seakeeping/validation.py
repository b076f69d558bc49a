"""Validation runs of the 6-DoF model: decays, RAOs, added resistance, parametric roll.

Used by the tests and by ``shipsim seakeeping``; every function runs the time-domain model
(:class:`~physics.seakeeping.simulation.ShipMotions`) and reduces its record to the quantity a
naval architect compares with an independent reference.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from physics.atomic import save_figure
from physics.constants import KNOT, G
from physics.seakeeping import layout as L
from physics.seakeeping.dynamics_kernels import resistance
from physics.seakeeping.simulation import ShipMotions
from physics.waves.realisation import WaveComponents, dispersion_wavenumber, regular_wave

__all__ = ["fit_decay", "first_cycle_period", "decay_period_readings", "cummins_decay_reference",
           "decay_test", "speed_keeping_thrust",
           "harmonic_amplitude", "regular_wave_rao", "regular_wave_added_resistance",
           "parametric_roll_run", "rao_comparison", "added_resistance_comparison",
           "plot_rao_comparison", "plot_added_resistance_comparison"]

_DOF_STATE = {"heave": L.S_Z, "roll": L.S_ROLL, "pitch": L.S_PITCH}


def fit_decay(t: np.ndarray, x: np.ndarray) -> tuple[float, float]:
    """Undamped natural period [s] and damping ratio [-] of a free-decay record.

    Fits x = A exp(-zeta omega_n t) cos(omega_d t + phi) + c by non-linear least squares
    (started from the zero-crossing period and the logarithmic decrement), and returns
    2 pi / omega_n with omega_n = omega_d / sqrt(1 - zeta^2).
    """
    from scipy.optimize import least_squares

    x = np.asarray(x, float)
    t = np.asarray(t, float)
    xc = x - x[-1]
    up = np.nonzero((xc[:-1] < 0) & (xc[1:] >= 0))[0]
    if len(up) < 2:
        raise ValueError("the record holds fewer than two zero up-crossings; run it longer")
    td = float(np.mean(np.diff(t[up])))
    wd0 = 2 * math.pi / td

    def model(p):
        a, zeta, wd, phi, c = p
        wn = wd / math.sqrt(max(1.0 - zeta * zeta, 1e-9))
        return a * np.exp(-zeta * wn * t) * np.cos(wd * t + phi) + c - x

    p0 = [abs(x[0] - x[-1]) or 1e-3, 0.05, wd0, 0.0, float(x[-1])]
    fit = least_squares(model, p0, bounds=([0, 0, 0.2 * wd0, -2 * math.pi, -np.inf],
                                           [np.inf, 0.9, 5 * wd0, 2 * math.pi, np.inf]))
    a, zeta, wd, phi, c = fit.x
    wn = wd / math.sqrt(1.0 - zeta * zeta)
    return 2 * math.pi / wn, float(zeta)


def first_cycle_period(t: np.ndarray, x: np.ndarray, x0: float) -> tuple[float, float]:
    """Undamped period [s] and damping ratio [-] from a decay's first cycle (model-basin style).

    The record ``x`` (offset from equilibrium) is released at t = 0 from ``x0`` at rest; the
    damped period T_d is the time to the next peak of the same sign (located by a parabola
    through the three samples around it), the logarithmic decrement delta = ln(x0 / x_peak)
    gives zeta = delta / sqrt(4 pi^2 + delta^2), and T_n = T_d sqrt(1 - zeta^2). The peak is
    the first one after the record has swung to the other side of the equilibrium.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float) * math.copysign(1.0, x0)
    below = np.nonzero(x < 0.0)[0]
    if len(below) == 0:
        raise ValueError("the record does not cross the equilibrium; overdamped or too short")
    d = np.diff(x)
    peaks = np.nonzero((d[:-1] > 0) & (d[1:] <= 0))[0] + 1
    peaks = peaks[peaks > below[0]]  # the first peak after the swing to the other side
    if len(peaks) == 0:
        raise ValueError("the record holds no peak of the release's sign; run it longer")
    i = peaks[0]
    y0, y1, y2 = x[i - 1], x[i], x[i + 1]
    den = y0 - 2.0 * y1 + y2
    shift = 0.5 * (y0 - y2) / den if den != 0.0 else 0.0
    td = t[i] + shift * (t[i + 1] - t[i])
    peak = y1 - 0.25 * (y0 - y2) * shift
    delta = math.log(abs(x0) / peak)
    zeta = delta / math.sqrt(4.0 * math.pi**2 + delta**2)
    return float(td * math.sqrt(1.0 - zeta * zeta)), float(zeta)


def decay_period_readings(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray,
                          added_mass_inf: float, inertia: float, stiffness: float, *,
                          duration: float = 40.0, dt: float = 0.05) -> dict:
    """The natural period [s] of one DOF as the usual readings give it, from exact linear theory.

    For a lightly damped DOF with slowly varying coefficients every reading gives
    2 pi sqrt((I + A(omega_n)) / C); for a heavily damped one whose A and B change across the
    resonance (heave and pitch of a ship) they part, because the decay mixes the ship's mode
    with modes of the radiation memory. The record is the exact decay from rest
    (:func:`cummins_decay_reference`); the readings:

    - ``estimate``: omega^2 (I + A(omega)) = C solved on the table
      (:func:`physics.seakeeping.ship.uncoupled_natural_frequency`);
    - ``fit``: a damped cosine fitted to the record over ``duration`` (:func:`fit_decay`);
    - ``first_cycle``: first cycle's period and logarithmic decrement (:func:`first_cycle_period`);
    - ``decay_spectrum_peak``: 2 pi / the frequency of the largest |X(omega)|, the Fourier
      transform of the record;
    - ``response_peak``: 2 pi / the frequency of the largest |H(omega)|,
      H = 1 / (C - omega^2 (I + A) + i omega B) (the RAO's resonance).

    Units as in :func:`cummins_decay_reference`; the spectra are searched on the table's range
    every 1e-4 rad/s.
    """
    from physics.seakeeping.ship import uncoupled_natural_frequency

    omega = np.asarray(omega, float)
    a_tab = np.asarray(added_mass, float)
    b_tab = np.asarray(damping, float)
    w_n = uncoupled_natural_frequency(omega, a_tab, added_mass_inf, inertia, stiffness)
    w = np.arange(omega[0], omega[-1], 1e-4)
    out = {"estimate": 2.0 * math.pi / w_n}
    t = np.arange(1, int(round(duration / dt)) + 1) * dt
    x = cummins_decay_reference(omega, a_tab, b_tab, added_mass_inf, inertia, stiffness, 1.0, t)
    out["fit"] = fit_decay(t, x)[0]
    out["first_cycle"] = first_cycle_period(np.r_[0.0, t], np.r_[1.0, x], 1.0)[0]
    m = inertia + np.interp(w, omega, a_tab)
    b = np.interp(w, omega, b_tab)
    den = stiffness - w * w * m + 1j * w * b
    out["decay_spectrum_peak"] = 2.0 * math.pi / w[np.argmax(np.abs((1j * w * m + b) / den))]
    out["response_peak"] = 2.0 * math.pi / w[np.argmax(1.0 / np.abs(den))]
    return out


def cummins_decay_reference(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray,
                            added_mass_inf: float, inertia: float, stiffness: float,
                            offset: float, t: np.ndarray, *, omega_max: float = 30.0,
                            d_omega: float = 5e-4) -> np.ndarray:
    """Free decay of one DOF from rest at ``offset``, from its frequency-domain coefficients.

    An independent reference for the time-domain decay (no retardation function, convolution
    or integrator): the Cummins equation of one DOF, (I + A_inf) x'' + int K x' + C x = 0,
    released from x(0) = x0 at rest after a rest at x0, has the Fourier transform

        X(omega) = x0 [i omega (I + A(omega)) + B(omega)] / [C - omega^2 (I + A(omega))
                   + i omega B(omega)],

    and, x being causal, x(t) = 2/pi int_0^inf Re X(omega) cos(omega t) d omega for t > 0
    (midpoint rule on a grid of ``d_omega`` up to ``omega_max`` [rad/s]).

    The coefficients are interpolated linearly on the database grid ``omega`` (rad/s);
    below its first frequency A is held and B falls linearly to 0 at omega = 0; above its last
    frequency omega_N, A(omega) = A_inf + (A(omega_N) - A_inf) (omega_N / omega)^2 and
    B(omega) = B(omega_N) (omega_N / omega)^4 (the decay of the potential-flow coefficients at
    high frequency). Units: ``inertia``, ``added_mass`` [kg or kg m^2], ``damping`` [N s/m or
    N m s], ``stiffness`` [N/m or N m], ``t`` [s]; returns x(t) in the unit of ``offset``.
    """
    omega = np.asarray(omega, float)
    a_db = np.asarray(added_mass, float)
    b_db = np.asarray(damping, float)
    w = (np.arange(int(omega_max / d_omega)) + 0.5) * d_omega
    a = np.interp(w, omega, a_db)
    b = np.interp(w, omega, b_db)
    low = w < omega[0]
    b[low] = b_db[0] * w[low] / omega[0]
    high = w > omega[-1]
    r = omega[-1] / w[high]
    a[high] = added_mass_inf + (a_db[-1] - added_mass_inf) * r**2
    b[high] = b_db[-1] * r**4
    m = inertia + a
    x_w = offset * (1j * w * m + b) / (stiffness - w * w * m + 1j * w * b)
    t = np.asarray(t, float)
    out = np.empty_like(t)
    for k0 in range(0, t.shape[0], 256):  # in blocks: the cosine table stays small
        tt = t[k0:k0 + 256]
        out[k0:k0 + 256] = (2.0 / math.pi) * d_omega * (np.cos(np.outer(tt, w)) @ x_w.real)
    return out


def _calm(n: int = 2) -> WaveComponents:
    return regular_wave(0.0, 0.5)


def decay_test(ship: ShipMotions, dof: str, offset: float, duration: float,
               speed: float = 0.0, mode_shape=None) -> tuple[float, float, xr.Dataset]:
    """Release the ship from ``offset`` [m or rad] in ``dof`` (heave, roll, pitch) in calm water.

    With ``mode_shape`` (6,) (from :class:`~physics.seakeeping.ship.ShipParticulars`, 1 in
    ``dof``) the initial offset follows the coupled mode (heave with its pitch, roll with its
    sway and yaw), so the decay shows that mode alone and its period is well defined even when
    two modes have close periods (heave and pitch of this ship). Returns the fitted undamped
    period [s], damping ratio [-] and the record.
    """
    if dof not in _DOF_STATE:
        raise ValueError(f"dof = {dof!r}; allowed: {sorted(_DOF_STATE)}")
    off = np.zeros(6)
    if mode_shape is None:
        off[_DOF_STATE[dof]] = offset
    else:
        shape = np.asarray(mode_shape, float)
        off[2:5] = offset * shape[2:5]  # the restoring DOFs (z, roll, pitch) of the mode
    ship.reset(_calm(), speed=speed, offset=off)
    thrust = float(resistance(ship.model.res_u, ship.model.res_r, speed))
    ds = ship.run(duration, thrust)
    x = ds[{"heave": "z", "roll": "roll", "pitch": "pitch"}[dof]].values
    x = x - ship.equilibrium[_DOF_STATE[dof]]
    period, zeta = fit_decay(ds["time"].values, x)
    return period, zeta, ds


def speed_keeping_thrust(ship: ShipMotions, speed: float, *, time_constant: float = 10.0):
    """A thrust law holding the surge speed at ``speed`` [m/s] (for runs at a prescribed speed).

    T = R(U) + m/tau (U - u) + integral term (time constant 5 tau), shared by the two
    propellers: it stands in for the propulsion plant where only the motions are of interest.
    """
    mass = float(ship.model.params[L.P_MASS])
    r0 = float(resistance(ship.model.res_u, ship.model.res_r, speed))
    gain = mass / time_constant
    dt = ship.dt
    integral = [0.0]

    def thrust(t, s):
        err = speed - s[L.S_U]
        integral[0] += gain / (5.0 * time_constant) * err * dt
        total = r0 + gain * err + integral[0]
        return np.array([0.5 * total, 0.5 * total])

    return thrust


def harmonic_amplitude(t: np.ndarray, x: np.ndarray, omega: float) -> complex:
    """Complex amplitude of x at frequency omega [rad/s] by least squares (mean removed)."""
    a = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    c = np.linalg.lstsq(a, x, rcond=None)[0]
    return complex(c[0], -c[1])


def regular_wave_rao(ship: ShipMotions, omega: float, *, amplitude: float = 0.5,
                     speed: float = 0.0, heading: float = math.pi, duration: float = 300.0,
                     transient: float = 150.0) -> dict[str, float]:
    """Heave [m/m] and pitch [rad/m] response amplitudes in a small regular wave.

    The ship sails at ``speed`` [m/s] (speed-keeping thrust) in a regular wave of frequency
    ``omega`` [rad/s] and amplitude [m]; the amplitudes at the encounter frequency are fitted
    over the record after ``transient`` [s].
    """
    k = float(dispersion_wavenumber(np.array([omega]))[0])
    omega_e = abs(omega - k * speed * math.cos(heading))
    ship.reset(regular_wave(amplitude, omega, heading), speed=speed)
    ds = ship.run(duration, speed_keeping_thrust(ship, speed))
    t = ds["time"].values
    m = t > transient
    out = {}
    for name, var in (("heave", "z"), ("pitch", "pitch"), ("roll", "roll")):
        out[name] = abs(harmonic_amplitude(t[m], ds[var].values[m], omega_e)) / amplitude
    return out


def regular_wave_added_resistance(ship: ShipMotions, omega: float, *, amplitude: float = 1.0,
                                  speed: float, duration: float = 300.0,
                                  settle: float = 150.0) -> float:
    """Mean added resistance [N] in regular head waves at a held speed.

    The speed is held at ``speed`` [m/s] by :func:`speed_keeping_thrust`; after ``settle`` [s]
    the added resistance is the mean thrust minus the mean still-water resistance (the viscous
    surge force), i.e. minus the mean surge wave force the model produces (almost all from the
    Froude-Krylov and hydrostatic pressure on the moving hull). Divide by amplitude^2 for the
    transfer function.
    """
    ship.reset(regular_wave(amplitude, omega), speed=speed)
    ds = ship.run(duration, speed_keeping_thrust(ship, speed))
    keep = ds["time"].values > settle
    thrust = ds["force_thrust"].values[keep, 0].mean()
    still_water = -ds["force_viscous"].values[keep, 0].mean()
    return float(thrust - still_water)


def parametric_roll_run(ship: ShipMotions, *, wavelength: float, amplitude: float,
                        speed: float, duration: float = 600.0,
                        initial_roll: float = math.radians(0.5)) -> xr.Dataset:
    """Regular head waves of ``wavelength`` [m] and ``amplitude`` [m] at ``speed`` [m/s]."""
    k = 2 * math.pi / wavelength
    omega = math.sqrt(G * k)
    ship.reset(regular_wave(amplitude, omega, math.pi), speed=speed,
               offset=[0, 0, 0, initial_roll, 0, 0])
    ds = ship.run(duration, speed_keeping_thrust(ship, speed))
    ds.attrs["encounter_period_s"] = 2 * math.pi / (omega + k * speed)
    return ds


def plot_rao_comparison(ds: xr.Dataset, path) -> None:
    """Figure overlaying time-domain and frequency-domain heave and pitch RAOs per speed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for ax, dof, unit in ((axes[0], "heave", "m/m"), (axes[1], "pitch", "deg/m")):
        scale = 1.0 if dof == "heave" else math.degrees(1.0)
        for i, u in enumerate(ds["speed_kn"].values):
            c = f"C{i}"
            ax.plot(ds["omega"], scale * ds[f"{dof}_fd"].sel(speed_kn=u), "-", color=c,
                    label=f"frequency domain (Capytaine database), {u:.0f} kn")
            ax.plot(ds["omega"], scale * ds[f"{dof}_td"].sel(speed_kn=u), "o", color=c,
                    label=f"time domain (blended non-linear), {u:.0f} kn")
        ax.set_xlabel("wave frequency [rad/s]")
        ax.set_ylabel(f"{dof} RAO [{unit}]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Head seas: heave and pitch RAOs, small regular waves")
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def plot_added_resistance_comparison(omega, model, empirical, lpp: float, path, *,
                                     speed_kn: float) -> None:
    """Figure: the model's regular-wave added resistance against the empirical estimate.

    ``omega`` [rad/s]; ``model``, ``empirical`` the non-dimensional sigma_aw =
    R_aw / (rho g zeta^2 B^2 / L) at those frequencies; ``lpp`` [m] for the lambda/L axis.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    omega = np.asarray(omega, float)
    lam = 2.0 * math.pi * G / omega**2 / lpp
    fig, ax = plt.subplots(figsize=(6.5, 4), constrained_layout=True)
    ax.plot(lam, empirical, "-", color="C0", label="empirical (STAwave-2 type)")
    ax.plot(lam, model, "o-", color="C1", label="time domain (blended non-linear)")
    ax.set_xlabel("wavelength / ship length [-]")
    ax.set_ylabel("sigma_aw = R_aw / (rho g zeta^2 B^2 / L) [-]")
    ax.set_xlim(0.3, 3.0)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(f"Added resistance in regular head waves, {speed_kn:.0f} kn")
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def _progress(total: int, desc: str, show: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="run", disable=not show)


def rao_comparison(ship_cfg, sk_cfg, *, speeds_kn=(0.0, 24.0), omegas=None,
                   amplitude: float = 0.25, progress: bool = False) -> xr.Dataset:
    """Time-domain heave and pitch RAOs in small regular head waves against the database's.

    For each speed [kn] and wave frequency [rad/s] the time-domain model sails in a regular
    head wave of ``amplitude`` [m] (:func:`regular_wave_rao`); the frequency-domain RAOs come
    from the same hull's Capytaine database (:func:`physics.seakeeping.rao.frequency_domain_rao`,
    zero-speed coefficients at the encounter frequency). Returns a Dataset with ``heave_td``,
    ``heave_fd`` [m/m], ``pitch_td``, ``pitch_fd`` [rad/m] over (speed_kn, omega), for
    :func:`plot_rao_comparison`.
    """
    from physics.hydro.database import load_database
    from physics.seakeeping.rao import frequency_domain_rao
    from physics.seakeeping.ship import build_ship_motions

    omegas = np.linspace(0.3, 1.1, 9) if omegas is None else np.asarray(omegas, float)
    speeds_kn = np.asarray(speeds_kn, float)
    db = load_database(ship_cfg)
    shape = (speeds_kn.size, omegas.size)
    out = {f"{d}_{s}": np.empty(shape) for d in ("heave", "pitch") for s in ("td", "fd")}
    with _progress(shape[0] * shape[1], "RAOs", progress) as bar:
        for i, kn in enumerate(speeds_kn):
            u = float(kn) * KNOT
            sm, part = build_ship_motions(ship_cfg, sk_cfg, speed=u)
            m = np.zeros((6, 6))
            m[:3, :3] = part.mass * np.eye(3)
            m[3:, 3:] = part.inertia
            fd = np.abs(frequency_domain_rao(db, m, part.stiffness, omegas, speed=u))
            out["heave_fd"][i] = fd[:, 2]
            out["pitch_fd"][i] = fd[:, 4]
            for j, w in enumerate(omegas):
                r = regular_wave_rao(sm, float(w), amplitude=amplitude, speed=u)
                out["heave_td"][i, j] = r["heave"]
                out["pitch_td"][i, j] = r["pitch"]
                bar.update()
    units = {"heave": "m/m", "pitch": "rad/m"}
    return xr.Dataset(
        {k: (("speed_kn", "omega"), v, {"units": units[k.split("_")[0]]}) for k, v in out.items()},
        coords={"speed_kn": ("speed_kn", speeds_kn, {"units": "kn"}),
                "omega": ("omega", omegas, {"units": "rad/s"})},
        attrs={"wave_amplitude_m": amplitude, "heading_deg": 180.0})


def added_resistance_comparison(ship_cfg, sk_cfg, *, speed_kn: float = 20.0, omegas=None,
                                amplitude: float = 1.0, progress: bool = False) -> xr.Dataset:
    """The model's mean added resistance in regular head waves against the empirical one.

    Time domain: :func:`regular_wave_added_resistance` at the held speed; empirical: the
    STAwave-2-type motion and reflection parts of :mod:`physics.seakeeping.added_resistance`
    from the ship's main particulars (C_B from the equilibrium volume, k_yy / L_pp from the mass
    config). Returns ``sigma_td`` and ``sigma_empirical``, the non-dimensional
    sigma_aw = R_aw / (rho g zeta^2 B^2 / L_pp), over ``omega`` [rad/s], for
    :func:`plot_added_resistance_comparison`.
    """
    from physics.seakeeping.added_resistance import (
        motion_added_resistance,
        reflection_added_resistance,
    )
    from physics.seakeeping.ship import build_ship_motions

    omegas = np.linspace(0.3, 0.9, 13) if omegas is None else np.asarray(omegas, float)
    u = float(speed_kn) * KNOT
    sm, part = build_ship_motions(ship_cfg, sk_cfg, speed=u)
    h = ship_cfg.hull
    cb = part.volume / (h.lpp * h.beam * h.draft)
    rho, g = float(sm.model.params[L.P_RHO]), float(sm.model.params[L.P_G])
    norm = rho * g * h.beam**2 / h.lpp
    td = np.empty(omegas.size)
    with _progress(omegas.size, "added resistance", progress) as bar:
        for j, w in enumerate(omegas):
            td[j] = regular_wave_added_resistance(sm, float(w), amplitude=amplitude,
                                                  speed=u) / amplitude**2 / norm
            bar.update()
    emp = (motion_added_resistance(omegas, u, lpp=h.lpp, beam=h.beam, draft=h.draft, cb=cb,
                                   kyy=ship_cfg.mass.kyy / h.lpp)
           + reflection_added_resistance(omegas, u, lpp=h.lpp, beam=h.beam, draft=h.draft))
    return xr.Dataset(
        {"sigma_td": ("omega", td, {"units": "-"}),
         "sigma_empirical": ("omega", emp / norm, {"units": "-"})},
        coords={"omega": ("omega", omegas, {"units": "rad/s"})},
        attrs={"speed_kn": float(speed_kn), "wave_amplitude_m": amplitude, "lpp_m": h.lpp,
               "normalisation": "R_aw / (rho g zeta^2 B^2 / L_pp)"})


def decay_comparison(ship_cfg, sk_cfg, *, duration: float = 40.0,
                     offsets=(("heave", 0.3), ("pitch", 0.3 * math.pi / 180.0)),
                     progress: bool = False) -> xr.Dataset:
    """Single-DOF heave and pitch decays against the exact linear Cummins solution.

    Each DOF alone is released from its offset [m or rad] in calm water at zero speed
    (:func:`decay_test`) and compared with :func:`cummins_decay_reference` from the same
    database coefficients. Returns the records ``<dof>_td`` and ``<dof>_exact`` (offset from
    the equilibrium) over ``time`` [s], and as attributes the fitted periods [s] and damping
    ratios and the readings of the exact decay's period ``<dof>_reading_<name>_s``
    (:func:`decay_period_readings`, ``estimate`` among them), for :func:`plot_decay_comparison`.
    """
    from physics.hydro.database import load_database
    from physics.seakeeping.ship import build_ship_motions

    db = load_database(ship_cfg)
    data, attrs, t = {}, {}, None
    with _progress(len(offsets), "decays", progress) as bar:
        for dof, offset in offsets:
            i = _DOF_STATE[dof]
            free = [False] * 6
            free[i] = True
            sm, part = build_ship_motions(ship_cfg, sk_cfg, speed=0.0, free_dofs=free)
            period, zeta, ds = decay_test(sm, dof, offset, duration)
            t = ds["time"].values
            inertia = part.mass if i == 2 else part.inertia[i - 3, i - 3]
            ref = cummins_decay_reference(db.omega.values, db.added_mass.values[:, i, i],
                                          db.radiation_damping.values[:, i, i],
                                          float(db.added_mass_inf.values[i, i]), inertia,
                                          part.stiffness[i, i], offset, t)
            unit = "m" if dof == "heave" else "rad"
            x = ds[{"heave": "z", "pitch": "pitch", "roll": "roll"}[dof]].values
            data[f"{dof}_td"] = ("time", x - sm.equilibrium[i], {"units": unit})
            data[f"{dof}_exact"] = ("time", ref, {"units": unit})
            p_ref, z_ref = fit_decay(t, ref)
            attrs.update({f"{dof}_period_td_s": period, f"{dof}_period_exact_s": p_ref,
                          f"{dof}_zeta_td": zeta, f"{dof}_zeta_exact": z_ref})
            readings = decay_period_readings(
                db.omega.values, db.added_mass.values[:, i, i],
                db.radiation_damping.values[:, i, i], float(db.added_mass_inf.values[i, i]),
                inertia, part.stiffness[i, i], duration=duration)
            attrs.update({f"{dof}_reading_{k}_s": v for k, v in readings.items()})
            bar.update()
    return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})}, attrs=attrs)


def plot_decay_comparison(ds: xr.Dataset, path) -> None:
    """Figure: time-domain decays against the exact linear solution (:func:`decay_comparison`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dofs = [v[:-3] for v in ds.data_vars if v.endswith("_td")]
    fig, axes = plt.subplots(1, len(dofs), figsize=(5 * len(dofs), 3.6), constrained_layout=True)
    for ax, dof in zip(np.atleast_1d(axes), dofs, strict=True):
        scale, unit = (1.0, "m") if dof == "heave" else (math.degrees(1.0), "deg")
        p_ex, p_td = ds.attrs[f"{dof}_period_exact_s"], ds.attrs[f"{dof}_period_td_s"]
        ax.plot(ds["time"], scale * ds[f"{dof}_exact"], "-", color="C0",
                label=f"exact linear (inverse Fourier), T = {p_ex:.2f} s")
        ax.plot(ds["time"], scale * ds[f"{dof}_td"], "--", color="C1",
                label=f"time domain (RK4, convolution), T = {p_td:.2f} s")
        keys = [k for k in ds.attrs if k.startswith(f"{dof}_reading_")]
        if keys:
            est = ds.attrs[f"{dof}_reading_estimate_s"]
            names = {"fit": "fit", "first_cycle": "1st cycle", "decay_spectrum_peak":
                     "spectrum peak", "response_peak": "RAO peak"}
            lines = [f"estimate {est:.2f} s; exact decay read as:"]
            lines += [f"{label} {ds.attrs[f'{dof}_reading_{k}_s'] / est - 1:+.1%}"
                      for k, label in names.items() if f"{dof}_reading_{k}_s" in ds.attrs]
            ax.text(0.98, 0.04, "\n".join(lines), transform=ax.transAxes, ha="right",
                    va="bottom", fontsize=7)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"{dof} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Single-DOF free decay in calm water, zero speed")
    save_figure(fig, path, dpi=110)
    plt.close(fig)
