"""Mean-value engine kernel: the cycle model's receivers and turbocharger, cylinders as maps.

The cylinders are replaced by three maps generated from the crank-angle model
(:mod:`physics.engine.mapgen`) on a uniform grid of relative speed ``omega / omega_rated``,
relative fuel ``m_f / m_f,rated``, charge-air pressure and exhaust/charge-air pressure ratio:

- volumetric efficiency ``eta_v`` (air delivered through the inlet valves per cycle over
  ``rho_im V_d``, scavenging air included),
- net indicated efficiency, stored as net indicated mean effective pressure
  ``imep = eta_i m_f LHV / V_d`` (it interpolates linearly through zero fuel, where eta_i
  itself is undefined),
- cylinder-outlet temperature ``T_exh`` (enthalpy mean of the gas leaving the cylinders).

Mass and energy flows between cylinders and receivers are those averaged over a cycle; the heat
to the walls is what closes the cylinders' energy balance. The fuel command reaches the maps
through a first-order lag whose time constant is the mean delay of the crank-angle model (half
a firing interval to the next inlet closing, then inlet closing to about 40 deg after TDC).

The excess air ratio output ``O_LAMBDA`` of this model is the air *delivered* through the inlet
valves per cycle (``eta_v``, scavenging air included) over ``m_f AFR_st``; the crank-angle model
reports the air *trapped* at inlet closing (fresh air plus the unburnt air of the residual gas,
the scavenging air that blows through to the exhaust not counted). The two agree to about 1 % on
the default engine (2.62 against 2.65 at MCR), but they are not the same quantity.

Integration: the receivers, the turbocharger and the accumulators advance by Heun's method
(second order) in equal sub-steps of at most ``P_MV_SUBSTEP`` (0.02 s by default) with the
crank speed and the fuel command held over the outer step; the fuel lag is integrated exactly
for the held command. Against the converged solution (1 ms sub-steps), the brake-power standard
deviation in head seas Hs 6.5 m is within 0.03 % at 0.02 s and 0.15 % at 0.05 s, where explicit
Euler steps were 0.4 % (0.01 s) and 2 % (0.05 s) below it
(``tests/physics/test_engine_substep.py``).
"""

from __future__ import annotations

import math

import numpy as np

from physics._jit import njit
from physics.engine.cycle_kernels import (
    friction_mep,
    receiver_state,
    turbocharger_step,
    write_receiver_outputs,
)
from physics.engine.gas import gas_h
from physics.engine.layout import (
    A_CYL_IN,
    A_CYL_OUT,
    A_CYL_OUT_ENTH,
    A_FRICTION,
    A_FUEL_ENERGY,
    A_FUEL_MASS,
    A_IND_WORK,
    A_TIME,
    A_UNBURNT,
    A_WALL_HEAT,
    N_ACC,
    N_MV_F,
    N_MV_N,
    N_MV_P,
    N_MV_R,
    O_FRICTION_TORQUE,
    O_IND_TORQUE,
    O_P_MAX,
    O_STATUS,
    O_T_EXH,
    O_T_EXH_FILT,
    O_TORQUE,
    P_AFR_ST,
    P_EXH_FILTER_TAU,
    P_LHV,
    P_MF_RATED,
    P_MV_DF,
    P_MV_DN,
    P_MV_DP,
    P_MV_DR,
    P_MV_F0,
    P_MV_FUEL_DELAY,
    P_MV_N0,
    P_MV_P0,
    P_MV_R0,
    P_MV_SUBSTEP,
    P_NCYL,
    P_OMEGA_RATED,
    P_V_EM,
    P_V_IM,
    P_VD,
    S_ACC,
    S_EM_F,
    S_EM_M,
    S_EM_U,
    S_IM_F,
    S_IM_M,
    S_IM_U,
    S_LAMBDA,
    S_MV_FUEL,
    S_TC_OMEGA,
    S_TEXH_FILT,
    S_TORQUE_LAST,
    T_MV_ETAV,
    T_MV_IMEP,
    T_MV_TEXH,
)

__all__ = ["engine_mv_advance", "mv_maps_at"]


@njit
def _frac(v, v0, dv, n):
    f = (v - v0) / dv
    if not f >= 0.0:  # also NaN: stay inside the table
        f = 0.0
    if f > n - 1.000001:
        f = n - 1.000001
    i = int(f)
    return i, f - i


@njit
def mv_maps_at(params, n_rel, f_rel, p_im, ratio):
    """Quadrilinear map values at a point: eta_v [-], net imep [Pa], T_exh [K].

    ``n_rel`` relative speed [-], ``f_rel`` relative fuel [-], ``p_im`` charge-air pressure
    [Pa], ``ratio`` exhaust/charge-air pressure ratio [-]; clamped to the grid.
    """
    i, wi = _frac(n_rel, params[P_MV_N0], params[P_MV_DN], N_MV_N)
    j, wj = _frac(f_rel, params[P_MV_F0], params[P_MV_DF], N_MV_F)
    k, wk = _frac(p_im, params[P_MV_P0], params[P_MV_DP], N_MV_P)
    m, wm = _frac(ratio, params[P_MV_R0], params[P_MV_DR], N_MV_R)
    ev = 0.0
    im = 0.0
    te = 0.0
    for a in range(2):
        ca = wi if a else 1.0 - wi
        for b in range(2):
            cb = ca * (wj if b else 1.0 - wj)
            for c in range(2):
                cc = cb * (wk if c else 1.0 - wk)
                base = (((i + a) * N_MV_F + j + b) * N_MV_P + k + c) * N_MV_R + m
                w0 = cc * (1.0 - wm)
                w1 = cc * wm
                ev += w0 * params[T_MV_ETAV + base] + w1 * params[T_MV_ETAV + base + 1]
                im += w0 * params[T_MV_IMEP + base] + w1 * params[T_MV_IMEP + base + 1]
                te += w0 * params[T_MV_TEXH + base] + w1 * params[T_MV_TEXH + base + 1]
    return ev, im, te


@njit(inline="always")
def _mv_substep(params, state, h, omega, fuel):
    afr = params[P_AFR_ST]
    p_im, t_im, x_im, r_im = receiver_state(state[S_IM_M], state[S_IM_U], state[S_IM_F],
                                            params[P_V_IM], afr)
    p_em, t_em, x_em, _ = receiver_state(state[S_EM_M], state[S_EM_U], state[S_EM_F],
                                         params[P_V_EM], afr)
    fr_im = state[S_IM_F] / state[S_IM_M]
    fr_em = state[S_EM_F] / state[S_EM_M]
    etav, imep, texh = mv_maps_at(params, omega / params[P_OMEGA_RATED],
                                  fuel / params[P_MF_RATED], p_im, p_em / p_im)
    cyc = params[P_NCYL] * omega / (4.0 * math.pi)   # cylinder cycles per second
    m_air = etav * p_im / (r_im * t_im) * params[P_VD] * cyc
    m_f = fuel * cyc
    burnable = min(m_f, m_air * (1.0 - x_im) / afr)
    m_ex = m_air + m_f
    f_ex = m_air * fr_im + burnable
    x_ex = min(f_ex * (1.0 + afr) / m_ex, 1.0) if m_ex > 0.0 else 0.0
    h_im = gas_h(t_im, x_im)
    h_ex = gas_h(texh, x_ex)
    p_ind = imep * params[P_VD] * cyc
    lhv = params[P_LHV]
    acc = S_ACC
    q_wall = burnable * lhv + m_air * h_im - m_ex * h_ex - p_ind
    state[S_IM_M] -= m_air * h
    state[S_IM_U] -= m_air * h_im * h
    state[S_IM_F] -= m_air * fr_im * h
    state[S_EM_M] += m_ex * h
    state[S_EM_U] += m_ex * h_ex * h
    state[S_EM_F] += f_ex * h
    state[acc + A_FUEL_MASS] += m_f * h
    state[acc + A_FUEL_ENERGY] += m_f * lhv * h
    state[acc + A_UNBURNT] += (m_f - burnable) * lhv * h
    state[acc + A_IND_WORK] += p_ind * h
    state[acc + A_FRICTION] += friction_mep(params, omega) * params[P_VD] * cyc * h
    state[acc + A_WALL_HEAT] += q_wall * h
    state[acc + A_CYL_IN] += m_air * h
    state[acc + A_CYL_OUT] += m_ex * h
    state[acc + A_CYL_OUT_ENTH] += m_ex * h_ex * h
    state[acc + A_TIME] += h
    turbocharger_step(params, state, h, p_im, t_im, p_em, t_em, x_em, fr_em)
    # delivered air (scavenging included), not the trapped air of the cycle model: see above
    air_per_cycle = m_air / cyc if cyc > 0.0 else 0.0
    state[S_LAMBDA] = air_per_cycle / (fuel * afr) if fuel > 0.0 else 10.0
    return imep, texh


# the states Heun's method averages: the receivers (S_IM_M .. S_EM_F), the excess air ratio the
# sub-steps write, and the accumulators (the turbocharger's speed apart)
_N_DYN = S_TC_OMEGA
_N_HEUN = _N_DYN + 1 + N_ACC


@njit(inline="always")
def _heun_index(i):
    """State index of entry ``i`` of the states Heun's method averages."""
    if i < _N_DYN:
        return i
    if i == _N_DYN:
        return S_LAMBDA
    return S_ACC + i - _N_DYN - 1


@njit
def engine_mv_advance(params, state, dt, omega, fuel, out):
    """Advance the mean-value engine over one outer step (same interface as the cycle model).

    Parameters
    ----------
    params : float64 array (N_PARAMS,)
        Engine parameters with mean-value maps (``P_MV_OK = 1``).
    state : float64 array (N_STATES_MV,)
        State slice (layout ``S_*``, ``A_*``), updated in place.
    dt : float
        Outer step [s], split into sub-steps of at most ``P_MV_SUBSTEP``.
    omega : float
        Crankshaft speed [rad/s].
    fuel : float
        Fuel per cylinder and cycle [kg].
    out : float64 array (N_OUTPUTS,)
        Outputs (layout ``O_*``).
    """
    if not omega > 0.0:
        out[O_STATUS] = 2.0
        return
    nsub = int(math.ceil(dt / params[P_MV_SUBSTEP] - 1e-9))
    if nsub < 1:
        nsub = 1
    h = dt / nsub
    imep_sum = 0.0
    texh_sum = 0.0
    # first-order lag with the time constant of the mean fuel delay, exact for the command
    # held over the step
    decay = math.exp(-h * omega / (params[P_MV_FUEL_DELAY] * math.pi / 180.0))
    start = np.empty(_N_HEUN)
    for _ in range(nsub):
        # Heun: s1 = s0 + h f(s0), s2 = s1 + h f(s1) by two Euler sub-steps, then
        # s0 + h (f(s0) + f(s1)) / 2 = (s0 + s2) / 2 for the integrated states and the
        # accumulators (for the turbocharger of its speed squared); the fuel lag of the
        # sub-step's start, then of its end
        f0 = state[S_MV_FUEL]
        f1 = fuel + (f0 - fuel) * decay
        for i in range(_N_HEUN):
            start[i] = state[_heun_index(i)]
        w0 = state[S_TC_OMEGA]
        # the two Euler sub-steps at one call site (the sub-step is inlined: one copy of it
        # to compile)
        for e in range(2):
            imep_e, texh_e = _mv_substep(params, state, h, omega, f0 if e == 0 else f1)
            imep_sum += 0.5 * imep_e
            texh_sum += 0.5 * texh_e
        for i in range(_N_HEUN):
            j = _heun_index(i)
            state[j] = 0.5 * (start[i] + state[j])
        # the turbocharger step advances the rotor's kinetic energy J omega^2 / 2 (exact
        # energy bookkeeping): Heun's mean is that of omega^2
        w2 = state[S_TC_OMEGA]
        state[S_TC_OMEGA] = math.sqrt(0.5 * (w0 * w0 + w2 * w2))
        state[S_MV_FUEL] = f1
    # means over the step: the brake torque is the indicated work of the sub-steps (as the
    # accumulators count it) over omega dt; the outlet temperature the sub-steps' mean (their
    # mass flows differ by far less than the temperatures' spread within a step)
    imep = imep_sum / nsub
    texh = texh_sum / nsub
    ti = imep * params[P_VD] * params[P_NCYL] / (4.0 * math.pi)
    tf = friction_mep(params, omega) * params[P_VD] * params[P_NCYL] / (4.0 * math.pi)
    state[S_TORQUE_LAST] = ti - tf
    out[O_TORQUE] = ti - tf
    out[O_IND_TORQUE] = ti
    out[O_FRICTION_TORQUE] = tf
    out[O_T_EXH] = texh
    tau = params[P_EXH_FILTER_TAU]
    state[S_TEXH_FILT] += (texh - state[S_TEXH_FILT]) * min(dt / tau, 1.0)
    out[O_T_EXH_FILT] = state[S_TEXH_FILT]
    out[O_P_MAX] = 0.0
    write_receiver_outputs(params, state, fuel, omega, out)
