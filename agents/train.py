"""Training Stable-Baselines3 agents on the native vector environment (``shipsim train``).

:func:`train` builds the :class:`ship_env.ShipPropulsionVectorEnv` of a
:class:`agents.config.TrainConfig` (all ships in one numba call, wrapped for SB3 by
:class:`ship_env.sb3.SB3VecEnv`, no sub-processes), normalises it with ``VecNormalize``, and
trains PPO or SAC with

- an ``EvalCallback`` on separate ships reset with fixed seeds (the same seas at every
  evaluation; the best model is kept with its normalisation statistics),
- checkpoints (the policy folder with optimizer state, counters and for SAC the replay
  buffer, all plain data, :func:`_save_checkpoint`) every ``checkpoint_freq`` env steps, from
  which :func:`train` resumes,
- TensorBoard logs and a progress bar;
- or, with ``init_policy``, fine-tuning of a trained policy (its weights and normalisation
  statistics, this config's hyper-parameters and learning-rate schedule).

The run folder holds::

    <out>/<name>/train.yaml           the configuration used (reloadable)
    <out>/<name>/final/               the last policy (agents.policy_format: policy.yaml,
                                      weights.pt, normalization.npz, manifest.json)
    <out>/<name>/best/                the best policy of the evaluations, the same files
    <out>/<name>/checkpoints/step_<steps>/  policy folders with optimizer.pt, state.json
    <out>/<name>/eval/evaluations.npz EvalCallback's record
    <out>/<name>/tb/                  TensorBoard logs
    <out>/<name>/summary.json         seeds, steps, wall time, versions, last evaluation

Reproducibility: one torch thread, SB3's ``set_random_seed`` (Python, NumPy, torch) and the
seeded ships give the same result for the same seed on one machine (a test checks it).
"""

from __future__ import annotations

import dataclasses
import json
import platform
import re
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.config import TrainConfig
from agents.policy_format import (
    MANIFEST,
    WEIGHTS_FILE,
    Normalization,
    network_meta,
    read_policy,
    weights_of,
    write_policy,
)
from physics.atomic import atomic_write_text
from physics.config.base import to_mapping
from physics.config.loader import load

__all__ = ["train", "load_train_config", "env_kwargs", "make_training_env", "POLICY_FILE"]

POLICY_FILE = "policy.yaml"
"""Written next to every saved model: algorithm, env id and env settings it was trained on."""


def load_train_config(path: str | Path, **overrides: Any) -> TrainConfig:
    """Load a training YAML (path, or relative to the configs folder) and apply overrides.

    ``overrides`` are top-level fields (e.g. ``total_timesteps=1000``, ``seed=3``); None
    values are ignored. Raises :class:`physics.config.ConfigError` for bad values.
    """
    cfg = load(TrainConfig, path)
    changes = {k: v for k, v in overrides.items() if v is not None}
    if changes:
        from physics.config.base import from_mapping

        data = to_mapping(cfg)
        data.update(changes)
        cfg = from_mapping(TrainConfig, data, file=path)
    return cfg


def env_kwargs(env_cfg) -> dict[str, Any]:
    """Keyword arguments of the env constructors for an :class:`ship_env.EnvConfig`."""
    kw = {f.name: getattr(env_cfg, f.name) for f in dataclasses.fields(env_cfg)}
    kw.pop("history")
    return kw


def make_training_env(cfg: TrainConfig, n_envs: int, *, fixed_seed: int | None = None,
                      info_keys: tuple[str, ...] | None = ()):
    """The SB3 ``VecEnv`` over native vector envs of ``n_envs`` ships of ``cfg`` in all.

    One native vector env of ``env.scenario``, or, with ``extra_scenarios``, one per scenario
    with ``n_envs`` split evenly, joined by :class:`ship_env.sb3.ConcatVecEnv` (the ships of
    group g reset with seed + their index in the whole batch). ``info_keys``: the env info
    entries in the per-env info dicts (default none: training reads none; None: all).
    """
    from gymnasium.vector import AutoresetMode

    import ship_env  # noqa: F401  (registers the ids)
    from ship_env.sb3 import ConcatVecEnv, SB3VecEnv
    from ship_env.vector import ShipPropulsionVectorEnv

    scenarios = (cfg.env.scenario, *cfg.extra_scenarios)
    per = n_envs // len(scenarios)
    envs = []
    for g, scenario in enumerate(scenarios):
        kw = env_kwargs(cfg.env)
        kw["scenario"] = scenario
        if g > 0:
            kw["hs_range"] = None
        venv = ShipPropulsionVectorEnv(
            per, max_episode_steps=cfg.episode_steps,
            autoreset_mode=AutoresetMode.SAME_STEP, parallel=cfg.parallel, **kw)
        env = SB3VecEnv(venv, fixed_seed=None if fixed_seed is None else fixed_seed + g * per,
                        info_keys=info_keys)
        if cfg.residual is not None:
            from agents.residual import ResidualVecEnv

            env = ResidualVecEnv(env, cfg.residual.scale,
                                 relative_authority=cfg.residual.relative_authority,
                                 authority_time_constant=cfg.residual.authority_time_constant)
        envs.append(env)
    return envs[0] if len(envs) == 1 else ConcatVecEnv(envs)


def _algorithm(cfg: TrainConfig):
    from stable_baselines3 import PPO, SAC

    return {"ppo": PPO, "sac": SAC}[cfg.algorithm]


class LinearLearningRate:
    """SB3 learning-rate schedule: ``start`` at the first update, ``end`` at the last.

    SB3 calls it with the remaining progress (1 -> 0 over ``total_timesteps``); a class, not a
    lambda, so that saved models load without this closure.
    """

    def __init__(self, start: float, end: float):
        self.start, self.end = float(start), float(end)

    def __call__(self, progress_remaining: float) -> float:
        return self.end + (self.start - self.end) * progress_remaining


def _learning_rate(h):
    """The algorithm's learning rate: a constant, or a :class:`LinearLearningRate`."""
    if h.learning_rate_final is None:
        return h.learning_rate
    return LinearLearningRate(h.learning_rate, h.learning_rate_final)


def _new_model(cfg: TrainConfig, venv, tb: Path | None):
    algo = _algorithm(cfg)
    common = {"seed": cfg.seed, "device": "cpu", "verbose": 0,
              "tensorboard_log": None if tb is None else str(tb)}
    if cfg.algorithm == "ppo":
        h = cfg.ppo
        return algo("MlpPolicy", venv, learning_rate=_learning_rate(h), n_steps=h.n_steps,
                    batch_size=h.batch_size, n_epochs=h.n_epochs, gamma=h.gamma,
                    gae_lambda=h.gae_lambda, clip_range=h.clip_range, ent_coef=h.ent_coef,
                    vf_coef=h.vf_coef, max_grad_norm=h.max_grad_norm,
                    policy_kwargs={"log_std_init": h.log_std_init,
                                   "net_arch": list(h.net_arch)}, **common)
    h = cfg.sac
    return algo("MlpPolicy", venv, learning_rate=_learning_rate(h), buffer_size=h.buffer_size,
                learning_starts=h.learning_starts, batch_size=h.batch_size, tau=h.tau,
                gamma=h.gamma, train_freq=h.train_freq, gradient_steps=h.gradient_steps,
                ent_coef="auto" if h.ent_coef is None else h.ent_coef,
                policy_kwargs={"log_std_init": h.log_std_init, "net_arch": list(h.net_arch)},
                **common)


def _init_from_policy(cfg: TrainConfig, venv, tb: Path | None):
    """(VecNormalize, model) of ``cfg.init_policy`` on ``venv``, with ``cfg``'s hyper-parameters.

    The weights (and for SAC the entropy coefficient; not the replay buffer) and the
    normalisation statistics come from the policy folder (read without executing anything,
    :mod:`agents.policy_format`); the learning-rate schedule, the other hyper-parameters of
    ``cfg.ppo`` / ``cfg.sac`` and the seed are ``cfg``'s, so the schedule runs over this run's
    ``total_timesteps`` from its start. Raises ValueError when the folder's algorithm,
    network, observations or what its actions and observations mean (:func:`_check_init_env`)
    differ from ``cfg``'s.
    """
    folder = Path(cfg.init_policy)
    if not folder.is_dir():
        raise FileNotFoundError(f"init_policy = {cfg.init_policy!r}: no such folder (train that "
                                f"policy first; a relative path is taken from the working "
                                f"directory {Path.cwd()})")
    saved = read_policy(folder)
    meta = saved.meta
    if meta.get("algorithm") != cfg.algorithm:
        raise ValueError(f"init_policy = {cfg.init_policy!r} is a {meta.get('algorithm')!r} "
                         f"policy; this run's algorithm is {cfg.algorithm!r}")
    mine = _policy_meta(cfg)["env"]["observations"]
    theirs = (meta.get("env") or {}).get("observations")
    if list(theirs or []) != list(mine):
        raise ValueError(f"init_policy = {cfg.init_policy!r} observes {theirs}; this run's env "
                         f"observes {mine}: they must be the same")
    _check_init_env(cfg, meta, folder / POLICY_FILE)
    h = cfg.ppo if cfg.algorithm == "ppo" else cfg.sac
    arch = (meta.get("network") or {}).get("net_arch")
    if list(arch or []) != list(h.net_arch):
        raise ValueError(f"init_policy = {cfg.init_policy!r} has net_arch {arch}; this run's "
                         f"is {list(h.net_arch)}: they must be the same")
    return _model_from(saved, cfg, venv, tb)


def _normalized(cfg: TrainConfig, venv):
    """``venv`` wrapped in a training ``VecNormalize`` with ``cfg``'s settings."""
    from stable_baselines3.common.vec_env import VecNormalize

    return VecNormalize(venv, norm_obs=cfg.normalize_observations,
                        norm_reward=cfg.normalize_reward, clip_obs=cfg.clip_observations,
                        gamma=cfg.gamma)


def _model_from(saved, cfg: TrainConfig, venv, tb: Path | None):
    """(VecNormalize, model) of ``cfg`` on ``venv``, from a read policy folder's statistics."""
    venv = _normalized(cfg, venv)
    saved.normalization.apply_to(venv)
    model = _new_model(cfg, venv, tb)
    _load_weights(model, saved)
    return venv, model


def _load_weights(model, saved) -> None:
    """Load a read policy folder's tensors into an SB3 model (policy; SAC's entropy)."""
    import torch

    try:
        model.policy.load_state_dict(saved.weights["policy"])
    except RuntimeError as exc:
        raise ValueError(f"{saved.folder / WEIGHTS_FILE} does not fit this run's network: "
                         f"{str(exc)[:300]}") from exc
    log_ent = saved.weights.get("log_ent_coef")
    if log_ent is not None and getattr(model, "log_ent_coef", None) is not None:
        with torch.no_grad():
            model.log_ent_coef.copy_(log_ent)


def _init_env_fields(env) -> list[str]:
    """The env fields that define what a policy's actions and observations mean.

    ``action_mode`` (which controls), ``control_interval`` [s] (how long an action is held;
    the 'available' range is taken at its start), the scale of action 1 of the controls the
    mode has (``machine_action``, ``max_machine_torque``, with 'available' its
    ``available_speed_margin``; ``max_setpoint_offset``), the wave-radar distances
    ``wave_preview`` [m], the observation clip ``obs_clip``, and with a fluctuation
    observation the time constant of its moving mean, ``reward.load_time_constant`` [s]. The
    observation names are compared separately.
    """
    fields = ["action_mode", "control_interval"]
    if env.action_mode in ("pto_pti", "both"):
        fields += ["machine_action", "max_machine_torque"]
        if env.machine_action == "available":
            fields.append("available_speed_margin")
    if env.action_mode in ("setpoint", "both"):
        fields.append("max_setpoint_offset")
    fields += ["wave_preview", "obs_clip"]
    return fields


def _check_init_env(cfg: TrainConfig, meta: dict[str, Any], file: Path) -> None:
    """Refuse an ``init_policy`` whose env gave its actions or observations another meaning.

    Compares :func:`_init_env_fields` of the policy's env (its ``policy.yaml``) with this
    run's ``cfg.env``; raises ValueError naming the field and both values.
    """
    from physics.config.base import from_mapping
    from ship_env.config import EnvConfig

    theirs = from_mapping(EnvConfig, meta.get("env") or {}, file=file, key="env")
    mine = cfg.env
    checks = [(f, getattr(theirs, f), getattr(mine, f))
              for f in dict.fromkeys(_init_env_fields(theirs) + _init_env_fields(mine))]
    names = meta.get("env", {}).get("observations") or ()
    if any("fluctuation" in str(n) for n in names):
        checks.append(("reward.load_time_constant", theirs.reward.load_time_constant,
                       mine.reward.load_time_constant))
    for field, a, b in checks:
        if a != b:
            raise ValueError(f"init_policy = {cfg.init_policy!r} was trained with env.{field} "
                             f"= {a!r}; this run's env.{field} = {b!r}: they must be the same "
                             "(the policy's actions or observations would mean something else)")


def _policy_meta(cfg: TrainConfig) -> dict[str, Any]:
    """The content of policy.yaml: algorithm, env id and env settings.

    The observation names are spelt out, so that a later change of the default observation set
    does not change what the policy is given.
    """
    from ship_env.batch import ShipBatch, resolve_config

    env = to_mapping(cfg.env)
    if cfg.env.observations is None:
        e, sc = resolve_config(**env_kwargs(cfg.env))
        batch = ShipBatch(e, sc, 1)
        env["observations"] = list(batch.obs_names[:len(batch.src)])
    meta = {"algorithm": cfg.algorithm, "env_id": cfg.env_id, "name": cfg.name,
            "env": env, "seed": cfg.seed}
    if cfg.residual is not None:
        from agents.evaluate import peak_shaving_parameters
        from agents.residual import residual_meta

        meta["residual"] = residual_meta(cfg.residual.scale,
                                         dataclasses.asdict(peak_shaving_parameters()),
                                         cfg.residual.relative_authority,
                                         cfg.residual.authority_time_constant)
    return meta


def _save_policy(model, venv, folder: Path, cfg: TrainConfig,
                 extra: dict[str, bytes] | None = None) -> None:
    """Write ``model`` and ``venv``'s statistics as a policy folder (agents.policy_format)."""
    meta = _policy_meta(cfg)
    meta["network"] = network_meta(model)
    write_policy(folder, meta, weights_of(model), Normalization.from_vecnormalize(venv),
                 extra=extra)


def _optimizers(model) -> dict[str, Any]:
    """The model's torch optimizers by name (PPO: policy; SAC: actor, critic, entropy)."""
    if hasattr(model, "actor"):
        opts = {"actor": model.actor.optimizer, "critic": model.critic.optimizer}
        if getattr(model, "ent_coef_optimizer", None) is not None:
            opts["ent_coef"] = model.ent_coef_optimizer
        return opts
    return {"policy": model.policy.optimizer}


_BUFFER_FIELDS = ("observations", "next_observations", "actions", "rewards", "dones",
                  "timeouts")


def _save_checkpoint(model, venv, folder: Path, cfg: TrainConfig) -> None:
    """A resumable checkpoint: the policy folder plus optimizer state, counters and buffer.

    ``optimizer.pt`` (tensors, read with ``weights_only=True``), ``state.json`` (env steps and
    gradient updates) and for SAC ``replay_buffer.npz`` (plain arrays), all in the manifest.
    """
    import io

    import torch

    buf = io.BytesIO()
    torch.save({k: o.state_dict() for k, o in _optimizers(model).items()}, buf)
    state = {"num_timesteps": int(model.num_timesteps), "n_updates": int(model._n_updates)}
    extra = {"optimizer.pt": buf.getvalue(), "state.json": json.dumps(state).encode()}
    rb = getattr(model, "replay_buffer", None)
    if rb is not None:
        b = io.BytesIO()
        arrays = {k: getattr(rb, k) for k in _BUFFER_FIELDS if getattr(rb, k, None) is not None}
        np.savez(b, pos=np.int64(rb.pos), full=np.bool_(rb.full), **arrays)
        extra["replay_buffer.npz"] = b.getvalue()
    _save_policy(model, venv, folder, cfg, extra=extra)


def _resume(cfg: TrainConfig, venv, ckpt: Path, tb: Path | None):
    """(VecNormalize, model, steps) from a checkpoint folder of :func:`_save_checkpoint`."""
    import torch

    saved = read_policy(ckpt)
    for name in ("optimizer.pt", "state.json"):
        if not (ckpt / name).is_file():
            raise FileNotFoundError(f"resume: {ckpt / name} is missing (not a checkpoint)")
    venv, model = _model_from(saved, cfg, venv, tb)
    opt = torch.load(ckpt / "optimizer.pt", map_location="cpu", weights_only=True)
    for name, o in _optimizers(model).items():
        o.load_state_dict(opt[name])
    state = json.loads((ckpt / "state.json").read_text())
    model.num_timesteps = int(state["num_timesteps"])
    model._n_updates = int(state["n_updates"])
    rb_file = ckpt / "replay_buffer.npz"
    if getattr(model, "replay_buffer", None) is not None and rb_file.is_file():
        rb = model.replay_buffer
        with np.load(rb_file, allow_pickle=False) as data:
            for k in _BUFFER_FIELDS:
                if k in data.files:
                    getattr(rb, k)[...] = data[k]
            rb.pos, rb.full = int(data["pos"]), bool(data["full"])
    return venv, model, model.num_timesteps


def _checkpoint_steps(path: Path) -> int:
    """Env steps of a checkpoint folder ``step_<steps>``."""
    m = re.fullmatch(r"step_(\d+)", path.name)
    if m is None or not path.is_dir():
        raise ValueError(f"resume = {str(path)!r}: expected a checkpoint folder "
                         "'<run>/checkpoints/step_<steps>' written by shipsim train")
    return int(m.group(1))


def latest_checkpoint(run_dir: str | Path) -> Path | None:
    """The checkpoint folder with the most steps in ``<run_dir>/checkpoints`` (None if none)."""
    found = []
    for p in Path(run_dir, "checkpoints").glob("step_*"):
        m = re.fullmatch(r"step_(\d+)", p.name)
        if m and (p / "manifest.json").is_file():
            found.append((int(m.group(1)), p))
    return max(found)[1] if found else None


def train(cfg: TrainConfig, out: str | Path = "runs", *, resume: str | Path | None = None,
          progress: bool = True, tensorboard: bool = True) -> Path:
    """Train ``cfg`` (see the module docstring); returns the run folder.

    Parameters
    ----------
    cfg : TrainConfig
        The run.
    out : path
        Parent folder of the run folder ``<out>/<cfg.name>``.
    resume : path, optional
        A checkpoint folder ``<run>/checkpoints/step_<steps>`` (or ``"latest"``): training goes
        on from it up to ``cfg.total_timesteps``; the evaluation record and the best mean
        reward carry on from ``eval/evaluations.npz`` (:func:`_restore_evaluations`).
    progress : bool
        Show a progress bar (tqdm/rich).
    tensorboard : bool
        Write TensorBoard logs to ``<run>/tb``.
    """
    import torch
    from stable_baselines3.common.callbacks import (
        BaseCallback,
        CallbackList,
        EvalCallback,
    )
    from stable_baselines3.common.utils import set_random_seed
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    run = Path(out) / cfg.name
    run.mkdir(parents=True, exist_ok=True)
    atomic_write_text(run / "train.yaml", yaml.safe_dump(to_mapping(cfg), sort_keys=False))
    torch.set_num_threads(cfg.torch_threads)
    set_random_seed(cfg.seed)
    venv = make_training_env(cfg, cfg.n_envs)
    venv.seed(cfg.seed)
    venv = VecMonitor(venv)     # episode returns and lengths for the logs
    eval_env = VecMonitor(make_training_env(cfg, cfg.eval.n_episodes,
                                            fixed_seed=cfg.eval.seed))
    tb = run / "tb" if tensorboard else None
    done_steps = 0
    if resume is not None:
        ckpt = latest_checkpoint(run) if str(resume) == "latest" else Path(resume)
        if ckpt is None:
            raise FileNotFoundError(f"resume = 'latest': no checkpoint in {run / 'checkpoints'}")
        _checkpoint_steps(ckpt)
        venv, model, done_steps = _resume(cfg, venv, ckpt, tb)
    elif cfg.init_policy is not None:
        venv, model = _init_from_policy(cfg, venv, tb)
    else:
        venv = _normalized(cfg, venv)
        model = _new_model(cfg, venv, tb)
    eval_env = VecNormalize(eval_env, training=False, norm_obs=cfg.normalize_observations,
                            norm_reward=False, clip_obs=cfg.clip_observations, gamma=cfg.gamma)

    class _SaveBest(BaseCallback):
        """Keeps the normalisation statistics and policy.yaml with the best model."""

        def _on_step(self) -> bool:
            _save_policy(self.model, venv, run / "best", cfg)
            return True

    n = cfg.n_envs
    evalcb = EvalCallback(eval_env, n_eval_episodes=cfg.eval.n_episodes,
                          eval_freq=max(1, cfg.eval.freq // n),
                          log_path=str(run / "eval"), best_model_save_path=None,
                          deterministic=True, callback_on_new_best=_SaveBest(), verbose=0)
    if resume is not None:
        _restore_evaluations(evalcb, run / "eval" / "evaluations.npz", done_steps,
                             cfg.eval.n_episodes)
    class _Checkpoint(BaseCallback):
        """Every ``checkpoint_freq`` env steps: ``checkpoints/step_<steps>``."""

        def _on_step(self) -> bool:
            if self.n_calls % max(1, cfg.checkpoint_freq // n) == 0:
                _save_checkpoint(self.model, venv,
                                 run / "checkpoints" / f"step_{self.model.num_timesteps}", cfg)
            return True

    ckpt_cb = _Checkpoint()
    remaining = cfg.total_timesteps - done_steps
    t0 = time.perf_counter()
    if remaining > 0:
        model.learn(remaining, callback=CallbackList([evalcb, ckpt_cb]),
                    progress_bar=progress, reset_num_timesteps=resume is None,
                    tb_log_name=cfg.algorithm)
    wall = time.perf_counter() - t0
    # the end state after the last update, resumable (a mid-run checkpoint precedes its update)
    _save_checkpoint(model, venv, run / "checkpoints" / f"step_{model.num_timesteps}", cfg)
    _save_policy(model, venv, run / "final", cfg)
    if not (run / "best" / MANIFEST).exists():
        _save_policy(model, venv, run / "best", cfg)
    summary = _summary(cfg, model, evalcb, wall, done_steps)
    atomic_write_text(run / "summary.json", json.dumps(summary, indent=2) + "\n")
    venv.close()
    eval_env.close()
    return run


def _restore_evaluations(evalcb, path: Path, done_steps: int, n_episodes: int) -> None:
    """Give a resumed run's ``EvalCallback`` the record of the run so far (``path``).

    The evaluations up to the checkpoint's ``done_steps`` go back into the callback's lists,
    so that ``eval/evaluations.npz`` and ``summary.json`` go on with them (later ones belong
    to the continuation the resume replaces); the best mean reward is that of every
    evaluation in the file (``best/`` holds the model of the best of them), so that ``best/``
    is replaced only by a better evaluation. Nothing happens without a file.

    Raises
    ------
    ValueError
        If the record's episodes per evaluation differ from ``eval.n_episodes``.
    """
    if not path.exists():
        return
    with np.load(path) as data:
        steps = data["timesteps"].astype(np.int64)
        results = data["results"]
        lengths = data["ep_lengths"]
    if steps.shape[0] == 0:
        return
    if results.ndim != 2 or results.shape[1] != n_episodes:
        raise ValueError(f"resume: {path} records {results.shape[-1]} episodes per evaluation; "
                         f"this run's eval.n_episodes = {n_episodes}: they must be the same")
    means = results.mean(axis=1)
    evalcb.best_mean_reward = float(means.max())
    keep = steps <= done_steps
    evalcb.evaluations_timesteps = [int(t) for t in steps[keep]]
    evalcb.evaluations_results = [list(r) for r in results[keep]]
    evalcb.evaluations_length = [list(n) for n in lengths[keep]]
    if keep.any():
        evalcb.last_mean_reward = float(means[keep][-1])


def _summary(cfg, model, evalcb, wall: float, resumed_from: int) -> dict[str, Any]:
    import gymnasium
    import stable_baselines3
    import torch

    import physics

    ev = None
    path = Path(evalcb.log_path + ".npz") if evalcb.log_path else None
    if path is not None and path.exists():
        data = np.load(path)
        ev = {"timesteps": data["timesteps"].tolist(),
              "mean_reward": data["results"].mean(axis=1).tolist()}
    return {
        "name": cfg.name, "algorithm": cfg.algorithm, "seed": cfg.seed,
        "total_timesteps": int(model.num_timesteps), "resumed_from": resumed_from,
        "init_policy": cfg.init_policy,
        "wall_time_s": round(wall, 1),
        "steps_per_s": round((model.num_timesteps - resumed_from) / max(wall, 1e-9), 1),
        "eval_seed": cfg.eval.seed, "eval_episodes": cfg.eval.n_episodes,
        "best_mean_reward": None if evalcb.best_mean_reward == -np.inf
        else float(evalcb.best_mean_reward),
        "evaluations": ev,
        "versions": {"physics": getattr(physics, "__version__", "?"),
                     "stable_baselines3": stable_baselines3.__version__,
                     "torch": torch.__version__, "gymnasium": gymnasium.__version__,
                     "python": platform.python_version()},
        "machine": platform.processor() or platform.machine(),
    }
