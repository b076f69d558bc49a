"""Python wrapper of the panel kernels: a hull's wetted surface and pressure integration at a pose.

:class:`PanelIntegrator` holds a mesh's body-frame vertices and preallocated work arrays, and
calls the kernels of :mod:`physics.hull.panel_kernels` (the same ones the coupled step calls):
``clip`` a pose against a free surface, then ``integrate`` a pressure at the wet points.
"""

from __future__ import annotations

import numpy as np

from physics.constants import RHO_SEAWATER, G
from physics.hull import panel_kernels as pk
from physics.hull.mesh import HullMesh

__all__ = ["PanelIntegrator", "pose_array", "hull_arrays"]


def hull_arrays(mesh: HullMesh, cg) -> dict:
    """The flat arrays the coupled step's panel kernels read, with their work arrays.

    Returns a dict: ``vertices_body`` (n_vertices, 3) float64 [m] (body frame, origin at the
    CG ``cg`` [m], hull frame), ``faces`` (n_faces, 3) int64, and preallocated work arrays
    ``vertices_earth`` (n_vertices, 3), ``eta_vertices`` (n_vertices,), ``points`` and
    ``weights`` (6 n_faces, 3), ``pressure`` (6 n_faces,).
    """
    vb = mesh.body_vertices(cg)
    n = pk.max_points(mesh.n_faces)
    return {
        "vertices_body": vb,
        "faces": np.ascontiguousarray(mesh.faces, dtype=np.int64),
        "vertices_earth": np.empty_like(vb),
        "eta_vertices": np.zeros(len(vb)),
        "points": np.empty((n, 3)),
        "weights": np.empty((n, 3)),
        "pressure": np.empty(n),
    }


def pose_array(z: float = 0.0, roll: float = 0.0, pitch: float = 0.0, *, x: float = 0.0,
               y: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """The pose vector ``[x, y, z, roll, pitch, yaw]`` ([m] and [rad]) the kernels read."""
    return np.array([x, y, z, roll, pitch, yaw], dtype=np.float64)


class PanelIntegrator:
    """Wetted surface of one hull at a pose, with reusable work arrays.

    Parameters
    ----------
    mesh : HullMesh
        The closed hull mesh (hull frame).
    cg : array_like (3,)
        Centre of gravity in the hull frame [m]; origin of the body frame.
    """

    def __init__(self, mesh: HullMesh, cg):
        self.mesh = mesh
        self.cg = np.asarray(cg, dtype=np.float64).reshape(3)
        self.vertices_body = mesh.body_vertices(self.cg)
        self.faces = np.ascontiguousarray(mesh.faces, dtype=np.int64)
        n = pk.max_points(mesh.n_faces)
        self.vertices_earth = np.empty_like(self.vertices_body)
        self.points = np.empty((n, 3))
        self.weights = np.empty((n, 3))
        self.eta_points = np.empty(n)
        self.pressure = np.empty(n)
        self.n_points = 0
        self.pose = pose_array()
        self._zero_eta = np.zeros(len(self.vertices_body))

    def clip(self, pose, eta_vertices=None) -> int:
        """Clip the hull at ``pose`` (see :func:`pose_array`) below the free surface.

        Parameters
        ----------
        pose : array_like (6,)
            ``x, y, z`` of the CG [m], earth frame, and ``roll, pitch, yaw`` [rad].
        eta_vertices : ndarray (n_vertices,), optional
            Free-surface elevation above each vertex [m] (default calm water, 0); use
            :meth:`earth_vertices` to evaluate a wave at the vertices.

        Returns
        -------
        int
            Number of wet integration points.
        """
        self.pose = np.ascontiguousarray(pose, dtype=np.float64).reshape(6)
        pk.transform_vertices(self.vertices_body, self.pose, self.vertices_earth)
        eta = self._zero_eta if eta_vertices is None else np.ascontiguousarray(
            eta_vertices, dtype=np.float64)
        self.n_points = pk.clip_panels(self.vertices_earth, self.faces, eta, self.points,
                                       self.weights, self.eta_points)
        return self.n_points

    def earth_vertices(self, pose) -> np.ndarray:
        """Earth-frame vertex positions at ``pose`` [m] (a new array)."""
        out = np.empty_like(self.vertices_body)
        pk.transform_vertices(self.vertices_body, np.asarray(pose, dtype=np.float64), out)
        return out

    @property
    def wet_points(self) -> np.ndarray:
        """The current wet integration points, earth frame [m] (a view)."""
        return self.points[: self.n_points]

    def integrate(self, pressure=None, *, rho: float = RHO_SEAWATER, g: float = G):
        """Force [N] and moment about the CG [N m], earth frame, of a pressure on the wet part.

        Parameters
        ----------
        pressure : ndarray (n_points,), optional
            Pressure at :attr:`wet_points` [Pa]; default the still-water ``-rho g z``.
        rho : float
            Water density [kg/m^3] (for the default pressure).
        g : float
            Gravitational acceleration [m/s^2] (for the default pressure).
        """
        n = self.n_points
        if pressure is None:
            pk.hydrostatic_pressure(self.points, n, rho, g, self.pressure)
            p = self.pressure
        else:
            p = np.ascontiguousarray(pressure, dtype=np.float64)
            if p.shape[0] < n:
                raise ValueError(f"pressure has {p.shape[0]} values; {n} wet points need one each")
        force = np.empty(3)
        moment = np.empty(3)
        pk.integrate_pressure(self.points, self.weights, p, n, self.pose[:3], force, moment)
        return force, moment

    def volume_moments(self) -> np.ndarray:
        """``[V, V x_B, V y_B, V z_B]`` of the part below z = 0 [m^3, m^4] (calm water)."""
        out = np.empty(4)
        pk.volume_moments(self.points, self.weights, self.n_points, out)
        return out

    def waterplane_moments(self) -> np.ndarray:
        """``[A, int x, int y, int x^2, int y^2, int x y]`` of the waterplane z = 0 (calm)."""
        out = np.empty(6)
        pk.waterplane_moments(self.points, self.weights, self.n_points, out)
        return out
