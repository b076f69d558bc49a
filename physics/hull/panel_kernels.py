"""The one panel-integration implementation: pose transform, free-surface clipping, pressure sums.

These ``@njit`` kernels serve the hydrostatics of :mod:`physics.hull.hydrostatics` and the later
non-linear Froude-Krylov force of the seakeeping model (one implementation of both):

1. :func:`transform_vertices` moves body-frame vertices to the earth frame for a pose
   ``(x, y, z, roll, pitch, yaw)`` (z-y-x Euler angles, body frame at the CG, x forward, y to
   port, z up; earth frame x along the mean course, z up, origin in the calm-water plane);
2. :func:`clip_panels` clips every triangle against a free surface given by its elevation at the
   triangle's vertices (signed distance ``d = z_vertex - eta_vertex``, wet where ``d < 0``, cut
   points by linear interpolation along the edges) and writes integration points (earth frame)
   and their vector weights ``n dA`` (outward normal times area) into preallocated arrays,
   returning the number of points. Each wet (sub-)triangle gives its 3 edge midpoints, each with
   weight ``n A / 3``: this rule is exact for polynomials of degree 2 over a flat triangle, so
   force and moment of a pressure linear in position are exact on the wetted (clipped) surface;
3. :func:`integrate_pressure` sums a pressure given at those points into the force
   ``F = -sum p w`` and the moment ``M = sum (r - r_ref) x (-p w)`` about a reference point
   (the CG), both in the earth frame.

For hydrostatics ``eta = 0`` and ``p = -rho g z`` (:func:`hydrostatic_pressure`). Array layout:
vertices ``(n_vertices, 3)``, faces ``(n_faces, 3)`` int64 (counter-clockwise seen from outside),
integration points and weights ``(6 n_faces, 3)`` at most (a triangle cut into a quadrilateral
gives two sub-triangles, 6 points).
"""

from __future__ import annotations

import numpy as np

from physics._jit import njit

__all__ = [
    "rotation_entries",
    "rotation_matrix",
    "transform_vertices",
    "clip_panels",
    "clip_cut_faces",
    "classify_face",
    "cut_face",
    "mesh_edges",
    "edge_faces",
    "integrate_pressure",
    "pressure_load",
    "hydrostatic_pressure",
    "volume_moments",
    "waterplane_moments",
    "max_points",
    "hydrostatic_loads",
]


def max_points(n_faces: int) -> int:
    """Size of the integration-point arrays that :func:`clip_panels` may fill [-]."""
    return 6 * int(n_faces)


@njit(inline="always")
def rotation_entries(roll, pitch, yaw):
    """The body-to-earth rotation R = Rz(yaw) Ry(pitch) Rx(roll), row by row.

    Euler angles [rad], z-y-x order (positive roll: starboard down; positive pitch: bow down;
    positive yaw: bow to port). Returns ``(r00, r01, r02, r10, r11, r12, r20, r21, r22)``, so
    that ``r_earth = R @ r_body + position``.
    """
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    return (cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp, cp * sr, cp * cr)


@njit
def rotation_matrix(roll, pitch, yaw, out):
    """Write the rotation of :func:`rotation_entries` into ``out`` (3, 3)."""
    r = rotation_entries(roll, pitch, yaw)
    for i in range(3):
        for j in range(3):
            out[i, j] = r[3 * i + j]


@njit
def transform_vertices(vertices_body, pose, out):
    """Earth-frame positions of body-frame vertices for a pose.

    Parameters
    ----------
    vertices_body : ndarray (n, 3)
        Vertex positions in the body frame (origin at the CG) [m].
    pose : ndarray (6,)
        ``x, y, z`` [m] of the CG in the earth frame and ``roll, pitch, yaw`` [rad].
    out : ndarray (n, 3)
        Receives the earth-frame positions [m].
    """
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(pose[3], pose[4], pose[5])
    for i in range(vertices_body.shape[0]):
        bx = vertices_body[i, 0]
        by = vertices_body[i, 1]
        bz = vertices_body[i, 2]
        out[i, 0] = r00 * bx + r01 * by + r02 * bz + pose[0]
        out[i, 1] = r10 * bx + r11 * by + r12 * bz + pose[1]
        out[i, 2] = r20 * bx + r21 * by + r22 * bz + pose[2]


@njit
def _triangle_weight(ax, ay, az, bx, by, bz, cx, cy, cz):
    """Vector weight n A / 3 [m^2] of each of the 3 edge midpoints of triangle (a, b, c)."""
    ux, uy, uz = bx - ax, by - ay, bz - az
    vx, vy, vz = cx - ax, cy - ay, cz - az
    return ((uy * vz - uz * vy) / 6.0, (uz * vx - ux * vz) / 6.0, (ux * vy - uy * vx) / 6.0)


@njit
def _emit_triangle(ax, ay, az, bx, by, bz, cx, cy, cz, points, weights, k, ea, eb, ec,
                   eta_points):
    """Write the 3 edge midpoints of triangle (a, b, c) with weights n A / 3; return new count.

    ``ea, eb, ec`` are the surface elevations above a, b, c; their edge means go to
    ``eta_points`` (the elevation above each point, linear along the edges as in the clipping).
    """
    wx, wy, wz = _triangle_weight(ax, ay, az, bx, by, bz, cx, cy, cz)
    points[k, 0] = 0.5 * (ax + bx)
    points[k, 1] = 0.5 * (ay + by)
    points[k, 2] = 0.5 * (az + bz)
    points[k + 1, 0] = 0.5 * (bx + cx)
    points[k + 1, 1] = 0.5 * (by + cy)
    points[k + 1, 2] = 0.5 * (bz + cz)
    points[k + 2, 0] = 0.5 * (cx + ax)
    points[k + 2, 1] = 0.5 * (cy + ay)
    points[k + 2, 2] = 0.5 * (cz + az)
    for m in range(3):
        weights[k + m, 0] = wx
        weights[k + m, 1] = wy
        weights[k + m, 2] = wz
    eta_points[k] = 0.5 * (ea + eb)
    eta_points[k + 1] = 0.5 * (eb + ec)
    eta_points[k + 2] = 0.5 * (ec + ea)
    return k + 3


@njit
def classify_face(vertices_earth, faces, eta_vertices, f):
    """(i0, i1, i2, d0, d1, d2, w0, w1, n_wet) of face f.

    Its vertices, their signed distances d = z - eta to the surface, whether the first two are
    wet (d < 0) and the number of wet vertices.
    """
    i0 = faces[f, 0]
    i1 = faces[f, 1]
    i2 = faces[f, 2]
    d0 = vertices_earth[i0, 2] - eta_vertices[i0]
    d1 = vertices_earth[i1, 2] - eta_vertices[i1]
    d2 = vertices_earth[i2, 2] - eta_vertices[i2]
    w0 = d0 < 0.0
    w1 = d1 < 0.0
    n_wet = int(w0) + int(w1) + int(d2 < 0.0)
    return i0, i1, i2, d0, d1, d2, w0, w1, n_wet


@njit
def cut_face(vertices_earth, i0, i1, i2, d0, d1, d2, w0, w1, n_wet):
    """The geometry of a triangle cut by the surface (1 or 2 wet vertices).

    Returns ``(ia, ib, ic, sab, sac, pbx, pby, pbz, pcx, pcy, pcz)``: the vertices in a cyclic
    order (the orientation kept) that puts the odd one out first (the only wet vertex for
    n_wet = 1, the only dry one for n_wet = 2), the fractions along edges a-b and a-c where the
    signed distance d crosses zero (linear interpolation), and the two cut points. The wet
    part is the triangle a, p_ab, p_ac (n_wet = 1) or the quadrilateral b, c, p_ac, p_ab.
    """
    if n_wet == 1:
        odd0, odd1 = w0, w1
    else:
        odd0, odd1 = not w0, not w1
    if odd0:
        ia, ib, ic, da, db, dc = i0, i1, i2, d0, d1, d2
    elif odd1:
        ia, ib, ic, da, db, dc = i1, i2, i0, d1, d2, d0
    else:
        ia, ib, ic, da, db, dc = i2, i0, i1, d2, d0, d1
    ax, ay, az = vertices_earth[ia, 0], vertices_earth[ia, 1], vertices_earth[ia, 2]
    sab = da / (da - db)
    sac = da / (da - dc)
    pbx = ax + sab * (vertices_earth[ib, 0] - ax)
    pby = ay + sab * (vertices_earth[ib, 1] - ay)
    pbz = az + sab * (vertices_earth[ib, 2] - az)
    pcx = ax + sac * (vertices_earth[ic, 0] - ax)
    pcy = ay + sac * (vertices_earth[ic, 1] - ay)
    pcz = az + sac * (vertices_earth[ic, 2] - az)
    return ia, ib, ic, sab, sac, pbx, pby, pbz, pcx, pcy, pcz


@njit
def _emit_cut_face(vertices_earth, eta_vertices, i0, i1, i2, d0, d1, d2, w0, w1, n_wet, points,
                   weights, k, eta_points):
    """Emit the wet part of a triangle cut by the surface (1 or 2 wet vertices); new count."""
    ia, ib, ic, sab, sac, pbx, pby, pbz, pcx, pcy, pcz = cut_face(
        vertices_earth, i0, i1, i2, d0, d1, d2, w0, w1, n_wet)
    ax, ay, az = vertices_earth[ia, 0], vertices_earth[ia, 1], vertices_earth[ia, 2]
    bx, by, bz = vertices_earth[ib, 0], vertices_earth[ib, 1], vertices_earth[ib, 2]
    cx, cy, cz = vertices_earth[ic, 0], vertices_earth[ic, 1], vertices_earth[ic, 2]
    ea, eb, ec = eta_vertices[ia], eta_vertices[ib], eta_vertices[ic]
    epb = ea + sab * (eb - ea)
    epc = ea + sac * (ec - ea)
    if n_wet == 1:
        k = _emit_triangle(ax, ay, az, pbx, pby, pbz, pcx, pcy, pcz, points, weights, k,
                           ea, epb, epc, eta_points)
    else:
        # wet quadrilateral b, c, p_ac, p_ab in cyclic order, split into two triangles
        k = _emit_triangle(bx, by, bz, cx, cy, cz, pcx, pcy, pcz, points, weights, k,
                           eb, ec, epc, eta_points)
        k = _emit_triangle(bx, by, bz, pcx, pcy, pcz, pbx, pby, pbz, points, weights, k,
                           eb, epc, epb, eta_points)
    return k


@njit
def clip_panels(vertices_earth, faces, eta_vertices, points, weights, eta_points):
    """Clip triangles at the free surface; write wet integration points and weights ``n dA``.

    Parameters
    ----------
    vertices_earth : ndarray (n_vertices, 3)
        Vertex positions in the earth frame [m].
    faces : ndarray (n_faces, 3) of int64
        Vertex indices of each triangle, counter-clockwise seen from outside the hull.
    eta_vertices : ndarray (n_vertices,)
        Free-surface elevation above each vertex [m] (0 for calm water).
    points : ndarray (>= 6 n_faces, 3)
        Receives the integration points (earth frame) [m].
    weights : ndarray (>= 6 n_faces, 3)
        Receives the vector weights (outward normal times area share) [m^2].
    eta_points : ndarray (>= 6 n_faces,)
        Receives the free-surface elevation above each integration point [m], interpolated
        linearly along the edges like the cut points (so the Froude-Krylov pressure needs no
        second evaluation of the wave field for its stretching).

    Returns
    -------
    int
        Number of integration points written.
    """
    k = 0
    for f in range(faces.shape[0]):
        i0, i1, i2, d0, d1, d2, w0, w1, n_wet = classify_face(vertices_earth, faces,
                                                               eta_vertices, f)
        if n_wet == 0:
            continue
        if n_wet == 3:
            k = _emit_triangle(
                vertices_earth[i0, 0], vertices_earth[i0, 1], vertices_earth[i0, 2],
                vertices_earth[i1, 0], vertices_earth[i1, 1], vertices_earth[i1, 2],
                vertices_earth[i2, 0], vertices_earth[i2, 1], vertices_earth[i2, 2],
                points, weights, k, eta_vertices[i0], eta_vertices[i1], eta_vertices[i2],
                eta_points)
            continue
        k = _emit_cut_face(vertices_earth, eta_vertices, i0, i1, i2, d0, d1, d2, w0, w1, n_wet,
                           points, weights, k, eta_points)
    return k


def mesh_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique edges of a triangle mesh and the edges of each face (NumPy, at model build).

    Returns ``edges`` (n_edges, 2) int64, vertex pairs with the lower index first, and
    ``face_edges`` (n_faces, 3) int64: the edges a-b, b-c, c-a of each face (a, b, c = its
    vertices in order), i.e. the edges whose midpoints :func:`_emit_triangle` writes in that
    order. Interior edges are shared by two faces (:func:`edge_faces`).
    """
    f = np.asarray(faces, dtype=np.int64)
    pairs = np.stack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]], axis=1).reshape(-1, 2)
    pairs = np.sort(pairs, axis=1)
    edges, inverse = np.unique(pairs, axis=0, return_inverse=True)
    return (np.ascontiguousarray(edges, dtype=np.int64),
            np.ascontiguousarray(inverse.reshape(-1, 3), dtype=np.int64))


def edge_faces(face_edges: np.ndarray, n_edges: int) -> tuple[np.ndarray, np.ndarray]:
    """The faces on either side of each edge (NumPy, at model build).

    From ``face_edges`` of :func:`mesh_edges`. Returns ``slot_edge`` (n_slots,) int64, the edge
    of each slot, and ``slot_faces`` (n_slots, 2) int64, up to two of its faces (-1 for none:
    an open mesh's rim). An edge has one slot, or more where more than two faces meet at it (a
    non-manifold mesh): its faces are then split over several slots, each a copy of the edge,
    so that the weights of all of them are counted.
    """
    fe = np.asarray(face_edges, dtype=np.int64)
    faces_of: list[list[int]] = [[] for _ in range(int(n_edges))]
    for f in range(fe.shape[0]):
        for e in fe[f]:
            faces_of[int(e)].append(f)
    slot_edge, slot_faces = [], []
    for e, fs in enumerate(faces_of):
        for k in range(0, max(len(fs), 1), 2):
            pair = fs[k:k + 2]
            slot_edge.append(e)
            slot_faces.append(pair + [-1] * (2 - len(pair)))
    return (np.asarray(slot_edge, dtype=np.int64),
            np.asarray(slot_faces, dtype=np.int64).reshape(-1, 2))


@njit
def clip_cut_faces(vertices_earth, faces, d_vertices, eta_vertices, points, weights,
                   eta_points, face_wet):
    """The points of the triangles cut by the surface, and which triangles are under it.

    ``d_vertices`` (n_v,) holds each vertex's signed distance z - eta to the surface (wet
    where negative), computed once per vertex by the caller. ``face_wet`` (n_faces,) gets 1
    for a triangle whose three vertices are wet and 0 otherwise; the caller integrates those
    from the edge midpoints it shares with its neighbours (see
    :func:`physics.seakeeping.froude_krylov_kernels.froude_krylov_phased`). Triangles cut by
    the surface are clipped as in :func:`clip_panels`, and their points are written to
    ``points``/``weights``/``eta_points`` from index 0.

    Returns
    -------
    int
        Number of points of the cut triangles written.
    """
    k = 0
    for f in range(faces.shape[0]):
        i0 = faces[f, 0]
        i1 = faces[f, 1]
        i2 = faces[f, 2]
        d0 = d_vertices[i0]
        d1 = d_vertices[i1]
        d2 = d_vertices[i2]
        w0 = d0 < 0.0
        w1 = d1 < 0.0
        n_wet = int(w0) + int(w1) + int(d2 < 0.0)
        face_wet[f] = 1.0 if n_wet == 3 else 0.0
        if n_wet == 0 or n_wet == 3:
            continue
        k = _emit_cut_face(vertices_earth, eta_vertices, i0, i1, i2, d0, d1, d2, w0, w1, n_wet,
                           points, weights, k, eta_points)
    return k


@njit
def pressure_load(points, weights, pressure, k0, k1, r0, r1, r2):
    """Force and moment of the pressure at points ``k0 <= k < k1``, as six values.

    (F_x, F_y, F_z, M_x, M_y, M_z) of F = -sum p_k w_k and M = sum (x_k - r) x (-p_k w_k), in the
    axes of ``points`` and ``weights`` (see :func:`integrate_pressure`), about r = (``r0``,
    ``r1``, ``r2``).
    """
    fx = fy = fz = 0.0
    mx = my = mz = 0.0
    for k in range(k0, k1):
        p = pressure[k]
        gx = -p * weights[k, 0]
        gy = -p * weights[k, 1]
        gz = -p * weights[k, 2]
        rx = points[k, 0] - r0
        ry = points[k, 1] - r1
        rz = points[k, 2] - r2
        fx += gx
        fy += gy
        fz += gz
        mx += ry * gz - rz * gy
        my += rz * gx - rx * gz
        mz += rx * gy - ry * gx
    return fx, fy, fz, mx, my, mz


@njit
def integrate_pressure(points, weights, pressure, n_points, ref, force_out, moment_out):
    """Force and moment of a pressure field over the wet integration points.

    Parameters
    ----------
    points, weights : ndarray (>= n_points, 3)
        Integration points [m] and vector weights n dA [m^2] from :func:`clip_panels`.
    pressure : ndarray (>= n_points,)
        Pressure at the points [Pa] (positive compresses the hull).
    n_points : int
        Number of valid points.
    ref : ndarray (3,)
        Reference point of the moment (the CG), earth frame [m].
    force_out, moment_out : ndarray (3,)
        Receive the force [N] and the moment about ``ref`` [N m], earth-frame components.
    """
    fx, fy, fz, mx, my, mz = pressure_load(points, weights, pressure, 0, n_points, ref[0],
                                           ref[1], ref[2])
    force_out[0] = fx
    force_out[1] = fy
    force_out[2] = fz
    moment_out[0] = mx
    moment_out[1] = my
    moment_out[2] = mz


@njit
def hydrostatic_pressure(points, n_points, rho, g, out):
    """Still-water pressure ``p = -rho g z`` at the integration points.

    Parameters
    ----------
    points : ndarray (>= n_points, 3)
        Integration points, earth frame [m].
    n_points : int
        Number of valid points.
    rho : float
        Water density [kg/m^3].
    g : float
        Gravitational acceleration [m/s^2].
    out : ndarray (>= n_points,)
        Receives the pressure [Pa].
    """
    for k in range(n_points):
        out[k] = -rho * g * points[k, 2]


@njit
def volume_moments(points, weights, n_points, out):
    """Volume integrals of the wetted body closed by the plane z = 0, by the divergence theorem.

    Writes ``out = [V, V x_B, V y_B, V z_B]`` [m^3, m^4] from ``int f n_z dA`` with
    ``f = z, x z, y z, z^2 / 2`` over the wet surface (the closing plane z = 0 adds nothing).
    Exact for the edge-midpoint rule (degree-2 integrands). Valid for ``eta = 0``.
    """
    v = vx = vy = vz = 0.0
    for k in range(n_points):
        wz = weights[k, 2]
        z = points[k, 2]
        v += z * wz
        vx += points[k, 0] * z * wz
        vy += points[k, 1] * z * wz
        vz += 0.5 * z * z * wz
    out[0] = v
    out[1] = vx
    out[2] = vy
    out[3] = vz


@njit
def waterplane_moments(points, weights, n_points, out):
    """Area moments of the waterplane z = 0 cut by the hull, from the wet surface alone.

    For a closed hull, ``int_wet f n_z dA = -int_waterplane f dA`` for any f(x, y); with
    ``f = 1, x, y, x^2, y^2, x y`` this writes
    ``out = [A, int x dA, int y dA, int x^2 dA, int y^2 dA, int x y dA]`` ([m^2], [m^3], [m^4])
    of the waterplane about the earth axes. Exact for the edge-midpoint
    rule (degree-2 integrands). Valid for ``eta = 0``.
    """
    a = sx = sy = ixx = iyy = ixy = 0.0
    for k in range(n_points):
        wz = -weights[k, 2]
        x = points[k, 0]
        y = points[k, 1]
        a += wz
        sx += x * wz
        sy += y * wz
        ixx += x * x * wz
        iyy += y * y * wz
        ixy += x * y * wz
    out[0] = a
    out[1] = sx
    out[2] = sy
    out[3] = ixx
    out[4] = iyy
    out[5] = ixy


@njit
def hydrostatic_loads(vertices_body, faces, pose, rho, g, vertices_earth, eta_vertices,
                      points, weights, pressure, force_out, moment_out):
    """Still-water (or frozen-wave) hydrostatic force and moment about the CG at a pose.

    The three steps in one call (transform, clip at ``eta_vertices``, ``p = -rho g z``,
    integrate) with caller-provided work arrays, for the coupled step.

    Parameters
    ----------
    vertices_body : ndarray (n_vertices, 3)
        Body-frame vertices [m].
    faces : ndarray (n_faces, 3) of int64
        Triangles.
    pose : ndarray (6,)
        CG position [m] and roll, pitch, yaw [rad].
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    vertices_earth : ndarray (n_vertices, 3)
        Work array for the earth-frame vertices [m].
    eta_vertices : ndarray (n_vertices,)
        Free-surface elevation at the vertices [m] (zeros for calm water).
    points, weights : ndarray (6 n_faces, 3)
        Work arrays for the integration points [m] and weights [m^2].
    pressure : ndarray (6 n_faces,)
        Work array for the pressure [Pa].
    force_out, moment_out : ndarray (3,)
        Receive the force [N] and the moment about the CG [N m], earth frame.

    Returns
    -------
    int
        Number of wet integration points.
    """
    transform_vertices(vertices_body, pose, vertices_earth)
    # the pressure array takes the elevations at the points first; they are not needed here
    n = clip_panels(vertices_earth, faces, eta_vertices, points, weights, pressure)
    hydrostatic_pressure(points, n, rho, g, pressure)
    integrate_pressure(points, weights, pressure, n, pose[:3], force_out, moment_out)
    return n
