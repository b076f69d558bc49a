"""Peak shaving: PTO/PTI torque from a high-pass filter of engine power, with SOC regulation.

The machine of each shaft supplies the fast part of its engine's brake-power fluctuation and
damps the fast part of the shaft-speed fluctuation that makes the governor move the rack:

    T_machine = share x HP(P_b) / omega_machine
                - k_speed x HP(omega_e - omega_0) / (0.05 omega_0) x T_max
                + k_soc x (SOC - SOC_0) / 0.35 x T_max

with HP(s) = tau s / (tau s + 1) a first-order high-pass (designed with python-control and
discretised at the control interval by the Tustin rule, ``control.c2d``), SOC_0 the settled
SOC (or, when the env observes ``soc_deviation``, the episode's SOC target), P_b the measured
brake power (observation), omega_machine the machine's speed at the calm-water point. When the
wave load raises the engine's power, the machine motors (PTI, from the battery) and the
governor takes fuel off; when it drops, the machine generates (PTO) and the governor adds fuel:
the engine sees a smoother load. The machine torque reaches the engine only through the shaft
speed and the governor (the governor, not the machine, sets the engine torque), so a feedback
on brake power alone acts with the governor's lag; the speed term takes the wave torque off the
shaft before the governor reacts. The high-pass has zero mean, so the battery is cycled, not
drained; the proportional SOC term pulls the SOC back to its start value against the losses.

A SOC window guards the charge balance where the proportional term cannot: within
``soc_taper`` of the window's edge ``soc_window`` the action's discharging side (PTI, > 0) is
scaled down linearly to zero at SOC_0 - ``soc_window``, and its charging side (PTO, < 0) to zero
at SOC_0 + ``soc_window`` (:meth:`PeakShavingPolicy.soc_guard`). Such a drift happens where the
machines' torque limits clip one side more than the other: the PTOs also generate the hotel
load, so a PTO command meets the machine's rated torque earlier than a PTI command of the same
size, and a zero-mean high-pass command whose peaks reach the limit discharges the battery on
average (in steep seas at 16 kn, where the actions are large and the shaft slow). With a
zero command the PTOs still carry the hotel load and the battery rests, so the SOC stays
within the window; the evaluation's charge-sustaining band is +-0.05.

The constructor's default gains (tau 5 s, share 0.5, k_speed 1.5, k_soc 0.5) are the untuned
starting point; ``shipsim evaluate`` runs ``peak_shaving`` with the gains tuned on training
seeds under the charge-sustaining rule (``agents/baselines/tuning.py``,
``configs/baselines/peak_shaving.yaml``). With the speed term the brake-power std falls on
every seed of a 10-seed head-sea test (slow test); what the tuned policy does against the PI
governor on held-out seeds is in ``docs/agents/`` (row ``power_std_change``).

The torque of action 1 is a fixed torque, so the policy needs an env with
``machine_action='rated'`` (action 1 = ``max_machine_torque`` x the rated torque); with
'available' or 'tracking' action 1 is a fraction of a range that changes with the shaft speed
and the SOC, and :meth:`PeakShavingPolicy.from_env` refuses such an env.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["PeakShavingPolicy", "highpass_coefficients"]


def highpass_coefficients(tau: float, interval: float) -> tuple[np.ndarray, np.ndarray]:
    """(b, a) of HP(s) = tau s / (tau s + 1), Tustin-discretised at ``interval`` [s].

    ``tau`` [s] is the filter time constant; ``a[0] == 1``. Requires python-control.
    """
    if not tau > 0:
        raise ValueError(f"tau = {tau!r} s is outside the allowed range > 0 s")
    if not interval > 0:
        raise ValueError(f"interval = {interval!r} s is outside the allowed range > 0 s")
    try:
        import control
    except ImportError as exc:  # pragma: no cover - dependency of the project
        raise ImportError("PeakShavingPolicy needs python-control (pip install control)") from exc
    hp = control.tf([tau, 0.0], [tau, 1.0])
    d = control.c2d(hp, interval, method="tustin")
    num = np.asarray(d.num[0][0], float)
    den = np.asarray(d.den[0][0], float)
    return num / den[0], den / den[0]


class PeakShavingPolicy:
    """High-pass peak shaving with SOC regulation (see the module docstring).

    Parameters
    ----------
    observation_names : sequence of str
        The env's observation names; must hold ``brake_power_port``, ``brake_power_stbd`` and
        ``soc``.
    action_mode : str
        ``"pto_pti"`` or ``"both"`` (the setpoint offsets are then 0).
    control_interval : float
        Env control interval [s].
    power_scale : float
        Brake power of one observation unit [W] (0.2 x MCR in :mod:`ship_env.spaces`).
    torque_of_action : float
        Machine torque of action 1 [N m].
    machine_speed : float
        Machine speed at the calm-water operating point [rad/s].
    tau : float
        High-pass time constant [s] (passes the wave-encounter periods of 5-10 s).
    share : float
        Fraction of the high-passed brake-power fluctuation the machine takes [-].
    speed_gain : float
        Action per observation unit (5 % of the settled speed) of high-passed engine speed
        [-]; needs the observations ``engine_speed_port``, ``engine_speed_stbd`` when > 0.
    soc_gain : float
        Action per 0.35 of SOC deviation [-] (one unit of the ``soc`` observation).
    soc_scale : float
        SOC per unit of the SOC observation used: ``soc_deviation`` (the deviation from the
        episode's target) when the env observes it, else ``soc`` (from the settled SOC) [-].
    soc_window : float
        Half-width of the SOC window about SOC_0 [-]: no discharge below SOC_0 - soc_window,
        no charge above SOC_0 + soc_window (:meth:`soc_guard`); 0 turns the guard off.
    soc_taper : float
        SOC range inside each edge of the window over which that side is scaled down [-].
    """

    def __init__(self, observation_names, action_mode: str, control_interval: float,
                 power_scale: float, torque_of_action: float, machine_speed: float, *,
                 tau: float = 5.0, share: float = 0.5, speed_gain: float = 1.5,
                 soc_gain: float = 0.5, soc_scale: float = 0.35, soc_window: float = 0.04,
                 soc_taper: float = 0.01):
        names = list(observation_names)
        need = ("brake_power_port", "brake_power_stbd", "soc")
        if speed_gain != 0.0:
            need += ("engine_speed_port", "engine_speed_stbd")
        missing = [n for n in need if n not in names]
        if missing:
            raise ValueError(f"PeakShavingPolicy needs the observations {need}; missing "
                             f"{missing}")
        if action_mode not in ("pto_pti", "both"):
            raise ValueError(f"action_mode = {action_mode!r}; PeakShavingPolicy needs "
                             "'pto_pti' or 'both'")
        for name, v in (("power_scale", power_scale), ("torque_of_action", torque_of_action),
                        ("machine_speed", machine_speed)):
            if not v > 0:
                raise ValueError(f"{name} = {v!r} is outside the allowed range > 0")
        self.i_power = np.array([names.index("brake_power_port"),
                                 names.index("brake_power_stbd")])
        self.i_speed = np.array([names.index("engine_speed_port"),
                                 names.index("engine_speed_stbd")]) if speed_gain != 0.0 \
            else self.i_power
        self.speed_gain = float(speed_gain)
        self.i_soc = names.index("soc_deviation" if "soc_deviation" in names else "soc")
        self.n_act = 2 if action_mode == "pto_pti" else 4
        self.b, self.a = highpass_coefficients(tau, control_interval)
        self.gain = share * power_scale / (machine_speed * torque_of_action)
        if not soc_scale > 0:
            raise ValueError(f"soc_scale = {soc_scale!r} is outside the allowed range > 0")
        self.soc_gain = float(soc_gain) * float(soc_scale) / 0.35
        if not 0.0 <= soc_window <= 0.5:
            raise ValueError(f"soc_window = {soc_window!r} [-] is outside the allowed range "
                             "[0, 0.5]")
        if soc_window > 0.0 and not 0.0 < soc_taper <= soc_window:
            raise ValueError(f"soc_taper = {soc_taper!r} [-] is outside the allowed range "
                             f"(0, soc_window = {soc_window}]")
        self.soc_scale = float(soc_scale)
        self.soc_window = float(soc_window)
        self.soc_taper = float(soc_taper)
        self._state = None

    @classmethod
    def from_env(cls, env, **kwargs) -> PeakShavingPolicy:
        """The policy for a :class:`ship_env.ShipPropulsionEnv` (or its vector form).

        Raises
        ------
        ValueError
            If the env's ``machine_action`` is not ``'rated'`` (the torque of action 1 is then
            no fixed torque; see the module docstring), or for the checks of the constructor.
        """
        core = env.unwrapped
        cfg = core.config
        if cfg.machine_action != "rated":
            raise ValueError(f"machine_action = {cfg.machine_action!r}: PeakShavingPolicy "
                             "computes a machine torque [N m] and needs machine_action "
                             "'rated' (action 1 = max_machine_torque x the rated torque); "
                             "with 'available' or 'tracking' action 1 is a fraction of a "
                             "range that varies with shaft speed and SOC")
        facts = core.plant_facts
        scales = facts.observation_scales
        soc = "soc_deviation" if "soc_deviation" in scales else "soc"
        kwargs.setdefault("soc_scale", scales.get(soc, 0.35))
        # a missing observation is refused by the constructor, before the scale is checked
        return cls(core.observation_names, cfg.action_mode, cfg.control_interval,
                   scales.get("brake_power_port", math.nan), facts.torque_per_action,
                   facts.machine_speed_ratio * facts.setpoint_speed, **kwargs)

    def soc_guard(self, action, observation) -> np.ndarray:
        """``action`` (n_env, n_act) with the SOC window applied to its machine columns.

        With d the SOC deviation [-] from the observation, the discharging side (> 0) is
        multiplied by clip((d + w) / t, 0, 1) and the charging side (< 0) by
        clip((w - d) / t, 0, 1), w = ``soc_window``, t = ``soc_taper``: both are untouched
        while |d| <= w - t. Returns a new float32 array; ``action`` is not modified.
        """
        act = np.array(action, np.float32, ndmin=2)
        if self.soc_window == 0.0:
            return act
        obs = np.asarray(observation, float).reshape(act.shape[0], -1)
        d = obs[:, [self.i_soc]] * self.soc_scale
        w, t = self.soc_window, self.soc_taper
        f_dis = np.clip((d + w) / t, 0.0, 1.0)
        f_ch = np.clip((w - d) / t, 0.0, 1.0)
        m = act[:, :2]
        act[:, :2] = np.where(m > 0.0, m * f_dis, m * f_ch)
        return act

    def predict(self, observation, state=None, episode_start=None, deterministic=True, *,
                guard: bool = True):
        """(action, state) for one observation (n_obs,) or a batch (n_env, n_obs).

        ``state`` (n_env, 4, 2): filter states [previous input, previous output] of the
        brake power (port, stbd) and the engine speed (port, stbd); None uses (and updates)
        the policy's own. ``episode_start`` (n_env,) bool
        restarts the filters of those envs (a new episode: the first input is the reference).
        ``guard`` False returns the action without the SOC window (for a policy that adds its
        own correction and applies :meth:`soc_guard` to the sum).
        """
        obs = np.asarray(observation, float)
        single = obs.ndim == 1
        obs2 = obs[None] if single else obs
        n = obs2.shape[0]
        p = np.concatenate([obs2[:, self.i_power], obs2[:, self.i_speed]], axis=1)
        own = state is None
        st = self._state if own else np.array(state, float)
        fresh = st is None or st.shape != (n, 4, 2)
        if fresh:
            st = np.zeros((n, 4, 2))
            st[:, :, 0] = p
        if episode_start is not None:
            restart = np.asarray(episode_start, bool).reshape(n)
            st[restart, :, 0] = p[restart]
            st[restart, :, 1] = 0.0
        b0, b1 = self.b[0], self.b[1]
        a1 = self.a[1]
        y = b0 * p + b1 * st[:, :, 0] - a1 * st[:, :, 1]
        st = np.stack([p, y], axis=-1)
        act = np.zeros((n, self.n_act), np.float32)
        u = (self.gain * y[:, :2] - self.speed_gain * y[:, 2:]
             + self.soc_gain * obs2[:, [self.i_soc]])
        act[:, :2] = np.clip(u, -1.0, 1.0)
        if guard:
            act = self.soc_guard(act, obs2)
        if own:
            self._state = st
        return (act[0] if single else act), st
