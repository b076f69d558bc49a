"""N ships of one environment configuration: arrays, resets, action scaling, one interval.

:class:`ShipBatch` is the engine of both :class:`ship_env.ShipPropulsionEnv` (a batch of one)
and :class:`ship_env.ShipPropulsionVectorEnv` (a batch of N): it owns the per-ship arrays,
draws each ship's sea at reset from the generator it is given, validates and scales actions,
and advances all ships by one control interval in one call of
:func:`ship_env.kernels.batch_interval`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numba
import numpy as np
from numba import typed

from physics.config.base import from_mapping
from physics.config.loader import load
from physics.config.scenario import ScenarioConfig
from physics.hybrid import battery_kernels as BK
from physics.hybrid import hybrid_kernels as HK
from physics.hybrid.fuel_equivalent import FuelEquivalent, fuel_equivalent_factors
from physics.hybrid.hybrid_kernels import command_range
from physics.plant import layout as L
from physics.plant.signals import column
from physics.plant.stack import row, stack, store
from ship_env import kernels as K
from ship_env.config import TRAINING_FIDELITY, EnvConfig
from ship_env.infos import INFOS, REWARD_PARTS
from ship_env.plant import settled_plant
from ship_env.spaces import WAVE_SCALE, action_names, action_scale, observation_arrays

__all__ = ["ShipBatch", "PlantFacts", "resolve_config", "REWARD_PARTS"]

_INFO_DTYPES = {float: np.float64, int: np.int64}
"""The dtypes of the vector infos' int and float entries."""

COMPILE_SECONDS = 60.0
"""About how long the first process on a machine compiles the env's kernels [s] (2 cores, the
other idle: ``docs/performance.md``); said on stderr before it starts."""
COMPILE_SECONDS_PARALLEL = 300.0
"""The same with the parallel (``prange``) kernel [s]."""


@dataclass(frozen=True)
class PlantFacts:
    """What a controller may know of the plant behind an env (its nameplate and start).

    Baselines and evaluations read these instead of the env's internal arrays.
    """

    rated_power: float             # engine rated brake power, MCR [W]
    engine_rated_speed: float      # [rad/s]
    setpoint_speed: float          # governor base setpoint, the calm-water engine speed [rad/s]
    machine_rated_torque: float    # PTO/PTI machine rated torque [N m]
    machine_speed_ratio: float     # machine speed / engine speed [-]
    machine_action: str            # the env's machine_action ("rated", "available", ...)
    torque_per_action: float       # machine torque of action 1 with "rated" [N m] (else nan)
    control_interval: float        # [s]
    soc_limits: tuple[float, float]  # the battery's allowed SOC range [-]
    fuel_equivalent: FuelEquivalent  # fuel per J of battery energy drawn / stored [kg/J]
    observation_scales: Mapping[str, float]  # output change of observation +1, per name
    #                                          (the output's unit; wave preview in m)
    settled_outputs: Mapping[str, float]     # each observed output at the calm-water settled
    #                                          state (the operating point; not the preview)
    battery_capacity: float = math.nan       # energy stored between SOC 0 and 1 [J]
    battery_power_limits: tuple[float, float] = (math.nan, math.nan)  # charge, discharge [W]
    hotel_power: float = 0.0                 # hotel load on the bus [W]
    machine_efficiencies: tuple[float, float] = (1.0, 1.0)  # motor, generator [-]



def resolve_config(scenario: str | Path | ScenarioConfig | None = None,
                   **kwargs: Any) -> tuple[EnvConfig, ScenarioConfig]:
    """Validate the env keyword arguments and load the scenario with the env's fidelity.

    Raises
    ------
    physics.config.ConfigError
        For an unknown keyword, a wrong type or a value out of its range.
    """
    data = {k: v for k, v in kwargs.items() if v is not None}
    fid = data.get("fidelity")
    if isinstance(fid, Mapping):
        # a mapping changes only the fields it names, on top of the training fidelity
        base = {f.name: getattr(TRAINING_FIDELITY, f.name)
                for f in dataclasses.fields(TRAINING_FIDELITY)}
        data["fidelity"] = {**base, **fid}
    if scenario is not None and not isinstance(scenario, ScenarioConfig):
        data["scenario"] = str(scenario)
    cfg = from_mapping(EnvConfig, data)
    if isinstance(scenario, ScenarioConfig):
        sc = scenario
        cfg = dataclasses.replace(cfg, scenario=sc.name)
    else:
        sc = load(ScenarioConfig, cfg.scenario)
    sc = dataclasses.replace(sc, fidelity=cfg.fidelity)
    bat = sc.propulsion.battery
    if cfg.soc_limits is not None and not (bat.soc_min <= cfg.soc_limits[0]
                                           and cfg.soc_limits[1] <= bat.soc_max):
        raise ValueError(f"soc_limits = {cfg.soc_limits} [-] is outside the battery's own SOC "
                         f"limits; allowed: within [{bat.soc_min}, {bat.soc_max}] "
                         "(propulsion.battery.soc_min, soc_max)")
    if cfg.hs_range is not None and not sc.sea_state.hs > 0:
        raise ValueError(f"hs_range = {cfg.hs_range} m needs a scenario sea with Hs > 0; "
                         f"'{sc.name}' has Hs = {sc.sea_state.hs} m")
    _check_drawn_seas(cfg, sc)
    return cfg, sc


def _check_drawn_seas(cfg: EnvConfig, sc: ScenarioConfig) -> None:
    """Refuse an Hs or Tz range (``hs_range``, ``domain``) whose steepest draw would break.

    The steepest draw is the highest Hs (times the scenario's ``wave_scale``) at the shortest
    period; :func:`physics.config.sea.check_steepness` names it.
    """
    from physics.config.sea import check_steepness

    sea, dom = sc.sea_state, cfg.domain
    hs, tp = sea.hs, sea.peak_period
    what = None
    if cfg.hs_range is not None:
        hs, what = cfg.hs_range[1], f"hs_range = {list(cfg.hs_range)} m"
    if dom is not None and dom.hs is not None:
        hs = dom.hs[1]
    if dom is not None and dom.tz is not None:
        from physics.waves.spectrum import period_ratios

        tp = dom.tz[0] * period_ratios(sea.gamma, sea.sigma_a, sea.sigma_b)["tp_over_tz"]
    if dom is not None and (dom.hs is not None or dom.tz is not None):
        what = "domain: the steepest draw (highest hs, shortest tz)"
    if what is not None:
        check_steepness(hs * sc.wave_scale, tp, f"{what} (with the scenario's wave_scale)")


class ShipBatch:
    """Arrays and one-interval stepping of ``n`` ships (see the module docstring).

    Parameters
    ----------
    cfg : EnvConfig
        Validated env settings.
    scenario : ScenarioConfig
        The scenario, with the env's fidelity.
    n : int
        Number of ships (>= 1).
    parallel : bool
        Step the ships in numba's parallel threads (:func:`kernels.batch_interval_parallel`;
        compiled on first use (slow), then cached on disk).
    """

    def __init__(self, cfg: EnvConfig, scenario: ScenarioConfig, n: int, *,
                 parallel: bool = False):
        self.cfg = cfg
        self.parallel = bool(parallel)
        self.scenario = scenario
        self.n = int(n)
        from physics._jit import announce_compile
        from physics.plant.kernels import plant_step

        announce_compile((plant_step, K.batch_interval_parallel if parallel
                          else K.batch_interval), "environment kernels",
                         COMPILE_SECONDS_PARALLEL if parallel else COMPILE_SECONDS)
        self.plant = plant = settled_plant(scenario, cfg.settle)
        b = plant.builder
        dt = plant.dt
        ratio = cfg.control_interval / dt
        self.n_sub = int(round(ratio))
        if self.n_sub < 1 or abs(ratio - self.n_sub) > 1e-9 * ratio:
            raise ValueError(f"control_interval = {cfg.control_interval} s must be a positive "
                             f"multiple of the plant step dt = {dt} s")
        p_mcr = float(b.engine.cfg.geometry.rated_power)
        machine = scenario.propulsion.machine
        battery = scenario.propulsion.battery
        self.obs_names, self.src, ref, self.mref, scale = observation_arrays(
            cfg.observations, plant.out, p_mcr, machine.rated_torque)
        self.preview = np.array(cfg.wave_preview, float)
        m = self.preview.shape[0]
        self.obs_names += tuple(f"wave_preview_{d:g}m" for d in cfg.wave_preview)
        self.ref = ref
        self.scale = np.concatenate([scale, np.full(m, WAVE_SCALE)])
        self.n_obs = len(self.obs_names)
        self.act_names = action_names(cfg.action_mode)
        # machine_action "tracking": the plant reads the torque controls as fractions of the
        # range the machine and the battery give at each evaluation (COMMAND_FRACTION); the
        # plant's cached model is shared, so this batch steps a copy with that command mode
        tracking = cfg.machine_action == "tracking" and cfg.action_mode != "setpoint"
        self.model = b.model
        if tracking:
            hybrid = b.model.hybrid.copy()
            hybrid[HK.H_COMMAND_MODE] = HK.COMMAND_FRACTION
            self.model = b.model._replace(hybrid=hybrid)
        self.act_cols, self.act_scale = action_scale(
            cfg.action_mode,
            cfg.max_machine_torque * (1.0 if tracking else machine.rated_torque),
            cfg.max_setpoint_offset * b.engine.rated_speed)
        self.n_act = len(self.act_names)
        # machine_action "available": the torque columns are rescaled at every step to the
        # command range the machine and battery give (physics.hybrid.hybrid_kernels)
        self._available = cfg.machine_action == "available" and cfg.action_mode != "setpoint"
        self._machine_ratio = float(machine.speed_ratio)
        self._speed_cols = (column("engine_rpm", 0), column("engine_rpm", 1))
        rc = cfg.reward
        out0 = plant.out
        fuel_ref = out0[column("fuel_used", 0)] + out0[column("fuel_used", 1)]
        rp = np.zeros(K.N_R)
        rp[K.R_W_LOAD] = rc.load
        rp[K.R_W_FUEL] = rc.fuel
        rp[K.R_W_SOC] = rc.soc
        rp[K.R_W_SOC_PRICE] = rc.soc_price
        rp[K.R_W_LIMITS] = rc.limits
        rp[K.R_TERMINATION] = rc.termination
        rp[K.R_LOAD_SCALE] = rc.load_scale * p_mcr
        rp[K.R_ALPHA] = min(1.0, dt / rc.load_time_constant)
        rp[K.R_LOAD_RELATIVE] = 1.0 if rc.load_relative else 0.0
        rp[K.R_BETA] = min(1.0, dt / rc.wave_load_time_constant)
        rp[K.R_LOAD_FLOOR] = (rc.load_floor * p_mcr) ** 2
        rp[K.R_FUEL_REF] = fuel_ref
        rp[K.R_SOC_TARGET] = math.nan if rc.soc_target is None else rc.soc_target
        rp[K.R_SOC_HALF] = 0.5 * (battery.soc_max - battery.soc_min)
        lo, hi = (battery.soc_min, battery.soc_max) if cfg.soc_limits is None \
            else cfg.soc_limits
        rp[K.R_SOC_MIN] = lo
        rp[K.R_SOC_MAX] = hi
        rp[K.R_P_MCR] = p_mcr
        rp[K.R_Q_MACHINE] = machine.rated_torque
        rp[K.R_TERM_SOC] = 1.0 if cfg.terminate_on_soc else 0.0
        # fuel equivalent of battery energy (physics.hybrid.fuel_equivalent) at the
        # calm-water specific fuel of the engines per joule of brake energy
        p_calm = out0[column("engine_power", 0)] + out0[column("engine_power", 1)]
        self.fuel_equivalent = fuel_equivalent_factors(
            fuel_ref / (dt * p_calm), machine.efficiency_generator, machine.efficiency_motor)
        rp[K.R_FUEL_EQ] = self.fuel_equivalent.draw
        rp[K.R_FUEL_EQ_CHG] = self.fuel_equivalent.store
        rp[K.R_PROP_REF] = out0[column("propeller_energy", 0)] \
            + out0[column("propeller_energy", 1)]
        self.rp = rp
        z = np.zeros
        self.arrays = K.BatchArrays(
            states=np.tile(plant.state, (n, 1)), memories=np.tile(plant.memory, (n, 1)),
            controls=z((n, L.N_CONTROLS)), outs=np.tile(plant.out, (n, 1)),
            aux=z((n, K.N_AUX)), accs=z((n, K.N_ACC)), obs=z((n, self.n_obs)))
        self.states, self.memories, self.controls = self.arrays[:3]
        self.outs, self.aux, self.accs, self.obs = self.arrays[3:]
        self.spec = K.ObservationSpec(self.src, self.ref, self.mref, self.scale,
                                      float(cfg.obs_clip), self.preview)
        self.scratch = K.observation_scratch(n, b.n_components, m)
        self.sea_seed = np.zeros(n, np.int64)
        self.hs = np.zeros(n)
        self.clipped = np.zeros(n, bool)
        # one row of the Froude-Krylov scratch for ships stepped in turn; in the parallel
        # kernel row 2 j for thread j (numba.get_thread_id() < the threads), an unused row
        # between any two threads' rows (checked at every parallel call: _interval)
        threads = max(numba.config.NUMBA_NUM_THREADS, numba.get_num_threads())
        fk_rows = 2 * threads - 1 if self.parallel else 1
        self.ships = stack(b.ship_arrays(b.sea(0).scaled(0.0)), n, fk_rows=fk_rows)
        self._all = np.ones(n, bool)
        self._entry = None
        self._models = None
        if self.parallel:
            self._models = typed.List()
            for _ in range(n):
                self._models.append(self.model)
            self._ships_list = typed.List()
            self._ships_list.append(self.ships)

        b = self.plant.builder
        self.facts = PlantFacts(
            rated_power=p_mcr, engine_rated_speed=float(b.engine.rated_speed),
            setpoint_speed=float(b.op.engine_speed),
            machine_rated_torque=float(machine.rated_torque),
            machine_speed_ratio=float(machine.speed_ratio), machine_action=cfg.machine_action,
            torque_per_action=(float(self.act_scale[0]) if cfg.machine_action == "rated"
                               and cfg.action_mode != "setpoint" else math.nan),
            control_interval=float(cfg.control_interval),
            soc_limits=(float(battery.soc_min), float(battery.soc_max)),
            fuel_equivalent=self.fuel_equivalent,
            observation_scales=MappingProxyType(dict(zip(self.obs_names, map(float, self.scale),
                                                         strict=True))),
            settled_outputs=MappingProxyType({
                name: float(plant.out[col]) for name, col in
                zip(self.obs_names[:len(self.src)], self.src, strict=True)}),
            battery_capacity=float(battery.capacity_kwh) * 3.6e6,
            battery_power_limits=(float(battery.max_charge_power),
                                  float(battery.max_discharge_power)),
            hotel_power=float(scenario.propulsion.hotel.power),
            machine_efficiencies=(float(machine.efficiency_motor),
                                  float(machine.efficiency_generator)))
        self._infos = self._info_table()     # the arrays are kept (written in place)
        self._info_plans: dict = {}            # infos()' gathers, per tuple of keys
        self._i_time = int(b.idx[L.I_TIME])
        self._apply = None                     # apply_actions' compiled entry point
        self._action_buf = np.zeros((self.n, self.n_act))   # set_actions' float64 copy

    # ------------------------------------------------------------------------------------------
    def ship(self, i: int) -> tuple:
        """Ship ``i``'s (SeaArrays, Scratch, PlantWork): views into the batch's stacked arrays.

        The Froude-Krylov scratch in it is the row the ships share (scratch only).
        """
        return row(self.ships, i)

    @property
    def dt(self) -> float:
        """Plant step [s]."""
        return self.plant.dt

    def time(self, i: int) -> float:
        """Simulated time of ship ``i`` since its episode start [s]."""
        return float(self.states[i, self._i_time])

    def times(self) -> np.ndarray:
        """Simulated time of every ship since its episode start [s], (N,) (a copy)."""
        return self.states[:, self.plant.builder.idx[L.I_TIME]].copy()

    def _domain_sea(self, rng: np.random.Generator):
        """The sea state of an episode under ``domain`` (None: the scenario's own)."""
        dom = self.cfg.domain
        if dom is None or (dom.hs is None and dom.tz is None and dom.heading_deg is None):
            return None
        sea = self.scenario.sea_state
        hs = sea.hs if dom.hs is None else float(rng.uniform(*dom.hs))
        tz, tp = (sea.tz, sea.tp) if dom.tz is None else (float(rng.uniform(*dom.tz)), None)
        heading = sea.heading_deg
        if dom.heading_deg is not None:
            heading = float(rng.uniform(*dom.heading_deg)) * (1.0 if rng.random() < 0.5
                                                               else -1.0)
        return dataclasses.replace(sea, hs=hs, tz=tz, tp=tp, heading_deg=heading)

    def reset_ship(self, i: int, rng: np.random.Generator) -> None:
        """Start ship ``i``'s episode: a new sea drawn from ``rng``, the settled state.

        With ``domain`` the sea (Hs, Tz, heading) and the initial SOC
        are drawn too (:class:`ship_env.config.DomainConfig`), in a fixed order from ``rng``.
        """
        b = self.plant.builder
        seed = int(rng.integers(0, 2**63 - 1))
        comps = b.sea(seed, sea_state=self._domain_sea(rng))
        hs = 4.0 * math.sqrt(comps.variance)
        if self.cfg.hs_range is not None:
            lo, hi = self.cfg.hs_range
            hs_draw = float(rng.uniform(lo, hi))
            comps = comps.scaled(hs_draw / self.scenario.sea_state.hs)
            hs = 4.0 * math.sqrt(comps.variance)
        store(self.ships, b.ship_arrays(comps), i)
        self.sea_seed[i] = seed
        self.hs[i] = hs
        self.states[i] = self.plant.state
        self.memories[i] = self.plant.memory
        self.outs[i] = self.plant.out
        self.controls[i] = 0.0
        self.accs[i] = 0.0
        out0 = self.plant.out
        dom = self.cfg.domain
        soc0 = float(out0[L.B_SOC])
        if dom is not None and dom.soc is not None:
            soc0 = float(rng.uniform(*dom.soc))
            self.states[i, b.idx[L.I_BATTERY] + BK.S_SOC] = soc0
            self.outs[i, L.B_SOC] = soc0
        target = self.rp[K.R_SOC_TARGET]
        self.aux[i, K.X_SOC_TARGET] = soc0 if math.isnan(target) else target
        for side in range(2):
            self.aux[i, K.X_P_MEAN + side] = out0[column("engine_power", side)]
            self.aux[i, K.X_W_MEAN + side] = out0[column("engine_rpm", side)]
            self.aux[i, K.X_Q_MEAN + side] = out0[column("propeller_torque", side)]
            self.aux[i, K.X_D_VAR + side] = 0.0
        self.aux[i, K.X_N] = 0.0
        self.clipped[i] = False
        mask = np.zeros(self.n, bool)
        mask[i] = True
        self._observe(mask)

    def _observe(self, mask: np.ndarray) -> None:
        self._interval(mask, 0)

    def set_actions(self, actions: Any, mask: np.ndarray, *, single: bool = False) -> None:
        """Validate ``actions`` (n, n_act) in [-1, 1] and write the controls of ``mask``.

        With ``single`` the actions have the shape (n_act,) of a single env's action space.
        Entries outside [-1, 1] are clipped to it (``info["action_clipped"]`` says so).

        Raises
        ------
        ValueError
            For a wrong shape, or a NaN or infinite entry (naming the ship and component).
        """
        shape = (self.n_act,) if single else (self.n, self.n_act)
        if (type(actions) is np.ndarray and actions.dtype.kind == "f"
                and actions.shape == shape):
            # the common case: into the batch's own float64 buffer (no new array per step)
            a = self._action_buf
            a.reshape(shape)[...] = actions
        elif isinstance(actions, np.ndarray) and actions.dtype.kind == "f":
            a = np.array(actions, dtype=np.float64)     # a new base-class array
        else:
            if np.iscomplexobj(actions):
                raise ValueError(f"action {actions!r} is complex; expected real numbers in "
                                 "[-1, 1]")
            try:
                a = np.asarray(actions, dtype=np.float64)
            except (TypeError, ValueError) as exc:
                raise ValueError(f"action {actions!r} is not an array of numbers") from exc
        if a is not self._action_buf:
            if a.shape != shape:
                raise ValueError(f"action has shape {a.shape}; expected {shape} "
                                 f"({', '.join(self.act_names)} in [-1, 1])")
            a = np.ascontiguousarray(a.reshape(self.n, self.n_act))
        if not (type(mask) is np.ndarray and mask.dtype == np.bool_
                and mask.flags.c_contiguous):
            mask = np.ascontiguousarray(mask, dtype=np.bool_)
        args = (a, mask, self.act_cols, self.act_scale, self.controls, self.clipped)
        if self._apply is None:
            # the compiled entry point for these argument types (they are fixed: a float64
            # C array (n, n_act), a bool mask and the batch's own arrays), as _interval does
            bad = K.apply_actions(*args)
            d = K.apply_actions
            self._apply = d.overloads[tuple(d.typeof_pyval(x) for x in args)].entry_point
        else:
            bad = self._apply(*args)
        if bad >= 0:
            i, j = divmod(int(bad), self.n_act)
            where = f"[{j}]" if single else f"[{i}, {j}]"
            raise ValueError(f"action{where} ({self.act_names[j]}) = {a[i, j]!r} is not "
                             "finite; allowed: -1 <= value <= 1 (larger values are clipped)")
        if self._available:
            self._to_available_torque(mask)

    def _to_available_torque(self, mask: np.ndarray) -> None:
        """machine_action "available": rescale the torque controls to the command range.

        Torque control = action x max_machine_torque x the command range at the machine's
        speed and the SOC at the interval start (``hybrid_kernels.command_range``), the
        narrowest of the ranges at that speed x (1 - m, 1, 1 + m) with m =
        ``available_speed_margin``.
        """
        params = self.plant.builder.model.hybrid
        frac = self.cfg.max_machine_torque
        margin = self.cfg.available_speed_margin
        per_action = float(self.act_scale[0])          # N m of action 1 ("rated")
        for i in np.flatnonzero(mask):
            soc = float(self.outs[i, L.B_SOC])
            for s in range(2):
                col = L.C_MACHINE + s
                v = self.controls[i, col] / per_action      # the clipped action
                w = float(self.outs[i, self._speed_cols[s]]) * self._machine_ratio
                low, high = command_range(params, w, soc)
                if margin > 0.0:
                    for f in (1.0 - margin, 1.0 + margin):
                        lo_f, hi_f = command_range(params, w * f, soc)
                        low, high = max(low, lo_f), min(high, hi_f)
                self.controls[i, col] = v * frac * (high if v > 0.0 else -low)

    def step(self, mask: np.ndarray) -> None:
        """Advance the ships of ``mask`` by one control interval."""
        self._interval(mask, self.n_sub)

    def _interval(self, mask: np.ndarray, n_sub: int) -> None:
        """``n_sub`` plant steps of the ships of ``mask``, then their observations.

        The serial kernel is called through its compiled entry point for this batch's argument
        types, which spares numba's type dispatch over the bundles' arrays at every step (the
        measured saving is in ``docs/performance.md``). The entry point is found once, through
        the dispatcher (which compiles or loads the kernel); the batch's own arrays keep their
        types for its lifetime, and the two per-call arguments are normalised (a C-contiguous
        bool mask, an int), so it always matches.
        """
        mask = np.ascontiguousarray(mask, dtype=np.bool_)
        n_sub = int(n_sub)
        if self.parallel:
            # the ships handed to the threads in chunks of about an eighth of a thread's share
            # as each thread is free (not half the batch each, fixed): a thread slowed by the
            # host's other work holds the step back by one chunk at most
            threads = numba.get_num_threads()
            rows = self._ships_list[0][1].fk.verts_e.shape[0]
            if 2 * threads - 1 > rows:
                raise RuntimeError(f"numba runs {threads} threads but this batch holds "
                                   f"Froude-Krylov scratch for {(rows + 1) // 2}: make the "
                                   "batch with the threads it will run on")
            chunk = max(1, self.n // (8 * threads))
            with numba.parallel_chunksize(chunk):
                K.batch_interval_parallel(self._models, self._ships_list, self.arrays, mask,
                                          n_sub, self.rp, self.spec, self.scratch)
            return
        args = (self.model, self.ships, self.arrays, mask, n_sub, self.rp, self.spec,
                self.scratch)
        if self._entry is not None:
            self._entry(*args)
            return
        d = K.batch_interval
        d(*args)
        self._entry = d.overloads[tuple(d.typeof_pyval(a) for a in args)].entry_point

    def reward(self, i: int) -> float:
        """Reward of ship ``i``'s last interval."""
        return float(self.accs[i, K.A_REWARD])

    def terminated(self, i: int) -> bool:
        """Whether ship ``i``'s last interval ended its episode."""
        return bool(self.accs[i, K.A_TERMINATED] != 0.0)

    def rewards(self) -> np.ndarray:
        """Every ship's reward of its last interval, (N,) (a copy)."""
        return self.accs[:, K.A_REWARD].copy()

    def terminations(self) -> np.ndarray:
        """Whether each ship's last interval ended its episode, (N,) bool."""
        return self.accs[:, K.A_TERMINATED] != 0.0

    def _info_table(self) -> list[tuple[str, np.ndarray, int | None, type]]:
        """The info entries of :data:`ship_env.infos.INFOS`: (name, array, column, kind).

        In info order. Entry ``name`` of ship ``i`` is ``kind(array[i, column])``
        (``array[i]`` without a column); bool means "non-zero".
        """
        ship = {"time": (self.states, self.plant.builder.idx[L.I_TIME]),
                "sea_seed": (self.sea_seed, None), "hs": (self.hs, None),
                "action_clipped": (self.clipped, None)}
        table = []
        for e in INFOS:
            if e.source == "output":
                a, c = self.outs, column(e.key, e.side)
            elif e.source == "interval":
                a, c = self.accs, e.key
            else:
                a, c = ship[e.key]
            table.append((e.name, a, c, e.kind))
        return table

    def _info_plan(self, keys: tuple[str, ...] | None) -> tuple[list, list[str]]:
        """How :meth:`infos` gathers the entries of ``keys`` (None: all), made once per keys.

        (groups, order): one group per float source array with columns, (array, columns,
        entries) whose entries are (name, mask name, index into the columns, float, is a
        reward part);
        every other entry a group of its own with ``columns`` None and its column (or None) as
        index; ``order`` the names and ``_name`` masks in info order.
        """
        key = None if keys is None else tuple(keys)
        plan = self._info_plans.get(key)
        if plan is not None:
            return plan
        groups: list = []
        by_array: dict[int, tuple] = {}
        order: list[str] = []
        for k, a, c, kind in self._infos:
            if keys is not None and k not in keys:
                continue
            order += (k, f"_{k}")
            reward = k.startswith("reward_")
            if kind is float and c is not None and a.dtype == np.float64:
                g = by_array.get(id(a))
                if g is None:
                    g = (a, [], [])
                    by_array[id(a)] = g
                    groups.append(g)
                g[2].append((k, f"_{k}", len(g[1]), kind, reward))
                g[1].append(c)
            else:
                groups.append((a, None, [(k, f"_{k}", c, kind, reward)]))
        groups = [(a, None if cols is None else np.asarray(cols, np.intp), e)
                  for a, cols, e in groups]
        plan = self._info_plans[key] = (groups, order)
        return plan

    def info(self, i: int, *, reset: bool = False) -> dict[str, Any]:
        """Info dict of ship ``i`` (reward parts, measurements, status); Python scalars.

        A reset info (``reset``) has no reward parts. The entries are those of
        :meth:`infos`, which gives all ships' at once.
        """
        return {k: kind(a[i] if c is None else a[i, c]) for k, a, c, kind in self._infos
                if not (reset and k.startswith("reward_"))}

    def infos(self, reset: np.ndarray, present: np.ndarray | None = None,
              keys: tuple[str, ...] | None = None) -> dict[str, Any]:
        """Gymnasium's vector info of all ships: an array (N,) per entry and a ``_key`` mask.

        ``reset`` (N,) bool marks the ships whose info is a reset info (no reward parts: 0 and
        mask False there); ``present`` (N,) bool, default all, the ships that have an info at
        all (0 / False and mask False for the others). An entry no ship has is left out. The
        values equal :meth:`info`'s. ``keys``: only these entries (None: all).
        """
        n = self.outs.shape[0]
        have = np.ones(n, bool) if present is None else np.asarray(present, bool)
        stepped = have & ~np.asarray(reset, bool)
        masks = {False: (have, bool(have.any()), bool(have.all())),
                 True: (stepped, bool(stepped.any()), bool(stepped.all()))}
        out: dict[str, Any] = {}
        groups, order = self._info_plan(keys)
        for a, cols, entries in groups:
            # the float columns of one source array in one gather (a copy, transposed: each
            # entry a contiguous row of it), then a row each
            g = a[:, cols].T.copy() if cols is not None else None
            for name, mname, j, kind, reward in entries:
                mask, any_, all_ = masks[reward]
                if not any_:
                    continue    # as Gymnasium's vector infos: no entry that no ship has
                if g is not None:
                    v = g[j]
                else:
                    v = a if j is None else a[:, j]
                    v = v != 0 if kind is bool else v.astype(_INFO_DTYPES[kind])
                if not all_:
                    v = np.where(mask, v, np.zeros((), v.dtype))
                out[name] = v
                out[mname] = mask.copy()
        return {k: out[k] for k in order if k in out}
