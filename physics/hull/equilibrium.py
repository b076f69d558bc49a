"""Free-floating equilibrium (draft, trim, heel) from mass and CG, and the GZ curve.

Both solve ``F_z = m g`` and zero hydrostatic moment about the CG with the shared panel
integration (:mod:`physics.hull.hydrostatics`), by Newton iteration whose Jacobian is the
hydrostatic stiffness (``rho g`` times waterplane area, its first moments and the metacentric
terms), computed at every iterate from the same panels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from physics.constants import RHO_SEAWATER, G
from physics.hull.hydrostatics import Hydrostatics, hydrostatics, pose_for_draft
from physics.hull.mesh import HullMesh, mesh_volume
from physics.hull.panels import PanelIntegrator

__all__ = ["Equilibrium", "equilibrium", "gz_curve", "GZCurve", "check_loading"]


@dataclass(frozen=True)
class Equilibrium:
    """A floating position.

    Attributes
    ----------
    pose : ndarray (6,)
        ``x, y, z`` of the CG [m] (z: height above the calm-water plane) and roll, pitch, yaw
        [rad].
    draft : float
        Depth of the midship keel point (hull-frame origin) below the water [m].
    trim : float
        Pitch angle [rad] (positive: bow down).
    heel : float
        Roll angle [rad].
    hydrostatics : Hydrostatics
        The hydrostatics at that pose.
    iterations : int
        Newton iterations used [-].
    """

    pose: np.ndarray
    draft: float
    trim: float
    heel: float
    hydrostatics: Hydrostatics
    iterations: int

    @property
    def trim_deg(self) -> float:
        """Trim angle [deg] (positive: bow down)."""
        return math.degrees(self.trim)


def check_loading(mesh: HullMesh, mass: float, rho: float = RHO_SEAWATER) -> None:
    """Refuse a mass the closed hull cannot float (above its fully submerged displacement).

    Parameters
    ----------
    mesh : HullMesh
        The closed hull.
    mass : float
        Ship mass [kg].
    rho : float
        Water density [kg/m^3].
    """
    v_total = mesh_volume(mesh.vertices, mesh.faces)
    if not (np.isfinite(mass) and mass > 0):
        raise ValueError(f"mass = {mass!r} kg must be a finite number > 0")
    if mass >= rho * v_total:
        raise ValueError(
            f"impossible loading: mass = {mass / 1000:.6g} t is not below the fully submerged "
            f"displacement of hull '{mesh.name}' ({rho * v_total / 1000:.6g} t = {v_total:.6g} "
            f"m^3 x {rho:g} kg/m^3): the ship would sink; reduce 'mass.mass_t' below "
            f"{rho * v_total / 1000:.6g} t or enlarge the hull"
        )


def _draft_of(pose, cg) -> float:
    from physics.hull import panel_kernels as pk

    r = np.empty((3, 3))
    pk.rotation_matrix(pose[3], pose[4], pose[5], r)
    return float(-(pose[2] - r[2] @ np.asarray(cg)))


def equilibrium(mesh: HullMesh, mass: float, cg, *, heel: float | None = 0.0,
                rho: float = RHO_SEAWATER, g: float = G, tol_force: float = 1e-9,
                tol_angle: float = 1e-9, max_iter: int = 50,
                integrator: PanelIntegrator | None = None,
                start: np.ndarray | None = None) -> Equilibrium:
    """Heave and trim (and heel, if ``heel`` is None) of the freely floating hull.

    Parameters
    ----------
    mesh : HullMesh
        The closed hull mesh.
    mass : float
        Ship mass [kg].
    cg : array_like (3,)
        Centre of gravity, hull frame [m].
    heel : float or None
        Fixed roll angle [rad]; None solves for it too (roll moment zero).
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    tol_force : float
        Convergence tolerance on the force and moment residuals relative to ``m g`` and
        ``m g Lpp`` [-].
    tol_angle : float
        Convergence tolerance on the angle update [rad] (heave update: this times Lpp [m]).
    max_iter : int
        Newton iteration limit [-].
    integrator, start
        Reuse a :class:`PanelIntegrator` on ``mesh`` with this ``cg``; start pose [6].

    Raises
    ------
    ValueError
        For impossible loading (see :func:`check_loading`) or no convergence.
    """
    check_loading(mesh, mass, rho)
    cg = np.asarray(cg, dtype=np.float64)
    integ = integrator or PanelIntegrator(mesh, cg)
    length = float(mesh.extents()[0])
    weight = mass * g
    free_roll = heel is None
    pose = (np.array(start, dtype=np.float64) if start is not None
            else _initial_pose(integ, mass, cg, 0.0 if free_roll else heel, rho, g))
    if not free_roll:
        pose[3] = heel
    hs = None
    it = 0
    while it < max_iter:
        it += 1
        hs = hydrostatics(integ, cg, pose, rho=rho, g=g) if integ.clip(pose) else None
        if hs is None:  # out of the water: drop it in
            pose[2] -= 0.1 * length
            continue
        res = np.array([hs.force[2] - weight, hs.moment[1], hs.moment[0]])
        rg = rho * g
        # stiffness: d(Fz)/dz, d(Fz)/dpitch, d(My)/dz, d(My)/dpitch, d(Mx)/droll (earth frame)
        a = hs.waterplane_area
        xf = hs.centre_of_flotation[0] - pose[0]
        yf = hs.centre_of_flotation[1] - pose[1]
        jac = np.array([
            [-rg * a, rg * a * xf, -rg * a * yf],
            [rg * a * xf, -weight * hs.gm_l, 0.0],
            [-rg * a * yf, 0.0, -weight * hs.gm_t],
        ])
        n = 3 if free_roll else 2
        step = np.linalg.solve(jac[:n, :n], -res[:n])
        # limit the step to keep Newton inside the region where the stiffness is meaningful
        step[0] = np.clip(step[0], -0.05 * length, 0.05 * length)
        step[1:] = np.clip(step[1:], -0.1, 0.1)
        pose[2] += step[0]
        pose[4] += step[1]
        if free_roll:
            pose[3] += step[2]
        if (abs(res[0]) < tol_force * weight and np.all(np.abs(res[1:n]) < tol_force * weight
                                                        * length)
                and abs(step[0]) < tol_angle * length and np.all(np.abs(step[1:]) < tol_angle)):
            break
    if it >= max_iter and hs is not None and not _converged(hs, weight, length, tol_force, n):
        raise ValueError(f"equilibrium of '{mesh.name}' did not converge in {max_iter} iterations "
                         f"(mass {mass / 1000:.6g} t, CG {cg.tolist()} m): check the CG height "
                         f"(an unstable upright hull needs heel=None)")
    hs = hydrostatics(integ, cg, pose, rho=rho, g=g)
    return Equilibrium(pose=pose.copy(), draft=_draft_of(pose, cg), trim=float(pose[4]),
                       heel=float(pose[3]), hydrostatics=hs, iterations=it)


def _converged(hs, weight, length, tol, n) -> bool:
    res = np.array([hs.force[2] - weight, hs.moment[1], hs.moment[0]])
    return bool(abs(res[0]) < 10 * tol * weight and np.all(np.abs(res[1:n]) < 10 * tol * weight
                                                          * length))


def _initial_pose(integ: PanelIntegrator, mass, cg, heel, rho, g) -> np.ndarray:
    """Upright pose with the right displaced volume, by bisection on the draft."""
    target = mass / rho
    zmin = float(integ.mesh.vertices[:, 2].min())
    zmax = float(integ.mesh.vertices[:, 2].max())
    lo, hi = 0.0, zmax - zmin
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        pose = pose_for_draft(cg, mid - zmin, heel, 0.0)
        vol = integ.volume_moments()[0] if integ.clip(pose) else 0.0
        lo, hi = (mid, hi) if vol < target else (lo, mid)
    return pose_for_draft(cg, 0.5 * (lo + hi) - zmin, heel, 0.0)


@dataclass(frozen=True)
class GZCurve:
    """Righting levers at constant displacement with free trim.

    Attributes
    ----------
    heel : ndarray
        Heel angles [rad].
    gz : ndarray
        Righting lever GZ = -M_x / (m g) [m] (positive: righting).
    draft, trim : ndarray
        Midship keel depth [m] and trim [rad] at each heel.
    gm : float
        Upright transverse metacentric height [m] (the slope of GZ at zero heel).
    """

    heel: np.ndarray
    gz: np.ndarray
    draft: np.ndarray
    trim: np.ndarray
    gm: float

    @property
    def heel_deg(self) -> np.ndarray:
        """Heel angles [deg]."""
        return np.degrees(self.heel)


def gz_curve(mesh: HullMesh, mass: float, cg, heel_deg=None, *, rho: float = RHO_SEAWATER,
             g: float = G) -> GZCurve:
    """GZ curve: at each heel, heave and trim in equilibrium, the righting lever.

    Parameters
    ----------
    mesh : HullMesh
        The closed hull (closed by the deck, so that deck immersion counts).
    mass : float
        Ship mass [kg].
    cg : array_like (3,)
        Centre of gravity, hull frame [m] (tcg should be 0 for a symmetric curve).
    heel_deg : array_like, optional
        Heel angles [deg]; default 0..80 every 2 deg.
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    """
    angles = np.radians(np.arange(0.0, 80.1, 2.0) if heel_deg is None
                        else np.asarray(heel_deg, dtype=np.float64))
    integ = PanelIntegrator(mesh, cg)
    upright = equilibrium(mesh, mass, cg, heel=0.0, rho=rho, g=g, integrator=integ)
    gz, drafts, trims = [], [], []
    pose = upright.pose.copy()
    for phi in angles:
        start = pose.copy()
        start[3] = phi
        eq = equilibrium(mesh, mass, cg, heel=float(phi), rho=rho, g=g, integrator=integ,
                         start=start, tol_force=1e-8, tol_angle=1e-8)
        pose = eq.pose.copy()
        gz.append(-eq.hydrostatics.moment[0] / (mass * g))
        drafts.append(eq.draft)
        trims.append(eq.trim)
    return GZCurve(heel=angles, gz=np.array(gz), draft=np.array(drafts), trim=np.array(trims),
                   gm=upright.hydrostatics.gm_t)

