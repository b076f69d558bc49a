"""``shipsim hydro``: build the hydrodynamic database, plot the GZ curve, summarise a ship.

- ``shipsim hydro build <ship.yaml>``: solve the database with Capytaine (the ``hydro`` extra)
  with a progress bar and a time estimate, and store it in the cache (or ``--out``);
- ``shipsim hydro gz <ship.yaml>``: write the GZ-curve figure (``--out gz.png``);
- ``shipsim hydro info <ship.yaml>``: hydrostatics, equilibrium, database key and file, natural
  roll period, retardation truncation time and state-space fit error.
"""

from __future__ import annotations

import argparse

__all__ = ["register"]


def register(subparsers) -> None:
    """Add the ``hydro`` sub-command and its actions."""
    p = subparsers.add_parser("hydro", help="hull hydrostatics and the hydrodynamic database",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="hydro_command", metavar="ACTION", required=True)
    b = sub.add_parser("build", help="solve the hydrodynamic database with Capytaine")
    b.add_argument("ship", help="ship config (e.g. ships/ropax.yaml)")
    b.add_argument("--out", default=None, help="folder to write to (default: the cache)")
    b.add_argument("--force", action="store_true", help="solve even if it is cached")
    b.set_defaults(func=_build)
    g = sub.add_parser("gz", help="write the GZ-curve figure")
    g.add_argument("ship", help="ship config (e.g. ships/ropax.yaml)")
    g.add_argument("--out", default="gz.png", help="figure file (default gz.png)")
    g.add_argument("--max-heel", type=float, default=80.0, help="largest heel [deg]")
    g.add_argument("--scale", type=float, default=1.0,
                   help="panel resolution relative to the ship's default mesh [-]")
    g.set_defaults(func=_gz)
    i = sub.add_parser("info", help="hydrostatics, equilibrium and database summary")
    i.add_argument("ship", help="ship config (e.g. ships/ropax.yaml)")
    i.set_defaults(func=_info)


def _load(name):
    from physics.config.hull import ShipConfig
    from physics.config.loader import load

    return load(ShipConfig, name)


def _build(args) -> int:
    from tqdm import tqdm

    from physics.hydro.database import (
        bem_frequencies,
        bem_mesh,
        build_database,
        cache_dir,
        database_key,
        find_database,
        stored_database_problem,
    )

    cfg = _load(args.ship)
    mesh = bem_mesh(cfg)
    key = database_key(cfg, mesh)
    found = find_database(cfg, key)
    if found is not None and not args.force and args.out is None:
        problem = stored_database_problem(cfg, found, key)
        if problem is None:
            print(f"database for '{cfg.name}' (key {key}) already stored: {found}")
            return 0
        if found.parent != cache_dir():
            raise ValueError(f"{problem}; it is part of the installed package: reinstall it")
        print(f"{problem}; solving it again")
    n_w = len(bem_frequencies(cfg))
    n_problems = 6 * (n_w + 2) + len(cfg.hydro.headings_deg) * n_w
    # a rough a-priori estimate: a dense BEM solve costs about c N^2 per frequency (N the wet
    # panels, about half the mesh), c ~ 1e-6 s on one core of the project's machines; the bar's
    # own estimate (from the measured rate) takes over after the first frequencies
    n_wet = mesh.n_faces // 2
    est = 1.0e-6 * n_wet**2 * (n_w + 2) * (1.5 if cfg.hydro.lid else 1.0)
    print(f"ship '{cfg.name}': {n_problems} BEM problems at {n_w} frequencies + 0 and infinity, "
          f"{len(cfg.hydro.headings_deg)} headings, about {n_wet} wet panels; a-priori "
          f"estimate {est / 60:.1f} min")
    bar = tqdm(total=n_w + 2, unit="freq", desc="BEM")

    def progress(done, total, elapsed):
        bar.update(done - bar.n)

    path = build_database(cfg, out_dir=args.out, progress=progress, force=args.force)
    bar.close()
    print(f"stored {path}")
    return 0


def _gz(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from physics.atomic import save_figure
    from physics.hull.equilibrium import gz_curve
    from physics.hull.forms import hull_mesh, resolution_applies

    cfg = _load(args.ship)
    if not 0 < args.max_heel <= 90:
        raise ValueError(f"--max-heel = {args.max_heel} deg must be in 0 < heel <= 90 deg")
    if args.scale != 1.0 and not resolution_applies(cfg.hull):
        raise ValueError(f"--scale = {args.scale}: ship '{cfg.name}' has a mesh-file hull, "
                         "whose panels are the file's; allowed: 1.0")
    mesh = hull_mesh(cfg.hull, cfg.mesh.scaled(args.scale), name=cfg.name)
    heel = np.arange(0.0, args.max_heel + 1e-9, 1.0)
    c = gz_curve(mesh, cfg.mass.mass, cfg.mass.cg, heel, rho=cfg.water_density)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(c.heel_deg, c.gz, "b-", label="GZ (free trim, constant displacement)")
    rad = np.radians(57.3)
    ax.plot([0, 57.3], [0, c.gm * rad], "k--", lw=0.8, label=f"GM = {c.gm:.2f} m")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("heel [deg]")
    ax.set_ylabel("GZ [m]")
    ax.set_title(f"{cfg.name}: {cfg.mass.mass_t:.0f} t, KG {cfg.mass.vcg:.2f} m, "
                 f"{mesh.n_faces} panels")
    ax.set_ylim(min(-0.5, c.gz.min() * 1.1), max(c.gz.max() * 1.3, c.gm))
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    save_figure(fig, args.out, dpi=120)
    plt.close(fig)
    i = int(np.argmax(c.gz))
    print(f"wrote {args.out}: GM {c.gm:.3f} m, max GZ {c.gz[i]:.3f} m at {c.heel_deg[i]:.0f} deg")
    return 0


def _info(args) -> int:
    import math

    from physics.hull.equilibrium import equilibrium
    from physics.hull.forms import hull_mesh
    from physics.hydro.database import database_key, find_database, load_database
    from physics.hydro.roll import natural_roll_period
    from physics.hydro.timedomain import radiation_model

    cfg = _load(args.ship)
    h = cfg.hull
    mesh = hull_mesh(h, cfg.mesh, name=cfg.name)
    eq = equilibrium(mesh, cfg.mass.mass, cfg.mass.cg, rho=cfg.water_density)
    hs = eq.hydrostatics
    print(f"ship '{cfg.name}': Lpp {h.lpp} m, B {h.beam} m, D {h.depth} m, {mesh.n_faces} panels")
    print(f"  equilibrium: draft {eq.draft:.4f} m, trim {eq.trim_deg:.4f} deg "
          f"(configured {h.draft} m, {h.trim_deg} deg)")
    print(f"  volume {hs.volume:.1f} m^3, Cb {hs.volume / (h.lpp * h.beam * h.draft):.3f}, "
          f"Awp {hs.waterplane_area:.1f} m^2, KB {hs.kb:.3f} m, BM_T {hs.bm_t:.3f} m, "
          f"GM_T {hs.gm_t:.3f} m, GM_L {hs.gm_l:.1f} m, LCB {hs.centre_of_buoyancy_hull[0]:.3f} m")
    key = database_key(cfg)
    path = find_database(cfg, key)
    print(f"  hydro database key {key}: {path or 'not built (shipsim hydro build)'}")
    if path is not None:
        db = load_database(cfg)
        m = cfg.mass
        t, a_eff = natural_roll_period(db, m.mass, m.kxx, hs.gm_t, kzz=m.kzz)
        t_u, a44 = natural_roll_period(db, m.mass, m.kxx, hs.gm_t)
        print(f"  natural roll period {t:.2f} s free (sway and yaw free, roll added inertia "
              f"{a_eff:.4g} kg m^2 = {a_eff / (m.mass * m.kxx**2) * 100:.1f} % of the dry "
              f"inertia); {t_u:.2f} s uncoupled (A44 {a44:.4g} kg m^2)")
        rm = radiation_model(db, dt=cfg.hydro.retardation_dt, t_max=cfg.hydro.retardation_t_max,
                             tol=cfg.hydro.truncation_tol, statespace=True)
        ss = rm.statespace
        tc = rm.retardation.truncation_time
        print(f"  retardation: {len(rm.pairs)} pairs, truncation {tc:.1f} s "
              f"({rm.kernel.shape[1]} samples at {rm.dt} s); state space {ss.n_states} states, "
              f"fit error max {ss.fit_error.max() * 100:.2f} % (NRMS)")
        print(f"  frequency range {db.omega.values[0]:.3f}..{db.omega.values[-1]:.3f} rad/s, "
              f"headings {', '.join(f'{math.degrees(b):.0f}' for b in db.heading.values)} deg")
    return 0
