"""Mathieu's growth rate against a Floquet solution; the envelope fit; GM at a pose on a wave."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from physics.seakeeping.mathieu import envelope_growth_rate, mathieu_growth_rate


def _floquet_rate(omega_e, w0, h, zeta):
    """Largest Floquet exponent [1/s] of phi'' + 2 zeta w0 phi' + w0^2 (1 + h cos(we t)) phi = 0:
    the monodromy matrix over one excitation period from two unit initial conditions."""
    period = 2 * math.pi / omega_e

    def rhs(t, y):
        return [y[1], -2 * zeta * w0 * y[1] - w0**2 * (1 + h * math.cos(omega_e * t)) * y[0]]

    cols = [solve_ivp(rhs, (0.0, period), y0, rtol=1e-9, atol=1e-12).y[:, -1]
            for y0 in ([1.0, 0.0], [0.0, 1.0])]
    mult = np.abs(np.linalg.eigvals(np.column_stack(cols))).max()
    return math.log(mult) / period


@pytest.mark.parametrize("ratio", [1.90, 1.95, 2.0, 2.04, 2.10])
def test_first_order_rate_against_floquet(ratio):
    """h 0.12, zeta 0.01: the first-order (averaging) rate within 0.1 of the undamped peak rate
    w0 h / 4 of the exact Floquet exponent (its error is of order h^2); outside the band both
    give the damping's decay (a decaying solution's Floquet exponent is -zeta w0)."""
    w0, h, zeta = 0.36, 0.12, 0.01
    exact = _floquet_rate(ratio * w0, w0, h, zeta)
    approx = mathieu_growth_rate(ratio * w0, w0, h, zeta)
    assert approx == pytest.approx(exact, abs=0.1 * w0 * h / 4)


def test_envelope_rate_of_a_synthetic_record():
    t = np.arange(0.0, 300.0, 0.1)
    roll = math.radians(0.5) * np.exp(0.012 * t) * np.sin(0.36 * t)
    assert envelope_growth_rate(t, roll, 2 * math.pi / 0.36) == pytest.approx(0.012, rel=0.03)
    assert math.isnan(envelope_growth_rate(t[:300], roll[:300], 2 * math.pi / 0.36))


def test_gm_at_pose_on_a_calm_sea_and_the_crest_convention():
    from physics.config import load
    from physics.config.hull import ShipConfig
    from physics.hull.equilibrium import equilibrium
    from physics.hull.forms import hull_mesh
    from physics.hull.panels import PanelIntegrator
    from physics.hull.wave_stability import gm_at_pose

    ship = load(ShipConfig, "ships/ropax.yaml")
    mesh = hull_mesh(ship.hull, ship.mesh.scaled(0.5))
    eq = equilibrium(mesh, ship.mass.mass, ship.mass.cg)
    integ = PanelIntegrator(mesh, np.array(ship.mass.cg))
    lpp = ship.hull.lpp
    calm = gm_at_pose(integ, ship.mass.mass, eq.pose, wavelength=lpp, height=0.0, crest_x=0.0)
    # the moment at +-1 deg against the metacentric formula: 0.5 % apart on this coarse mesh
    assert calm == pytest.approx(eq.hydrostatics.gm_t, rel=0.01)

    def gm(crest_x):
        return gm_at_pose(integ, ship.mass.mass, eq.pose, wavelength=lpp, height=3.0,
                          crest_x=crest_x)

    # periodic in the wavelength; the crest amidships lowers GM of this flared form
    assert gm(10.0) == pytest.approx(gm(10.0 + lpp), rel=1e-9)
    assert gm(0.0) < calm < gm(lpp / 2)
