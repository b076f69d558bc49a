"""Wave realisations and time traces as :class:`xarray.Dataset` (written to NetCDF)."""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from physics.config.base import to_mapping
from physics.config.sea import SeaStateConfig
from physics.waves.kinematics import elevation
from physics.waves.realisation import WaveComponents
from physics.waves.spectrum import jonswap, period_ratios

__all__ = ["wave_dataset"]


def wave_dataset(sea: SeaStateConfig, components: WaveComponents, t: np.ndarray, *,
                 seed: int | None = None, point=(0.0, 0.0)) -> xr.Dataset:
    """Components, target spectrum and an elevation trace at ``point`` (x, y) [m] over t [s]."""
    t = np.asarray(t, dtype=float)
    ratios = period_ratios(sea.gamma, sea.sigma_a, sea.sigma_b)
    tp = sea.tp if sea.tp is not None else sea.tz * ratios["tp_over_tz"]
    eta = elevation(components, np.asarray([point], dtype=float), t)[:, 0]
    w_grid = np.linspace(0.02, max(3.0, float(components.omega.max()) * 1.2), 600)
    s_target = jonswap(w_grid, sea.hs, tp=sea.tp, tz=sea.tz, gamma=sea.gamma,
                       sigma_a=sea.sigma_a, sigma_b=sea.sigma_b)
    ds = xr.Dataset(
        {
            "eta": ("time", eta, {"units": "m", "long_name": "surface elevation",
                                  "point_x_m": point[0], "point_y_m": point[1]}),
            "amplitude": ("component", components.amplitude, {"units": "m"}),
            "d_omega": ("component", np.full(components.n, np.nan) if components.d_omega is None
                        else components.d_omega, {
                "units": "rad/s",
                "long_name": "frequency width the component represents (a^2/2 = S d_omega)"}),
            "omega": ("component", components.omega, {"units": "rad/s",
                                                      "long_name": "angular frequency"}),
            "wavenumber": ("component", components.wavenumber, {"units": "rad/m"}),
            "direction": ("component", components.direction,
                          {"units": "rad", "long_name": "direction of travel from earth x"}),
            "phase": ("component", components.phase, {"units": "rad"}),
            "spectrum": ("omega_grid", s_target, {"units": "m^2 s/rad",
                                                  "long_name": "target JONSWAP S(omega)"}),
        },
        coords={
            "time": ("time", t, {"units": "s"}),
            "component": np.arange(components.n),
            "omega_grid": ("omega_grid", w_grid, {"units": "rad/s"}),
        },
        attrs={
            "title": "shipsim wave realisation",
            "config": json.dumps(to_mapping(sea)),
            "seed": -1 if seed is None else int(seed),
            "hs_m": sea.hs,
            "tp_s": tp,
            "tz_s": tp / ratios["tp_over_tz"],
            "gamma": sea.gamma,
            "heading_deg": sea.heading_deg,
            "depth_m": float(components.depth) if np.isfinite(components.depth) else -1.0,
        },
    )
    return ds
