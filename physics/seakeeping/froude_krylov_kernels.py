"""Non-linear Froude-Krylov and hydrostatic force on the instantaneous wetted hull (numba).

The undisturbed incident-wave pressure, hydrostatic plus dynamic, is integrated over the hull
panels that are wet under the instantaneous incident wave surface at the ship's instantaneous
pose, with the panel clipping and the quadrature of :mod:`physics.hull.panel_kernels` (the same
implementation the hydrostatics use):

1. body vertices -> earth frame for the pose (x, y, z, roll, pitch, yaw);
2. incident-wave elevation above every vertex; each triangle is clipped where its signed
   distance z - eta changes sign (linear interpolation along edges), so that panels cut by the
   surface contribute only their wet part;
3. pressure at the wet integration points

       p = -rho g z + rho g sum_j a_j exp(k_j (z - eta)) cos(theta_j)

   i.e. the linear dynamic pressure with Wheeler stretching: a point at depth s below the local
   surface sees the decay factor exp(-k s) of depth s below the mean level. The elevation
   above each integration point comes from the clipping (linear along the panel edges between
   the vertex elevations), so the wave field is summed once per vertex and once per point.
   This is how the pressure above the mean water level (under crests) is treated: it is the
   hydrostatic pressure of the local depth below the crest plus the stretched dynamic part; it
   vanishes
   at the instantaneous surface (p = -rho g eta + rho g eta = 0 there), consistent with the
   clipping. Under troughs the same formula holds (z - eta > z).
4. force and moment about the CG, earth-frame components.

Evaluation (the same quadrature as :func:`physics.hull.panel_kernels.clip_panels`, about half the
pressure evaluations and no libm call for most points): a triangle under the surface has its 3
edge midpoints as integration points, and the two triangles that share an interior edge share
its midpoint, so the pressure is evaluated once per wet mesh edge with the summed weights;
only the triangles cut by the surface get their own points
(:func:`physics.hull.panel_kernels.clip_cut_faces`). The wet triangles' weights n A / 3 and
the edge midpoints are body-fixed, so they are precomputed in body axes
(:func:`midpoint_geometry`): the load of the wet edges is summed in body axes and turned to
earth axes once, the cut triangles' in earth axes. Since the midpoint's coordinates, and its
height below the (linearly interpolated) surface, are the means of the edge's two vertices,
its wave factor E = exp(dk (z - eta + i x')) is the product of the two vertices' half-factors
exp(dk (z - eta + i x') / 2), computed once per vertex: products of exponentials, exact up to
round-off (relative 1e-16 per product). The first component's factor exp(k_0 (z - eta + i x'))
of every point is E^j0 (k_0 = j0 dk), by binary exponentiation vectorised over the points
(:func:`physics.waves.grid_kernels.factor_power`).

The wave field is evaluated by the Horner kernels of :mod:`physics.waves.grid_kernels`, so
the sea must be long-crested on an equal wavenumber grid (``wavenumber_grid`` method). The
coordinate x' along the wave direction is measured from the CG's (the phasors carry the
factor exp(i k_j x'_CG)): the point factors then have arguments below about 1 rad wherever the
ship is, and the cos, sin and exp of the vertices and the cut points are Taylor series in
vectorised loops (:mod:`physics.series_kernels`, exact to 1-3 ulp; the library functions if an
argument exceeds 1).

Precision: the wave sums (phasors, Horner factors and partial sums) run in single precision by
default (``fk_work(..., sum_dtype=np.float32)``), twice the numbers per vector instruction: the
kernel is faster (``benchmarks/seakeeping.py``; ``docs/performance.md``). Their relative
round-off is about N * 6e-8 of sum_j a_j (N components) in the dynamic pressure and the
elevation, i.e. micrometres of wave elevation; the hydrostatic pressure, the coordinates, the
clipping and the integration stay in double precision. Measured on the reference ro-pax in Hs
6.5 m over 200 s: the force differs from the double-precision sums by at most 6 N (3e-8 of the
displacement, 1e-5 of the mean added resistance), the moment by at most 180 N m
(``tests/physics/test_froude_krylov.py::test_single_precision_wave_sums``). The result is the
same on every run on one machine.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

from physics._jit import njit
from physics.hull.panel_kernels import (
    clip_cut_faces,
    cut_face,
    edge_faces,
    mesh_edges,
    pressure_load,
    rotation_entries,
    transform_vertices,
)
from physics.series_kernels import cis_array, exp_array
from physics.waves.grid_kernels import component_phasors_about, factor_power, grid_sum_factors

__all__ = ["FKWork", "fk_work", "froude_krylov_force", "froude_krylov_force_vertex",
           "froude_krylov_phased", "froude_krylov_vertex_phased", "midpoint_geometry",
           "vertex_weights"]

FKWork = namedtuple("FKWork", [
    "verts_e", "vert_f", "eta_v", "points", "weights", "eta_p", "z_p", "p_dyn", "c_re", "c_im",
    "work_v", "work_p", "face_wet", "edge_wet", "arg"])
"""Scratch arrays of :func:`froude_krylov_force` (see :func:`fk_work`; nothing in them outlives
an integration, so ships integrated one after the other can share one set:
:mod:`physics.plant.stack`)."""


def fk_work(n_vertices: int, n_faces: int, n_edges: int, n_components: int,
            sum_dtype=np.float32) -> FKWork:
    """Scratch arrays of :func:`froude_krylov_force` for a mesh and a number of wave components.

    Integration points: at most 6 per cut triangle plus one per mesh edge (``points``,
    ``weights``: earth axes for the cut triangles' points, body axes for the wet edges'; ``z_p``
    the earth height of each; ``face_wet`` which faces are under the surface; ``edge_wet`` the
    vertex rule's wet-vertex index, sized for the edges or the vertices). ``sum_dtype`` is the
    precision of the wave sums (the phasors and the Horner factors and partial sums,
    ``c_re``, ``c_im``, ``work_v``, ``work_p``): single precision by default (see the module
    docstring, "Precision"); everything else is double.
    """
    n_pts = 6 * int(n_faces) + int(n_edges)
    e = np.empty
    dt = np.dtype(sum_dtype)
    if dt not in (np.dtype(np.float32), np.dtype(np.float64)):
        raise ValueError(f"sum_dtype = {dt}: must be float32 or float64")
    return FKWork(verts_e=e((n_vertices, 3)), vert_f=e((3, n_vertices)), eta_v=e(n_vertices),
                  points=e((n_pts, 3)), weights=e((n_pts, 3)), eta_p=e(n_pts), z_p=e(n_pts),
                  p_dyn=e(n_pts), c_re=e(n_components, dt), c_im=e(n_components, dt),
                  work_v=e((10, n_vertices), dt), work_p=e((10, n_pts), dt),
                  face_wet=e(n_faces), edge_wet=e(max(n_edges, n_vertices)),
                  arg=e((5, max(n_pts, n_vertices))))


@njit(inline="always")
def _earth_loads(pose, b0, b1, b2, b3, b4, b5, c0, c1, c2, c3, c4, c5, force_out, moment_out):
    """Write the force [N] and moment [N m] in earth axes from a body-axis and an earth part.

    The body-axis part (b0..b5) is turned by the pose's rotation and the part already in earth
    axes (c0..c5) added.
    """
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(pose[3], pose[4], pose[5])
    force_out[0] = r00 * b0 + r01 * b1 + r02 * b2 + c0
    force_out[1] = r10 * b0 + r11 * b1 + r12 * b2 + c1
    force_out[2] = r20 * b0 + r21 * b1 + r22 * b2 + c2
    moment_out[0] = r00 * b3 + r01 * b4 + r02 * b5 + c3
    moment_out[1] = r10 * b3 + r11 * b4 + r12 * b5 + c4
    moment_out[2] = r20 * b3 + r21 * b4 + r22 * b5 + c5


@njit(inline="always")
def froude_krylov_force(verts_body, faces, edges, edge_faces, edge_mid, face_w, pose, t, amp,
                        omega, k, phase, j0, dk, cmu, smu, rho, g, w, force_out, moment_out):
    """Froude-Krylov + hydrostatic force [N] and moment about the CG [N m], earth axes.

    Parameters
    ----------
    verts_body : ndarray (n_v, 3)
        Hull vertices in the body frame [m].
    faces : ndarray (n_f, 3) int64
        Triangles, counter-clockwise seen from outside.
    edges, edge_faces, edge_mid, face_w : ndarray (n_e, 2) int64, (n_e, 2) int64, (n_e, 3),
        (n_f, 3)
        Mesh edges, the faces on either side of each, the edges' midpoints in the body frame
        [m] and each face's body-frame weight n A / 3 [m^2] (:func:`midpoint_geometry`).
    pose : ndarray (6,)
        Earth position of the CG [m] and roll, pitch, yaw [rad].
    t : float
        Time [s].
    amp, omega, k, phase : ndarray (N,)
        Wave components: amplitude [m], frequency [rad/s], wavenumber [rad/m], phase [rad].
    j0 : int
        Grid index of the first component, k_0 = j0 dk.
    dk : float
        Wavenumber step [rad/m].
    cmu, smu : float
        cos and sin of the direction the waves travel towards (earth frame).
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    w : FKWork
        Scratch arrays (:func:`fk_work`).
    force_out, moment_out : ndarray (3,)
        Outputs, earth-frame components.

    Returns
    -------
    int
        Number of integration points (wet edge midpoints and points of cut triangles).
    """
    # x' from the CG's: the point factors have arguments of at most k x' ~ 1 rad
    x_o = pose[0] * cmu + pose[1] * smu
    component_phasors_about(amp, omega, k, phase, t, x_o, w.c_re, w.c_im)
    return froude_krylov_phased(verts_body, faces, edges, edge_faces, edge_mid, face_w, pose, j0,
                                dk, cmu, smu, rho, g, w, force_out, moment_out)


def midpoint_geometry(verts_body: np.ndarray, faces: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """What the edge-midpoint rule precomputes per mesh (NumPy, at model build).

    Returns ``edges`` (n_e, 2) int64, the mesh's edges
    (:func:`physics.hull.panel_kernels.mesh_edges`; an edge where more than two faces meet
    appears more than once: :func:`physics.hull.panel_kernels.edge_faces`), ``edge_faces``
    (n_e, 2) int64, the faces on either side of each (-1 for none), ``edge_mid`` (n_e, 3), the
    edges' midpoints in body axes [m], and ``face_w`` (n_f, 3), each face's weight n A / 3
    [m^2] in body axes, n A = (b - a) x (c - a) / 2: the weight each of its three edge
    midpoints carries when the face is wet.
    """
    f = np.asarray(faces, dtype=np.int64)
    v = np.asarray(verts_body, dtype=np.float64)
    edges, face_edges = mesh_edges(f)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    face_w = np.cross(b - a, c - a) / 6.0
    slot_edge, slot_faces = edge_faces(face_edges, edges.shape[0])
    edges = np.ascontiguousarray(edges[slot_edge])
    edge_mid = 0.5 * (v[edges[:, 0]] + v[edges[:, 1]])
    return edges, slot_faces, np.ascontiguousarray(edge_mid), np.ascontiguousarray(face_w)


@njit
def _wet_edge_points(edge_mid, pose, edges, edge_faces, face_w, face_wet, vf, points, weights,
                     z_p, wp, n):
    """The midpoints of the edges of wet faces as integration points from index ``n`` on.

    Each gets the summed body-frame weight of its wet faces (``weights``), its body-frame
    position (``points``, from ``edge_mid``), its earth height at ``pose`` (``z_p``) and its
    wave factor, the product of its vertices' half-factors in ``vf`` (``wp`` rows 4, 5).
    Returns the new point count.
    """
    _, _, _, _, _, _, r20, r21, r22 = rotation_entries(pose[3], pose[4], pose[5])
    z0 = pose[2]
    for e in range(edges.shape[0]):
        f0 = edge_faces[e, 0]
        f1 = edge_faces[e, 1]
        wet0 = f0 >= 0 and face_wet[f0] != 0.0
        wet1 = f1 >= 0 and face_wet[f1] != 0.0
        if not (wet0 or wet1):
            continue
        wx = 0.0
        wy = 0.0
        wz = 0.0
        if wet0:
            wx += face_w[f0, 0]
            wy += face_w[f0, 1]
            wz += face_w[f0, 2]
        if wet1:
            wx += face_w[f1, 0]
            wy += face_w[f1, 1]
            wz += face_w[f1, 2]
        mx = edge_mid[e, 0]
        my = edge_mid[e, 1]
        mz = edge_mid[e, 2]
        points[n, 0] = mx
        points[n, 1] = my
        points[n, 2] = mz
        weights[n, 0] = wx
        weights[n, 1] = wy
        weights[n, 2] = wz
        z_p[n] = z0 + r20 * mx + r21 * my + r22 * mz
        a = edges[e, 0]
        b = edges[e, 1]
        ev = vf[2, a] * vf[2, b]
        wp[4, n] = ev * (vf[0, a] * vf[0, b] - vf[1, a] * vf[1, b])
        wp[5, n] = ev * (vf[0, a] * vf[1, b] + vf[1, a] * vf[0, b])
        n += 1
    return n


@njit(inline="always")
def froude_krylov_phased(verts_body, faces, edges, edge_faces, edge_mid, face_w, pose, j0, dk,
                         cmu, smu, rho, g, w, force_out, moment_out):
    """:func:`froude_krylov_force` with the phasors already in ``w.c_re``, ``w.c_im``.

    They are c_j = a_j exp(i (phi_j - omega_j t + k_j x'_CG)), x'_CG = x cos(mu) + y sin(mu)
    of the CG at ``pose`` (:func:`physics.waves.grid_kernels.component_phasors_about`, or
    :func:`physics.waves.grid_kernels.phasors_about`).
    """
    verts_e, vf, eta_v = w.verts_e, w.vert_f, w.eta_v
    points, weights, eta_p, z_p, p_dyn = w.points, w.weights, w.eta_p, w.z_p, w.p_dyn
    wv, wp = w.work_v, w.work_p
    transform_vertices(verts_body, pose, verts_e)
    x_o = pose[0] * cmu + pose[1] * smu
    n_v = verts_e.shape[0]
    # vertices: half-angle factors, and the full ones (z = 0) for the surface elevation
    arg = w.arg
    for i in range(n_v):
        arg[0, i] = 0.5 * dk * (verts_e[i, 0] * cmu + verts_e[i, 1] * smu - x_o)
    cis_array(arg[0], n_v, vf[0], vf[1])
    for i in range(n_v):
        hr = vf[0, i]
        hi = vf[1, i]
        wv[4, i] = hr * hr - hi * hi
        wv[5, i] = 2.0 * hr * hi
    factor_power(n_v, j0, wv)
    grid_sum_factors(n_v, w.c_re, w.c_im, eta_v, wv)
    face_wet = w.face_wet
    d_v = arg[1]                # each vertex's z - eta (until the cut points' factors)
    for i in range(n_v):
        d_v[i] = verts_e[i, 2] - eta_v[i]
    n_cut = clip_cut_faces(verts_e, faces, d_v, eta_v, points, weights, eta_p, face_wet)
    # points of cut triangles (earth axes): factors from their own coordinates
    # (Wheeler-stretched height)
    for i in range(n_cut):
        arg[0, i] = dk * (points[i, 0] * cmu + points[i, 1] * smu - x_o)
        arg[1, i] = dk * (points[i, 2] - eta_p[i])
        z_p[i] = points[i, 2]
    cis_array(arg[0], n_cut, arg[2], arg[3])
    exp_array(arg[1], n_cut, arg[4])
    for i in range(n_cut):
        wp[4, i] = arg[4, i] * arg[2, i]
        wp[5, i] = arg[4, i] * arg[3, i]
    # wet edge midpoints: factors as products of the vertices' half-factors; the summed weight
    # of the edge's wet faces and the midpoint in body axes (into points, weights), the
    # midpoint's earth height into z_p
    for i in range(n_v):
        arg[0, i] = 0.5 * dk * (verts_e[i, 2] - eta_v[i])
    exp_array(arg[0], n_v, vf[2])
    n = _wet_edge_points(edge_mid, pose, edges, edge_faces, face_w, face_wet, vf, points,
                         weights, z_p, wp, n_cut)
    factor_power(n, j0, wp)
    grid_sum_factors(n, w.c_re, w.c_im, p_dyn, wp)
    rho_g = rho * g
    for i in range(n):
        p_dyn[i] = rho_g * (p_dyn[i] - z_p[i])
    # the cut triangles' points in earth axes, about the CG; the wet edges' in body axes
    # (about the CG, the body origin), turned to earth axes
    c0, c1, c2, c3, c4, c5 = pressure_load(points, weights, p_dyn, 0, n_cut, pose[0], pose[1],
                                           pose[2])
    b0, b1, b2, b3, b4, b5 = pressure_load(points, weights, p_dyn, n_cut, n, 0.0, 0.0, 0.0)
    _earth_loads(pose, b0, b1, b2, b3, b4, b5, c0, c1, c2, c3, c4, c5, force_out, moment_out)
    return n


_THIRD = 1.0 / 3.0
_TWELFTH = 1.0 / 12.0


@njit(inline="always")
def _linear_triangle(ax, ay, az, bx, by, bz, cx, cy, cz, pa, pb, pc, r0, r1, r2):
    """(F, M) of a pressure linear over triangle (a, b, c), with the signs of +p n A.

    p takes the values ``pa``, ``pb``, ``pc`` [Pa] at the vertices (counter-clockwise seen from
    outside). With n A = (b - a) x (c - a) / 2 the outward area vector, both integrals are exact
    for a linear p on the flat triangle: (pa + pb + pc) / 3 n A, and about the point
    (``r0``, ``r1``, ``r2``) (int p r' dA) x n, int p r' dA = A / 12 (sum p_i r'_i + sum p_i
    sum r'_i). The load of the pressure is minus these (it pushes against the normal). Six
    values returned, not added into an array, so that a loop over triangles keeps its sums in
    registers.
    """
    ux, uy, uz = bx - ax, by - ay, bz - az
    vx, vy, vz = cx - ax, cy - ay, cz - az
    nx = 0.5 * (uy * vz - uz * vy)
    ny = 0.5 * (uz * vx - ux * vz)
    nz = 0.5 * (ux * vy - uy * vx)
    psum = pa + pb + pc
    f = psum * _THIRD
    rax, ray, raz = ax - r0, ay - r1, az - r2
    rbx, rby, rbz = bx - r0, by - r1, bz - r2
    rcx, rcy, rcz = cx - r0, cy - r1, cz - r2
    # (int p r' dA) / A
    qx = (pa * rax + pb * rbx + pc * rcx + psum * (rax + rbx + rcx)) * _TWELFTH
    qy = (pa * ray + pb * rby + pc * rcy + psum * (ray + rby + rcy)) * _TWELFTH
    qz = (pa * raz + pb * rbz + pc * rcz + psum * (raz + rbz + rcz)) * _TWELFTH
    return (f * nx, f * ny, f * nz,
            qy * nz - qz * ny, qz * nx - qx * nz, qx * ny - qy * nx)


@njit(inline="always")
def _cut_faces(verts_e, faces, eta_v, p_dyn, wet, ref):
    """The cut triangles' load (F, M about ``ref``, earth axes) less their as-if-wet part.

    The pressure is ``p_dyn[wet[i]]`` at a wet vertex i, zero at a dry one. For each triangle
    with one or two wet vertices: minus the linear-pressure load of the whole triangle with
    p = 0 at its dry vertices (what the vertex weights counted), plus that of its wet part, the
    pressure zero at the cut points (:func:`physics.hull.panel_kernels.cut_face`). Six values.
    """
    r0, r1, r2 = ref[0], ref[1], ref[2]
    s0 = s1 = s2 = s3 = s4 = s5 = 0.0
    for f in range(faces.shape[0]):
        i0 = faces[f, 0]
        i1 = faces[f, 1]
        i2 = faces[f, 2]
        q0 = wet[i0]
        q1 = wet[i1]
        q2 = wet[i2]
        w0 = q0 >= 0.0
        w1 = q1 >= 0.0
        w2 = q2 >= 0.0
        n_wet = int(w0) + int(w1) + int(w2)
        if n_wet == 0 or n_wet == 3:
            continue
        pa = p_dyn[int(q0)] if w0 else 0.0
        pb = p_dyn[int(q1)] if w1 else 0.0
        pc = p_dyn[int(q2)] if w2 else 0.0
        d0 = verts_e[i0, 2] - eta_v[i0]
        d1 = verts_e[i1, 2] - eta_v[i1]
        d2 = verts_e[i2, 2] - eta_v[i2]
        ia, ib, ic, _, _, pbx, pby, pbz, pcx, pcy, pcz = cut_face(
            verts_e, i0, i1, i2, d0, d1, d2, w0, w1, n_wet)
        # the triangles: 0 the as-if-wet one (off: its load is minus the returned integrals,
        # so they are added), then the wet part (on: subtracted), one triangle (n_wet = 1) or
        # the quadrilateral b, c, p_ac, p_ab as two; one call site of _linear_triangle
        for t in range(2 if n_wet == 1 else 3):
            if t == 0:
                ax, ay, az = verts_e[i0, 0], verts_e[i0, 1], verts_e[i0, 2]
                bx, by, bz = verts_e[i1, 0], verts_e[i1, 1], verts_e[i1, 2]
                cx, cy, cz = verts_e[i2, 0], verts_e[i2, 1], verts_e[i2, 2]
                p0, p1, p2, sign = pa, pb, pc, 1.0
            elif n_wet == 1:
                ax, ay, az = verts_e[ia, 0], verts_e[ia, 1], verts_e[ia, 2]
                bx, by, bz = pbx, pby, pbz
                cx, cy, cz = pcx, pcy, pcz
                p0, p1, p2, sign = p_dyn[int(wet[ia])], 0.0, 0.0, -1.0
            elif t == 1:
                ax, ay, az = verts_e[ib, 0], verts_e[ib, 1], verts_e[ib, 2]
                bx, by, bz = verts_e[ic, 0], verts_e[ic, 1], verts_e[ic, 2]
                cx, cy, cz = pcx, pcy, pcz
                p0, p1, p2, sign = p_dyn[int(wet[ib])], p_dyn[int(wet[ic])], 0.0, -1.0
            else:
                ax, ay, az = verts_e[ib, 0], verts_e[ib, 1], verts_e[ib, 2]
                bx, by, bz = pcx, pcy, pcz
                cx, cy, cz = pbx, pby, pbz
                p0, p1, p2, sign = p_dyn[int(wet[ib])], 0.0, 0.0, -1.0
            a0, a1, a2, a3, a4, a5 = _linear_triangle(ax, ay, az, bx, by, bz, cx, cy, cz,
                                                      p0, p1, p2, r0, r1, r2)
            s0 += sign * a0
            s1 += sign * a1
            s2 += sign * a2
            s3 += sign * a3
            s4 += sign * a4
            s5 += sign * a5
    return s0, s1, s2, s3, s4, s5


def vertex_weights(verts_body: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Body-frame weights (n_v, 6) of the vertex rule on a fully wet hull.

    With a pressure p_v at every vertex, linear over each triangle, the force and the moment
    about the CG (body axes, ``verts_body`` measured from the CG) of all triangles are

        F = - sum_v p_v W[v, :3],    M = - sum_v p_v W[v, 3:]

    where a triangle a, b, c with area vector n A = (b - a) x (c - a) / 2 adds n A / 3 to each
    of its vertices' W[:3] and (r_v + r_a + r_b + r_c) / 12 x n A to W[v, 3:] (the exact
    integrals of :func:`_linear_triangle`, split by vertex). Precomputed once per mesh in
    float64 (NumPy).
    """
    v = np.asarray(verts_body, np.float64)
    f = np.asarray(faces, np.int64)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    na = 0.5 * np.cross(b - a, c - a)
    s = a + b + c
    w = np.zeros((v.shape[0], 6))
    for col, r in enumerate((a, b, c)):
        np.add.at(w[:, :3], f[:, col], na / 3.0)
        np.add.at(w[:, 3:], f[:, col], np.cross((r + s) / 12.0, na))
    return w


@njit
def froude_krylov_force_vertex(verts_body, faces, vert_w, pose, t, amp, omega, k,
                               phase, j0, dk, cmu, smu, rho, g, w, force_out, moment_out):
    """:func:`froude_krylov_force` with the pressure evaluated at the mesh vertices only.

    The same loads (undisturbed incident-wave pressure, hydrostatic plus Wheeler-stretched
    dynamic part, on the wetted surface under the incident wave at the instantaneous pose) with
    another quadrature: the pressure is evaluated at the wet vertices and taken linear over
    each wet triangle and over the wet part of each cut triangle, where it is zero at the cut
    points (they lie on the surface, linear along the edges as in the clipping, so hydrostatic
    and dynamic pressure cancel there). Force and moment of a linear pressure on a flat triangle
    are integrated exactly (:func:`_linear_triangle`), so the hydrostatic part (linear in
    z) is exact, as in the edge-midpoint rule, and the two rules give the same calm-water loads
    to round-off; the dynamic part, exp(k (z - eta)) cos(k x'), is interpolated linearly
    between vertices, an error of order (k h)^2 / 8 for panels of size h, against (k h)^3 for
    the midpoint rule. It needs the wave sums at the vertices only (the elevation at every
    vertex, the pressure at the wet ones) instead of at every wet edge midpoint and every
    point of the cut triangles: about a third of the sums on the training mesh.

    Evaluation: the integral over the hull is summed as if every triangle were wet, with the
    pressure zero at the dry vertices, from the precomputed body-frame weights ``vert_w``
    (:func:`vertex_weights`: six products per wet vertex instead of the geometry of every
    triangle), then rotated to earth axes; only the triangles cut by the surface (wet and dry
    vertices) are visited: their as-if-wet part is taken off and their wet part added, in earth
    axes. Dry triangles add zero either way. The result is the per-triangle sum to round-off.

    Returns
    -------
    int
        Number of wet vertices (where the pressure was evaluated).
    """
    x_o = pose[0] * cmu + pose[1] * smu
    component_phasors_about(amp, omega, k, phase, t, x_o, w.c_re, w.c_im)
    return froude_krylov_vertex_phased(verts_body, faces, vert_w, pose, j0, dk, cmu, smu, rho,
                                       g, w, force_out, moment_out)


@njit
def froude_krylov_vertex_phased(verts_body, faces, vert_w, pose, j0, dk, cmu, smu, rho, g, w,
                                force_out, moment_out):
    """:func:`froude_krylov_force_vertex` with the phasors in ``w`` (see the phased rule above)."""
    verts_e, vf, eta_v = w.verts_e, w.vert_f, w.eta_v
    wv = w.work_v
    transform_vertices(verts_body, pose, verts_e)
    x_o = pose[0] * cmu + pose[1] * smu
    n_v = verts_e.shape[0]
    arg = w.arg
    # the elevation above every vertex: factors exp(i dk x')
    for i in range(n_v):
        arg[0, i] = dk * (verts_e[i, 0] * cmu + verts_e[i, 1] * smu - x_o)
    cis_array(arg[0], n_v, vf[0], vf[1])
    for i in range(n_v):
        wv[4, i] = vf[0, i]
        wv[5, i] = vf[1, i]
    factor_power(n_v, j0, wv)
    grid_sum_factors(n_v, w.c_re, w.c_im, eta_v, wv)
    # the pressure at the wet vertices (compacted into the point arrays): stretched factors
    # exp(dk (z - eta)) exp(i dk x')
    wet = w.edge_wet            # scratch: index of each wet vertex in the compact arrays, or -1
    wp, p_dyn = w.work_p, w.p_dyn
    n = 0
    for i in range(n_v):
        if verts_e[i, 2] - eta_v[i] < 0.0:
            wet[i] = n
            arg[1, n] = dk * (verts_e[i, 2] - eta_v[i])
            arg[2, n] = vf[0, i]
            arg[3, n] = vf[1, i]
            w.points[n, 2] = verts_e[i, 2]
            n += 1
        else:
            wet[i] = -1.0
    exp_array(arg[1], n, arg[4])
    for q in range(n):
        wp[4, q] = arg[4, q] * arg[2, q]
        wp[5, q] = arg[4, q] * arg[3, q]
    factor_power(n, j0, wp)
    grid_sum_factors(n, w.c_re, w.c_im, p_dyn, wp)
    rho_g = rho * g
    for q in range(n):
        p_dyn[q] = rho_g * (p_dyn[q] - w.points[q, 2])
    # every triangle as if wet (p = 0 at the dry vertices): body-frame weights
    fb0 = fb1 = fb2 = fb3 = fb4 = fb5 = 0.0
    for i in range(n_v):
        q = int(wet[i])
        if q < 0:
            continue
        pv = p_dyn[q]
        fb0 -= pv * vert_w[i, 0]
        fb1 -= pv * vert_w[i, 1]
        fb2 -= pv * vert_w[i, 2]
        fb3 -= pv * vert_w[i, 3]
        fb4 -= pv * vert_w[i, 4]
        fb5 -= pv * vert_w[i, 5]
    # the cut triangles, earth axes: off their as-if-wet part, on their wet part
    c0, c1, c2, c3, c4, c5 = _cut_faces(verts_e, faces, eta_v, p_dyn, wet, pose)
    _earth_loads(pose, fb0, fb1, fb2, fb3, fb4, fb5, c0, c1, c2, c3, c4, c5, force_out,
                 moment_out)
    return n
