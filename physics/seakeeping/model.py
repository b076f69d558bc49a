"""Building the seakeeping kernels' arrays from configs, the hull mesh and the hydro database.

Three namedtuples of arrays feed :func:`physics.seakeeping.dynamics_kernels.step`:

- :class:`SeakeepingModel` (shared by every ship of a batch): parameter vector
  (:mod:`physics.seakeeping.layout`), hull vertices, faces and edges (with the edge-midpoint
  rule's body-frame face weights and the vertex rule's vertex weights), rigid-body inertia and
  mass matrix M_RB, the infinite-frequency added mass A_inf (the kernels assemble
  M_RB + A_inf T at the instantaneous pose and solve it at every stage; no inverse is held),
  retardation functions or state-space radiation models, resistance table;
- :class:`SeaArrays` (one per ship): wave components on the wavenumber grid, and the
  diffraction transfer functions per unit amplitude at each component's frequency and heading;
- :class:`Scratch` (one per ship): work arrays, so the kernels never allocate.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from physics.config.seakeeping import SeakeepingConfig
from physics.constants import RHO_SEAWATER, G
from physics.seakeeping import layout as L
from physics.seakeeping.froude_krylov_kernels import fk_work, midpoint_geometry, vertex_weights
from physics.waves.realisation import WaveComponents

__all__ = ["SeakeepingModel", "SeaArrays", "Scratch", "HydroCoefficients", "build_model",
           "build_sea", "build_scratch", "clarke_damping", "autopilot_gains"]

SeakeepingModel = namedtuple("SeakeepingModel", [
    "params", "verts", "faces", "edges", "edge_faces", "edge_mid", "face_w", "vert_w", "inertia",
    "m_rb", "free", "a_inf", "ret_kernel", "ret_pairs", "ss_a", "ss_b", "ss_c", "ss_order",
    "ss_pairs", "res_u", "res_r", "c_hs"])

SeaArrays = namedtuple("SeaArrays", [
    "amp", "omega", "k", "phase", "j0", "dk", "cmu", "smu", "dif_re", "dif_im"])

Scratch = namedtuple("Scratch", [
    "fk", "f3", "m3", "rot", "pose", "tau", "tmp6", "nu", "dnu", "mu", "mu_hist", "mu_hist1",
    "mu_stage", "k1", "k2", "k3", "k4", "stage", "a_pose", "m_pose", "fk_keep", "wave_ph"])


@dataclass(frozen=True)
class HydroCoefficients:
    """What the time-domain model takes from the hydrodynamic database (about the CG).

    Attributes
    ----------
    added_mass_inf : ndarray (6, 6)
        A_inf [kg, kg m, kg m^2].
    retardation : ndarray (6, 6, n_lag)
        K_ij(k dt) sampled at the integrator step [kg/s^2 ...]; zero for non-significant pairs.
    retardation_dt : float
        Sample spacing of ``retardation`` [s]; must equal the integrator step.
    omega : ndarray (n_w,)
        Frequencies of the diffraction table [rad/s].
    headings : ndarray (n_h,)
        Wave headings of the table [rad] (pi = head seas), increasing.
    diffraction : ndarray (n_w, n_h, 6) complex
        Diffraction force per unit wave amplitude, e^{+i omega t} convention, phase relative to
        the wave crest at the CG's mean position [N/m, N m/m].
    added_mass_roll : float
        A44 at the natural roll frequency [kg m^2] (for the roll damping coefficients).
    ss : tuple or None
        State-space radiation models (a, b, c, order, pairs) or None.
    """

    added_mass_inf: np.ndarray
    retardation: np.ndarray
    retardation_dt: float
    omega: np.ndarray
    headings: np.ndarray
    diffraction: np.ndarray
    added_mass_roll: float
    ss: tuple | None = None


def clarke_damping(lpp: float, beam: float, draft: float, cb: float, rho: float):
    """Clarke's (1982) linear sway and yaw damping per unit speed, (Y_v/U, N_r/U) > 0.

    Returns the magnitudes [N s/m per m/s] and [N m s per m/s] that the kernel multiplies by
    |u| and by v or r (the damping force is minus that).
    """
    tl = draft / lpp
    yv = math.pi * tl**2 * (1.0 + 0.40 * cb * beam / draft)
    nr = math.pi * tl**2 * (0.25 + 0.039 * beam / draft - 0.56 * beam / lpp)
    return yv * 0.5 * rho * lpp**2, nr * 0.5 * rho * lpp**4


def autopilot_gains(izz_total: float, n_delta: float, n_r: float, omega_n: float, zeta: float):
    """PD gains (Kp [-], Kd [s]) placing the yaw mode at omega_n [rad/s] with damping zeta."""
    if not n_delta > 0:
        raise ValueError(f"rudder yaw moment derivative N_delta = {n_delta!r} N m/rad must be > 0")
    kp = izz_total * omega_n**2 / n_delta
    kd = max(0.0, (2.0 * zeta * izz_total * omega_n - n_r) / n_delta)
    return kp, kd


def _pairs_table(kernel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(n_lag, n_pairs) kernel and (n_pairs, 2) pair list of the non-zero K_ij."""
    pairs = np.argwhere(np.any(kernel != 0.0, axis=2)).astype(np.int64).reshape(-1, 2)
    table = np.zeros((kernel.shape[2], len(pairs)))
    for c, (i, j) in enumerate(pairs):
        table[:, c] = kernel[i, j]
    return np.ascontiguousarray(table), np.ascontiguousarray(pairs)


def roll_damping_coefficients(cfg: SeakeepingConfig, *, c44: float, i44: float, lpp: float,
                              beam: float, draft: float, cb: float, cm: float, kg: float,
                              u_ref: float, rho: float, g: float) -> tuple[float, float]:
    """Viscous roll damping (B1 [N m s], B2 [N m s^2]) by the configured method.

    ``i44`` is the roll inertia including A44 at the natural roll frequency [kg m^2]; ``kg``
    the height of the CG above the keel [m] (Ikeda's OG = draft - KG).
    """
    rd = cfg.roll_damping
    if rd.method == "coefficients":
        return 2.0 * rd.linear_ratio * math.sqrt(c44 * i44), rd.quadratic * i44
    from physics.seakeeping.roll_damping import ikeda_roll_damping_lq

    fit = ikeda_roll_damping_lq(
        phi_a=np.radians(rd.amplitudes_deg), nonnegative=True, lpp=lpp, beam=beam,
        draft=draft, cb=cb, cm=cm, og=draft - kg, omega=math.sqrt(c44 / i44), speed=u_ref,
        bilge_keel_length=rd.bilge_keel_length, bilge_keel_breadth=rd.bilge_keel_breadth,
        rho=rho, g=g)
    return float(fit.b1), float(fit.b2)


def build_model(*, verts_body: np.ndarray, faces: np.ndarray, mass: float, inertia: np.ndarray,
                c44: float, hydro: HydroCoefficients, cfg: SeakeepingConfig, lpp: float,
                beam: float, draft: float, cb: float, u_ref: float, heading: float = 0.0,
                prop_position=(-80.0, 6.5, -2.5), cm: float = 0.975, kg: float | None = None,
                rho: float = RHO_SEAWATER, g: float = G, free_dofs=(True,) * 6,
                stiffness: np.ndarray | None = None) -> SeakeepingModel:
    """Assemble the model arrays.

    Parameters
    ----------
    verts_body, faces : ndarray
        Hull vertices relative to the CG [m] (body frame) and triangles.
    mass : float
        Ship mass [kg].
    inertia : ndarray (3, 3)
        Inertia tensor about the CG [kg m^2].
    c44 : float
        Roll restoring rho g V GM [N m/rad] (for the damping ratio).
    hydro : HydroCoefficients
        A_inf, retardation functions, diffraction table.
    cfg : SeakeepingConfig
        Integrator, damping, resistance, autopilot settings.
    lpp, beam, draft, cb : float
        Length [m], beam [m], draft [m] and block coefficient [-] (Clarke's damping).
    cm, kg : float
        Midship coefficient [-] and CG height above the keel [m] (Ikeda's roll damping only).
    u_ref : float
        Reference forward speed [m/s] of the radiation perturbation and of the autopilot gains.
    heading : float
        Heading the autopilot holds [rad].
    prop_position : tuple
        Port propeller (x, y, z) relative to the CG [m]; starboard mirrors y.
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    free_dofs : sequence of 6 bool
        Which of surge, sway, heave, roll, pitch, yaw move; the others are held (their
        accelerations are zero and the free ones obey the reduced mass matrix), as in a
        restrained model test (default: all free).
    stiffness : ndarray (6, 6), optional
        Calm-water hydrostatic restoring matrix C at the equilibrium, earth axes, moments about
        the CG [N/m, N, N m/rad] (:func:`physics.seakeeping.ship.hydrostatic_stiffness` on the
        same mesh); needed by ``integrator.pressure_integrations`` below 4.
    """
    dt = cfg.integrator.dt
    if abs(hydro.retardation_dt - dt) > 1e-12:
        raise ValueError(f"retardation functions sampled at {hydro.retardation_dt} s; the "
                         f"integrator step is {dt} s: they must be equal")
    m_rb = np.zeros((6, 6))
    m_rb[:3, :3] = mass * np.eye(3)
    m_rb[3:, 3:] = inertia
    free = np.asarray(free_dofs, dtype=bool)
    if free.shape != (6,):
        raise ValueError(f"free_dofs needs 6 booleans (surge .. yaw); got {free_dofs!r}")
    i44 = inertia[0, 0] + hydro.added_mass_roll
    if cfg.roll_damping.method == "ikeda" and kg is None:
        raise ValueError("roll_damping.method = 'ikeda' needs the CG height kg [m]")
    b1, b2 = roll_damping_coefficients(cfg, c44=c44, i44=i44, lpp=lpp, beam=beam, draft=draft,
                                       cb=cb, cm=cm, kg=kg if kg is not None else 0.0,
                                       u_ref=u_ref, rho=rho, g=g)
    yv, nr = clarke_damping(lpp, beam, draft, cb, rho)
    yv *= cfg.manoeuvring.scale
    nr *= cfg.manoeuvring.scale
    ap = cfg.autopilot
    rud_k = -ap.rudder_x * 0.5 * rho * ap.rudder_area * ap.lift_slope  # N = rud_k u^2 delta
    # the rudder does nothing at zero speed: gains for at least 2 m/s (they saturate the rudder
    # at lower speeds, where no heading can be held anyway)
    u_gain = max(u_ref, 2.0)
    kp, kd = autopilot_gains(inertia[2, 2] + hydro.added_mass_inf[5, 5], rud_k * u_gain**2,
                             nr * u_gain, ap.natural_frequency, ap.damping_ratio)
    p = np.zeros(L.N_PARAMS)
    p[L.P_MASS] = mass
    p[L.P_RHO] = rho
    p[L.P_G] = g
    p[L.P_U_REF] = u_ref
    p[L.P_B44_1] = b1
    p[L.P_B44_2] = b2
    p[L.P_YV] = yv
    p[L.P_NR] = nr
    p[L.P_RUD_K] = rud_k
    p[L.P_RUD_X] = ap.rudder_x
    p[L.P_AP_KP] = kp
    p[L.P_AP_KD] = kd
    p[L.P_AP_PSI] = heading
    p[L.P_RUD_MAX] = ap.max_angle
    p[L.P_RUD_RATE] = ap.max_rate
    p[L.P_RUD_T] = ap.time_constant
    p[L.P_CAPSIZE] = cfg.capsize_roll
    p[L.P_QUADRATURE] = (L.VERTEX if cfg.pressure_quadrature == "vertex"
                         else L.EDGE_MIDPOINT)
    p[L.P_DT] = dt
    p[L.P_METHOD] = L.RK4 if cfg.integrator.method == "rk4" else L.HEUN
    n_int = cfg.integrator.pressure_integrations
    if n_int < 4:
        if cfg.integrator.method != "rk4":
            raise ValueError(f"integrator.pressure_integrations = {n_int} needs integrator.method "
                             f"= 'rk4' (its stages); got {cfg.integrator.method!r}; allowed with "
                             "heun: 4 (every stage)")
        if stiffness is None:
            raise ValueError(f"integrator.pressure_integrations = {n_int} needs the hydrostatic "
                             "stiffness matrix (build_model(stiffness=...))")
    p[L.P_PRESSURE_INTEGRATIONS] = n_int
    c_hs = np.zeros((6, 6)) if stiffness is None else np.array(stiffness, dtype=np.float64)
    if c_hs.shape != (6, 6) or not np.all(np.isfinite(c_hs)):
        raise ValueError(f"stiffness must be a finite (6, 6) matrix; got shape {c_hs.shape}")
    p[L.P_RADIATION] = (L.CONVOLUTION if cfg.integrator.radiation == "convolution"
                        else L.STATE_SPACE)
    p[L.P_PROP_X], p[L.P_PROP_Y], p[L.P_PROP_Z] = prop_position
    table, pairs = _pairs_table(hydro.retardation)
    if hydro.ss is not None:
        ss_a, ss_b, ss_c, ss_order, ss_pairs = hydro.ss
    elif cfg.integrator.radiation == "state_space":
        raise ValueError("integrator.radiation = 'state_space' needs fitted state-space models "
                         "in the hydrodynamic coefficients")
    else:
        ss_a, ss_b, ss_c = np.zeros((1, 1, 1)), np.zeros((1, 1)), np.zeros((1, 1))
        ss_order, ss_pairs = np.zeros(1, np.int64), np.zeros((1, 2), np.int64)
    res = cfg.resistance
    edges, e_faces, edge_mid, face_w = midpoint_geometry(verts_body, faces)
    return SeakeepingModel(
        params=p, verts=np.ascontiguousarray(verts_body, dtype=np.float64),
        faces=np.ascontiguousarray(faces, dtype=np.int64), edges=edges, edge_faces=e_faces,
        edge_mid=edge_mid, face_w=face_w,
        vert_w=vertex_weights(verts_body, faces),
        inertia=np.ascontiguousarray(inertia, dtype=np.float64), m_rb=m_rb,
        free=free.astype(np.float64),
        a_inf=np.ascontiguousarray(hydro.added_mass_inf, dtype=np.float64),
        ret_kernel=table, ret_pairs=pairs, ss_a=np.ascontiguousarray(ss_a),
        ss_b=np.ascontiguousarray(ss_b), ss_c=np.ascontiguousarray(ss_c),
        ss_order=np.ascontiguousarray(ss_order, dtype=np.int64),
        ss_pairs=np.ascontiguousarray(ss_pairs, dtype=np.int64),
        res_u=np.ascontiguousarray(res.speeds), res_r=np.ascontiguousarray(res.resistance),
        c_hs=np.ascontiguousarray(c_hs))


def n_states(model: SeakeepingModel) -> int:
    """Length of the seakeeping state vector of ``model`` [-]."""
    if model.params[L.P_RADIATION] == L.STATE_SPACE:
        return L.N_BASE_STATES + model.ss_order.shape[0] * model.ss_a.shape[1]
    return L.N_BASE_STATES


def memory_size(model: SeakeepingModel) -> int:
    """Length of the convolution memory vector of ``model`` [-]."""
    return model.ret_kernel.shape[0] * 6 + 2


def build_sea(components: WaveComponents, hydro: HydroCoefficients) -> SeaArrays:
    """Kernel arrays of a realised sea: grid components and phased diffraction amplitudes.

    The sea must be long-crested on an equal wavenumber grid (``wavenumber_grid`` method), the
    form the Froude-Krylov recurrence needs. The diffraction transfer functions are taken at
    each component's wave frequency and heading (the encounter frequency enters through the
    ship's moving position in the phase; see :mod:`physics.seakeeping.dynamics_kernels`).

    The seakeeping model is deep-water only: the Froude-Krylov kernel uses the deep-water
    pressure decay exp(k z) and the hydrodynamic database is solved with the deep-water Green
    function. A sea realised at a finite depth (``sea_state.depth`` not null) is refused with a
    :class:`ValueError` rather than simulated as if it were deep.
    """
    if math.isfinite(components.depth):
        raise ValueError(
            f"sea_state.depth = {components.depth!r} m: the seakeeping model is deep-water only "
            "(deep-water Froude-Krylov pressure and hydrodynamic database); allowed: null "
            "(infinite depth)")
    j0, dk = components.wavenumber_grid()
    mu = components.direction
    if np.ptp(mu) > 1e-12:
        raise ValueError("the Froude-Krylov recurrence needs a long-crested sea (one direction)")
    from physics.hydro.timedomain import interpolate_transfer

    # frequencies beyond the table (the realised sea's short-wave tail) take its end values
    x = interpolate_transfer(hydro.omega, hydro.headings, hydro.diffraction, components.omega,
                             mu, clamp=True)
    # writable copies: the components' arrays are read-only, and numba compiles a kernel
    # apart for read-only arrays (the batches' stacked arrays are writable); the transfer
    # functions per unit amplitude (N, 6), as real and imaginary parts
    return SeaArrays(
        amp=components.amplitude.copy(), omega=components.omega.copy(),
        k=components.wavenumber.copy(), phase=components.phase.copy(), j0=int(j0),
        dk=float(dk), cmu=float(np.cos(mu[0])), smu=float(np.sin(mu[0])),
        dif_re=np.ascontiguousarray(x.real), dif_im=np.ascontiguousarray(x.imag))


def build_scratch(model: SeakeepingModel, n_components: int) -> Scratch:
    """Work arrays for one ship."""
    ns = n_states(model)
    e = np.empty
    return Scratch(
        fk=fk_work(model.verts.shape[0], model.faces.shape[0], model.edges.shape[0],
                   n_components),
        f3=e(3), m3=e(3), rot=e((3, 3)), pose=e(6), tau=e(6), tmp6=e(6), nu=e(6), dnu=e(6),
        mu=e(6), mu_hist=e(6), mu_hist1=e(6), mu_stage=e(6), k1=e(ns), k2=e(ns), k3=e(ns),
        k4=e(ns), stage=e(ns),
        a_pose=e((6, 6)), m_pose=e((6, 7)),
        # kept pressure loads (dynamics_kernels): NaN keys, so a new scratch keeps none
        fk_keep=np.full((2, 16), np.nan), wave_ph=e((6, n_components)))
