"""What the shaft machines can take off the engine-load fluctuation: the hindsight bound.

The hindsight bound (:func:`hindsight_actions`, the evaluation's ``hindsight`` row) is the
best machine-torque trajectory found with the episode's sea known in advance, learnt on the
plant itself by repeating the episode; see that function. The static estimate below is older
and cruder.

A PTO/PTI machine can hold its engine's brake power at the mean only while the fluctuation
about that mean is within what the machine can add or take: at most ``pto`` [W] more generator
load (filling a dip of the engine's load, e.g. when the propeller emerges and unloads) and
``pti`` [W] more motor power (shaving a peak). A clairvoyant controller with no lag that used
exactly that on the baseline's own record leaves the residual

    r(t) = d(t) - clip(d(t), -pto, +pti),   d(t) = P(t) - mean(P).

The estimate is static and not a strict bound: it takes the baseline's brake-power record as
what the machine has to fight, while the machine's torque also changes the shaft speed and with
it the governor's fuel response, which the estimate does not see, and it ignores the battery's
charge-power limit. Trained policies can beat it on the reference plant (the shipped
policy's result and the estimate's are in ``agents/policies/README.md``; the slow tests
``tests/agents/test_agent_acceptance.py`` assert the estimate and the policy's target).

For the reference plant (``configs/propulsion/ropax_twin_screw.yaml``) the shaft generators
carry the 1 MW hotel load (0.5 MW each) at zero command, so a 1.8 MW machine has
``pto = 1.3 MW`` of generator capacity left to fill a dip and ``pti = 2.3 MW`` of swing
towards motoring (without the hotel load on the shafts: 1.8 MW either way);
:func:`machine_capacities` computes these from the configs. The estimate ignores the battery's
power ratings (2.25 MW of charge in the reference plant, less than the 2 x 1.3 MW x 0.95 the
two machines could put into it together).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from agents.baselines.mpc import lag_response

__all__ = ["machine_capacities", "clairvoyant_residual_std", "HindsightProblem",
           "HindsightResult", "hindsight_qp", "hindsight_actions", "ReplayPolicy",
           "lag_response", "policy_actions", "HINDSIGHT_ITERATIONS"]


def machine_capacities(machine, hotel) -> tuple[float, float]:
    """(pto, pti) [W]: the generator load a machine can add and the motor swing it can give.

    ``machine`` and ``hotel`` are the ``propulsion.machine`` and ``propulsion.hotel`` config
    sections; with ``hotel.through_pto`` each of the two machines carries half the hotel load
    at zero command.
    """
    share = 0.5 * hotel.power if hotel.through_pto else 0.0
    rated = machine.rated_power
    if not rated > share:
        raise ValueError(f"machine.rated_power = {rated} W does not exceed its hotel share "
                         f"{share} W")
    return rated - share, rated + share


def clairvoyant_residual_std(power, pto: float, pti: float) -> np.ndarray:
    """Standard deviation [W] of the fluctuation a static clairvoyant machine leaves.

    ``power`` (n_samples, ...) [W] are baseline brake-power records along axis 0 (one per
    remaining index: seed, engine); ``pto``, ``pti`` [W] >= 0 (see the module docstring).
    Returns the residual's standard deviation per record, shape ``power.shape[1:]``.
    """
    p = np.asarray(power, float)
    if p.ndim < 1 or p.shape[0] < 2:
        raise ValueError("power needs at least two samples along axis 0")
    if not (pto >= 0.0 and pti >= 0.0):
        raise ValueError(f"pto = {pto} W, pti = {pti} W: both must be >= 0")
    d = p - p.mean(axis=0)
    r = d - np.clip(d, -pto, pti)
    return r.std(axis=0)


# -- the hindsight bound ------------------------------------------------------------------


HINDSIGHT_ITERATIONS = 12
"""Learning iterations of the hindsight bound (each one QP per ship and one rollout)."""
HINDSIGHT_TRUST = 0.1
"""Initial weight of the step ``(u - u_ref)^2`` per scaled torque^2 in each iteration's QP (the
learning weight of norm-optimal ILC: it keeps a step within the range where the response model
holds); multiplied by :data:`HINDSIGHT_BACKTRACK` after an iteration that made a ship worse."""
HINDSIGHT_BACKTRACK = 4.0
"""Factor on a ship's step weight after a worse iterate (the next step starts from its best)."""
HINDSIGHT_WARM_STARTS = ("peak_shaving", "mpc", "mpc_preview")
"""Causal baselines whose recorded trajectories are candidates besides the PI governor's and
the learnt ones, so the bound is at least as good as each of them on every seed."""
HINDSIGHT_TAPS = 40
"""Length of the lag model's engine-torque response kept in the QP [control steps]."""


@dataclass(frozen=True)
class HindsightProblem:
    """One ship's hindsight QP in scaled units (see :func:`hindsight_qp`).

    Torques are over the machine's rated torque at the engine, ``m_scale``. The engine torque
    after step k is ``base[k] + sum_i response[i] (u[k-i] - u_ref[k-i])``.
    """

    base: np.ndarray         # (2, T) engine torque after each step at u = u_ref, scaled
    response: np.ndarray     # (L,) its response to a unit machine-torque change i steps ago
    u_ref: np.ndarray        # (2, T) the trajectory the base belongs to, scaled
    limit: float             # engine torque at the rack stop, scaled
    u_lo: np.ndarray         # (2,) machine torque change bounds, scaled
    u_hi: np.ndarray
    p_lo: float              # bounds on u_port + u_stbd (battery power), scaled
    p_hi: float
    soc0: float
    soc_gain: float          # SOC drawn per scaled torque step [-]
    soc_band: tuple[float, float]
    soc_end: float           # SOC required at the end [-]
    weight_rate: float
    weight_limit: float
    weight_trust: float = 0.0             # weight of (u - u_ref)^2
    soc_step: np.ndarray | None = None    # (T,) SOC change per step at u = 0 [-] (None: 0)
    cost_from: int = 0                    # first step whose engine torque is in the cost


def _solve_box_qp(P, q, A, lo, hi, eps: float):
    """Solve min 1/2 x'Px + q'x s.t. lo <= Ax <= hi with Clarabel (interior point)."""
    import clarabel
    import scipy.sparse as sp

    A = sp.csr_matrix(A)
    eq = lo == hi
    up = ~eq & np.isfinite(hi)
    dn = ~eq & np.isfinite(lo)
    Ac = sp.vstack([A[eq], A[up], -A[dn]]).tocsc()
    b = np.concatenate([hi[eq], hi[up], -lo[dn]])
    cones = [clarabel.ZeroConeT(int(eq.sum())),
             clarabel.NonnegativeConeT(int(up.sum() + dn.sum()))]
    st = clarabel.DefaultSettings()
    st.verbose = False
    st.tol_gap_abs = st.tol_gap_rel = st.tol_feas = eps
    sol = clarabel.DefaultSolver(sp.triu(P, format="csc"), q, Ac, b, cones, st).solve()
    status = str(sol.status)
    if status not in ("Solved", "AlmostSolved"):
        raise RuntimeError(f"the hindsight QP was not solved: {status}")
    return np.asarray(sol.x, float)


def hindsight_qp(pb: HindsightProblem, *, eps: float = 1e-8) -> np.ndarray:
    """The optimal machine-torque changes u (2, T), scaled, of one ship.

    Minimises ``sum_s sum_{k >= cost_from} (Qe_s[k] - mu_s)^2 + sum_s sum_k rho (u_s[k] -
    u_s[k-1])^2 + lambda z_s[k] + w (u_s[k] - u_ref_s[k])^2`` over u, the engine torques Qe,
    their means mu (the optimum's mu is Qe's mean over the costed steps: the cost is the
    variance of the brake torque), the limit
    excess z >= 0 and the SOC, subject to the response model ``Qe[k] = base[k] + sum_i h[i]
    (u[k-i] - u_ref[k-i])``, ``SOC[k+1] = SOC[k] + soc_step[k] - soc_gain (u_port[k] +
    u_stbd[k])``, the machine and battery-power bounds, the SOC band, ``Qe <= limit + z`` and
    ``SOC[T] >= soc_end``. The QP (about 7 T variables) is solved by Clarabel, an interior-point
    solver; OSQP, the MPC's solver, does not converge on it within 200,000 iterations at
    T = 3,600.
    """
    import scipy.sparse as sp

    base = np.asarray(pb.base, float)
    T = base.shape[1]
    h = np.asarray(pb.response, float)
    u_ref = np.asarray(pb.u_ref, float)
    step = np.zeros(T) if pb.soc_step is None else np.asarray(pb.soc_step, float)
    if u_ref.shape != base.shape or step.shape != (T,) or h.ndim != 1:
        raise ValueError(f"u_ref {u_ref.shape}, soc_step {step.shape} and response "
                         f"{h.shape} must be {base.shape}, ({T},) and (taps,)")
    nu = 2 * T
    iu, ie, iz, im = 0, nu, 2 * nu, 3 * nu
    isoc = im + 2
    nv = isoc + T
    k = np.arange(T)
    pr, pc, pv = [], [], []
    q = np.zeros(nv)

    def cost(r, c, v):
        pr.append(np.asarray(r))
        pc.append(np.asarray(c))
        pv.append(np.broadcast_to(np.asarray(v, float), np.shape(r)))

    rho, w = pb.weight_rate, pb.weight_trust
    kc = k[int(pb.cost_from):]
    if kc.size < 2:
        raise ValueError(f"cost_from = {pb.cost_from} leaves fewer than 2 of {T} steps")
    for s in range(2):
        e, m = ie + s * T + kc, np.full(kc.size, im + s)
        u = iu + s * T + k
        cost(e, e, 2.0)
        cost(m, m, 2.0)
        cost(e, m, -2.0)
        cost(m, e, -2.0)
        cost(u[1:], u[1:], 2.0 * rho)
        cost(u[:-1], u[:-1], 2.0 * rho)
        cost(u[1:], u[:-1], -2.0 * rho)
        cost(u[:-1], u[1:], -2.0 * rho)
        cost(u, u, 2.0 * w)
        q[u] -= 2.0 * w * u_ref[s]
        q[iz + s * T + k] = pb.weight_limit
    P = sp.coo_matrix((np.concatenate(pv), (np.concatenate(pr), np.concatenate(pc))),
                      shape=(nv, nv)).tocsc()
    ar, ac, av, lo, hi = [], [], [], [], []
    n_rows = 0

    def entry(r, c, v):
        ar.append(n_rows + np.asarray(r))
        ac.append(np.asarray(c))
        av.append(np.broadcast_to(np.asarray(v, float), np.shape(r)))

    def bounds(low, high, n=T):
        nonlocal n_rows
        lo.append(np.broadcast_to(np.asarray(low, float), (n,)))
        hi.append(np.broadcast_to(np.asarray(high, float), (n,)))
        n_rows += n

    for s in range(2):
        e, u, z = ie + s * T + k, iu + s * T + k, iz + s * T + k
        # Qe[k] - sum_i h_i u[k-i] = base[k] - sum_i h_i u_ref[k-i]
        entry(k, e, 1.0)
        rhs = base[s].copy()
        for i in range(min(h.size, T)):
            entry(k[i:], u[:T - i], -h[i])
            rhs[i:] -= h[i] * u_ref[s, :T - i]
        bounds(rhs, rhs)
        entry(k, e, 1.0)
        entry(k, z, -1.0)
        bounds(-np.inf, pb.limit)
        entry(k, u, 1.0)
        bounds(pb.u_lo[s], pb.u_hi[s])
        entry(k, z, 1.0)
        bounds(0.0, np.inf)
    entry(k, iu + k, 1.0)
    entry(k, iu + T + k, 1.0)
    bounds(pb.p_lo, pb.p_hi)
    # SOC[k+1] - SOC[k] + g (u_p[k] + u_s[k]) = soc_step[k]  (+ SOC0 at k = 0)
    entry(k, isoc + k, 1.0)
    entry(k, iu + k, pb.soc_gain)
    entry(k, iu + T + k, pb.soc_gain)
    entry(k[1:], isoc + k[:-1], -1.0)
    rhs = step.copy()
    rhs[0] += pb.soc0
    bounds(rhs, rhs)
    entry(k, isoc + k, 1.0)
    bounds(*pb.soc_band)
    entry([0], [isoc + T - 1], 1.0)
    bounds(pb.soc_end, np.inf, 1)
    A = sp.coo_matrix((np.concatenate(av), (np.concatenate(ar), np.concatenate(ac))),
                      shape=(n_rows, nv))
    x = _solve_box_qp(P, q, A, np.concatenate(lo), np.concatenate(hi), eps)
    return x[iu:iu + nu].reshape(2, T)


class ReplayPolicy:
    """Replays precomputed actions (T, n_ships, 2) open loop, one row per call."""

    def __init__(self, actions: np.ndarray):
        self.actions = np.asarray(actions, np.float32)
        self.k = 0

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(the next row of actions, None); zeros after the last row."""
        obs = np.asarray(observation)
        n = obs.shape[0] if obs.ndim == 2 else 1
        a = self.actions[self.k] if self.k < self.actions.shape[0] else \
            np.zeros((n, 2), np.float32)
        self.k += 1
        return (a if obs.ndim == 2 else a[0]), None


def _rollout(scenario, seeds, duration, fidelity, settle, actions=None):
    """Physical observations (T+1, n, n_obs), their names and the facts of one rollout.

    The ships sail under the PI governor alone (``actions`` None) or with the ``actions``
    (T, n, 2) replayed open loop.
    """
    from agents.baselines.mpc import mpc_observations, physical_observations
    from ship_env.vector import ShipPropulsionVectorEnv

    env_kw = {"observations": list(mpc_observations()), "fidelity": fidelity,
              "settle": settle}
    venv = ShipPropulsionVectorEnv(len(seeds), scenario=scenario,
                                   max_episode_steps=int(round(duration / 0.5)) + 1,
                                   **{k: v for k, v in env_kw.items() if v is not None})
    f = venv.plant_facts
    n_steps = int(round(duration / f.control_interval))
    names = venv.observation_names
    obs, _ = venv.reset(seed=list(seeds))
    rec = [obs.copy()]
    zero = np.zeros((len(seeds), 2), np.float32)
    for k in range(n_steps):
        obs, *_ = venv.step(zero if actions is None else np.asarray(actions[k], np.float32))
        rec.append(obs.copy())
    venv.close()
    return physical_observations(np.array(rec), names, f), list(names), f


class _Recorder:
    """Wraps a policy and records the actions it takes (clipped to [-1, 1])."""

    def __init__(self, policy):
        self.policy = policy
        self.actions: list[np.ndarray] = []

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        a, st = self.policy.predict(observation, episode_start=episode_start)
        self.actions.append(np.clip(np.asarray(a, np.float32), -1.0, 1.0))
        return a, st


def policy_actions(token: str, scenario, seeds, duration, *, fidelity=None, settle=None):
    """(T, n_seeds, 2) the actions a causal baseline (``policy_spec`` token) takes."""
    from agents.evaluate import PolicySpec, policy_spec, run_episodes

    spec = policy_spec(token)
    if spec.prepare is not None:
        raise ValueError(f"{token!r} is not a causal policy")
    made: list[_Recorder] = []

    def factory(venv):
        made.append(_Recorder(spec.factory(venv)))
        return made[-1]

    run_episodes(PolicySpec(spec.label, factory, spec.env), scenario, seeds, duration,
                 fidelity=fidelity, settle=settle)
    return np.array(made[-1].actions)


@dataclass(frozen=True)
class HindsightResult:
    """The hindsight bound of a set of episodes (:func:`hindsight_actions`)."""

    actions: np.ndarray      # (T, n_seeds, 2) the best iterate of every ship
    power_std: np.ndarray    # (rollouts, n_seeds) brake-power std of every rollout [W]: the
    #                          PI governor's, the warm starts', then the learning iterates'
    soc_change: np.ndarray   # (rollouts, n_seeds) its end SOC minus the start [-]
    best: np.ndarray         # (n_seeds,) the rollout chosen
    labels: tuple[str, ...]  # (rollouts,) "pi", the warm starts' tokens, "iteration j"


def _std(power, k0: int) -> np.ndarray:
    """(n,) brake-power std after step k0, mean of the engines, of a record (T+1, n, 2)."""
    return power[1 + k0:].std(axis=0).mean(axis=1)


def _next_iterate(f, cfg, ref, trust, soc_extra, k0: int) -> np.ndarray:
    """(T, n, 2) the actions of the next learning iteration (see :func:`hindsight_actions`)."""
    from agents.baselines.mpc import battery_bounds, machine_bounds, soc_model

    r, m_rated = f.machine_speed_ratio, f.machine_rated_torque
    ms, w0 = r * m_rated, f.setpoint_speed
    m0 = np.array([f.settled_outputs["machine_torque_port"],
                   f.settled_outputs["machine_torque_stbd"]])
    p_lo, p_hi = battery_bounds(f, m0)
    u_lo, u_hi = machine_bounds(f, m0)
    soc_gain, band = soc_model(f, cfg)
    h = lag_response(cfg.lag, HINDSIGHT_TAPS)
    T = ref[0][0].shape[0]
    new = np.zeros((T, len(ref), 2), np.float32)
    for s, (acts, power, soc, _) in enumerate(ref):
        u_ref = acts.T.astype(float) * f.torque_per_action / m_rated
        qe_ref = power.T / (w0 * ms)                                    # (2, T+1), scaled
        pb = HindsightProblem(
            base=qe_ref[:, 1:], response=h, u_ref=u_ref, limit=cfg.torque_limit / ms,
            u_lo=u_lo, u_hi=u_hi, p_lo=p_lo, p_hi=p_hi, soc0=float(soc[0]),
            soc_gain=soc_gain, soc_band=band,
            soc_end=min(band[1], float(soc[0]) + soc_extra[s]),
            weight_rate=cfg.weight_rate, weight_limit=cfg.weight_limit,
            weight_trust=float(trust[s]),
            soc_step=np.diff(soc) + soc_gain * u_ref.sum(axis=0), cost_from=k0)
        u = hindsight_qp(pb)
        new[:, s, :] = np.clip(u.T * m_rated / f.torque_per_action, -1.0, 1.0)
    return new


def hindsight_actions(scenario, seeds, duration, *, fidelity=None, settle=None,
                      iterations: int = HINDSIGHT_ITERATIONS, cfg=None,
                      warm_starts=HINDSIGHT_WARM_STARTS, warmup: float | None = None,
                      progress: bool = True) -> HindsightResult:
    """The hindsight bound for ``scenario`` on ``seeds``: learnt on the plant itself.

    The sea of a seed is the same in every rollout, so the best machine-torque trajectory with
    that sea known in advance can be learnt by repeating the episode (norm-optimal iterative
    learning control). Each iteration solves :func:`hindsight_qp` about a reference rollout
    of every ship (its best learnt so far, at first the PI governor alone): the engine torque
    is predicted as the recorded one, Qe_ref = P_ref / omega_set, plus the response of the
    MPC's lag model (:mod:`agents.baselines.mpc`) to the change u - u_ref (so the model's
    error is only in the response to a change, not in what the sea does), the SOC as the
    recorded one plus the model's change (the machines' and battery's losses enter through
    the record), and the end SOC required rises by what the last replay fell short of the
    start. The step's weight starts at :data:`HINDSIGHT_TRUST`; an iterate that makes a ship
    worse does not become its reference and raises that ship's weight by
    :data:`HINDSIGHT_BACKTRACK`. Every iterate is a rollout of the plant (the env's own
    kernels and fidelity), open loop.

    The candidates are the PI governor's rollout, the trajectories the causal baselines
    ``warm_starts`` took on the same seeds (recorded closed loop, replayed open loop;
    :data:`HINDSIGHT_WARM_STARTS`) and the ``iterations`` learnt ones; every ship keeps the
    one with the lowest brake-power std after ``warmup`` (the evaluation's default when None;
    mean of its engines) among those that sustain the charge as the evaluation judges it
    (end SOC within ``agents.evaluate.CHARGE_TOLERANCE`` of the start). So the bound is at
    least as good as each warm start on every seed, and the learning is what it adds.

    Where the engines are off their rack stop the lag model's response holds and the learning
    converges towards a constant brake power within the machines' and the battery's limits;
    where they sit on it (short steep seas at 24 kn) the engine's response to the machine
    torque depends on whether the rack is at its stop, the learning stalls and the best warm
    start (the MPC with preview) is the bound there.

    ``cfg``: the MPC's control model (default: ``configs/baselines/mpc.yaml``).
    """
    from tqdm.auto import tqdm

    from agents.baselines.mpc_model import load_mpc
    from agents.evaluate import CHARGE_TOLERANCE, DEFAULT_WARMUP

    if int(iterations) < 0:
        raise ValueError(f"iterations = {iterations}: allowed >= 0")
    cfg = cfg if cfg is not None else load_mpc()[0]
    n = len(seeds)
    warm = [policy_actions(t, scenario, seeds, duration, fidelity=fidelity, settle=settle)
            for t in warm_starts]
    labels = ["pi", *warm_starts] + [f"iteration {j + 1}" for j in range(int(iterations))]
    soc_extra = np.zeros(n)
    trust = np.full(n, HINDSIGHT_TRUST)
    ref: list = [None] * n          # per ship (actions (T, 2), power (T+1, 2), soc, std)
    stds, dsocs, iterates = [], [], []
    bar = tqdm(labels, desc="hindsight: learning the episodes", unit="rollout", leave=False,
               disable=not progress)
    actions = f = None
    k0 = 0
    for j, _ in enumerate(bar):
        if 0 < j <= len(warm):
            actions = warm[j - 1]
        elif j > len(warm):
            actions = _next_iterate(f, cfg, ref, trust, soc_extra, k0)
        rec, names, f = _rollout(scenario, seeds, duration, fidelity, settle, actions)
        i = {o: names.index(o) for o in names}
        if actions is None:
            actions = np.zeros((rec.shape[0] - 1, n, 2), np.float32)
            k0 = int(round((DEFAULT_WARMUP if warmup is None else warmup)
                           / f.control_interval))
        power = np.stack([rec[:, :, i["brake_power_port"]], rec[:, :, i["brake_power_stbd"]]],
                         2)                                              # (T+1, n, 2) [W]
        soc = rec[:, :, i["soc"]]
        std = _std(power, k0)
        stds.append(std)
        dsocs.append(soc[-1] - soc[0])
        iterates.append(actions)
        bar.set_postfix(power_std=f"{std.mean() / 1e6:.3f} MW")
        learning = j > len(warm)
        if j and not learning:
            continue                   # a warm start: a candidate, not the learning's start
        for s in range(n):
            sustained = abs(soc[-1, s] - soc[0, s]) <= CHARGE_TOLERANCE
            if ref[s] is None or (sustained and std[s] <= ref[s][3]):
                ref[s] = (actions[:, s, :], power[:, s, :], soc[:, s].copy(), std[s])
            else:
                trust[s] *= HINDSIGHT_BACKTRACK
            if learning:
                soc_extra[s] += soc[0, s] - soc[-1, s]
    bar.close()
    stds, dsocs = np.array(stds), np.array(dsocs)
    score = np.where(np.abs(dsocs) <= CHARGE_TOLERANCE, stds, np.inf)
    score[0] = stds[0]                             # the PI alone is always a candidate
    best = np.argmin(score, axis=0)
    out = np.stack([iterates[best[s]][:, s, :] for s in range(n)], axis=1)
    return HindsightResult(actions=out, power_std=stds, soc_change=dsocs, best=best,
                           labels=tuple(labels))
