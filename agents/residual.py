"""Residual policies: a learned correction on top of a rule-based controller.

The action sent to the env is ``clip(base(obs) + scale x residual, -1, 1)``: ``base`` is the
tuned peak shaving (:class:`agents.baselines.PeakShavingPolicy` with the parameters of
``configs/baselines/peak_shaving.yaml``) and ``residual`` the network's action in [-1, 1]. An
untrained network (mean zero) acts as the baseline, so training starts from the best simple
controller and learns what it misses; the baseline's SOC term keeps the charge balance while
the correction is small.

- :class:`ResidualVecEnv` wraps an :class:`ship_env.sb3.SB3VecEnv` for training (the base
  controller sees the raw observations; SB3's normalisation wraps outside);
- :class:`ResidualPolicy` is the trained policy as the evaluation runs it.

``policy.yaml`` of a residual policy holds ``residual: {base: peak_shaving, scale, params}``.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

__all__ = ["ResidualVecEnv", "ResidualPolicy", "base_controller", "residual_meta"]


def base_controller(native_env, params: dict[str, float] | None = None):
    """The peak-shaving base of a native env (vector or single), with ``params`` or the tuned."""
    from agents.baselines import PeakShavingPolicy
    from agents.evaluate import peak_shaving_parameters

    kw = dataclasses.asdict(peak_shaving_parameters()) if params is None else dict(params)
    return PeakShavingPolicy.from_env(native_env, **kw)


def residual_meta(scale: float, params: dict[str, float]) -> dict[str, Any]:
    """The ``residual`` entry of ``policy.yaml``."""
    return {"base": "peak_shaving", "scale": float(scale),
            "params": {k: float(v) for k, v in params.items()}}


def _combine(base_action: np.ndarray, residual: np.ndarray, scale: float) -> np.ndarray:
    return np.clip(base_action + scale * np.asarray(residual, np.float64), -1.0, 1.0).astype(
        np.float32)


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

    def __init__(self, venv, scale: float, params: dict[str, float] | None = None):
        super().__init__(venv)
        if not 0.0 < scale <= 2.0:
            raise ValueError(f"residual scale = {scale!r}; allowed: 0 < scale <= 2")
        self.scale = float(scale)
        self.base = base_controller(venv.venv, params)
        self._obs = None
        self._start = np.ones(venv.num_envs, bool)

    def reset(self):
        """Reset every env and the base controller's filters."""
        self._obs = self.venv.reset()
        self._start[:] = True
        return self._obs

    def step_async(self, actions: np.ndarray) -> None:
        """The base action of the last observation plus the scaled residual."""
        base, _ = self.base.predict(self._obs, episode_start=self._start)
        self._start[:] = False
        self.venv.step_async(_combine(base, actions, self.scale))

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

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(action, state) for a batch of raw observations (n_env, n_obs)."""
        obs = np.asarray(observation)
        base, _ = self.base.predict(obs, episode_start=episode_start)
        res, _ = self.trained.predict(obs, deterministic=deterministic)
        return _combine(base, res, self.scale), state
