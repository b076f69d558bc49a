"""Solving the hydrodynamic database with Capytaine (the optional ``hydro`` extra).

What is solved
--------------
At the floating position (upright, the configured design draft and trim, which the equilibrium
solver reproduces from the mass and CG), the wet part of the hull mesh is handed to Capytaine's
BEM solver (Delhommeau Green function, deep water unless set, the mesh's port/starboard symmetry
used, and a lid inside the hull 0.3 x Capytaine's lowest admissible depth below the free surface
(0.76 m for the reference ship) to remove the irregular frequencies, which otherwise start near
1.3 rad/s for this beam and draft). Radiation problems for the six rigid-body modes about the
CG at every frequency and at omega = 0 and infinity; diffraction problems at every frequency
and heading.

Forward speed: the encounter-frequency correction
--------------------------------------------------
The coefficients are computed at **zero speed** and indexed by frequency. In the time domain
the radiation coefficients (and so the retardation functions) are used at the encounter
frequency ``omega_e = omega - k U cos(beta)``: a wave component of absolute frequency omega
excites the moving ship at omega_e with the zero-speed excitation transfer function
``X(omega, beta)``. The frequency range is chosen to cover the encounter frequencies of the
scenarios (speeds 0 to 24 kn, head to following seas). Capytaine 3.0 also offers a
``forward_speed`` option, but it keeps the zero-speed Green function and only adds the
``-U d/dx`` term of the body boundary condition and the Doppler shift; we do not use it, so the
database is speed-independent and one set of retardation functions serves every speed
(simplification: the speed-dependent terms of the radiation forces, e.g. the ``U B`` and
``U A`` couplings of the strip theories, are left out).

Phase convention
----------------
Capytaine writes harmonic quantities as ``Re(X e^{-i omega t})``. The database stores the
excitation in the project's ``e^{+i omega t}`` convention: a wave of elevation
``eta(t) = a cos(omega t + phi)`` at the CG's mean horizontal position gives the force
``F(t) = a |X| cos(omega t + phi + arg X)`` (so X here is Capytaine's complex conjugate).
Headings follow the project (and Capytaine): 180 deg = head seas, waves travelling to -x.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable

import numpy as np

from physics.constants import G
from physics.hull.mesh import HullMesh

__all__ = ["import_capytaine", "bem_body", "solve_database"]


def import_capytaine():
    """Import Capytaine, or say which extra to install."""
    try:
        import capytaine as cpt
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError(
            "the hydrodynamic database build needs Capytaine: install the 'hydro' extra "
            "(pip install 'shipsim[hydro]'); simulation and training only read the committed "
            "database and do not need it"
        ) from exc
    return cpt


def _wet_port_half(mesh: HullMesh, pose: np.ndarray, cg: np.ndarray):
    """Vertices (CG-centred frame, waterline at z = 0) and faces of the port half."""
    from physics.hull import panel_kernels as pk

    v = np.empty_like(mesh.vertices)
    pose_c = pose.copy()
    pose_c[:2] = 0.0  # origin of the BEM frame at the CG's horizontal position
    pk.transform_vertices(mesh.body_vertices(cg), pose_c, v)
    # snap the waterline row (equilibrium draft within 0.1 mm of the mesh row) onto z = 0, so
    # that clipping makes no sliver panels
    v[np.abs(v[:, 2]) < 1e-4, 2] = 0.0
    faces = mesh.faces
    centres = v[faces].mean(axis=1)
    keep = centres[:, 1] > 0.0
    return v, faces[keep]


def lid_depth(v: np.ndarray, omega_max: float, g: float = G) -> float:
    """Depth of the lid below the free surface [m]: 0.3 x Capytaine's lowest admissible one.

    A lid on the free surface itself (or within millimetres of it) makes the lid-to-lid
    influence coefficients nearly singular and leaves spikes near the irregular frequencies
    (measured: A33 off by 50 % at 1.45 rad/s); below Capytaine's ``lowest_lid_position`` the
    lid brings irregular frequencies of its own into the range.
    """
    x_span = float(np.ptp(v[:, 0]))
    y_span = 2.0 * float(v[:, 1].max())
    p = np.hypot(1.0 / x_span, 1.0 / y_span)
    lowest = -np.arctanh(min(np.pi * g * p / omega_max**2, 0.999)) / (np.pi * p)
    return float(-0.3 * lowest)


def _lid_half(v: np.ndarray, f: np.ndarray, depth: float):
    """Port half of a lid (normals down) at z = -depth, bounded by the hull's own section there.

    The outline is where the hull's panel edges cross the plane z = -depth (so the lid closes
    the wet hull exactly); at each outline point the lid spans the half-breadth with as many
    panels as keep them about as wide as the station spacing. (Capytaine's own
    ``generate_lid`` cuts a rectangle to the hull and covers only about 3/4 of this
    waterplane.)
    """
    z0 = -depth
    edges = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    za, zb = v[edges[:, 0], 2] - z0, v[edges[:, 1], 2] - z0
    cross = (za < 0) != (zb < 0)
    e = edges[cross]
    s = (za[cross] / (za[cross] - zb[cross]))[:, None]
    pts = v[e[:, 0]] + s * (v[e[:, 1]] - v[e[:, 0]])
    key = np.round(pts[:, 0], 5)
    xs = np.unique(key)
    half_b = np.array([pts[key == x, 1].max() for x in xs])
    # outline points come from both girth-wise and lengthwise edges, about two per station
    dx = 2.0 * float(np.mean(np.diff(xs)))
    n_c = max(2, int(np.ceil(half_b.max() / max(dx, 1e-9))))
    frac = np.linspace(0.0, 1.0, n_c + 1)
    grid = np.empty((len(xs), n_c + 1, 3))
    grid[:, :, 0] = xs[:, None]
    grid[:, :, 1] = half_b[:, None] * frac[None, :]
    grid[:, :, 2] = z0
    idx = np.arange(grid.shape[0] * grid.shape[1]).reshape(grid.shape[:2])
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1]
    d = d.ravel()
    # (i, j), (i, j+1), (i+1, j+1): normal (+y) x (+x) = -z, down as Capytaine's lids
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    verts = grid.reshape(-1, 3)
    area = 0.5 * np.linalg.norm(np.cross(verts[faces[:, 1]] - verts[faces[:, 0]],
                                         verts[faces[:, 2]] - verts[faces[:, 0]]), axis=1)
    return verts, faces[area > 1e-9]


def bem_body(mesh: HullMesh, pose: np.ndarray, cg, mass: float, *, lid: bool = True,
             omega_max: float = 2.0, g: float = G):
    """The Capytaine FloatingBody of the hull's wet part at ``pose``, rotations about the CG.

    Parameters
    ----------
    mesh : HullMesh
        Closed, port/starboard-symmetric hull mesh (hull frame).
    pose : ndarray (6,)
        Floating position (e.g. :func:`physics.hull.hydrostatics.pose_for_draft`); only z, roll
        (should be 0) and pitch are used: the BEM frame has its origin above the CG.
    cg : array_like (3,)
        Centre of gravity, hull frame [m].
    mass : float
        Ship mass [kg].
    lid : bool
        Add a lid inside the hull just below the waterplane (irregular-frequency removal).
    omega_max : float
        Highest frequency solved [rad/s] (sets the admissible lid depth).
    g : float
        Gravitational acceleration [m/s^2].
    """
    cpt = import_capytaine()
    cg = np.asarray(cg, dtype=np.float64)
    v, f = _wet_port_half(mesh, np.asarray(pose, dtype=np.float64), cg)
    half = cpt.Mesh(vertices=v, faces=f, name=f"{mesh.name}_half")
    half = half.immersed_part()
    full = cpt.ReflectionSymmetricMesh(half=half, plane="xOz", name=f"{mesh.name}_wet")
    lid_mesh = None
    if lid:
        lv, lf = _lid_half(v, f, lid_depth(v[np.unique(f)], omega_max, g))
        lid_half = cpt.Mesh(vertices=lv, faces=lf, name=f"{mesh.name}_lid_half")
        lid_mesh = cpt.ReflectionSymmetricMesh(half=lid_half, plane="xOz")
    centre = np.array([0.0, 0.0, pose[2]])
    body = cpt.FloatingBody(mesh=full, lid_mesh=lid_mesh,
                            dofs=cpt.rigid_body_dofs(rotation_center=centre),
                            center_of_mass=centre, mass=mass, name=mesh.name)
    return body


def solve_database(body, omegas: np.ndarray, headings: np.ndarray, *, rho: float, g: float,
                   water_depth: float | None = None,
                   progress: Callable[[int, int, float], None] | None = None):
    """Solve all radiation and diffraction problems; return Capytaine's dataset.

    Parameters
    ----------
    body : capytaine.FloatingBody
        From :func:`bem_body`.
    omegas : ndarray
        Wave frequencies [rad/s] (0 and inf are added for the radiation problems).
    headings : ndarray
        Wave headings [rad] (pi = head seas).
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    water_depth : float or None
        Water depth [m] (None: deep water).
    progress : callable, optional
        ``progress(done, total, elapsed_s)`` after each frequency.
    """
    cpt = import_capytaine()
    logging.getLogger("capytaine").setLevel(logging.WARNING)
    solver = cpt.BEMSolver()
    depth = np.inf if water_depth is None else float(water_depth)
    results = []
    groups = [[cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, rho=rho, g=g,
                                    water_depth=depth) for d in body.dofs]
              for w in (0.0, np.inf)]
    for w in omegas:
        group = [cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, rho=rho, g=g,
                                      water_depth=depth) for d in body.dofs]
        group += [cpt.DiffractionProblem(body=body, omega=w, wave_direction=b, rho=rho, g=g,
                                         water_depth=depth) for b in headings]
        groups.append(group)
    t0 = time.perf_counter()
    for i, group in enumerate(groups):
        # the problems of one frequency share one influence matrix (cached by the engine)
        results += solver.solve_all(group, progress_bar=False, _check_wavelength=False)
        if progress is not None:
            progress(i + 1, len(groups), time.perf_counter() - t0)
    return cpt.assemble_dataset(results, hydrostatics=False)
