"""A campaign file: a base scenario, the axes swept over it, the seeds and what to record.

A campaign YAML (shipped ones in ``configs/campaigns``) has the keys of
:class:`CampaignSettings` plus three mappings read here:

``axes``
    ``{config key: [values]}``, swept as a full grid (outer product) with the seeds as the
    last dimension. A key is a dotted path into the base scenario's config
    (:class:`physics.config.ScenarioConfig`: ``sea_state.hs``, ``sea_state.tz``,
    ``sea_state.heading_deg``, ``speed_kn``, ``fidelity.n_components``, ``fidelity.mesh_scale``,
    ``fidelity.engine_model``, ``propulsion...``), or ``policy`` (an ``evaluate`` campaign's
    controllers: ``pi``, ``peak_shaving``, a policy folder or shipped name). Setting
    ``sea_state.tz`` clears the base's ``sea_state.tp`` and the other way round (a sea state
    takes one of them). Each axis is a dimension of the results store named by the key's last
    part (``hs``, ``heading_deg``, ``speed_kn``, ``policy``); two axes may not share that name.
    Every run's scenario is built and validated when the campaign is loaded, so a bad value
    is refused with the key, the value and the allowed range before anything runs.
``criteria``
    ``{statistic: {limit: value, description: text}}``: the operability criteria an
    operability figure marks (a run meets a criterion when its statistic is at most the limit).
``quick``
    Replacements of any of the above (``axes`` replaced axis by axis) for ``--quick``: a small
    variant of the campaign that the tests run.

Two kinds: ``simulate`` runs the coupled :class:`physics.plant.simulator.Simulator` (the PI
governor at the scenario's setting; the seed is the wave seed) and records the statistics of
:mod:`shipsim.campaign.statistics`; ``evaluate`` runs a controller through the env
(:func:`agents.evaluate.run_episodes`, the seed is the reset seed) and records the evaluation's
episode metrics.
"""

from __future__ import annotations

import copy
import dataclasses
import hashlib
import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from physics.config.base import ConfigError, from_mapping, param, short, to_mapping
from physics.config.scenario import FidelityConfig
from physics.limits import MAX_DURATION, SEED_LIMIT

__all__ = ["CampaignSettings", "RecordConfig", "Axis", "Criterion", "Campaign", "Run",
           "load_campaign", "campaign_from_mapping", "KINDS", "FIGURES"]

KINDS = ("simulate", "evaluate")
FIGURES = ("none", "speed_loss_polar", "operability", "weather_matrix")
MAX_RUNS = 100_000
"""Most runs one campaign may hold."""
_SPECIAL_AXES = ("policy",)
_SEA_PERIODS = {"sea_state.tz": "tp", "sea_state.tp": "tz"}


@dataclass(frozen=True)
class RecordConfig:
    """What each run records."""

    statistics: tuple[str, ...] | None = param(
        None, doc="summary statistics per run (null: every statistic of the campaign's kind)")
    time_histories: tuple[str, ...] = param(
        (), doc="simulator variables whose time histories are stored (simulate campaigns; "
                "empty: none)")
    history_interval: float = param(1.0, unit="s", gt=0.0, le=3600.0,
                                    doc="sampling interval of the stored time histories")


@dataclass(frozen=True)
class CampaignSettings:
    """The scalar settings of a campaign (see the module docstring for the mappings)."""

    name: str = param(doc="campaign name (the store's default folder name)")
    base_scenario: str = param(doc="scenario YAML every run starts from (path, or relative "
                                   "to the configs folder)")
    kind: str = param("simulate", choices=KINDS,
                      doc="simulate: the coupled simulator with its governor; evaluate: "
                          "controllers through the env")
    n_seeds: int = param(1, unit="-", ge=1, le=10_000, doc="seeds per grid point")
    first_seed: int = param(0, unit="-", ge=0, lt=SEED_LIMIT,
                            doc="first seed (seed i: first_seed + i)")
    seeds: tuple[int, ...] | None = param(None, unit="-", ge=0, lt=SEED_LIMIT,
                                          doc="explicit seeds instead of n_seeds/first_seed")
    duration: float = param(1800.0, unit="s", gt=0.0, le=MAX_DURATION,
                            doc="simulated time of a run (after the calm-water settling)")
    warmup: float = param(60.0, unit="s", ge=0.0, le=MAX_DURATION,
                          doc="initial time left out of the statistics")
    settle: float | None = param(None, unit="s", ge=0.0, le=3600.0,
                                 doc="calm-water settling before t = 0 (null: 120 s, or 0 s "
                                     "with a setpoint ramp; evaluate: the env's)")
    fidelity: FidelityConfig | None = param(
        None, doc="plant fidelity of every run (null: the base scenario's for simulate, the "
                  "env's training fidelity for evaluate); fidelity.* axes change it per run")
    record: RecordConfig = param(RecordConfig(), doc="what each run records")
    figure: str = param("none", choices=FIGURES,
                        doc="the figure `shipsim campaign` draws from the finished store")
    leave_out_breaking: bool = param(
        False, doc="leave out (and list) the runs whose sea is steeper than the breaking "
                   "limit instead of refusing the campaign")

    def _validate(self) -> None:
        if not self.warmup < self.duration:
            raise ValueError(f"warmup = {self.warmup} s must be shorter than duration = "
                             f"{self.duration} s")
        if self.seeds is not None and len(set(self.seeds)) != len(self.seeds):
            raise ValueError(f"seeds = {short(list(self.seeds))}: give each seed once")
        if self.first_seed + self.n_seeds > SEED_LIMIT:
            raise ValueError("first_seed + n_seeds must be <= 2**32")
        if self.kind == "evaluate" and self.record.time_histories:
            raise ValueError("record.time_histories: only simulate campaigns store time "
                             "histories")

    @property
    def seed_values(self) -> tuple[int, ...]:
        """The seeds of every grid point."""
        if self.seeds is not None:
            return tuple(int(s) for s in self.seeds)
        return tuple(self.first_seed + i for i in range(self.n_seeds))


@dataclass(frozen=True)
class Axis:
    """One swept config key: the store dimension ``name`` over ``values``."""

    key: str
    values: tuple
    name: str


@dataclass(frozen=True)
class Criterion:
    """An operability criterion: ``statistic`` at most ``limit``."""

    statistic: str
    limit: float
    description: str = ""


@dataclass(frozen=True)
class Run:
    """One run of a campaign: its grid index (axes then seed), axis values and seed."""

    index: tuple[int, ...]
    values: dict[str, Any]
    seed: int

    @property
    def id(self) -> str:
        """Stable id, e.g. ``r2-0-1`` (the grid index)."""
        return "r" + "-".join(str(i) for i in self.index)


@dataclass(frozen=True)
class Campaign:
    """A loaded, validated campaign."""

    settings: CampaignSettings
    axes: tuple[Axis, ...]
    criteria: tuple[Criterion, ...] = ()
    file: str | None = None

    @property
    def dims(self) -> tuple[str, ...]:
        """Store dimensions: the axes' names, then ``seed``."""
        return tuple(a.name for a in self.axes) + ("seed",)

    @property
    def shape(self) -> tuple[int, ...]:
        """Runs along each dimension."""
        return tuple(len(a.values) for a in self.axes) + (len(self.settings.seed_values),)

    def runs(self) -> list[Run]:
        """Every run, in grid (C) order."""
        seeds = self.settings.seed_values
        ranges = [range(len(a.values)) for a in self.axes] + [range(len(seeds))]
        out = []
        for idx in itertools.product(*ranges):
            values = {a.key: a.values[i] for a, i in zip(self.axes, idx[:-1], strict=True)}
            out.append(Run(tuple(idx), values, seeds[idx[-1]]))
        return out

    @property
    def policy_axis(self) -> Axis | None:
        """The ``policy`` axis of an evaluate campaign (None if it has none)."""
        return next((a for a in self.axes if a.key == "policy"), None)

    def base(self):
        """The base :class:`~physics.config.ScenarioConfig`."""
        from physics.config.loader import load
        from physics.config.scenario import ScenarioConfig

        return load(ScenarioConfig, self.settings.base_scenario)

    def left_out(self, run: Run, base=None) -> str | None:
        """Why ``run`` is left out, or None.

        With ``leave_out_breaking``, a run whose sea is beyond the breaking limit is left out.
        """
        if not self.settings.leave_out_breaking:
            return None
        import warnings

        from physics.config.sea import check_steepness
        from physics.waves.spectrum import period_ratios

        base = self.base() if base is None else base
        sea = to_mapping(base.sea_state)
        for key, value in run.values.items():
            if key.startswith("sea_state."):
                sea[key.split(".", 1)[1]] = value
                if key in _SEA_PERIODS:
                    sea[_SEA_PERIODS[key]] = None
        hs = float(sea["hs"]) * float(run.values.get("wave_scale", base.wave_scale))
        ratios = period_ratios(sea["gamma"], sea["sigma_a"], sea["sigma_b"])
        tp = sea["tp"] if sea["tp"] is not None else sea["tz"] * ratios["tp_over_tz"]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                check_steepness(hs, tp, run.id)
        except ValueError as exc:
            return str(exc)
        return None

    def scenario(self, run: Run, base=None):
        """The scenario of ``run``: the base with the run's axis values, duration and seed."""
        from physics.config.scenario import ScenarioConfig

        base = self.base() if base is None else base
        data = to_mapping(base)
        s = self.settings
        if s.kind == "simulate" and s.fidelity is not None:
            data["fidelity"] = to_mapping(s.fidelity)
        if s.kind == "evaluate":
            data["fidelity"] = self._evaluate_fidelity_base()
        for key, value in run.values.items():
            if key in _SPECIAL_AXES:
                continue
            _set_path(data, key, value)
            if key in _SEA_PERIODS:
                data["sea_state"][_SEA_PERIODS[key]] = None
        data["duration"] = float(s.duration)
        data["seed"] = int(run.seed)
        data["name"] = f"{s.name}_{run.id}"
        return from_mapping(ScenarioConfig, data, key="scenario")

    def _evaluate_fidelity_base(self) -> dict[str, Any]:
        from ship_env.config import TRAINING_FIDELITY

        fid = self.settings.fidelity if self.settings.fidelity is not None else TRAINING_FIDELITY
        return to_mapping(fid)

    def spec(self, run: Run, base=None) -> dict[str, Any]:
        """The plain-data description of ``run`` a worker executes.

        See :func:`shipsim.campaign.runs.execute_run`.
        """
        from shipsim.campaign.statistics import statistic_names

        s = self.settings
        sc = self.scenario(run, base)
        return {"kind": s.kind, "id": run.id, "scenario": to_mapping(sc), "seed": run.seed,
                "duration": s.duration, "warmup": s.warmup, "settle": s.settle,
                "policy": run.values.get("policy"),
                "fidelity": to_mapping(sc.fidelity) if s.kind == "evaluate" else None,
                "statistics": list(statistic_names(self)),
                "histories": list(s.record.time_histories),
                "history_interval": s.record.history_interval}

    def digest(self) -> str:
        """Hash of everything that changes a run's result (stamped on the store).

        The settings, the axes, the base scenario's content and, for trained policies, the
        hash of their manifests; not the criteria or the figure (drawn from the results).
        """
        data = {"settings": to_mapping(dataclasses.replace(self.settings, figure="none")),
                "axes": [[a.key, list(a.values)] for a in self.axes],
                "base": to_mapping(self.base())}
        pol = self.policy_axis
        if pol is not None:
            from agents.matrix import policy_key

            data["policies"] = [policy_key(p) for p in pol.values]
        text = json.dumps(data, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def _set_path(data: dict[str, Any], key: str, value: Any) -> None:
    """Set the dotted ``key`` of the scenario mapping ``data`` (the key must exist)."""
    parts = key.split(".")
    node = data
    for i, part in enumerate(parts):
        where = ".".join(parts[:i]) or "the scenario"
        if not isinstance(node, dict):
            raise ConfigError(f"axis '{key}': '{where}' is not a config section", key="axes")
        if part not in node:
            known = ", ".join(sorted(node))
            raise ConfigError(f"axis '{key}': '{part}' is not a key of {where} (its keys: "
                              f"{known})", key="axes")
        if i == len(parts) - 1:
            node[part] = value
            return
        if node[part] is None:
            raise ConfigError(f"axis '{key}': section '{'.'.join(parts[:i + 1])}' is null in "
                              "the base scenario; give it in the base scenario first",
                              key="axes")
        node = node[part]


def _axes(raw: Any, kind: str, file) -> tuple[Axis, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, dict):
        raise ConfigError(f"axes: a mapping {{config key: [values]}}, not {short(raw)}",
                          file=file, key="axes")
    axes, names = [], {}
    for key, values in raw.items():
        if not isinstance(key, str) or not key:
            raise ConfigError(f"axis key {short(key)}: a dotted config key", file=file,
                              key="axes")
        if not isinstance(values, list | tuple) or not values:
            raise ConfigError(f"a non-empty list of values, not {short(values)}", file=file,
                              key=f"axes.{key}")
        if any(isinstance(v, dict | list) for v in values):
            raise ConfigError(f"values are numbers or strings, not {short(values)}", file=file,
                              key=f"axes.{key}")
        if len({json.dumps(v) for v in values}) != len(values):
            raise ConfigError(f"give each value once: {short(values)}", file=file,
                              key=f"axes.{key}")
        if key == "policy" and kind != "evaluate":
            raise ConfigError("a policy axis needs kind: evaluate", file=file, key="axes.policy")
        if key == "seed":
            raise ConfigError("the seeds are not an axis: give n_seeds/first_seed or seeds",
                              file=file, key="axes.seed")
        name = key.rsplit(".", 1)[-1]
        if name in names or name == "seed":
            raise ConfigError(f"axes '{names.get(name, 'seed')}' and '{key}' would share the "
                              f"store dimension '{name}'", file=file, key="axes")
        names[name] = key
        axes.append(Axis(key, tuple(values), name))
    return tuple(axes)


def _criteria(raw: Any, file) -> tuple[Criterion, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, dict):
        raise ConfigError(f"a mapping {{statistic: {{limit, description}}}}, not {short(raw)}",
                          file=file, key="criteria")
    out = []
    for stat, spec in raw.items():
        if not isinstance(spec, dict) or "limit" not in spec or set(spec) - {"limit",
                                                                            "description"}:
            raise ConfigError(f"{{limit: value, description: text}}, not {short(spec)}",
                              file=file, key=f"criteria.{stat}")
        limit = spec["limit"]
        if isinstance(limit, bool) or not isinstance(limit, int | float):
            raise ConfigError(f"limit: a number, not {short(limit)}", file=file,
                              key=f"criteria.{stat}.limit")
        out.append(Criterion(str(stat), float(limit), str(spec.get("description", ""))))
    return tuple(out)


def campaign_from_mapping(data: dict[str, Any], *, file=None, quick: bool = False) -> Campaign:
    """Build and validate a campaign from its parsed YAML (``quick``: apply its ``quick``)."""
    if not isinstance(data, dict):
        raise ConfigError(f"a campaign is a mapping, not {short(data)}", file=file)
    data = copy.deepcopy(data)
    q = data.pop("quick", None)
    if quick:
        if q is None:
            raise ConfigError("--quick: this campaign has no 'quick' section", file=file,
                              key="quick")
        if not isinstance(q, dict):
            raise ConfigError(f"a mapping of replacements, not {short(q)}", file=file,
                              key="quick")
        q = dict(q)
        axes_q = q.pop("axes", None)
        if axes_q is not None:
            axes = dict(data.get("axes") or {})
            axes.update(axes_q)
            data["axes"] = axes
        data.update(q)
    raw_axes = data.pop("axes", None)
    raw_criteria = data.pop("criteria", None)
    settings = from_mapping(CampaignSettings, data, file=file)
    camp = Campaign(settings, _axes(raw_axes, settings.kind, file), _criteria(raw_criteria, file),
                    None if file is None else str(file))
    n = 1
    for s in camp.shape:
        n *= s
    if n > MAX_RUNS:
        raise ConfigError(f"{n} runs; allowed: at most {MAX_RUNS}", file=file, key="axes")
    _check_runs(camp, file)
    return camp


def _check_runs(camp: Campaign, file) -> None:
    """Build every distinct scenario and check statistics, histories and policies."""
    from shipsim.campaign.statistics import check_record

    check_record(camp)
    base = camp.base()
    seen = set()
    for run in camp.runs():
        key = json.dumps({k: v for k, v in run.values.items() if k != "policy"},
                         sort_keys=True)
        if key in seen:
            continue
        seen.add(key)
        if camp.left_out(run, base) is not None:
            continue
        try:
            camp.scenario(run, base)
        except ConfigError as exc:
            raise ConfigError(f"run {run.id} ({_describe(run)}): {exc}", file=file,
                              key="axes") from None
    pol = camp.policy_axis
    if camp.settings.kind == "evaluate":
        if pol is None:
            raise ConfigError("an evaluate campaign needs a 'policy' axis", file=file,
                              key="axes")
        from agents.evaluate import policy_spec

        for token in pol.values:
            try:
                policy_spec(str(token))
            except (ValueError, FileNotFoundError) as exc:
                raise ConfigError(f"policy {token!r}: {exc}", file=file,
                                  key="axes.policy") from None


def _describe(run: Run) -> str:
    return ", ".join(f"{k} = {v}" for k, v in run.values.items()) + f", seed {run.seed}"


def load_campaign(path: str | Path, *, quick: bool = False) -> Campaign:
    """Load a campaign YAML (path, or relative to the configs folder)."""
    from physics.config.loader import read_yaml, resolve_config_path

    file = resolve_config_path(path)
    return campaign_from_mapping(read_yaml(file), file=file, quick=quick)
