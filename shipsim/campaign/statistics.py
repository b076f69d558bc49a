"""Summary statistics a campaign records per run.

``simulate`` campaigns: :data:`SIMULATE_STATISTICS`, computed by :func:`simulate_statistics`
from the coupled run's :class:`xarray.Dataset` after the campaign's ``warmup``. Side variables
(the two propellers and engines) are summarised as the worse side (``max``) where the
statistic is a criterion (emergence, limiter time) and as the mean of the sides otherwise.
``evaluate`` campaigns: the evaluation's episode metrics (:data:`agents.evaluate.METRICS`,
without the changes against a reference, which the figures form from the store) and
``power_std``, the mean of the two engines' brake-power standard deviations.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = ["SIMULATE_STATISTICS", "evaluate_statistics", "statistic_names", "check_record",
           "simulate_statistics", "statistic_units"]

EMERGENCE_H_OVER_R = 1.0
"""A propeller is emerged while its shaft submergence h is less than its radius R (h/R < 1:
the blade tips pass through the surface)."""


def _finite(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, float)
    return v[np.isfinite(v)]


def _rms(v: np.ndarray) -> float:
    v = _finite(v)
    return float(np.sqrt(np.mean(v * v))) if v.size else math.nan


def _mean_std(ds, name: str) -> float:
    """Mean over the sides of each side's standard deviation."""
    v = np.asarray(ds[name].values, float)
    return float(np.mean([np.nanstd(v[:, k]) for k in range(v.shape[1])]))


def _emergence_fraction(ds) -> float:
    h = np.asarray(ds["h_over_r"].values, float)
    return float(np.max(np.mean(h < EMERGENCE_H_OVER_R, axis=0)))


def _emergence_per_hour(ds) -> float:
    """Emergences (downcrossings of h/R = 1) per hour of recorded time, the worse side."""
    h = np.asarray(ds["h_over_r"].values, float)
    t = np.asarray(ds["time"].values, float)
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    if span <= 0.0:
        return math.nan
    below = h < EMERGENCE_H_OVER_R
    starts = np.sum(below[1:] & ~below[:-1], axis=0)
    return float(np.max(starts) * 3600.0 / span)


RACK_STOP_MARGIN = 1e-6
"""A rack within this of the mechanical stop (``rack_max``) is on the stop [-]."""


def _limited_fraction(ds) -> float:
    rack = np.asarray(ds["fuel_rack"].values, float)
    lim = ((rack >= float(ds.attrs["rack_max"]) - RACK_STOP_MARGIN)
           | (np.asarray(ds["torque_limited"].values) > 0.5)
           | (np.asarray(ds["smoke_limited"].values) > 0.5))
    return float(np.max(np.mean(lim, axis=0)))


def _above_mcr(ds) -> float:
    p = np.asarray(ds["engine_power"].values, float)
    return float(np.max(np.mean(p > float(ds.attrs["engine_mcr_kw"]), axis=0)))


SIMULATE_STATISTICS: dict[str, tuple[str, str, Callable[[Any], float]]] = {
    "speed_mean": ("kn", "mean ship speed", lambda ds: float(np.nanmean(ds["speed"].values))),
    "speed_loss": ("kn", "calm-water speed at the setting minus the mean speed in waves",
                   lambda ds: float(ds.attrs["calm_water_speed_kn"]
                                    - np.nanmean(ds["speed"].values))),
    "speed_loss_pct": ("%", "speed loss over the calm-water speed at the setting",
                       lambda ds: float(100.0 * (1.0 - np.nanmean(ds["speed"].values)
                                                 / ds.attrs["calm_water_speed_kn"]))),
    "roll_rms": ("deg", "RMS roll angle", lambda ds: _rms(ds["roll"].values)),
    "roll_max": ("deg", "largest roll angle (magnitude)",
                 lambda ds: float(np.nanmax(np.abs(ds["roll"].values)))),
    "pitch_rms": ("deg", "RMS pitch angle about the calm-water trim",
                  lambda ds: _rms(ds["pitch"].values - np.nanmean(ds["pitch"].values))),
    "heave_std": ("m", "heave standard deviation", lambda ds: float(np.nanstd(
        ds["heave"].values))),
    "emergence_fraction": ("-", "share of time a propeller is emerged (h/R < 1), worse side",
                           _emergence_fraction),
    "emergence_per_hour": ("1/h", "propeller emergences per hour (downcrossings of h/R = 1), "
                                  "worse side", _emergence_per_hour),
    "engine_power_mean": ("kW", "mean brake power per engine",
                          lambda ds: float(np.nanmean(ds["engine_power"].values))),
    "engine_power_std": ("kW", "brake-power standard deviation, mean of the engines",
                         lambda ds: _mean_std(ds, "engine_power")),
    "engine_limited_fraction": ("-", "share of time an engine's rack is on a limit (the "
                                     "mechanical stop, the torque or the smoke limiter), "
                                     "worse engine", _limited_fraction),
    "engine_above_mcr_fraction": ("-", "share of time an engine is above MCR, worse engine",
                                  _above_mcr),
    "engine_rpm_std": ("rpm", "engine-speed standard deviation, mean of the engines",
                       lambda ds: _mean_std(ds, "engine_rpm")),
    "fuel_rate_mean": ("kg/s", "mean fuel mass flow, both engines",
                       lambda ds: float(np.nansum(np.nanmean(ds["fuel_rate"].values,
                                                             axis=0)))),
    "simulated": ("s", "simulated time recorded (less than the duration if the run stopped)",
                  lambda ds: float(ds["time"].values[-1]) if ds.sizes["time"] else 0.0),
}
"""name: (unit, description, function of the run after the warmup) of simulate campaigns."""


def evaluate_statistics() -> dict[str, tuple[str, str]]:
    """name: (unit, description) of evaluate campaigns."""
    from agents.evaluate import EPISODE_METRICS, METRICS

    out = {"power_std": ("MW", "brake-power std, mean of the engines")}
    out.update({k: METRICS[k] for k in EPISODE_METRICS})
    return out


def _available(kind: str) -> dict[str, tuple]:
    return SIMULATE_STATISTICS if kind == "simulate" else evaluate_statistics()


def statistic_names(camp) -> tuple[str, ...]:
    """The statistics a campaign records (its ``record.statistics`` or all of its kind's)."""
    chosen = camp.settings.record.statistics
    return tuple(chosen) if chosen is not None else tuple(_available(camp.settings.kind))


def statistic_units(camp) -> dict[str, tuple[str, str]]:
    """name: (unit, description) of the campaign's statistics."""
    avail = _available(camp.settings.kind)
    return {n: (avail[n][0], avail[n][1]) for n in statistic_names(camp)}


def check_record(camp) -> None:
    """Refuse unknown statistics, history variables and criteria, naming the known ones."""
    from physics.config.base import ConfigError

    kind = camp.settings.kind
    avail = _available(kind)
    for n in camp.settings.record.statistics or ():
        if n not in avail:
            raise ConfigError(f"unknown statistic {n!r} of a {kind} campaign; known: "
                              f"{', '.join(avail)}", file=camp.file, key="record.statistics")
    names = statistic_names(camp)
    for c in camp.criteria:
        if c.statistic not in names:
            raise ConfigError(f"criterion on {c.statistic!r}, which the campaign does not "
                              f"record ({', '.join(names)})", file=camp.file, key="criteria")
    if camp.settings.record.time_histories:
        from physics.plant.signals import dataset_variables

        known = [sig.name for sig, _ in dataset_variables()]
        for v in camp.settings.record.time_histories:
            if v not in known:
                raise ConfigError(f"unknown variable {v!r}; known: {', '.join(known)}",
                                  file=camp.file, key="record.time_histories")


def simulate_statistics(ds, names, warmup: float) -> dict[str, float]:
    """The statistics ``names`` of a coupled run after ``warmup`` [s] (NaN if none is left)."""
    t = np.asarray(ds["time"].values, float)
    w = ds.isel(time=np.flatnonzero(t >= (t[0] if t.size else 0.0) + warmup))
    if w.sizes["time"] < 2:
        return {n: (float(t[-1]) if n == "simulated" and t.size else math.nan) for n in names}
    return {n: float(SIMULATE_STATISTICS[n][2](w if n != "simulated" else ds)) for n in names}
