"""``shipsim waves <seastate.yaml>``: realise a sea state, plot it and write it to NetCDF."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``waves`` sub-command."""
    p = sub.add_parser("waves", help="realise a sea state: spectrum + time trace figure, NetCDF",
                       description=__doc__)
    p.add_argument("seastate", help="sea-state YAML (path, or relative to the configs folder)")
    p.add_argument("--duration", type=float, default=3600.0, help="trace length [s] (3600)")
    p.add_argument("--dt", type=float, default=0.25, help="sample interval [s] (0.25)")
    p.add_argument("--seed", type=int, default=1, help="seed of the realisation (1)")
    p.add_argument("--out", default="results/waves", help="output folder (results/waves)")
    p.set_defaults(func=run)


def run_waves(seastate: str, *, duration: float, dt: float, seed: int, out: str | Path):
    """Realise ``seastate`` with ``seed``; write ``<name>.nc`` and ``<name>.png`` into ``out``."""
    import numpy as np

    from physics.atomic import atomic_path
    from physics.config import SeaStateConfig, load
    from physics.limits import check_duration, check_seed
    from physics.memory import check_memory
    from physics.waves.dataset import wave_dataset
    from physics.waves.figures import plot_waves
    from physics.waves.realisation import realise

    check_duration(duration, "--duration")
    check_seed(seed, "--seed")
    if not (np.isfinite(dt) and 0 < dt <= duration):
        raise ValueError(f"--dt = {dt} s; allowed: 0 < dt <= duration = {duration} s")
    sea = load(SeaStateConfig, seastate)
    n_t = int(duration / dt) + 1
    # the elevation and its spectrum estimate, a few arrays of the trace's length
    check_memory(8.0 * 8 * n_t, f"a wave trace of {n_t} samples")
    comps = realise(sea, np.random.default_rng(seed))
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    ds = wave_dataset(sea, comps, t, seed=seed)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    name = Path(seastate).stem
    nc = out / f"{name}.nc"
    with atomic_path(nc) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    png = plot_waves(ds, out / f"{name}.png")
    eta = ds["eta"].values
    print(f"{name}: Hs target {sea.hs:.2f} m, realised 4 std {4 * eta.std():.2f} m; "
          f"wrote {nc} and {png}")
    return nc, png


def run(args: argparse.Namespace) -> int:
    """Command body."""
    run_waves(args.seastate, duration=args.duration, dt=args.dt, seed=args.seed, out=args.out)
    return 0
