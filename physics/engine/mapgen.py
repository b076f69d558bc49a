"""Generate the mean-value maps from the crank-angle model (``shipsim engine maps``).

Each grid point (relative speed, relative fuel, charge-air pressure, exhaust/charge-air pressure
ratio) is a cylinder-only run of the cycle model: the receivers are held at the point's
pressures (charge-air temperature from the compressor at the map's peak efficiency and the
cooler; exhaust receiver at ``T_EM_MAP``), one cylinder is run for ``WARMUP_CYCLES`` cycles to
wash out the start, and the volumetric efficiency, net indicated mean effective pressure and
enthalpy-mean outlet temperature are taken over the next ``MEASURE_CYCLES`` cycles.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from physics.atomic import atomic_path
from physics.config.engine import EngineConfig
from physics.engine import layout as L
from physics.engine.cycle_kernels import engine_cycle_advance
from physics.engine.gas import burnt_fraction, gas_t_from_h
from physics.engine.model import Engine
from physics.engine.params import MV_GRID, default_map_path
from physics.engine.turbomaps import K_COMP

__all__ = ["generate_maps", "save_maps", "map_grid", "cylinder_point", "T_EM_MAP"]

T_EM_MAP = 750.0
"""Exhaust receiver temperature held in the map runs [K] (it only matters for back-flow)."""
WARMUP_CYCLES = 3
MEASURE_CYCLES = 2


def map_grid():
    """The four grid axes: relative speed [-], relative fuel [-], p_im [Pa], p_em/p_im [-]."""
    g = MV_GRID
    return (g["n0"] + g["dn"] * np.arange(L.N_MV_N), g["f0"] + g["df"] * np.arange(L.N_MV_F),
            g["p0"] + g["dp"] * np.arange(L.N_MV_P), g["r0"] + g["dr"] * np.arange(L.N_MV_R))


def _charge_air_temperature(cfg: EngineConfig, p_im: float) -> float:
    t1 = cfg.ambient.temperature
    pr = max(p_im / cfg.ambient.pressure, 1.0)
    t2 = t1 * (1.0 + (pr**K_COMP - 1.0) / cfg.turbocharger.compressor.peak_efficiency)
    return t2 - cfg.manifolds.intercooler_effectiveness * (t2 - cfg.manifolds.coolant_temperature)


def cylinder_point(engine: Engine, n_rel: float, f_rel: float, p_im: float, ratio: float):
    """One map point: (eta_v [-], net imep [Pa], T_exh [K]) from a cylinder-only cycle run.

    ``engine`` must be built with ``fixed_boundary=True``.
    """
    p = engine.params
    cfg = engine.cfg
    omega = n_rel * engine.rated_speed
    fuel = f_rel * p[L.P_MF_RATED]
    t_im = _charge_air_temperature(cfg, p_im)
    state = engine.initial_state(p_im=p_im, p_em=ratio * p_im, t_im=t_im, t_em=T_EM_MAP)
    out = np.zeros(L.N_OUTPUTS)
    cycle = 4.0 * math.pi / omega
    engine_cycle_advance(p, state, WARMUP_CYCLES * cycle + 1e-9, omega, fuel, out)
    s0 = state.copy()
    engine_cycle_advance(p, state, MEASURE_CYCLES * cycle, omega, fuel, out)
    d = state[L.S_ACC:L.S_ACC + L.N_ACC] - s0[L.S_ACC:L.S_ACC + L.N_ACC]
    ncyl = cfg.geometry.n_cylinders
    n_cyc = MEASURE_CYCLES * ncyl
    rho = p_im / (287.05 * t_im)
    etav = d[L.A_CYL_IN] / (n_cyc * rho * p[L.P_VD])
    imep = d[L.A_IND_WORK] / (n_cyc * p[L.P_VD])
    m_out = d[L.A_CYL_OUT]
    x = burnt_fraction(m_out, d[L.A_FUEL_MASS], cfg.fuel.afr_stoich)
    texh = gas_t_from_h(d[L.A_CYL_OUT_ENTH] / m_out, x) if m_out > 0.0 else T_EM_MAP
    return etav, imep, texh


def generate_maps(cfg: EngineConfig, *, progress=None):
    """All map points. Returns ``(maps, grid)`` as taken by ``build_engine_params(mv_maps=)``.

    One cylinder is resolved (the map describes one cylinder; all are identical).
    """
    g = cfg.geometry
    one = dataclasses.replace(cfg, model="cycle", geometry=dataclasses.replace(
        g, n_cylinders=1, rated_power=g.rated_power / g.n_cylinders))
    engine = Engine.from_config(one, fixed_boundary=True, mv_maps=False)
    ns, fs, ps, rs = map_grid()
    shape = (L.N_MV_N, L.N_MV_F, L.N_MV_P, L.N_MV_R)
    maps = {k: np.zeros(shape) for k in ("etav", "imep", "texh")}
    for i, n in enumerate(ns):
        for j, f in enumerate(fs):
            for k, pim in enumerate(ps):
                for m, r in enumerate(rs):
                    ev, im, te = cylinder_point(engine, n, f, pim, r)
                    maps["etav"][i, j, k, m] = ev
                    maps["imep"][i, j, k, m] = im
                    maps["texh"][i, j, k, m] = te
        if progress is not None:
            progress(i + 1, len(ns))
    return maps, dict(MV_GRID)


def save_maps(cfg: EngineConfig, maps, grid, path: str | Path | None = None) -> Path:
    """Write the maps (.npz) and return the path.

    The file holds the grid, the engine name and the
    :func:`~physics.engine.params.cycle_config_hash` of ``cfg``.
    """
    from physics.engine.params import cycle_config_hash

    path = Path(path) if path is not None else default_map_path(cfg)
    with atomic_path(path) as tmp:
        np.savez_compressed(tmp, engine=cfg.name, config_hash=cycle_config_hash(cfg), **maps,
                            **{k: float(v) for k, v in grid.items()})
    return path
