"""Mesh convergence of the heave added mass (BEM at three resolutions, a few frequencies)."""

import numpy as np
import pytest

from physics.config.hull import ShipConfig
from physics.config.loader import load
from physics.constants import G
from physics.hull.hydrostatics import pose_for_draft
from physics.hull.ropax import ropax_hull

pytestmark = pytest.mark.slow


def heave_added_mass(ship, scale, omegas):
    cpt = pytest.importorskip("capytaine")
    from physics.hydro.bem import bem_body

    mesh = ropax_hull(ship.hull, ship.hydro.bem_mesh.scaled(scale))
    body = bem_body(mesh, pose_for_draft(ship.mass.cg, ship.hull.draft), ship.mass.cg,
                    ship.mass.mass, lid=True, omega_max=ship.hydro.omega_max)
    solver = cpt.BEMSolver()
    out = []
    for w in omegas:
        pb = cpt.RadiationProblem(body=body, omega=w, radiating_dof="Heave",
                                  rho=ship.water_density, g=G)
        out.append(solver.solve(pb, keep_details=False).added_mass["Heave"])
    return np.array(out), body.mesh.nb_faces


def test_heave_added_mass_converges_and_default_is_within_2_percent():
    """Measured (652 / 2626 / 5920 wet panels, omega 0.5 / 0.8 / 1.1 rad/s): A33 = 48.86 / 48.44
    / 47.97, 31.91 / 31.40 / 30.96 and 30.88 / 30.66 / 30.49 x 1e6 kg: it falls monotonically
    with refinement (constant-panel BEM, not yet in its asymptotic first-order range), the
    default within 1.4 % of the finest."""
    ship = load(ShipConfig, "ships/ropax.yaml")
    omegas = [0.5, 0.8, 1.1]
    results = {s: heave_added_mass(ship, s, omegas) for s in (0.5, 1.0, 1.5)}
    for s, (a33, n) in results.items():
        print(f"scale {s}: {n} wet panels, A33 = {np.round(a33 / 1e6, 3)} x 1e6 kg")
    coarse, default, fine = (results[s][0] for s in (0.5, 1.0, 1.5))
    # monotone trend with refinement, the default within 2 % of the finest
    assert np.all(coarse > default) and np.all(default > fine)
    assert np.all(np.abs(default / fine - 1) < 0.02)
    assert np.all(np.abs(coarse / fine - 1) < 0.05)
