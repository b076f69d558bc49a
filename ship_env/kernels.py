"""The environments' numba kernels: one control interval of N ships in one call.

:func:`batch_interval` advances every active ship of a batch by ``n_sub`` plant steps
(:func:`physics.plant.kernels.plant_step`, the same coupled step the simulator uses), sums the
reward parts over the interval and writes the observations. The single environment calls it
with a batch of one, so the single and the vector environment run the same compiled code and
give the same trajectories bit for bit.

Layouts (per ship):

- ``rp`` (N_R,) reward parameters ``R_*`` (shared by all ships);
- ``aux`` (N_AUX,) env-side state ``X_*``: moving means (time constant of the reward's load
  part) of each engine's brake power [W], engine speed [rad/s] and propeller torque [N m], the
  episode's SOC target, the wave load's moving mean square per side [W^2] and the plant steps
  since the reset;
- ``acc`` (N_ACC,) interval results ``A_*``: the reward parts, the reward, fuel, means, flags.

The ships' sea, seakeeping scratch and plant work come as one triple ``ships`` of stacked
namedtuples (:mod:`physics.plant.stack`: the per-ship types with a leading ship axis, the
Froude-Krylov scratch with one row shared by the ships, or one per thread), from which
:func:`physics.plant.stack.ship_view` takes each ship's own: one compiled kernel serves any
batch size. The other arguments come in three bundles:
:class:`BatchArrays` (the per-ship arrays, a leading ship axis), :class:`ObservationSpec` (what
is observed and how it is scaled, shared) and :class:`ObservationScratch` (work arrays only).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from physics._jit import njit, njit_parallel, prange
from physics.hybrid.fuel_equivalent import battery_fuel
from physics.plant import layout as L
from physics.plant.kernels import plant_step
from physics.plant.signals import side_column
from physics.plant.stack import ship_view
from physics.seakeeping import layout as SL
from physics.waves.grid_kernels import component_phasors, grid_elevation

__all__ = ["batch_interval", "batch_interval_parallel", "ship_interval",
           "observe", "apply_actions", "BatchArrays", "ObservationSpec", "ObservationScratch",
           "observation_scratch"]

# --- reward parameters (rp) ----------------------------------------------------------------------
R_W_LOAD = 0        # weight of the load-fluctuation part [-]
R_W_FUEL = 1        # weight of the fuel part [-]
R_W_SOC = 2         # weight of the SOC part [-]
R_W_LIMITS = 3      # weight of the limit terms [-]
R_TERMINATION = 4   # penalty of a terminating step [-]
R_LOAD_SCALE = 5    # power fluctuation that costs 1 [W]
R_ALPHA = 6         # moving-mean gain per plant step, dt / tau [-]
R_FUEL_REF = 7      # calm-water fuel of both engines per plant step [kg]
R_SOC_TARGET = 8    # configured SOC target (NaN: each episode's initial SOC) [-]
R_SOC_HALF = 9      # half the allowed SOC range [-]
R_SOC_MIN = 10      # [-]
R_SOC_MAX = 11      # [-]
R_P_MCR = 12        # engine rated brake power [W]
R_Q_MACHINE = 13    # machine rated torque [N m]
R_TERM_SOC = 14     # 1: terminate when the SOC leaves [min, max]
R_FUEL_EQ = 15      # fuel equivalent of battery energy drawn [kg/J] (calm SFOC / eta_gen)
R_FUEL_EQ_CHG = 16  # fuel equivalent of battery energy stored [kg/J] (calm SFOC x eta_motor)
R_PROP_REF = 17     # calm-water propeller energy of both shafts per plant step [J]
R_W_SOC_PRICE = 18  # weight of the SOC potential's change (the SOC price) [-]
R_LOAD_RELATIVE = 19  # 1: the load part relative to the wave load (X_D_VAR), 0: to R_LOAD_SCALE
R_BETA = 20         # least gain of the wave load's moving mean square per plant step [-]
R_LOAD_FLOOR = 21   # added to the wave load's mean square in the relative load part [W^2]
N_R = 22

# --- env-side state (aux) ---------------------------------------------------------------------
X_P_MEAN = 0        # + side: moving mean of the brake power [W]
X_W_MEAN = 2        # + side: moving mean of the engine speed [rad/s]
X_Q_MEAN = 4        # + side: moving mean of the propeller torque [N m]
X_SOC_TARGET = 6    # the episode's SOC target of the reward's SOC part [-]
X_D_VAR = 7         # + side: moving mean square of the wave load, the propeller power's
#                     fluctuation (Q_prop - its moving mean) x 2 pi n [W^2]
X_N = 9             # plant steps since the reset (the wave load's mean square starts as a
#                     plain mean: gain max(R_BETA, 1 / (n + 1)))
N_AUX = 10

# --- interval results (acc) --------------------------------------------------------------------
A_LOAD = 0          # reward part: - w mean over steps and sides of ((P - P_mean) / scale)^2
A_FUEL = 1          # reward part: - w (specific fuel per propeller energy / calm-water one - 1)
A_SOC = 2           # reward part: - w d^2 - w_price (d^2 - d0^2), d = (SOC - target) / half
A_LIMITS = 3        # reward part: - w (overload + curtailment + SOC out of range) - penalty
A_REWARD = 4        # ((A_LOAD + A_FUEL) + A_SOC) + A_LIMITS
A_FUEL_KG = 5       # fuel burnt by both engines over the interval [kg]
A_POWER = 6         # + side: mean brake power over the interval [W]
A_OVERLOAD = 8      # mean over steps of sum_side max(0, P / MCR - 1) [-]
A_CURTAIL = 9       # mean over steps of sum_side |curtailed torque| / rated torque [-]
A_SOC_OUT = 10      # 1 when the SOC is outside its limits at the end of the interval
A_STEPS = 11        # plant steps done (< n_sub when the plant failed)
A_STATUS = 12       # plant status code (layout.ST_*)
A_TERMINATED = 13   # 1: the episode ends (plant failure, or SOC out of range if configured)
A_BATTERY_FUEL = 14  # fuel equivalent of the battery's terminal energy over the interval [kg]
#                     (physics.hybrid.fuel_equivalent; > 0 drawn, < 0 stored)
N_ACC = 15


class BatchArrays(NamedTuple):
    """The per-ship arrays of a batch, each with a leading ship axis (N, ...)."""

    states: np.ndarray    # (N, n_state) flat plant states
    memories: np.ndarray  # (N, n_memory) radiation memories
    controls: np.ndarray  # (N, N_CONTROLS) physical controls
    outs: np.ndarray      # (N, N_OUTPUTS) last plant outputs
    aux: np.ndarray       # (N, N_AUX) env-side state X_*
    accs: np.ndarray      # (N, N_ACC) interval results A_*
    obs: np.ndarray       # (N, n_obs + n_preview) observations


class ObservationSpec(NamedTuple):
    """What is observed, shared by the ships (see :func:`observe`)."""

    src: np.ndarray       # (n_obs,) int64 output columns
    ref: np.ndarray       # (n_obs,) fixed references (unit of the output)
    mref: np.ndarray      # (n_obs,) int64 aux column of the moving-mean reference, or -1
    scale: np.ndarray     # (n_obs + n_preview,) scales
    clip: float           # observations are clipped to [-clip, clip]
    preview: np.ndarray   # (n_preview,) wave-preview distances ahead of the bow [m]


class ObservationScratch(NamedTuple):
    """Work arrays of the wave preview, per ship (only scratch: nothing is read back)."""

    c_re: np.ndarray      # (N, n_components)
    c_im: np.ndarray      # (N, n_components)
    px: np.ndarray        # (N, n_preview)
    py: np.ndarray        # (N, n_preview)
    eta: np.ndarray       # (N, n_preview)
    work: np.ndarray      # (N, 10, max(n_preview, 1))


def observation_scratch(n: int, n_components: int, n_preview: int) -> ObservationScratch:
    """Zeroed :class:`ObservationScratch` for ``n`` ships."""
    z = np.zeros
    m = n_preview
    return ObservationScratch(z((n, n_components)), z((n, n_components)), z((n, m)),
                              z((n, m)), z((n, m)), z((n, 10, max(m, 1))))


@njit
def apply_actions(a, mask, cols, scale, controls, clipped):
    """Clip the actions ``a`` (n, m) to [-1, 1] and write the controls of the ships of ``mask``.

    ``controls[i, cols[j]] = clip(a[i, j]) * scale[j]``; ``clipped`` (n,) says which rows had an
    entry outside [-1, 1]. Returns the flat index i * m + j of the first non-finite entry
    (nothing is written then), or -1.
    """
    n, m = a.shape
    for i in range(n):
        for j in range(m):
            if not math.isfinite(a[i, j]):
                return i * m + j
    for i in range(n):
        c = False
        for j in range(m):
            v = a[i, j]
            if v > 1.0:
                v = 1.0
                c = True
            elif v < -1.0:
                v = -1.0
                c = True
            if mask[i]:
                controls[i, cols[j]] = v * scale[j]
        clipped[i] = c
    return -1


@njit(inline="always")
def _load_scale(rp, aux, out, o, side):
    """The load part's scale [W] for ``side`` (output block ``o``), after the wave load's update.

    The wave load is the propeller power's fluctuation about the moving-mean torque; its mean
    square ``aux[X_D_VAR + side]`` is updated here (a plain mean over the first 1 / R_BETA
    steps, then a moving one).
    """
    w = (out[o + L.S_PROP_TORQUE] - aux[X_Q_MEAN + side]) * (2.0 * math.pi * out[o + L.S_PROP_REV])
    aux[X_D_VAR + side] += max(rp[R_BETA], 1.0 / (aux[X_N] + 1.0)) * (w * w - aux[X_D_VAR + side])
    if rp[R_LOAD_RELATIVE] != 0.0:
        return math.sqrt(aux[X_D_VAR + side] + rp[R_LOAD_FLOOR])
    return rp[R_LOAD_SCALE]


@njit(inline="always")
def ship_interval(model, sea, scr, pw, state, memory, control, n_sub, rp, aux, out, acc):
    """Advance one ship by ``n_sub`` plant steps with constant ``control`` (N_CONTROLS,).

    Writes the interval results into ``acc`` (``A_*``); updates ``aux`` (``X_*``) and leaves
    the last step's plant outputs in ``out``. Stops early at a non-ok plant status (that step
    is not counted in the means; it terminates the episode).
    """
    for k in range(N_ACC):
        acc[k] = 0.0
    load = 0.0
    fuel = 0.0
    over = 0.0
    curt = 0.0
    p0 = 0.0
    p1 = 0.0
    n_ok = 0
    status = L.ST_OK
    fuel_eq = 0.0
    e_prop = 0.0
    d0 = (out[L.B_SOC] - aux[X_SOC_TARGET]) / rp[R_SOC_HALF]     # at the interval start
    for _ in range(n_sub):
        plant_step(model, sea, scr, pw, state, memory, control, out)
        acc[A_STEPS] += 1.0
        status = int(out[L.O_STATUS])
        if status != L.ST_OK:
            break
        n_ok += 1
        # battery energy as fuel (physics.hybrid.fuel_equivalent)
        fuel_eq += battery_fuel(out[L.B_ENERGY], rp[R_FUEL_EQ], rp[R_FUEL_EQ_CHG])
        for side in range(2):
            o = side_column(0, side)          # the start of this side's output block
            e_prop += out[o + L.S_PROP_ENERGY]
            p = out[o + L.S_ENGINE_POWER]
            d = (p - aux[X_P_MEAN + side]) / _load_scale(rp, aux, out, o, side)
            load += d * d
            aux[X_P_MEAN + side] += rp[R_ALPHA] * (p - aux[X_P_MEAN + side])
            aux[X_W_MEAN + side] += rp[R_ALPHA] * (out[o + L.S_ENGINE_SPEED]
                                                   - aux[X_W_MEAN + side])
            aux[X_Q_MEAN + side] += rp[R_ALPHA] * (out[o + L.S_PROP_TORQUE]
                                                   - aux[X_Q_MEAN + side])
            fuel += out[o + L.S_FUEL_USED]
            x = p / rp[R_P_MCR] - 1.0
            if x > 0.0:
                over += x
            curt += abs(out[o + L.S_MACHINE_CURTAIL]) / rp[R_Q_MACHINE]
            if side == 0:
                p0 += p
            else:
                p1 += p
        aux[X_N] += 1.0
    m = 1.0 / max(n_ok, 1)
    acc[A_FUEL_KG] = fuel
    acc[A_BATTERY_FUEL] = fuel_eq
    acc[A_POWER] = p0 * m
    acc[A_POWER + 1] = p1 * m
    acc[A_OVERLOAD] = over * m
    acc[A_CURTAIL] = curt * m
    acc[A_STATUS] = status
    terminated = status != L.ST_OK
    soc_part = 0.0
    soc_out = 0.0
    if not terminated:
        soc = out[L.B_SOC]
        d = (soc - aux[X_SOC_TARGET]) / rp[R_SOC_HALF]
        # the squared deviation, and the change of the potential -w_price d^2 over the
        # interval: a price on charging away from the target (and a reward for charging
        # towards it) that acts within the step, not only through the slow deviation
        soc_part = -rp[R_W_SOC] * d * d - rp[R_W_SOC_PRICE] * (d * d - d0 * d0)
        if soc < rp[R_SOC_MIN] or soc > rp[R_SOC_MAX]:
            soc_out = 1.0
            if rp[R_TERM_SOC] != 0.0:
                terminated = True
    acc[A_SOC_OUT] = soc_out
    acc[A_LOAD] = -rp[R_W_LOAD] * 0.5 * load * m
    if n_ok > 0:
        # specific fuel per propeller energy against the calm-water one: energy taken off the
        # propeller (a slower ship) is not a saving
        e_ref = rp[R_PROP_REF] * n_ok
        ratio = (fuel + fuel_eq) / max(e_prop, 1e-3 * e_ref) / (rp[R_FUEL_REF] * n_ok / e_ref)
        acc[A_FUEL] = -rp[R_W_FUEL] * (ratio - 1.0)
    acc[A_SOC] = soc_part
    limits = -rp[R_W_LIMITS] * (acc[A_OVERLOAD] + acc[A_CURTAIL] + soc_out)
    if terminated:
        limits -= rp[R_TERMINATION]
        acc[A_TERMINATED] = 1.0
    acc[A_LIMITS] = limits
    acc[A_REWARD] = ((acc[A_LOAD] + acc[A_FUEL]) + acc[A_SOC]) + acc[A_LIMITS]


@njit(inline="always")
def observe(model, sea, state, out, aux, spec, scratch, i, obs):
    """Scaled, clipped observations of one ship into ``obs`` (n_obs + n_preview,).

    ``spec`` (:class:`ObservationSpec`): ``src``, ``ref``, ``scale`` (n_obs,) select and scale
    plant outputs: (out[src] - ref) / scale, or (out[src] - aux[mref]) / scale where ``mref``
    >= 0 (a fluctuation about its moving mean in ``aux``); ``preview`` (m,) holds distances
    ahead of the bow [m] where the incident-wave elevation at the current time is observed
    (divided by ``scale`` entries n_obs..). ``scratch`` row ``i`` is this ship's work space.
    Non-finite values read 0.
    """
    src, ref, mref, scale, clip, preview = spec
    n = src.shape[0]
    for j in range(n):
        r = ref[j] if mref[j] < 0 else aux[mref[j]]
        obs[j] = (out[src[j]] - r) / scale[j]
    m = preview.shape[0]
    if m > 0:
        idx = model.idx
        s0 = idx[L.I_SK]
        t = state[idx[L.I_TIME]]
        x0 = state[s0 + SL.S_X]
        y0 = state[s0 + SL.S_Y]
        yaw = state[s0 + SL.S_YAW]
        c, s = math.cos(yaw), math.sin(yaw)
        px, py = scratch.px[i], scratch.py[i]
        for j in range(m):
            r = model.bow_x + preview[j]
            px[j] = x0 + c * r
            py[j] = y0 + s * r
        c_re, c_im, eta = scratch.c_re[i], scratch.c_im[i], scratch.eta[i]
        component_phasors(sea.amp, sea.omega, sea.k, sea.phase, sea.cmu, t, 0.0, c_re, c_im)
        grid_elevation(px, py, sea.j0, sea.dk, sea.cmu, sea.smu, c_re, c_im, eta,
                       scratch.work[i])
        for j in range(m):
            obs[n + j] = eta[j] / scale[n + j]
    for j in range(n + m):
        v = obs[j]
        if not math.isfinite(v):
            obs[j] = 0.0
        elif v > clip:
            obs[j] = clip
        elif v < -clip:
            obs[j] = -clip


@njit(inline="always")
def _interval_and_observe(model, ships, a, i, j, n_sub, rp, spec, scratch):
    """:func:`ship_interval` then :func:`observe` for ship ``i`` of ``ships`` / ``a``.

    ``j``: the row of the shared Froude-Krylov scratch (:mod:`physics.plant.stack`). With
    ``n_sub`` 0 only :func:`observe` (the observation at a reset).
    """
    sea, scr, pw = ship_view(ships[0], ships[1], ships[2], i, j)
    if n_sub > 0:
        ship_interval(model, sea, scr, pw, a.states[i], a.memories[i], a.controls[i], n_sub,
                      rp, a.aux[i], a.outs[i], a.accs[i])
    observe(model, sea, a.states[i], a.outs[i], a.aux[i], spec, scratch, i, a.obs[i])


@njit
def batch_interval(model, ships, arrays, active, n_sub, rp, spec, scratch):
    """:func:`ship_interval` then :func:`observe` for every ship ``i`` with ``active[i]``.

    With ``n_sub`` 0 the ships are only observed (at a reset: one kernel for both, compiled
    once). ``ships`` is the stacked (SeaArrays, Scratch, PlantWork) triple of
    :func:`physics.plant.stack.stack`; ``arrays`` the
    :class:`BatchArrays`, ``spec`` the :class:`ObservationSpec`, ``scratch`` the
    :class:`ObservationScratch`. The ships share row 0 of the Froude-Krylov scratch.
    """
    for i in range(arrays.states.shape[0]):
        if active[i]:
            _interval_and_observe(model, ships, arrays, i, 0, n_sub, rp, spec, scratch)


@njit_parallel
def batch_interval_parallel(models, ships, arrays, active, n_sub, rp, spec, scratch):
    """:func:`batch_interval` with the ships in numba's parallel threads (``prange``).

    ``models`` is a typed list holding the (shared) PlantModel once per ship and ``ships`` a
    typed list holding the stacked triple once: numba's parfor cannot capture a namedtuple
    that holds namedtuples from outside the loop, but it can read one out of a typed list
    inside it. Each ship touches only its own rows and its thread's row of the Froude-Krylov
    scratch (row ``2 numba.get_thread_id()``; the batch holds ``2 NUMBA_NUM_THREADS - 1``), so
    the result equals the serial kernel's bit for bit. (The typed lists cost seconds of
    compilation in every process, which is why only this opt-in kernel uses them.)
    """
    # the bundles are only handed on to a function inside the loop: numba 0.68's parfor
    # loses a store written through a captured namedtuple's member in the loop body itself
    for i in prange(arrays.states.shape[0]):
        if active[i]:
            j = numba.int64(i)      # prange's index is uint64; typed lists take int64
            # the thread's own scratch row, every other row: no cache line of a thread's row
            # of an FKWork array holds another thread's row of it (false sharing)
            _interval_and_observe(models[j], ships[0], arrays, j, 2 * numba.get_thread_id(),
                                  n_sub, rp, spec, scratch)
