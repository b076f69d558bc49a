"""The Wigley hull, parametric and from a mesh file: closed-form hydrostatics, heave and pitch
RAOs of the time-domain model against its Capytaine database, and the mesh-file checks."""

import dataclasses

import numpy as np
import pytest

from physics.config import load
from physics.config.base import ConfigError
from physics.config.hull import HullFormConfig, MeshResolutionConfig, ShipConfig
from physics.config.seakeeping import SeakeepingConfig
from physics.hull.forms import hull_mesh, resolution_applies
from physics.hull.hydrostatics import hydrostatics, pose_for_draft
from physics.hull.mesh import MeshError
from physics.hydro.database import find_database, load_database
from physics.seakeeping.rao import frequency_domain_rao
from physics.seakeeping.ship import build_ship_motions
from physics.seakeeping.validation import regular_wave_rao

SK = load(SeakeepingConfig, "seakeeping/wigley.yaml")
L, B, T = 100.0, 10.0, 6.25


def test_fine_wigley_mesh_has_the_closed_form_hydrostatics():
    """Volume 4/9 LBT, waterplane 2/3 LB, KB 5/8 T, BM_T = 32/105 (B/2)^3 L / V: a mesh of 80 x 20
    panels within 0.2 % (the error of the panels' chords falls with the square of the size;
    the default 40 x 10 mesh is 0.5 % low in volume)."""
    hull = HullFormConfig(form="wigley", lpp=L, beam=B, depth=10.0, draft=T)
    mesh = hull_mesh(hull, MeshResolutionConfig(n_stations=80, n_below=20, n_above=2, n_deck=2))
    cg = np.array([0.0, 0.0, 4.0])
    hs = hydrostatics(mesh, cg, pose_for_draft(cg, T))
    volume = 4.0 / 9.0 * L * B * T
    assert hs.volume == pytest.approx(volume, rel=2e-3)
    assert hs.waterplane_area == pytest.approx(2.0 / 3.0 * L * B, rel=2e-3)
    assert hs.kb == pytest.approx(5.0 / 8.0 * T, rel=2e-3)
    assert hs.bm_t == pytest.approx(32.0 / 105.0 * (B / 2) ** 3 * L / volume, rel=2e-3)
    assert abs(hs.centre_of_buoyancy_hull[0]) < 0.05


@pytest.mark.parametrize("ship_file", ["ships/wigley.yaml", "ships/wigley_mesh.yaml"])
def test_wigley_heave_and_pitch_raos_match_the_bem(ship_file):
    """Small regular head waves (0.1 m), zero speed, six frequencies over the heave and pitch
    responses (lambda/L 3.9 to 0.51): the time-domain model's amplitudes within 5 % of the
    frequency-domain RAOs of the shipped database (measured: within 0.6 %), where the RAO is
    above 10 % of its peak. The mesh-file ship floats at its design draft like the parametric
    one and has its own shipped database (no BEM solve in the test)."""
    ship = load(ShipConfig, ship_file)
    assert find_database(ship) is not None
    sm, part = build_ship_motions(ship, SK, speed=0.0)
    assert part.draft == pytest.approx(T, abs=0.01)
    db = load_database(ship)
    m = np.zeros((6, 6))
    m[:3, :3] = part.mass * np.eye(3)
    m[3:, 3:] = part.inertia
    omegas = np.array([0.4, 0.5, 0.6, 0.7, 0.8, 1.1])
    fd = np.abs(frequency_domain_rao(db, m, part.stiffness, omegas, speed=0.0))
    td = np.array([[r["heave"], r["pitch"]] for r in
                   (regular_wave_rao(sm, w, amplitude=0.1, speed=0.0) for w in omegas)])
    for k, col in ((0, 2), (1, 4)):
        big = fd[:, col] > 0.1 * fd[:, col].max()
        assert big.sum() >= 5
        np.testing.assert_allclose(td[big, k], fd[big, col], rtol=0.05)
        assert np.all(np.abs(td[~big, k] - fd[~big, col]) < 0.01 * fd[:, col].max())


def test_mesh_file_and_parametric_wigley_agree():
    """The shipped STL is the parametric hull at its BEM resolution: the same hydrostatics."""
    par = load(ShipConfig, "ships/wigley.yaml")
    mf = load(ShipConfig, "ships/wigley_mesh.yaml")
    assert not resolution_applies(mf.hull) and resolution_applies(par.hull)
    a = hull_mesh(par.hull, par.hydro.bem_mesh)
    b = hull_mesh(mf.hull, MeshResolutionConfig(n_stations=5, n_below=2))  # ignored
    assert b.n_faces == a.n_faces
    cg = np.array(mf.mass.cg)
    ha, hb = (hydrostatics(x, cg, pose_for_draft(cg, T)) for x in (a, b))
    assert hb.volume == pytest.approx(ha.volume, rel=1e-5)
    assert hb.gm_t == pytest.approx(ha.gm_t, rel=1e-4)
    assert mf.mass.mass_t * 1e3 == pytest.approx(hb.volume * mf.water_density, rel=1e-4)


def test_mesh_file_in_another_unit_is_refused_with_the_scale_named():
    mf = load(ShipConfig, "ships/wigley_mesh.yaml")
    hull = dataclasses.replace(mf.hull, mesh_file_scale=0.001)
    with pytest.raises(MeshError, match="mesh_file_scale"):
        hull_mesh(hull)


def test_mesh_file_not_found_names_the_key(tmp_path):
    hull = HullFormConfig(form="mesh_file", mesh_file=str(tmp_path / "hull.stl"), lpp=L,
                          beam=B, depth=10.0, draft=T)
    with pytest.raises(FileNotFoundError, match="hull.mesh_file"):
        hull_mesh(hull)


@pytest.mark.parametrize("data", [
    {"form": "mesh_file"},                                   # no file
    {"form": "wigley", "mesh_file": "ships/meshes/wigley_100m.stl"},  # a file, not used
    {"form": "barge"},                                       # unknown form
])
def test_hull_form_and_mesh_file_go_together(data):
    from physics.config import from_mapping

    with pytest.raises((ConfigError, ValueError), match="form"):
        from_mapping(HullFormConfig, {"lpp": L, "beam": B, "depth": 10.0, "draft": T, **data})


@pytest.mark.parametrize("offset, match", [((50.0, 0.0, 0.0), "middle"),
                                           ((0.0, 5.0, 0.0), "centre plane"),
                                           ((0.0, 0.0, 1.0), "keel")])
def test_misplaced_mesh_file_is_refused(offset, match):
    mf = load(ShipConfig, "ships/wigley_mesh.yaml")
    with pytest.raises(MeshError, match=match):
        hull_mesh(dataclasses.replace(mf.hull, mesh_file_offset=offset))


def test_mesh_file_hull_keeps_its_panels_at_every_fidelity():
    from physics.config.scenario import FidelityConfig
    from physics.plant.model import fidelity_mesh
    from ship_env import TRAINING_FIDELITY

    mf = load(ShipConfig, "ships/ropax_mesh.yaml")
    assert fidelity_mesh(mf, TRAINING_FIDELITY) is None       # the file's panels
    with pytest.raises(ValueError, match="mesh_scale"):
        fidelity_mesh(mf, dataclasses.replace(FidelityConfig(), mesh_scale=0.5))
    par = load(ShipConfig, "ships/ropax.yaml")
    assert fidelity_mesh(par, TRAINING_FIDELITY).n_faces < hull_mesh(par.hull, par.mesh).n_faces


def test_default_thrust_line_is_the_reference_plants_hub():
    from physics.config.propulsion import PropulsionConfig
    from physics.seakeeping.ship import default_prop_position

    hub = load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml").propeller.position
    np.testing.assert_allclose(default_prop_position(load(ShipConfig, "ships/ropax.yaml")), hub,
                               atol=0.01)
