"""The policy folder format: weights and statistics as data, checked by a manifest.

A policy folder (``shipsim train`` writes ``<run>/best``, ``<run>/final`` and the checkpoints;
shipped policies live in ``agents/policies/<name>``) holds

- ``policy.yaml``: algorithm, network (``net_arch``, activation, ``log_std_init``), the
  observation size and action bounds, and the env settings it was trained on;
- ``weights.pt``: a dict of tensors (``policy``: the SB3 policy's ``state_dict``; for SAC also
  ``log_ent_coef``), read with ``torch.load(weights_only=True)``;
- ``normalization.npz``: the observation (and reward) normalisation statistics of training as
  plain arrays, read with ``numpy.load(allow_pickle=False)``;
- ``manifest.json``: format name and version and the SHA-256 of every file above.

Nothing in a folder is unpickled or executed: the network is rebuilt from ``policy.yaml`` and
the weights are loaded into it. A missing file, a checksum that does not match, an unknown
format version or the old pickle-based format (``model.zip`` + ``vecnormalize.pkl``) is a
:class:`PolicyFormatError` naming the file; :func:`convert_legacy` (``shipsim policy convert``)
turns an old folder one trusts into this format once.
"""

from __future__ import annotations

import dataclasses
import io
import json
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from physics.atomic import atomic_path, atomic_write_bytes, atomic_write_text, sha256_file
from physics.config.loader import read_yaml

__all__ = ["FORMAT", "FORMAT_VERSION", "MANIFEST", "META_FILE", "WEIGHTS_FILE", "NORM_FILE",
           "LEGACY_FILES", "PolicyFormatError", "Normalization", "SavedPolicy", "read_policy",
           "write_policy", "build_sb3_policy", "network_meta", "weights_of", "convert_legacy",
           "is_policy_dir", "verify", "write_manifest"]

FORMAT = "shipsim-policy"
FORMAT_VERSION = 2
"""Version 1 was the pickle-based SB3 folder (``model.zip``, ``vecnormalize.pkl``)."""
MANIFEST = "manifest.json"
META_FILE = "policy.yaml"
WEIGHTS_FILE = "weights.pt"
NORM_FILE = "normalization.npz"
REQUIRED = (META_FILE, WEIGHTS_FILE, NORM_FILE)
LEGACY_FILES = ("model.zip", "vecnormalize.pkl")

_ACTIVATIONS = ("Tanh", "ReLU", "ELU", "LeakyReLU", "GELU", "SiLU")
"""torch.nn activation classes a network may name in ``policy.yaml``."""


class PolicyFormatError(ValueError):
    """A policy folder that cannot be loaded safely: missing, altered or old-format files."""


@dataclasses.dataclass(frozen=True)
class Normalization:
    """Running observation and return statistics of ``VecNormalize`` as plain arrays.

    ``obs_mean``/``obs_var`` (n_obs,) and ``obs_count`` of the observations, ``ret_*`` of the
    discounted return (reward scaling, training only), ``epsilon``, the clips and the flags.
    """

    obs_mean: np.ndarray
    obs_var: np.ndarray
    obs_count: float
    ret_mean: float
    ret_var: float
    ret_count: float
    epsilon: float
    clip_obs: float
    clip_reward: float
    norm_obs: bool
    norm_reward: bool
    gamma: float

    @classmethod
    def from_vecnormalize(cls, venv) -> Normalization:
        """The statistics of an SB3 ``VecNormalize``."""
        return cls(obs_mean=np.asarray(venv.obs_rms.mean, np.float64).copy(),
                   obs_var=np.asarray(venv.obs_rms.var, np.float64).copy(),
                   obs_count=float(venv.obs_rms.count),
                   ret_mean=float(np.asarray(venv.ret_rms.mean)),
                   ret_var=float(np.asarray(venv.ret_rms.var)),
                   ret_count=float(venv.ret_rms.count), epsilon=float(venv.epsilon),
                   clip_obs=float(venv.clip_obs), clip_reward=float(venv.clip_reward),
                   norm_obs=bool(venv.norm_obs), norm_reward=bool(venv.norm_reward),
                   gamma=float(venv.gamma))

    def apply_to(self, venv) -> None:
        """Give an SB3 ``VecNormalize`` these running statistics (not the flags or clips)."""
        if venv.obs_rms.mean.shape != self.obs_mean.shape:
            raise PolicyFormatError(f"normalisation statistics for {self.obs_mean.shape[0]} "
                                    f"observations; the env has {venv.obs_rms.mean.shape[0]}")
        venv.obs_rms.mean = self.obs_mean.copy()
        venv.obs_rms.var = self.obs_var.copy()
        venv.obs_rms.count = self.obs_count
        venv.ret_rms.mean = np.float64(self.ret_mean)
        venv.ret_rms.var = np.float64(self.ret_var)
        venv.ret_rms.count = self.ret_count

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """Observations as the network saw them in training (float32)."""
        obs = np.asarray(obs, np.float64)
        if not self.norm_obs:
            return obs.astype(np.float32)
        z = (obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon)
        return np.clip(z, -self.clip_obs, self.clip_obs).astype(np.float32)

    def to_bytes(self) -> bytes:
        """The ``normalization.npz`` content (arrays only)."""
        buf = io.BytesIO()
        arrays = {f.name: np.asarray(getattr(self, f.name)) for f in dataclasses.fields(self)}
        np.savez(buf, **arrays)
        return buf.getvalue()

    @classmethod
    def read(cls, path: Path) -> Normalization:
        """Read ``normalization.npz`` without unpickling; errors name the file and entry."""
        try:
            with np.load(path, allow_pickle=False) as data:
                values = {k: data[k] for k in data.files}
        except (ValueError, OSError) as exc:
            raise PolicyFormatError(f"{path}: not a plain-array .npz ({exc})") from exc
        fields = {f.name for f in dataclasses.fields(cls)}
        missing = sorted(fields - values.keys())
        if missing:
            raise PolicyFormatError(f"{path}: missing entries {', '.join(missing)}")
        out: dict[str, Any] = {}
        for name in fields:
            v = values[name]
            if v.dtype.kind not in "biuf":
                raise PolicyFormatError(f"{path}: entry {name!r} has dtype {v.dtype}; "
                                        "expected numbers")
            if name in ("obs_mean", "obs_var"):
                out[name] = v.astype(np.float64)
            elif name in ("norm_obs", "norm_reward"):
                out[name] = bool(v)
            else:
                out[name] = float(v)
        n = out["obs_mean"].shape
        if out["obs_mean"].ndim != 1 or out["obs_var"].shape != n:
            raise PolicyFormatError(f"{path}: obs_mean {n} and obs_var "
                                    f"{out['obs_var'].shape} must be vectors of one size")
        if not (np.all(np.isfinite(out["obs_mean"])) and np.all(out["obs_var"] >= 0.0)):
            raise PolicyFormatError(f"{path}: obs_mean must be finite and obs_var >= 0")
        return cls(**out)


@dataclasses.dataclass(frozen=True)
class SavedPolicy:
    """A verified policy folder: ``meta`` (policy.yaml), ``weights`` (tensors), statistics."""

    folder: Path
    meta: dict[str, Any]
    weights: dict[str, Any]
    normalization: Normalization


def is_policy_dir(folder: str | Path) -> bool:
    """True if ``folder`` holds a manifest or an old-format policy."""
    folder = Path(folder)
    return (folder / MANIFEST).is_file() or any((folder / f).is_file() for f in LEGACY_FILES)


def _manifest(folder: Path) -> dict[str, Any]:
    path = folder / MANIFEST
    if not path.is_file():
        if any((folder / f).is_file() for f in LEGACY_FILES):
            raise PolicyFormatError(
                f"policy folder {folder} is in the old pickle-based format (model.zip, "
                "vecnormalize.pkl), which can run code when it is loaded and is refused; if you "
                f"trust where it came from, convert it once with `shipsim policy convert "
                f"{folder}`")
        raise PolicyFormatError(f"{path} is missing: {folder} is not a policy folder "
                                f"(written by shipsim train)")
    try:
        data = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        raise PolicyFormatError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise PolicyFormatError(f"{path}: not a {FORMAT} manifest")
    if data.get("version") != FORMAT_VERSION:
        raise PolicyFormatError(f"{path}: format version {data.get('version')!r}; this shipsim "
                                f"reads version {FORMAT_VERSION}")
    files = data.get("files")
    if not isinstance(files, dict) or any(f not in files for f in REQUIRED):
        raise PolicyFormatError(f"{path}: must list {', '.join(REQUIRED)} with their SHA-256")
    return data


def verify(folder: str | Path) -> dict[str, str]:
    """Check every file of the manifest against its SHA-256; returns ``{file: sha256}``.

    Raises
    ------
    PolicyFormatError
        Naming the first missing or altered file (or the old format, see the module docs).
    """
    folder = Path(folder)
    files = _manifest(folder)["files"]
    for name, digest in files.items():
        path = folder / name
        if Path(name).name != name:
            raise PolicyFormatError(f"{folder / MANIFEST}: file name {name!r} is not a plain "
                                    "name in the folder")
        if not path.is_file():
            raise PolicyFormatError(f"{path} is missing (listed in {folder / MANIFEST})")
        if sha256_file(path) != digest:
            raise PolicyFormatError(f"{path} has been altered: its SHA-256 differs from the "
                                    f"one in {folder / MANIFEST}")
    return dict(files)


def read_policy(folder: str | Path) -> SavedPolicy:
    """Verify (:func:`verify`) and read a policy folder without executing any of it."""
    import torch

    folder = Path(folder)
    verify(folder)
    meta_path = folder / META_FILE
    meta = read_yaml(meta_path)     # the configs' loader: bounded size and alias expansion
    if not isinstance(meta, dict):
        raise PolicyFormatError(f"{meta_path}: expected a mapping")
    try:
        weights = torch.load(folder / WEIGHTS_FILE, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises UnpicklingError, RuntimeError ... for bad files
        raise PolicyFormatError(f"{folder / WEIGHTS_FILE}: not a plain tensor file "
                                f"({type(exc).__name__}: {str(exc)[:200]})") from exc
    if not isinstance(weights, dict) or not isinstance(weights.get("policy"), dict):
        raise PolicyFormatError(f"{folder / WEIGHTS_FILE}: expected a dict with 'policy'")
    return SavedPolicy(folder, meta, weights, Normalization.read(folder / NORM_FILE))


def network_meta(model) -> dict[str, Any]:
    """``policy.yaml``'s ``network`` entry for an SB3 model: what rebuilds its policy."""
    kw = model.policy_kwargs
    act = model.policy.activation_fn
    space = model.action_space
    return {"policy": "MlpPolicy", "net_arch": _plain(kw.get("net_arch")),
            "log_std_init": float(kw.get("log_std_init", 0.0)),
            "activation": act.__name__,
            "n_observations": int(model.observation_space.shape[0]),
            "action_low": [float(x) for x in space.low],
            "action_high": [float(x) for x in space.high]}


def _plain(x):
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_plain(v) for v in x]
    return x


def build_sb3_policy(saved: SavedPolicy):
    """The SB3 policy network of ``saved``, rebuilt from its ``policy.yaml``, weights loaded."""
    import gymnasium
    from stable_baselines3.ppo.policies import MlpPolicy as PPOPolicy
    from stable_baselines3.sac.policies import MlpPolicy as SACPolicy
    from torch import nn

    where = saved.folder / META_FILE
    algo = saved.meta.get("algorithm")
    cls = {"ppo": PPOPolicy, "sac": SACPolicy}.get(algo)
    if cls is None:
        raise PolicyFormatError(f"{where}: algorithm = {algo!r}; allowed: ppo, sac")
    net = saved.meta.get("network")
    if not isinstance(net, dict):
        raise PolicyFormatError(f"{where}: the 'network' entry is missing")
    act = net.get("activation")
    if act not in _ACTIVATIONS:
        raise PolicyFormatError(f"{where}: network.activation = {act!r}; allowed: "
                                + ", ".join(_ACTIVATIONS))
    try:
        n_obs = int(net["n_observations"])
        low = np.asarray(net["action_low"], np.float32)
        high = np.asarray(net["action_high"], np.float32)
        obs_space = gymnasium.spaces.Box(-np.inf, np.inf, (n_obs,), np.float32)
        act_space = gymnasium.spaces.Box(low, high, dtype=np.float32)
        policy = cls(obs_space, act_space, lambda _: 0.0, net_arch=net["net_arch"],
                     activation_fn=getattr(nn, act), log_std_init=float(net["log_std_init"]))
    except (KeyError, TypeError, ValueError) as exc:
        raise PolicyFormatError(f"{where}: bad 'network' entry ({type(exc).__name__}: "
                                f"{str(exc)[:200]})") from exc
    try:
        policy.load_state_dict(saved.weights["policy"])
    except RuntimeError as exc:
        raise PolicyFormatError(f"{saved.folder / WEIGHTS_FILE} does not fit the network of "
                                f"{where}: {str(exc)[:300]}") from exc
    policy.set_training_mode(False)
    return policy


def write_policy(folder: str | Path, meta: dict[str, Any], weights: dict[str, Any],
                 normalization: Normalization, *, extra: dict[str, bytes] | None = None) -> Path:
    """Write a policy folder: each file atomically, the manifest last (with ``extra`` files).

    ``meta`` must hold ``algorithm`` and ``network`` (:func:`network_meta`); ``weights`` the
    ``policy`` state dict (tensors only). Returns ``folder``.
    """
    import torch

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    atomic_write_text(folder / META_FILE, yaml.safe_dump(meta, sort_keys=False))
    with atomic_path(folder / WEIGHTS_FILE) as tmp:
        torch.save(weights, tmp)
    atomic_write_bytes(folder / NORM_FILE, normalization.to_bytes())
    for name, data in (extra or {}).items():
        atomic_write_bytes(folder / name, data)
    return write_manifest(folder, [*REQUIRED, *(extra or {})])


def write_manifest(folder: str | Path, names: list[str] | None = None) -> Path:
    """(Re)write ``manifest.json`` with the SHA-256 of ``names`` (default: those it lists).

    For a deliberate edit of a policy folder (e.g. its ``policy.yaml``): the checksums detect
    corruption and accidental changes, they are no signature. Returns ``folder``.
    """
    folder = Path(folder)
    if names is None:
        names = list(_manifest(folder)["files"])
    manifest = {"format": FORMAT, "version": FORMAT_VERSION,
                "files": {n: sha256_file(folder / n) for n in names}}
    atomic_write_text(folder / MANIFEST, json.dumps(manifest, indent=2) + "\n")
    return folder


def weights_of(model) -> dict[str, Any]:
    """The tensors :func:`write_policy` stores for an SB3 model (policy, SAC's entropy)."""
    out: dict[str, Any] = {"policy": {k: v.detach().cpu().clone()
                                      for k, v in model.policy.state_dict().items()}}
    log_ent = getattr(model, "log_ent_coef", None)
    if log_ent is not None:
        out["log_ent_coef"] = log_ent.detach().cpu().clone()
    return out


def convert_legacy(folder: str | Path, out: str | Path | None = None) -> Path:
    """Convert an old pickle-based policy folder (``model.zip``, ``vecnormalize.pkl``).

    **This unpickles the old files, which can run code: convert only folders you trust.** The
    result (in ``out``, default ``folder`` itself, the old files removed) holds the same
    weights and statistics in the safe format; ``policy.yaml`` gains its ``network`` entry.
    Returns the new folder.
    """
    import pickle

    from stable_baselines3 import PPO, SAC

    folder = Path(folder)
    out = Path(out) if out is not None else folder
    meta_path = folder / META_FILE
    missing = [str(folder / f) for f in (*LEGACY_FILES, META_FILE) if not (folder / f).is_file()]
    if missing:
        raise PolicyFormatError("not an old-format policy folder: missing " + ", ".join(missing))
    meta = read_yaml(meta_path)
    algo = {"ppo": PPO, "sac": SAC}.get(meta.get("algorithm"))
    if algo is None:
        raise PolicyFormatError(f"{meta_path}: algorithm = {meta.get('algorithm')!r}")
    model = algo.load(folder / "model.zip", device="cpu")
    with open(folder / "vecnormalize.pkl", "rb") as f:
        venv = pickle.load(f)  # noqa: S301 - the documented, explicit trust step
    meta["network"] = network_meta(model)
    extra = {n: (folder / n).read_bytes() for n in ("train.yaml", "summary.json",
                                                     "first_stage_train.yaml",
                                                     "first_stage_summary.json")
             if (folder / n).is_file()}
    write_policy(out, meta, weights_of(model), Normalization.from_vecnormalize(venv),
                 extra=extra)
    if out.resolve() == folder.resolve():
        for f in LEGACY_FILES:
            (folder / f).unlink()
    return out
