"""Non-linear Froude-Krylov force: kernel vs a slow NumPy reference and closed forms."""

import math

import numpy as np
import pytest

from physics.config import SeaStateConfig, from_mapping
from physics.constants import RHO_SEAWATER, G
from physics.hull.shapes import box_barge
from physics.seakeeping.froude_krylov_kernels import (
    fk_work,
    froude_krylov_force,
    froude_krylov_force_vertex,
    midpoint_geometry,
    vertex_weights,
)
from physics.waves import realise

RHO = RHO_SEAWATER


def rot(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def call_kernel(mesh, cg, pose, comps, t, sum_dtype=np.float64, kernel=froude_krylov_force):
    vb = mesh.body_vertices(cg)
    nv, nf, n = len(vb), mesh.n_faces, comps.n
    j0, dk = comps.wavenumber_grid()
    mu = comps.direction[0]
    f, m = np.zeros(3), np.zeros(3)
    edges, e_faces, e_mid, face_w = midpoint_geometry(vb, mesh.faces)
    mesh_args = ((vb, mesh.faces, vertex_weights(vb, mesh.faces))
                 if kernel is froude_krylov_force_vertex
                 else (vb, mesh.faces, edges, e_faces, e_mid, face_w))
    npts = kernel(
        *mesh_args, np.asarray(pose, float), t, comps.amplitude,
        comps.omega, comps.wavenumber, comps.phase, j0, dk, math.cos(mu), math.sin(mu), RHO, G,
        fk_work(nv, nf, len(edges), n, sum_dtype), f, m)
    return f, m, npts


def reference(mesh, cg, pose, comps, t, m_sub=16):
    """Slow reference: each panel cut into m_sub^2 sub-triangles, centroid rule, a sub-triangle
    counted wet when its centroid lies below the incident surface (no clipping)."""
    r = rot(*pose[3:])
    vb = mesh.body_vertices(cg)
    ve = vb @ r.T + np.asarray(pose[:3])
    a, w, k, ph, mu = (comps.amplitude, comps.omega, comps.wavenumber, comps.phase,
                       comps.direction)
    # barycentric sub-triangle centroids and areas
    cents = []
    for i in range(m_sub):
        for j in range(m_sub - i):
            cents.append(((i + 1 / 3) / m_sub, (j + 1 / 3) / m_sub))
            if i + j < m_sub - 1:
                cents.append(((i + 2 / 3) / m_sub, (j + 2 / 3) / m_sub))
    cents = np.array(cents)
    tri = ve[mesh.faces]  # (nf, 3, 3)
    p0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    nA = 0.5 * np.cross(e1, e2) / m_sub**2  # per sub-triangle
    pts = (p0[:, None] + cents[None, :, 0, None] * e1[:, None]
           + cents[None, :, 1, None] * e2[:, None])
    x, y, z = pts[..., 0:1], pts[..., 1:2], pts[..., 2:3]
    th = k * (x * np.cos(mu) + y * np.sin(mu)) - w * t + ph
    eta = np.sum(a * np.cos(th), axis=-1)
    pd = RHO * G * np.sum(a * np.exp(k * (z - eta[..., None])) * np.cos(th), axis=-1)
    p = np.where(z[..., 0] < eta, -RHO * G * z[..., 0] + pd, 0.0)
    dF = -p[..., None] * nA[:, None, :]
    F = dF.sum(axis=(0, 1))
    M = np.cross(pts - np.asarray(pose[:3]), dF).sum(axis=(0, 1))
    return F, M


def grid_sea(hs, tz=9.0, n=80):
    cfg = from_mapping(SeaStateConfig, {
        "hs": hs, "tz": tz, "heading_deg": 180.0,
        "discretisation": {"n_components": n, "method": "wavenumber_grid"}})
    return realise(cfg, np.random.default_rng(4))


BOX = box_barge(100.0, 20.0, 12.0, nx=20, ny=6, nz=6)
CG = (0.0, 0.0, 4.0)


def test_still_water_is_buoyancy_closed_form():
    draft = 6.0
    pose = [0.0, 0.0, CG[2] - draft, 0.0, 0.0, 0.0]
    f, m, _ = call_kernel(BOX, CG, pose, grid_sea(0.0), 0.0)
    buoy = RHO * G * 100 * 20 * draft
    assert f[2] == pytest.approx(buoy, rel=1e-12)
    assert abs(f[0]) < 1e-9 * buoy and abs(f[1]) < 1e-9 * buoy
    assert np.max(np.abs(m)) < 1e-9 * buoy


def test_heeled_box_restoring_moment_closed_form():
    """Box heeled by phi at constant displacement: GZ = (KB - KG + BM0 (1 + tan^2/2)) sin(phi)
    (wall-sided formula, exact for a box while the deck edge stays dry and the bilge wet)."""
    draft, phi = 6.0, math.radians(8.0)
    # heeling a box about the centre of its waterplane keeps the displaced volume; the CG,
    # KG - T above that point in the body, is then at earth height (KG - T) cos(phi)
    pose = [0.0, 0.0, (CG[2] - draft) * math.cos(phi), phi, 0.0, 0.0]
    f, m, _ = call_kernel(BOX, CG, pose, grid_sea(0.0), 0.0)
    kb, kg, bm = draft / 2, CG[2], 20.0**2 / (12 * draft)
    gz = (kb - kg + bm * (1 + math.tan(phi) ** 2 / 2)) * math.sin(phi)
    disp = RHO * G * 100 * 20 * draft
    assert f[2] == pytest.approx(disp, rel=1e-9)
    # positive roll heels to starboard; the righting moment is negative about +x
    assert -m[0] == pytest.approx(disp * gz, rel=1e-9)


@pytest.mark.parametrize("pose_angles", [(0.0, 0.0), (0.12, 0.0), (0.05, -0.02)])
@pytest.mark.parametrize("t", [0.0, 7.3])
def test_wave_force_matches_subdivision_reference(pose_angles, t):
    comps = grid_sea(4.5)
    pose = [3.0, 0.5, CG[2] - 6.2, pose_angles[0], pose_angles[1], 0.01]
    f, m, npts = call_kernel(BOX, CG, pose, comps, t)
    fr, mr = reference(BOX, CG, pose, comps, t)
    scale_f = RHO * G * 100 * 20 * 6.0
    # measured differences: up to 2e-5 of the displacement (moments per beam). They are the
    # reference's waterline in/out counting and the kernel's linear interpolation of the surface
    # elevation along panel edges (used for the clipping and the Wheeler stretching at the
    # points; the reference evaluates it exactly at each sub-triangle). 5e-5 leaves margin and
    # is far smaller than the change of force the wave makes (>= 100 times, asserted).
    np.testing.assert_allclose(f, fr, atol=5e-5 * scale_f)
    np.testing.assert_allclose(m, mr, atol=5e-5 * scale_f * 20.0)
    assert np.abs(fr[2] - scale_f) > 100 * 5e-5 * scale_f
    assert npts > 0


def per_triangle(mesh, cg, pose, comps, t):
    """The per-triangle rule: every wet (sub-)triangle's 3 edge midpoints with their own
    pressure evaluation (``clip_panels``, direct trigonometric wave factors)."""
    from physics.hull import panel_kernels as pk
    from physics.waves.grid_kernels import (
        component_phasors,
        grid_dynamic_pressure,
        grid_elevation,
    )
    vb = mesh.body_vertices(cg)
    nv, nf, n = len(vb), mesh.n_faces, comps.n
    j0, dk = comps.wavenumber_grid()
    mu = comps.direction[0]
    cmu, smu = math.cos(mu), math.sin(mu)
    pose = np.asarray(pose, float)
    ve = np.empty((nv, 3))
    pk.transform_vertices(vb, pose, ve)
    c_re, c_im = np.empty(n), np.empty(n)
    component_phasors(comps.amplitude, comps.omega, comps.wavenumber, comps.phase, cmu, t, 0.0,
                      c_re, c_im)
    eta_v = np.empty(nv)
    grid_elevation(ve[:, 0].copy(), ve[:, 1].copy(), j0, dk, cmu, smu, c_re, c_im, eta_v,
                   np.empty((10, nv)))
    pts, wts, eta_p = np.empty((6 * nf, 3)), np.empty((6 * nf, 3)), np.empty(6 * nf)
    k = pk.clip_panels(ve, mesh.faces, eta_v, pts, wts, eta_p)
    p = np.empty(k)
    grid_dynamic_pressure(pts[:k, 0].copy(), pts[:k, 1].copy(), pts[:k, 2] - eta_p[:k], j0, dk,
                          cmu, smu, c_re, c_im, RHO * G, p, np.empty((10, k)))
    p -= RHO * G * pts[:k, 2]
    f, m = np.zeros(3), np.zeros(3)
    pk.integrate_pressure(pts, wts, p, k, pose[:3], f, m)
    return f, m, k


@pytest.mark.parametrize("pose_angles", [(0.0, 0.0), (0.12, 0.0), (0.05, -0.02)])
def test_shared_edge_midpoints_equal_the_per_triangle_rule(pose_angles):
    """The kernel evaluates the pressure once per wet mesh edge (midpoints shared by two
    triangles, wave factors from vertex half-factors): the same quadrature as the per-triangle
    rule, so force and moment agree to round-off (1e-11 of the displacement), with fewer
    pressure evaluations."""
    comps = grid_sea(4.5)
    pose = [3.0, 0.5, CG[2] - 6.2, pose_angles[0], pose_angles[1], 0.01]
    f, m, n_shared = call_kernel(BOX, CG, pose, comps, 7.3)
    fr, mr, n_tri = per_triangle(BOX, CG, pose, comps, 7.3)
    scale_f = RHO * G * 100 * 20 * 6.0
    np.testing.assert_allclose(f, fr, rtol=0, atol=1e-11 * scale_f)
    np.testing.assert_allclose(m, mr, rtol=0, atol=1e-11 * scale_f * 100.0)
    assert n_shared < 0.7 * n_tri


@pytest.mark.parametrize("t", [3.1, 17.9, 40.2])
def test_single_precision_wave_sums(t):
    """The kernel's default single-precision wave sums give the force of double-precision sums
    to 1e-7 of the displacement and the moment to 1e-7 of displacement x length (their round-off
    is about N * 6e-8 of sum_j a_j in the pressure, N = 100 components here; the coordinates,
    clipping, hydrostatics and integration are double either way)."""
    comps = grid_sea(6.5, tz=12.5, n=100)
    pose = [25.0, 0.5, CG[2] - 6.0, 0.06, -0.03, 0.01]
    f64, m64, n64 = call_kernel(BOX, CG, pose, comps, t, np.float64)
    f32, m32, n32 = call_kernel(BOX, CG, pose, comps, t, np.float32)
    disp = RHO * G * 100 * 20 * 6.0
    assert n32 == n64
    np.testing.assert_allclose(f32, f64, rtol=0, atol=1e-7 * disp)
    np.testing.assert_allclose(m32, m64, rtol=0, atol=1e-7 * disp * 100.0)
    assert np.abs(f32 - f64).max() > 0.0   # the sums did run in single precision


def test_wave_sum_precision_is_checked():
    with pytest.raises(ValueError, match="sum_dtype"):
        fk_work(10, 10, 20, 5, np.float16)


# --- the vertex rule (froude_krylov_force_vertex) ------------------------------------------------


def call_vertex(mesh, cg, pose, comps, t):
    return call_kernel(mesh, cg, pose, comps, t, kernel=froude_krylov_force_vertex)


@pytest.mark.parametrize("pose_angles", [(0.0, 0.0), (0.12, 0.0), (0.2, -0.03)])
def test_vertex_rule_equals_midpoint_rule_in_calm_water(pose_angles):
    """Both rules integrate a pressure linear in z exactly on the clipped panels: the same
    calm-water (hydrostatic) force and moment to round-off, heeled and trimmed too."""
    pose = [1.0, -0.5, CG[2] - 6.1, pose_angles[0], pose_angles[1], 0.02]
    calm = grid_sea(0.0)
    f1, m1, _ = call_kernel(BOX, CG, pose, calm, 0.0)
    f2, m2, n = call_vertex(BOX, CG, pose, calm, 0.0)
    scale = RHO * G * 100 * 20 * 6.0
    np.testing.assert_allclose(f2, f1, atol=1e-11 * scale)
    np.testing.assert_allclose(m2, m1, atol=1e-11 * scale * 20.0)
    assert n > 0


def vertex_reference(mesh, cg, pose, comps, t):
    """NumPy vertex rule: the pressure at every vertex from the component sums (exp and cos per
    component), the wet part of every triangle with p = 0 at the cut points, and each
    (sub-)triangle's linear pressure integrated by its 7-point degree-5 rule (exact)."""
    r = rot(*pose[3:])
    ve = mesh.body_vertices(cg) @ r.T + np.asarray(pose[:3])
    a, w, k, ph, mu = (comps.amplitude, comps.omega, comps.wavenumber, comps.phase,
                       comps.direction)
    th = k * (ve[:, 0:1] * np.cos(mu) + ve[:, 1:2] * np.sin(mu)) - w * t + ph
    eta = np.sum(a * np.cos(th), axis=1)
    p = RHO * G * (np.sum(a * np.exp(k * (ve[:, 2:3] - eta[:, None])) * np.cos(th), axis=1)
                   - ve[:, 2])
    d = ve[:, 2] - eta
    # Dunavant degree-5 rule: barycentric points and weights
    s1, s2 = (6 - math.sqrt(15)) / 21, (6 + math.sqrt(15)) / 21
    bary = np.array([[1 / 3, 1 / 3, 1 / 3], [s1, s1, 1 - 2 * s1], [s1, 1 - 2 * s1, s1],
                     [1 - 2 * s1, s1, s1], [s2, s2, 1 - 2 * s2], [s2, 1 - 2 * s2, s2],
                     [1 - 2 * s2, s2, s2]])
    wq = np.array([9 / 40] + [(155 - math.sqrt(15)) / 1200] * 3
                  + [(155 + math.sqrt(15)) / 1200] * 3)
    F, M = np.zeros(3), np.zeros(3)

    def add(x, px):
        nA = 0.5 * np.cross(x[1] - x[0], x[2] - x[0])
        for b, wt in zip(bary, wq, strict=True):
            q = b @ x
            dF = -(b @ px) * wt * nA
            F[:] += dF
            M[:] += np.cross(q - pose[:3], dF)

    for tri in mesh.faces:
        wet = d[tri] < 0
        if wet.all():
            add(ve[tri], p[tri])
        elif wet.any():
            # rotate so that vertex 0 is the odd one out
            odd = np.flatnonzero(wet if wet.sum() == 1 else ~wet)[0]
            i = np.roll(tri, -odd)
            da, db, dc = d[i]
            pb = ve[i[0]] + da / (da - db) * (ve[i[1]] - ve[i[0]])
            pc = ve[i[0]] + da / (da - dc) * (ve[i[2]] - ve[i[0]])
            if wet.sum() == 1:
                add(np.array([ve[i[0]], pb, pc]), np.array([p[i[0]], 0.0, 0.0]))
            else:
                add(np.array([ve[i[1]], ve[i[2]], pc]), np.array([p[i[1]], p[i[2]], 0.0]))
                add(np.array([ve[i[1]], pc, pb]), np.array([p[i[1]], 0.0, 0.0]))
    return F, M


@pytest.mark.parametrize("t", [0.0, 7.3])
def test_vertex_rule_matches_its_numpy_reference(t):
    comps = grid_sea(4.5)
    pose = [3.0, 0.5, CG[2] - 6.2, 0.1, -0.02, 0.01]
    f, m, _ = call_vertex(BOX, CG, pose, comps, t)
    fr, mr = vertex_reference(BOX, CG, pose, comps, t)
    scale = RHO * G * 100 * 20 * 6.0
    # the grid recurrence and the series are exact to ~1e-13 of the sums
    np.testing.assert_allclose(f, fr, atol=1e-10 * scale)
    np.testing.assert_allclose(m, mr, atol=1e-10 * scale * 20.0)


def test_vertex_rule_converges_to_the_midpoint_rule():
    """In waves the rules differ by the vertex rule's linear interpolation of the dynamic
    pressure, O(h^2): the difference shrinks by about 4 when the panels halve."""
    comps = grid_sea(4.5, tz=7.0)
    pose = [3.0, 0.5, CG[2] - 6.2, 0.1, -0.02, 0.01]
    diffs = []
    for n in (1, 2):
        box = box_barge(100.0, 20.0, 12.0, nx=10 * n, ny=3 * n, nz=3 * n)
        f1, _, _ = call_kernel(box, CG, pose, comps, 5.0)
        f2, _, _ = call_vertex(box, CG, pose, comps, 5.0)
        diffs.append(np.abs(f2 - f1).max())
    assert diffs[1] < 0.4 * diffs[0]


@pytest.mark.parametrize("roll", [0.05, 0.35])
def test_vertex_rule_on_the_ropax_training_mesh_matches_its_numpy_reference(roll):
    """The kernel sums the wet triangles from precomputed per-vertex weights and visits only
    the cut ones; on the ro-pax's curved hull (training mesh), heeled until the deck edge is
    cut at roll 0.35 rad, in a steep sea, it equals the NumPy per-triangle sum to round-off."""
    from physics.config.hull import ShipConfig
    from physics.config.loader import load
    from physics.hull.ropax import ropax_hull
    from ship_env.config import TRAINING_MESH

    ship = load(ShipConfig, "ships/ropax.yaml")
    mesh = ropax_hull(ship.hull, TRAINING_MESH)
    cg = (0.0, 0.0, ship.mass.vcg)
    comps = grid_sea(6.5, tz=8.0)
    pose = [2.0, -1.0, ship.mass.vcg - ship.hull.draft + 0.4, roll, 0.02, 0.03]
    f, m, n = call_vertex(mesh, cg, pose, comps, 11.0)
    fr, mr = vertex_reference(mesh, cg, pose, comps, 11.0)
    scale = RHO * G * ship.mass.mass_t       # about the displacement's weight [N] / 1000
    np.testing.assert_allclose(f, fr, atol=1e-9 * scale)
    np.testing.assert_allclose(m, mr, atol=1e-9 * scale * ship.hull.lpp)
    assert 0 < n < len(mesh.vertices)


def test_midpoint_geometry_counts_every_face_at_each_of_its_edges():
    """Each face is in the slots of its three edges once; an edge of three faces gets two slots."""
    v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    for faces, n_slots in ((np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]), 6),
                           (np.array([[0, 1, 2], [1, 0, 3], [0, 1, 3]]), 6)):
        edges, e_faces, e_mid, face_w = midpoint_geometry(v, faces)
        assert edges.shape == (n_slots, 2) and e_faces.shape == (n_slots, 2)
        for f, tri in enumerate(faces):
            own = {tuple(sorted((tri[k], tri[(k + 1) % 3]))) for k in range(3)}
            slots = [tuple(edges[s]) for s in range(n_slots) if f in e_faces[s]]
            assert sorted(slots) == sorted(own)
        np.testing.assert_allclose(e_mid, 0.5 * (v[edges[:, 0]] + v[edges[:, 1]]))
        a, b, c = v[faces[:, 0]], v[faces[:, 1]], v[faces[:, 2]]
        np.testing.assert_allclose(face_w, np.cross(b - a, c - a) / 6.0)
    # the non-manifold edge 0-1 (three faces) has two slots
    assert sum(1 for s in range(n_slots) if tuple(edges[s]) == (0, 1)) == 2
