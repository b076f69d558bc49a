"""Build the engine's flat parameter array from its config (layout in :mod:`.layout`)."""

from __future__ import annotations

import math
import zipfile
from pathlib import Path

import numpy as np

from physics.config.engine import FIRING_CYLINDER_COUNTS, EngineConfig
from physics.constants import KWH, RPM
from physics.engine import layout as L
from physics.engine import tables, turbomaps

__all__ = ["build_engine_params", "rated_fuel_per_cycle", "default_map_path", "load_mv_maps"]

_SFOC_REF = 185.0e-3 / KWH
"""Reference SFOC of the class at rated power, 185 g/kWh in kg/J: fixes the rated fuel per
cycle that scales the combustion duration (a reference, not a result)."""

MV_GRID = {"n0": 0.25, "dn": 0.125, "f0": 0.0, "df": 0.15, "p0": 1.0e5, "dp": 0.5e5,
           "r0": 0.6, "dr": 0.15}
"""Uniform grid of the mean-value maps: relative speed, relative fuel, intake pressure [Pa],
exhaust/intake pressure ratio (first value and step; sizes in :mod:`layout`)."""


def rated_fuel_per_cycle(cfg: EngineConfig) -> float:
    """Fuel per cylinder and cycle at rated power and the reference SFOC [kg]."""
    g = cfg.geometry
    cycles_per_s = g.rated_speed / (4.0 * math.pi)
    return _SFOC_REF * g.rated_power / (g.n_cylinders * cycles_per_s)


def default_map_path(cfg: EngineConfig) -> Path:
    """Packaged mean-value map file of the engine named in ``cfg`` (may not exist yet)."""
    return Path(__file__).resolve().parents[1] / "data" / "engine" / f"{cfg.name}_mv_maps.npz"


_NOT_IN_MAPS = ("name", "model", "mean_value_maps", "governor")


def cycle_config_hash(cfg: EngineConfig) -> str:
    """SHA-256 (hex, 16 characters) of everything in ``cfg`` the cycle model's maps depend on.

    Every field but the name, the model variant, the map file and the governor: a map file
    stores it (:func:`physics.engine.mapgen.save_maps`) and :func:`load_mv_maps` refuses maps
    made for another engine.
    """
    import hashlib
    import json

    from physics.config.base import to_mapping

    data = {k: v for k, v in to_mapping(cfg).items() if k not in _NOT_IN_MAPS}
    text = json.dumps(data, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def load_mv_maps(path, cfg: EngineConfig | None = None):
    """Read mean-value maps (.npz with etav, imep, texh on the layout grid).

    With ``cfg``, the file's ``config_hash`` must be :func:`cycle_config_hash` of it: maps made
    from another engine configuration are refused (regenerate them with ``shipsim engine
    maps``).
    """
    try:
        with np.load(path, allow_pickle=False) as d:
            maps = {k: np.asarray(d[k], dtype=float) for k in ("etav", "imep", "texh")}
            grid = {k: float(d[k]) for k in MV_GRID}
            stored = str(d["config_hash"]) if "config_hash" in d.files else None
    except (OSError, ValueError, KeyError, zipfile.BadZipFile) as exc:
        raise ValueError(f"mean-value maps {path} cannot be read ({type(exc).__name__}: "
                         f"{str(exc)[:200]}): truncated or not a maps file; regenerate them "
                         "with `shipsim engine maps`") from None
    if cfg is not None:
        want = cycle_config_hash(cfg)
        if stored != want:
            got = "no configuration hash" if stored is None else f"config_hash {stored}"
            raise ValueError(
                f"mean-value maps {path} hold {got}, not {want} of engine {cfg.name!r}: they "
                "were made for another engine configuration; regenerate them with "
                "`shipsim engine maps --config <engine.yaml> --output <file.npz>` and name the "
                "file in the config's mean_value_maps")
    shape = (L.N_MV_N, L.N_MV_F, L.N_MV_P, L.N_MV_R)
    for k, v in maps.items():
        if v.shape != shape:
            raise ValueError(f"mean-value map {path}: '{k}' has shape {v.shape}, expected {shape}")
        if not np.all(np.isfinite(v)):
            raise ValueError(f"mean-value map {path}: '{k}' holds non-finite values")
    return maps, grid


def _check_cylinders(n):
    if n not in FIRING_CYLINDER_COUNTS:
        raise ValueError(f"geometry.n_cylinders = {n} [-]: the firing interval 720/n must be a "
                         "whole number of degrees (allowed "
                         + ", ".join(str(k) for k in FIRING_CYLINDER_COUNTS) + ")")


def _fill_cycle_tables(p, cfg):
    g = cfg.geometry
    theta = np.arange(L.N_CA + 1, dtype=float)
    vol, wall = tables.cylinder_volume(theta, g.bore, g.stroke, g.conrod_length,
                                       g.compression_ratio)
    p[L.T_VOL:L.T_VOL + L.N_CA + 1] = vol
    p[L.T_AWALL:L.T_AWALL + L.N_CA] = wall[:-1]
    th = theta[:-1] + 0.5  # valve areas at mid-step
    for off, v, shift in ((L.T_AIN, cfg.inlet_valves, cfg.inlet_valve_shift_deg),
                          (L.T_AEX, cfg.exhaust_valves, 0.0)):
        lift = tables.valve_lift(th, v.opens_deg + shift, v.closes_deg + shift, v.max_lift)
        curtain = math.pi * v.diameter * lift
        port = 0.25 * math.pi * v.diameter**2
        p[off:off + L.N_CA] = v.discharge_coefficient * v.n_valves * np.minimum(curtain, port)
    ivc = int(round(cfg.inlet_valves.closes_deg + cfg.inlet_valve_shift_deg)) % L.N_CA
    p[L.P_IVC] = ivc
    p[L.P_EVO] = int(round(cfg.exhaust_valves.opens_deg)) % L.N_CA
    p[L.P_V_IVC] = vol[ivc]
    p[L.T_VPOW:L.T_VPOW + L.N_CA] = (vol[ivc] / vol[:-1]) ** tables.POLY_MOTORED
    c = cfg.combustion
    p[L.T_WIEBE_P:L.T_WIEBE_P + L.N_WIEBE] = tables.wiebe_cumulative(c.wiebe_a, c.premixed_shape)
    p[L.T_WIEBE_D:L.T_WIEBE_D + L.N_WIEBE] = tables.wiebe_cumulative(c.wiebe_a,
                                                                    c.diffusion_shape)
    p[L.T_PSI:L.T_PSI + L.N_PSI] = tables.flow_function()


def _fill_turbocharger(p, cfg, base_dir):
    tc = cfg.turbocharger
    comp, turb = tc.compressor, tc.turbine
    if comp.map_file is not None:
        path = Path(comp.map_file)
        if not path.is_absolute() and base_dir is not None:
            path = Path(base_dir) / path
        flow, eta, surge_k = turbomaps.load_compressor_map(path)
    else:
        flow, eta, surge_k = turbomaps.generic_compressor_map()
    p[L.T_C_FLOW:L.T_C_FLOW + L.N_CN * L.N_CH] = flow.ravel()
    p[L.T_C_ETA:L.T_C_ETA + L.N_CN * L.N_CH] = eta.ravel()
    p[L.P_C_SURGE_K] = surge_k  # for reference: the kernels read the tabulated T_C_SURGE
    p[L.T_C_SURGE:L.T_C_SURGE + L.N_CN] = turbomaps.surge_flows(flow, surge_k)
    p[L.P_C_FLOW_D] = comp.design_corrected_flow
    p[L.P_C_HEAD_D] = comp.design_pressure_ratio ** turbomaps.K_COMP - 1.0
    omega_d = comp.design_speed_rpm * RPM
    p[L.P_C_SPEED_D] = omega_d
    p[L.P_C_ETA_MAX] = comp.peak_efficiency
    tflow, teta = turbomaps.generic_turbine_map(turb.design_pressure_ratio)
    p[L.T_T_FLOW:L.T_T_FLOW + L.N_TN * L.N_TP] = tflow.ravel()
    p[L.T_T_ETA:L.T_T_ETA + L.N_TN * L.N_TP] = teta.ravel()
    t_d = turb.design_inlet_temperature
    p_in_d = turb.design_pressure_ratio * (cfg.ambient.pressure + cfg.ambient.back_pressure)
    p[L.P_T_FLOW_D] = (turb.design_mass_flow * math.sqrt(t_d / turbomaps.T_STD)
                       / (p_in_d / turbomaps.P_STD))
    p[L.P_T_SPEED_D] = omega_d / math.sqrt(t_d / turbomaps.T_STD)
    p[L.P_T_ETA_MAX] = turb.peak_efficiency
    # for reference only, read by no kernel: the efficiency map is in the blade speed ratio
    # relative to its optimum, which needs only the design expansion ratio (turbomaps)
    p[L.P_T_BSR_OPT] = turb.design_blade_speed_ratio
    c_s = math.sqrt(2.0 * turbomaps.CP_TURB * t_d
                    * (1.0 - turb.design_pressure_ratio ** -turbomaps.KG_TURB))
    p[L.P_T_RADIUS] = turb.design_blade_speed_ratio * c_s / omega_d
    p[L.P_J_TC] = tc.inertia
    p[L.P_ETA_TC_MECH] = tc.mechanical_efficiency


def _fill_mean_value(p, maps, grid):
    p[L.P_MV_OK] = 1.0
    for key, idx in (("n0", L.P_MV_N0), ("dn", L.P_MV_DN), ("f0", L.P_MV_F0),
                     ("df", L.P_MV_DF), ("p0", L.P_MV_P0), ("dp", L.P_MV_DP),
                     ("r0", L.P_MV_R0), ("dr", L.P_MV_DR)):
        p[idx] = grid[key]
    p[L.T_MV_ETAV:L.T_MV_ETAV + L.N_MV] = maps["etav"].ravel()
    p[L.T_MV_IMEP:L.T_MV_IMEP + L.N_MV] = maps["imep"].ravel()
    p[L.T_MV_TEXH:L.T_MV_TEXH + L.N_MV] = maps["texh"].ravel()


def build_engine_params(cfg: EngineConfig, *, mv_maps=None, base_dir=None,
                        fixed_boundary=False, model: str | None = None) -> np.ndarray:
    """Flat float64 parameter array of the engine (both model variants).

    Parameters
    ----------
    cfg : EngineConfig
        The engine.
    mv_maps : str, Path, tuple, None or False
        Mean-value maps: a file, a ``(maps, grid)`` pair, None for ``cfg.mean_value_maps``
        or the packaged file of the engine's name if it was made from this configuration
        (:func:`cycle_config_hash`), False for none (absent maps leave ``P_MV_OK = 0``). A
        named file made from another configuration is refused.
    base_dir : str or Path, optional
        Folder that relative map file names in the config are resolved against.
    fixed_boundary : bool
        Hold the receivers and turbocharger fixed (cylinder-only runs for map generation).
    model : str, optional
        ``"cycle"`` or ``"mean_value"`` (default ``cfg.model``): sets ``P_MODEL``, which
        :func:`physics.engine.step_kernels.engine_advance` dispatches on.
    """
    g = cfg.geometry
    _check_cylinders(g.n_cylinders)
    p = np.zeros(L.N_PARAMS)
    p[L.P_NCYL] = g.n_cylinders
    p[L.P_VD] = g.displacement
    p[L.P_BORE] = g.bore
    p[L.P_STROKE] = g.stroke
    p[L.P_LHV] = cfg.fuel.lhv
    p[L.P_AFR_ST] = cfg.fuel.afr_stoich
    p[L.P_MF_FULL] = cfg.fuel.full_rack_fuel
    p[L.P_P_AMB] = cfg.ambient.pressure
    p[L.P_T_AMB] = cfg.ambient.temperature
    p[L.P_P_BACK] = cfg.ambient.back_pressure
    m = cfg.manifolds
    p[L.P_V_IM] = m.intake_volume
    p[L.P_V_EM] = m.exhaust_volume
    p[L.P_IC_EFF] = m.intercooler_effectiveness
    p[L.P_T_COOL] = m.coolant_temperature
    p[L.P_FMEP_A] = cfg.friction.a
    p[L.P_FMEP_B] = cfg.friction.b
    p[L.P_FMEP_C] = cfg.friction.c
    p[L.P_WOSCHNI] = cfg.heat_transfer.woschni_scale
    p[L.P_T_WALL] = cfg.heat_transfer.wall_temperature
    c = cfg.combustion
    p[L.P_SOC] = c.start_deg
    p[L.P_SOC_RETARD] = c.start_retard_per_load
    p[L.P_BETA_P] = c.premixed_fraction
    p[L.P_DUR_P] = c.premixed_duration_deg
    p[L.P_DUR_D] = c.diffusion_duration_deg
    p[L.P_DUR_EXP] = c.duration_fuel_exponent
    p[L.P_LAMBDA_REF] = c.lambda_ref
    p[L.P_LAMBDA_GAIN] = c.lambda_duration_gain
    p[L.P_MF_RATED] = rated_fuel_per_cycle(cfg)
    p[L.P_OMEGA_RATED] = g.rated_speed
    p[L.P_FIXED] = 1.0 if fixed_boundary else 0.0
    p[L.P_MODEL] = 1.0 if (model or cfg.model) == "mean_value" else 0.0
    p[L.P_CM_FACTOR] = g.stroke / math.pi
    # Heun's method: within 0.03 % of the converged (1 ms) brake-power fluctuation in head
    # seas (tests/physics/test_engine_substep.py)
    p[L.P_MV_SUBSTEP] = 0.02
    p[L.P_EXH_FILTER_TAU] = 0.5
    # a rack change waits on average half a firing interval for the next inlet closing, then
    # burns about 40 deg after TDC: the mean-value model delays the fuel by that angle
    ivc = cfg.inlet_valves.closes_deg + cfg.inlet_valve_shift_deg
    p[L.P_MV_FUEL_DELAY] = 360.0 / g.n_cylinders + (720.0 + 40.0 - ivc)
    _fill_cycle_tables(p, cfg)
    _fill_turbocharger(p, cfg, base_dir)
    if mv_maps is False:
        mv_maps = None
    elif mv_maps is None:
        mv_maps = cfg.mean_value_maps
        if mv_maps is not None and base_dir is not None and not Path(mv_maps).is_absolute():
            mv_maps = Path(base_dir) / mv_maps
        if mv_maps is None and default_map_path(cfg).is_file():
            packaged = default_map_path(cfg)
            with np.load(packaged) as d:
                made_for = str(d["config_hash"]) if "config_hash" in d.files else None
            # the packaged maps of the engine's name, only if made from this configuration
            # (a variant of it has none: the mean-value model then refuses to run)
            if made_for == cycle_config_hash(cfg):
                mv_maps = packaged
    if mv_maps is not None:
        maps, grid = mv_maps if isinstance(mv_maps, tuple) else load_mv_maps(mv_maps, cfg)
        _fill_mean_value(p, maps, grid)
    return p
