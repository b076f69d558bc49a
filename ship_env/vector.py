"""The native vector environment :class:`ShipPropulsionVectorEnv`: N ships in one numba call."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from physics.config.scenario import FidelityConfig, ScenarioConfig
from physics.limits import check_seed
from ship_env.batch import ShipBatch, resolve_config
from ship_env.config import DomainConfig, RewardConfig, as_tuple
from ship_env.env import ShipPropulsionEnv

__all__ = ["ShipPropulsionVectorEnv"]


class ShipPropulsionVectorEnv(VectorEnv):
    """``num_envs`` ships of :class:`ShipPropulsionEnv`, stepped together in one kernel call.

    The keyword arguments are those of :class:`ShipPropulsionEnv` (all ships share them), plus:

    Parameters
    ----------
    num_envs : int
        Number of ships N (>= 1).
    max_episode_steps : int, optional
        Truncate each ship's episode after this many steps (``gymnasium.make_vec`` passes the
        registry's value; the vector env does its own time limit, no wrapper).
    autoreset_mode : AutoresetMode or str
        ``NEXT_STEP`` (default, Gymnasium's): the step after a ship's episode ended resets it
        (observation of the new episode, reward 0, not done, the reset info); ``SAME_STEP``:
        the ending step resets it at once and returns the final observation and info in
        ``info["final_obs"]``, ``info["final_info"]`` (what the SB3 adapter uses).

    Ship ``i`` has its own generator: ``reset(seed=s)`` seeds it with ``s + i`` (or the i-th
    entry of a list of seeds), so its trajectory equals a :class:`ShipPropulsionEnv` reset with
    that seed and given the same actions, bit for bit (they run the same compiled code).
    All ships advance in one numba call per step (see ``ship_env.kernels``).
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, *, scenario: str | Path | ScenarioConfig | None = None,
                 max_episode_steps: int | None = None,
                 autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
                 parallel: bool = False,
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
        if isinstance(num_envs, bool) or not isinstance(num_envs, int | np.integer) \
                or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r}; allowed: an integer >= 1")
        if max_episode_steps is not None and not (isinstance(max_episode_steps, int | np.integer)
                                                  and max_episode_steps >= 1):
            raise ValueError(f"max_episode_steps = {max_episode_steps!r}; allowed: an "
                             "integer >= 1 or None")
        if render_mode is not None:
            raise ValueError(f"render_mode = {render_mode!r}: the vector env does not render; "
                             "render a single ShipPropulsionEnv instead")
        mode = AutoresetMode(autoreset_mode)
        if mode not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise ValueError(f"autoreset_mode = {autoreset_mode!r}; allowed: 'NextStep', "
                             "'SameStep'")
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
            obs_clip=obs_clip, history=history)
        self.config = cfg
        self.num_envs = int(num_envs)
        self.max_episode_steps = max_episode_steps
        self.metadata = {**self.metadata, "autoreset_mode": mode}
        self.render_mode = None
        self._batch = b = ShipBatch(cfg, sc, self.num_envs, parallel=parallel)
        from gymnasium import spaces

        self.single_action_space = spaces.Box(-1.0, 1.0, (b.n_act,), np.float32)
        self.single_observation_space = spaces.Box(-cfg.obs_clip, cfg.obs_clip, (b.n_obs,),
                                                   np.float64)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self._rngs = [seeding.np_random()[0] for _ in range(self.num_envs)]
        self._steps = np.zeros(self.num_envs, np.int64)
        self._autoreset = np.zeros(self.num_envs, bool)
        self._started = False
        self.info_keys: tuple[str, ...] | None = None
        """The info entries :meth:`step` returns (None: all; ``final_obs`` and ``final_info``
        of ended episodes always); :class:`ship_env.sb3.SB3VecEnv` sets what it copies."""

    @property
    def observation_names(self) -> tuple[str, ...]:
        """Names of the observation entries, in order."""
        return self._batch.obs_names

    @property
    def plant_facts(self):
        """The plant's nameplate and start values (:class:`ship_env.batch.PlantFacts`)."""
        return self._batch.facts

    @property
    def reward_parts(self) -> tuple[str, ...]:
        """Names of the reward parts, in the order they are added."""
        return ShipPropulsionEnv.reward_parts.fget(self)

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict | None = None):
        """Reset every ship; ``seed`` int s seeds ship i with s + i, a list seeds each ship."""
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int | np.integer):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed has {len(seeds)} entries; expected num_envs = "
                                 f"{self.num_envs}")
        seeds = [None if s is None else check_seed(s, f"seed of ship {i}")
                 for i, s in enumerate(seeds)]
        b = self._batch
        for i, s in enumerate(seeds):
            if s is not None or not self._started:
                self._rngs[i], _ = seeding.np_random(s)
            b.reset_ship(i, self._rngs[i])
        self._steps[:] = 0
        self._autoreset[:] = False
        self._started = True
        infos = b.infos(reset=np.ones(self.num_envs, bool))
        return b.obs.copy(), infos

    def step(self, actions):
        """Step every ship one control interval (autoreset per ``metadata``)."""
        if not self._started:
            raise RuntimeError("call reset() before step()")
        b = self._batch
        n = self.num_envs
        next_step = self.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
        to_reset = self._autoreset.copy() if next_step else np.zeros(n, bool)
        active = ~to_reset
        b.set_actions(actions, active)
        b.step(active)
        for i in np.flatnonzero(to_reset):
            b.reset_ship(i, self._rngs[i])
        self._steps[to_reset] = 0
        self._steps[active] += 1
        rewards = np.where(active, b.rewards(), 0.0)
        terminated = active & b.terminations()
        late = np.zeros(n, bool)
        if self.max_episode_steps is not None:
            late |= self._steps >= self.max_episode_steps
        ep = self.config.episode_length
        if ep is not None:
            late |= b.times() >= ep - 1e-9
        truncated = active & ~terminated & late
        done = terminated | truncated
        if next_step:
            self._autoreset = done
            return b.obs.copy(), rewards, terminated, truncated, b.infos(reset=to_reset,
                                                                         keys=self.info_keys)
        obs = b.obs.copy()
        if not done.any():
            return obs, rewards, terminated, truncated, b.infos(reset=to_reset,
                                                                keys=self.info_keys)
        # as Gymnasium's SyncVectorEnv: final_obs an object array, final_info a dict of arrays
        # with ``_key`` masks (the ended ships' last infos); the ended ships start anew at once
        final_info = b.infos(reset=to_reset, present=done, keys=self.info_keys)
        fo = np.empty(n, dtype=object)
        for i in np.flatnonzero(done):
            fo[i] = obs[i].copy()
            b.reset_ship(i, self._rngs[i])
            self._steps[i] = 0
            obs[i] = b.obs[i]
        infos = b.infos(reset=to_reset | done, keys=self.info_keys)
        infos.update(final_obs=fo, _final_obs=done.copy(), final_info=final_info,
                     _final_info=done.copy())
        return obs, rewards, terminated, truncated, infos
