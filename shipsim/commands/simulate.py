"""``shipsim simulate <scenario.yaml>``: run one coupled scenario; NetCDF, figures, summary.

Writes into ``--out`` (default ``results``): ``<name>.nc`` (every time history, with the
scenario config used and the seed in its attributes), ``<name>_summary.txt`` (the statistics
table, also printed) and, unless ``--no-figures``, the figures ``<name>_<family>.png`` of
:func:`physics.plant.figures.run_figures`. ``--duration`` and ``--seed`` replace the
scenario's own values (also in the config stored in the file); ``--mesh-scale``,
``--components`` and ``--engine-model`` override its fidelity section.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``simulate`` sub-command."""
    p = sub.add_parser("simulate", help="run a coupled scenario: NetCDF, figures, summary",
                       description=__doc__)
    p.add_argument("scenario", help="scenario YAML (path, or relative to the configs folder)")
    p.add_argument("--duration", type=float, default=None,
                   help="simulated time after the calm-water settling [s] (scenario's)")
    p.add_argument("--seed", type=int, default=None, help="seed of the waves (scenario's)")
    p.add_argument("--out", default="results", help="output folder (results)")
    p.add_argument("--settle", type=float, default=None,
                   help="calm-water settling before t = 0, not recorded [s] (120; 0 for a "
                        "scenario with a setpoint ramp)")
    p.add_argument("--no-figures", action="store_true", help="write no figures")
    p.add_argument("--mesh-scale", type=float, default=None,
                   help="hull panel resolution relative to the ship config's mesh [-]")
    p.add_argument("--components", type=int, default=None, help="number of wave components")
    p.add_argument("--engine-model", choices=("cycle", "mean_value"), default=None,
                   help="engine variant (scenario's fidelity, else the engine config's)")
    p.set_defaults(func=run)


def derive_scenario(scenario, *, duration=None, seed=None, mesh_scale=None, n_components=None,
                    engine_model=None, mesh=None, pressure_quadrature=None):
    """The scenario config (loaded if a path) with the given values replaced.

    Parameters
    ----------
    scenario : ScenarioConfig or str or Path
        Scenario or its YAML file.
    duration : float, optional
        Simulated time [s] (> 0).
    seed : int, optional
        Wave seed [-] (>= 0).
    mesh_scale : float, optional
        Hull panel resolution factor [-].
    n_components : int, optional
        Wave components [-].
    engine_model : {"cycle", "mean_value"}, optional
        Engine variant.
    mesh : MeshResolutionConfig, optional
        Panel counts of the pressure-integration mesh (``fidelity.mesh``).
    pressure_quadrature : {"edge_midpoint", "vertex"}, optional
        Pressure rule on the hull panels (``fidelity.pressure_quadrature``).
    """
    from physics.config.base import from_mapping, to_mapping
    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig

    sc = scenario if isinstance(scenario, ScenarioConfig) else load(ScenarioConfig, scenario)
    changes = {}
    if duration is not None:
        changes["duration"] = float(duration)
    if seed is not None:
        changes["seed"] = int(seed)
    fid = {k: v for k, v in (("mesh_scale", mesh_scale), ("n_components", n_components),
                             ("engine_model", engine_model), ("mesh", mesh),
                             ("pressure_quadrature", pressure_quadrature)) if v is not None}
    if fid:
        changes["fidelity"] = dataclasses.replace(sc.fidelity, **fid)
    if not changes:
        return sc
    # through the mapping, so that every replaced value is validated with its range
    data = to_mapping(sc)
    data.update({k: to_mapping(v) for k, v in changes.items()})
    return from_mapping(ScenarioConfig, data, key="scenario")


def default_settle(scenario) -> float:
    """Calm-water settling [s] of a scenario: 120 s, or 0 s with a setpoint ramp.

    A ramp scenario records its own calm-water start: the seconds before
    ``setpoint_ramp.start_time`` (60 s in governor_ramp.yaml) settle the plant, as in the
    seed's test. (A settling before it would also do: :func:`physics.plant.settling.settle`
    holds the ramp off while settling.)
    """
    return 0.0 if scenario.setpoint_ramp is not None else 120.0


def run_simulation(scenario, *, out, settle: float | None = None, figures: bool = True,
                   progress: bool = True, stem: str | None = None):
    """Simulate ``scenario`` and write ``<stem>.nc``, the summary and figures into ``out``.

    Parameters
    ----------
    scenario : ScenarioConfig or str or Path
        The scenario (its own duration and seed are used).
    out : str or Path
        Output folder (created).
    settle : float, optional
        Calm-water settling [s] (default :func:`default_settle`).
    figures : bool
        Write the figures.
    progress : bool
        Show a tqdm progress bar.
    stem : str, optional
        File name stem (default: the scenario name).

    Returns
    -------
    (Dataset, Path, list of Path)
        The run, its NetCDF file and the figure files.
    """
    from physics.atomic import atomic_write_text
    from physics.plant.figures import run_figures
    from physics.plant.results import summary_table, write_run
    from physics.plant.simulator import Simulator

    sc = derive_scenario(scenario)
    if settle is None:
        settle = default_settle(sc)
    stem = stem or sc.name
    out = Path(out)
    t0 = time.perf_counter()
    sim = Simulator(sc)
    ds = sim.run(sc.duration, settle=settle, progress=progress)
    wall = time.perf_counter() - t0
    ds.attrs["settle_s"] = float(settle)
    ds.attrs["wall_time_s"] = wall
    nc = write_run(ds, out / f"{stem}.nc")
    table = summary_table(ds)
    atomic_write_text(out / f"{stem}_summary.txt", table + "\n")
    pngs = run_figures(ds, out, stem) if figures else []
    t_end = float(ds["time"].values[-1]) if ds.sizes["time"] else 0.0
    print(table)
    print(f"{stem}: {t_end:.0f} s simulated in {wall:.1f} s wall ({t_end / wall:.1f}x real "
          f"time, settling and compilation included), stop: {ds.attrs['stop_reason']}; "
          f"wrote {nc}" + (f" and {len(pngs)} figures" if pngs else ""))
    return ds, nc, pngs


def run(args: argparse.Namespace) -> int:
    """Command body."""
    from physics.plant.settling import MAX_SETTLE

    sc = derive_scenario(args.scenario, duration=args.duration, seed=args.seed,
                         mesh_scale=args.mesh_scale, n_components=args.components,
                         engine_model=args.engine_model)
    if args.settle is not None and not 0 <= args.settle <= MAX_SETTLE:
        raise ValueError(f"--settle = {args.settle!r} s is outside the allowed range "
                         f"0 <= settle <= {MAX_SETTLE:g} s")
    run_simulation(sc, out=args.out, settle=args.settle, figures=not args.no_figures)
    return 0
