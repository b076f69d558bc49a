"""The diffraction force kernel against the linear superposition written out in NumPy."""

import numpy as np
import pytest

from physics.config import SeaStateConfig, from_mapping, load
from physics.config.hull import ShipConfig
from physics.hydro.database import load_database
from physics.hydro.timedomain import interpolate_transfer
from physics.seakeeping.dynamics_kernels import diffraction_force
from physics.seakeeping.model import build_sea
from physics.seakeeping.ship import hydro_coefficients
from physics.waves import realise
from physics.waves.grid_kernels import component_phasors_about, phasors_about


@pytest.fixture(scope="module")
def hydro():
    return hydro_coefficients(load_database(load(ShipConfig, "ships/ropax.yaml")), dt=0.1,
                              added_mass_roll=0.0)


@pytest.mark.parametrize("t, x, y", [(0.0, 0.0, 0.0), (37.3, -412.0, 3.5), (1800.0, -2.2e4, -40.0)])
def test_diffraction_force_is_the_superposition(hydro, t, x, y):
    """F_i = sum_j a_j |X_ij| cos(omega_j t - k_j . x_ship + arg X_ij - phi_j) (the database's
    transfer functions at each component's frequency and heading), to round-off."""
    comps = realise(from_mapping(SeaStateConfig, {
        "hs": 6.5, "tz": 12.5, "heading_deg": 165.0,
        "discretisation": {"n_components": 60, "method": "wavenumber_grid"}}),
        np.random.default_rng(2))
    sea = build_sea(comps, hydro)
    out = np.empty(6)
    t_re, t_im, c_re, c_im = (np.empty(60) for _ in range(4))
    component_phasors_about(sea.amp, sea.omega, sea.k, sea.phase, t, 0.0, t_re, t_im)
    phasors_about(t_re, t_im, sea.j0, sea.dk, x * sea.cmu + y * sea.smu, c_re, c_im)
    diffraction_force(sea.dif_re, sea.dif_im, c_re, c_im, out)
    xf = interpolate_transfer(hydro.omega, hydro.headings, hydro.diffraction, comps.omega,
                              comps.direction, clamp=True)
    mu = comps.direction
    th = comps.omega * t - comps.wavenumber * (np.cos(mu) * x + np.sin(mu) * y)
    ref = (comps.amplitude[:, None] * np.abs(xf)
           * np.cos(th[:, None] + np.angle(xf) - comps.phase[:, None])).sum(axis=0)
    scale = (comps.amplitude[:, None] * np.abs(xf)).sum(axis=0)
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-11 * scale.max())
    assert np.all(scale > 0.0)
