"""Figures of the engine and governor tests (matplotlib, imported lazily)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from physics.atomic import save_figure
from physics.constants import BAR, RPM

__all__ = ["steady_figure", "governor_ramp_figure", "load_step_figure"]

def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def steady_figure(points, path: str | Path, mv_points=None) -> Path:
    """SFOC, charge-air pressure, exhaust temperatures and AFR along the propeller law."""
    from physics.engine.reference import CLASS_RANGES

    plt = _plt()
    loads = np.array([p.outputs["load"] for p in points]) * 100
    fig, ax = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    series = [
        (ax[0, 0], "sfoc", 1.0, "SFOC [g/kWh]", "sfoc_g_kwh"),
        (ax[0, 1], "p_im", 1.0 / BAR, "charge-air pressure [bar abs]", "charge_air_bar_abs"),
        (ax[1, 0], "t_exh", 1.0, "exhaust temperature [deg C]", "exhaust_cylinder_outlet_c"),
        (ax[1, 1], "afr", 1.0, "air-fuel ratio [-]", "air_fuel_ratio"),
    ]
    for a, key, scale, label, ref in series:
        y = np.array([p.outputs[key] for p in points]) * scale
        if key == "t_exh":
            y = y - 273.15
            y2 = np.array([p.outputs["t_turb_out"] for p in points]) - 273.15
            a.plot(loads, y2, "s-", color="C1", label="after turbine (cycle model)")
            r2 = CLASS_RANGES["exhaust_after_turbine_c"]
            a.fill_between([k * 100 for k in r2], [v[0] for v in r2.values()],
                           [v[1] for v in r2.values()], alpha=0.12, color="C1")
        a.plot(loads, y, "o-", color="C0", label="cycle model" if key != "t_exh" else
               "cylinder outlet (cycle model)")
        if mv_points is not None:
            ym = np.array([p.outputs[key] for p in mv_points]) * scale
            if key == "t_exh":
                ym = ym - 273.15
            a.plot(loads, ym, "x--", color="C2", label="mean-value model")
        r = CLASS_RANGES[ref]
        a.fill_between([k * 100 for k in r], [v[0] for v in r.values()],
                       [v[1] for v in r.values()], alpha=0.15, color="C0",
                       label="class range (project guides)")
        a.axvline(100.0, color="k", lw=0.8, ls=":", label="MCR")
        a.set_ylabel(label)
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    for a in ax[1]:
        a.set_xlabel("load [% MCR], propeller law")
    fig.suptitle("Steady states of the 12-cylinder 51/60-class engine")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=120)
    plt.close(fig)
    return path


def governor_ramp_figure(result, path: str | Path) -> Path:
    """The seed's Figure 1: revolution response to an rpm ramp (+1/3 of the revolutions)."""
    plt = _plt()
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    t = result["t"]
    ax[0].plot(t, result["setpoint"] / RPM, "--", label="setpoint (rate-limited)")
    ax[0].plot(t, result["omega"] / RPM, label="engine speed")
    ax[0].set_ylabel("speed [rpm]")
    ax[0].legend()
    ax[0].grid(True, alpha=0.3)
    ax[1].plot(t, result["rack"], label="fuel rack")
    ax[1].plot(t, result["rack_max"], ":", label="limit (smoke / torque / stop)")
    ax[1].set_ylabel("rack [-]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend()
    ax[1].grid(True, alpha=0.3)
    fig.suptitle("Revolution response to rpm ramp (cf. Acanfora et al. 2022, Fig. 1)")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=120)
    plt.close(fig)
    return path


def load_step_figure(results: dict, path: str | Path) -> Path:
    """Speed, rack (with the smoke limit) and charge air after a 20 % MCR load step."""
    plt = _plt()
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for name, r in results.items():
        t = r["t"]
        ax[0].plot(t, r["omega"] / RPM, label=name)
        k = 24 if name == "cycle" else 1  # cycle model: mean over one cycle
        rack = np.convolve(r["rack"], np.ones(k) / k, mode="valid")
        ax[1].plot(t[k - 1:], rack, label=f"rack, {name}")
        ax[1].plot(t, r["rack_max"], ":", label=f"limit, {name}")
        ax[2].plot(t, r["p_im"] / BAR, label=name)
    ax[0].set_ylabel("speed [rpm]")
    ax[1].set_ylabel("rack [-]")
    ax[2].set_ylabel("charge air [bar abs]")
    ax[2].set_xlabel("time [s]")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle("Load step of 20 % MCR from 50 % MCR (smoke limiter active)")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=120)
    plt.close(fig)
    return path
