"""Trained policies as the baselines are used: ``predict(obs)`` on raw env observations.

A saved policy folder is in the format of :mod:`agents.policy_format` (``policy.yaml``,
``weights.pt``, ``normalization.npz``, ``manifest.json``): nothing in it is unpickled or
executed. :class:`TrainedPolicy` verifies it, rebuilds the network, normalises the observations
with the frozen training statistics and calls the network deterministically.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from agents.policy_format import MANIFEST, build_sb3_policy, is_policy_dir, read_policy

__all__ = ["TrainedPolicy", "SHIPPED_DIR", "shipped_policies", "resolve_policy_path"]

SHIPPED_DIR = Path(__file__).with_name("policies")
"""Folder of the shipped (committed) policies."""


def shipped_policies() -> list[str]:
    """Names of the shipped policies (folders of :data:`SHIPPED_DIR` with a manifest)."""
    if not SHIPPED_DIR.is_dir():
        return []
    return sorted(p.name for p in SHIPPED_DIR.iterdir() if (p / MANIFEST).is_file())


def resolve_policy_path(name: str | Path) -> Path:
    """A policy folder from a path (folder or a file in it) or a shipped policy's name.

    Raises
    ------
    FileNotFoundError
        Naming the shipped policies when nothing matches.
    """
    p = Path(name)
    if p.is_file():
        p = p.parent
    if is_policy_dir(p):
        return p
    q = SHIPPED_DIR / str(name)
    if is_policy_dir(q):
        return q
    raise FileNotFoundError(f"policy {str(name)!r}: no policy folder there (manifest.json) and "
                            f"no shipped policy of that name; shipped: "
                            f"{', '.join(shipped_policies()) or 'none'}")


class TrainedPolicy:
    """A saved SB3 policy with its training normalisation (see the module docstring).

    Parameters
    ----------
    path : str or Path
        Policy folder, a file in it, or a shipped policy's name.

    Raises
    ------
    agents.policy_format.PolicyFormatError
        For a missing or altered file or the old pickle-based format (naming the file).
    """

    def __init__(self, path: str | Path):
        self.path = resolve_policy_path(path)
        saved = read_policy(self.path)
        self.meta: dict[str, Any] = saved.meta
        self.normalization = saved.normalization
        self.policy = build_sb3_policy(saved)
        self.name = str(self.meta.get("name", self.path.name))
        n = self.policy.observation_space.shape[0]
        if self.normalization.obs_mean.shape != (n,):
            raise ValueError(f"{self.path}: normalisation statistics for "
                             f"{self.normalization.obs_mean.shape[0]} observations; the "
                             f"network takes {n}")

    @property
    def env_config(self):
        """The :class:`ship_env.EnvConfig` the policy was trained on."""
        from physics.config.base import from_mapping
        from ship_env.config import EnvConfig

        return from_mapping(EnvConfig, self.meta["env"], file=self.path / "policy.yaml",
                            key="env")

    def normalize(self, observation: np.ndarray) -> np.ndarray:
        """Observations as the network saw them in training (frozen running statistics)."""
        return self.normalization.normalize(observation)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """(action, state) for one observation (n_obs,) or a batch (n_env, n_obs)."""
        obs = np.asarray(observation)
        expected = self.policy.observation_space.shape
        if obs.shape[-1:] != expected:
            raise ValueError(f"observation has shape {obs.shape}; policy {self.name!r} expects "
                             f"(..., {expected[0]}) (its env: {self.path / 'policy.yaml'})")
        action, _ = self.policy.predict(self.normalize(obs), deterministic=deterministic)
        return action, state
