"""Policies for the ship environments: baselines, Stable-Baselines3 training and evaluation.

- :mod:`agents.baselines`: :class:`PIGovernorPolicy` (the seed's plant) and
  :class:`PeakShavingPolicy` (high-pass peak shaving with SOC regulation);
- :mod:`agents.train`: ``shipsim train`` (PPO/SAC on the native vector env);
- :mod:`agents.policy`: :class:`TrainedPolicy`, a saved or shipped policy with ``predict``;
- :mod:`agents.evaluate`: ``shipsim evaluate``, the comparison on held-out seas.

``TrainedPolicy`` is imported lazily (it needs stable-baselines3, the ``rl`` extra).
"""

from __future__ import annotations

from agents.baselines import PeakShavingPolicy, PIGovernorPolicy

__all__ = ["PIGovernorPolicy", "PeakShavingPolicy", "TrainedPolicy"]


def __getattr__(name: str):
    if name == "TrainedPolicy":
        from agents.policy import TrainedPolicy

        return TrainedPolicy
    raise AttributeError(f"module 'agents' has no attribute {name!r}")
