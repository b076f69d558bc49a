"""Public API of the engine: build parameters, initial state, advance (either model variant).

Example:
-------
>>> from physics.engine.model import Engine
>>> eng = Engine.from_file("engines/medium_speed_12v51.yaml")   # doctest: +SKIP
>>> state = eng.initial_state(load=0.75)                          # doctest: +SKIP
>>> out = eng.new_outputs()                                       # doctest: +SKIP
>>> eng.advance(state, 0.01, 53.8, 0.012, out)                    # doctest: +SKIP
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from physics.config.engine import EngineConfig
from physics.config.loader import load, resolve_config_path
from physics.engine import layout as L
from physics.engine.cycle_kernels import engine_cycle_advance
from physics.engine.gas import gas_r, gas_u
from physics.engine.meanvalue_kernels import engine_mv_advance
from physics.engine.params import build_engine_params

__all__ = ["Engine", "load_engine_config", "DEFAULT_ENGINE"]

DEFAULT_ENGINE = "engines/medium_speed_12v51.yaml"
"""The packaged 12-cylinder engine."""


def load_engine_config(path: str | Path = DEFAULT_ENGINE) -> EngineConfig:
    """Load an engine YAML (absolute, relative to the working folder, or to ``configs/``)."""
    return load(EngineConfig, path)


@dataclasses.dataclass
class Engine:
    """An engine: its config, the flat parameter array and which kernel advances it.

    Attributes
    ----------
    cfg : EngineConfig
        The engine config.
    params : ndarray
        Flat parameters (:mod:`physics.engine.layout`).
    model : str
        ``"cycle"`` or ``"mean_value"``.
    """

    cfg: EngineConfig
    params: np.ndarray
    model: str

    @classmethod
    def from_config(cls, cfg: EngineConfig, *, model: str | None = None, mv_maps=None,
                    base_dir=None, fixed_boundary: bool = False) -> Engine:
        """Build from a config; ``model`` overrides ``cfg.model``.

        Raises
        ------
        ValueError
            If the mean-value variant is asked for and no maps exist.
        """
        model = model or cfg.model
        if model not in ("cycle", "mean_value"):
            raise ValueError(f"engine.model = {model!r}; allowed: 'cycle', 'mean_value'")
        params = build_engine_params(cfg, mv_maps=mv_maps, base_dir=base_dir,
                                     fixed_boundary=fixed_boundary, model=model)
        if model == "mean_value" and params[L.P_MV_OK] != 1.0:
            raise ValueError(
                f"engine.model = 'mean_value' but engine {cfg.name!r} has no mean-value maps "
                "made from its configuration (the packaged maps are for the packaged engine "
                "only); generate them with `shipsim engine maps --config <engine.yaml> --output "
                "<file.npz>` and set engine.mean_value_maps")
        return cls(cfg=cfg, params=params, model=model)

    @classmethod
    def from_file(cls, path: str | Path = DEFAULT_ENGINE, **kwargs) -> Engine:
        """Load the YAML at ``path`` and build (keyword arguments as :meth:`from_config`)."""
        full = resolve_config_path(path)
        return cls.from_config(load_engine_config(full), base_dir=full.parent, **kwargs)

    @property
    def n_states(self) -> int:
        """Length of the state slice [-]."""
        if self.model == "mean_value":
            return L.N_STATES_MV
        return L.n_states_cycle(self.cfg.geometry.n_cylinders)

    @property
    def rated_speed(self) -> float:
        """Rated crankshaft speed [rad/s]."""
        return self.cfg.geometry.rated_speed

    @property
    def rated_torque(self) -> float:
        """Brake torque at MCR [N m]."""
        return self.cfg.geometry.rated_power / self.cfg.geometry.rated_speed

    def new_outputs(self) -> np.ndarray:
        """A zeroed output array (N_OUTPUTS,)."""
        return np.zeros(L.N_OUTPUTS)

    def initial_state(self, load: float = 0.75, *, p_im: float | None = None,
                      p_em: float | None = None, t_im: float = 320.0,
                      t_em: float = 750.0) -> np.ndarray:
        """A plausible starting state near ``load`` (share of MCR on the propeller law).

        Receivers are filled at the given (or estimated) pressures [Pa] and temperatures [K],
        the cylinders at the intake conditions, the turbocharger at a speed that roughly
        matches. A run then settles to the true operating point.
        """
        p = self.params
        cfg = self.cfg
        pr_d = cfg.turbocharger.compressor.design_pressure_ratio
        p_amb = cfg.ambient.pressure
        if p_im is None:
            p_im = p_amb * (1.0 + (pr_d - 1.0) * load)
        if p_em is None:
            p_em = 0.85 * p_im
        s = np.zeros(self.n_states)
        r_a = gas_r(0.0)
        m_im = p_im * p[L.P_V_IM] / (r_a * t_im)
        s[L.S_IM_M] = m_im
        s[L.S_IM_U] = m_im * gas_u(t_im, 0.0)
        x_em = 0.5
        m_em = p_em * p[L.P_V_EM] / (gas_r(x_em) * t_em)
        s[L.S_EM_M] = m_em
        s[L.S_EM_U] = m_em * gas_u(t_em, x_em)
        s[L.S_EM_F] = x_em * m_em / (1.0 + cfg.fuel.afr_stoich)
        s[L.S_TC_OMEGA] = p[L.P_C_SPEED_D] * math.sqrt(max(load, 0.05))
        s[L.S_TEXH_FILT] = t_em
        s[L.S_LAMBDA] = 2.0
        s[L.S_MV_FUEL] = p[L.P_MF_RATED] * max(load, 0.0) ** (2.0 / 3.0)
        if self.model == "cycle":
            n = cfg.geometry.n_cylinders
            for k in range(n):
                idx = (-k * (L.N_CA // n)) % L.N_CA
                b = L.S_CYL + k * L.N_CYL_STATES
                vol = p[L.T_VOL + idx]
                m = p_im * vol / (r_a * t_im)
                s[b + L.C_M] = m
                s[b + L.C_U] = m * gas_u(t_im, 0.0)
                s[b + L.C_PREF] = p_im
                s[b + L.C_TREF] = t_im
                s[b + L.C_ETA_C] = 1.0
        return s

    def advance(self, state: np.ndarray, dt: float, omega: float, fuel: float,
                out: np.ndarray) -> None:
        """Advance ``state`` in place over ``dt`` [s] (either kernel).

        ``omega`` is the crankshaft speed [rad/s], ``fuel`` the fuel per cylinder and cycle
        [kg]; outputs are written into ``out`` (layout ``O_*``). A speed of 0 or below is the
        kernels' stall (``O_STATUS`` 2), not an error; a negative or non-finite step or fuel is.
        """
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError(f"dt = {dt!r} s; allowed: finite > 0")
        if not math.isfinite(omega):
            raise ValueError(f"omega = {omega!r} rad/s; allowed: finite")
        f_max = 2.0 * self.params[L.P_MF_FULL]
        if not (math.isfinite(fuel) and 0.0 <= fuel <= f_max):
            raise ValueError(f"fuel = {fuel!r} kg per cylinder and cycle; allowed: 0 to "
                             f"{f_max:.4g} (twice the full-rack fuel)")
        if self.model == "cycle":
            engine_cycle_advance(self.params, state, dt, omega, fuel, out)
        else:
            engine_mv_advance(self.params, state, dt, omega, fuel, out)
