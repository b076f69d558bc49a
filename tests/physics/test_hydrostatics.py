"""Hydrostatics, equilibrium and GZ against closed forms, Capytaine, and the configured ship.

Tolerances: 0.5 % (box barge, Wigley) and 1 % (Capytaine); the box barge is exact
on its mesh (flat faces), so it is also checked to 1e-9; the Wigley hull's error is the chord
error of its curved sections (about 0.1 % at this resolution).
"""

import math

import numpy as np
import pytest

from physics.config.hull import MeshResolutionConfig, ShipConfig
from physics.config.loader import load
from physics.constants import RHO_SEAWATER, G
from physics.hull.equilibrium import equilibrium, gz_curve
from physics.hull.hydrostatics import hydrostatics, pose_for_draft
from physics.hull.mesh import mesh_volume
from physics.hull.ropax import ropax_hull
from physics.hull.shapes import box_barge, wigley_hull, wigley_volume, wigley_waterplane_area

RHO = RHO_SEAWATER
L, B, D, T, KG = 100.0, 20.0, 10.0, 4.0, 5.0


def box_closed_form(phi):
    """Wall-sided box heeled by phi with waterline height T on the centreline."""
    t = math.tan(phi)
    vol = L * B * T
    yb = -B**2 * t / (12 * T)
    kb = T / 2 + B**2 * t**2 / (24 * T)
    awp = L * B / math.cos(phi)
    bm = L * (B / math.cos(phi)) ** 3 / 12 / vol
    gm = math.sin(phi) * yb + math.cos(phi) * (kb - KG) + bm
    # wall-sided formula GZ = sin(phi) (GM0 + BM0 / 2 tan^2(phi))
    gz = math.sin(phi) * (B**2 / (12 * T) + (T / 2 - KG) + B**2 / (24 * T) * t**2)
    return dict(volume=vol, yb=yb, kb=kb, awp=awp, bm=bm, gm=gm, gz=gz)


@pytest.mark.parametrize("heel_deg", [0.0, 10.0])
def test_box_barge_against_closed_forms(heel_deg):
    phi = math.radians(heel_deg)
    mesh = box_barge(L, B, D)
    cg = [0.0, 0.0, KG]
    hs = hydrostatics(mesh, cg, pose_for_draft(cg, T * math.cos(phi), phi), rho=RHO, g=G)
    exp = box_closed_form(phi)
    for got, want in [(hs.volume, exp["volume"]), (hs.kb, exp["kb"]), (hs.bm_t, exp["bm"]),
                      (hs.gm_t, exp["gm"]), (hs.waterplane_area, exp["awp"])]:
        assert got == pytest.approx(want, rel=0.005)
        assert got == pytest.approx(want, rel=1e-9)  # flat faces: exact
    assert hs.centre_of_buoyancy_hull[1] == pytest.approx(exp["yb"], rel=1e-9, abs=1e-12)
    assert hs.force[2] == pytest.approx(RHO * G * exp["volume"], rel=1e-12)


def test_box_barge_gz_wall_sided_formula():
    mesh = box_barge(L, B, D)
    mass = RHO * L * B * T
    curve = gz_curve(mesh, mass, [0.0, 0.0, KG], heel_deg=[0.0, 5.0, 10.0, 15.0])
    for phi, gz in zip(curve.heel, curve.gz, strict=True):
        assert gz == pytest.approx(box_closed_form(phi)["gz"], rel=0.005, abs=1e-9)
    assert curve.gm == pytest.approx(T / 2 + B**2 / (12 * T) - KG, rel=1e-9)


def test_wigley_volume_and_waterplane():
    lw, bw, tw = 100.0, 10.0, 6.25
    mesh = wigley_hull(lw, bw, tw, 10.0)
    cg = [0.0, 0.0, 5.0]
    hs = hydrostatics(mesh, cg, pose_for_draft(cg, tw))
    assert hs.volume == pytest.approx(wigley_volume(lw, bw, tw), rel=0.005)
    assert hs.waterplane_area == pytest.approx(wigley_waterplane_area(lw, bw), rel=0.005)
    # KB of the Wigley hull: int z y dz dx / int y dz dx = T (1 - 5/16 ... ) in closed form
    kb = tw - tw * (1 / 2 - 1 / 4) / (2 / 3)  # depth of centroid of (1 - s^2): 3/8 T
    assert hs.kb == pytest.approx(kb, rel=0.005)


def test_box_equilibrium_draft_and_trim_analytic():
    mesh = box_barge(L, B, D)
    theta = math.radians(0.5)
    tt = math.tan(theta)
    xb = L**2 * tt / (12 * T)
    zb = T / 2 + L**2 * tt**2 / (24 * T)
    xg = xb + tt * (zb - KG)
    eq = equilibrium(mesh, RHO * L * B * T, [xg, 0.0, KG])
    assert eq.trim == pytest.approx(theta, abs=1e-9)
    assert eq.draft == pytest.approx(T * math.cos(theta), abs=1e-8)  # midship keel depth


def test_impossible_loading_is_refused():
    mesh = box_barge(L, B, D)
    full = RHO * L * B * D
    with pytest.raises(ValueError, match="impossible loading.*sink.*mass.mass_t"):
        equilibrium(mesh, 1.01 * full, [0.0, 0.0, KG])
    with pytest.raises(ValueError, match="mass"):
        equilibrium(mesh, -1.0, [0.0, 0.0, KG])


@pytest.fixture(scope="module")
def ship():
    return load(ShipConfig, "ships/ropax.yaml")


def test_reference_ship_equilibrium_is_the_configured_draft_and_trim(ship):
    mesh = ropax_hull(ship.hull, ship.mesh)
    eq = equilibrium(mesh, ship.mass.mass, ship.mass.cg, rho=ship.water_density)
    assert abs(eq.draft - ship.hull.draft) < 0.01
    assert abs(eq.trim_deg - ship.hull.trim_deg) < 0.01
    hs = eq.hydrostatics
    assert hs.volume / (ship.hull.lpp * ship.hull.beam * ship.hull.draft) == pytest.approx(
        0.58, abs=0.01)  # the reference ship's Cb (README.md)
    assert hs.gm_t == pytest.approx(1.6, abs=0.01)
    # free heel solve stays upright for a symmetric loading
    eq3 = equilibrium(mesh, ship.mass.mass, ship.mass.cg, heel=None)
    assert abs(eq3.heel) < 1e-8


def test_reference_ship_gz_curve_is_plausible(ship):
    mesh = ropax_hull(ship.hull, ship.mesh)
    c = gz_curve(mesh, ship.mass.mass, ship.mass.cg, heel_deg=np.r_[0.0, 0.1, 5:61:5])
    assert c.gz[0] == pytest.approx(0.0, abs=1e-9)
    # initial slope is GM. The flare above the waterline (a knuckle at the waterline in the
    # generated sections) adds a term in heel^2 to GZ / sin(heel), about 2 % of GM per degree
    # for this hull, so the slope is taken at 0.1 deg, where it is within 0.5 %.
    assert c.gz[1] / math.sin(math.radians(0.1)) == pytest.approx(c.gm, rel=0.005)
    assert c.gz.max() > 0.5  # IMO-like: a max lever of the order of half a metre or more
    assert c.heel_deg[np.argmax(c.gz)] >= 25.0


def _capytaine_hydrostatics(mesh, cg, pose, rho):
    cpt = pytest.importorskip("capytaine")
    from physics.hull import panel_kernels as pk

    v = np.empty_like(mesh.vertices)
    pk.transform_vertices(mesh.body_vertices(cg), pose, v)
    centre = pose[:3]
    # Capytaine's default one-point (centroid) quadrature is not exact for the second moments of
    # the waterplane (BM_T 0.5 % low, GM 3 % low on this mesh); its Gauss-Legendre 2 rule is
    mesh_c = cpt.Mesh(v, mesh.faces, quadrature_method="Gauss-Legendre 2")
    body = cpt.FloatingBody(mesh=mesh_c, center_of_mass=centre,
                            dofs=cpt.rigid_body_dofs(rotation_center=centre), mass=1.0)
    return body.immersed_part().compute_hydrostatics(rho=rho)


@pytest.mark.parametrize("heel_deg, trim_deg", [
    (0.0, 0.0), pytest.param(0.0, 0.5, marks=pytest.mark.slow)])
def test_reference_ship_against_capytaine_hydrostatics(ship, heel_deg, trim_deg):
    mesh = ropax_hull(ship.hull, ship.mesh)
    cg = np.array(ship.mass.cg)
    pose = pose_for_draft(cg, ship.hull.draft, math.radians(heel_deg), math.radians(trim_deg))
    hs = hydrostatics(mesh, cg, pose, rho=RHO)
    ref = _capytaine_hydrostatics(mesh, cg, pose, RHO)
    assert hs.volume == pytest.approx(ref["disp_volume"], rel=0.01)
    assert hs.waterplane_area == pytest.approx(ref["waterplane_area"], rel=0.01)
    cob = np.asarray(ref["center_of_buoyancy"])
    np.testing.assert_allclose(hs.centre_of_buoyancy, cob, rtol=0, atol=0.01 * ship.hull.draft)
    assert hs.centre_of_flotation[0] == pytest.approx(ref["waterplane_center"][0],
                                                      abs=0.01 * ship.hull.lpp)
    assert hs.bm_t == pytest.approx(ref["transversal_metacentric_radius"], rel=0.01)
    # Capytaine's I_L is about the y axis through the mesh origin (the CG), ours about the
    # centre of flotation: shift by the parallel-axis term A x_F^2 before comparing
    shift = hs.waterplane_area * (hs.centre_of_flotation[0] - pose[0]) ** 2 / hs.volume
    assert hs.bm_l + shift == pytest.approx(ref["longitudinal_metacentric_radius"], rel=0.01)
    assert hs.gm_t == pytest.approx(ref["transversal_metacentric_height"], rel=0.01)
    assert hs.gm_l + shift == pytest.approx(ref["longitudinal_metacentric_height"], rel=0.01)
    # and the linear restoring stiffness C33 = rho g A_wp
    assert ref["hydrostatic_stiffness"].sel(influenced_dof="Heave", radiating_dof="Heave") == (
        pytest.approx(RHO * G * hs.waterplane_area, rel=0.01))


def test_mesh_convergence_of_volume_and_gm(ship):
    """Volume and GM at three resolutions: monotone, default within 2 % of the finest."""
    vols, gms = [], []
    for f in (0.5, 1.0, 2.0):
        mesh = ropax_hull(ship.hull, ship.mesh.scaled(f))
        cg = ship.mass.cg
        hs = hydrostatics(mesh, cg, pose_for_draft(cg, ship.hull.draft))
        vols.append(hs.volume)
        gms.append(hs.gm_t)
        assert mesh_volume(mesh.vertices, mesh.faces) > hs.volume
    # inscribed chords: the volume grows with resolution, differences shrink (about 2nd order)
    assert vols[0] < vols[1] < vols[2]
    assert abs(vols[2] - vols[1]) < 0.5 * abs(vols[1] - vols[0])
    assert abs(vols[1] / vols[2] - 1) < 0.02
    assert abs(gms[2] - gms[1]) < 0.5 * abs(gms[1] - gms[0])
    assert abs(gms[1] / gms[2] - 1) < 0.02
    assert isinstance(ship.mesh, MeshResolutionConfig)


def test_form_is_prone_to_parametric_roll(ship):
    """Head-sea wave of length Lpp, H 4.5 m: GM swings by more than +-20 % between crest and
    trough amidships (bow flare and wide transom); a wall-sided box of the same main dimensions
    has no such swing."""
    from physics.hull.wave_stability import gm_on_wave

    mesh = ropax_hull(ship.hull, ship.mesh)
    crest, trough = gm_on_wave(mesh, ship.mass.mass, ship.mass.cg, wavelength=ship.hull.lpp,
                               height=4.5)
    gm0 = 1.6
    assert crest < gm0 < trough
    assert (trough - crest) / 2 / gm0 > 0.2
    box = box_barge(ship.hull.lpp, ship.hull.beam, ship.hull.depth)
    mass = RHO * ship.hull.lpp * ship.hull.beam * ship.hull.draft
    c, t = gm_on_wave(box, mass, [0.0, 0.0, ship.mass.vcg], wavelength=ship.hull.lpp,
                      height=4.5)
    assert abs(t - c) < 0.01 * abs(t)
