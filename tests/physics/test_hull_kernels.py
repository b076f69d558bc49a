"""The shared panel kernels against slow, independent NumPy references.

The reference clips each triangle with the Sutherland-Hodgman polygon algorithm, fans the wet
polygon into triangles and integrates a linear pressure exactly with the closed-form product
rule int f g dA = A/12 (sum f_i g_i + sum f_i sum g_i) (not the kernels' edge-midpoint rule).
Agreement is to round-off (rtol 1e-9 of the force scale), since both are exact.
"""

import numpy as np
import pytest

from physics.constants import RHO_SEAWATER, G
from physics.hull import panel_kernels as pk
from physics.hull.shapes import box_barge, wigley_hull


def rot_ref(roll, pitch, yaw):
    cx, sx, cy, sy, cz, sz = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def clip_polygon(pts, d):
    """Sutherland-Hodgman: the part of polygon pts where the linear field d < 0."""
    out = []
    n = len(pts)
    for k in range(n):
        p, q = pts[k], pts[(k + 1) % n]
        dp, dq = d[k], d[(k + 1) % n]
        if dp < 0:
            out.append((p, dp))
        if (dp < 0) != (dq < 0):
            s = dp / (dp - dq)
            out.append((p + s * (q - p), 0.0))
    return [o[0] for o in out]


def reference_integrals(verts, faces, eta, grad, p0, ref):
    """Force, moment of p = p0 + grad . r and volume/waterplane moments (eta = 0 only)."""
    force = np.zeros(3)
    moment = np.zeros(3)
    vol = np.zeros(4)
    wp = np.zeros(6)
    for f in faces:
        tri = verts[f]
        d = tri[:, 2] - eta[f]
        poly = clip_polygon(list(tri), list(d))
        for m in range(1, len(poly) - 1):
            a, b, c = poly[0], poly[m], poly[m + 1]
            na = 0.5 * np.cross(b - a, c - a)
            area = np.linalg.norm(na)
            if area == 0:
                continue
            n = na / area
            P = np.array([a, b, c])
            p = p0 + P @ grad

            def prod(f1, f2, area=area):
                return area / 12.0 * (np.sum(f1 * f2) + np.sum(f1) * np.sum(f2))

            def mean(f1, area=area):
                return area * np.mean(f1)

            force += -n * mean(p)
            r = P - ref
            # M = int (r x n)(-p) dA, componentwise product of linear functions
            rxn = np.cross(r, n)
            moment += -np.array([prod(rxn[:, k], p) for k in range(3)])
            z = P[:, 2]
            vol += n[2] * np.array([mean(z), prod(P[:, 0], z),
                                    prod(P[:, 1], z), 0.5 * prod(z, z)])
            x, y = P[:, 0], P[:, 1]
            wp += -n[2] * np.array([area, mean(x), mean(y), prod(x, x), prod(y, y), prod(x, y)])
    return force, moment, vol, wp


def kernel_integrals(verts, faces, eta, grad, p0, ref):
    n = pk.max_points(len(faces))
    pts, w = np.empty((n, 3)), np.empty((n, 3))
    k = pk.clip_panels(verts, faces, eta, pts, w, np.empty(len(pts)))
    p = p0 + pts[:k] @ grad
    f, m = np.empty(3), np.empty(3)
    pk.integrate_pressure(pts, w, p, k, ref, f, m)
    vol, wp = np.empty(4), np.empty(6)
    pk.volume_moments(pts, w, k, vol)
    pk.waterplane_moments(pts, w, k, wp)
    return f, m, vol, wp


def test_transform_matches_rotation_matrices():
    rng = np.random.default_rng(1)
    v = rng.normal(size=(50, 3)) * 10
    pose = np.array([1.0, -2.0, 0.5, 0.3, -0.2, 1.1])
    out = np.empty_like(v)
    pk.transform_vertices(v, pose, out)
    r = rot_ref(*pose[3:])
    np.testing.assert_allclose(out, v @ r.T + pose[:3], rtol=0, atol=1e-12)
    rm = np.empty((3, 3))
    pk.rotation_matrix(*pose[3:], rm)
    np.testing.assert_allclose(rm, r, atol=1e-15)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_clip_and_integrate_against_reference_wavy_surface(seed):
    rng = np.random.default_rng(seed)
    mesh = wigley_hull(60.0, 8.0, 4.0, 7.0, n_stations=12, n_below=4, n_above=2, n_deck=2)
    pose = np.array([0.0, 0.0, rng.uniform(-1, 1), rng.uniform(-0.3, 0.3),
                     rng.uniform(-0.05, 0.05), rng.uniform(-0.2, 0.2)])
    verts = np.empty_like(mesh.vertices)
    pk.transform_vertices(mesh.body_vertices([0, 0, 4.0]), pose, verts)
    eta = 1.5 * np.cos(0.1 * verts[:, 0] + rng.uniform(0, 6))  # a wave at the vertices
    grad = np.array([30.0, -20.0, -RHO_SEAWATER * G])
    ref = pose[:3]
    got = kernel_integrals(verts, mesh.faces, eta, grad, 500.0, ref)
    exp = reference_integrals(verts, mesh.faces, eta, grad, 500.0, ref)
    scale_f = np.abs(exp[0]).max()
    np.testing.assert_allclose(got[0], exp[0], rtol=0, atol=1e-9 * scale_f)
    np.testing.assert_allclose(got[1], exp[1], rtol=0, atol=1e-9 * scale_f * 60)


def test_volume_and_waterplane_moments_against_reference():
    mesh = box_barge(40.0, 10.0, 6.0, nx=5, ny=3, nz=3)
    pose = np.array([0.0, 0.0, -0.5, 0.2, 0.05, 0.0])
    verts = np.empty_like(mesh.vertices)
    pk.transform_vertices(mesh.body_vertices([0.0, 0.0, 3.0]), pose, verts)
    eta = np.zeros(len(verts))
    got = kernel_integrals(verts, mesh.faces, eta, np.zeros(3), 1.0, pose[:3])
    exp = reference_integrals(verts, mesh.faces, eta, np.zeros(3), 1.0, pose[:3])
    np.testing.assert_allclose(got[2], exp[2], rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(got[3], exp[3], rtol=1e-10, atol=1e-9)


def test_fully_submerged_closed_body_has_archimedes_force_and_no_waterplane():
    mesh = box_barge(10.0, 4.0, 2.0, nx=3, ny=2, nz=2)
    verts = mesh.body_vertices([0.0, 0.0, 1.0]).copy()
    verts[:, 2] -= 10.0
    n = pk.max_points(mesh.n_faces)
    pts, w = np.empty((n, 3)), np.empty((n, 3))
    k = pk.clip_panels(verts, mesh.faces, np.zeros(len(verts)), pts, w, np.empty(len(pts)))
    assert k == 3 * mesh.n_faces
    p = np.empty(n)
    pk.hydrostatic_pressure(pts, k, RHO_SEAWATER, G, p)
    f, m = np.empty(3), np.empty(3)
    pk.integrate_pressure(pts, w, p, k, np.array([0.0, 0.0, -10.0]), f, m)
    np.testing.assert_allclose(f, [0, 0, RHO_SEAWATER * G * 80.0], atol=1e-6)
    np.testing.assert_allclose(m, 0.0, atol=1e-6)
    wp = np.empty(6)
    pk.waterplane_moments(pts, w, k, wp)
    assert abs(wp[0]) < 1e-9


def test_hydrostatic_loads_kernel_equals_the_three_steps():
    from physics.hull.hydrostatics import hydrostatics, pose_for_draft
    from physics.hull.panels import hull_arrays

    mesh = box_barge(100.0, 20.0, 10.0)
    cg = [1.0, 0.0, 5.0]
    pose = pose_for_draft(cg, 4.0, 0.1, 0.01)
    a = hull_arrays(mesh, cg)
    f, m = np.empty(3), np.empty(3)
    n = pk.hydrostatic_loads(a["vertices_body"], a["faces"], pose, RHO_SEAWATER, G,
                             a["vertices_earth"], a["eta_vertices"], a["points"], a["weights"],
                             a["pressure"], f, m)
    hs = hydrostatics(mesh, cg, pose)
    assert n > 0
    np.testing.assert_allclose(f, hs.force, rtol=1e-12)
    np.testing.assert_allclose(m, hs.moment, rtol=1e-12, atol=1e-6)
