"""Trained policies as the baselines are used: ``predict(obs)`` on raw env observations.

A saved policy folder (``shipsim train`` writes ``<run>/best`` and ``<run>/final``; shipped
policies live in ``agents/policies/<name>``) holds

- ``model.zip``: the Stable-Baselines3 model,
- ``vecnormalize.pkl``: the observation normalisation statistics of training,
- ``policy.yaml``: the algorithm and the env settings it was trained on (observations, action
  mode, fidelity ...), so an evaluation builds the env the policy expects.

:class:`TrainedPolicy` normalises the observations with the frozen training statistics and
calls the model deterministically.
"""

from __future__ import annotations

import pickle
from pathlib import Path
from typing import Any

import numpy as np
import yaml

__all__ = ["TrainedPolicy", "SHIPPED_DIR", "shipped_policies", "resolve_policy_path"]

SHIPPED_DIR = Path(__file__).with_name("policies")
"""Folder of the shipped (committed) policies."""


def shipped_policies() -> list[str]:
    """Names of the shipped policies (folders of :data:`SHIPPED_DIR` with a model)."""
    if not SHIPPED_DIR.is_dir():
        return []
    return sorted(p.name for p in SHIPPED_DIR.iterdir() if (p / "model.zip").exists())


def resolve_policy_path(name: str | Path) -> Path:
    """A policy folder from a path (folder or its ``model.zip``) or a shipped policy's name.

    Raises
    ------
    FileNotFoundError
        Naming the shipped policies when nothing matches.
    """
    p = Path(name)
    if p.name == "model.zip":
        p = p.parent
    if (p / "model.zip").exists():
        return p
    q = SHIPPED_DIR / str(name)
    if (q / "model.zip").exists():
        return q
    raise FileNotFoundError(f"policy {str(name)!r}: no model.zip there and no shipped policy of "
                            f"that name; shipped: {', '.join(shipped_policies()) or 'none'}")


class TrainedPolicy:
    """A saved SB3 policy with its training normalisation (see the module docstring).

    Parameters
    ----------
    path : str or Path
        Policy folder, its ``model.zip``, or a shipped policy's name.
    """

    def __init__(self, path: str | Path):
        from stable_baselines3 import PPO, SAC

        self.path = resolve_policy_path(path)
        meta_file = self.path / "policy.yaml"
        if not meta_file.exists():
            raise FileNotFoundError(f"{meta_file} is missing (written by shipsim train)")
        self.meta: dict[str, Any] = yaml.safe_load(meta_file.read_text())
        algo = {"ppo": PPO, "sac": SAC}.get(self.meta.get("algorithm"))
        if algo is None:
            raise ValueError(f"{meta_file}: algorithm = {self.meta.get('algorithm')!r}; "
                             "allowed: ppo, sac")
        self.model = algo.load(self.path / "model.zip", device="cpu")
        vn = self.path / "vecnormalize.pkl"
        self._norm = None
        if vn.exists():
            with open(vn, "rb") as f:
                self._norm = pickle.load(f)
        self.name = str(self.meta.get("name", self.path.name))

    @property
    def env_config(self):
        """The :class:`ship_env.EnvConfig` the policy was trained on."""
        from physics.config.base import from_mapping
        from ship_env.config import EnvConfig

        return from_mapping(EnvConfig, self.meta["env"], file=self.path / "policy.yaml",
                            key="env")

    def normalize(self, observation: np.ndarray) -> np.ndarray:
        """Observations as the network saw them in training (frozen running statistics)."""
        obs = np.asarray(observation, np.float64)
        if self._norm is None or not self._norm.norm_obs:
            return obs.astype(np.float32)
        rms = self._norm.obs_rms
        z = (obs - rms.mean) / np.sqrt(rms.var + self._norm.epsilon)
        return np.clip(z, -self._norm.clip_obs, self._norm.clip_obs).astype(np.float32)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(action, state) for one observation (n_obs,) or a batch (n_env, n_obs)."""
        obs = np.asarray(observation)
        expected = self.model.observation_space.shape
        if obs.shape[-1:] != expected:
            raise ValueError(f"observation has shape {obs.shape}; policy {self.name!r} expects "
                             f"(..., {expected[0]}) (its env: {self.path / 'policy.yaml'})")
        action, _ = self.model.predict(self.normalize(obs), deterministic=deterministic)
        return action, state
