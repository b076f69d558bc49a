"""Stable-Baselines3 adapter: the native vector env as an SB3 ``VecEnv`` (no SubprocVecEnv).

>>> from ship_env.sb3 import make_sb3_vec_env                        # doctest: +SKIP
>>> from stable_baselines3 import PPO                                # doctest: +SKIP
>>> PPO("MlpPolicy", make_sb3_vec_env("ShipPropulsion-v0", 8)).learn(10_000)  # doctest: +SKIP

SB3 resets finished envs in the same step and expects the final observation in
``infos[i]["terminal_observation"]`` and ``infos[i]["TimeLimit.truncated"]``; the adapter runs
the vector env in ``SAME_STEP`` autoreset mode and translates its infos.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["SB3VecEnv", "ConcatVecEnv", "make_sb3_vec_env"]


def _vec_env_base():
    try:
        from stable_baselines3.common.vec_env import VecEnv
    except ImportError as exc:  # pragma: no cover - optional dependency
        raise ImportError("ship_env.sb3 needs stable-baselines3 (pip install "
                          "stable-baselines3)") from exc
    return VecEnv


class SB3VecEnv(_vec_env_base()):
    """An SB3 ``VecEnv`` over a :class:`ship_env.ShipPropulsionVectorEnv` in SAME_STEP mode.

    Parameters
    ----------
    venv : ShipPropulsionVectorEnv
        Built with ``autoreset_mode="SameStep"``.
    fixed_seed : int, optional
        Reset seed used at every :meth:`reset` (ship i: ``fixed_seed + i``), so that each
        evaluation of a training run sees the same seas; None (default): only a seed set by
        :meth:`seed` is used, once.
    info_keys : tuple of str, optional
        The env's info entries copied into each env's info dict (None, the default: all of
        them). Training reads none (``()``): SB3 needs only ``terminal_observation`` and
        ``TimeLimit.truncated`` of an ended episode, which are always there, and copying some
        40 entries per env and step is a measurable part of a training step.
    """

    def __init__(self, venv, fixed_seed: int | None = None,
                 info_keys: tuple[str, ...] | None = None):
        from gymnasium.vector import AutoresetMode

        if venv.metadata.get("autoreset_mode") != AutoresetMode.SAME_STEP:
            raise ValueError("SB3VecEnv needs the vector env in autoreset_mode='SameStep'")
        self.venv = venv
        super().__init__(venv.num_envs, venv.single_observation_space,
                         venv.single_action_space)
        self._actions = None
        self._seed = None
        self.fixed_seed = fixed_seed
        self.info_keys = None if info_keys is None else tuple(info_keys)
        venv.info_keys = self.info_keys     # the vector env builds only those entries

    def reset(self):
        """Reset all envs; returns the observations (n_envs, n_obs)."""
        seed = self.fixed_seed if self.fixed_seed is not None else self._seed
        obs, _ = self.venv.reset(seed=seed)
        self._seed = None
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        """Store the actions of the next :meth:`step_wait`."""
        self._actions = actions

    def step_wait(self):
        """Step all envs: (obs, rewards, dones, infos) in SB3's format."""
        obs, rew, term, trunc, info = self.venv.step(self._actions)
        dones = term | trunc
        infos: list[dict[str, Any]] = []
        keys = self.info_keys
        wanted = (lambda k: True) if keys is None else (lambda k: k in keys)
        for i in range(self.num_envs):
            d = {} if keys == () else {
                k: v[i] for k, v in info.items()
                if not k.startswith("_") and k not in ("final_obs", "final_info") and wanted(k)
                and info.get(f"_{k}", np.ones(self.num_envs, bool))[i]}
            if dones[i]:
                # the ended episode's last info (reward parts, status), not the new one's
                fin = info["final_info"]
                if keys != ():
                    d.update({k: v[i] for k, v in fin.items()
                              if not k.startswith("_") and wanted(k) and fin[f"_{k}"][i]})
                d["terminal_observation"] = info["final_obs"][i]
                d["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
            infos.append(d)
        return obs, rew.astype(np.float32), dones, infos

    def seed(self, seed: int | None = None):
        """Seed of the next reset (ship i gets seed + i)."""
        self._seed = seed
        return [None if seed is None else seed + i for i in range(self.num_envs)]

    def close(self) -> None:
        """Close the vector env."""
        self.venv.close()

    def get_attr(self, attr_name: str, indices=None):
        """Attribute of the vector env, once per selected env."""
        return [getattr(self.venv, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value, indices=None) -> None:
        """Set an attribute of the vector env."""
        setattr(self.venv, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs):
        """Call a method of the vector env, once per selected env."""
        return [getattr(self.venv, method_name)(*method_args, **method_kwargs)
                for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None):
        """No env of the batch is wrapped."""
        return [False for _ in self._get_indices(indices)]

    def _get_indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices


class ConcatVecEnv(_vec_env_base()):
    """Several :class:`SB3VecEnv` (e.g. of different scenarios) as one SB3 ``VecEnv``.

    The envs' observation and action spaces must be equal; env i of the whole batch is env
    i - offset of its group. Seeds: group g's ships get seed + (their index in the batch).
    """

    def __init__(self, envs):
        envs = list(envs)
        if not envs:
            raise ValueError("ConcatVecEnv needs at least one env")
        for e in envs[1:]:
            if (e.observation_space != envs[0].observation_space
                    or e.action_space != envs[0].action_space):
                raise ValueError("ConcatVecEnv: the envs' observation and action spaces differ "
                                 f"({e.observation_space} vs {envs[0].observation_space})")
        self.envs = envs
        self._offsets = np.cumsum([0] + [e.num_envs for e in envs])
        super().__init__(int(self._offsets[-1]), envs[0].observation_space,
                         envs[0].action_space)

    def reset(self):
        """Reset all groups; the observations (n_envs, n_obs)."""
        return np.concatenate([e.reset() for e in self.envs])

    def step_async(self, actions: np.ndarray) -> None:
        """Hand each group its rows of ``actions``."""
        for e, a, b in zip(self.envs, self._offsets[:-1], self._offsets[1:], strict=True):
            e.step_async(actions[a:b])

    def step_wait(self):
        """Step all groups: (obs, rewards, dones, infos), concatenated."""
        res = [e.step_wait() for e in self.envs]
        infos: list[dict[str, Any]] = []
        for r in res:
            infos.extend(r[3])
        return (np.concatenate([r[0] for r in res]), np.concatenate([r[1] for r in res]),
                np.concatenate([r[2] for r in res]), infos)

    def seed(self, seed: int | None = None):
        """Seed of the next reset (ship i of the whole batch gets seed + i)."""
        out = []
        for e, a in zip(self.envs, self._offsets[:-1], strict=True):
            out.extend(e.seed(None if seed is None else seed + int(a)))
        return out

    def close(self) -> None:
        """Close every group."""
        for e in self.envs:
            e.close()

    def _groups(self, indices):
        idx = range(self.num_envs) if indices is None else (
            [indices] if isinstance(indices, int) else indices)
        for i in idx:
            g = int(np.searchsorted(self._offsets, i, side="right") - 1)
            yield self.envs[g], i - int(self._offsets[g])

    def get_attr(self, attr_name: str, indices=None):
        """Attribute of each selected env's group."""
        return [e.get_attr(attr_name, j)[0] for e, j in self._groups(indices)]

    def set_attr(self, attr_name: str, value, indices=None) -> None:
        """Set an attribute in every group."""
        for e in self.envs:
            e.set_attr(attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs):
        """Call a method of each selected env's group."""
        return [e.env_method(method_name, *method_args, indices=j, **method_kwargs)[0]
                for e, j in self._groups(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None):
        """No env of the batch is wrapped."""
        return [False for _ in self._groups(indices)]


def make_sb3_vec_env(env_id: str = "ShipPropulsion-v0", num_envs: int = 8,
                     **kwargs: Any) -> SB3VecEnv:
    """``gymnasium.make_vec(env_id, num_envs, autoreset_mode="SameStep", **kwargs)`` for SB3."""
    import gymnasium

    import ship_env  # noqa: F401  (registers the ids)

    venv = gymnasium.make_vec(env_id, num_envs=num_envs, autoreset_mode="SameStep", **kwargs)
    return SB3VecEnv(venv)
