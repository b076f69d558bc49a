"""Typed, validated training configurations (``configs/train/*.yaml``).

A :class:`TrainConfig` names the algorithm and its hyper-parameters, the environment (an
:class:`ship_env.EnvConfig` section: scenario, action mode, fidelity, reward, observations,
sea-state range), the number of ships stepped together, the normalisation, the evaluation on
separate seeds and the checkpoints. Every field is declared with
:func:`physics.config.base.param`, so a bad value raises a :class:`physics.config.ConfigError`
naming the file, the key, the value and the allowed range.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from physics.config.base import param
from physics.limits import SEED_LIMIT
from ship_env.config import EnvConfig

__all__ = ["ALGORITHMS", "PPOConfig", "SACConfig", "EvalConfig", "TrainConfig"]

ALGORITHMS = ("ppo", "sac")
"""Stable-Baselines3 algorithms ``shipsim train`` runs."""


@dataclass(frozen=True)
class PPOConfig:
    """Hyper-parameters of :class:`stable_baselines3.PPO` (SB3's names and meanings)."""

    learning_rate: float = param(3e-4, unit="-", gt=0.0, le=1.0, doc="Adam step size")
    learning_rate_final: float | None = param(
        None, unit="-", gt=0.0, le=1.0,
        doc="Adam step size at the end of training, reached linearly from learning_rate "
            "(null: constant learning_rate)")
    n_steps: int = param(256, unit="-", ge=2, le=100_000,
                         doc="rollout length per env before each update")
    batch_size: int = param(256, unit="-", ge=2, le=1_000_000, doc="minibatch size")
    n_epochs: int = param(10, unit="-", ge=1, le=100, doc="passes over each rollout")
    gamma: float = param(0.9, unit="-", gt=0.0, le=1.0, doc="discount factor")
    gae_lambda: float = param(0.9, unit="-", ge=0.0, le=1.0, doc="GAE lambda")
    clip_range: float = param(0.2, unit="-", gt=0.0, le=1.0, doc="policy clip range")
    ent_coef: float = param(0.0, unit="-", ge=0.0, le=1.0, doc="entropy bonus")
    vf_coef: float = param(0.5, unit="-", ge=0.0, le=10.0, doc="value-loss weight")
    max_grad_norm: float = param(0.5, unit="-", gt=0.0, le=100.0, doc="gradient clipping")
    log_std_init: float = param(-1.0, unit="-", ge=-5.0, le=2.0,
                                doc="initial log standard deviation of the Gaussian actions")
    net_arch: tuple[int, ...] = param((64, 64), unit="-", ge=1, le=4096,
                                      doc="hidden layer widths of policy and value networks")


@dataclass(frozen=True)
class SACConfig:
    """Hyper-parameters of :class:`stable_baselines3.SAC` (SB3's names and meanings)."""

    learning_rate: float = param(3e-4, unit="-", gt=0.0, le=1.0, doc="Adam step size")
    learning_rate_final: float | None = param(
        None, unit="-", gt=0.0, le=1.0,
        doc="Adam step size at the end of training, reached linearly from learning_rate "
            "(null: constant learning_rate)")
    buffer_size: int = param(200_000, unit="-", ge=100, le=10_000_000, doc="replay size")
    learning_starts: int = param(2_000, unit="-", ge=0, le=1_000_000,
                                 doc="env steps before the first update")
    batch_size: int = param(256, unit="-", ge=2, le=100_000, doc="minibatch size")
    tau: float = param(0.005, unit="-", gt=0.0, le=1.0, doc="target-network update rate")
    gamma: float = param(0.9, unit="-", gt=0.0, le=1.0, doc="discount factor")
    train_freq: int = param(1, unit="-", ge=1, le=10_000, doc="vector steps between updates")
    gradient_steps: int = param(1, unit="-", ge=-1, le=10_000,
                                doc="gradient steps per update (-1: as many as env steps)")
    ent_coef: float | None = param(None, unit="-", gt=0.0, le=10.0,
                                   doc="entropy coefficient (null: learnt, SB3's 'auto')")
    log_std_init: float = param(-3.0, unit="-", ge=-10.0, le=2.0,
                                doc="initial log standard deviation of the actions")
    net_arch: tuple[int, ...] = param((64, 64), unit="-", ge=1, le=4096,
                                      doc="hidden layer widths of actor and critics")


@dataclass(frozen=True)
class EvalConfig:
    """Evaluation during training (SB3's ``EvalCallback``) on separate, fixed seeds."""

    freq: int = param(20_000, unit="env steps", ge=1, le=100_000_000,
                      doc="env steps (all ships) between evaluations")
    n_episodes: int = param(4, unit="-", ge=1, le=256,
                            doc="episodes per evaluation, one ship each, run together")
    seed: int = param(900_000, unit="-", ge=0,
                      doc="reset seed of the first evaluation ship (ship i: seed + i; the same "
                          "seas at every evaluation)")


@dataclass(frozen=True)
class ResidualConfig:
    """A residual policy: the network corrects a rule-based base controller (agents.residual)."""

    base: str = param("peak_shaving", choices=("peak_shaving",),
                      doc="the base controller (the tuned peak shaving)")
    scale: float = param(0.5, unit="-", gt=0.0, le=2.0,
                         doc="action change of a residual action of 1 (the most, with "
                             "relative_authority)")
    relative_authority: float | None = param(
        None, unit="-", gt=0.0, le=100.0,
        doc="null: the residual's authority is scale everywhere; k: it is min(scale, k x the "
            "base action's recent rms), so that the correction is no larger than the base's "
            "own action where the seas are calm")
    authority_time_constant: float = param(
        60.0, unit="s", gt=0.0, le=3600.0,
        doc="time constant of the base action's moving mean square (relative_authority)")


_RUN_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
"""A run name: one folder name inside ``--out``."""


@dataclass(frozen=True)
class TrainConfig:
    """One training run (see the module docstring)."""

    name: str = param(doc="label of the run (output folder name)")
    algorithm: str = param("ppo", choices=ALGORITHMS, doc="SB3 algorithm")
    env_id: str = param("ShipPropulsion-v0",
                        doc="registered environment id, recorded with the policy; a "
                            "scenario-named id (e.g. ShipPropulsionParamRoll-v0) must match "
                            "env.scenario, ShipPropulsion-v0 takes any env.scenario")
    env: EnvConfig = param(EnvConfig(), doc="environment settings (ship_env.EnvConfig)")
    episode_steps: int = param(600, unit="-", ge=2, le=10_000_000,
                               doc="control intervals per training episode (time limit)")
    n_envs: int = param(8, unit="-", ge=1, le=1024,
                        doc="ships of the native vector env stepped together")
    extra_scenarios: tuple[str, ...] = param(
        (), doc="further scenarios trained on beside env.scenario: the ships are split evenly "
                "over env.scenario and these (each in its own native vector env, at its own "
                "sea state and speed setting; env.hs_range applies to env.scenario only)")
    parallel: bool = param(False, doc="step the ships in numba threads (prange)")
    residual: ResidualConfig | None = param(
        None, doc="train a residual on the tuned peak shaving (null: the network acts alone)")
    total_timesteps: int = param(200_000, unit="env steps", ge=1, le=1_000_000_000,
                                 doc="env steps of the whole run (all ships)")
    seed: int = param(0, unit="-", ge=0, lt=SEED_LIMIT,
                      doc="seed of the networks, the sampling and the training seas (ship i "
                          "resets with seed + i); below 2**32 (NumPy's legacy seeding in SB3)")
    torch_threads: int = param(1, unit="-", ge=1, le=256,
                               doc="torch CPU threads (1 keeps a run reproducible)")
    normalize_observations: bool = param(True, doc="VecNormalize the observations")
    normalize_reward: bool = param(True, doc="VecNormalize the rewards (training only)")
    clip_observations: float = param(10.0, unit="-", gt=0.0, le=1e3,
                                     doc="clip of the normalised observations")
    ppo: PPOConfig = param(PPOConfig(), doc="PPO hyper-parameters (used when algorithm: ppo)")
    sac: SACConfig = param(SACConfig(), doc="SAC hyper-parameters (used when algorithm: sac)")
    eval: EvalConfig = param(EvalConfig(), doc="evaluation during training")
    checkpoint_freq: int = param(50_000, unit="env steps", ge=1, le=1_000_000_000,
                                 doc="env steps (all ships) between checkpoints")
    init_policy: str | None = param(
        None, doc="fine-tuning: a trained policy folder (agents.policy_format: manifest.json, "
                  "policy.yaml, weights.pt, normalization.npz; a path, relative to the "
                  "working directory) whose weights and "
                  "normalisation statistics the run starts from instead of fresh networks; "
                  "its algorithm, network, observations and the env settings that define "
                  "its actions and observations (action_mode, control_interval, "
                  "machine_action and the action scales, wave_preview, obs_clip) must match "
                  "this config; the "
                  "hyper-parameters, learning-rate schedule, seed and total_timesteps are "
                  "this config's (None: train from scratch)")

    @property
    def gamma(self) -> float:
        """Discount factor of the chosen algorithm."""
        return self.ppo.gamma if self.algorithm == "ppo" else self.sac.gamma

    def _validate(self) -> None:
        from ship_env import ENV_IDS

        if not _RUN_NAME.fullmatch(self.name) or ".." in self.name:
            raise ValueError(f"name = {self.name[:80]!r}: a run name is a folder name of "
                             "letters, digits, '.', '_' and '-' (at most 100, no path "
                             "separators, no '..'), so that the run stays inside --out")
        if self.env_id not in ENV_IDS:
            raise ValueError(f"env_id = {self.env_id!r} is not a registered id; allowed: "
                             + ", ".join(ENV_IDS))
        if self.env_id != "ShipPropulsion-v0" and ENV_IDS[self.env_id] != self.env.scenario:
            raise ValueError(f"env_id = {self.env_id!r} is the scenario "
                             f"{ENV_IDS[self.env_id]!r}, but env.scenario = "
                             f"{self.env.scenario!r}; set env.scenario to match, or use "
                             "env_id ShipPropulsion-v0 with any env.scenario")
        if self.residual is not None and (self.env.machine_action != "rated"
                                          or self.env.action_mode != "pto_pti"):
            raise ValueError("residual: the base peak shaving commands machine torque: it "
                             "needs env.action_mode 'pto_pti' and env.machine_action 'rated'; "
                             f"got {self.env.action_mode!r}, {self.env.machine_action!r}")
        n_groups = 1 + len(self.extra_scenarios)
        if self.n_envs % n_groups:
            raise ValueError(f"n_envs = {self.n_envs} does not split evenly over the {n_groups} "
                             "scenarios (env.scenario and extra_scenarios)")
        if self.eval.n_episodes % n_groups:
            raise ValueError(f"eval.n_episodes = {self.eval.n_episodes} does not split evenly "
                             f"over the {n_groups} scenarios")
        if self.algorithm == "ppo" and self.ppo.batch_size > self.ppo.n_steps * self.n_envs:
            raise ValueError(f"ppo.batch_size = {self.ppo.batch_size} exceeds the rollout of "
                             f"ppo.n_steps x n_envs = {self.ppo.n_steps * self.n_envs}")
