"""Waves: JONSWAP spectrum, realisations, and the numba kernels against a NumPy reference."""

import math

import numpy as np
import pytest
from scipy import signal

from physics.config import SeaStateConfig, from_mapping
from physics.constants import RHO_SEAWATER, G
from physics.waves import (
    JonswapShape,
    WaveComponents,
    dispersion_wavenumber,
    dynamic_pressure,
    elevation,
    encounter_frequency,
    energy_range,
    jonswap,
    kinematics,
    peak_frequency,
    period_ratios,
    realise,
)


def sea(**kw):
    base = {"hs": 6.5, "tz": 12.5, "gamma": 3.3, "heading_deg": 180.0}
    base.update(kw)
    return from_mapping(SeaStateConfig, base)


# --------------------------------------------------------------------------- spectrum
@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 7.0])
@pytest.mark.parametrize("period", [{"tz": 12.5}, {"tp": 9.0}])
def test_spectrum_integrates_to_hs2_over_16(gamma, period):
    w = np.linspace(1e-3, 40.0, 400_001)
    s = jonswap(w, 6.5, gamma=gamma, **period)
    m0 = np.trapezoid(s, w)
    assert m0 == pytest.approx(6.5**2 / 16, rel=5e-3)


@pytest.mark.parametrize(("gamma", "expected"), [(1.0, 1.408), (3.3, 1.286)])
def test_tp_over_tz_from_moments(gamma, expected):
    assert period_ratios(gamma)["tp_over_tz"] == pytest.approx(expected, rel=3e-3)


def test_pierson_moskowitz_ratios_closed_form():
    # gamma = 1: M0 = 1/5, M1 = Gamma(3/4) (5/4)^(1/4) / 5, M2 = sqrt(5 pi / 4) / 5
    r = period_ratios(1.0)
    assert r["tp_over_tz"] == pytest.approx((5 * math.pi / 4) ** 0.25, rel=1e-9)
    assert r["tp_over_t1"] == pytest.approx(math.gamma(0.75) * 1.25**0.25, rel=1e-9)


def test_spectrum_peak_and_tz_from_discrete_moments():
    w = np.linspace(1e-3, 60.0, 600_001)
    s = jonswap(w, 4.0, tz=9.0)
    m0, m2 = np.trapezoid(s, w), np.trapezoid(s * w**2, w)
    assert 2 * math.pi * math.sqrt(m0 / m2) == pytest.approx(9.0, rel=2e-3)
    assert w[np.argmax(s)] == pytest.approx(peak_frequency(tz=9.0), rel=1e-4)


def test_shape_cdf_is_a_distribution():
    shape = JonswapShape(3.3)
    assert shape.cdf(0.1) == 0.0
    assert shape.cdf(1e3) == pytest.approx(1.0, abs=1e-9)
    xs = np.linspace(0.3, 5.0, 30)
    assert np.all(np.diff([shape.cdf(x) for x in xs]) > 0)


# --------------------------------------------------------------------------- realisation
@pytest.fixture(scope="module")
def three_hour_record():
    cfg = sea()
    comps = realise(cfg, np.random.default_rng(7))
    dt = 0.25
    t = np.arange(0.0, 3 * 3600.0, dt)
    eta = elevation(comps, np.zeros((1, 2)), t)[:, 0]
    return cfg, comps, t, eta


def test_three_hour_variance_and_zero_upcrossing_period(three_hour_record):
    cfg, comps, t, eta = three_hour_record
    m0 = cfg.hs**2 / 16
    assert eta.var() == pytest.approx(m0, rel=0.03)
    up = np.count_nonzero((eta[:-1] < 0) & (eta[1:] >= 0))
    assert (t[-1] - t[0]) / up == pytest.approx(cfg.tz, rel=0.03)


def test_periodogram_matches_spectrum(three_hour_record):
    """Measure: Welch estimate (512 s Hann segments, 50 % overlap) of the 3-h record.

    (a) its cumulative energy E(omega) = int_0^omega S stays within 5 % of m0 of the target's at
    every frequency (a Kolmogorov-Smirnov-like distance; 8 seeds tried gave 1.4-3.3 %), and
    (b) its peak lies within 1.5 Welch bins (0.018 rad/s) of omega_p.
    """
    cfg, comps, t, eta = three_hour_record
    dt = t[1] - t[0]
    f, pxx = signal.welch(eta, fs=1 / dt, nperseg=int(512 / dt))
    om, s_est = 2 * np.pi * f, pxx / (2 * np.pi)
    dom = om[1] - om[0]
    e_est = np.cumsum(s_est) * dom
    wg = np.linspace(0.0, om[-1], 40_001)
    sg = jonswap(wg, cfg.hs, tz=cfg.tz, gamma=cfg.gamma)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (sg[1:] + sg[:-1]) * np.diff(wg))])
    e_tgt = np.interp(om + dom / 2, wg, cum)
    m0 = cfg.hs**2 / 16
    assert np.max(np.abs(e_est - e_tgt)) / m0 < 0.05
    assert abs(om[np.argmax(s_est)] - peak_frequency(tz=cfg.tz)) < 1.5 * dom


def test_realised_energy_and_range():
    cfg = sea()
    comps = realise(cfg, np.random.default_rng(1))
    m0 = cfg.hs**2 / 16
    wp = peak_frequency(tz=cfg.tz)
    lo, hi = energy_range(wp, JonswapShape(3.3), 0.995, 0.98)
    shape = JonswapShape(3.3)
    inside = shape.cdf(hi / wp) - shape.cdf(lo / wp)
    assert inside >= 0.995
    assert shape.cdf(hi / wp, 2) - shape.cdf(lo / wp, 2) >= 0.98
    # bin energies integrated by Simpson's rule: the realised variance is the range's share of m0
    assert comps.variance == pytest.approx(inside * m0, rel=1e-4)
    assert comps.omega[0] >= lo
    assert comps.omega[-1] <= hi
    assert comps.n == 100
    assert np.all(np.diff(comps.omega) > 0)
    assert np.all(comps.direction == math.pi)


def test_same_seed_bit_for_bit_different_seeds_differ():
    cfg = sea()
    pts = np.array([[0.0, 0.0], [50.0, 3.0]])
    t = np.linspace(0, 300, 601)
    a = elevation(realise(cfg, np.random.default_rng(42)), pts, t)
    b = elevation(realise(cfg, np.random.default_rng(42)), pts, t)
    c = elevation(realise(cfg, np.random.default_rng(43)), pts, t)
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_scaled_realisation_is_proportional():
    comps = realise(sea(), np.random.default_rng(3))
    t = np.linspace(0, 100, 201)
    e1 = elevation(comps, np.zeros((1, 2)), t)
    e2 = elevation(comps.scaled(2.0), np.zeros((1, 2)), t)
    np.testing.assert_allclose(e2, 2 * e1, rtol=1e-14, atol=1e-14)


def test_wavenumber_grid_discretisation():
    cfg = sea(discretisation={"n_components": 400, "method": "wavenumber_grid"})
    comps = realise(cfg, np.random.default_rng(5))
    k = comps.wavenumber
    dk = k[1] - k[0]
    j = k / dk
    np.testing.assert_allclose(j, np.round(j), atol=1e-9)  # integer multiples of dk
    np.testing.assert_allclose(comps.omega, np.sqrt(G * k), rtol=1e-14)
    assert comps.variance == pytest.approx(cfg.hs**2 / 16, rel=0.03)


def test_short_crested_spreading_statistics():
    # for D ~ cos^(2s)(theta/2), E[cos(theta)] = s / (s + 1)
    cfg = sea(spreading={"s": 10.0}, discretisation={"n_components": 4000})
    comps = realise(cfg, np.random.default_rng(11))
    rel = comps.direction - math.pi
    assert np.mean(np.cos(rel)) == pytest.approx(10 / 11, abs=0.01)
    assert abs(np.mean(np.sin(rel))) < 0.02


def test_still_water_is_flat():
    cfg = sea(hs=0.0)
    comps = realise(cfg, np.random.default_rng(1))
    assert np.all(elevation(comps, np.zeros((3, 2)), np.linspace(0, 10, 5)) == 0.0)


def test_dispersion_finite_depth():
    omega = np.linspace(0.2, 2.0, 19)
    for depth in (10.0, 50.0, 200.0):
        k = dispersion_wavenumber(omega, depth)
        np.testing.assert_allclose(G * k * np.tanh(k * depth), omega**2, rtol=1e-13)
    np.testing.assert_allclose(dispersion_wavenumber(omega, 5000.0), omega**2 / G, rtol=1e-12)


def test_encounter_frequency_head_and_following():
    assert encounter_frequency(0.5, 0.5**2 / G, 10.0, math.pi) == pytest.approx(
        0.5 + 0.25 / G * 10.0)
    assert encounter_frequency(0.5, 0.5**2 / G, 10.0, 0.0) == pytest.approx(0.5 - 0.25 / G * 10.0)


# --------------------------------------------------------------------------- NumPy reference
def reference_fields(c: WaveComponents, pts, t, frame_speed=0.0, stretching="none",
                     rho=RHO_SEAWATER):
    """Slow, obviously-correct NumPy version of the kernels, broadcast over (T, P, N)."""
    t = np.atleast_1d(t)[:, None, None]
    x = pts[None, :, 0, None] + frame_speed * t
    y = pts[None, :, 1, None]
    z = pts[None, :, 2, None] if pts.shape[1] > 2 else None
    a, w, k, mu, ph = c.amplitude, c.omega, c.wavenumber, c.direction, c.phase
    th = k * (x * np.cos(mu) + y * np.sin(mu)) - w * t + ph
    eta = np.sum(a * np.cos(th), axis=-1)
    if z is None:
        return eta
    d = c.depth
    zz = z
    if stretching == "wheeler":
        e = eta[..., None]
        zz = z - e if math.isinf(d) else (z - e) * d / (d + e)
    if math.isinf(d):
        fp = fu = fw = np.exp(k * zz)
    else:
        fp = np.cosh(k * (zz + d)) / np.cosh(k * d)
        fu = np.cosh(k * (zz + d)) / np.sinh(k * d)
        fw = np.sinh(k * (zz + d)) / np.sinh(k * d)
    p = rho * G * np.sum(a * fp * np.cos(th), axis=-1)
    uh = a * w * fu * np.cos(th)
    vel = np.stack([np.sum(uh * np.cos(mu), -1), np.sum(uh * np.sin(mu), -1),
                    np.sum(a * w * fw * np.sin(th), -1)], axis=-1)
    ah = a * w**2 * fu * np.sin(th)
    acc = np.stack([np.sum(ah * np.cos(mu), -1), np.sum(ah * np.sin(mu), -1),
                    -np.sum(a * w**2 * fw * np.cos(th), -1)], axis=-1)
    return eta, p, vel, acc


def _scale(ref):
    return np.max(np.abs(ref)) + 1e-300


@pytest.mark.parametrize("depth", [None, 40.0])
@pytest.mark.parametrize("stretching", ["none", "wheeler"])
@pytest.mark.parametrize("spread", [None, {"s": 4.0}])
def test_kernels_match_numpy_reference(depth, stretching, spread):
    cfg = sea(depth=depth, spreading=spread, discretisation={"n_components": 60})
    comps = realise(cfg, np.random.default_rng(2))
    rng = np.random.default_rng(9)
    pts = np.column_stack([rng.uniform(-100, 100, 40), rng.uniform(-15, 15, 40),
                           rng.uniform(-12, 1, 40)])
    t = np.linspace(0.0, 60.0, 7)
    u = 6.0
    eta_r, p_r, vel_r, acc_r = reference_fields(comps, pts, t, u, stretching)
    eta = elevation(comps, pts[:, :2], t, frame_speed=u)
    p = dynamic_pressure(comps, pts, t, frame_speed=u, stretching=stretching)
    vel, acc = kinematics(comps, pts, t, frame_speed=u, stretching=stretching)
    # 1e-12 relative to the field's magnitude: the kernels and the reference sum the same terms
    # in a different order, so they differ by round-off (~1e-15 per term) only.
    for got, ref in ((eta, eta_r), (p, p_r), (vel, vel_r), (acc, acc_r)):
        assert np.max(np.abs(got - ref)) <= 1e-12 * _scale(ref)


def test_linear_wave_consistency():
    """Pressure at z = 0 is rho g eta; w at z = 0 is d eta / dt; d u / dt by finite difference."""
    comps = realise(sea(), np.random.default_rng(4))
    pts = np.array([[0.0, 0.0, 0.0], [30.0, 5.0, 0.0]])
    t = np.array([10.0, 10.0 + 1e-4])
    eta = elevation(comps, pts[:, :2], t)
    p = dynamic_pressure(comps, pts, t, rho=1000.0)
    np.testing.assert_allclose(p, 1000.0 * G * eta, rtol=1e-12, atol=1e-9)
    vel, acc = kinematics(comps, pts, t)
    deta_dt = (eta[1] - eta[0]) / 1e-4
    np.testing.assert_allclose(vel[0, :, 2], deta_dt, rtol=1e-3, atol=1e-4)
    du_dt = (vel[1] - vel[0]) / 1e-4
    np.testing.assert_allclose(acc[0], du_dt, rtol=1e-3, atol=1e-4)


def test_moving_frame_sees_encounter_frequency():
    """A point moving with the ship sees one head-sea component at omega + k U."""
    k = 0.02
    w = math.sqrt(G * k)
    comps = WaveComponents(np.array([1.0]), np.array([w]), np.array([k]), np.array([math.pi]),
                           np.array([0.3]))
    u = 12.0
    t = np.linspace(0, 200, 2001)
    eta = elevation(comps, np.zeros((1, 2)), t, frame_speed=u)[:, 0]
    we = encounter_frequency(w, k, u, math.pi)
    np.testing.assert_allclose(eta, np.cos(-we * t + 0.3), atol=1e-12)


@pytest.mark.parametrize(
    ("points", "t", "match"),
    [
        (np.zeros((2, 2)), 0.0, "shape"),  # pressure needs z
        (np.full((2, 3), np.nan), 0.0, "finite"),
        (np.zeros((2, 3)), np.inf, "finite"),
        (np.zeros((2, 3)), np.zeros((2, 2)), "1-D"),
    ],
)
def test_bad_points_or_times(points, t, match):
    comps = realise(sea(), np.random.default_rng(1))
    with pytest.raises(ValueError, match=match):
        dynamic_pressure(comps, points, t)


def test_bad_frame_speed_and_stretching():
    comps = realise(sea(), np.random.default_rng(1))
    with pytest.raises(ValueError, match="frame_speed"):
        elevation(comps, np.zeros((1, 2)), 0.0, frame_speed=100.0)
    with pytest.raises(ValueError, match="stretching"):
        dynamic_pressure(comps, np.zeros((1, 3)), 0.0, stretching="delta")


def test_wave_dataset_components_lie_on_the_spectrum():
    """a_j^2 / (2 d_omega_j) is the target spectral density at each component (the wavenumber
    grid's amplitudes are sqrt(2 S(omega_j) d_omega_j)); a mean spacing, which the spectrum
    figure used to divide by, puts them tens of percent off on that non-uniform grid."""
    from physics.waves.dataset import wave_dataset
    from physics.waves.spectrum import jonswap

    cfg = from_mapping(SeaStateConfig, {
        "hs": 6.5, "tz": 12.5, "heading_deg": 180.0,
        "discretisation": {"n_components": 100, "method": "wavenumber_grid"}})
    comps = realise(cfg, np.random.default_rng(0))
    ds = wave_dataset(cfg, comps, np.arange(0.0, 10.0, 0.5))
    s_pts = ds["amplitude"].values ** 2 / (2 * ds["d_omega"].values)
    s_target = jonswap(ds["omega"].values, cfg.hs, tp=cfg.tp, tz=cfg.tz, gamma=cfg.gamma,
                       sigma_a=cfg.sigma_a, sigma_b=cfg.sigma_b)
    np.testing.assert_allclose(s_pts, s_target, rtol=1e-10)
    mean_dw = np.diff(np.sort(ds["omega"].values)).mean()
    off = ds["amplitude"].values ** 2 / (2 * mean_dw) / s_target - 1
    assert np.abs(off).max() > 0.2
