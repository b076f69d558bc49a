"""Results of coupled runs: writing and reading NetCDF files, summary statistics as text.

A run is the :class:`xarray.Dataset` of :meth:`physics.plant.simulator.Simulator.run`. It is
written as NetCDF-4 (``h5netcdf``) with every attribute, so the file holds the whole scenario
config that produced it (``attrs['scenario']``, JSON) and the seed.

The summary gives, for the key variables, the mean, standard deviation, minimum and maximum
over the recorded time (the calm-water settling is not recorded, so there is no transient to
cut unless ``skip`` [s] asks for it), and, for two runs of the *same* wave realisation at
different heights (the seed's Hs 6.5 m and its 1:2 copy at 3.25 m), the ratios of the standard
deviations and of the mean changes relative to still water: a linear plant would give exactly
the height ratio (2) for every variable, so departures from it measure the non-linearity.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from physics.atomic import atomic_path

__all__ = ["KEY_VARIABLES", "write_run", "read_run", "scenario_mapping", "label",
           "statistics", "port_starboard_correlation", "summary_table", "same_realisation"]

KEY_VARIABLES = (
    "wave_cg", "speed", "heave", "pitch", "roll", "h_over_r", "thrust", "propeller_rpm",
    "propeller_torque", "engine_rpm", "engine_power", "sfoc", "exhaust_temperature",
    "charge_air_pressure", "compressor_pressure_ratio", "surge_margin", "fuel_rack",
    "fuel_rate",
)
"""Variables of the summary table (side variables get one row per side)."""


def write_run(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a run to NetCDF-4 with every attribute (``engine="h5netcdf"``); returns the path.

    The parent folder is created if needed; an existing file is replaced atomically (a
    reader sees the old file or the new one, :func:`physics.atomic.atomic_path`).
    """
    path = Path(path)
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    return path


def read_run(path: str | Path) -> xr.Dataset:
    """Read a run written by :func:`write_run`, fully into memory (the file is closed).

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is not a shipsim run (no ``scenario`` attribute).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"run file {str(path)!r} not found")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        ds = ds.load()
    if "scenario" not in ds.attrs:
        raise ValueError(f"{path}: not a shipsim run (no 'scenario' attribute)")
    return ds


def scenario_mapping(ds: xr.Dataset) -> dict:
    """The scenario config that produced the run, as plain data (parsed ``attrs['scenario']``)."""
    return json.loads(ds.attrs["scenario"])


def label(ds: xr.Dataset) -> str:
    """Short label of a run: the scenario name, with Hs [m] and the seed."""
    name = scenario_mapping(ds).get("name", "run")
    hs = float(ds.attrs.get("hs_m", 0.0))
    return f"{name} (Hs {hs:.2f} m, seed {ds.attrs.get('seed', '?')})"


def _window(ds: xr.Dataset, skip: float) -> xr.Dataset:
    if skip <= 0:
        return ds
    return ds.sel(time=ds["time"] >= float(ds["time"][0]) + skip)


def statistics(ds: xr.Dataset, variables=KEY_VARIABLES, skip: float = 0.0) -> dict:
    """Mean, std, min and max of each variable (per side for side variables).

    Parameters
    ----------
    ds : Dataset
        A run.
    variables : sequence of str
        Variable names (those missing from ``ds`` are left out).
    skip : float
        Initial time left out [s] (>= 0).

    Returns
    -------
    dict
        ``{row: {"units", "mean", "std", "min", "max"}}`` with rows ``name`` or
        ``name[side]``.
    """
    if not skip >= 0:
        raise ValueError(f"skip = {skip!r} s is outside the allowed range >= 0 s")
    w = _window(ds, skip)
    rows = {}
    for name in variables:
        if name not in w:
            continue
        da = w[name]
        sides = list(da["side"].values) if "side" in da.dims else [None]
        for side in sides:
            v = np.asarray(da.sel(side=side).values if side is not None else da.values, float)
            v = v[np.isfinite(v)]
            key = name if side is None else f"{name}[{side}]"
            if v.size == 0:
                rows[key] = {"units": da.attrs.get("units", ""), "mean": math.nan,
                             "std": math.nan, "min": math.nan, "max": math.nan}
                continue
            rows[key] = {"units": da.attrs.get("units", ""), "mean": float(v.mean()),
                         "std": float(v.std()), "min": float(v.min()), "max": float(v.max())}
    return rows


def port_starboard_correlation(ds: xr.Dataset, variable: str = "engine_power",
                               skip: float = 0.0) -> float:
    """Zero-lag correlation coefficient [-] of the port and starboard fluctuations.

    +1: the two drive lines move together (head seas, no roll); near -1: in antiphase (the
    seed's parametric roll). NaN when either side does not fluctuate.
    """
    w = _window(ds, skip)[variable]
    a = np.asarray(w.sel(side="port").values, float)
    b = np.asarray(w.sel(side="starboard").values, float)
    a = a - a.mean()
    b = b - b.mean()
    den = math.sqrt(float(a @ a) * float(b @ b))
    if not den > 0:
        return math.nan
    return float(a @ b) / den


def same_realisation(a: xr.Dataset, b: xr.Dataset) -> bool:
    """Whether two runs sail the same wave realisation (sea state, seed, components, speed)."""
    sa, sb = scenario_mapping(a), scenario_mapping(b)
    return (sa["sea_state"] == sb["sea_state"] and a.attrs.get("seed") == b.attrs.get("seed")
            and a.attrs.get("wave_components") == b.attrs.get("wave_components")
            and sa["speed_kn"] == sb["speed_kn"] and sa.get("fidelity") == sb.get("fidelity"))


def _fmt(v: float) -> str:
    if not math.isfinite(v):
        return "nan"
    if v != 0 and (abs(v) >= 1e5 or abs(v) < 1e-3):
        return f"{v:.3e}"
    return f"{v:.4g}"


def summary_table(runs, skip: float = 0.0, variables=KEY_VARIABLES) -> str:
    """Summary statistics of one or several runs as a plain-text table.

    For each run: mean / std / min / max of the key variables, the zero-lag port-starboard
    correlation of the engine power and the propeller torque. For each pair of runs of the same
    realisation with different ``wave_scale`` (larger over smaller): the ratio of the standard
    deviations and, where a still-water run of the same speed is among ``runs``, the ratio of
    the mean changes from still water.

    Parameters
    ----------
    runs : Dataset or sequence of Dataset
        The runs.
    skip : float
        Initial time left out of every statistic [s].
    variables : sequence of str
        Variables of the table (default :data:`KEY_VARIABLES`).
    """
    if isinstance(runs, xr.Dataset):
        runs = [runs]
    runs = list(runs)
    lines = []
    stats = [statistics(ds, variables, skip) for ds in runs]
    for ds, st in zip(runs, stats, strict=True):
        t = ds["time"].values
        lines.append(f"== {label(ds)}: {t[0]:.1f} .. {t[-1]:.1f} s, "
                     f"stop: {ds.attrs.get('stop_reason', '?')}, "
                     f"engine model: {ds.attrs.get('engine_model', '?')}")
        lines.append(f"{'variable':<34}{'units':>8}{'mean':>12}{'std':>12}{'min':>12}{'max':>12}")
        for key, r in st.items():
            lines.append(f"{key:<34}{r['units']:>8}{_fmt(r['mean']):>12}{_fmt(r['std']):>12}"
                         f"{_fmt(r['min']):>12}{_fmt(r['max']):>12}")
        for var in ("engine_power", "propeller_torque"):
            if var in ds:
                c = port_starboard_correlation(ds, var, skip)
                lines.append(f"port-starboard correlation of {var}: {_fmt(c)}")
        lines.append("")
    still = {scenario_mapping(ds)["speed_kn"]: st for ds, st in zip(runs, stats, strict=True)
             if float(ds.attrs.get("hs_m", 0.0)) == 0.0}
    for i in range(len(runs)):
        for j in range(len(runs)):
            a, b = runs[i], runs[j]
            ka = scenario_mapping(a)["wave_scale"]
            kb = scenario_mapping(b)["wave_scale"]
            waves = min(float(a.attrs.get("hs_m", 0.0)), float(b.attrs.get("hs_m", 0.0)))
            if i == j or not kb > ka or not waves > 0 or not same_realisation(a, b):
                continue
            calm = still.get(scenario_mapping(a)["speed_kn"])
            lines.append(f"== ratios {scenario_mapping(b)['name']} / {scenario_mapping(a)['name']}"
                         f" (wave heights {kb / ka:.3g} : 1; a linear plant gives "
                         f"{kb / ka:.3g} for both)")
            lines.append(f"{'variable':<34}{'std ratio':>12}{'mean-change ratio':>20}")
            for key in stats[j]:
                if key not in stats[i]:
                    continue
                sa, sb = stats[i][key]["std"], stats[j][key]["std"]
                r_std = sb / sa if sa > 0 else math.nan
                r_mean = math.nan
                if calm is not None and key in calm:
                    da = stats[i][key]["mean"] - calm[key]["mean"]
                    db = stats[j][key]["mean"] - calm[key]["mean"]
                    r_mean = db / da if abs(da) > 1e-12 * max(1.0, abs(calm[key]["mean"])) \
                        else math.nan
                lines.append(f"{key:<34}{_fmt(r_std):>12}{_fmt(r_mean):>20}")
            lines.append("")
    return "\n".join(lines)
