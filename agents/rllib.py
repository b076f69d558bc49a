"""Training PPO with RLlib on a Ray cluster (``shipsim train <config> --backend rllib``).

The path for when Stable-Baselines3 on one machine (:mod:`agents.train`) is too slow: the
same :class:`agents.config.TrainConfig` trains PPO with RLlib's new API stack (RLModule,
Learner, ConnectorV2), its env runners stepping the native vector env, and the trained policy
is exported into the project's safe policy format (:mod:`agents.policy_format`), so that
:class:`agents.policy.TrainedPolicy` and ``shipsim evaluate`` load it like an SB3 policy, with
no Ray installed.

Environment
-----------
Every env runner builds one :class:`RLlibShipVectorEnv` (``gymnasium.make_vec`` with
``VectorizeMode.VECTOR_ENTRY_POINT``: RLlib registers :func:`make_rllib_env` as the vector
entry point and passes ``num_envs``): the native :class:`ship_env.ShipPropulsionVectorEnv`
of each scenario (``env.scenario`` and ``extra_scenarios``, the ships split evenly as in SB3
training, NEXT_STEP autoreset, which RLlib's ``SingleAgentEnvRunner`` expects), with the
residual on the tuned peak shaving when the config has one (``residual``, as
:class:`agents.residual.ResidualVecEnv`), float32 observations, no info entries, and the
reward scaled as SB3's ``VecNormalize`` does (``normalize_reward``; per env runner, training
only). The ships of env runner ``r`` (1, 2, ...; 0 is the driver's, with no remote runners)
reset with ``seed + (r - 1) x num_envs + i`` (RLlib seeds runner r with ``seed + r``; the env
turns that back into a ship index, so that no two ships of the run share a sea).

Hyper-parameters (SB3 name -> RLlib ``PPOConfig``)
--------------------------------------------------
==========================  ===========================================================
``ppo.learning_rate``       ``lr``; with ``learning_rate_final`` the schedule
                            ``[[0, lr], [total_timesteps, lr_final]]`` (linear in the env
                            steps sampled, as SB3's linear schedule over the run)
``ppo.n_steps``             ``rollout_fragment_length`` (steps per ship and update)
``n_envs``                  ``num_env_runners x num_envs_per_env_runner`` (the ships);
                            ``train_batch_size_per_learner = n_steps x n_envs``
``ppo.batch_size``          ``minibatch_size``
``ppo.n_epochs``            ``num_epochs`` (``shuffle_batch_per_epoch`` True, as SB3)
``ppo.gamma``               ``gamma``
``ppo.gae_lambda``          ``lambda_``
``ppo.clip_range``          ``clip_param``
``ppo.ent_coef``            ``entropy_coeff``
``ppo.vf_coef``             ``vf_loss_coeff``
``ppo.max_grad_norm``       ``grad_clip`` with ``grad_clip_by="global_norm"``
``ppo.net_arch``            ``fcnet_hiddens`` of separate actor and critic encoders
                            (``vf_share_layers`` False), linear heads
                            (``head_fcnet_hiddens`` []): SB3's MlpPolicy layout
(activation)                ``fcnet_activation="tanh"`` (SB3's default, recorded as Tanh)
``ppo.log_std_init``        ``free_log_std`` True, the log-std parameter set to it
``seed``                    ``debugging(seed=...)`` and the reset seeds above
``normalize_observations``  RLlib's ``MeanStdFilter`` env-to-module connector,
``clip_observations``       ``clip_by_value``; its statistics are merged over the env runners
                            after every iteration and exported exactly (below)
``normalize_reward``        reward scaling in :class:`RLlibShipVectorEnv` (SB3's
                            VecNormalize formula, clip 10)
``torch_threads``           ``torch.set_num_threads`` of the driver (the learner)
``eval``                    the exported policy run deterministically on ``eval.n_episodes``
                            ships reset with ``eval.seed`` every ``eval.freq`` env steps
                            (as SB3's EvalCallback: mean raw episode return; best kept)
==========================  ===========================================================

RLlib's value-loss clip is switched off (``vf_clip_param`` inf) and its KL penalty too
(``use_kl_loss`` False, ``kl_coeff`` 0): SB3's PPO has neither. The weights start as SB3's do
(orthogonal, gain sqrt 2 in the hidden layers, 0.01 in the action head, 1 in the value head,
zero biases; drawn from a torch generator seeded with ``seed``), so that a residual policy
starts at its base controller as in SB3. Not mapped (differences that remain):

- advantages are standardised over the whole train batch (RLlib), not per minibatch (SB3);
- Adam's epsilon is torch's 1e-8 (SB3's PPO uses 1e-5);
- the learning-rate schedule is stepped by RLlib at its own update counter (env steps
  sampled), SB3's at the start of each rollout;
- the observation statistics are updated in the env-to-module connector of each runner and
  merged after each iteration (SB3: one running estimate), and RLlib's std is the unbiased
  sample std; the exported statistics are those the policy saw last;
- ``init_policy``, ``--resume`` and SAC are not supported (SB3 path only); checkpoints are
  policy folders without optimizer state (not resumable).

Determinism: with no remote runners (``num_env_runners=0``: sampling and learning in this
process) a seed gives the same weights, also in another process (measured). With remote
runners the sampling is synchronous and seeded, but the result also depends on the driver's
Python hash seed (an ordering inside RLlib; measured: two outcomes over four runs, the same
weights for two runs with ``PYTHONHASHSEED=0``), so set ``PYTHONHASHSEED`` for a repeatable
run; on a cluster the machines' floating point and Ray's placement may differ as well.

The run folder holds (as :func:`agents.train.train`'s, without TensorBoard logs)::

    <out>/<name>/train.yaml      the configuration used
    <out>/<name>/final/          the last policy (agents.policy_format), policy.yaml with
                                 ``backend: rllib``
    <out>/<name>/best/           the best policy of the evaluations
    <out>/<name>/checkpoints/step_<steps>/  policy folders every checkpoint_freq env steps
    <out>/<name>/eval/evaluations.npz       timesteps, results (n_evals, n_episodes), ep_lengths
    <out>/<name>/summary.json    steps, wall time, steps/s, reward history, versions
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.config import TrainConfig
from agents.policy_format import Normalization, SavedPolicy, build_sb3_policy, write_policy
from physics.atomic import atomic_write_bytes, atomic_write_text
from physics.config.base import from_mapping, to_mapping

__all__ = ["train_rllib", "build_algorithm", "train_loop", "ppo_config", "RaySession",
           "RLlibShipVectorEnv", "make_rllib_env", "require_ray", "evaluate_saved",
           "sb3_weights", "export_normalization", "export_policy", "CLUSTER_HINT"]

CLUSTER_HINT = 'pip install -e ".[cluster]"'
"""What installs Ray with RLlib for this project."""

BACKEND = "rllib"
"""``policy.yaml``'s ``backend`` entry of an RLlib-trained policy."""

MODULE_ID = "default_policy"

ENV_NAME = "shipsim-native-vector"
"""The env name registered with Ray Tune's registry (creator :func:`make_rllib_env`)."""


def require_ray():
    """Import and return ``ray``; an ImportError naming the install command if missing."""
    try:
        import ray
        import ray.rllib  # noqa: F401
    except ImportError as exc:
        raise ImportError(f"the RLlib backend needs Ray with RLlib: {CLUSTER_HINT} (or pip "
                          f"install 'ray[rllib]'); {exc}") from exc
    return ray


# ---------------------------------------------------------------------------------------------
# the env the env runners step


def _running_mean_std():
    from stable_baselines3.common.running_mean_std import RunningMeanStd

    return RunningMeanStd


def _vector_env_base():
    from gymnasium.vector import VectorEnv

    return VectorEnv


class RLlibShipVectorEnv(_vector_env_base()):
    """The native vector env(s) of a training config as RLlib's env runners step them.

    Parameters
    ----------
    num_envs : int
        Ships in all (split evenly over ``env.scenario`` and ``extra_scenarios``).
    train_config : mapping
        A :class:`agents.config.TrainConfig` as plain data (``to_mapping``).
    normalize_reward : bool, optional
        Scale the rewards as SB3's ``VecNormalize`` (default: the config's
        ``normalize_reward``); False for evaluation.
    rllib_seed_base : int, optional
        The run's seed when RLlib seeds :meth:`reset` with ``seed + worker_index`` (see the
        module docstring); None: ``reset(seed=s)`` seeds ship i with ``s + i``.

    Observations are float32 (the native env's float64, at most ``env.obs_clip`` in size);
    actions are the network's, in [-1, 1] (with a residual: its correction of the base).
    """

    metadata = {"render_modes": [], "autoreset_mode": None}

    def __init__(self, num_envs: int, *, train_config: dict[str, Any],
                 normalize_reward: bool | None = None, rllib_seed_base: int | None = None):
        from gymnasium import spaces
        from gymnasium.vector import AutoresetMode
        from gymnasium.vector.utils import batch_space

        from agents.train import env_kwargs
        from ship_env.vector import ShipPropulsionVectorEnv

        cfg = train_config if isinstance(train_config, TrainConfig) else \
            from_mapping(TrainConfig, dict(train_config))
        self.train_config = cfg
        scenarios = (cfg.env.scenario, *cfg.extra_scenarios)
        if num_envs < 1 or num_envs % len(scenarios):
            raise ValueError(f"num_envs = {num_envs} does not split evenly over the "
                             f"{len(scenarios)} scenarios (env.scenario and extra_scenarios)")
        self.num_envs = int(num_envs)
        self.per = per = self.num_envs // len(scenarios)
        self.groups = []
        self.bases = []
        for g, scenario in enumerate(scenarios):
            kw = env_kwargs(cfg.env)
            kw["scenario"] = scenario
            if g > 0:
                kw["hs_range"] = None
            venv = ShipPropulsionVectorEnv(per, max_episode_steps=cfg.episode_steps,
                                           autoreset_mode=AutoresetMode.NEXT_STEP,
                                           parallel=cfg.parallel, **kw)
            venv.info_keys = ()        # training reads no info entries
            self.groups.append(venv)
            if cfg.residual is not None:
                from agents.residual import base_controller

                self.bases.append(base_controller(venv))
        first = self.groups[0]
        self.metadata = {**self.metadata, "autoreset_mode": AutoresetMode.NEXT_STEP}
        self.render_mode = None
        lim = float(cfg.env.obs_clip)
        n_obs = first.single_observation_space.shape[0]
        self.single_observation_space = spaces.Box(-lim, lim, (n_obs,), np.float32)
        self.single_action_space = first.single_action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.scale = None if cfg.residual is None else float(cfg.residual.scale)
        self.authorities = []
        if cfg.residual is not None:
            from agents.residual import Authority

            interval = self.groups[0].plant_facts.control_interval
            self.authorities = [Authority(per, cfg.residual.scale,
                                          cfg.residual.relative_authority,
                                          cfg.residual.authority_time_constant, interval)
                                for _ in self.groups]
        self.rllib_seed_base = rllib_seed_base
        self.normalize_reward = cfg.normalize_reward if normalize_reward is None \
            else bool(normalize_reward)
        self.gamma = float(cfg.gamma)
        self.epsilon = 1e-8
        self.clip_reward = 10.0
        self.ret_rms = _running_mean_std()(shape=())
        self._returns = np.zeros(self.num_envs)
        self._raw = None                       # the last raw (float64) observations
        self._start = np.ones(self.num_envs, bool)
        self._pending = np.zeros(self.num_envs, bool)

    @property
    def observation_names(self) -> tuple[str, ...]:
        """Names of the observation entries, in order."""
        return self.groups[0].observation_names

    def _seeds(self, seed):
        if seed is None:
            return [None] * self.num_envs
        if isinstance(seed, int | np.integer):
            s = int(seed)
            if self.rllib_seed_base is not None:
                worker = max(s - self.rllib_seed_base, 1)
                s = self.rllib_seed_base + (worker - 1) * self.num_envs
            return [s + i for i in range(self.num_envs)]
        seeds = list(seed)
        if len(seeds) != self.num_envs:
            raise ValueError(f"seed has {len(seeds)} entries; expected {self.num_envs}")
        return seeds

    def reset(self, *, seed=None, options=None):
        """Reset every ship (see the class docstring for the seeds); ``(obs, {})``."""
        seeds = self._seeds(seed)
        obs = []
        for g, venv in enumerate(self.groups):
            o, _ = venv.reset(seed=seeds[g * self.per:(g + 1) * self.per], options=options)
            obs.append(o)
        self._raw = np.concatenate(obs)
        self._start[:] = True
        self._pending[:] = False
        self._returns[:] = 0.0
        return self._raw.astype(np.float32), {}

    def step(self, actions):
        """Step every ship one control interval (NEXT_STEP autoreset, as the native env)."""
        actions = np.asarray(actions, np.float32)
        resetting = self._pending.copy()         # these ships start anew in this call
        obs, rew, term, trunc = [], [], [], []
        for g, venv in enumerate(self.groups):
            sl = slice(g * self.per, (g + 1) * self.per)
            a = actions[sl]
            if self.scale is not None:
                from agents.residual import _combine

                base, _ = self.bases[g].predict(self._raw[sl], episode_start=self._start[sl],
                                                guard=False)
                auth = self.authorities[g](base, self._start[sl])
                a = _combine(self.bases[g], self._raw[sl], base, a, auth)
            o, r, te, tr, _ = venv.step(a)
            obs.append(o)
            rew.append(r)
            term.append(te)
            trunc.append(tr)
        self._raw = np.concatenate(obs)
        rewards = np.concatenate(rew).astype(np.float64)
        terminated = np.concatenate(term)
        truncated = np.concatenate(trunc)
        self._start = resetting
        self._pending = terminated | truncated
        if self.normalize_reward:
            rewards = self._scaled(rewards, ~resetting)
        return self._raw.astype(np.float32), rewards, terminated, truncated, {}

    def _scaled(self, rewards: np.ndarray, stepped: np.ndarray) -> np.ndarray:
        """SB3 VecNormalize's reward scaling: by the std of the discounted return."""
        self._returns = np.where(stepped, self._returns * self.gamma + rewards, 0.0)
        if stepped.any():
            self.ret_rms.update(self._returns[stepped])
        out = np.clip(rewards / np.sqrt(self.ret_rms.var + self.epsilon), -self.clip_reward,
                      self.clip_reward)
        self._returns[self._pending] = 0.0
        return np.where(stepped, out, 0.0)

    def reward_statistics(self) -> tuple[float, float, float]:
        """(mean, var, count) of the running discounted-return estimate."""
        return (float(self.ret_rms.mean), float(self.ret_rms.var), float(self.ret_rms.count))

    def close(self, **kwargs):
        """Close the native envs."""
        for venv in self.groups:
            venv.close()


def make_rllib_env(ctx) -> RLlibShipVectorEnv:
    """RLlib's env creator: ``ctx`` holds ``num_envs`` and ``train_config`` (plain data)."""
    data = dict(ctx)
    cfg = data["train_config"]
    return RLlibShipVectorEnv(int(data.get("num_envs", 1)), train_config=cfg,
                              rllib_seed_base=int(cfg.get("seed", 0)))


# ---------------------------------------------------------------------------------------------
# export into the safe policy format

_SB3_LAYERS = (("mlp_extractor.policy_net", "encoder.actor_encoder.net.mlp"),
               ("mlp_extractor.value_net", "encoder.critic_encoder.net.mlp"))


def sb3_weights(rl_state: dict[str, Any], n_hidden: int) -> dict[str, Any]:
    """SB3 ``ActorCriticPolicy`` state dict of an RLlib default PPO torch module's weights.

    ``rl_state``: the RLModule's ``state_dict()`` (tensors or arrays) with separate actor and
    critic encoders of ``n_hidden`` layers, linear heads and a free log-std. The Linear layers
    sit at the same Sequential indices (0, 2, ...: Linear, activation, ...) in both.
    """
    import torch

    def t(key):
        v = rl_state[key]
        return (v.detach().cpu() if isinstance(v, torch.Tensor)
                else torch.as_tensor(np.asarray(v))).clone().float()

    out: dict[str, Any] = {}
    for sb3, rl in _SB3_LAYERS:
        for k in range(n_hidden):
            for p in ("weight", "bias"):
                out[f"{sb3}.{2 * k}.{p}"] = t(f"{rl}.{2 * k}.{p}")
    for p in ("weight", "bias"):
        out[f"action_net.{p}"] = t(f"pi.net.mlp.0.{p}")
        out[f"value_net.{p}"] = t(f"vf.net.mlp.0.{p}")
    out["log_std"] = t("pi.log_std")
    return out


def export_normalization(filter_state: dict[str, Any] | None, cfg: TrainConfig,
                         reward_stats: tuple[float, float, float] | None = None
                         ) -> Normalization:
    """The :class:`Normalization` that reproduces a MeanStdFilter exactly.

    RLlib normalises ``(x - mean) / (std + 1e-8)`` (``std`` float32, clipped at
    ``clip_by_value``); the format computes ``(x - obs_mean) / sqrt(obs_var + epsilon)``, so
    ``obs_var = (std + 1e-8)**2`` (float32 sum, squared in float64: exact) and ``epsilon = 0``
    give the same numbers. ``filter_state``: the connector's ``get_state()`` (None: no
    observation normalisation).
    """
    ret = reward_stats or (0.0, 1.0, 0.0)
    common = {"ret_mean": ret[0], "ret_var": ret[1], "ret_count": ret[2],
              "clip_reward": 10.0, "norm_reward": bool(cfg.normalize_reward),
              "gamma": float(cfg.gamma)}
    if filter_state is None:
        return Normalization(obs_mean=np.zeros(0), obs_var=np.ones(0), obs_count=0.0,
                             epsilon=1e-8, clip_obs=float(cfg.clip_observations),
                             norm_obs=False, **common)
    from ray.rllib.utils.filter import RunningStat
    from ray.rllib.utils.numpy import SMALL_NUMBER

    (agent_state,) = filter_state.values()
    (rs_state,) = agent_state["running_stats"]
    rs = RunningStat.from_state(rs_state)
    mean = np.asarray(rs.mean, np.float64)
    denom = np.asarray(rs.std + SMALL_NUMBER)       # as MeanStdFilter computes it
    clip = agent_state["clip_by_value"]
    return Normalization(obs_mean=mean.copy(), obs_var=denom.astype(np.float64) ** 2,
                         obs_count=float(rs.n), epsilon=0.0,
                         clip_obs=math.inf if not clip else float(clip),
                         norm_obs=bool(agent_state["de_mean_to_zero"]), **common)


def _policy_meta(cfg: TrainConfig, n_obs: int, action_space) -> dict[str, Any]:
    import ray

    from agents.train import _policy_meta as sb3_meta

    meta = sb3_meta(cfg)
    meta["backend"] = BACKEND
    meta["rllib"] = {"ray": ray.__version__, "module": "DefaultPPOTorchRLModule"}
    meta["network"] = {"policy": "MlpPolicy", "net_arch": list(cfg.ppo.net_arch),
                       "log_std_init": float(cfg.ppo.log_std_init), "activation": "Tanh",
                       "n_observations": int(n_obs),
                       "action_low": [float(x) for x in action_space.low],
                       "action_high": [float(x) for x in action_space.high]}
    return meta


def export_policy(cfg: TrainConfig, rl_state: dict[str, Any], filter_state, n_obs: int,
                  action_space, folder: str | Path | None = None,
                  reward_stats=None) -> SavedPolicy:
    """The RLModule's weights and the filter's statistics as a policy (format v2).

    The result is checked by rebuilding the SB3 network from it (strict state-dict load);
    with ``folder`` it is also written there (:func:`agents.policy_format.write_policy`).
    Returns the :class:`SavedPolicy` (its ``folder`` is ``folder`` or ``.``).
    """
    meta = _policy_meta(cfg, n_obs, action_space)
    weights = {"policy": sb3_weights(rl_state, len(cfg.ppo.net_arch))}
    norm = export_normalization(filter_state, cfg, reward_stats)
    if not norm.norm_obs:
        norm = dataclasses.replace(norm, obs_mean=np.zeros(n_obs), obs_var=np.ones(n_obs))
    saved = SavedPolicy(Path(folder) if folder is not None else Path("."), meta, weights, norm)
    build_sb3_policy(saved)              # raises PolicyFormatError if the mapping is wrong
    if folder is not None:
        write_policy(folder, meta, weights, norm)
    return saved


# ---------------------------------------------------------------------------------------------
# training


def _sb3_init(module, log_std_init: float, seed: int) -> None:
    """SB3's initial weights on an RLlib PPO module (see the module docstring)."""
    import torch
    from torch import nn

    gen = torch.Generator().manual_seed(int(seed))

    def ortho(layer: nn.Linear, gain: float) -> None:
        w = torch.empty_like(layer.weight)
        # torch.nn.init.orthogonal_ with a generator (torch >= 2.1)
        nn.init.orthogonal_(w, gain=gain, generator=gen)
        with torch.no_grad():
            layer.weight.copy_(w)
            layer.bias.zero_()

    enc = module.encoder
    for net in (enc.actor_encoder.net.mlp, enc.critic_encoder.net.mlp):
        for layer in net:
            if isinstance(layer, nn.Linear):
                ortho(layer, math.sqrt(2.0))
    ortho(module.pi.net.mlp[0], 0.01)
    ortho(module.vf.net.mlp[0], 1.0)
    with torch.no_grad():
        module.pi.log_std.fill_(float(log_std_init))


def _layout(cfg: TrainConfig, num_env_runners: int | None, cpus: int) -> tuple[int, int]:
    """(env runners, ships per runner) for ``cfg.n_envs`` ships.

    ``num_env_runners`` None: the most runners, at most ``cpus - 1`` (one CPU for the learner)
    and at least 1, that divide the ships evenly, each runner with every scenario.
    """
    groups = 1 + len(cfg.extra_scenarios)
    if num_env_runners is None:
        num_env_runners = 1
        for r in range(max(1, cpus - 1), 0, -1):
            if cfg.n_envs % (r * groups) == 0:
                num_env_runners = r
                break
    if num_env_runners < 0:
        raise ValueError(f"num_env_runners = {num_env_runners}; allowed: >= 0")
    per = cfg.n_envs // max(num_env_runners, 1)
    if per * max(num_env_runners, 1) != cfg.n_envs or per % groups:
        raise ValueError(f"n_envs = {cfg.n_envs} ships do not split evenly over "
                         f"{num_env_runners} env runners x {groups} scenarios")
    return num_env_runners, per


def ppo_config(cfg: TrainConfig, num_env_runners: int, envs_per_runner: int):
    """The RLlib ``PPOConfig`` of ``cfg`` (the mapping of the module docstring)."""
    import gymnasium
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.connectors.env_to_module import MeanStdFilter
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig

    if cfg.algorithm != "ppo":
        raise ValueError(f"algorithm = {cfg.algorithm!r}: the RLlib backend trains PPO only "
                         "(train SAC with --backend sb3)")
    h = cfg.ppo
    lr = h.learning_rate if h.learning_rate_final is None else \
        [[0, h.learning_rate], [int(cfg.total_timesteps), h.learning_rate_final]]
    clip = float(cfg.clip_observations)
    connector = (lambda env=None, spaces=None, device=None: MeanStdFilter(clip_by_value=clip)) \
        if cfg.normalize_observations else None
    config = (
        PPOConfig()
        .framework("torch")
        .environment(env=ENV_NAME, env_config={"train_config": to_mapping(cfg)},
                     disable_env_checking=True)
        .env_runners(num_env_runners=num_env_runners, num_envs_per_env_runner=envs_per_runner,
                     rollout_fragment_length=h.n_steps, num_cpus_per_env_runner=1,
                     gym_env_vectorize_mode=gymnasium.VectorizeMode.VECTOR_ENTRY_POINT,
                     env_to_module_connector=connector, create_env_on_local_worker=False)
        .learners(num_learners=0, num_gpus_per_learner=0)
        .training(lr=lr, gamma=h.gamma, lambda_=h.gae_lambda, clip_param=h.clip_range,
                  entropy_coeff=h.ent_coef, vf_loss_coeff=h.vf_coef, grad_clip=h.max_grad_norm,
                  grad_clip_by="global_norm", num_epochs=h.n_epochs,
                  minibatch_size=h.batch_size,
                  train_batch_size_per_learner=h.n_steps * cfg.n_envs,
                  shuffle_batch_per_epoch=True, use_kl_loss=False, kl_coeff=0.0,
                  vf_clip_param=float("inf"), use_gae=True, use_critic=True)
        .rl_module(model_config=DefaultModelConfig(
            fcnet_hiddens=list(h.net_arch), fcnet_activation="tanh", head_fcnet_hiddens=[],
            vf_share_layers=False, free_log_std=True))
        .debugging(seed=int(cfg.seed), log_level="ERROR")
        .reporting(metrics_num_episodes_for_smoothing=max(1, cfg.n_envs))
    )
    return config


class RaySession:
    """``ray.init`` for a run, ``ray.shutdown`` only of an instance it started."""

    def __init__(self, address: str | None):
        self.address = address
        self.started = False

    def __enter__(self):
        ray = require_ray()
        if ray.is_initialized():
            return self
        kw: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                              "configure_logging": True, "logging_level": "error"}
        if self.address is not None:
            ray.init(address=self.address, **kw)
        elif os.environ.get("RAY_ADDRESS"):
            ray.init(**kw)                  # RAY_ADDRESS: connect to that cluster
        else:
            # "local": a new instance of our own, not a cluster `ray start` left running here
            ray.init(address="local", num_cpus=os.cpu_count() or 1, **kw)
        self.started = True
        return self

    def __exit__(self, *exc):
        if self.started:
            import ray

            ray.shutdown()
        return False


def _module_state(algo) -> dict[str, Any]:
    """The learner's RLModule state dict (the weights being trained)."""
    learner = algo.learner_group._learner
    if learner is None:                      # remote learners
        state = algo.learner_group.get_state(components="learner/rl_module")
        return state["learner"]["rl_module"][MODULE_ID]
    return {k: v.detach().cpu().clone()
            for k, v in learner.module[MODULE_ID].state_dict().items()}


def _filter_state(algo) -> dict[str, Any] | None:
    """The merged MeanStdFilter state (the local env runner's, after the last sync)."""
    from ray.rllib.connectors.env_to_module import MeanStdFilter

    def get(runner):
        for piece in runner._env_to_module.connectors:
            if isinstance(piece, MeanStdFilter):
                return piece.get_state()
        return None

    group = algo.env_runner_group
    if group.local_env_runner is not None:
        return get(group.local_env_runner)
    return group.foreach_env_runner(get, local_env_runner=False)[0]   # all hold the merge


def _reward_stats(algo):
    """The running return statistics of the first env runner's env (None if none)."""
    def get(runner):
        env = getattr(runner, "env", None)
        env = getattr(env, "unwrapped", None)
        return env.reward_statistics() if hasattr(env, "reward_statistics") else None

    group = algo.env_runner_group
    if group.num_remote_env_runners() > 0:
        found = group.foreach_env_runner(get, local_env_runner=False)
    else:
        found = [get(group.local_env_runner)]
    return next((s for s in found if s is not None), None)


def evaluate_saved(cfg: TrainConfig, saved: SavedPolicy, n_episodes: int | None = None,
                   seed: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(returns, lengths) of ``saved`` on ``n_episodes`` ships reset with ``seed``.

    One episode per ship (``episode_steps`` control intervals or until it terminates), the
    deterministic action of the exported SB3 network on the normalised observations, raw
    rewards, the residual's base as in training: SB3's EvalCallback's measure. Defaults: the
    config's ``eval.n_episodes`` and ``eval.seed``.
    """
    import torch

    n = cfg.eval.n_episodes if n_episodes is None else int(n_episodes)
    env = RLlibShipVectorEnv(n, train_config=cfg, normalize_reward=False)
    policy = build_sb3_policy(saved)
    norm = saved.normalization
    obs, _ = env.reset(seed=cfg.eval.seed if seed is None else int(seed))
    ret = np.zeros(n)
    length = np.zeros(n, np.int64)
    alive = np.ones(n, bool)
    with torch.no_grad():
        for _ in range(cfg.episode_steps):
            action, _ = policy.predict(norm.normalize(obs), deterministic=True)
            obs, r, term, trunc, _ = env.step(action)
            ret += np.where(alive, r, 0.0)
            length += alive
            alive &= ~(term | trunc)
            if not alive.any():
                break
    env.close()
    return ret, length


def train_rllib(cfg: TrainConfig, out: str | Path = "runs", *, address: str | None = None,
                progress: bool = True, num_env_runners: int | None = None,
                max_iterations: int | None = None) -> Path:
    """Train ``cfg`` with RLlib PPO (see the module docstring); returns the run folder.

    Parameters
    ----------
    cfg : TrainConfig
        The run (``algorithm: ppo``; no ``init_policy``).
    out : path
        Parent folder of the run folder ``<out>/<cfg.name>``.
    address : str, optional
        A Ray cluster's address (``ray.init(address=...)``, e.g. ``"auto"`` on a cluster node
        or ``"ray://head:10001"``); None: ``RAY_ADDRESS`` when set, else a local Ray
        instance with this machine's CPUs, shut down at the end.
    progress : bool
        Show a tqdm bar over the env steps.
    num_env_runners : int, optional
        Remote env runners (0: sample in the driver); None: as many as the CPUs allow that
        split ``n_envs`` evenly (:func:`_layout`).
    max_iterations : int, optional
        Stop after this many training iterations (each ``n_steps x n_envs`` env steps) even
        before ``total_timesteps``.

    Raises
    ------
    ImportError
        Without Ray (naming :data:`CLUSTER_HINT`).
    ValueError
        For SAC, ``init_policy`` or ships that do not split over the runners.
    """
    require_ray()
    import torch

    if cfg.algorithm != "ppo":
        raise ValueError(f"algorithm = {cfg.algorithm!r}: the RLlib backend trains PPO only "
                         "(train SAC with --backend sb3)")
    if cfg.init_policy is not None:
        raise ValueError("init_policy: fine-tuning is not supported by the RLlib backend "
                         "(use --backend sb3)")
    run = Path(out) / cfg.name
    run.mkdir(parents=True, exist_ok=True)
    atomic_write_text(run / "train.yaml", yaml.safe_dump(to_mapping(cfg), sort_keys=False))
    torch.set_num_threads(cfg.torch_threads)
    with RaySession(address):
        algo, _, _ = build_algorithm(cfg, num_env_runners)
        try:
            return train_loop(cfg, algo, run, progress=progress,
                              max_iterations=max_iterations)
        finally:
            algo.stop()


def build_algorithm(cfg: TrainConfig, num_env_runners: int | None = None):
    """``(algo, num_env_runners, num_envs_per_env_runner)``: RLlib's PPO of ``cfg``, built.

    In the Ray instance of the caller (:class:`RaySession`); its weights start as SB3's
    (:func:`_sb3_init`), on the learner and the env runners.
    """
    ray = require_ray()
    from ray.tune.registry import register_env

    register_env(ENV_NAME, make_rllib_env)
    cpus = int(ray.cluster_resources().get("CPU", os.cpu_count() or 1))
    runners, per = _layout(cfg, num_env_runners, cpus)
    algo = ppo_config(cfg, runners, per).build_algo()

    def init(learner):
        _sb3_init(learner.module[MODULE_ID], cfg.ppo.log_std_init, cfg.seed)

    algo.learner_group.foreach_learner(init)
    algo.env_runner_group.sync_weights(from_worker_or_learner_group=algo.learner_group,
                                       inference_only=True)
    return algo, runners, per


def train_loop(cfg: TrainConfig, algo, run: Path, *, progress: bool = True,
               max_iterations: int | None = None) -> Path:
    """Train ``algo`` (:func:`build_algorithm`) up to ``cfg.total_timesteps``; the run folder.

    Evaluates, keeps the best policy, writes checkpoints, ``final/`` and ``summary.json`` in
    ``run`` (see the module docstring); ``algo`` stays alive (the caller stops it).
    """
    from tqdm.auto import tqdm

    group = algo.env_runner_group
    runners = group.num_remote_env_runners()
    per = int(algo.config.num_envs_per_env_runner)
    if runners:
        obs_space, act_space = group.get_spaces()["__env_single__"]
    else:
        env = group.local_env_runner.env.unwrapped
        obs_space, act_space = env.single_observation_space, env.single_action_space
    n_obs = obs_space.shape[0]

    def export(folder=None):
        return export_policy(cfg, _module_state(algo), _filter_state(algo), n_obs, act_space,
                             folder, reward_stats=_reward_stats(algo))

    history: list[dict[str, Any]] = []
    ev_steps: list[int] = []
    ev_results: list[np.ndarray] = []
    ev_lengths: list[np.ndarray] = []
    best = -np.inf
    next_eval, next_ckpt = cfg.eval.freq, cfg.checkpoint_freq
    steps = 0
    bar = tqdm(total=cfg.total_timesteps, unit="step", disable=not progress,
               desc=f"rllib {cfg.name}")
    t0 = time.perf_counter()
    it = 0
    while steps < cfg.total_timesteps and (max_iterations is None or it < max_iterations):
        result = algo.train()
        it += 1
        new = int(_metric(result, "num_env_steps_sampled_lifetime"))
        bar.update(new - steps)
        steps = new
        ret = _metric(result, "episode_return_mean")
        ret = None if ret is None or not np.isfinite(ret) else float(ret)
        history.append({"iteration": it, "timesteps": steps, "episode_return_mean": ret,
                        "wall_time_s": round(time.perf_counter() - t0, 2)})
        bar.set_postfix(ret=None if ret is None else f"{ret:.3g}")
        if steps >= next_eval:
            next_eval += cfg.eval.freq * max(1, (steps - next_eval) // cfg.eval.freq + 1)
            saved = export()
            r, n = evaluate_saved(cfg, saved)
            ev_steps.append(steps)
            ev_results.append(r)
            ev_lengths.append(n)
            _write_evaluations(run, ev_steps, ev_results, ev_lengths)
            if r.mean() > best:
                best = float(r.mean())
                write_policy(run / "best", saved.meta, saved.weights, saved.normalization)
        if steps >= next_ckpt:
            next_ckpt += cfg.checkpoint_freq * max(1, (steps - next_ckpt)
                                                   // cfg.checkpoint_freq + 1)
            export(run / "checkpoints" / f"step_{steps}")
    wall = time.perf_counter() - t0
    bar.close()
    final = export(run / "final")
    if not (run / "best" / "manifest.json").exists():
        write_policy(run / "best", final.meta, final.weights, final.normalization)
    summary = _summary(cfg, steps, wall, runners, per, history, ev_steps, ev_results, best)
    atomic_write_text(run / "summary.json", json.dumps(summary, indent=2) + "\n")
    return run


def _metric(result: dict[str, Any], name: str):
    """A metric of ``algo.train()``'s result: top level, or under ``env_runners``."""
    if name in result:
        return result[name]
    return (result.get("env_runners") or {}).get(name)


def _write_evaluations(run: Path, steps, results, lengths) -> None:
    import io

    buf = io.BytesIO()
    np.savez(buf, timesteps=np.asarray(steps, np.int64), results=np.asarray(results),
             ep_lengths=np.asarray(lengths))
    (run / "eval").mkdir(exist_ok=True)
    atomic_write_bytes(run / "eval" / "evaluations.npz", buf.getvalue())


def _summary(cfg, steps, wall, runners, per, history, ev_steps, ev_results, best):
    import gymnasium
    import ray
    import torch

    import physics

    return {
        "name": cfg.name, "algorithm": cfg.algorithm, "backend": BACKEND, "seed": cfg.seed,
        "total_timesteps": int(steps), "resumed_from": 0, "init_policy": None,
        "wall_time_s": round(wall, 1), "steps_per_s": round(steps / max(wall, 1e-9), 1),
        "num_env_runners": runners, "num_envs_per_env_runner": per,
        "eval_seed": cfg.eval.seed, "eval_episodes": cfg.eval.n_episodes,
        "best_mean_reward": None if best == -np.inf else best,
        "evaluations": {"timesteps": list(ev_steps),
                        "mean_reward": [float(r.mean()) for r in ev_results]}
        if ev_steps else None,
        "training_history": history,
        "versions": {"physics": getattr(physics, "__version__", "?"), "ray": ray.__version__,
                     "torch": torch.__version__, "gymnasium": gymnasium.__version__,
                     "python": platform.python_version()},
        "machine": platform.processor() or platform.machine(),
    }
