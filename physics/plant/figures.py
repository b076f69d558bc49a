"""Figures of coupled runs (matplotlib, Agg backend), read from the run Datasets only.

One function per figure family of the seed (Acanfora et al. 2022), each taking one run or a
sequence of runs (overlaid, as the seed's still water / Hs 3.25 m / Hs 6.5 m comparison) and a
PNG path, returning the path:

* :func:`wave_trains_figure` - incident-wave elevation at the CG and the bow (Fig. 2);
* :func:`motions_figure` - heave, pitch, roll and speed (Fig. 3, upper part; Fig. 6);
* :func:`propeller_figure` - h/R, propeller revolutions and torque (Fig. 3, lower part);
* :func:`engine_figure` - brake power, SFOC, exhaust temperature at cylinder outlet (Fig. 4);
* :func:`compressor_map_figure` - the compressor map (speed lines, surge line) with the
  operating points (Fig. 5); the map is rebuilt from the engine config held in
  ``attrs['scenario']``;
* :func:`port_starboard_figure` - port and starboard propellers and engines against roll
  (the parametric-roll case, Fig. 7);
* :func:`governor_figure` - setpoint and engine revolutions, fuel rack (the governor ramp,
  Fig. 1).

:func:`run_figures` draws the set that fits one run; :func:`comparison_figures` the overlays.
For side variables the overlays show the port side (identical to starboard in head seas
without roll).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from physics.atomic import save_figure

__all__ = ["wave_trains_figure", "motions_figure", "propeller_figure", "engine_figure",
           "compressor_map_figure", "port_starboard_figure", "governor_figure", "run_figures",
           "comparison_figures", "compressor_map_lines", "figure_families"]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _runs(runs) -> list[xr.Dataset]:
    if isinstance(runs, xr.Dataset):
        return [runs]
    runs = list(runs)
    if not runs:
        raise ValueError("no runs to plot: give at least one Dataset")
    return runs


def _name(ds: xr.Dataset) -> str:
    sc = json.loads(ds.attrs["scenario"])
    return f"{sc.get('name', 'run')} (Hs {float(ds.attrs.get('hs_m', 0.0)):.2f} m)"


_PALETTE = ("tab:blue", "tab:red", "tab:orange", "tab:purple", "tab:brown", "tab:pink",
            "tab:gray", "tab:olive", "tab:cyan")


def _styles(runs) -> list[dict]:
    """Still water dash-dotted green as in the seed; wave runs solid, blue then red ..."""
    out, k = [], 0
    for ds in runs:
        if float(ds.attrs.get("hs_m", 0.0)) == 0.0:
            out.append({"color": "tab:green", "linestyle": "-.", "linewidth": 1.2})
        else:
            out.append({"color": _PALETTE[k % len(_PALETTE)], "linestyle": "-",
                        "linewidth": 0.9})
            k += 1
    return out


def _side(ds: xr.Dataset, name: str, side: str = "port") -> np.ndarray:
    da = ds[name]
    return da.sel(side=side).values if "side" in da.dims else da.values


def _save(fig, path) -> Path:
    plt = _plt()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path


def _panels(runs, rows, path, title, side="port", refs=None) -> Path:
    """Stacked time histories: ``rows`` is a list of (variable, y label).

    ``refs`` maps a variable to (dataset attribute, label): a horizontal line at that value of
    the first run that has it (e.g. the engine's MCR on the brake power).
    """
    plt = _plt()
    runs = _runs(runs)
    fig, ax = plt.subplots(len(rows), 1, figsize=(10, 2.1 * len(rows) + 0.6), sharex=True,
                           squeeze=False)
    ax = ax[:, 0]
    styles = _styles(runs)
    for a, (var, ylabel) in zip(ax, rows, strict=True):
        for ds, st in zip(runs, styles, strict=True):
            if var in ds:
                a.plot(ds["time"].values, _side(ds, var, side), label=_name(ds), **st)
        ref = (refs or {}).get(var)
        if ref is not None:
            value = next((float(ds.attrs[ref[0]]) for ds in runs if ref[0] in ds.attrs), None)
            if value is not None:
                a.axhline(value, color="k", lw=0.8, ls=":", label=ref[1])
        a.set_ylabel(ylabel)
        a.grid(True, alpha=0.3)
    # above the first panel, not over the data
    ax[0].legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=4,
                 frameon=False, borderaxespad=0.2)
    ax[-1].set_xlabel("time [s]")
    fig.suptitle(title)
    return _save(fig, path)


def wave_trains_figure(runs, path) -> Path:
    """Incident-wave elevation at the CG and at the forward perpendicular [m] (seed Fig. 2)."""
    return _panels(runs, [("wave_cg", "wave at CG [m]"), ("wave_bow", "wave at bow [m]")], path,
                   "Irregular wave trains (cf. Acanfora et al. 2022, Fig. 2)")


def motions_figure(runs, path) -> Path:
    """Heave [m], pitch [deg], roll [deg] and speed [kn] (seed Figs. 3 and 6)."""
    return _panels(runs, [("heave", "heave [m]"), ("pitch", "pitch [deg]"),
                          ("roll", "roll [deg]"), ("speed", "speed [kn]")], path,
                   "Ship motions and speed (cf. Acanfora et al. 2022, Figs. 3 and 6)")


def propeller_figure(runs, path, side: str = "port") -> Path:
    """h/R [-], propeller revolutions [rpm] and torque [kN m] of one side (seed Fig. 3)."""
    return _panels(runs, [("h_over_r", f"h/R {side} [-]"),
                          ("propeller_rpm", f"propeller rev. {side} [rpm]"),
                          ("propeller_torque", f"propeller torque {side} [kN m]")], path,
                   "Propeller behaviour (cf. Acanfora et al. 2022, Fig. 3)", side)


def engine_figure(runs, path, side: str = "port") -> Path:
    """Brake power [kW], SFOC [g/kWh], exhaust temperature [deg C] of one side (seed Fig. 4)."""
    return _panels(runs, [("engine_power", f"brake power {side} [kW]"),
                          ("sfoc", "SFOC [g/kWh]"),
                          ("exhaust_temperature", "exhaust temp. cyl. out [deg C]")], path,
                   "Diesel engine performance (cf. Acanfora et al. 2022, Fig. 4)", side,
                   refs={"engine_power": ("engine_mcr_kw", "MCR")})


def compressor_map_lines(ds: xr.Dataset):
    """The compressor map of the run's engine in dimensional terms.

    The map is the one the engine kernels read (:mod:`physics.engine.turbomaps`: the generic
    map, or the engine config's ``map_file``), scaled to the design point of the engine config
    stored in ``attrs['scenario']``.

    Returns
    -------
    speeds : ndarray (n_lines,)
        Corrected speed of each line [rpm].
    lines : list of (flow [kg/s], pressure ratio [-]) arrays
        Each speed line from the surge line to choke.
    surge : (flow [kg/s], pressure ratio [-]) arrays
        The surge line.
    """
    from physics.engine import turbomaps

    eng = json.loads(ds.attrs["scenario"])["engine"]
    comp = eng["turbocharger"]["compressor"]
    if comp.get("map_file"):
        flow, _, surge_k = turbomaps.load_compressor_map(comp["map_file"])
    else:
        flow, _, surge_k = turbomaps.generic_compressor_map()
    n, _ = turbomaps.compressor_grid()
    _, heads = turbomaps.compressor_points()
    head_d = comp["design_pressure_ratio"] ** turbomaps.K_COMP - 1.0
    m_d = comp["design_corrected_flow"]

    def pr(head):
        return (1.0 + np.asarray(head) * head_d) ** (1.0 / turbomaps.K_COMP)

    phi_s = turbomaps.surge_flows(flow, surge_k)
    psi_s = surge_k * phi_s ** turbomaps.SURGE_EXP
    lines = []
    for i in range(n.size):
        # table points right of the surge line (heads below the surge head), then the surge
        # point itself, so each line ends on the surge line
        h = heads[i]
        keep = (h < psi_s[i]) & (flow[i] > 0.0)
        f = np.append(flow[i][keep], phi_s[i]) * m_d
        lines.append((f, pr(np.append(h[keep], psi_s[i]))))
    return n * comp["design_speed_rpm"], lines, (phi_s * m_d, pr(psi_s))


def compressor_map_figure(runs, path, side: str = "port") -> Path:
    """Compressor map with the surge line and the runs' operating points (seed Fig. 5)."""
    plt = _plt()
    runs = _runs(runs)
    speeds, lines, surge = compressor_map_lines(runs[0])
    fig, ax = plt.subplots(figsize=(8, 6))
    for rpm, (f, p) in zip(speeds, lines, strict=True):
        ax.plot(f, p, color="tab:blue", linewidth=0.7)
        if f.size:
            ax.annotate(f"{rpm:.0f}", (f[-1], p[-1]), fontsize=6, color="tab:blue")
    ax.plot(surge[0], surge[1], color="k", linewidth=1.5, label="surge line")
    for ds, st in zip(runs, _styles(runs), strict=True):
        ax.scatter(_side(ds, "compressor_corrected_flow", side),
                   _side(ds, "compressor_pressure_ratio", side), s=3, color=st["color"],
                   alpha=0.5, label=_name(ds))
    ax.plot([], [], color="tab:blue", linewidth=0.7, label="constant corrected speed [rpm]")
    pr_d = json.loads(runs[0].attrs["scenario"])["engine"]["turbocharger"]["compressor"][
        "design_pressure_ratio"]
    top = max([1.3 * pr_d] + [1.1 * float(np.nanmax(ds["compressor_pressure_ratio"].values,
                                                    initial=1.0)) for ds in runs])
    ax.set_ylim(1.0, top)
    ax.set_xlabel("corrected mass flow [kg/s]")
    ax.set_ylabel("total pressure ratio [-]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", markerscale=4)
    ax.set_title(f"Compressor map and operating points, {side} engine "
                 "(cf. Acanfora et al. 2022, Fig. 5)")
    return _save(fig, path)


def port_starboard_figure(ds: xr.Dataset, path) -> Path:
    """Port and starboard propellers and engines against roll (seed Fig. 7).

    Panels: h/R, propeller revolutions, propeller torque, engine power, each for both sides,
    with the roll angle [deg] (black) on the right axis.
    """
    plt = _plt()
    rows = [("h_over_r", "h/R [-]"), ("propeller_rpm", "propeller rev. [rpm]"),
            ("propeller_torque", "propeller torque [kN m]"),
            ("engine_power", "brake power [kW]")]
    fig, ax = plt.subplots(len(rows), 1, figsize=(10, 10), sharex=True)
    t = ds["time"].values
    for a, (var, ylabel) in zip(ax, rows, strict=True):
        a.plot(t, _side(ds, var, "starboard"), color="tab:blue", linewidth=0.8,
               label="starboard")
        a.plot(t, _side(ds, var, "port"), color="tab:orange", linewidth=0.8, label="port")
        a.set_ylabel(ylabel)
        a.grid(True, alpha=0.3)
        r = a.twinx()
        r.plot(t, ds["roll"].values, color="k", linewidth=0.6, label="roll")
        r.set_ylabel("roll [deg]")
    h, lab = ax[0].get_legend_handles_labels()
    ax[0].legend(h + [plt.Line2D([], [], color="k")], lab + ["roll (right axis)"], fontsize=7,
                 loc="upper left")
    ax[-1].set_xlabel("time [s]")
    fig.suptitle(f"{_name(ds)}: port and starboard drive lines against roll "
                 "(cf. Acanfora et al. 2022, Fig. 7)")
    return _save(fig, path)


def governor_figure(ds: xr.Dataset, path) -> Path:
    """Setpoint and engine revolutions [rpm], fuel rack [-] of the port engine (seed Fig. 1)."""
    plt = _plt()
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t = ds["time"].values
    ax[0].plot(t, _side(ds, "setpoint_rpm"), "--", label="setpoint (rate-limited)")
    ax[0].plot(t, _side(ds, "engine_rpm"), label="engine speed")
    ax[0].set_ylabel("engine speed [rpm]")
    ax[1].plot(t, _side(ds, "fuel_rack"), label="fuel rack")
    ax[1].plot(t, _side(ds, "smoke_limited"), ":", label="smoke limiter active")
    ax[1].set_ylabel("rack [-]")
    ax[1].set_xlabel("time [s]")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(f"{_name(ds)}: revolution response to the rpm ramp "
                 "(cf. Acanfora et al. 2022, Fig. 1)")
    return _save(fig, path)


def figure_families(ds: xr.Dataset) -> list[str]:
    """The figure families that fit one run, in the order :func:`run_figures` draws them.

    Waves (unless still water), motions, propeller, engine and compressor map always;
    ``port_starboard`` in waves (it shows the two drive lines equal without roll, apart in
    parametric roll), or whenever the roll exceeds 1 deg or the two sides' engine powers
    differ by more than 0.1 %; ``governor`` when the scenario has a setpoint ramp.
    """
    sc = json.loads(ds.attrs["scenario"])
    waves = float(ds.attrs.get("hs_m", 0.0)) > 0.0
    fams = ["waves"] if waves else []
    fams += ["motions", "propeller", "engine", "compressor"]
    p = ds["engine_power"]
    asym = float(np.nanmax(np.abs(p.sel(side="port") - p.sel(side="starboard")).values,
                           initial=0.0))
    roll = float(np.nanmax(np.abs(ds["roll"].values), initial=0.0))
    if waves or roll > 1.0 or asym > 1e-3 * max(1.0, float(np.nanmax(np.abs(p.values),
                                                                       initial=0.0))):
        fams.append("port_starboard")
    if sc.get("setpoint_ramp"):
        fams.append("governor")
    return fams


_FAMILIES = {"waves": wave_trains_figure, "motions": motions_figure,
             "propeller": propeller_figure, "engine": engine_figure,
             "compressor": compressor_map_figure, "port_starboard": port_starboard_figure,
             "governor": governor_figure}


def run_figures(ds: xr.Dataset, out_dir, stem: str | None = None) -> list[Path]:
    """The figures of one run (:func:`figure_families`), as ``<stem>_<family>.png``."""
    out = Path(out_dir)
    stem = stem or json.loads(ds.attrs["scenario"]).get("name", "run")
    return [_FAMILIES[f](ds, out / f"{stem}_{f}.png") for f in figure_families(ds)]


def comparison_figures(runs, out_dir, stem: str = "compare") -> list[Path]:
    """Overlays of several runs (the seed's Figs. 2-5): waves, motions, propeller, engine, map."""
    runs = _runs(runs)
    out = Path(out_dir)
    waves = [ds for ds in runs if float(ds.attrs.get("hs_m", 0.0)) > 0.0]
    paths = []
    if waves:
        paths.append(wave_trains_figure(waves, out / f"{stem}_waves.png"))
    paths.append(motions_figure(runs, out / f"{stem}_motions.png"))
    paths.append(propeller_figure(runs, out / f"{stem}_propeller.png"))
    paths.append(engine_figure(runs, out / f"{stem}_engine.png"))
    paths.append(compressor_map_figure(runs, out / f"{stem}_compressor.png"))
    return paths

