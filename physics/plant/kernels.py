"""The one coupled step of the propulsion plant in waves (numba), for one ship or a batch.

Order within one outer step dt, the motion step (operator splitting; every sub-model sees the
others' values from the start of its own step):

1. the propeller hubs' positions from the ship's pose, and the incident-wave elevation above
   them (and at the bow and the CG, for the outputs);
2. each propeller's thrust and torque at the ship's surge speed, its shaft speed and its
   submergence h = eta - z_hub (ventilation and emergence losses included);
3. the 6-DoF ship motions over dt with the propellers' hull thrust (1 - t) T held: steps 1-2
   at the step's midpoint, the pose predicted linearly from the start's pose and earth-frame
   rates, the shaft and surge speeds of the start (second-order accurate for the thrust's mean
   over the step) (:func:`physics.seakeeping.dynamics_kernels.step`: RK4 or Heun);
4. the propulsion chain in ``m`` equal sub-steps h = dt / m (``K_SUBSTEPS``, the fidelity's
   ``propulsion_substeps``): at the start of each sub-step j > 0 the pose is the cubic Hermite
   interpolant of the pose and its earth-frame rates at both ends of the motion step (the surge
   speed linear), and the waves and propeller loads of steps 1-2 are evaluated there; then
   each governor (setpoint = base x ramp + control offset; smoke limiter on the charge-air
   pressure of the previous sub-step) and each engine over h at its shaft's speed
   (:func:`physics.engine.step_kernels.engine_advance`: crank-angle sub-steps or mean-value);
5. within each sub-step, the shaft lines and the battery over h by Heun's method, with the
   engine torque held, the PTO/PTI torques from the battery-limited machines, and the
   propeller torque re-evaluated at the predicted shaft speed;
6. status: capsize, non-finite state, engine stall or overspeed trip, engine model failure.

With m = 1 (the default) everything advances by dt together. The multi-rate form m > 1 lets
the ship's motions (periods of 5 s and more, the costly pressure integration) take a longer
step than the shaft and engine dynamics (time constants of a fraction of a second).

Port and starboard chains are independent (their own hub positions, waves, shafts, engines and
governors); they share the ship and the battery.

The incident-wave phasors c_j(t) = a_j exp(i (phi_j - omega_j t)) of steps 1 and 4 are
evaluated with the library's cos and sin once per motion step, at its start t; at the midpoint
and at the sub-step starts they follow by rotation, c_j(t + h) = c_j(t) exp(-i omega_j h), with
the rotation factors computed once per sea and step size (:func:`_phasor_rotations`): a
complex product per component instead of a cos and a sin, with a relative round-off of a few
1e-16 per product. The motion step takes the same phasors at t and the same rotation to its
RK4 stages (:func:`physics.seakeeping.dynamics_kernels.step_phased`).
"""

from __future__ import annotations

import math

from physics._jit import njit
from physics.engine import layout as EL
from physics.engine.step_kernels import engine_advance
from physics.governor import kernels as GK
from physics.hull.panel_kernels import rotation_matrix
from physics.hybrid import hybrid_kernels as HK
from physics.hybrid.battery_kernels import N_STATES as N_BATTERY_STATES
from physics.plant import layout as L
from physics.plant.signals import column, side_column
from physics.propeller import propeller_kernels as PK
from physics.seakeeping import layout as SL
from physics.seakeeping.dynamics_kernels import perturbation_velocity
from physics.seakeeping.dynamics_kernels import step_phased as seakeeping_step_phased
from physics.shaft import shaft_kernels as SK
from physics.waves.grid_kernels import (
    component_phasors,
    grid_elevation,
    rotate_phasors,
    rotation_factors,
)

__all__ = ["plant_step", "plant_step_batch"]

FUEL_PORT = column("fuel_used", 0)
FUEL_STBD = column("fuel_used", 1)


@njit
def _phasor_rotations(sea, pw, h, half):
    """exp(-i omega_j h) into ``pw.ph`` rows 2, 3 and exp(-i omega_j half) into rows 4, 5.

    Computed only when (h, half) [s] differ from ``pw.ph_key`` (NaN in fresh work arrays, so
    a new sea always gets its own).
    """
    if pw.ph_key[0] == h and pw.ph_key[1] == half:
        return
    ph = pw.ph
    rotation_factors(sea.omega, h, ph[2], ph[3])
    rotation_factors(sea.omega, half, ph[4], ph[5])
    pw.ph_key[0] = h
    pw.ph_key[1] = half


@njit
def _wave_points(model, sea, pw, pose):
    """Earth x, y of the hubs, the bow and the CG, and the incident-wave elevation there.

    The phasors of the time are those in ``pw.c_re``, ``pw.c_im``.
    """
    prop = model.prop
    hub = pw.hub
    cphi, sphi, cth, sth, cpsi, spsi = PK.pose_trig(pose)      # once for all the points
    for side in range(2):
        PK.body_point_earth(pose, cphi, sphi, cth, sth, cpsi, spsi, prop[side, PK.P_X],
                            prop[side, PK.P_Y], prop[side, PK.P_Z], hub[side])
        pw.px[side] = hub[side, 0]
        pw.py[side] = hub[side, 1]
    pw.px[2] = pose[0] + cpsi * model.bow_x
    pw.py[2] = pose[1] + spsi * model.bow_x
    pw.px[3] = pose[0]
    pw.py[3] = pose[1]
    grid_elevation(pw.px, pw.py, sea.j0, sea.dk, sea.cmu, sea.smu, pw.c_re, pw.c_im, pw.eta,
                   pw.work)


@njit
def _propellers_at(model, omega, u, pw):
    """Each propeller's loads into ``pw.prop_out`` at shaft speeds ``omega`` (2,) [rad/s]."""
    for side in range(2):
        n = omega[side] / (2.0 * math.pi)
        PK.propeller_forces(model.prop[side], u, n, pw.eta[side], pw.hub[side, 2],
                            pw.prop_out[side])


@njit
def _shaft_rates(model, omega, batt, pw, control, q_engine, q_prop, d_omega, d_batt):
    """Shaft accelerations and battery rates at shaft speeds ``omega`` (2,) and battery ``batt``.

    The propellers' loads at ``omega`` are those in ``pw.prop_out`` (:func:`_propeller_loads`
    at the sub-step's start, or :func:`_propellers_at`).
    """
    sp = model.shaft
    for side in range(2):
        q_prop[side] = pw.prop_out[side, PK.O_TORQUE]
        pw.machine_speed[side] = sp[SK.P_MACHINE_RATIO] * sp[SK.P_GEAR_RATIO] * omega[side]
        pw.machine_cmd[side] = control[L.C_MACHINE + side]
    HK.hybrid_derivatives(model.hybrid, batt, pw.machine_speed, pw.machine_cmd, pw.machine_q,
                          d_batt, pw.hyb_out)
    for side in range(2):
        pw.shaft_state[0] = omega[side]
        SK.shaft_derivatives(sp, pw.shaft_state, q_engine[side], pw.machine_q[side],
                             q_prop[side], pw.shaft_d, pw.shaft_out[side])
        d_omega[side] = pw.shaft_d[0]


@njit
def _pose_rates(sk, rot, out):
    """Earth-frame pose rates d(x, y, z, phi, theta, psi)/dt of a seakeeping state into ``out``.

    R nu and the Euler-angle rates (the perturbation velocity with no reference speed);
    ``rot`` (3, 3) is scratch for R.
    """
    rotation_matrix(sk[SL.S_ROLL], sk[SL.S_PITCH], sk[SL.S_YAW], rot)
    perturbation_velocity(sk, 0.0, rot, out)


@njit
def _propeller_loads(model, pw, u):
    """Each propeller's loads at the shaft speeds in ``pw.omega`` (waves from _wave_points)."""
    for side in range(2):
        n = pw.omega[side] / (2.0 * math.pi)
        PK.propeller_forces(model.prop[side], u, n, pw.eta[side], pw.hub[side, 2],
                            pw.prop_out[side])
        pw.thrust[side] = pw.prop_out[side, PK.O_HULL_THRUST]
        for k in range(PK.N_OUTPUTS):
            pw.prop_out0[side, k] = pw.prop_out[side, k]


@njit(inline="always")
def _propulsion_substep(model, pw, state, control, t, h, u):
    """Governors, engines, shafts and battery over one sub-step ``h`` [s] from time ``t``.

    The propellers see the surge speed ``u`` and the waves and hub positions in ``pw`` (of the
    sub-step's start), and their loads at the shaft speeds of the start are those of
    :func:`_propeller_loads` there (``pw.prop_out``); the fuel burnt is added to
    ``pw.fuel_acc``.
    """
    idx = model.idx
    ctl = model.ctl
    omega = pw.omega
    n_e = idx[L.I_N_ENGINE]
    gear = model.shaft[SK.P_GEAR_RATIO]
    ramp = 1.0
    if t >= ctl[L.K_RAMP_START]:
        ramp = ctl[L.K_RAMP_RATIO]
    for side in range(2):
        omega_e = gear * omega[side]
        setpoint = ctl[L.K_SETPOINT] * ramp + control[L.C_SETPOINT + side]
        g0 = idx[L.I_GOVERNOR + side]
        GK.governor_step(model.governor, state[g0:g0 + GK.G_N_STATES], setpoint, omega_e,
                         state[idx[L.I_P_CHARGE + side]], h, pw.gov_out[side])
        fuel = pw.gov_out[side, GK.G_OUT_RACK] * model.engine[EL.P_MF_FULL]
        e0 = idx[L.I_ENGINE + side]
        engine_advance(model.engine, model.engine_cycle, state[e0:e0 + n_e], h, omega_e, fuel,
                       pw.eng_out[side])
        pw.q_engine[side] = pw.eng_out[side, EL.O_TORQUE]
        state[idx[L.I_P_CHARGE + side]] = pw.eng_out[side, EL.O_P_IM]
        pw.fuel_acc[side] += pw.eng_out[side, EL.O_FUEL_RATE] * h
    # shafts and battery by Heun
    b0 = idx[L.I_BATTERY]
    batt = state[b0:b0 + N_BATTERY_STATES]
    _shaft_rates(model, omega, batt, pw, control, pw.q_engine, pw.q_prop, pw.d_omega,
                 pw.d_batt)
    for side in range(2):
        pw.omega_pred[side] = omega[side] + h * pw.d_omega[side]
        pw.m_torque0[side] = pw.machine_q[side]
    for k in range(N_BATTERY_STATES):
        pw.batt_pred[k] = batt[k] + h * pw.d_batt[k]
    for k in range(HK.N_OUTPUTS):
        pw.hyb_out0[k] = pw.hyb_out[k]
    _propellers_at(model, pw.omega_pred, u, pw)
    _shaft_rates(model, pw.omega_pred, pw.batt_pred, pw, control, pw.q_engine, pw.q_prop2,
                 pw.d_omega2, pw.d_batt2)
    for side in range(2):
        # propeller energy over the sub-step by the trapezoidal rule of the two Heun stages
        pw.energy_acc[side] += 0.5 * h * (pw.q_prop[side] * omega[side]
                                          + pw.q_prop2[side] * pw.omega_pred[side])
        state[idx[L.I_SHAFT + side]] = omega[side] + 0.5 * h * (pw.d_omega[side]
                                                                + pw.d_omega2[side])
    pw.energy_acc[2] += 0.5 * h * (pw.hyb_out0[HK.O_BATTERY_POWER]
                                   + pw.hyb_out[HK.O_BATTERY_POWER])
    for k in range(N_BATTERY_STATES):
        batt[k] += 0.5 * h * (pw.d_batt[k] + pw.d_batt2[k])


@njit(inline="always")
def _motion_phasors(model, sea, scr, ph, dt):
    """The motion step's phasors into ``scr.wave_ph`` rows 0-3, from the plant's ``ph``.

    Those at t (rows 0, 1 of ``ph``) and the rotation to the next stage's time (RK4: t + dt/2,
    rows 4, 5; Heun: t + dt, computed here).
    """
    wph = scr.wave_ph
    rk4 = model.sk.params[SL.P_METHOD] == SL.RK4
    for k in range(ph.shape[1]):
        wph[0, k] = ph[0, k]
        wph[1, k] = ph[1, k]
        if rk4:
            wph[2, k] = ph[4, k]
            wph[3, k] = ph[5, k]
    if not rk4:
        rotation_factors(sea.omega, dt, wph[2], wph[3])


@njit
def plant_step(model, sea, scr, pw, state, memory, control, out):
    """Advance one ship's plant state over one outer step (see the module docstring).

    Parameters
    ----------
    model : PlantModel
        Shared arrays (:mod:`physics.plant.model`).
    sea : SeaArrays
        This ship's sea (grid components, phased diffraction).
    scr : Scratch
        Seakeeping work arrays of this ship.
    pw : PlantWork
        Plant work arrays of this ship.
    state : ndarray (n_state,)
        The ship's flat state (offsets in ``model.idx``), advanced in place.
    memory : ndarray
        Radiation convolution memory of this ship.
    control : ndarray (N_CONTROLS,)
        PTO/PTI torque commands [N m] and setpoint offsets [rad/s].
    out : ndarray (N_OUTPUTS,)
        Outputs of the step. At its end: the ship's motions, the propeller and engine speeds.
        Over the last propulsion sub-step: the engine's torque, power, fuel rate, SFOC and
        temperatures (its means) and the governor's rack, setpoint and limiter flags. At the
        start of the last propulsion sub-step (the values that sub-step integrates with): the
        propeller forces (thrust, torque, J, h/R, beta), the PTO/PTI machines (command, torque,
        curtailment, flags, electric power) and the battery (SOC, power, limits, stored
        energy). Summed over the step: the fuel burnt and the propeller and battery energies.
        (With one propulsion sub-step, "last sub-step" is the whole step.)
    """
    idx = model.idx
    ctl = model.ctl
    dt = ctl[L.K_DT]
    m = int(ctl[L.K_SUBSTEPS])
    h = dt / m
    t = state[idx[L.I_TIME]]
    sk = state[idx[L.I_SK]:idx[L.I_SK] + idx[L.I_N_SK]]
    pose = sk[0:6]
    u0 = sk[SL.S_U]
    for side in range(2):
        pw.omega[side] = state[idx[L.I_SHAFT + side]]
    for k in range(6):
        pw.pose0[k] = pose[k]
    _pose_rates(sk, pw.rot, pw.rate0)
    # 1-3: the hull thrust held over the motion step is the propellers' thrust at its midpoint,
    # with the pose predicted from the start's pose and rates (second-order accurate in dt for
    # the thrust's mean over the step) and the shaft speeds and surge speed of the start
    for k in range(6):
        pw.pose_sub[k] = pose[k] + 0.5 * dt * pw.rate0[k]
    # the phasors at t (rows 0, 1 of pw.ph), and by rotation at the midpoint
    ph = pw.ph
    component_phasors(sea.amp, sea.omega, sea.k, sea.phase, sea.cmu, t, 0.0, ph[0], ph[1])
    _phasor_rotations(sea, pw, h, 0.5 * dt)
    rotate_phasors(ph[0], ph[1], ph[4], ph[5], pw.c_re, pw.c_im)
    _wave_points(model, sea, pw, pw.pose_sub)
    _propeller_loads(model, pw, u0)
    _motion_phasors(model, sea, scr, ph, dt)
    seakeeping_step_phased(model.sk, sea, scr, memory, t, sk, pw.thrust, pw.sk_out)
    u1 = sk[SL.S_U]
    if m > 1:
        _pose_rates(sk, pw.rot, pw.rate1)
    # 4-5: the propulsion chain in m sub-steps; the pose within the motion step by cubic
    # Hermite interpolation of the pose and its rates at both ends, the surge speed linearly
    for k in range(2):
        pw.fuel_acc[k] = 0.0
    for k in range(3):
        pw.energy_acc[k] = 0.0
    for j in range(m):
        tj = t + j * h
        uj = u0
        if j == 0:
            for k in range(pw.c_re.shape[0]):
                pw.c_re[k] = ph[0, k]
                pw.c_im[k] = ph[1, k]
            _wave_points(model, sea, pw, pw.pose0)
            _propeller_loads(model, pw, u0)
        else:
            s = j / m
            h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s)
            h10 = s * (1.0 - s) * (1.0 - s) * dt
            h01 = s * s * (3.0 - 2.0 * s)
            h11 = -s * s * (1.0 - s) * dt
            for k in range(6):
                pw.pose_sub[k] = (h00 * pw.pose0[k] + h10 * pw.rate0[k] + h01 * pose[k]
                                  + h11 * pw.rate1[k])
            uj = u0 + s * (u1 - u0)
            # from t + (j - 1) h to t + j h
            rotate_phasors(pw.c_re, pw.c_im, ph[2], ph[3], pw.c_re, pw.c_im)
            _wave_points(model, sea, pw, pw.pose_sub)
            for side in range(2):
                pw.omega[side] = state[idx[L.I_SHAFT + side]]
            _propeller_loads(model, pw, uj)
        _propulsion_substep(model, pw, state, control, tj, h, uj)
    state[idx[L.I_TIME]] = t + dt
    write_outputs(model, sk, pw, state, control, dt, out)


@njit
def side_status(eo, po, omega_e, ctl):
    """Status code of one side's engine and propeller.

    :data:`physics.plant.layout.ST_OK`, or why the plant left its envelope: engine model
    failure, stall, overspeed trip, turbocharger overspeed, windmilling (negative propeller
    torque).
    """
    if eo[EL.O_STATUS] != 0.0:
        return L.ST_ENGINE
    if omega_e < ctl[L.K_STALL_SPEED]:
        return L.ST_STALL
    if omega_e > ctl[L.K_TRIP_SPEED]:
        return L.ST_OVERSPEED
    if eo[EL.O_TC_SPEED] > ctl[L.K_TC_TRIP]:
        return L.ST_TC_OVERSPEED
    if po[PK.O_TORQUE] < 0.0:
        return L.ST_WINDMILLING
    return L.ST_OK


@njit
def write_outputs(model, sk, pw, state, control, dt, out):
    """Fill the output vector and the status code from the state and the work arrays.

    The step's last act; also used to show an episode's initial state.
    """
    idx = model.idx
    ctl = model.ctl
    out[L.O_X] = sk[SL.S_X]
    out[L.O_Z] = sk[SL.S_Z]
    out[L.O_ROLL] = sk[SL.S_ROLL]
    out[L.O_PITCH] = sk[SL.S_PITCH]
    out[L.O_YAW] = sk[SL.S_YAW]
    out[L.O_U] = sk[SL.S_U]
    # earth-frame heave velocity: third row of R times the body velocity
    cf, sf = math.cos(sk[SL.S_ROLL]), math.sin(sk[SL.S_ROLL])
    ct, st = math.cos(sk[SL.S_PITCH]), math.sin(sk[SL.S_PITCH])
    out[L.O_W_HEAVE] = -st * sk[SL.S_U] + ct * sf * sk[SL.S_V] + ct * cf * sk[SL.S_W]
    out[L.O_P] = sk[SL.S_P]
    out[L.O_Q] = sk[SL.S_Q]
    out[L.O_ETA_BOW] = pw.eta[2]
    out[L.O_ETA_CG] = pw.eta[3]
    out[L.O_WET] = pw.sk_out[SL.O_WET]
    out[L.O_SK_STATUS] = pw.sk_out[SL.O_STATUS]
    status = L.ST_OK
    if pw.sk_out[SL.O_STATUS] == SL.STATUS_CAPSIZE:
        status = L.ST_CAPSIZE
    elif pw.sk_out[SL.O_STATUS] == SL.STATUS_NONFINITE:
        status = L.ST_NONFINITE
    gear = model.shaft[SK.P_GEAR_RATIO]
    for side in range(2):
        o = side_column(0, side)          # the start of this side's output block
        po = pw.prop_out0[side]
        eo = pw.eng_out[side]
        go = pw.gov_out[side]
        out[o + L.S_THRUST] = po[PK.O_THRUST]
        out[o + L.S_HULL_THRUST] = po[PK.O_HULL_THRUST]
        out[o + L.S_PROP_TORQUE] = po[PK.O_TORQUE]
        out[o + L.S_PROP_REV] = state[idx[L.I_SHAFT + side]] / (2.0 * math.pi)
        out[o + L.S_J] = po[PK.O_J]
        out[o + L.S_H_OVER_R] = po[PK.O_H_OVER_R]
        out[o + L.S_BETA_T] = po[PK.O_BETA_T]
        out[o + L.S_ETA_PROP] = pw.eta[side]
        omega_e = gear * state[idx[L.I_SHAFT + side]]
        out[o + L.S_ENGINE_SPEED] = omega_e
        out[o + L.S_ENGINE_TORQUE] = eo[EL.O_TORQUE]
        out[o + L.S_ENGINE_POWER] = eo[EL.O_POWER]
        out[o + L.S_FUEL_RATE] = eo[EL.O_FUEL_RATE]
        out[o + L.S_SFOC] = eo[EL.O_SFOC]
        out[o + L.S_P_CHARGE] = eo[EL.O_P_IM]
        out[o + L.S_T_EXH] = eo[EL.O_T_EXH]
        out[o + L.S_TC_SPEED] = eo[EL.O_TC_SPEED]
        out[o + L.S_C_FLOW_CORR] = eo[EL.O_C_FLOW_CORR]
        out[o + L.S_C_PR] = eo[EL.O_C_PR]
        out[o + L.S_SURGE_MARGIN] = eo[EL.O_SURGE_MARGIN]
        out[o + L.S_AFR] = eo[EL.O_AFR]
        out[o + L.S_RACK] = go[GK.G_OUT_RACK]
        out[o + L.S_SETPOINT] = go[GK.G_OUT_SETPOINT]
        out[o + L.S_SMOKE] = go[GK.G_OUT_SMOKE_ACTIVE]
        out[o + L.S_TORQUE_LIM] = go[GK.G_OUT_TORQUE_ACTIVE]
        out[o + L.S_MACHINE_CMD] = pw.hyb_out0[HK.O_COMMAND + side]
        out[o + L.S_MACHINE_TORQUE] = pw.m_torque0[side]
        out[o + L.S_MACHINE_CURTAIL] = pw.hyb_out0[HK.O_CURTAILMENT + side]
        out[o + L.S_MACHINE_FLAGS] = pw.hyb_out0[HK.O_FLAGS + side]
        out[o + L.S_MACHINE_POWER] = pw.hyb_out0[HK.O_ELECTRIC_POWER + side]
        out[o + L.S_FUEL_USED] = pw.fuel_acc[side]
        out[o + L.S_PROP_ENERGY] = pw.energy_acc[side]
        if status == L.ST_OK:
            status = side_status(eo, po, omega_e, ctl)
    out[L.B_SOC] = pw.hyb_out0[HK.O_SOC]
    out[L.B_POWER] = pw.hyb_out0[HK.O_BATTERY_POWER]
    out[L.B_HOTEL_UNSERVED] = pw.hyb_out0[HK.O_HOTEL_UNSERVED]
    out[L.B_DISCHARGE_LIMIT] = pw.hyb_out0[HK.O_DISCHARGE_LIMIT]
    out[L.B_CHARGE_LIMIT] = pw.hyb_out0[HK.O_CHARGE_LIMIT]
    out[L.B_STORED] = pw.hyb_out0[HK.O_BATTERY + 4]
    out[L.B_ENERGY] = pw.energy_acc[2]
    if status == L.ST_OK:
        for k in range(out.shape[0] - 1):
            if not math.isfinite(out[k]):
                status = L.ST_NONFINITE
    out[L.O_STATUS] = status


@njit
def plant_step_batch(model, seas, scrs, pws, states, memories, controls, outs, active):
    """:func:`plant_step` for N ships in one call.

    ``seas``, ``scrs`` and ``pws`` are tuples of per-ship namedtuples (same types); ``states``,
    ``memories``, ``controls`` and ``outs`` have a leading ship axis; ships whose ``active`` is
    False are left as they are. The loop over ships is serial: numba's parallel loops cannot
    take the namedtuples of arrays the kernels use (a limitation of its gufunc wrapper), so the
    batch gains from one compiled call per step instead of N Python calls, not from threads.
    """
    for i in range(states.shape[0]):
        if active[i]:
            plant_step(model, seas[i], scrs[i], pws[i], states[i], memories[i], controls[i],
                       outs[i])



@njit
def run_plant(model, sea, scr, pw, state, memory, control, n_steps, every, rec, n_rec0, out):
    """Advance ``n_steps`` outer steps with constant ``control``; record every ``every`` steps.

    Rows ``n_rec0, n_rec0 + 1, ...`` of ``rec`` (n_rec, N_OUTPUTS) receive the outputs, with
    the fuel burnt summed over the recording interval. Stops at the first non-ok status (that
    step is recorded). Returns (steps done, rows written).
    """
    fuel_p = 0.0
    fuel_s = 0.0
    row = n_rec0
    for k in range(n_steps):
        plant_step(model, sea, scr, pw, state, memory, control, out)
        fuel_p += out[FUEL_PORT]
        fuel_s += out[FUEL_STBD]
        stop = out[L.O_STATUS] != L.ST_OK
        if (k + 1) % every == 0 or stop:
            if row < rec.shape[0]:
                for j in range(out.shape[0]):
                    rec[row, j] = out[j]
                rec[row, FUEL_PORT] = fuel_p
                rec[row, FUEL_STBD] = fuel_s
                row += 1
            fuel_p = 0.0
            fuel_s = 0.0
        if stop:
            return k + 1, row
    return n_steps, row
