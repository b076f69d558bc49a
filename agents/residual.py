"""Residual policies: a learned correction on top of a rule-based controller.

The action sent to the env is ``clip(base(obs) + a x residual, -1, 1)`` within the base's SOC
window (:meth:`agents.baselines.PeakShavingPolicy.soc_guard`, applied to the sum): ``base`` is the
tuned peak shaving (:class:`agents.baselines.PeakShavingPolicy` with the parameters of
``configs/baselines/peak_shaving.yaml``) and ``residual`` the network's action in [-1, 1]. An
untrained network (mean zero) acts as the baseline, so training starts from the best simple
controller and learns what it misses; the baseline's SOC term keeps the charge balance while
the correction is small. The authority ``a`` is ``scale``, or with a relative authority k
``min(scale, k x rms(base))`` per ship, rms(base) the moving root mean square of the base's
actions over both machines (:class:`Authority`): the base's action is a measure of the sea (it
is about 0.4 in Hs 6.5 m head seas and below 0.01 in a calm beam sea), and a correction with a
fixed authority that is small against the base's action in a rough sea is large against it in
a calm one.

- :class:`ResidualVecEnv` wraps an :class:`ship_env.sb3.SB3VecEnv` for training (the base
  controller sees the raw observations; SB3's normalisation wraps outside);
- :class:`ResidualPolicy` is the trained policy as the evaluation runs it.

``policy.yaml`` of a residual policy holds ``residual: {base: peak_shaving, scale, params}``
and, with a relative authority, ``relative_authority`` and ``authority_time_constant``.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

__all__ = ["ResidualVecEnv", "ResidualPolicy", "Authority", "base_controller",
           "base_parameters", "residual_meta"]


def base_parameters(params: dict[str, float] | None = None) -> dict[str, float]:
    """The peak-shaving keyword arguments a residual's base runs with.

    ``params`` (a residual's ``policy.yaml`` entry) or, for None, the tuned ones; parameters a
    policy written before they existed does not hold (the SOC window) take the defaults of
    :class:`agents.baselines.tuning.PeakShavingConfig`.
    """
    from agents.baselines.tuning import PeakShavingConfig
    from agents.evaluate import peak_shaving_parameters

    if params is None:
        return dataclasses.asdict(peak_shaving_parameters())
    kw = dataclasses.asdict(PeakShavingConfig())
    kw.update({k: float(v) for k, v in params.items()})
    return kw


def base_controller(native_env, params: dict[str, float] | None = None):
    """The peak-shaving base of a native env (vector or single), with ``params`` or the tuned."""
    from agents.baselines import PeakShavingPolicy

    return PeakShavingPolicy.from_env(native_env, **base_parameters(params))


def residual_meta(scale: float, params: dict[str, float], relative_authority=None,
                  authority_time_constant: float = 60.0) -> dict[str, Any]:
    """The ``residual`` entry of ``policy.yaml``."""
    meta = {"base": "peak_shaving", "scale": float(scale),
            "params": {k: float(v) for k, v in params.items()}}
    if relative_authority is not None:
        meta["relative_authority"] = float(relative_authority)
        meta["authority_time_constant"] = float(authority_time_constant)
    return meta


class Authority:
    """The residual's authority per ship: ``scale``, or ``min(scale, k x rms(base))``.

    rms(base) is the root of a moving mean square (time constant ``time_constant`` [s], at the
    control ``interval`` [s]; a plain mean over an episode's first steps) of the base's actions
    over both machines, updated with each new base action before it is used.
    """

    def __init__(self, n: int, scale: float, relative: float | None = None,
                 time_constant: float = 60.0, interval: float = 0.5):
        if not 0.0 < scale <= 2.0:
            raise ValueError(f"residual scale = {scale!r}; allowed: 0 < scale <= 2")
        if relative is not None and not relative > 0.0:
            raise ValueError(f"relative_authority = {relative!r}; allowed: > 0")
        self.scale, self.relative = float(scale), relative
        self.beta = min(1.0, interval / time_constant)
        self.ms = np.zeros(n)
        self.steps = np.zeros(n)

    def __call__(self, base: np.ndarray, starts: np.ndarray) -> np.ndarray:
        """(n, 1) authority for the base actions (n, m); ``starts`` (n,) new episodes."""
        if self.relative is None:
            return np.full((base.shape[0], 1), self.scale)
        starts = np.asarray(starts, bool)
        self.ms[starts] = 0.0
        self.steps[starts] = 0.0
        gain = np.maximum(self.beta, 1.0 / (self.steps + 1.0))
        self.ms += gain * ((np.asarray(base, float) ** 2).mean(1) - self.ms)
        self.steps += 1.0
        return np.minimum(self.scale, self.relative * np.sqrt(self.ms))[:, None]


def _combine(base, obs, base_action: np.ndarray, residual: np.ndarray,
             authority) -> np.ndarray:
    """clip(base + authority x residual, -1, 1) within the base's SOC window."""
    a = np.clip(base_action + authority * np.asarray(residual, np.float64), -1.0, 1.0)
    return base.soc_guard(a, obs)


def _vec_env_wrapper():
    from stable_baselines3.common.vec_env import VecEnvWrapper

    return VecEnvWrapper


class ResidualVecEnv(_vec_env_wrapper()):
    """An SB3 ``VecEnv`` whose actions are residuals on the base controller's.

    Parameters
    ----------
    venv : ship_env.sb3.SB3VecEnv
        One native vector env in SB3 form (the base needs its plant facts).
    scale : float
        Action change of residual 1 [-].
    params : mapping, optional
        Peak-shaving parameters (default: the tuned ones).
    """

    def __init__(self, venv, scale: float, params: dict[str, float] | None = None, *,
                 relative_authority: float | None = None,
                 authority_time_constant: float = 60.0):
        super().__init__(venv)
        self.scale = float(scale)
        self.base = base_controller(venv.venv, params)
        self.authority = Authority(venv.num_envs, scale, relative_authority,
                                   authority_time_constant,
                                   venv.venv.unwrapped.plant_facts.control_interval)
        self._obs = None
        self._start = np.ones(venv.num_envs, bool)

    def reset(self):
        """Reset every env and the base controller's filters."""
        self._obs = self.venv.reset()
        self._start[:] = True
        return self._obs

    def step_async(self, actions: np.ndarray) -> None:
        """The base action of the last observation plus the scaled residual."""
        base, _ = self.base.predict(self._obs, episode_start=self._start, guard=False)
        a = self.authority(base, self._start)
        self._start[:] = False
        self.venv.step_async(_combine(self.base, self._obs, base, actions, a))

    def step_wait(self):
        """(obs, rewards, dones, infos); an ended env's filters restart on its new episode."""
        obs, rew, dones, infos = self.venv.step_wait()
        self._obs = obs
        self._start = np.asarray(dones, bool).copy()
        return obs, rew, dones, infos


class ResidualPolicy:
    """A trained residual policy on an env: ``predict`` gives the combined action."""

    def __init__(self, trained, native_env):
        meta = trained.meta["residual"]
        if meta.get("base") != "peak_shaving":
            raise ValueError(f"{trained.path}: residual base {meta.get('base')!r}; allowed: "
                             "peak_shaving")
        self.trained = trained
        self.scale = float(meta["scale"])
        self.base = base_controller(native_env, meta["params"])
        self._meta = meta
        self._interval = native_env.unwrapped.plant_facts.control_interval
        self.authority = None

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(action, state) for a batch of raw observations (n_env, n_obs)."""
        obs = np.asarray(observation)
        n = obs.shape[0]
        if self.authority is None or self.authority.ms.shape[0] != n:
            self.authority = Authority(n, self.scale, self._meta.get("relative_authority"),
                                       self._meta.get("authority_time_constant", 60.0),
                                       self._interval)
            episode_start = np.ones(n, bool)
        starts = np.zeros(n, bool) if episode_start is None else np.asarray(episode_start, bool)
        base, _ = self.base.predict(obs, episode_start=episode_start, guard=False)
        res, _ = self.trained.predict(obs, deterministic=deterministic)
        return _combine(self.base, obs, base, res, self.authority(base, starts)), state
