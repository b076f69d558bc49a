"""The Horner kernels on a wavenumber grid against the general kernels (same formula)."""

import numpy as np
import pytest

from physics.config import SeaStateConfig, from_mapping
from physics.constants import RHO_SEAWATER, G
from physics.waves import dynamic_pressure, elevation, realise
from physics.waves.grid_kernels import (
    component_phasors,
    component_phasors_about,
    factor_power,
    grid_elevation_pressure,
    grid_sum_factors,
    phasors_about,
    rotate_phasors,
    rotation_factors,
)


def grid_sea(n=200):
    return from_mapping(SeaStateConfig, {
        "hs": 4.5, "tz": 9.0, "heading_deg": 180.0,
        "discretisation": {"n_components": n, "method": "wavenumber_grid"}})


@pytest.mark.parametrize("frame_speed", [0.0, 7.7])
@pytest.mark.parametrize("stretching", ["none", "wheeler"])
def test_grid_kernel_matches_general_kernels(frame_speed, stretching):
    comps = realise(grid_sea(), np.random.default_rng(3))
    j0, dk = comps.wavenumber_grid()
    rng = np.random.default_rng(1)
    pts = np.column_stack([rng.uniform(-90, 90, 300), rng.uniform(-14, 14, 300),
                           rng.uniform(-8, 2, 300)])
    cmu, smu = np.cos(comps.direction[0]), np.sin(comps.direction[0])
    c_re, c_im = np.empty(comps.n), np.empty(comps.n)
    eta, p, work = np.empty(300), np.empty(300), np.empty((10, 300))
    for t in (0.0, 13.7, 250.0):
        component_phasors(comps.amplitude, comps.omega, comps.wavenumber, comps.phase, cmu, t,
                          frame_speed, c_re, c_im)
        grid_elevation_pressure(pts[:, 0], pts[:, 1], pts[:, 2], j0, dk, cmu, smu, c_re, c_im,
                                RHO_SEAWATER * G, int(stretching == "wheeler"), eta, p, work)
        eta_ref = elevation(comps, pts[:, :2], t, frame_speed=frame_speed)[0]
        p_ref = dynamic_pressure(comps, pts, t, frame_speed=frame_speed,
                                 stretching=stretching)[0]
        # same sum, different arithmetic (recurrence): agreement to round-off, 1e-12 relative
        assert np.max(np.abs(eta - eta_ref)) <= 1e-12 * np.max(np.abs(eta_ref))
        assert np.max(np.abs(p - p_ref)) <= 1e-12 * np.max(np.abs(p_ref))


def test_non_grid_realisation_is_refused():
    cfg = from_mapping(SeaStateConfig, {"hs": 4.5, "tz": 9.0})
    with pytest.raises(ValueError, match="not on an equal grid"):
        realise(cfg, np.random.default_rng(1)).wavenumber_grid()


@pytest.mark.parametrize("j0", [0, 1, 3, 8, 37])
def test_factor_power_is_the_complex_power(j0):
    rng = np.random.default_rng(j0)
    e = 0.97 * np.exp(1j * rng.uniform(-1, 1, 50)) ** 0.5
    work = np.zeros((10, 50))
    work[4], work[5] = e.real, e.imag
    factor_power(50, j0, work)
    np.testing.assert_allclose(work[6] + 1j * work[7], e ** j0, rtol=1e-14, atol=0)


def test_horner_sum_is_the_direct_sum():
    """Re W sum_j c_j E^j by Horner's rule (N = 1..9 covers the four-at-a-time passes and every
    remainder) against the direct sum."""
    rng = np.random.default_rng(5)
    e = 0.9 * np.exp(1j * rng.uniform(-1, 1, 40))
    w = np.exp(1j * rng.uniform(-3, 3, 40))
    for n in range(1, 10):
        c = rng.normal(size=n) + 1j * rng.normal(size=n)
        work = np.zeros((10, 40))
        work[4], work[5], work[6], work[7] = e.real, e.imag, w.real, w.imag
        acc = np.empty(40)
        grid_sum_factors(40, c.real.copy(), c.imag.copy(), acc, work)
        direct = (w * sum(c[j] * e ** j for j in range(n))).real
        np.testing.assert_allclose(acc, direct, rtol=0, atol=1e-14 * np.abs(c).sum())


@pytest.mark.parametrize("x_o", [0.0, -37.5, 4.3e4])
def test_phasors_by_rotation_and_grid_products_are_the_direct_ones(x_o):
    """The time phasors moved by exp(-i omega h) twice, then taken about x_o by the grid's
    products, against a cos and a sin per component (:func:`component_phasors_about`), to
    1e-12 of the largest amplitude over a ship's 43 km of travel."""
    comps = realise(grid_sea(100), np.random.default_rng(4))
    j0, dk = comps.wavenumber_grid()
    np.testing.assert_allclose(comps.wavenumber, (j0 + np.arange(comps.n)) * dk, rtol=1e-12)
    t0, h = 1234.5, 0.25
    t_re, t_im = np.empty(comps.n), np.empty(comps.n)
    component_phasors_about(comps.amplitude, comps.omega, comps.wavenumber, comps.phase, t0,
                            0.0, t_re, t_im)
    r_re, r_im = np.empty(comps.n), np.empty(comps.n)
    rotation_factors(comps.omega, h, r_re, r_im)
    rotate_phasors(t_re, t_im, r_re, r_im, t_re, t_im)
    rotate_phasors(t_re, t_im, r_re, r_im, t_re, t_im)
    c_re, c_im, d_re, d_im = (np.empty(comps.n) for _ in range(4))
    phasors_about(t_re, t_im, j0, dk, x_o, c_re, c_im)
    component_phasors_about(comps.amplitude, comps.omega, comps.wavenumber, comps.phase,
                            t0 + 2 * h, x_o, d_re, d_im)
    tol = 1e-12 * comps.amplitude.max()
    np.testing.assert_allclose(c_re, d_re, rtol=0, atol=tol)
    np.testing.assert_allclose(c_im, d_im, rtol=0, atol=tol)
