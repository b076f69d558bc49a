"""Model-predictive control of the shaft machines: a receding-horizon QP solved by OSQP.

Control model (per shaft, at the env's control interval dt; identified from the simulator by
:mod:`agents.baselines.mpc_model`, stored in ``configs/baselines/mpc.yaml``):

- the engine's torque follows the torque its shaft demands with a first-order lag,

      Qe[k+1] = a Qe[k] + (1 - a) D[k],   D[k] = g Qp[k+1] - r M[k],

  where Qp is the propeller shaft torque (the shaft torque meter), g the torque one newton
  metre of it costs the engine (1 / (gear ratio x gear efficiency) plus the shaft losses'
  share), M the machine torque (motoring > 0) and r the machine's speed ratio: the governor
  holds the speed, so within a few tenths of a second the engine supplies whatever the
  shaft asks for (its PI loop's time constant is about 0.5 s for the reference plant);
- the engine cannot give more than ``torque_limit`` (its rack stop near the operating point):
  a soft constraint Qe <= torque_limit + slack, so the controller keeps the demand within what
  the engine can deliver (beyond it the engine saturates and the shaft slows, which the model
  does not describe);
- the battery: SOC[k+1] = SOC[k] - dt omega_m (M_port + M_stbd) / E (machine power at the
  operating speed omega_m, the battery's energy E; the SOC model leaves the efficiencies and the
  hotel load to the feedback: the QP starts from the measured SOC at every step, while the
  battery-power bounds include them, :func:`battery_bounds`);
- the brake power is omega0 Qe, so the cost is the deviation of Qe from its moving mean (the
  fluctuation; the mean load itself is the engine's, not the battery's).

QP over the horizon (``horizon`` steps) in the machine torques of both shafts:

    min  sum_k sum_s (Qe_s[k+1] - Qm_s)^2 + rho (M_s[k] - M_s[k-1])^2 + lambda slack
         + q_T (SOC* - SOC[0]) (SOC[0] - SOC[N])
    s.t. machine torque within its rating (as delivered, the hotel share included),
         battery power within its charge and discharge limits,
         SOC within [soc_min + margin, soc_max - margin] (soft),
         Qe <= torque_limit + slack, slack >= 0,

with the torques scaled by the machine's rated torque at the engine. The disturbance Qp over
the horizon is predicted linearly (:class:`LinearPredictor`): from its own recent history
(``mpc``) or with the wave radar's elevations ahead of the bow as well (``mpc_preview``). The
first move is applied, the rest discarded (receding horizon). OSQP (a maintained sparse QP
solver, warm-started between steps; its matrices are fixed, only the linear term and the bounds
change each step) solves it in about a millisecond.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from physics.config.base import param

__all__ = ["MPCConfig", "LinearPredictor", "ForecastBlend", "MPCPolicy", "MPC_CONFIG",
           "mpc_observations", "battery_bounds", "machine_bounds", "soc_model",
           "lag_response", "physical_observations", "Tracker"]

SOC_SLACK_WEIGHT = 1.0e8
"""Weight of the SOC band's slack (per SOC^2, the QP's cost units): the band is soft only so
that the QP stays feasible when the measured SOC is outside it."""
MPC_CONFIG = "baselines/mpc.yaml"
"""The identified control model and the MPC's weights, in the configs folder."""


@dataclass(frozen=True)
class MPCConfig:
    """The MPC's control model (identified) and weights (``configs/baselines/mpc.yaml``)."""

    horizon: int = param(unit="-", ge=1, le=500, doc="steps of the receding horizon")
    lag: float = param(unit="-", ge=0.0, lt=1.0,
                       doc="a, the engine torque's pole per control interval")
    load_gain: float = param(unit="-", gt=0.0, le=10.0,
                             doc="g, engine torque per N m of propeller shaft torque")
    torque_limit: float = param(unit="N m", gt=0.0, le=1e8,
                                doc="engine torque at the rack stop near the operating point")
    weight_rate: float = param(unit="-", ge=0.0, le=1e6,
                               doc="rho, per (rated machine torque)^2 of change")
    weight_limit: float = param(unit="-", ge=0.0, le=1e6,
                                doc="lambda, per rated machine torque of limit excess")
    weight_soc: float = param(unit="-", ge=0.0, le=1e12,
                              doc="q_T, price of SOC drawn per SOC below the target")
    soc_margin: float = param(unit="-", ge=0.0, lt=0.5, doc="kept from the battery's SOC limits")
    mean_time_constant: float = param(unit="s", gt=0.0, le=3600.0,
                                      doc="time constant of the moving means")
    preview: tuple[float, ...] = param((), unit="m", ge=0.0, le=1000.0,
                                       doc="wave-radar distances ahead of the bow (mpc_preview)")
    blend_time_constant: float = param(
        60.0, unit="s", gt=0.0, le=3600.0,
        doc="time constant of the realised forecast errors that weigh the wave-radar forecast "
            "against the history-only one (mpc_preview, :class:`ForecastBlend`)")


LOSS_MARGIN = 0.05
"""Share of the battery's power limits kept for what the bounds leave out (the battery's
internal resistance, the machines' speed changing within an interval)."""


def battery_bounds(facts, m0) -> tuple[float, float]:
    """(low, high) of u_port + u_stbd that keep the battery within its power limits.

    u are the machine-torque changes over the rated torque. The battery delivers the hotel
    load plus the machines' electrical power: the mechanical power over the motor efficiency
    when motoring, times the generator efficiency when generating, at the machines' operating
    speed, with LOSS_MARGIN of the limits kept.
    """
    w_m = facts.machine_speed_ratio * facts.setpoint_speed
    eta_m, eta_g = facts.machine_efficiencies
    p_ch, p_dis = facts.battery_power_limits
    k = 1.0 - LOSS_MARGIN
    hi = eta_m * (k * p_dis - facts.hotel_power) / w_m
    lo = (-k * p_ch - facts.hotel_power) / (w_m * eta_g)
    m_sum = float(np.sum(m0))
    return (lo - m_sum) / facts.machine_rated_torque, (hi - m_sum) / facts.machine_rated_torque


def lag_response(lag: float, taps: int) -> np.ndarray:
    """(taps,) the lag model's engine-torque response, ``-(1 - a) a^i``, scaled units.

    The response to a unit machine-torque change i steps ago; it sums to -1 (a sustained
    machine torque is all taken off the engine).
    """
    return -(1.0 - lag) * lag ** np.arange(taps)


def machine_bounds(facts, m0) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) per shaft of u, the machine-torque change over the rated torque.

    The delivered torque M0 + u M_rated stays within the rating, and the command u M_rated
    within what an action in [-1, 1] asks for (the delivered torque is the command plus the
    hotel share M0).
    """
    m_rated = facts.machine_rated_torque
    cmd = facts.torque_per_action / m_rated
    m0 = np.asarray(m0, float)
    return (np.maximum((-m_rated - m0) / m_rated, -cmd),
            np.minimum((m_rated - m0) / m_rated, cmd))


def soc_model(facts, cfg) -> tuple[float, tuple[float, float]]:
    """(SOC drawn per scaled torque step, the SOC band) of the control model.

    The first is dt omega_m M_rated / E: one step of both machines at their rated torque (u =
    1) at the operating machine speed omega_m, over the battery's energy E; the band is the
    battery's SOC limits less ``cfg.soc_margin`` each side.
    """
    gain = (facts.control_interval * facts.machine_speed_ratio * facts.setpoint_speed
            * facts.machine_rated_torque / facts.battery_capacity)
    lo, hi = facts.soc_limits
    return gain, (lo + cfg.soc_margin, hi - cfg.soc_margin)


def physical_observations(obs, names, facts) -> np.ndarray:
    """Observations (..., n_obs) of an env as the outputs they measure (SI units)."""
    scale = np.array([facts.observation_scales[o] for o in names])
    ref = np.array([facts.settled_outputs.get(o, 0.0) for o in names])
    return np.asarray(obs, float) * scale + ref


def mpc_observations(side_names=("port", "stbd")) -> tuple[str, ...]:
    """The observations the MPC reads."""
    out = []
    for s in side_names:
        out += [f"engine_speed_{s}", f"brake_power_{s}", f"shaft_torque_{s}",
                f"machine_torque_{s}", f"fuel_rack_{s}"]
    return tuple(out) + ("soc",)


class LinearPredictor:
    """Direct multi-step linear forecast of the propeller shaft torque's fluctuation.

    ``Qp[k+j] - Qm = mean[j] + ((f - f_mean) / f_std) @ gain[:, j]``, j = 1..N, with the
    feature vector f of one shaft: its last ``lags`` shaft-torque fluctuations and, with
    preview, the last ``preview_lags`` samples of every wave-radar elevation. Fitted by ridge
    regression on training seeds (:mod:`agents.baselines.mpc_model`).
    """

    def __init__(self, lags: int, preview_lags: int, f_mean, f_std, mean, gain):
        self.lags, self.preview_lags = int(lags), int(preview_lags)
        self.f_mean, self.f_std = np.asarray(f_mean, float), np.asarray(f_std, float)
        self.mean, self.gain = np.asarray(mean, float), np.asarray(gain, float)
        if self.gain.shape != (self.f_mean.shape[0], self.mean.shape[0]) \
                or self.f_std.shape != self.f_mean.shape:
            raise ValueError(f"predictor gain {self.gain.shape} and feature scales "
                             f"{self.f_std.shape} do not match its {self.f_mean.shape[0]} "
                             f"features and {self.mean.shape[0]} steps")
        if not (np.all(np.isfinite(self.gain)) and np.all(np.isfinite(self.mean))
                and np.all(np.isfinite(self.f_mean)) and np.all(self.f_std > 0.0)):
            raise ValueError("predictor arrays must be finite, its feature scales positive")
        if self.lags < 1 or self.preview_lags < 0:
            raise ValueError(f"predictor lags = {self.lags}, preview_lags = "
                             f"{self.preview_lags}: allowed lags >= 1, preview_lags >= 0")

    @property
    def horizon(self) -> int:
        """Steps predicted."""
        return self.mean.shape[0]

    def predict(self, features: np.ndarray) -> np.ndarray:
        """(..., N) forecast from features (..., n_features)."""
        return self.mean + ((features - self.f_mean) / self.f_std) @ self.gain

    @classmethod
    def load(cls, path) -> LinearPredictor:
        """From an ``.npz`` written by :meth:`save` (read with ``allow_pickle=False``)."""
        with np.load(path, allow_pickle=False) as d:
            return cls(int(d["lags"]), int(d["preview_lags"]), d["f_mean"], d["f_std"],
                       d["mean"], d["gain"])

    def save(self, path) -> None:
        """Write the predictor as plain arrays."""
        from physics.atomic import atomic_path

        with atomic_path(path) as tmp, open(tmp, "wb") as f:
            np.savez(f, lags=self.lags, preview_lags=self.preview_lags, f_mean=self.f_mean,
                     f_std=self.f_std, mean=self.mean, gain=self.gain)


class _Problem:
    """The QP of one ship (fixed matrices, OSQP warm-started)."""

    def __init__(self, cfg: MPCConfig, soc_gain: float):
        import osqp
        import scipy.sparse as sp

        n = cfg.horizon
        a = cfg.lag
        # Qe[j+1] (scaled) = a^(j+1) Qe0 + sum_i a^(j-i) (1-a) (g Qp_i - r M_i); M = M0 + u
        idx = np.arange(n)
        lagged = idx[:, None] - idx[None, :]
        phi = np.where(lagged >= 0, -lag_response(a, n)[lagged.clip(0)], 0.0)
        self.phi = phi                               # (n, n): response to a unit demand
        self.decay = a ** (idx + 1)                  # response to the initial state
        self.n = n
        # variables: u_p (n), u_s (n), z_p (n), z_s (n), soc slack lo/hi (2) ; scaled units
        nv = 4 * n + 2
        self.nv = nv
        rho, lam, qt = cfg.weight_rate, cfg.weight_limit, cfg.weight_soc
        g_u = -phi                                   # dQe/du (both scaled by m_scale)
        d = sp.diags([np.ones(n), -np.ones(n - 1)], [0, -1], shape=(n, n))
        block = g_u.T @ g_u + rho * (d.T @ d).toarray()
        cum = np.tril(np.ones((n, n)))               # SOC[j+1] - SOC0 = -soc_gain * cum @ (u_p+u_s)
        self.soc_row = soc_gain * np.ones(n)         # SOC[N] - SOC0 = -soc_row @ (u_p + u_s)
        P = np.zeros((nv, nv))
        P[:n, :n] = block
        P[n:2 * n, n:2 * n] = block
        P[4 * n, 4 * n] = P[4 * n + 1, 4 * n + 1] = SOC_SLACK_WEIGHT
        self.g_u = g_u
        self.lam = lam
        self.qt = qt
        self.rho = rho
        # constraints: u bounds (2n), battery power (n), SOC (n, soft with the two slacks),
        # torque limit (2n, soft), slacks >= 0 (2n + 2)
        eye = np.eye(n)
        zero = np.zeros((n, n))
        rows = [
            np.hstack([eye, zero, zero, zero, np.zeros((n, 2))]),
            np.hstack([zero, eye, zero, zero, np.zeros((n, 2))]),
            np.hstack([eye, eye, zero, zero, np.zeros((n, 2))]),
            np.hstack([-soc_gain * cum, -soc_gain * cum, zero, zero,
                       np.column_stack([np.ones(n), -np.ones(n)])]),
            np.hstack([g_u, zero, -eye, zero, np.zeros((n, 2))]),
            np.hstack([zero, g_u, zero, -eye, np.zeros((n, 2))]),
            np.hstack([np.zeros((2 * n + 2, 2 * n)), np.eye(2 * n + 2)]),
        ]
        A = np.vstack(rows)
        self.m = A.shape[0]
        self.solver = osqp.OSQP()
        self.solver.setup(P=sp.csc_matrix(np.triu(P)), q=np.zeros(nv), A=sp.csc_matrix(A),
                          l=-np.inf * np.ones(self.m), u=np.inf * np.ones(self.m),
                          verbose=False, polishing=False, eps_abs=1e-5, eps_rel=1e-5,
                          max_iter=4000, warm_starting=True)

    def solve(self, qe0, demand, qe_ref, u_prev, u_lo, u_hi, p_lo, p_hi, soc_lo, soc_hi,
              soc_err, limit):
        """First move [u_port, u_stbd] (scaled) of the QP at the current state.

        ``qe0`` (2,) engine torques, ``demand`` (2, n) g Qp - r M0 over the horizon,
        ``qe_ref`` (2,) moving-mean engine torques, ``u_prev`` (2,) last move; bounds in
        scaled torque (``u_lo``, ``u_hi`` per shaft; ``p_lo``, ``p_hi`` on the sum), SOC
        change bounds ``soc_lo``, ``soc_hi`` [-], ``soc_err`` = SOC0 - SOC* [-], ``limit``
        (2,) scaled engine-torque limit.
        """
        n = self.n
        q = np.zeros(self.nv)
        lo = np.empty(self.m)
        hi = np.empty(self.m)
        for s in range(2):
            c = self.decay * qe0[s] + self.phi @ demand[s] - qe_ref[s]   # Qe - ref at u = 0
            q[s * n:(s + 1) * n] = self.g_u.T @ c
            q[s * n] -= self.rho * u_prev[s]
            q[2 * n + s * n:2 * n + (s + 1) * n] = self.lam
            lo[s * n:(s + 1) * n] = u_lo[s]
            hi[s * n:(s + 1) * n] = u_hi[s]
            base = self.decay * qe0[s] + self.phi @ demand[s]
            lo[4 * n + s * n:4 * n + (s + 1) * n] = -np.inf
            hi[4 * n + s * n:4 * n + (s + 1) * n] = limit[s] - base
        # the battery energy's price: q_T (SOC* - SOC0) per unit of SOC drawn over the
        # horizon (SOC0 - SOC_N = soc_row @ (u_p + u_s)); a draw below the target costs
        sr = self.soc_row
        q[:2 * n] += -self.qt * soc_err * np.concatenate([sr, sr])
        lo[2 * n:3 * n] = p_lo
        hi[2 * n:3 * n] = p_hi
        lo[3 * n:4 * n] = soc_lo
        hi[3 * n:4 * n] = soc_hi
        lo[6 * n:] = 0.0
        hi[6 * n:] = np.inf
        self.solver.update(q=q, l=lo, u=hi)
        res = self.solver.solve(raise_error=False)
        x = res.x
        if x is None or not np.all(np.isfinite(x[:2 * n])):
            return np.clip(np.zeros(2), u_lo, u_hi), res.info.status
        return np.array([x[0], x[n]]), res.info.status


class Tracker:
    """Moving means and recent histories of the measurements, the predictor's features.

    One definition for the MPC and for fitting its predictor (:mod:`agents.baselines.mpc_model`):
    exponential moving means (factor ``alpha`` per step) of the engine and shaft torques, the
    last shaft-torque fluctuations (shaft torque minus its moving mean) and the last wave-radar
    elevations. A new episode starts from its first measurement.
    """

    def __init__(self, n: int, n_preview: int, predictor: LinearPredictor, alpha: float):
        self.pred = predictor
        self.alpha = alpha
        self.lags = max(predictor.lags, predictor.preview_lags, 1)
        self.qe_mean = self.qp_mean = None
        self.hist = np.zeros((n, 2, self.lags))
        self.prev = np.zeros((n, n_preview, self.lags))

    def update(self, qe, qp, prev, starts) -> None:
        """Take one step's measurements (n, 2), (n, 2), (n, n_preview); ``starts`` (n,)."""
        if self.qe_mean is None:
            self.qe_mean, self.qp_mean = qe.copy(), qp.copy()
        for i in np.flatnonzero(starts):
            self.qe_mean[i], self.qp_mean[i] = qe[i], qp[i]
            self.hist[i] = 0.0
            self.prev[i] = 0.0
        a = self.alpha
        self.qe_mean = (1 - a) * self.qe_mean + a * qe
        self.qp_mean = (1 - a) * self.qp_mean + a * qp
        self.hist = np.concatenate([self.hist[:, :, 1:], (qp - self.qp_mean)[:, :, None]], 2)
        if self.prev.shape[1]:
            self.prev = np.concatenate([self.prev[:, :, 1:], prev[:, :, None]], 2)

    def features(self) -> np.ndarray:
        """(n, 2, n_features): the predictor's features of every shaft.

        Per shaft its last ``lags`` fluctuations (newest first), then the ``preview_lags``
        last samples of every elevation (newest first, the same for both shafts).
        """
        p = self.pred
        feats = np.stack([self.hist[:, :, -1 - j] for j in range(p.lags)], axis=-1)
        if p.preview_lags:
            pv = np.concatenate([self.prev[:, :, -1 - j] for j in range(p.preview_lags)],
                                axis=-1)
            feats = np.concatenate([feats, np.repeat(pv[:, None, :], 2, axis=1)], axis=-1)
        return feats


class ForecastBlend:
    """Combines two forecasts by their realised errors (Bates and Granger's combination).

    The wave-radar predictor is fitted on the identification's seas; in seas whose radar
    elevations mean something else for the shaft (beam seas: the elevations ahead of the bow
    lie on the crests already at the ship) it forecasts loads that never come, and an MPC
    that believes it makes the load worse. So the MPC with preview weighs its two forecasts,
    per ship and per step ahead j, by how well each has done lately:

        F_j = w_j P_j + (1 - w_j) H_j,
        1 - w_j = clip(E[(y - P_j) (H_j - P_j)] / E[(H_j - P_j)^2], 0, 1),

    the weight that minimises the squared error of the combination over the recent past (H
    the history-only forecast, P the radar one, y the shaft torque that came; E an exponential
    moving sum over both shafts with ``factor`` per step). Until a ship has 2 N forecasts
    checked in its episode (N the horizon) the history forecast alone is used.
    """

    def __init__(self, n: int, horizon: int, factor: float):
        if not 0.0 < factor < 1.0:
            raise ValueError(f"blend factor = {factor}: allowed 0 < factor < 1")
        self.N, self.factor = int(horizon), float(factor)
        self.h = np.zeros((self.N, n, 2, self.N))      # [m]: the forecast made m + 1 steps ago
        self.p = np.zeros((self.N, n, 2, self.N))
        self.s_ed = np.zeros((self.N, n))
        self.s_dd = np.zeros((self.N, n))
        self.steps = np.zeros(n, int)

    @property
    def weight(self) -> np.ndarray:
        """(n, N): the radar forecast's weight w_j of every ship."""
        with np.errstate(invalid="ignore", divide="ignore"):
            v = np.where(self.s_dd > 0.0, self.s_ed / self.s_dd, 1.0)
        w = 1.0 - np.clip(v, 0.0, 1.0)
        w[:, self.steps < 2 * self.N] = 0.0
        return w.T

    def update(self, y, history, radar, starts) -> np.ndarray:
        """The combination (n, 2, N) of the new forecasts (n, 2, N).

        The past forecasts are checked against the shaft torque ``y`` (n, 2) that came, then
        the new ones stored; ``starts`` (n,) marks new episodes.
        """
        N = self.N
        for i in np.flatnonzero(starts):
            self.s_ed[:, i] = self.s_dd[:, i] = 0.0
            self.steps[i] = 0
        m = np.arange(N)
        h_now, p_now = self.h[m, :, :, m], self.p[m, :, :, m]       # (N, n, 2) for y now
        d = h_now - p_now
        valid = (m[:, None] < self.steps[None, :])                   # made in this episode
        f = self.factor
        self.s_ed = f * self.s_ed + valid * ((y[None] - p_now) * d).sum(-1)
        self.s_dd = f * self.s_dd + valid * (d * d).sum(-1)
        self.h = np.concatenate([history[None], self.h[:-1]], 0)
        self.p = np.concatenate([radar[None], self.p[:-1]], 0)
        self.steps += 1
        w = self.weight[:, None, :]
        return w * radar + (1.0 - w) * history


class MPCPolicy:
    """Receding-horizon MPC of both shaft machines (see the module docstring).

    Built for an env by :meth:`from_env`; ``predict`` has the interface of SB3 models.
    """

    def __init__(self, cfg: MPCConfig, predictor: LinearPredictor, *, observation_names,
                 facts, fallback: LinearPredictor | None = None):
        self.cfg = cfg
        self.pred = predictor
        self.fallback = fallback
        if predictor.horizon != cfg.horizon:
            raise ValueError(f"predictor horizon {predictor.horizon} != horizon {cfg.horizon}")
        if fallback is not None:
            if not predictor.preview_lags or fallback.preview_lags:
                raise ValueError("the fallback forecast is the history-only predictor of an MPC "
                                 "with preview")
            if fallback.horizon != cfg.horizon or fallback.lags > predictor.lags:
                raise ValueError(f"fallback predictor: horizon {fallback.horizon} and "
                                 f"{fallback.lags} lags; the MPC's: {cfg.horizon} and at most "
                                 f"{predictor.lags}")
        names = list(observation_names)
        need = list(mpc_observations())
        need += [f"wave_preview_{d:g}m" for d in cfg.preview] if predictor.preview_lags else []
        missing = [o for o in need if o not in names]
        if missing:
            raise ValueError(f"the MPC needs the observations {', '.join(missing)}")
        self.idx = {o: names.index(o) for o in need}
        sc, ref = facts.observation_scales, facts.settled_outputs
        self.scale = {o: sc[o] for o in need}
        self.ref = {o: ref.get(o, 0.0) for o in need}
        self.dt = facts.control_interval
        self.r = facts.machine_speed_ratio
        self.m_rated = facts.machine_rated_torque
        self.m_scale = self.r * self.m_rated                           # engine-side [N m]
        self.torque_per_action = facts.torque_per_action
        if not math.isfinite(self.torque_per_action):
            raise ValueError("the MPC needs machine_action 'rated' (a fixed torque per action)")
        self.m0 = np.array([ref["machine_torque_port"], ref["machine_torque_stbd"]])
        self.soc_target = ref["soc"]
        self.soc_gain, self.soc_band = soc_model(facts, cfg)
        self.u_lo, self.u_hi = machine_bounds(facts, self.m0)
        self.p_lo, self.p_hi = battery_bounds(facts, self.m0)
        self.limit = np.full(2, cfg.torque_limit / self.m_scale)
        self.problems: list[_Problem] = []
        self.alpha = min(1.0, self.dt / cfg.mean_time_constant)
        self._state = None
        self.solve_times: deque[float] = deque(maxlen=100_000)   # the last QP solves [s]

    @classmethod
    def from_env(cls, env, cfg: MPCConfig | None = None, predictor=None, preview=False):
        """The MPC for a vector env (its facts and plant nameplate)."""
        from agents.baselines.mpc_model import load_mpc

        core = env.unwrapped
        if core.config.machine_action != "rated":
            raise ValueError("the MPC needs machine_action 'rated'")
        cfg0, pred0, pred_prev = load_mpc()
        cfg = cfg or cfg0
        predictor = predictor or (pred_prev if preview else pred0)
        fallback = pred0 if predictor.preview_lags else None
        return cls(cfg, predictor, observation_names=core.observation_names,
                   facts=core.plant_facts, fallback=fallback)

    def _value(self, obs, name):
        return obs[:, self.idx[name]] * self.scale[name] + self.ref[name]

    def reset(self, n: int) -> None:
        """Fresh moving means, histories and solvers for ``n`` ships."""
        self.problems = [_Problem(self.cfg, self.soc_gain) for _ in range(n)]
        n_prev = len(self.cfg.preview) if self.pred.preview_lags else 0
        self._state = {"track": Tracker(n, n_prev, self.pred, self.alpha),
                       "u": np.zeros((n, 2))}
        if self.fallback is not None:
            factor = math.exp(-self.dt / self.cfg.blend_time_constant)
            self._state["blend"] = ForecastBlend(n, self.cfg.horizon, factor)

    def measurements(self, obs):
        """(engine torque, shaft torque, SOC, preview) [N m, N m, -, m] of a batch."""
        v = self._value
        w = np.stack([v(obs, "engine_speed_port"), v(obs, "engine_speed_stbd")], 1)
        p = np.stack([v(obs, "brake_power_port"), v(obs, "brake_power_stbd")], 1)
        qp = np.stack([v(obs, "shaft_torque_port"), v(obs, "shaft_torque_stbd")], 1)
        prev = (np.stack([v(obs, f"wave_preview_{d:g}m") for d in self.cfg.preview], 1)
                if self.pred.preview_lags else np.zeros((obs.shape[0], 0)))
        return p / w, qp, v(obs, "soc"), prev

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(action, None) for a batch of observations (n_env, n_obs) or one (n_obs,)."""
        import time

        obs = np.asarray(observation, float)
        single = obs.ndim == 1
        obs = obs[None] if single else obs
        n = obs.shape[0]
        if self._state is None or len(self.problems) != n:
            self.reset(n)
        st = self._state
        starts = np.zeros(n, bool) if episode_start is None else np.asarray(episode_start, bool)
        st["u"][starts] = 0.0
        qe, qp, soc, prev = self.measurements(obs)
        tr = st["track"]
        tr.update(qe, qp, prev, starts)
        feats = tr.features()
        forecast = tr.qp_mean[:, :, None] + self.pred.predict(feats)
        if self.fallback is not None:
            # the features begin with the shaft torque's last fluctuations, newest first
            history = tr.qp_mean[:, :, None] + self.fallback.predict(
                feats[..., :self.fallback.lags])
            forecast = st["blend"].update(qp, history, forecast, starts)
        g, ms = self.cfg.load_gain, self.m_scale
        demand = (g * forecast - self.r * self.m0[None, :, None]) / ms
        actions = np.zeros((n, 2))
        for i in range(n):
            soc_lo = np.full(self.cfg.horizon, self.soc_band[0] - soc[i])
            soc_hi = np.full(self.cfg.horizon, self.soc_band[1] - soc[i])
            t0 = time.perf_counter()
            u, _ = self.problems[i].solve(
                qe[i] / ms, demand[i], tr.qe_mean[i] / ms, st["u"][i], self.u_lo, self.u_hi,
                self.p_lo, self.p_hi, soc_lo, soc_hi, soc[i] - self.soc_target, self.limit)
            self.solve_times.append(time.perf_counter() - t0)
            st["u"][i] = u
            actions[i] = u * self.m_rated / self.torque_per_action
        actions = np.clip(actions, -1.0, 1.0).astype(np.float32)
        return (actions[0] if single else actions), None
