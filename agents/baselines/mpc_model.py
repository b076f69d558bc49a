"""Identifying the MPC's control model from the simulator (``shipsim tune mpc``).

The model of :mod:`agents.baselines.mpc` has three identified numbers and two predictors:

1. the engine-torque lag ``a``, the load gain ``g`` (engine torque per N m of propeller shaft
   torque) and the machine's torque ratio, by least squares of

       Qe[k+1] = a Qe[k] + b Qp[k+1] + c M[k+1] + d

   over the control instants where the governor's rack is off its stop at both ends, on runs
   of the env with the PI governor and a random piecewise-constant machine torque (amplitude
   ``excite`` of the rating, held 1-6 s) in still water and in the training seas
   (``g = b / (1 - a)``; ``c / (1 - a)`` is checked against the machine's speed ratio);
2. ``torque_limit``: the median engine torque at the instants where the rack is on its stop;
3. the disturbance predictors (:class:`agents.baselines.mpc.LinearPredictor`): the shaft
   torque's fluctuation ``horizon`` steps ahead from its last ``lags`` values (``mpc``) and,
   with the wave radar, the last ``preview_lags`` elevations at the preview distances as
   well (``mpc_preview``), each a ridge regression over the same runs' features computed by
   :class:`agents.baselines.mpc.Tracker`, the MPC's own.

The seeds are training seeds (0-1000); the evaluation's are disjoint. The fit's quality
(one-step residual of the lag model, each predictor's skill per horizon step on a held-out
half of the runs) is written as comments into ``configs/baselines/mpc.yaml``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from agents.baselines.mpc import (
    LinearPredictor,
    MPCConfig,
    Tracker,
    mpc_observations,
    physical_observations,
)

__all__ = ["IDENTIFICATION_POINTS", "load_mpc", "identify", "PREDICTOR_FILES"]

IDENTIFICATION_POINTS = (
    # (hs [m], tz [s], heading [deg], speed [kn]); hs 0: still water
    (0.0, 10.0, 180.0, 24.0), (6.5, 12.5, 180.0, 24.0), (4.0, 8.0, 180.0, 24.0),
    (5.5, 10.0, 135.0, 24.0), (3.0, 10.0, 180.0, 20.0), (4.5, 9.0, 180.0, 18.0),
    (7.0, 12.5, 180.0, 16.0), (4.0, 10.0, 135.0, 20.0),
)
"""The operating points of the identification runs."""
PREDICTOR_FILES = ("mpc_predictor.npz", "mpc_preview_predictor.npz")
"""The predictors' files beside ``configs/baselines/mpc.yaml``."""
DEFAULT_PREVIEW = (0.0, 25.0, 50.0, 75.0, 100.0, 150.0, 200.0, 300.0)


def _config_dir() -> Path:
    from physics.config.loader import resolve_config_path

    return resolve_config_path("baselines/peak_shaving.yaml").parent


def load_mpc(folder: str | Path | None = None):
    """(MPCConfig, predictor, preview predictor) from ``configs/baselines`` (or ``folder``).

    The config is validated like every config (keys, types, ranges); the predictors must
    match its horizon and, the preview one, its preview distances.
    """
    from physics.config.base import from_mapping
    from physics.config.loader import read_yaml

    folder = Path(folder) if folder is not None else _config_dir()
    path = folder / "mpc.yaml"
    cfg = from_mapping(MPCConfig, read_yaml(path), file=path)
    preds = [LinearPredictor.load(folder / f) for f in PREDICTOR_FILES]
    for pred, f, preview in zip(preds, PREDICTOR_FILES, (False, True), strict=True):
        n_feat = pred.lags + (len(cfg.preview) * pred.preview_lags if preview else 0)
        if pred.horizon != cfg.horizon or pred.f_mean.shape[0] != n_feat \
                or (pred.preview_lags > 0) != preview:
            raise ValueError(f"{folder / f}: {pred.horizon} steps and {pred.f_mean.shape[0]} "
                             f"features do not match {path} (horizon {cfg.horizon}, "
                             f"{n_feat} features); run `shipsim tune mpc` again")
    return cfg, preds[0], preds[1]


def _scenario(point):
    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig

    hs, tz, heading, speed = point
    base = load(ScenarioConfig, "scenarios/head_hs6.5.yaml")
    sea = dataclasses.replace(base.sea_state, hs=hs, tz=tz, tp=None, heading_deg=heading,
                              spreading=None)
    return dataclasses.replace(base, name=f"ident_hs{hs:g}", sea_state=sea, speed_kn=speed)


def _collect(point, seeds, duration, excite, preview, rng):
    """Observations (steps, ships, obs) in physical units, and the facts, of one point."""
    from ship_env.vector import ShipPropulsionVectorEnv

    names = mpc_observations()
    env = ShipPropulsionVectorEnv(len(seeds), scenario=_scenario(point), observations=names,
                                  wave_preview=preview,
                                  max_episode_steps=int(duration / 0.5) + 5)
    f = env.plant_facts
    names = env.observation_names
    obs, _ = env.reset(seed=list(seeds))
    n = len(seeds)
    act = np.zeros((n, 2), np.float32)
    hold = np.zeros(n)
    rec, acts = [obs.copy()], []
    for _ in range(int(duration / f.control_interval)):
        hold -= f.control_interval
        new = hold <= 0
        act[new] = rng.uniform(-excite, excite, (int(new.sum()), 2))
        hold[new] = rng.uniform(1.0, 6.0, int(new.sum()))
        acts.append(act.copy())
        obs, *_ = env.step(act)
        rec.append(obs.copy())
    env.close()
    return physical_observations(np.array(rec), names, f), names, f


def _lag_fit(runs, names):
    """(a, g, c_ratio, torque_limit, one-step relative residual) of the lag model."""
    i = {o: names.index(o) for o in names}
    X, Y, sat = [], [], []
    for rec in runs:
        for s in ("port", "stbd"):
            w = rec[:, :, i[f"engine_speed_{s}"]]
            qe = rec[:, :, i[f"brake_power_{s}"]] / w
            qp = rec[:, :, i[f"shaft_torque_{s}"]]
            m = rec[:, :, i[f"machine_torque_{s}"]]
            rack = rec[:, :, i[f"fuel_rack_{s}"]]
            free = (rack[:-1] < 0.998) & (rack[1:] < 0.998)
            X.append(np.stack([qe[:-1][free], qp[1:][free], m[1:][free],
                               np.ones(int(free.sum()))], 1))
            Y.append(qe[1:][free])
            sat.append(qe[rack >= 0.999])
    X, Y = np.concatenate(X), np.concatenate(Y)
    theta, *_ = np.linalg.lstsq(X, Y, rcond=None)
    a, b, c, _ = theta
    res = Y - X @ theta
    change = Y - X[:, 0]
    sat = np.concatenate(sat)
    limit = float(np.median(sat)) if sat.size else float(np.max(Y))
    return float(a), float(b / (1 - a)), float(-c / (1 - a)), limit, \
        float(np.std(res) / np.std(change))


def _predictor(runs, names, lags, preview_lags, horizon, alpha, preview, lam=1e-2):
    """Fit a :class:`LinearPredictor` on the first half of each run; skill on the second."""
    i = {o: names.index(o) for o in names}
    feats, targets, half = [], [], []
    proto = LinearPredictor(lags, preview_lags, np.zeros(1), np.ones(1), np.zeros(horizon),
                            np.zeros((1, horizon)))
    for rec in runs:
        n_steps, n = rec.shape[:2]
        qe = np.stack([rec[:, :, i[f"brake_power_{s}"]] / rec[:, :, i[f"engine_speed_{s}"]]
                       for s in ("port", "stbd")], 2)
        qp = np.stack([rec[:, :, i[f"shaft_torque_{s}"]] for s in ("port", "stbd")], 2)
        pv = (np.stack([rec[:, :, i[f"wave_preview_{d:g}m"]] for d in preview], 2)
              if preview_lags else np.zeros((n_steps, n, len(preview))))
        tr = Tracker(n, len(preview), proto, alpha)
        start = np.ones(n, bool)
        for k in range(n_steps - horizon):
            tr.update(qe[k], qp[k], pv[k], start)
            start[:] = False
            if k < max(lags, preview_lags, 20):
                continue
            f = tr.features()                                  # (n, 2, nf)
            y = np.stack([qp[k + j] for j in range(1, horizon + 1)], -1) \
                - tr.qp_mean[:, :, None]                        # (n, 2, N)
            feats.append(f.reshape(-1, f.shape[-1]))
            targets.append(y.reshape(-1, horizon))
            half.append(np.full(2 * n, k < (n_steps - horizon) // 2))
    F, Y, H = np.concatenate(feats), np.concatenate(targets), np.concatenate(half)

    def fit(F, Y):
        mu, sd = F.mean(0), F.std(0) + 1e-9
        Fs = (F - mu) / sd
        ym = Y.mean(0)
        G = np.linalg.solve(Fs.T @ Fs + lam * len(Fs) * np.eye(Fs.shape[1]), Fs.T @ (Y - ym))
        return LinearPredictor(lags, preview_lags, mu, sd, ym, G)

    held = fit(F[H], Y[H])
    err = Y[~H] - held.predict(F[~H])
    skill = 1.0 - (err ** 2).mean(0) / ((Y[~H] - Y[~H].mean(0)) ** 2).mean(0)
    return fit(F, Y), skill


def identify(out: str | Path | None = None, *, seeds=(11, 12), duration: float = 900.0,
             excite: float = 0.3, horizon: int = 20, lags: int = 4, preview_lags: int = 20,
             preview=DEFAULT_PREVIEW, progress: bool = True, **weights) -> Path:
    """Run the identification and write ``mpc.yaml`` and the predictors into ``out``.

    ``weights`` set the MPC's weights (``weight_rate``, ``weight_limit``, ``weight_soc``,
    ``soc_margin``, ``mean_time_constant``, ``blend_time_constant``; defaults below).
    """
    from physics.atomic import atomic_write_text

    out = Path(out) if out is not None else _config_dir()
    rng = np.random.default_rng(0)
    runs, names = [], None
    points = IDENTIFICATION_POINTS
    if progress:
        from tqdm.auto import tqdm

        points = tqdm(points, desc="identification runs", unit="sea")
    for p in points:
        rec, names, facts = _collect(p, seeds, duration, excite, tuple(preview), rng)
        runs.append(rec)
    a, g, ratio, limit, resid = _lag_fit(runs, list(names))
    w = {"weight_rate": 0.002, "weight_limit": 0.2, "weight_soc": 4.0e6, "soc_margin": 0.03,
         "mean_time_constant": 120.0, "blend_time_constant": 60.0}
    w.update(weights)
    alpha = min(1.0, facts.control_interval / w["mean_time_constant"])
    pred, skill = _predictor(runs, list(names), lags, 0, horizon, alpha, tuple(preview))
    pred_p, skill_p = _predictor(runs, list(names), lags, preview_lags, horizon, alpha,
                                 tuple(preview))
    pred.save(out / PREDICTOR_FILES[0])
    pred_p.save(out / PREDICTOR_FILES[1])
    pts = ", ".join(f"({h:g} m, {t:g} s, {d:g} deg, {v:g} kn)" for h, t, d, v in
                    IDENTIFICATION_POINTS)
    sk = " ".join(f"{x:.2f}" for x in skill[[0, 1, 3, 7, 11, horizon - 1]])
    skp = " ".join(f"{x:.2f}" for x in skill_p[[0, 1, 3, 7, 11, horizon - 1]])
    text = (
        "# The MPC's control model, identified by `shipsim tune mpc`\n"
        "# (agents/baselines/mpc_model.py) from env runs with the PI governor and a random\n"
        f"# machine torque (+-{excite:g} of its rating) on training seeds {list(seeds)},\n"
        f"# {duration:g} s at {pts}.\n"
        f"# Lag model: one-step residual {resid:.3f} of the engine-torque change; fitted\n"
        f"# machine torque ratio {ratio:.3f} (the machine's speed ratio: "
        f"{facts.machine_speed_ratio:.3f}).\n"
        "# Predictor skill (1 - residual / variance, held-out half) at 1, 2, 4, 8, 12 and\n"
        f"# {horizon} steps ahead: history only {sk}; with the wave radar {skp}.\n"
        "# The weights are the defaults of identify(), chosen by a search on training seeds\n"
        "# (docs/experiments.md).\n"
        f"horizon: {horizon}             # steps of {facts.control_interval:g} s\n"
        f"lag: {a:.6g}\n"
        f"load_gain: {g:.6g}\n"
        f"torque_limit: {limit:.6g}     # N m, engine torque at the rack stop\n"
        f"weight_rate: {w['weight_rate']:g}\n"
        f"weight_limit: {w['weight_limit']:g}\n"
        f"weight_soc: {w['weight_soc']:g}\n"
        f"soc_margin: {w['soc_margin']:g}\n"
        f"mean_time_constant: {w['mean_time_constant']:g}   # s\n"
        f"blend_time_constant: {w['blend_time_constant']:g}   # s\n"
        f"preview: [{', '.join(f'{d:g}' for d in preview)}]   # m ahead of the bow\n")
    return atomic_write_text(out / "mpc.yaml", text)
