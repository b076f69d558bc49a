"""Quasi-static stability on a wave: the restoring-arm change that drives parametric roll.

The ship is balanced in heave and trim on a long-crested regular wave (frozen in time, running
along x), with the pressure ``p = rho g (eta(x) - z)`` below the surface (hydrostatic to the
local elevation: the Froude-Krylov pressure without the Smith effect), integrated by the shared
panel kernels. The metacentric height on the wave follows from the righting moment at a small
heel, ``GM = -M_x / (m g sin(phi))``. Wave crest amidships against trough amidships at a
wavelength near Lpp gives the GM variation that the form (bow flare, wide transom) makes large.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from physics.constants import RHO_SEAWATER, G
from physics.hull.equilibrium import equilibrium
from physics.hull.mesh import HullMesh
from physics.hull.panels import PanelIntegrator

__all__ = ["WaveBalance", "balance_on_wave", "gm_on_wave", "gm_at_pose"]


@dataclass(frozen=True)
class WaveBalance:
    """Heave/trim balance on a frozen wave.

    Attributes
    ----------
    pose : ndarray (6,)
        Pose of the CG [m, rad].
    gm : float
        Metacentric height on the wave [m] (from the righting moment at ``heel``).
    heel : float
        Heel used for GM [rad].
    """

    pose: np.ndarray
    gm: float
    heel: float


def _loads(integ: PanelIntegrator, pose, k, amp, x_crest, rho, g, smith: bool = False):
    """Force and moment of the wave pressure at pose.

    ``smith`` False: hydrostatic to the local elevation, ``p = rho g (eta - z)``; True: the
    seakeeping model's Froude-Krylov pressure, ``p = rho g (eta exp(k (z - eta)) - z)`` (the
    linear dynamic pressure with Wheeler stretching, :mod:`physics.seakeeping
    .froude_krylov_kernels`).
    """
    ve = integ.earth_vertices(pose)
    eta_v = amp * np.cos(k * (ve[:, 0] - x_crest))
    n = integ.clip(pose, eta_v)
    pts = integ.points[:n]
    eta = amp * np.cos(k * (pts[:, 0] - x_crest))
    decay = np.exp(k * (pts[:, 2] - eta)) if smith else 1.0
    p = rho * g * (eta * decay - pts[:, 2])
    return integ.integrate(p)


def balance_on_wave(mesh: HullMesh, mass: float, cg, *, wavelength: float, height: float,
                    crest_x: float = 0.0, heel: float = math.radians(1.0),
                    rho: float = RHO_SEAWATER, g: float = G, max_iter: int = 40) -> WaveBalance:
    """Balance the hull in heave and trim on a regular wave and measure its GM there.

    Parameters
    ----------
    mesh : HullMesh
        Closed hull mesh.
    mass : float
        Ship mass [kg].
    cg : array_like (3,)
        Centre of gravity, hull frame [m].
    wavelength, height : float
        Wave length [m] and crest-to-trough height [m] (cosine profile).
    crest_x : float
        Earth x of a crest relative to the CG [m] (0: crest at the CG, lambda/2: trough).
    heel : float
        Small heel at which GM is measured [rad].
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    max_iter : int
        Iteration limit of the heave/trim balance [-].
    """
    if not (wavelength > 0 and height >= 0):
        raise ValueError(f"wavelength = {wavelength!r} m must be > 0 and height = {height!r} m "
                         ">= 0")
    still = equilibrium(mesh, mass, cg, rho=rho, g=g)
    integ = PanelIntegrator(mesh, cg)
    k, amp = 2 * math.pi / wavelength, height / 2
    weight = mass * g
    length = float(mesh.extents()[0])
    pose = still.pose.copy()
    pose[3] = heel
    hs = still.hydrostatics
    for _ in range(max_iter):
        f, m = _loads(integ, pose, k, amp, crest_x, rho, g)
        res = np.array([f[2] - weight, m[1]])
        if abs(res[0]) < 1e-9 * weight and abs(res[1]) < 1e-9 * weight * length:
            break
        # still-water stiffness as the Newton matrix (a chord method: converges linearly)
        jac = np.array([[-rho * g * hs.waterplane_area, 0.0], [0.0, -weight * hs.gm_l]])
        step = np.linalg.solve(jac, -res)
        pose[2] += step[0]
        pose[4] += step[1]
    else:
        raise ValueError(f"no balance on the wave (lambda {wavelength} m, H {height} m)")
    gm = -m[0] / (weight * math.sin(heel))
    return WaveBalance(pose=pose, gm=float(gm), heel=float(heel))


def gm_on_wave(mesh: HullMesh, mass: float, cg, *, wavelength: float, height: float,
               rho: float = RHO_SEAWATER, g: float = G) -> tuple[float, float]:
    """GM with a crest amidships and with a trough amidships [m] (hull frame x = 0)."""
    cg = np.asarray(cg, dtype=np.float64)
    crest = balance_on_wave(mesh, mass, cg, wavelength=wavelength, height=height,
                            crest_x=-cg[0], rho=rho, g=g)
    trough = balance_on_wave(mesh, mass, cg, wavelength=wavelength, height=height,
                             crest_x=-cg[0] + wavelength / 2, rho=rho, g=g)
    return crest.gm, trough.gm


def gm_at_pose(integ: PanelIntegrator, mass: float, pose, *, wavelength: float,
               height: float, crest_x: float, heel: float = math.radians(1.0),
               rho: float = RHO_SEAWATER, g: float = G) -> float:
    """GM [m] from the righting moment at ``pose`` on a regular wave, unbalanced.

    Unlike :func:`balance_on_wave` the hull is not balanced on the wave: its heave and pitch
    are those of ``pose`` (6,) (e.g. the ones a seakeeping run goes through), and GM is the
    central difference of the roll moment at +-``heel`` about ``pose``'s heel of 0,
    ``GM = -(M_x(+heel) - M_x(-heel)) / (2 m g sin(heel))``. ``crest_x`` [m] is the earth x of
    a crest (the elevation is ``height/2 cos(k (x - crest_x))``); ``integ`` a
    :class:`PanelIntegrator` of the hull about its CG. The pressure is the seakeeping model's
    Froude-Krylov pressure (the dynamic part decaying with depth, Wheeler-stretched), not the
    hydrostatic-to-the-local-elevation pressure of :func:`balance_on_wave`.
    """
    k, amp = 2 * math.pi / wavelength, height / 2
    moments = []
    for sign in (1.0, -1.0):
        p = np.array(pose, dtype=np.float64).copy()
        p[3] = sign * heel
        _, m = _loads(integ, p, k, amp, crest_x, rho, g, smith=True)
        moments.append(m[0])
    return float(-(moments[0] - moments[1]) / (2.0 * mass * g * math.sin(heel)))

