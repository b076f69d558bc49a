"""Hydrostatics of a hull mesh at any heave, heel and trim, from the shared panel kernels.

Buoyancy force and moment come from :func:`physics.hull.panel_kernels.integrate_pressure` with
``p = -rho g z`` over the panels clipped at z = 0 (the same code the non-linear Froude-Krylov
force uses). The height of the centre of buoyancy and the waterplane's area moments follow from
the same integration points and weights by the divergence theorem
(:func:`~physics.hull.panel_kernels.volume_moments`,
:func:`~physics.hull.panel_kernels.waterplane_moments`), exact for the panel geometry.

Metacentric radii use the inclined waterplane: ``BM_T = I_T / V`` with ``I_T`` the second moment
about the axis through the centre of flotation parallel to the earth x axis (``I_L`` likewise
about the y axis); ``GM = z_B + BM - z_G`` with heights measured normal to the waterplane
(earth z). Upright these are the usual initial metacentric heights.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from physics.constants import RHO_SEAWATER, G
from physics.hull import panel_kernels as pk
from physics.hull.mesh import HullMesh
from physics.hull.panels import PanelIntegrator, pose_array

__all__ = ["Hydrostatics", "hydrostatics", "pose_for_draft"]


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic properties of a hull at one pose (earth frame unless named ``_hull``).

    Attributes
    ----------
    volume : float
        Displaced volume [m^3].
    centre_of_buoyancy : ndarray (3,)
        Centre of buoyancy, earth frame [m].
    centre_of_buoyancy_hull : ndarray (3,)
        Centre of buoyancy in the hull frame (x from midships, z above keel) [m].
    waterplane_area : float
        Area of the waterplane [m^2].
    centre_of_flotation : ndarray (2,)
        Centroid (x, y) of the waterplane, earth frame [m].
    i_t, i_l : float
        Second moments of the waterplane about its centroid, about axes parallel to earth x and
        y [m^4].
    bm_t, bm_l : float
        Transverse and longitudinal metacentric radii [m].
    gm_t, gm_l : float
        Transverse and longitudinal metacentric heights [m].
    force : ndarray (3,)
        Hydrostatic force, earth frame [N].
    moment : ndarray (3,)
        Hydrostatic moment about the CG, earth frame [N m].
    """

    volume: float
    centre_of_buoyancy: np.ndarray
    centre_of_buoyancy_hull: np.ndarray
    waterplane_area: float
    centre_of_flotation: np.ndarray
    i_t: float
    i_l: float
    bm_t: float
    bm_l: float
    gm_t: float
    gm_l: float
    force: np.ndarray
    moment: np.ndarray

    @property
    def kb(self) -> float:
        """Height of the centre of buoyancy above the keel (hull frame z) [m]."""
        return float(self.centre_of_buoyancy_hull[2])


def pose_for_draft(cg, draft: float, heel: float = 0.0, trim: float = 0.0) -> np.ndarray:
    """Pose whose midship keel point (hull-frame origin) lies ``draft`` [m] below the water.

    Parameters
    ----------
    cg : array_like (3,)
        Centre of gravity, hull frame [m].
    draft : float
        Depth of the midship keel point below the calm-water plane [m].
    heel, trim : float
        Roll and pitch angles [rad] (positive pitch: bow down).
    """
    r = np.empty((3, 3))
    pk.rotation_matrix(heel, trim, 0.0, r)
    cg = np.asarray(cg, dtype=np.float64)
    return pose_array(z=-draft + float(r[2] @ cg), roll=heel, pitch=trim)


def hydrostatics(mesh: HullMesh | PanelIntegrator, cg, pose, *, rho: float = RHO_SEAWATER,
                 g: float = G) -> Hydrostatics:
    """Hydrostatics of the hull at ``pose`` in calm water.

    Parameters
    ----------
    mesh : HullMesh or PanelIntegrator
        The closed hull (or an integrator built on it with the same ``cg``, to reuse buffers).
    cg : array_like (3,)
        Centre of gravity, hull frame [m].
    pose : array_like (6,)
        ``x, y, z`` of the CG [m] and ``roll, pitch, yaw`` [rad] (see
        :func:`~physics.hull.panels.pose_array`, :func:`pose_for_draft`).
    rho : float
        Water density [kg/m^3].
    g : float
        Gravitational acceleration [m/s^2].

    Raises
    ------
    ValueError
        If the hull is not in the water at that pose (no wet panel).
    """
    integ = mesh if isinstance(mesh, PanelIntegrator) else PanelIntegrator(mesh, cg)
    pose = np.asarray(pose, dtype=np.float64)
    if integ.clip(pose) == 0:
        raise ValueError(f"the hull is out of the water at pose z = {pose[2]:.4g} m "
                         f"(CG height above the calm-water plane); lower it")
    force, moment = integ.integrate(rho=rho, g=g)
    vm = integ.volume_moments()
    volume = force[2] / (rho * g)
    # horizontal position of B from the moment about the CG: M = (B - G) x (0, 0, rho g V)
    bx = pose[0] - moment[1] / force[2]
    by = pose[1] + moment[0] / force[2]
    bz = vm[3] / vm[0]
    b_earth = np.array([bx, by, bz])
    r = np.empty((3, 3))
    pk.rotation_matrix(pose[3], pose[4], pose[5], r)
    b_hull = r.T @ (b_earth - pose[:3]) + integ.cg
    wm = integ.waterplane_moments()
    area = wm[0]
    xf, yf = wm[1] / area, wm[2] / area
    i_l = wm[3] - area * xf**2
    i_t = wm[4] - area * yf**2
    zg = pose[2]
    bm_t, bm_l = i_t / volume, i_l / volume
    return Hydrostatics(
        volume=float(volume), centre_of_buoyancy=b_earth, centre_of_buoyancy_hull=b_hull,
        waterplane_area=float(area), centre_of_flotation=np.array([xf, yf]),
        i_t=float(i_t), i_l=float(i_l), bm_t=float(bm_t), bm_l=float(bm_l),
        gm_t=float(bz + bm_t - zg), gm_l=float(bz + bm_l - zg), force=force, moment=moment,
    )
