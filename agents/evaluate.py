"""Comparing policies on the same held-out seas (``shipsim evaluate``).

:func:`evaluate_policies` runs every policy (the PI-governor baseline ``pi``, the rule-based
``peak_shaving``, and trained policies by folder or shipped name) on the same scenarios and
the same reset seeds, one native vector env of all seeds per policy and scenario, and measures
per seed (after ``warmup`` seconds, which leave out the start of the wave train):

==========================  =====  =======================================================
metric                      unit   definition
==========================  =====  =======================================================
power_std_port / _stbd      MW     standard deviation of the engine brake power
power_mean_port / _stbd     MW     mean brake power
fuel                        kg     fuel burnt by both engines
fuel_equivalent             kg     fuel + the fuel equivalent of the battery's terminal
                                   energy (physics.hybrid.fuel_equivalent, the reward's
                                   definition: drawn x calm SFOC / eta_gen, stored x calm
                                   SFOC x eta_motor)
rpm_std_port / _stbd        rpm    standard deviation of the engine speed
soc_min / soc_max           -      extremes of the battery state of charge
soc_range                   -      soc_max - soc_min
above_mcr                   %      share of the control instants with an engine above MCR
violations                  -      control instants of the whole episode (warm-up
                                   included) with an engine above its overload
                                   limit (110 % MCR, ISO 3046-1), machine torque curtailed
                                   (> 1 % of its rating), the SOC outside its limits, or a
                                   terminating plant failure
mean_speed                  kn     mean ship speed
max_roll                    deg    largest roll angle (absolute)
==========================  =====  =======================================================

and over the seeds the mean and the 95 % confidence interval of the mean (Student t), and for
every policy its paired change of the brake-power standard deviation against the first policy
(``power_std_change``, %, the per-seed ratio - 1). The seeds are *held out*: training resets its
ships with the training seed (and evaluation during training with ``eval.seed``); every reset
seed draws a 63-bit sea seed from its own generator, so the evaluation seas are realisations
never trained on.

All policies see the same plant and the same machine sizing: the scenario's machines (rated
at 15 % of the engine MCR in the reference plant), and the evaluation's fidelity and settling
(default: the env defaults, ``ship_env.TRAINING_FIDELITY``). A trained policy runs with every
other setting of the env it was trained with (from its ``policy.yaml``: observations, action
mode, what an action of 1 means (``max_machine_torque``, ``machine_action``,
``available_speed_margin``, ``max_setpoint_offset``), control interval, reward); the
baselines with the env defaults.

The engines of the reference plant run at 102.7 % MCR in calm water at the 24 kn setting
(12.33 MW, with the 0.5 MW hotel share each shaft generator carries) and, in Hs 6.5 m head
seas, above MCR most of the time for every policy (the added
resistance loads the screws at constant rpm); ``above_mcr`` reports that, while
``violations`` counts the ISO 3046-1 overload limit of 110 % MCR (overload time budgets are
not modelled).
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from physics.atomic import atomic_write_text, save_figure
from physics.constants import KNOT, RPM
from physics.limits import check_duration, check_seed

__all__ = ["EVAL_SCENARIOS", "PolicySpec", "policy_spec", "unique_labels", "run_episodes",
           "episode_metrics", "summarise", "evaluate_policies", "write_tables",
           "comparison_figures", "METRICS"]

EVAL_SCENARIOS = {
    "head_hs6.5": "scenarios/head_hs6.5.yaml",
    "head_hs3.25": "scenarios/head_hs3.25.yaml",
    "parametric_roll": "scenarios/parametric_roll.yaml",
}
"""Short names of the evaluation scenarios."""

METRICS = {  # name: (unit, description)
    "power_std_port": ("MW", "std of brake power, port"),
    "power_std_stbd": ("MW", "std of brake power, starboard"),
    "power_mean_port": ("MW", "mean brake power, port"),
    "power_mean_stbd": ("MW", "mean brake power, starboard"),
    "fuel": ("kg", "fuel burnt, both engines"),
    "fuel_equivalent": ("kg", "fuel + fuel equivalent of battery energy drawn or stored"),
    "rpm_std_port": ("rpm", "std of engine speed, port"),
    "rpm_std_stbd": ("rpm", "std of engine speed, starboard"),
    "soc_start": ("-", "SOC at the start"),
    "soc_end": ("-", "SOC at the end"),
    "soc_change": ("-", "SOC at the end - at the start"),
    "soc_min": ("-", "lowest SOC"),
    "soc_max": ("-", "highest SOC"),
    "soc_range": ("-", "SOC range"),
    "soc_limit_touched": ("-", "1: the SOC came within 0.005 of a battery limit"),
    "charge_sustained": ("-", "1: the end SOC within +-0.05 of the start, no limit touched, "
                              "the episode not ended early"),
    "ended_early": ("-", "1: the episode ended before its duration (see end_status)"),
    "end_status": ("-", "the plant's status code where it ended early (1 capsize, ...: "
                        "physics.plant.layout.STATUS_NAMES; 0 an env termination, or no "
                        "early end)"),
    "above_mcr": ("%", "share of time with an engine above MCR"),
    "violations": ("-", "control instants with a limit violated (whole episode)"),
    "over_limit": ("-", "of which an engine above 110 % MCR"),
    "curtailed": ("-", "of which machine torque curtailed"),
    "soc_out": ("-", "of which SOC outside its limits"),
    "mean_speed": ("kn", "mean ship speed"),
    "max_roll": ("deg", "largest roll angle"),
    "power_std_change": ("%", "paired change of brake-power std vs the first policy"),
    "fuel_equivalent_change": ("kg", "paired change of fuel_equivalent vs the first policy"),
    "hindsight_share": ("%", "share of the hindsight bound's power_std_change (100: as good "
                             "as the bound; - without a hindsight row)"),
}
"""The table's metrics (see the module docstring)."""

PAIRED_METRICS = ("power_std_change", "fuel_equivalent_change", "hindsight_share")
"""The metrics of a policy against the others of its run (the rest are of its own episodes)."""
EPISODE_METRICS = tuple(name for name in METRICS if name not in PAIRED_METRICS)
"""What :func:`episode_metrics` returns for a policy's episodes alone."""

OVERLOAD_LIMIT = 1.1
"""Engine overload limit of the violation count, a share of MCR (110 %, ISO 3046-1)."""
CHARGE_TOLERANCE = 0.05
"""A voyage is charge-sustaining when its end SOC is within this of its start SOC [-] ..."""
SOC_LIMIT_MARGIN = 0.005
"""... and its SOC never comes within this of the battery's limits [-]."""
DEFAULT_WARMUP = 60.0
"""Time at the start of an episode left out of its statistics [s] (the plant settling)."""
DEFAULT_DURATION = 3600.0
"""Episode length of an evaluation [s]: a voyage hour, long enough that a policy cannot win by
filling or emptying the battery (:data:`CHARGE_TOLERANCE`)."""

HISTORY_INFOS = {
    "time": ("time",),
    "power": ("brake_power_port", "brake_power_stbd"),
    "speed": ("engine_speed_port", "engine_speed_stbd"),
    "soc": ("soc",),
    "ship_speed": ("ship_speed",),
    "roll": ("roll",),
}
"""The histories of :func:`run_episodes` read from the env's infos (:data:`ship_env.infos.INFOS`,
whose units they keep): history key -> info entries (two: port, starboard)."""


EVALUATION_ENV_FIELDS = ("scenario", "episode_length", "fidelity", "hs_range", "domain",
                         "terminate_on_soc", "settle", "history")
"""Env settings the evaluation sets alike for every policy (the sea, with no randomisation of
it or of the initial SOC, the plant's fidelity and settling, the episode); a trained policy
keeps every other setting of its training env (what its actions mean, what it observes, its
reward)."""


@dataclass
class PolicySpec:
    """A policy to evaluate: its label, how to build it for a vector env, its env settings."""

    label: str
    factory: Any                 # callable(venv) -> object with predict(obs, ...)
    env: dict[str, Any]          # env keyword arguments of the policy (observations, ...)
    source: Path | None = None   # a trained policy's folder (None: a baseline)
    prepare: Any = None          # callable(scenario, seeds, duration, fidelity, settle) ->
    #                              policy, for a policy made for the episodes (hindsight)


PEAK_SHAVING_CONFIG = "baselines/peak_shaving.yaml"
"""The tuned peak-shaving parameters (``shipsim tune peak-shaving``), in the configs folder."""


def peak_shaving_parameters():
    """The parameters ``peak_shaving`` runs with: the tuned ones of :data:`PEAK_SHAVING_CONFIG`.

    Returns an :class:`agents.baselines.tuning.PeakShavingConfig`.
    """
    from agents.baselines.tuning import PeakShavingConfig
    from physics.config.loader import load

    return load(PeakShavingConfig, PEAK_SHAVING_CONFIG)


def policy_spec(token: str) -> PolicySpec:
    """A policy by its token.

    ``pi``, ``peak_shaving``, ``mpc`` and ``mpc_preview`` (:mod:`agents.baselines.mpc`),
    ``hindsight`` (the achievable row: the machine torques learnt on the episodes' own seas by
    :func:`agents.bounds.hindsight_actions`, replayed open loop), or a trained policy (folder
    or shipped name).
    """
    from agents.baselines import PeakShavingPolicy, PIGovernorPolicy

    if token == "pi":
        return PolicySpec("PI governor", lambda v: PIGovernorPolicy(v.single_action_space),
                          {"action_mode": "pto_pti"})
    if token in ("peak_shaving", "peak-shaving"):
        kw = dataclasses.asdict(peak_shaving_parameters())
        return PolicySpec("peak shaving", lambda v: PeakShavingPolicy.from_env(v, **kw),
                          {"action_mode": "pto_pti"})
    if token == "hindsight":
        from agents.bounds import ReplayPolicy, hindsight_actions

        def prepare(scenario, seeds, duration, fidelity, settle):
            return ReplayPolicy(hindsight_actions(scenario, seeds, duration,
                                                  fidelity=fidelity, settle=settle).actions)

        return PolicySpec("hindsight", None, {"action_mode": "pto_pti"}, prepare=prepare)
    if token in ("mpc", "mpc_preview"):
        from agents.baselines.mpc import MPCPolicy, mpc_observations
        from agents.baselines.mpc_model import load_mpc

        preview = token == "mpc_preview"
        env = {"action_mode": "pto_pti", "observations": list(mpc_observations())}
        if preview:
            env["wave_preview"] = list(load_mpc()[0].preview)
        return PolicySpec("MPC with preview" if preview else "MPC",
                          lambda v: MPCPolicy.from_env(v, preview=preview), env)
    from agents.policy import TrainedPolicy

    try:
        pol = TrainedPolicy(token)
    except FileNotFoundError as exc:
        raise FileNotFoundError(f"{exc}; baselines: pi, peak_shaving") from None
    e = pol.env_config
    env = {f.name: getattr(e, f.name) for f in dataclasses.fields(e)
           if f.name not in EVALUATION_ENV_FIELDS}
    if "residual" in pol.meta:
        from agents.residual import ResidualPolicy

        return PolicySpec(pol.name, lambda v: ResidualPolicy(pol, v), env,
                          source=Path(pol.path).resolve())
    return PolicySpec(pol.name, lambda v: pol, env, source=Path(pol.path).resolve())


def check_scenarios(scenarios: Sequence[str]) -> list[str]:
    """The scenario YAML paths of ``scenarios``, each checked to load.

    ``scenarios`` are short names of :data:`EVAL_SCENARIOS` or paths; an unknown name is a
    ValueError listing the short names.
    """
    from physics.config.base import ConfigError
    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig

    paths = []
    for sc in scenarios:
        path = EVAL_SCENARIOS.get(sc, sc)
        try:
            load(ScenarioConfig, path)
        except ConfigError as exc:
            if sc in EVAL_SCENARIOS or str(sc).endswith((".yaml", ".yml")):
                raise
            raise ValueError(f"scenario {sc!r}: not a scenario name or YAML file; names: "
                             f"{', '.join(EVAL_SCENARIOS)} (or a path such as "
                             "scenarios/head_hs6.5_20kn.yaml)") from exc
        paths.append(path)
    return paths


def unique_labels(specs: Sequence[PolicySpec]) -> list[str]:
    """The policies' labels, made unique where trained policies share a ``name``.

    A run's ``best/`` and ``final/`` have the same ``name`` in their ``policy.yaml``; such
    labels get the folder, ``"name (best)"``, or as many trailing parts of the folder's path
    as it takes to tell them apart (``"name (run_a/best)"``).

    Raises
    ------
    ValueError
        If a policy is given twice (the same baseline, or the same folder).
    """
    labels = [s.label for s in specs]
    for label in set(labels):
        group = [i for i, lab in enumerate(labels) if lab == label]
        if len(group) < 2:
            continue
        sources = [specs[i].source for i in group]
        if any(src is None for src in sources) or len(set(sources)) < len(sources):
            raise ValueError(f"policies: {label!r} is given twice; give each policy once")
        depth = 1
        while len({src.parts[-depth:] for src in sources}) < len(sources):
            depth += 1
        for i, src in zip(group, sources, strict=True):
            labels[i] = f"{label} ({'/'.join(src.parts[-depth:])})"
    if len(set(labels)) != len(labels):
        raise ValueError(f"policies have repeated labels {labels}; give each policy once")
    return labels


def _interval(spec: PolicySpec) -> float:
    """Control interval of a policy's env [s] (the env default when it sets none)."""
    from ship_env.config import EnvConfig

    return float(spec.env.get("control_interval") or EnvConfig().control_interval)



def run_episodes(spec: PolicySpec, scenario: str, seeds: Sequence[int], duration: float, *,
                 parallel: bool = False, fidelity=None, settle: float | None = None,
                 progress=None) -> dict[str, np.ndarray]:
    """Time histories of ``spec`` on ``scenario``, one ship per seed, ``duration`` s each.

    Returns arrays (n_steps, n_seeds[, 2]) at the control instants: ``time`` [s], ``power``
    [W], ``speed`` (engine) [rad/s], ``soc``, ``ship_speed`` [m/s], ``roll`` [rad], ``fuel``
    [kg per interval], ``fuel_eq`` [kg per interval], ``above_mcr`` and ``violation`` (bool),
    ``alive`` (bool), ``terminated`` (n_seeds,) bool: the episode ended early (plant
    failure, or the SOC limits with ``terminate_on_soc``), and ``end_status`` (n_seeds,): the
    plant's status code at that end (``physics.plant.layout.STATUS_NAMES``; 0 otherwise).
    Once a ship's episode has ended (``alive`` False: the rows after its terminating step)
    nothing more is recorded for it: ``time``, ``power``, ``speed``, ``soc``, ``ship_speed``
    and ``roll`` are NaN there, the fuel 0 and the flags False (the vector env resets the ship
    and runs a new episode, which is not part of the evaluation). ``fidelity`` and ``settle``
    set the plant (None: the env defaults), the same for every policy; the policy's own env
    settings do not change them.
    """
    import sys

    from ship_env.vector import ShipPropulsionVectorEnv

    if "torch" in sys.modules:
        # the policies' networks are small: one thread is ~20 x faster per call than two
        # competing with the plant (measured 0.42 against 8.9 ms for a 3-ship batch)
        sys.modules["torch"].set_num_threads(1)
    env = dict(spec.env)
    env["fidelity"] = fidelity        # None: the env default, for every policy
    env["settle"] = settle
    check_duration(duration)
    n_steps = int(round(duration / _interval(spec)))
    if n_steps < 2:
        raise ValueError(f"duration = {duration} s is shorter than two control intervals")
    seeds = [check_seed(s) for s in seeds]
    from physics.memory import check_memory

    # about 20 recorded values per ship and control interval (the histories below)
    check_memory(20.0 * 8 * n_steps * len(seeds), f"an evaluation of {len(seeds)} seeds x "
                                                  f"{duration:g} s")
    venv = ShipPropulsionVectorEnv(len(seeds), scenario=scenario, parallel=parallel,
                                   max_episode_steps=n_steps + 1, **{k: v for k, v in
                                                                     env.items()
                                                                     if v is not None})
    p_mcr = venv.plant_facts.rated_power
    p_limit = OVERLOAD_LIMIT * p_mcr
    if spec.prepare is not None:
        policy = spec.prepare(scenario, seeds, duration, fidelity, settle)
    else:
        policy = spec.factory(venv)
    obs, info0 = venv.reset(seed=seeds)
    n = len(seeds)
    h = {k: np.zeros((n_steps, n, 2)) for k in ("power", "speed")}
    h.update({k: np.zeros((n_steps, n)) for k in ("time", "soc", "ship_speed", "roll", "fuel",
                                                   "fuel_eq")})
    h["violation"] = np.zeros((n_steps, n), bool)
    h["above_mcr"] = np.zeros((n_steps, n), bool)
    for key in ("over_limit", "curtailed", "soc_out"):
        h[key] = np.zeros((n_steps, n), bool)
    h["alive"] = np.zeros((n_steps, n), bool)
    ended = np.zeros(n, bool)
    end_status = np.zeros(n)
    start = np.ones(n, bool)
    for k in range(n_steps):
        action, _ = policy.predict(obs, episode_start=start) if start.any() \
            else policy.predict(obs)
        start[:] = False
        obs, _, term, _, info = venv.step(action)
        alive = ~ended
        h["alive"][k] = alive
        for key, names in HISTORY_INFOS.items():
            h[key][k] = info[names[0]] if len(names) == 1 else \
                np.stack([info[nm] for nm in names], axis=1)
        if ended.any():     # the ended ships run a new episode: not recorded
            for key in _MASKED:
                h[key][k, ended] = np.nan
        h["fuel"][k] = np.where(alive, info["fuel_kg"], 0.0)
        h["fuel_eq"][k] = h["fuel"][k] + np.where(alive, info["battery_fuel_kg"], 0.0)
        pk = h["power"][k]
        h["above_mcr"][k] = alive & (pk.max(axis=1) > p_mcr)
        h["over_limit"][k] = alive & (pk.max(axis=1) > p_limit)
        h["curtailed"][k] = alive & (info["curtailment"] > 0.01)
        h["soc_out"][k] = alive & info["soc_out_of_range"]
        h["violation"][k] = h["over_limit"][k] | h["curtailed"][k] | h["soc_out"][k] \
            | (alive & term)
        stops = alive & term
        if stops.any():
            end_status[stops] = np.asarray(info["status"], float)[stops]
        ended |= term
        if progress is not None:
            progress(1)
    venv.close()
    h["terminated"] = ended
    h["end_status"] = end_status
    h["soc_start"] = np.asarray(info0["soc"], float).copy()
    h["soc_limits"] = np.array(venv.plant_facts.soc_limits)
    return h


def episode_metrics(h: dict[str, np.ndarray], warmup: float) -> dict[str, np.ndarray]:
    """Per-seed metrics (see :data:`METRICS`) of the histories of :func:`run_episodes`.

    ``warmup`` [s]: the statistics use the control instants from ``warmup`` on. A ship whose
    episode ended early contributes its instants up to its end only (``h["alive"]``); where
    fewer than two of them are left after ``warmup``, its statistics are NaN (its violation
    counts, over the whole episode, remain).

    Raises
    ------
    ValueError
        If ``warmup`` leaves fewer than two instants of the longest episode.
    """
    t_all = h["time"]
    n_steps, n = t_all.shape
    alive = h.get("alive")
    if alive is None:
        alive = np.ones((n_steps, n), bool)
    n_alive = alive.sum(axis=0)
    ref = int(np.argmax(n_alive))           # the longest episode: the time axis
    t = t_all[:n_alive[ref], ref]
    k0 = int(np.searchsorted(t, warmup - 1e-9))
    if not 0 <= k0 < t.shape[0] - 1:
        raise ValueError(f"warmup = {warmup} s leaves fewer than two samples of the "
                         f"{t[-1]:.0f} s episodes")
    m = _statistics(h, k0, slice(None))
    for i in np.flatnonzero(n_alive < n_steps):
        # an episode ended early: its statistics over its own instants from k0 to its end
        rows = np.arange(k0, n_alive[i])
        if rows.shape[0] < 2:
            for name in _STATISTICS:
                m[name][i] = np.nan
            continue
        mi = _statistics({key: h[key][:, i:i + 1] for key in (*_MASKED, "fuel", "fuel_eq",
                                                                "above_mcr")}, 0, rows)
        for name in _STATISTICS:
            m[name][i] = mi[name][0]
    m.update(_charge(h, alive, n_alive))
    m["violations"] = h["violation"].sum(axis=0).astype(float)
    m["over_limit"] = h["over_limit"].sum(axis=0).astype(float)
    m["curtailed"] = h["curtailed"].sum(axis=0).astype(float)
    m["soc_out"] = h["soc_out"].sum(axis=0).astype(float)
    m["ended_early"] = np.asarray(h["terminated"], float)
    m["end_status"] = np.asarray(h["end_status"], float)
    return {name: m[name] for name in EPISODE_METRICS}


def _charge(h: dict[str, np.ndarray], alive: np.ndarray,
            n_alive: np.ndarray) -> dict[str, np.ndarray]:
    """The charge metrics over the whole episode: start, end, change, limit touched, sustained.

    ``alive`` (n_steps, n) marks each ship's own episode, ``n_alive`` its length. An episode
    that ended early is not charge-sustaining.
    """
    start = h["soc_start"]
    end = h["soc"][np.maximum(n_alive - 1, 0), np.arange(n_alive.shape[0])]
    lo, hi = h["soc_limits"]
    soc = np.where(alive, h["soc"], np.nan)
    with np.errstate(invalid="ignore"):
        touched = np.any((soc <= lo + SOC_LIMIT_MARGIN) | (soc >= hi - SOC_LIMIT_MARGIN),
                         axis=0)
    sustained = (np.abs(end - start) <= CHARGE_TOLERANCE) & ~touched & ~h["terminated"]
    return {"soc_start": start, "soc_end": end, "soc_change": end - start,
            "soc_limit_touched": touched.astype(float),
            "charge_sustained": sustained.astype(float)}


_MASKED = tuple(HISTORY_INFOS)
"""Histories of :func:`run_episodes` that are NaN after a ship's episode has ended."""

_STATISTICS = ("power_std_port", "power_std_stbd", "power_mean_port", "power_mean_stbd",
               "fuel", "fuel_equivalent", "rpm_std_port", "rpm_std_stbd", "soc_min",
               "soc_max", "soc_range", "above_mcr", "mean_speed", "max_roll")
"""The metrics taken over the instants after the warm-up (the others count the episode)."""


def _statistics(h: dict[str, np.ndarray], k0: int, rows) -> dict[str, np.ndarray]:
    """The :data:`_STATISTICS` per seed over the rows ``k0:`` of ``h``, then ``rows`` of them."""
    def sel(key):
        return h[key][k0:][rows]

    p = sel("power") / 1e6
    rpm = sel("speed") / RPM
    soc = sel("soc")
    return {
        "power_std_port": p[:, :, 0].std(axis=0), "power_std_stbd": p[:, :, 1].std(axis=0),
        "power_mean_port": p[:, :, 0].mean(axis=0), "power_mean_stbd": p[:, :, 1].mean(axis=0),
        "fuel": sel("fuel").sum(axis=0), "fuel_equivalent": sel("fuel_eq").sum(axis=0),
        "rpm_std_port": rpm[:, :, 0].std(axis=0), "rpm_std_stbd": rpm[:, :, 1].std(axis=0),
        "soc_min": soc.min(axis=0), "soc_max": soc.max(axis=0),
        "soc_range": soc.max(axis=0) - soc.min(axis=0),
        "above_mcr": 100.0 * sel("above_mcr").mean(axis=0),
        "mean_speed": sel("ship_speed").mean(axis=0) / KNOT,
        "max_roll": np.degrees(np.abs(sel("roll")).max(axis=0)),
    }


def _t95(n: int) -> float:
    from scipy.stats import t

    return float(t.ppf(0.975, n - 1)) if n > 1 else math.nan


def summarise(values: np.ndarray) -> tuple[float, float, float]:
    """(mean, low, high): the mean over seeds and its 95 % confidence interval (Student t)."""
    v = np.asarray(values, float)
    n = v.shape[0]
    mean = float(v.mean())
    if n < 2:
        return mean, math.nan, math.nan
    half = _t95(n) * float(v.std(ddof=1)) / math.sqrt(n)
    return mean, mean - half, mean + half


def _paired_metrics(per_seed, sc: str, labels, n_seeds: int) -> None:
    """Add the changes against the first policy and the hindsight share to every policy."""
    base = per_seed[(sc, labels[0])]
    base_std = 0.5 * (base["power_std_port"] + base["power_std_stbd"])
    for lab in labels:
        m = per_seed[(sc, lab)]
        std = 0.5 * (m["power_std_port"] + m["power_std_stbd"])
        m["power_std_change"] = 100.0 * (std / base_std - 1.0)
        m["fuel_equivalent_change"] = m["fuel_equivalent"] - base["fuel_equivalent"]
    bound = per_seed.get((sc, HINDSIGHT_LABEL))
    for lab in labels:
        m = per_seed[(sc, lab)]
        with np.errstate(divide="ignore", invalid="ignore"):
            m["hindsight_share"] = (100.0 * m["power_std_change"] / bound["power_std_change"]
                                    if bound is not None else np.full(n_seeds, np.nan))


def evaluate_policies(policies: Sequence[str], scenarios: Sequence[str], seeds: Sequence[int],
                      *, duration: float = DEFAULT_DURATION, warmup: float = DEFAULT_WARMUP,
                      parallel: bool = False, fidelity=None, settle: float | None = None,
                      progress: bool = True, keep_histories: bool = True) -> dict[str, Any]:
    """Run every policy on every scenario and seed (see the module docstring).

    ``scenarios`` are short names of :data:`EVAL_SCENARIOS` or scenario YAML paths;
    ``seeds`` reset seeds in [0, 2**32); ``duration`` and ``warmup`` in s. Trained policies
    that share a ``name`` are labelled with their folder (:func:`unique_labels`).
    Returns ``{"per_seed": {(scenario, label): {metric: array}}, "rows": [...],
    "histories": {(scenario, label): dict}, "seeds": [...], "labels": [...]}``.
    """
    specs = [policy_spec(p) for p in policies]
    labels = unique_labels(specs)
    specs = [dataclasses.replace(s, label=lab) for s, lab in zip(specs, labels, strict=True)]
    check_scenarios(scenarios)
    seeds = [check_seed(s) for s in seeds]
    if not seeds:
        raise ValueError("seeds: at least one seed is needed")
    check_duration(duration)
    if not (isinstance(warmup, int | float | np.number) and 0.0 <= warmup < duration):
        raise ValueError(f"warmup = {warmup!r} s; allowed: 0 <= warmup < duration "
                         f"({duration} s)")
    bar = None
    if progress:
        from tqdm.auto import tqdm

        n_total = len(scenarios) * sum(int(round(duration / _interval(s))) for s in specs)
        bar = tqdm(total=n_total, desc="evaluate", unit="step", leave=False)
    per_seed, hists, rows = {}, {}, []
    for sc in scenarios:
        path = EVAL_SCENARIOS.get(sc, sc)
        for spec in specs:
            if bar is not None:
                bar.set_postfix_str(f"{sc}: {spec.label}")
            h = run_episodes(spec, path, seeds, duration, parallel=parallel, fidelity=fidelity,
                             settle=settle, progress=None if bar is None else bar.update)
            per_seed[(sc, spec.label)] = episode_metrics(h, warmup)
            if keep_histories:
                hists[(sc, spec.label)] = h
        _paired_metrics(per_seed, sc, labels, len(seeds))
        for spec in specs:
            m = per_seed[(sc, spec.label)]
            for name in METRICS:
                mean, lo, hi = summarise(m[name])
                rows.append({"scenario": sc, "policy": spec.label, "metric": name,
                             "unit": METRICS[name][0], "mean": mean, "ci_low": lo,
                             "ci_high": hi, "n_seeds": len(seeds)})
    if bar is not None:
        bar.close()
    return {"per_seed": per_seed, "rows": rows, "histories": hists, "seeds": seeds,
            "labels": labels, "scenarios": list(scenarios), "duration": duration,
            "warmup": warmup}


def _fmt(x: float) -> str:
    if not math.isfinite(x):
        return "-"
    a = abs(x)
    return f"{x:.3f}" if a < 10 else (f"{x:.1f}" if a < 1000 else f"{x:.0f}")


SIGNED_METRICS = frozenset({"power_std_change", "fuel_equivalent_change", "soc_change",
                            "hindsight_share"})
HINDSIGHT_LABEL = "hindsight"
"""The label of the hindsight bound's row (``policy_spec("hindsight")``)."""
"""The metrics that may be negative; every other metric is a quantity >= 0."""


def _interval_text(name: str, row: dict[str, Any]) -> str:
    """A table cell: ``mean [low, high]``, or the mean with a note on the seeds.

    For a quantity >= 0 whose t interval reaches below zero the seeds are too few for an
    interval (the t interval assumes a normal spread, which a non-negative quantity that close
    to zero does not have); one seed has none.
    """
    mean, lo, hi = row["mean"], row["ci_low"], row["ci_high"]
    if name not in SIGNED_METRICS and math.isfinite(lo) and lo < 0.0 <= mean:
        return f"{_fmt(mean)} (n = {row['n_seeds']}: too few seeds for a 95 % interval)"
    if not math.isfinite(lo) and row["n_seeds"] < 2:
        return f"{_fmt(mean)} (n = {row['n_seeds']}: no interval)"
    return f"{_fmt(mean)} [{_fmt(lo)}, {_fmt(hi)}]"


def tick_label(label: str, width: int = 14) -> str:
    """``label`` broken into lines of about ``width`` characters at underscores and spaces.

    Policy names such as ``ppo_pto_pti_head_hs6.5`` are long: side by side under a box plot
    they would overlap.
    """
    name, paren, rest = label.partition(" (")
    lines, line = [], ""
    for part in re.split(r"(?<=[_ ])", name):
        if line and len(line) + len(part) > width:
            lines.append(line)
            line = ""
        line += part
    lines.append(line)
    if paren:
        lines.append("(" + rest)       # a folder suffix of unique_labels on its own line
    return "\n".join(x.strip() for x in lines)


def charge_sustained(result: dict[str, Any], scenario: str, label: str) -> bool:
    """True if ``label`` sustained the charge on every seed of ``scenario``."""
    return bool(np.all(result["per_seed"][(scenario, label)]["charge_sustained"] == 1.0))


def markdown_table(result: dict[str, Any], scenario: str) -> str:
    """The Markdown table of one scenario: a row per metric, a column per policy."""
    labels = result["labels"]
    rows = [r for r in result["rows"] if r["scenario"] == scenario]
    flagged = [lab + (" **(charge not sustained)**" if not charge_sustained(result, scenario, lab)
                      else "") for lab in labels]
    lines = [f"### {scenario}: {len(result['seeds'])} seeds, {result['duration']:.0f} s "
             f"(statistics after {result['warmup']:.0f} s); mean [95 % interval]", "",
             "| metric | unit | " + " | ".join(flagged) + " |",
             "|---|---|" + "---|" * len(labels)]
    for name, (unit, _doc) in METRICS.items():
        cells = []
        for lab in labels:
            r = next(r for r in rows if r["policy"] == lab and r["metric"] == name)
            cells.append(_interval_text(name, r))
        lines.append(f"| {name} | {unit} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_tables(result: dict[str, Any], out: str | Path, stem: str = "evaluation"
                 ) -> list[Path]:
    """Write ``<stem>.csv`` (summary), ``<stem>_per_seed.csv`` and ``<stem>.md``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / f"{stem}.csv", out / f"{stem}_per_seed.csv", out / f"{stem}.md"]
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=list(result["rows"][0]))
    w.writeheader()
    w.writerows(result["rows"])
    atomic_write_text(paths[0], buf.getvalue())
    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    w.writerow(["scenario", "policy", "seed", *METRICS])
    for (sc, lab), m in result["per_seed"].items():
        for i, seed in enumerate(result["seeds"]):
            w.writerow([sc, lab, seed, *(repr(float(m[k][i])) for k in METRICS)])
    atomic_write_text(paths[1], buf.getvalue())
    md = [markdown_table(result, sc) for sc in result["scenarios"]]
    atomic_write_text(paths[2], "\n\n".join(md) + "\n")
    return paths


def file_label(scenario: str) -> str:
    """A scenario as a file-name part.

    A YAML path gives its stem; characters other than letters, digits, '.', '_' and '-' become
    '_' (a path once landed in the figure's name and the write failed after the whole run).
    """
    name = Path(scenario).stem if str(scenario).endswith((".yaml", ".yml")) else str(scenario)
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)[:100] or "scenario"


def comparison_figures(result: dict[str, Any], out: str | Path, stem: str = "evaluation"
                       ) -> list[Path]:
    """Figures per scenario: time histories and distributions of every policy.

    ``<stem>_<scenario>_time.png``: brake power of both engines and SOC of the first seed;
    ``<stem>_<scenario>_distribution.png``: box plots over seeds of the brake-power standard
    deviation, and histograms of the brake-power fluctuation.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    labels = result["labels"]
    for sc in result["scenarios"]:
        hs = [result["histories"].get((sc, lab)) for lab in labels]
        if any(h is None for h in hs):
            continue
        fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
        for lab, h in zip(labels, hs, strict=True):
            t = h["time"][:, 0]
            if not charge_sustained(result, sc, lab):
                lab = f"{lab} (charge not sustained)"
            ax[0].plot(t, h["power"][:, 0, 0] / 1e6, lw=0.8, label=lab)
            ax[1].plot(t, h["power"][:, 0, 1] / 1e6, lw=0.8, label=lab)
            ax[2].plot(t, h["soc"][:, 0], lw=0.8, label=lab)
        ax[0].set_ylabel("port brake power [MW]")
        ax[1].set_ylabel("stbd brake power [MW]")
        ax[2].set_ylabel("SOC [-]")
        ax[2].set_xlabel("time [s]")
        ax[0].legend(loc="upper right", fontsize=8)
        ax[0].set_title(f"{sc}: seed {result['seeds'][0]}")
        for a in ax:
            a.grid(alpha=0.3)
        fig.tight_layout()
        p = out / f"{stem}_{file_label(sc)}_time.png"
        save_figure(fig, p, dpi=110)
        plt.close(fig)
        paths.append(p)
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        data = [0.5 * (result["per_seed"][(sc, lab)]["power_std_port"]
                       + result["per_seed"][(sc, lab)]["power_std_stbd"]) for lab in labels]
        ax[0].boxplot(data, tick_labels=[
            tick_label(lab if charge_sustained(result, sc, lab) else f"{lab}*") for lab in labels])
        if not all(charge_sustained(result, sc, lab) for lab in labels):
            ax[0].set_xlabel("* charge not sustained (end SOC beyond +-0.05 of the start, or "
                             "a SOC limit touched)", fontsize=7)
        ax[0].set_ylabel("brake power std, mean of engines [MW]")
        ax[0].set_title(f"{sc}: {len(result['seeds'])} seeds")
        for lab, h in zip(labels, hs, strict=True):
            t = h["time"][:, 0]
            k0 = int(np.searchsorted(t[np.isfinite(t)], result["warmup"] - 1e-9))
            x = (h["power"][k0:] / 1e6).ravel()
            x = x[np.isfinite(x)]         # the instants after an episode's early end are NaN
            ax[1].hist(x - x.mean(), bins=60, histtype="step", density=True, label=lab)
        ax[1].set_xlabel("brake power - mean [MW] (all seeds, both engines)")
        ax[1].set_ylabel("density")
        ax[1].legend(fontsize=8)
        for a in ax:
            a.grid(alpha=0.3)
        fig.tight_layout()
        p = out / f"{stem}_{file_label(sc)}_distribution.png"
        save_figure(fig, p, dpi=110)
        plt.close(fig)
        paths.append(p)
    return paths
