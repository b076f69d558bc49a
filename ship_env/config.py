"""Typed, validated settings of the ship environments (:class:`EnvConfig`, :class:`RewardConfig`).

Every keyword argument of :class:`ship_env.ShipPropulsionEnv` is a field here, declared with
:func:`physics.config.base.param` (unit, allowed range, description), so that a bad value raises
a :class:`physics.config.ConfigError` naming the field, the value, the unit and the range.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from physics.config.base import param
from physics.config.hull import MeshResolutionConfig
from physics.config.scenario import FidelityConfig

__all__ = ["ACTION_MODES", "TRAINING_MESH", "TRAINING_FIDELITY", "FULL_FIDELITY", "RewardConfig",
           "DomainConfig", "EnvConfig", "as_tuple"]

ACTION_MODES = ("pto_pti", "setpoint", "both")
"""``pto_pti``: torque of each shaft machine; ``setpoint``: governor setpoint offsets; both."""

TRAINING_MESH = MeshResolutionConfig(n_stations=18, n_below=6, n_above=3, n_deck=1)
"""Panel counts of the training fidelity's hull mesh: half the reference mesh's stations and
girth panels below the waterline, all three of its rows between the waterline and the deck
(where the waterplane changes as the waves pass: parametric roll is lost with two), and one
panel across the half deck (never wet in the shipped sea states). The measurements behind the
choice are in ``docs/fidelity.md``."""

TRAINING_FIDELITY = FidelityConfig(mesh=TRAINING_MESH, mesh_scale=1.0, n_components=100,
                                   engine_model="mean_value", motion_dt=0.5,
                                   pressure_quadrature="vertex", pressure_integrations=2,
                                   engine_substep=0.05, propulsion_substeps=5)
"""Default fidelity of the environments: the hull mesh :data:`TRAINING_MESH` for the pressure
integration of the Froude-Krylov and hydrostatic loads, with the pressure evaluated at the
vertices and taken linear over each panel (a third of the wave sums of the edge-midpoint rule;
the hydrostatics are exact either way:
:func:`physics.seakeeping.froude_krylov_kernels.froude_krylov_force_vertex`), the full model's
100 wave components on the wavenumber grid (fewer components move the grid's lines away from
twice the roll frequency, and parametric roll disappears: ``docs/fidelity.md``), the
mean-value engine in Heun sub-steps of 0.05 s instead of the engine model's 0.02 s (checked
against converged 1 ms sub-steps: ``tests/physics/test_engine_substep.py``), and the
multi-rate step: the ship's motions in RK4 steps of 0.5 s with two pressure integrations per
step (the other two stages take kept loads moved by the hydrostatic stiffness:
:mod:`physics.seakeeping.dynamics_kernels`), the propulsion chain in 5 sub-steps of 0.1 s
within each (:mod:`physics.plant.kernels`). The fidelity table of
``docs/fidelity.md`` (``benchmarks/fidelity.py``) compares it with :data:`FULL_FIDELITY` and
the single-rate step: speed, parametric roll, power fluctuation and speed loss."""


FULL_FIDELITY = FidelityConfig(mesh=None, mesh_scale=1.0, n_components=100,
                               engine_model="mean_value", motion_dt=0.5,
                               pressure_quadrature="edge_midpoint", pressure_integrations=2,
                               propulsion_substeps=5)
"""The full-fidelity plant a policy trained at :data:`TRAINING_FIDELITY` is proven on: the
default hull mesh with the edge-midpoint pressure rule (the one validated against the BEM) and
100 wave components, the same multi-rate step (two pressure integrations per motion step) and
engine variant, the engine in its own 0.02 s sub-steps. The fidelity table of
``docs/fidelity.md`` has the same model with a pressure integration at every RK4 stage and
with everything at 0.1 s beside it."""


@dataclass(frozen=True)
class RewardConfig:
    """Weights and scales of the reward parts (see the env docstring).

    Each part is <= 0 except the fuel part, positive below the calm-water specific fuel.
    """

    load: float = param(1.0, unit="-", ge=0.0, le=1e6,
                        doc="weight of the engine load fluctuation part")
    fuel: float = param(10.0, unit="-", ge=0.0, le=1e6,
                        doc="weight of the fuel part (specific fuel per propeller energy, with "
                            "the fuel equivalent of battery energy, over the calm-water one, - 1)")
    soc: float = param(1.0, unit="-", ge=0.0, le=1e6,
                       doc="weight of the squared SOC deviation from its target")
    limits: float = param(1.0, unit="-", ge=0.0, le=1e6,
                          doc="weight of engine overload, machine curtailment and SOC-limit terms")
    termination: float = param(100.0, unit="-", ge=0.0, le=1e9,
                               doc="penalty added to the limits part on a terminating step")
    load_scale: float = param(0.05, unit="-", gt=0.0, le=1.0,
                              doc="engine power fluctuation, as a fraction of MCR, that costs 1")
    load_time_constant: float = param(30.0, unit="s", gt=0.0, le=3600.0,
                                      doc="time constant of the moving mean the power "
                                          "fluctuation is measured from")
    load_relative: bool = param(
        False, doc="measure the load fluctuation against the wave load instead of load_scale: "
                   "the squared brake-power fluctuation over the moving mean square of the "
                   "propeller power's fluctuation (plus load_floor^2), so that every sea "
                   "counts by its relative reduction, a calm one as much as a rough one")
    wave_load_time_constant: float = param(
        120.0, unit="s", gt=0.0, le=3600.0,
        doc="time constant of the wave load's moving mean square (load_relative; a plain "
            "mean over the episode's first steps)")
    load_floor: float = param(
        0.001, unit="-", gt=0.0, le=1.0,
        doc="power fluctuation, as a fraction of MCR, added (squared) to the wave load's mean "
            "square (load_relative): the scale of a calm sea")
    soc_price: float = param(
        0.0, unit="-", ge=0.0, le=1e7,
        doc="weight of the change over each interval of the potential -d^2, d the SOC "
            "deviation from its target over half the SOC range (potential-based shaping: a "
            "price on charging away from the target that a short discount horizon feels)")
    soc_target: float | None = param(None, unit="-", gt=0.0, lt=1.0,
                                     doc="SOC the soc part pulls towards (null: the initial SOC)")


def _check_range(name: str, pair) -> None:
    if pair is not None and not pair[0] <= pair[1]:
        raise ValueError(f"{name} = {list(pair)}: low must be <= high")


@dataclass(frozen=True)
class DomainConfig:
    """Domain randomisation: what each episode draws at reset (uniformly, from the env's rng).

    Every range is ``[low, high]`` (null: the scenario's value). The sea keeps the scenario's
    spectral shape (gamma, peak widths) and number of components; a draw beyond the breaking
    limit is refused when the env is built (the range's steepest corner is checked). Two
    dimensions are not drawn per episode: the speed setting (it sets the governor setpoint and
    the settled start of a whole batch: train over several speeds with ``extra_scenarios``),
    and short- against long-crested seas (the coupled plant's Froude-Krylov recurrence sums a
    long-crested sea; a short-crested one is refused by :func:`physics.seakeeping.model
    .build_sea`).
    """

    hs: tuple[float, float] | None = param(None, unit="m", gt=0.0, le=20.0,
                                           doc="significant wave height range")
    tz: tuple[float, float] | None = param(None, unit="s", gt=0.0, le=40.0,
                                           doc="zero-upcrossing period range")
    heading_deg: tuple[float, float] | None = param(
        None, unit="deg", ge=0.0, le=180.0,
        doc="wave heading range (180: head seas; a draw is mirrored to port or starboard "
            "with equal chance)")
    soc: tuple[float, float] | None = param(None, unit="-", gt=0.0, lt=1.0,
                                            doc="initial SOC range (the SOC target follows it)")

    def _validate(self) -> None:
        for name in ("hs", "tz", "heading_deg", "soc"):
            _check_range(name, getattr(self, name))


@dataclass(frozen=True)
class EnvConfig:
    """Settings of one ship environment (single or vector)."""

    scenario: str = param("scenarios/head_hs6.5.yaml",
                          doc="scenario YAML (path, or relative to the configs folder)")
    action_mode: str = param("pto_pti", choices=ACTION_MODES, doc="what the actions command")
    control_interval: float = param(0.5, unit="s", gt=0.0, le=60.0,
                                    doc="time between actions (a multiple of the plant step)")
    episode_length: float | None = param(None, unit="s", gt=0.0, le=1e6,
                                         doc="simulated time after which the env itself "
                                             "truncates, >= control_interval (null: only "
                                             "the registry's TimeLimit)")
    fidelity: FidelityConfig = param(TRAINING_FIDELITY, doc="mesh, wave components, engine")
    reward: RewardConfig = param(RewardConfig(), doc="reward weights")
    observations: tuple[str, ...] | None = param(
        None, doc="names of the measured quantities observed (null: all, see the env docstring)")
    wave_preview: tuple[float, ...] = param(
        (), unit="m", ge=0.0, le=1000.0,
        doc="distances ahead of the bow where a wave radar measures the elevation")
    hs_range: tuple[float, float] | None = param(
        None, unit="m", ge=0.0, le=20.0,
        doc="draw Hs uniformly from [low, high] at every reset (null: the scenario's Hs)")
    max_setpoint_offset: float = param(0.03, unit="-", gt=0.0, le=0.2,
                                       doc="setpoint offset of action 1, fraction of rated speed")
    max_machine_torque: float = param(1.0, unit="-", gt=0.0, le=1.0,
                                      doc="machine torque of action 1, fraction of its rating")
    machine_action: str = param(
        "rated", choices=("rated", "available", "tracking"),
        doc="what a machine action of 1 means (action_mode 'pto_pti' or 'both'; with "
            "'setpoint' only the default 'rated' is allowed): 'rated', max_machine_torque x "
            "the rated torque (the machine's and the battery's limits and the hotel share act "
            "on it); "
            "'available', max_machine_torque x the torque the machine can add at its speed and "
            "the SOC at the start of the interval, both machines alike, hotel share included "
            "(physics.hybrid.hybrid_kernels.command_range; -1 the same towards generating); "
            "'tracking', max_machine_torque x that range at every evaluation within the "
            "interval (the plant's COMMAND_FRACTION mode): the torque follows the range as the "
            "shaft speed and the SOC change, so an action in [-1, 1] is never curtailed")
    available_speed_margin: float = param(
        0.0, unit="-", ge=0.0, le=0.2,
        doc="machine_action 'available': the range is the narrowest over machine speeds "
            "within this fraction of the speed at the interval start, so that a full action "
            "stays uncurtailed while the shaft speeds up or slows down by that much within "
            "the interval (0: the range at the start speed)")
    domain: DomainConfig | None = param(None, doc="domain randomisation at reset (null: none)")
    terminate_on_soc: bool = param(False, doc="terminate when the SOC leaves soc_limits")
    soc_limits: tuple[float, float] | None = param(
        None, unit="-", ge=0.0, le=1.0,
        doc="SOC band of the limits part and terminate_on_soc (null: the battery's soc_min, "
            "soc_max)")
    settle: float = param(120.0, unit="s", ge=0.0, le=3600.0,
                          doc="calm-water settling time before every episode's start state")
    obs_clip: float = param(10.0, unit="-", gt=1.0, le=1e3,
                            doc="observations are clipped to [-obs_clip, obs_clip]")
    history: float = param(300.0, unit="s", gt=0.0, le=3600.0,
                           doc="time window shown by the renderer")

    def _validate(self) -> None:
        if self.observations is not None:
            seen = set()
            for name in self.observations:
                if name in seen:
                    raise ValueError(f"observations: {name!r} is named twice; each observation "
                                     "may appear once")
                seen.add(name)
        if self.hs_range is not None and not self.hs_range[0] <= self.hs_range[1]:
            raise ValueError(f"hs_range = {self.hs_range} m: low must be <= high")
        if self.hs_range is not None and self.domain is not None and self.domain.hs is not None:
            raise ValueError("hs_range and domain.hs both draw Hs: give one of them")
        if self.soc_limits is not None and not self.soc_limits[0] < self.soc_limits[1]:
            raise ValueError(f"soc_limits = {self.soc_limits}: low must be < high")
        if self.episode_length is not None and self.episode_length < self.control_interval:
            raise ValueError(f"episode_length = {self.episode_length} s is shorter than "
                             f"control_interval = {self.control_interval} s; allowed: "
                             "episode_length >= control_interval (or null)")
        if self.action_mode == "setpoint" and self.machine_action != "rated":
            # the setpoint mode commands no machine torque: a machine_action other than its
            # default would be ignored (an explicit "rated" cannot be told from the default)
            raise ValueError(f"machine_action = {self.machine_action!r} with action_mode = "
                             "'setpoint': the setpoint actions command no machine torque; "
                             "allowed: machine_action 'rated' (the default) with 'setpoint', "
                             "or action_mode 'pto_pti' / 'both'")


def as_tuple(value):
    """A list, tuple or array argument as a tuple; anything else unchanged.

    None stays None, and a scalar or a string reaches the config check, which refuses it with
    a clear error.
    """
    if isinstance(value, list | tuple | np.ndarray):
        return tuple(value.tolist() if isinstance(value, np.ndarray) else value)
    return value
