"""The reference ship's seakeeping model, built from its configs and hydrodynamic database.

:func:`build_ship_motions` meshes the hull, finds its calm-water equilibrium, reads the
hydrodynamic database (committed with the package or cached), turns it into the time-domain
coefficients and assembles the kernel arrays. The natural frequencies it reports are those of
the coupled linear system (:func:`natural_frequencies`), with the restoring matrix from the
panel integration (:func:`hydrostatic_stiffness`) and the added mass at those frequencies.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from physics.config.hull import ShipConfig
from physics.config.seakeeping import SeakeepingConfig
from physics.constants import G
from physics.seakeeping.model import HydroCoefficients, build_model
from physics.seakeeping.simulation import ShipMotions

__all__ = ["ShipParticulars", "build_ship_motions", "default_prop_position",
           "hydro_coefficients", "natural_frequencies", "uncoupled_natural_frequency",
           "hydrostatic_stiffness", "state_space_matrices"]


@dataclass(frozen=True)
class ShipParticulars:
    """Hydrostatic and inertial particulars of the built model (SI units)."""

    mass: float
    volume: float
    gm: float
    gm_l: float
    c33: float
    c44: float
    c55: float
    stiffness: np.ndarray
    inertia: np.ndarray
    added_mass_inf: np.ndarray
    a33: float
    a44: float
    a55: float
    omega_heave: float
    omega_roll: float
    omega_pitch: float
    draft: float
    trim: float
    mode_shapes: dict
    uncoupled_frequencies: dict

    @property
    def roll_period(self) -> float:
        """Natural roll period with A44 at that frequency [s]."""
        return 2.0 * math.pi / self.omega_roll


def hydrostatic_stiffness(mesh, cg, pose, mass: float, *, rho: float, g: float) -> np.ndarray:
    """Linear restoring matrix C (6, 6) about a pose [N/m, N, N m/rad].

    Central differences of the panel integration (the one the non-linear Froude-Krylov force
    uses): C_ij = -dF_i / dx_j for heave, roll and pitch (x_j = z, roll, pitch); earth axes, moments
    about the CG. Surge, sway and yaw have no restoring.
    """
    from physics.hull.panels import PanelIntegrator

    integ = PanelIntegrator(mesh, cg)

    def load(p):
        integ.clip(p)
        f, m = integ.integrate(rho=rho, g=g)
        out = np.concatenate([f, m])
        out[2] -= mass * g
        return out

    c = np.zeros((6, 6))
    for j, h in ((2, 1e-3), (3, 1e-4), (4, 1e-4)):
        d = np.zeros(6)
        d[j] = h
        c[:, j] = -(load(pose + d) - load(pose - d)) / (2.0 * h)
    return c


def uncoupled_natural_frequency(omega: np.ndarray, added_mass: np.ndarray,
                                added_mass_inf: float, inertia: float, stiffness: float) -> float:
    """Natural frequency [rad/s] of one DOF alone: omega = sqrt(C / (I + A(omega))).

    "From hydrostatics and added mass at the natural frequency": solved by damped fixed-point
    iteration from the infinite-frequency estimate, A interpolated linearly on the database's
    ``omega`` [rad/s] (held beyond it). Units: ``added_mass``, ``inertia`` [kg or kg m^2],
    ``stiffness`` [N/m or N m/rad].
    """
    w = math.sqrt(stiffness / (inertia + added_mass_inf))
    for _ in range(200):
        w_new = math.sqrt(stiffness / (inertia + float(np.interp(w, omega, added_mass))))
        if abs(w_new - w) < 1e-13:
            return w_new
        w = 0.5 * (w + w_new)
    raise ValueError(f"the natural frequency did not converge (last {w_new!r} rad/s): check "
                     "C / (I + A(omega)) of this DOF")


def natural_frequencies(db, mass_matrix: np.ndarray, stiffness: np.ndarray,
                        modes=(2, 3, 4), *, shapes: bool = False) -> dict:
    """Undamped natural frequencies [rad/s] of the coupled 6-DoF linear system.

    For each mode, the eigenproblem C v = omega^2 (M + A(omega)) v is solved at the frequency
    found by fixed-point iteration, and the eigenvalue whose eigenvector is dominated by the
    mode is kept: heave couples with pitch, roll with sway and yaw (A24, A46), which shortens
    the roll period against the uncoupled estimate sqrt((I44 + A44) / C44). With ``shapes``
    the values are (omega, mode shape (6,) normalised to 1 in the mode's own DOF).
    """
    w_tab = db.omega.values
    a_tab = db.added_mass.values
    out = {}
    for mode in modes:
        omega = math.sqrt(stiffness[mode, mode] / (mass_matrix[mode, mode]
                                                   + a_tab[0, mode, mode]))
        for _ in range(200):
            a = np.empty((6, 6))
            for i in range(6):
                for j in range(6):
                    a[i, j] = np.interp(omega, w_tab, a_tab[:, i, j])
            ev, vec = np.linalg.eig(np.linalg.solve(mass_matrix + a, stiffness))
            weight = np.where(ev.real > 1e-9, np.abs(vec[mode]) / np.linalg.norm(vec, axis=0),
                              -1.0)
            pick = int(np.argmax(weight))
            new = math.sqrt(ev[pick].real)
            if abs(new - omega) < 1e-12:
                break
            omega = 0.5 * (omega + new)
        shape = vec[:, pick].real / vec[mode, pick].real
        out[mode] = (new, shape) if shapes else new
    return out


def state_space_matrices(ss):
    """Turn the modal fits (poles s, residues r per pair) into (A, B, C) blocks per pair.

    A real pole is one state, dx = s x + u, contributing r x; a complex pair is two states,
    z = x1 + i x2 with dz = s z + u, contributing 2 Re(r z) = 2 (r_re x1 - r_im x2).
    """
    n_p = len(ss.pairs)
    n_max = int(max(ss.order))
    a_all = np.zeros((n_p, n_max, n_max))
    b_all = np.zeros((n_p, n_max))
    c_all = np.zeros((n_p, n_max))
    order = np.zeros(n_p, np.int64)
    for row in ss.modes:
        c = int(row[0])
        s_re, s_im, r_re, r_im = row[1], row[2], row[3], row[4]
        k = order[c]
        if abs(s_im) < 1e-14:
            a_all[c, k, k] = s_re
            b_all[c, k] = 1.0
            c_all[c, k] = r_re
            order[c] += 1
        else:
            a_all[c, k:k + 2, k:k + 2] = [[s_re, -s_im], [s_im, s_re]]
            b_all[c, k] = 1.0
            c_all[c, k] = 2.0 * r_re
            c_all[c, k + 1] = -2.0 * r_im
            order[c] += 2
    return a_all, b_all, c_all, order, np.ascontiguousarray(ss.pairs, dtype=np.int64)


def hydro_coefficients(db, *, dt: float, added_mass_roll: float, state_space: bool = False,
                       t_max: float = 120.0, tol: float = 0.01) -> HydroCoefficients:
    """The time-domain coefficients of a database (:func:`physics.hydro.database.load_database`).

    Parameters
    ----------
    db : xarray.Dataset
        The hydrodynamic database.
    dt : float
        Integrator step [s]; the retardation functions are sampled at it.
    added_mass_roll : float
        A44 at the natural roll frequency [kg m^2].
    state_space : bool
        Also fit the state-space radiation models.
    t_max : float
        Longest retardation time considered [s] (``ship.hydro.retardation_t_max``).
    tol : float
        Truncation tolerance of K relative to each pair's peak |K| [-]
        (``ship.hydro.truncation_tol``).
    """
    from physics.hydro.timedomain import radiation_model

    rad = radiation_model(db, dt=dt, t_max=t_max, tol=tol, statespace=state_space)
    kernel = rad.retardation.kernel
    diffraction = db.diffraction_re.values + 1j * db.diffraction_im.values
    return HydroCoefficients(
        added_mass_inf=np.asarray(rad.added_mass_inf, dtype=np.float64),
        retardation=np.ascontiguousarray(kernel), retardation_dt=float(rad.dt),
        omega=np.asarray(db.omega.values, dtype=np.float64),
        headings=np.asarray(db.heading.values, dtype=np.float64),
        diffraction=np.ascontiguousarray(diffraction), added_mass_roll=float(added_mass_roll),
        ss=state_space_matrices(rad.statespace) if state_space else None)


def default_prop_position(ship: ShipConfig) -> tuple[float, float, float]:
    """Port thrust line (x, y, z) relative to the CG [m] in the reference ship's proportions.

    The hub of ``configs/propulsion/ropax_twin_screw.yaml`` scaled with the hull: x at
    -83.8037 / 180 Lpp from midships (84.5 m aft of the reference ship's CG), y at 5.4 / 28 B,
    its height above the keel 2.6 / 6.6 T (4.0 m below the waterline at T 6.6 m); for the
    reference ro-pax that hub, (-84.5, 5.4, -10.478) from its CG. Used by the
    seakeeping model alone (the thrust's moments); the coupled plant takes its propulsion
    config's hub.
    """
    h = ship.hull
    x = -83.8037 / 180.0 * h.lpp
    y = 5.4 / 28.0 * h.beam
    z = 2.6 / 6.6 * h.draft
    cg = ship.mass.cg
    return (x - cg[0], y - cg[1], z - cg[2])


def build_ship_motions(ship: ShipConfig, sk: SeakeepingConfig, *, speed: float,
                       heading: float = 0.0, prop_position=None, mesh=None,
                       db=None, free_dofs=(True,) * 6) -> tuple[ShipMotions, ShipParticulars]:
    """The ship's seakeeping model at reference speed ``speed`` [m/s] and its particulars.

    Parameters
    ----------
    ship : ShipConfig
        Hull form, mesh resolution, mass properties, hydro-database settings.
    sk : SeakeepingConfig
        Integrator, damping, resistance and autopilot settings.
    speed : float
        Reference forward speed [m/s] (radiation perturbation, autopilot gains, Ikeda damping).
    heading : float
        Course the autopilot holds [rad].
    prop_position : tuple, optional
        Port propeller hub (x, y, z) relative to the CG [m], body axes (starboard mirrors y):
        the thrust lines. Default :func:`default_prop_position` (the coupled plant passes its
        propulsion config's hub).
    mesh : HullMesh, optional
        Hull mesh (default: the ship's hull, :func:`physics.hull.forms.hull_mesh`, at its
        configured resolution).
    db : xarray.Dataset, optional
        Hydrodynamic database (default: the committed or cached one of ``ship``).
    free_dofs : sequence of 6 bool
        Degrees of freedom that move (see :func:`physics.seakeeping.model.build_model`).
    """
    from physics.hull.equilibrium import equilibrium
    from physics.hull.forms import hull_mesh
    from physics.hydro.database import load_database

    if mesh is None:
        mesh = hull_mesh(ship.hull, ship.mesh, name=ship.name)
    if prop_position is None:
        prop_position = default_prop_position(ship)
    rho, g = ship.water_density, G
    m = ship.mass
    mass = m.mass_t * 1e3
    cg = np.array(m.cg, dtype=np.float64)
    eq = equilibrium(mesh, mass, cg, rho=rho, g=g)
    hs = eq.hydrostatics
    inertia = np.diag([mass * m.kxx**2, mass * m.kyy**2, mass * m.kzz**2])
    stiffness = hydrostatic_stiffness(mesh, cg, eq.pose, mass, rho=rho, g=g)
    c33, c44, c55 = stiffness[2, 2], stiffness[3, 3], stiffness[4, 4]
    if not c44 > 0.0:
        km = m.vcg + hs.gm_t
        raise ValueError(
            f"mass.vcg = {m.vcg} m gives a metacentric height GM = {hs.gm_t:.3f} m (roll "
            f"stiffness C44 = {c44:.4g} N m/rad): the ship is unstable upright and would heel "
            f"over in calm water; allowed: GM > 0, i.e. mass.vcg below KM = {km:.3f} m for "
            "this hull and displacement")
    if not (c33 > 0.0 and c55 > 0.0):
        raise ValueError(f"hydrostatic stiffness of heave C33 = {c33:.4g} N/m and pitch C55 = "
                         f"{c55:.4g} N m/rad must be positive (a hull floating upright at its "
                         "equilibrium); check the mesh and mass.lcg")
    if db is None:                  # after the stability check: an unstable ship has none
        db = load_database(ship)
    m_rb = np.zeros((6, 6))
    m_rb[:3, :3] = mass * np.eye(3)
    m_rb[3:, 3:] = inertia
    wn = natural_frequencies(db, m_rb, stiffness, shapes=True)
    (w3, v3), (w4, v4), (w5, v5) = wn[2], wn[3], wn[4]
    a33, a44, a55 = (float(np.interp(w, db.omega.values, db.added_mass.values[:, i, i]))
                     for w, i in ((w3, 2), (w4, 3), (w5, 4)))
    hydro = hydro_coefficients(db, dt=sk.integrator.dt, added_mass_roll=a44,
                               state_space=sk.integrator.radiation == "state_space",
                               t_max=ship.hydro.retardation_t_max, tol=ship.hydro.truncation_tol)
    h = ship.hull
    cb = hs.volume / (h.lpp * h.beam * eq.draft)
    prop_pos = tuple(float(v) for v in prop_position)
    if not len(prop_pos) == 3:
        raise ValueError(f"prop_position must be (x, y, z) [m]; got {prop_position!r}")
    model = build_model(
        verts_body=mesh.body_vertices(cg), faces=mesh.faces, mass=mass, inertia=inertia,
        c44=c44, hydro=hydro, cfg=sk, lpp=h.lpp, beam=h.beam, draft=eq.draft, cb=cb,
        u_ref=speed, heading=heading, prop_position=prop_pos, cm=h.midship_coefficient,
        kg=m.vcg, rho=rho, g=g, free_dofs=free_dofs, stiffness=stiffness)
    uncoupled = {
        name: uncoupled_natural_frequency(db.omega.values, db.added_mass.values[:, i, i],
                                          float(db.added_mass_inf.values[i, i]), inertia_i,
                                          stiffness[i, i])
        for name, i, inertia_i in (("heave", 2, mass), ("roll", 3, inertia[0, 0]),
                                   ("pitch", 4, inertia[1, 1]))}
    part = ShipParticulars(
        mass=mass, volume=hs.volume, gm=hs.gm_t, gm_l=hs.gm_l, c33=c33, c44=c44, c55=c55,
        stiffness=stiffness,
        inertia=inertia, added_mass_inf=hydro.added_mass_inf, a33=a33, a44=a44, a55=a55,
        omega_heave=w3, omega_roll=w4, omega_pitch=w5, draft=eq.draft, trim=eq.trim,
        mode_shapes={"heave": v3, "roll": v4, "pitch": v5}, uncoupled_frequencies=uncoupled)
    return ShipMotions(model, hydro, eq.pose), part
