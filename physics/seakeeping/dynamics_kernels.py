"""The 6-DoF equations of motion of the ship and their fixed-step integration (numba).

Equations (body axes at the CG; see :mod:`physics.seakeeping.rigid_body_kernels`):

    (M_RB + A_b) nu_dot = F_FK+hs + F_gravity + F_diffraction - mu + F_viscous + F_resistance
                            + F_thrust + F_rudder - C_RB(nu) nu,

- F_FK+hs: incident-wave and hydrostatic pressure on the instantaneous wetted hull
  (:mod:`physics.seakeeping.froude_krylov_kernels`), integrated in earth axes and expressed in
  body axes;
- F_gravity = R^T (0, 0, -m g);
- F_diffraction: linear superposition over the wave components of the database's diffraction
  transfer functions at each component's frequency and heading, phased by the ship's
  instantaneous earth position (so the encounter frequency follows the actual speed);
  a body-fixed force (see "Rotation of the linear forces" below);
- mu: radiation memory, by convolution of the retardation functions with the perturbation
  velocity history, or by state-space models (:mod:`physics.seakeeping.radiation_kernels`).
  The radiation coefficients are the database's zero-speed ones used at the encounter
  frequency, which refer to the equilibrium frame moving steadily at U_ref: so the memory
  acts on that frame's perturbation velocities (earth-frame R nu minus U_ref along x, and the
  Euler rates; :func:`perturbation_velocity`), and A_inf on that frame's acceleration
  R (nu_dot + omega x v). The force is body-fixed (below): -A_b nu_dot on the mass side with
  A_b = A_inf T, T = diag(R, I) (:func:`pose_added_mass`, so the mass matrix follows the pose
  and is solved at every stage), and a transport term -A_b (omega x v). Without the
  equilibrium-frame kinematics, body-axis velocities would bring in speed-dependent couplings
  (U theta in heave) that the database does not contain;
- F_viscous: roll -(B1 p + B2 p|p|), sway -Y_v' ... U v and yaw -N_r' ... U r (Clarke);
- F_resistance = -R(u) in surge (the still-water curve, sign of u);
- F_thrust: the effective thrust (1 - t) T of each propeller along body x at its position
  (the moments of the thrust lines about the CG included);
- F_rudder: the rudder's yaw moment N = N_delta delta with N_delta = K u |u|,
  K = -x_R 1/2 rho A_R dC_L/d(delta) > 0 (x_R < 0, aft of the CG), and the lift force that
  makes it at the rudder, Y = N / x_R; delta from the PD autopilot.

Rotation of the linear forces: the radiation and diffraction forces are integrals of linear
pressures over the hull, whose normals turn with it, so they act as body-fixed vectors: their
database components are applied along body axes (and the Froude-Krylov force, integrated on the
instantaneous hull, turns with it by construction). This keeps the rotation term of the mean
second-order force, alpha x F^(1) (Pinkster's term IV), consistent: alpha times the *total*
first-order force M x_ddot. Applying the radiation and diffraction forces along earth axes
instead keeps only alpha x F_FK^(1) = alpha x (M x_ddot - F_rad - F_dif); the pitch times the
heave damping force -B33 w, with pitch and heave velocity in phase in long waves, then leaves a
spurious mean surge force: the speed loss in Hs 6.5 m head seas was 4.7 kn instead of 2.3 kn,
and the regular-wave added resistance in long waves 3-8 x the empirical one
(tests/physics/test_added_resistance.py).

Integration: classical RK4 (4th order) or Heun (2nd order) at a fixed step dt; the thrust is
held over the step. The convolution's history part is evaluated twice per step, mu_0 with the
lags from t and mu_1 with the lags from t + dt (where dnu(t) is at lag dt); a stage at
t + c dt uses (1 - c) mu_0 + c mu_1 (mu_0 at the first stage, their mean at the midpoint
stages, mu_1 at the last), and the current velocity's own tau = 0 term is added at every
stage.

Shared pressure loads (``integrator.pressure_integrations`` 3 or 2, RK4 only): the two
midpoint stages are at the same time t + dt/2, at poses that differ by (dt/2)^2 times the
first stage's accelerations (centimetres and milliradians at dt = 0.5 s in heavy seas). With 3
integrations per step the second takes the first's Froude-Krylov and hydrostatic load F_2 and
moves it to its own pose by the calm-water restoring matrix C (earth axes, turned with the
ship's yaw): F_3 = F_2 - C (x_3 - x_2). With 2, also a step's first stage takes the previous
step's last, at the same time t and a pose that differs from it by (x_n + dt k_3) - x_{n+1} =
dt^2 (2 a_2 - a_1 - a_3) / 6, of order dt^3 (millimetres); a step whose time, or whose sea,
is not the kept one's (the first of a run, a new episode) integrates its first stage. What is
left out is the change of the pressure load's derivative in waves and at large angles against
calm water, times those small pose differences; the pressure integration, most of a stage's
cost, runs two or three times per step instead of four. Its effect on the results (the
parametric roll, the power fluctuation) is measured in ``docs/fidelity.md`` and held by
``tests/physics/test_shared_midpoint.py``.
"""

from __future__ import annotations

import math

import numpy as np

from physics._jit import njit
from physics.hull.panel_kernels import rotation_matrix
from physics.seakeeping import layout as L
from physics.seakeeping.froude_krylov_kernels import (
    froude_krylov_phased,
    froude_krylov_vertex_phased,
)
from physics.seakeeping.radiation_kernels import (
    add_current_sample,
    convolution_history,
    push_history,
    state_space_memory,
)
from physics.seakeeping.rigid_body_kernels import coriolis_centripetal, euler_rates
from physics.waves.grid_kernels import (
    component_phasors_about,
    phasors_about,
    rotate_phasors,
    rotation_factors,
)

PRESSURE_NEW = 0
"""The stage integrates the pressure at its own pose."""
PRESSURE_KEEP = 1
"""... and keeps its load (row 0 of ``Scratch.fk_keep``) for the second midpoint stage."""
PRESSURE_SHARED = 2
"""The stage takes the load kept in row 0, moved by the hydrostatic stiffness."""
PRESSURE_KEEP_LAST = 3
"""As :data:`PRESSURE_KEEP`, into row 1: the last stage's, for the next step's first."""
PRESSURE_SHARED_LAST = 4
"""As :data:`PRESSURE_SHARED`, from row 1: the previous step's last stage."""


@njit
def resistance(res_u, res_r, u):
    """Still-water resistance [N] at surge speed u [m/s] (linear in the table, odd in u)."""
    a = abs(u)
    n = res_u.shape[0]
    if a >= res_u[n - 1]:
        # beyond the table: quadratic extrapolation from the last point
        r = res_r[n - 1] * (a / res_u[n - 1]) ** 2
    else:
        r = np.interp(a, res_u, res_r)
    return r if u >= 0.0 else -r


@njit
def diffraction_force(dif_re, dif_im, c_re, c_im, out):
    """Diffraction force [N, N m] (6,): Re sum_j a_j X_j exp(i (omega_j t - k_j.x_ship - phi_j)).

    ``dif_re``, ``dif_im`` (N, 6) are the real and imaginary parts of the transfer functions
    X_j per unit amplitude (:func:`physics.seakeeping.model.build_sea`); ``c_re``, ``c_im``
    (N,) the phasors c_j = a_j exp(i (phi_j - omega_j t + k_j x'_ship)) at the ship's position
    (:func:`physics.waves.grid_kernels.phasors_about`), whose conjugate is the factor above:
    F = sum_j Re(X_j) Re(c_j) + Im(X_j) Im(c_j), no cos or sin per component.
    """
    for i in range(6):
        out[i] = 0.0
    for j in range(c_re.shape[0]):
        a = c_re[j]
        b = c_im[j]
        for i in range(6):
            out[i] += dif_re[j, i] * a + dif_im[j, i] * b


@njit(inline="always")
def _shared_pressure_load(model, keep, pose, f3, m3):
    """The pressure load kept in ``keep`` (a row of ``scr.fk_keep``), moved to ``pose``.

    F(pose) = F(pose_kept) - C (pose - pose_kept), C the calm-water restoring matrix
    (``model.c_hs``, earth axes at the equilibrium heading, moments about the CG), its force
    and moment turned to the stage's yaw; returns the kept stage's wet point count.
    """
    c_hs = model.c_hs
    cy, sy = math.cos(pose[5]), math.sin(pose[5])
    for r in range(2):
        ax = 0.0
        ay = 0.0
        az = 0.0
        for j in range(6):
            d = pose[j] - keep[j]
            ax -= c_hs[3 * r, j] * d
            ay -= c_hs[3 * r + 1, j] * d
            az -= c_hs[3 * r + 2, j] * d
        out = f3 if r == 0 else m3
        out[0] = keep[6 + 3 * r] + cy * ax - sy * ay
        out[1] = keep[7 + 3 * r] + sy * ax + cy * ay
        out[2] = keep[8 + 3 * r] + az
    return int(keep[12])


@njit(inline="always")
def _hull_pressure_forces(model, sea, scr, t, s, tau, forces, pressure):
    """Froude-Krylov, hydrostatic and gravity force into ``tau`` (body axes); wet point count.

    ``pressure``: :data:`PRESSURE_NEW` integrates the pressure at this stage's pose,
    :data:`PRESSURE_KEEP` (``_LAST``) does and keeps the load, its pose, the time ``t`` and
    the sea's first amplitude and phase in row 0 (1) of ``scr.fk_keep``,
    :data:`PRESSURE_SHARED` (``_LAST``) takes the load kept there moved by the stiffness
    (:func:`_shared_pressure_load`).
    """
    p = model.params
    rot = scr.rot
    rotation_matrix(s[L.S_ROLL], s[L.S_PITCH], s[L.S_YAW], rot)
    pose = scr.pose
    for i in range(6):
        pose[i] = s[i]
    f3 = scr.f3
    m3 = scr.m3
    slot = 1 if pressure >= PRESSURE_KEEP_LAST else 0
    if pressure == PRESSURE_SHARED or pressure == PRESSURE_SHARED_LAST:
        n_wet = _shared_pressure_load(model, scr.fk_keep[slot], pose, f3, m3)
    else:
        # the stage's phasors about the CG (rows 4, 5 of scr.wave_ph), in the wave sums'
        # precision
        fk = scr.fk
        wph = scr.wave_ph
        for j in range(fk.c_re.shape[0]):
            fk.c_re[j] = wph[4, j]
            fk.c_im[j] = wph[5, j]
        if p[L.P_QUADRATURE] == L.VERTEX:
            n_wet = froude_krylov_vertex_phased(
                model.verts, model.faces, model.vert_w, pose, sea.j0, sea.dk, sea.cmu,
                sea.smu, p[L.P_RHO], p[L.P_G], fk, f3, m3)
        else:
            n_wet = froude_krylov_phased(
                model.verts, model.faces, model.edges, model.edge_faces, model.edge_mid,
                model.face_w, pose, sea.j0, sea.dk, sea.cmu, sea.smu, p[L.P_RHO], p[L.P_G], fk,
                f3, m3)
    if pressure == PRESSURE_KEEP or pressure == PRESSURE_KEEP_LAST:
        keep = scr.fk_keep[slot]
        for i in range(6):
            keep[i] = pose[i]
        for i in range(3):
            keep[6 + i] = f3[i]
            keep[9 + i] = m3[i]
        keep[12] = n_wet
        keep[13] = t
        keep[14] = sea.amp[0]
        keep[15] = sea.phase[0]
    f3[2] -= p[L.P_MASS] * p[L.P_G]  # gravity, earth frame
    for i in range(3):
        tau[i] = rot[0, i] * f3[0] + rot[1, i] * f3[1] + rot[2, i] * f3[2]
        tau[3 + i] = rot[0, i] * m3[0] + rot[1, i] * m3[1] + rot[2, i] * m3[2]
    for i in range(6):
        forces[L.O_FK + i] = tau[i]
    return n_wet


@njit
def perturbation_velocity(s, u_ref, rot, out):
    """Seakeeping-frame perturbation velocity (6,) of state ``s``.

    Earth-frame translational velocity R nu minus the steady forward motion u_ref along the
    earth x axis, and the Euler-angle rates: the velocities of the equilibrium frame that the
    zero-speed database's radiation coefficients (used at the encounter frequency) refer to.
    """
    for i in range(3):
        out[i] = rot[i, 0] * s[L.S_U] + rot[i, 1] * s[L.S_V] + rot[i, 2] * s[L.S_W]
    out[0] -= u_ref
    cf, sf = math.cos(s[L.S_ROLL]), math.sin(s[L.S_ROLL])
    ct, tt = math.cos(s[L.S_PITCH]), math.tan(s[L.S_PITCH])
    p, q, r = s[L.S_P], s[L.S_Q], s[L.S_R]
    out[3] = p + (sf * q + cf * r) * tt
    out[4] = cf * q - sf * r
    out[5] = (sf * q + cf * r) / ct


@njit
def _radiation_memory(model, s, dnu, mu_hist, mu, ds):
    """Memory force mu (6,) for the current relative velocity; state-space derivatives."""
    p = model.params
    if p[L.P_RADIATION] == L.STATE_SPACE:
        n_ss = model.ss_order.shape[0] * model.ss_a.shape[1]
        state_space_memory(model.ss_a, model.ss_b, model.ss_c, model.ss_order, model.ss_pairs,
                           s[L.S_RAD:L.S_RAD + n_ss], dnu, mu, ds[L.S_RAD:L.S_RAD + n_ss])
    else:
        for i in range(6):
            mu[i] = mu_hist[i]
        add_current_sample(model.ret_kernel, model.ret_pairs, p[L.P_DT], dnu, mu)


@njit
def _add(tau, forces, offset, f):
    for i in range(6):
        forces[offset + i] = f[i]
        tau[i] += f[i]


@njit
def _damping_and_resistance(model, nu, out):
    """Viscous roll damping, manoeuvring damping and still-water resistance into ``out``."""
    p = model.params
    au = abs(nu[0])
    for i in range(6):
        out[i] = 0.0
    out[0] = -resistance(model.res_u, model.res_r, nu[0])
    out[1] = -p[L.P_YV] * au * nu[1]
    out[3] = -(p[L.P_B44_1] * nu[3] + p[L.P_B44_2] * nu[3] * abs(nu[3]))
    out[5] = -p[L.P_NR] * au * nu[5]


@njit
def _thrust(p, thrust, out):
    """Thrust of the two propellers along body x at (x_p, +-y_p, z_p) from the CG."""
    tp = thrust[0] + thrust[1]
    out[0] = tp
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 0.0
    out[4] = p[L.P_PROP_Z] * tp
    out[5] = -p[L.P_PROP_Y] * (thrust[0] - thrust[1])


@njit
def _rudder_rate(p, s, r):
    """Rudder angle rate [rad/s] of the rate-limited steering gear under the PD autopilot."""
    err = s[L.S_YAW] - p[L.P_AP_PSI]
    cmd = -p[L.P_AP_KP] * err - p[L.P_AP_KD] * r
    lim = p[L.P_RUD_MAX]
    cmd = min(max(cmd, -lim), lim)
    rate = (cmd - s[L.S_RUDDER]) / p[L.P_RUD_T]
    rl = p[L.P_RUD_RATE]
    return min(max(rate, -rl), rl)


@njit
def pose_added_mass(a_inf, rot, out):
    """Infinite-frequency added mass (6, 6) on the body-axis accelerations at pose ``rot``.

    A_b = A_inf T with T = diag(R, I): the equilibrium-frame matrix acts on the
    equilibrium-frame acceleration (R v_dot, and the angular acceleration: the Euler-rate and
    body-rate frames differ at second order), and its force is body-fixed (the pressure acts
    on the turning hull), i.e. its components are taken along body axes. Not symmetric away
    from the equilibrium pose; :func:`solve_accelerations` pivots.
    """
    for i in range(3):
        for j in range(3):
            att = 0.0
            art = 0.0
            for k in range(3):
                att += a_inf[i, k] * rot[k, j]
                art += a_inf[3 + i, k] * rot[k, j]
            out[i, j] = att
            out[i, 3 + j] = a_inf[i, 3 + j]
            out[3 + i, j] = art
            out[3 + i, 3 + j] = a_inf[3 + i, 3 + j]


@njit
def solve_accelerations(m_rb, a_b, free, tau, aug, acc):  # noqa: C901 (one numba kernel)
    """Accelerations ``acc`` (6,) from (M_RB + A_b) acc = tau over the free DOFs.

    Held DOFs (``free`` = 0) get zero acceleration and the free ones obey the reduced system,
    as in a restrained model test. Gaussian elimination with partial pivoting on the (6, 7)
    augmented work array ``aug``.
    """
    for i in range(6):
        for j in range(6):
            if free[i] > 0.5 and free[j] > 0.5:
                aug[i, j] = m_rb[i, j] + a_b[i, j]
            else:
                aug[i, j] = 1.0 if i == j else 0.0
        aug[i, 6] = tau[i] if free[i] > 0.5 else 0.0
    for c in range(6):
        piv = c
        big = abs(aug[c, c])
        for r in range(c + 1, 6):
            if abs(aug[r, c]) > big:
                big = abs(aug[r, c])
                piv = r
        if piv != c:
            for j in range(7):
                t = aug[c, j]
                aug[c, j] = aug[piv, j]
                aug[piv, j] = t
        inv = 1.0 / aug[c, c]
        for r in range(c + 1, 6):
            f = aug[r, c] * inv
            if f != 0.0:
                for j in range(c, 7):
                    aug[r, j] -= f * aug[c, j]
    for i in range(5, -1, -1):
        v = aug[i, 6]
        for j in range(i + 1, 6):
            v -= aug[i, j] * acc[j]
        acc[i] = v / aug[i, i]


@njit
def rhs(model, sea, scr, t, s, thrust, mu_hist, forces, ds, pressure):
    """Time derivative ``ds`` of the seakeeping state ``s``; force breakdown into ``forces``.

    ``thrust`` (2,) is the effective thrust (1 - t) T of the port and starboard propellers [N];
    ``mu_hist`` (6,) the convolution's history part (zero for the state-space option);
    ``pressure`` how the pressure load is had (``PRESSURE_*``, :func:`_hull_pressure_forces`);
    callers pass a run-time integer, not a literal constant, for which numba would compile a
    version of ``rhs`` each.
    ``scr.wave_ph`` rows 0, 1 hold the waves' time phasors at ``t``
    (x' = 0: :func:`physics.waves.grid_kernels.component_phasors_about`, kept by
    :func:`step`).
    Returns the number of wet integration points.
    """
    p = model.params
    tau = scr.tau
    # the phasors about the CG's x' at this stage, for the pressure and the diffraction
    wph = scr.wave_ph
    phasors_about(wph[0], wph[1], sea.j0, sea.dk, s[L.S_X] * sea.cmu + s[L.S_Y] * sea.smu,
                  wph[4], wph[5])
    n_wet = _hull_pressure_forces(model, sea, scr, t, s, tau, forces, pressure)
    tmp = scr.tmp6
    diffraction_force(sea.dif_re, sea.dif_im, wph[4], wph[5], tmp)
    # the diffraction force is body-fixed (linear pressure on the turning hull), like the
    # radiation force below: see "Rotation of the linear forces" in the module docstring
    rot = scr.rot
    _add(tau, forces, L.O_DIFF, tmp)
    nu = scr.nu
    for i in range(6):
        nu[i] = s[L.S_U + i]
    dnu = scr.dnu
    perturbation_velocity(s, p[L.P_U_REF], rot, dnu)
    mu = scr.mu
    _radiation_memory(model, s, dnu, mu_hist, mu, ds)
    # the memory force of the equilibrium-frame velocities is body-fixed (as the moments: the
    # Euler-rate and body-rate frames differ at second order)
    for i in range(6):
        tmp[i] = -mu[i]
    # A_inf acts on the equilibrium-frame acceleration, d/dt(R v) = R (v_dot + omega x v), and
    # its force is body-fixed: A_b = A_inf T (T = diag(R, I)) on the mass side with v_dot, and
    # the transport part -A_b (omega x v) here
    a_b = scr.a_pose
    pose_added_mass(model.a_inf, rot, a_b)
    wx = nu[4] * nu[2] - nu[5] * nu[1]
    wy = nu[5] * nu[0] - nu[3] * nu[2]
    wz = nu[3] * nu[1] - nu[4] * nu[0]
    for i in range(6):
        tmp[i] -= a_b[i, 0] * wx + a_b[i, 1] * wy + a_b[i, 2] * wz
    _add(tau, forces, L.O_RAD, tmp)
    _damping_and_resistance(model, nu, tmp)
    _add(tau, forces, L.O_VISC, tmp)
    _thrust(p, thrust, tmp)
    _add(tau, forces, L.O_PROP, tmp)
    # rudder: yaw moment N = K u |u| delta at x_R, i.e. a side force N / x_R
    for i in range(6):
        tmp[i] = 0.0
    tmp[5] = p[L.P_RUD_K] * nu[0] * abs(nu[0]) * s[L.S_RUDDER]
    tmp[1] = tmp[5] / p[L.P_RUD_X]
    _add(tau, forces, L.O_RUDDER, tmp)
    coriolis_centripetal(p[L.P_MASS], model.inertia, nu, tmp)
    for i in range(6):
        tau[i] -= tmp[i]
    solve_accelerations(model.m_rb, a_b, model.free, tau, scr.m_pose, tmp)
    for i in range(6):
        ds[L.S_U + i] = tmp[i]
    for i in range(3):
        ds[i] = rot[i, 0] * nu[0] + rot[i, 1] * nu[1] + rot[i, 2] * nu[2]
    euler_rates(s[L.S_ROLL], s[L.S_PITCH], nu[3], nu[4], nu[5], tmp)
    ds[L.S_ROLL] = tmp[0]
    ds[L.S_PITCH] = tmp[1]
    ds[L.S_YAW] = tmp[2]
    ds[L.S_RUDDER] = _rudder_rate(p, s, nu[5])
    return n_wet


@njit(inline="always")
def step(model, sea, scr, memory, t, s, thrust, out):  # noqa: C901 (one numba kernel)
    """Advance the seakeeping state ``s`` in place over one step dt from time t.

    Parameters
    ----------
    model, sea, scr
        Model arrays, sea arrays and scratch arrays (namedtuples, see
        :mod:`physics.seakeeping.model`).
    memory : ndarray (n_hist * 6 + 2,)
        Convolution memory: the ring buffer of relative velocities, whose newest sample is the
        velocity at t, and, in its last two slots, the ring head and the number of valid samples
        (see :func:`init_memory`; unused by the state-space option).
    t : float
        Time at the start of the step [s].
    s : ndarray
        Seakeeping state (see :mod:`physics.seakeeping.layout`), updated in place.
    thrust : ndarray (2,)
        Effective thrust of the port and starboard propellers over the step [N].
    out : ndarray (N_OUTPUTS,)
        Forces of the last stage, wet point count and status.
    """
    p = model.params
    # the waves' time phasors at t (rows 0, 1 of scr.wave_ph), and exp(-i omega_j c dt) (rows
    # 2, 3) that moves them to the later stages' times (c = 1/2 for RK4, 1 for Heun)
    wph = scr.wave_ph
    component_phasors_about(sea.amp, sea.omega, sea.k, sea.phase, t, 0.0, wph[0], wph[1])
    rotation_factors(sea.omega, (0.5 if p[L.P_METHOD] == L.RK4 else 1.0) * p[L.P_DT], wph[2],
                     wph[3])
    step_phased(model, sea, scr, memory, t, s, thrust, out)


@njit(inline="always")
def step_phased(model, sea, scr, memory, t, s, thrust, out):  # noqa: C901 (one numba kernel)
    """:func:`step` with the waves' phasors already in ``scr.wave_ph`` rows 0-3 (see there).

    For a caller that has them (the coupled plant keeps the same phasors for its propellers).
    """
    p = model.params
    dt = p[L.P_DT]
    n = s.shape[0]
    n_hist = (memory.shape[0] - 2) // 6
    hist = memory[:n_hist * 6].reshape((n_hist, 6))
    head = int(memory[n_hist * 6])
    fill = int(memory[n_hist * 6 + 1])
    # history part of the convolution at the step's start (lags k dt from t) and at its end
    # (lags from t + dt: dnu(t) at lag dt); a stage at t + c dt takes their linear
    # interpolation (1 - c) mu_0 + c mu_1, so that the memory is second-order accurate in dt
    # at every stage, not lagged by c dt
    mu0 = scr.mu_hist
    mu1 = scr.mu_hist1
    mu_c = scr.mu_stage
    if p[L.P_RADIATION] == L.CONVOLUTION:
        convolution_history(model.ret_kernel, model.ret_pairs, hist, head, fill, dt, mu0)
        nxt = head + 1 if head + 1 < n_hist else 0
        convolution_history(model.ret_kernel, model.ret_pairs, hist, nxt, fill + 1, dt, mu1)
    else:
        for i in range(6):
            mu0[i] = 0.0
            mu1[i] = 0.0
    for i in range(6):
        mu_c[i] = 0.5 * (mu0[i] + mu1[i])
    k1, k2, k3, k4, st = scr.k1, scr.k2, scr.k3, scr.k4, scr.stage
    forces = out
    wph = scr.wave_ph
    # the stages' pressure modes, run-time integers (each variable takes two values: see
    # rhs); Heun has every stage integrated (checked at build)
    n_int = int(p[L.P_PRESSURE_INTEGRATIONS])
    first = PRESSURE_NEW
    last = PRESSURE_NEW
    mid = PRESSURE_NEW
    mid2 = PRESSURE_NEW
    if n_int < 4:
        mid = PRESSURE_KEEP
        mid2 = PRESSURE_SHARED
    if n_int == 2:
        last = PRESSURE_KEEP_LAST
        keep = scr.fk_keep[1]
        # the previous step's last stage, if it was this ship's at this time in this sea
        if keep[13] == t and keep[14] == sea.amp[0] and keep[15] == sea.phase[0]:
            first = PRESSURE_SHARED_LAST
    if p[L.P_METHOD] == L.RK4:
        nw = rhs(model, sea, scr, t, s, thrust, mu0, forces, k1, first)
        for i in range(n):
            st[i] = s[i] + 0.5 * dt * k1[i]
        rotate_phasors(wph[0], wph[1], wph[2], wph[3], wph[0], wph[1])
        nw = rhs(model, sea, scr, t + 0.5 * dt, st, thrust, mu_c, forces, k2, mid)
        for i in range(n):
            st[i] = s[i] + 0.5 * dt * k2[i]
        nw = rhs(model, sea, scr, t + 0.5 * dt, st, thrust, mu_c, forces, k3, mid2)
        for i in range(n):
            st[i] = s[i] + dt * k3[i]
        rotate_phasors(wph[0], wph[1], wph[2], wph[3], wph[0], wph[1])
        nw = rhs(model, sea, scr, t + dt, st, thrust, mu1, forces, k4, last)
        for i in range(n):
            s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    else:
        nw = rhs(model, sea, scr, t, s, thrust, mu0, forces, k1, first)
        for i in range(n):
            st[i] = s[i] + dt * k1[i]
        rotate_phasors(wph[0], wph[1], wph[2], wph[3], wph[0], wph[1])
        nw = rhs(model, sea, scr, t + dt, st, thrust, mu1, forces, k2, last)
        for i in range(n):
            s[i] += 0.5 * dt * (k1[i] + k2[i])
    # the velocity at t + dt joins the convolution history
    dnu = scr.dnu
    rotation_matrix(s[L.S_ROLL], s[L.S_PITCH], s[L.S_YAW], scr.rot)
    perturbation_velocity(s, p[L.P_U_REF], scr.rot, dnu)
    head, fill = push_history(hist, head, fill, dnu)
    memory[n_hist * 6] = head
    memory[n_hist * 6 + 1] = fill
    out[L.O_WET] = nw
    status = L.STATUS_OK
    for i in range(n):
        if not math.isfinite(s[i]):
            status = L.STATUS_NONFINITE
    if status == L.STATUS_OK and abs(s[L.S_ROLL]) > p[L.P_CAPSIZE]:
        status = L.STATUS_CAPSIZE
    out[L.O_STATUS] = status


@njit
def init_memory(memory, s, u_ref):
    """Empty the convolution memory and store the initial relative velocity of state ``s``."""
    n_hist = (memory.shape[0] - 2) // 6
    for i in range(memory.shape[0]):
        memory[i] = 0.0
    hist = memory[:n_hist * 6].reshape((n_hist, 6))
    dnu = np.empty(6)
    rot = np.empty((3, 3))
    rotation_matrix(s[L.S_ROLL], s[L.S_PITCH], s[L.S_YAW], rot)
    perturbation_velocity(s, u_ref, rot, dnu)
    head, fill = push_history(hist, -1, 0, dnu)
    memory[n_hist * 6] = head
    memory[n_hist * 6 + 1] = fill


@njit
def run_steps(model, sea, scr, memory, t0, s, thrust, n_steps, every, rec_state, rec_out, out):
    """``n_steps`` steps from time ``t0`` with constant ``thrust``; record every ``every`` steps.

    Rows of ``rec_state`` (n_rec, N_BASE_STATES) and ``rec_out`` (n_rec, O_WET + 1) receive the
    state and the forces; stops after the first step with a non-ok status. Returns (steps
    done, rows written).
    """
    dt = model.params[L.P_DT]
    row = 0
    for k in range(n_steps):
        step(model, sea, scr, memory, t0 + k * dt, s, thrust, out)
        stop = out[L.O_STATUS] != L.STATUS_OK
        if ((k + 1) % every == 0 or stop) and row < rec_state.shape[0]:
            for i in range(L.N_BASE_STATES):
                rec_state[row, i] = s[i]
            for i in range(L.O_WET + 1):
                rec_out[row, i] = out[i]
            row += 1
        if stop:
            return k + 1, row
    return n_steps, row
