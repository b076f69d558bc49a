"""The single-ship Gymnasium environment :class:`ShipPropulsionEnv`."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from physics.config.scenario import FidelityConfig, ScenarioConfig
from physics.limits import check_seed
from physics.plant import layout as L
from physics.seakeeping import layout as SL
from ship_env.batch import REWARD_PARTS, PlantFacts, ShipBatch, resolve_config
from ship_env.config import DomainConfig, RewardConfig, as_tuple
from ship_env.render import Dashboard
from ship_env.spaces import observation_table

__all__ = ["ShipPropulsionEnv"]


class ShipPropulsionEnv(gym.Env):
    """Twin-screw ro-pax ferry in irregular head seas: smooth the engine load with PTO/PTI.

    ## Description
    The coupled plant of :mod:`physics.plant` (6-DoF seakeeping in irregular waves, two
    Wageningen B-series propellers with ventilation losses, two shaft lines with a PTO/PTI
    machine each, a shared battery, two medium-speed diesel engines each under its PI governor
    with smoke and torque limiters). The ship holds its governor setting for the scenario speed
    (24 kn in ``head_hs6.5``); the waves make the propeller load, hence the engine brake power,
    fluctuate. The agent commands the shaft machines (boost with battery power or take power
    off the shaft) and/or offsets the governor setpoints, every ``control_interval`` seconds;
    the plant advances in steps of its own ``dt`` (0.5 s at the training fidelity: the motions
    in one RK4 step, the propulsion chain in 5 sub-steps of 0.1 s) with the commands held.

    ## Action Space
    ``Box(-1, 1, (n,), float32)``, scaled linearly to physical commands:

    ===  ===========================  =============================================  ========
    mode ``pto_pti`` (n = 2)           torque of the port / starboard shaft machine   N m
         action 1 = ``max_machine_torque`` x rated torque (11,500 N m); > 0 PTI (motor),
         < 0 PTO (generator). With the hotel load through the PTOs (the reference plant:
         1 MW, ``propulsion.hotel``) each machine adds its generator share at any action
         (action 0: -3,370 N m at 1,500 rpm, i.e. 0.5 MW), so the usable range is offset:
         about -0.71 already reaches the full generator rating, and +1 motors with 1.3 MW
         net. The machine and battery limits may curtail it (see info).
    mode ``setpoint`` (n = 2)          offset of the port / starboard governor speed  rad/s
         setpoint; action 1 = ``max_setpoint_offset`` x engine rated speed. The offset
         passes the governor's setpoint-rate limiter (0.75 rpm/s in the reference engine):
         a step of action 1 (15.4 rpm) is reached by the setpoint after about 20 s, and
         the engine follows as far as its torque limit allows.
    mode ``both`` (n = 4)              [torque port, torque stbd, offset port, offset stbd]
    ===  ===========================  =============================================  ========

    Out-of-range actions are clipped to [-1, 1] (``info["action_clipped"]`` is True); NaN or
    infinite entries and a wrong shape raise ``ValueError``.

    ## Observation Space
    ``Box(-obs_clip, obs_clip, (n_obs,), float64)``. Each entry is (value - reference) / scale,
    clipped to [-obs_clip, obs_clip]; reference "settled" is the calm-water value at the start
    state. ``observations`` selects a subset (in this order); ``wave_preview`` appends the
    incident-wave elevation at the given distances ahead of the bow (a wave radar).

    {observation_table}

    (table: :data:`ship_env.spaces.OBSERVATIONS`, the outputs' units; MCR = engine rated
    power). Reference "mean" (the ``*_fluctuation_<side>`` entries): the measurement minus its
    moving mean (time constant ``reward.load_time_constant``, 30 s, the one the load part measures
    the power fluctuation from), as a ship's automation computes it.

    min = -obs_clip, max = obs_clip for every entry (default 10).

    ## Rewards
    The reward of a control interval is the sum of four parts, each returned in ``info`` as
    ``reward_<part>`` and added in this order (they add up exactly to the reward), all <= 0
    except the fuel part, which is positive when the interval's specific fuel is below the
    calm-water one:

    - ``load``: - w_load x mean over plant steps and both engines of
      ((P_b - P_mean) / (load_scale x MCR))^2, where P_mean is a moving mean (time constant
      ``load_time_constant``, 30 s) of each engine's brake power: the load fluctuation. With
      ``load_relative`` the scale is instead the wave load of that shaft, sqrt(W^2 +
      (load_floor x MCR)^2), W^2 the moving mean square (time constant
      ``wave_load_time_constant``, 120 s; a plain mean over an episode's first steps) of the
      propeller power's fluctuation (Q_prop - its moving mean) x 2 pi n: about 1 per engine
      for the PI governor in any sea, so that a calm sea's relative reduction counts as much
      as a rough one's;
    - ``fuel``: - w_fuel x (specific fuel / calm-water specific fuel - 1), the specific fuel
      being (fuel burnt + fuel equivalent of the battery energy) per propeller energy
      (Q_prop x 2 pi n, both shafts) over the interval. Battery energy drawn counts at the
      calm-water SFOC over the generator efficiency (the fuel that puts it back through the
      PTO), energy stored at the SFOC times the motor efficiency (the fuel it saves through the
      PTI), so draining the battery does not pay and a charge-discharge cycle costs its
      losses; per propeller energy, because energy taken off the propeller (a slower ship) is
      no saving. Per 0.5 s interval the ratio swings with the waves (the propeller energy
      follows the wave load at once, the fuel with the governor's lag: from -9 to +4 per
      step in Hs 6.5 m at zero action) and its episode mean is not zero in waves (-0.09 per
      step in Hs 6.5 m, +0.39 in the parametric-roll case, where the waves move the engine to
      a lower specific consumption); it is the difference between policies it rewards;
    - ``soc``: - w_soc x ((SOC - target) / half the allowed SOC range)^2 at the interval end
      (target: the initial SOC 0.6);
    - ``limits``: - w_limits x (engine overload above MCR + machine torque curtailment / rated
      torque + 1 if the SOC is outside [soc_min, soc_max]) - ``termination`` on a terminating
      step. The overload is the mean over plant steps of max(P_b / MCR - 1, 0) summed over the
      engines: at the 24 kn setting the engines run at 102.7 % MCR in calm water (12.33 MW
      with the 0.5 MW hotel share of each shaft; -0.054 per step at zero action) and above MCR
      most of the time in Hs 6.5 m head seas. The
      curtailment counts every torque the machine could not deliver, its own power limit
      above its base speed (1,495 rpm, i.e. 512 engine rpm) included.

    The defaults (``RewardConfig``: load 1, fuel 10, soc 1, limits 1, termination 100) reward
    smoothing the engine load without burning more fuel or draining the battery.

    ## Starting State
    The plant settled ``settle`` seconds (120 s) in calm water at zero control, time reset to
    0 (the same for every seed). Each ``reset`` draws a new wave realisation (a seed from the
    env's ``np_random``) and, with ``hs_range``, its Hs uniformly from that range; with
    ``domain`` (:class:`ship_env.config.DomainConfig`) Hs, Tz, the heading and the initial
    SOC (the reward's SOC target then follows it; the
    observation ``soc_deviation`` shows the SOC against it).

    ## Episode End
    - Termination: capsize, non-finite state, engine stall or overspeed trip, turbocharger
      overspeed, propeller windmilling, engine model
      failure (``info["status"]``: index into ``physics.plant.layout.STATUS_NAMES``), and, with
      ``terminate_on_soc``, the SOC outside ``soc_limits``.
    - Truncation: by the registry's ``TimeLimit`` (``ShipPropulsion-v0``: 1,200 steps, i.e.
      600 s at the 0.5 s default interval); also after ``episode_length`` seconds if given.

    ## Arguments
    ``gymnasium.make("ShipPropulsion-v0", **kwargs)`` with keyword arguments (validated; a bad
    value raises ``physics.config.ConfigError`` naming the field, value, unit and range):

    - ``scenario`` (str | Path | ScenarioConfig): scenario YAML or config
      (default ``scenarios/head_hs6.5.yaml``);
    - ``action_mode`` ("pto_pti" | "setpoint" | "both");
    - ``control_interval`` (float, s, a multiple of the plant step; default 0.5);
    - ``episode_length`` (float | None, s);
    - ``fidelity`` (FidelityConfig | mapping: ``mesh_scale``, ``n_components``,
      ``engine_model`` "cycle" | "mean_value", ``motion_dt`` (s), ``propulsion_substeps``;
      default ``ship_env.config.TRAINING_FIDELITY``: 0.5, 40, "mean_value", 0.5 s, 5; a
      mapping changes only the fields it names, the others keep the training fidelity's);
    - ``reward`` (RewardConfig | mapping): weights and scales above;
    - ``observations`` (sequence of names | None), ``wave_preview`` (distances, m);
    - ``hs_range`` ((low, high) m | None); ``domain`` (DomainConfig | mapping | None: ranges
      of ``hs`` [m], ``tz`` [s], ``heading_deg`` and the initial ``soc``);
      ``max_setpoint_offset`` (-, of rated speed, 0.03);
      ``max_machine_torque`` (-, of rated torque, 1.0); ``machine_action`` ("rated" |
      "available": action 1 = the torque the machine can add at its speed and the SOC at the
      interval start with both machines alike, hotel share included, so that neither the
      machine's nor the battery's limits curtail it there | "tracking": action 1 = that
      torque at every plant evaluation within the interval, so that it follows the range as
      the shaft speed and the SOC change and is never curtailed; default "rated");
      ``available_speed_margin`` (-, 0: with "available", the range is the narrowest over
      machine speeds within this fraction of the interval-start speed);
      ``terminate_on_soc`` (bool);
      ``soc_limits`` ((low, high) | None: the battery's soc_min, soc_max 0.2, 0.9);
      ``settle`` (s, 120); ``obs_clip`` (10); ``history`` (s shown by the renderer, 300);
    - ``render_mode`` ("rgb_array" | "human" | None).

    ## Version History
    - v0: first version.
    """

    if __doc__:     # None under python -OO
        __doc__ = __doc__.replace("{observation_table}",
                                  observation_table().replace("\n", "\n    "))

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 4}

    def __init__(self, *, scenario: str | Path | ScenarioConfig | None = None,
                 action_mode: str | None = None, control_interval: float | None = None,
                 episode_length: float | None = None,
                 fidelity: FidelityConfig | dict | None = None,
                 reward: RewardConfig | dict | None = None,
                 observations: tuple[str, ...] | list[str] | None = None,
                 wave_preview: tuple[float, ...] | list[float] | None = None,
                 hs_range: tuple[float, float] | list[float] | None = None,
                 domain: DomainConfig | dict | None = None,
                 max_setpoint_offset: float | None = None,
                 max_machine_torque: float | None = None, machine_action: str | None = None,
                 available_speed_margin: float | None = None,
                 terminate_on_soc: bool | None = None,
                 soc_limits: tuple[float, float] | list[float] | None = None,
                 settle: float | None = None, obs_clip: float | None = None,
                 history: float | None = None, render_mode: str | None = None):
        cfg, sc = resolve_config(
            scenario, action_mode=action_mode, control_interval=control_interval,
            episode_length=episode_length, fidelity=fidelity, reward=reward,
            observations=as_tuple(observations),
            wave_preview=as_tuple(wave_preview),
            hs_range=as_tuple(hs_range), domain=domain,
            max_setpoint_offset=max_setpoint_offset, max_machine_torque=max_machine_torque,
            machine_action=machine_action, available_speed_margin=available_speed_margin,
            terminate_on_soc=terminate_on_soc,
            soc_limits=as_tuple(soc_limits), settle=settle,
            obs_clip=obs_clip,
            history=history)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode = {render_mode!r}; allowed: None, "
                             + ", ".join(repr(m) for m in self.metadata["render_modes"]))
        self.config = cfg
        self.render_mode = render_mode
        self._batch = ShipBatch(cfg, sc, 1)
        self._mask = np.ones(1, bool)
        self.action_space = spaces.Box(-1.0, 1.0, (self._batch.n_act,), np.float32)
        self.observation_space = spaces.Box(-cfg.obs_clip, cfg.obs_clip, (self._batch.n_obs,),
                                            np.float64)
        self._dashboard = Dashboard(cfg.history, cfg.control_interval)
        self._started = False

    # ------------------------------------------------------------------------------------------
    @property
    def observation_names(self) -> tuple[str, ...]:
        """Names of the observation entries, in order."""
        return self._batch.obs_names

    @property
    def action_names(self) -> tuple[str, ...]:
        """Names of the action entries, in order."""
        return self._batch.act_names

    @property
    def reward_parts(self) -> tuple[str, ...]:
        """Names of the reward parts (``info["reward_<name>"]``), in the order they are added."""
        return REWARD_PARTS

    @property
    def plant(self):
        """The settled plant (builder, start state) behind the env."""
        return self._batch.plant

    @property
    def plant_facts(self) -> PlantFacts:
        """The plant's nameplate and start values a controller may use (:class:`PlantFacts`)."""
        return self._batch.facts

    @property
    def outputs(self) -> np.ndarray:
        """Plant outputs of the last plant step, read-only (columns: physics.plant.signals)."""
        v = self._batch.outs[0].view()
        v.flags.writeable = False
        return v

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode: a new sea from ``np_random`` and the settled start state.

        ``seed``: an integer in [0, 2**32) (:func:`physics.limits.check_seed`) or None.
        """
        super().reset(seed=None if seed is None else check_seed(seed))
        b = self._batch
        b.reset_ship(0, self.np_random)
        self._started = True
        info = b.info(0, reset=True)
        self._dashboard.clear()
        self._record(info)
        if self.render_mode == "human":
            self.render()
        return b.obs[0].copy(), info

    def step(self, action):
        """Hold ``action`` over one control interval; (obs, reward, terminated, truncated, info)."""
        if not self._started:
            raise RuntimeError("call reset() before step()")
        b = self._batch
        b.set_actions(action, self._mask, single=True)
        b.step(self._mask)
        terminated = b.terminated(0)
        ep = self.config.episode_length
        truncated = bool(ep is not None and b.time(0) >= ep - 1e-9 and not terminated)
        if terminated or truncated:
            self._started = False
        info = b.info(0)
        self._record(info)
        if self.render_mode == "human":
            self.render()
        return b.obs[0].copy(), b.reward(0), terminated, truncated, info

    def _record(self, info: dict) -> None:
        if self.render_mode is None:
            return
        b = self._batch
        idx = b.plant.builder.idx
        s0 = idx[L.I_SK]
        st = b.states[0]
        z_eq = b.plant.out[L.O_Z]
        self._dashboard.record(info, st[s0 + SL.S_ROLL], st[s0 + SL.S_PITCH],
                               st[s0 + SL.S_Z] - z_eq)

    def render(self):
        """The dashboard: an RGB array (``rgb_array``) or a matplotlib window (``human``)."""
        if self.render_mode == "rgb_array":
            return self._dashboard.rgb_array()
        if self.render_mode == "human":
            self._dashboard.show(self.metadata["render_fps"])
        return None

    def close(self):
        """Close the renderer's figures."""
        self._dashboard.close()
