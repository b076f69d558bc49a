"""Time of one non-linear pressure integration over the hull (the panel kernels).

One integration = transform the body-frame vertices to the earth frame for a pose, clip every
panel at a wavy free surface (elevation given at the vertices), and integrate a pressure given
at the wet points into force and moment about the CG. The wave elevation and the pressure are
precomputed here (the wave module supplies them in the coupled step), so the figure is the
panel part only. Prints the median over repeats for the default and the fine (2x) mesh, and
the cost of one radiation-memory evaluation (convolution and state-space forms).

    .venv/bin/python benchmarks/hydrostatics.py
"""

import time

import numpy as np

from physics.config.hull import ShipConfig
from physics.config.loader import load
from physics.constants import RHO_SEAWATER, G
from physics.hull import panel_kernels as pk
from physics.hull.hydrostatics import pose_for_draft
from physics.hull.ropax import ropax_hull


def bench(mesh, cg, repeats=2000):
    vb = mesh.body_vertices(cg)
    faces = np.ascontiguousarray(mesh.faces)
    n = pk.max_points(mesh.n_faces)
    ve = np.empty_like(vb)
    pts, w = np.empty((n, 3)), np.empty((n, 3))
    ep = np.empty(n)
    p = np.empty(n)
    f, m = np.empty(3), np.empty(3)
    pose = pose_for_draft(cg, 6.6, np.radians(8.0), np.radians(0.5))
    pk.transform_vertices(vb, pose, ve)
    eta = 2.0 * np.cos(2 * np.pi / 180.0 * ve[:, 0])  # a 4 m high, 180 m long wave
    k = pk.clip_panels(ve, faces, eta, pts, w, ep)
    p[:k] = -RHO_SEAWATER * G * pts[:k, 2] + 1000.0 * np.cos(pts[:k, 0] / 30.0)
    pk.integrate_pressure(pts, w, p, k, pose[:3], f, m)  # compile
    times = {"transform": [], "clip": [], "integrate": [], "total": []}
    for _ in range(repeats):
        t0 = time.perf_counter()
        pk.transform_vertices(vb, pose, ve)
        t1 = time.perf_counter()
        k = pk.clip_panels(ve, faces, eta, pts, w, ep)
        t2 = time.perf_counter()
        pk.integrate_pressure(pts, w, p, k, pose[:3], f, m)
        t3 = time.perf_counter()
        times["transform"].append(t1 - t0)
        times["clip"].append(t2 - t1)
        times["integrate"].append(t3 - t2)
        times["total"].append(t3 - t0)
    return k, {key: 1e6 * float(np.median(v)) for key, v in times.items()}


def bench_radiation(ship, repeats=20000):
    """Radiation memory per evaluation: convolution against the state-space fit."""
    from physics.hydro.database import load_database
    from physics.hydro.timedomain import radiation_model
    from physics.seakeeping.radiation_kernels import (
        add_current_sample,
        convolution_history,
        state_space_memory,
    )
    from physics.seakeeping.ship import state_space_matrices

    h = ship.hydro
    rm = radiation_model(load_database(ship), dt=h.retardation_dt, t_max=h.retardation_t_max,
                         tol=h.truncation_tol, statespace=True)
    ss = rm.statespace
    kern = np.ascontiguousarray(rm.kernel.T)
    hist = np.random.default_rng(0).normal(size=(kern.shape[0], 6))
    out = np.empty(6)
    a_m, b_m, c_m, order, pairs = state_space_matrices(ss)
    x = np.zeros(len(pairs) * a_m.shape[1])
    dx = np.empty_like(x)
    vel = np.ones(6)
    n = kern.shape[0]
    convolution_history(kern, rm.pairs, hist, n - 1, n, rm.dt, out)
    add_current_sample(kern, rm.pairs, rm.dt, vel, out)
    state_space_memory(a_m, b_m, c_m, order, pairs, x, vel, out, dx)
    t0 = time.perf_counter()
    for _ in range(repeats):
        convolution_history(kern, rm.pairs, hist, n - 1, n, rm.dt, out)
        add_current_sample(kern, rm.pairs, rm.dt, vel, out)
    t1 = time.perf_counter()
    for _ in range(repeats):
        state_space_memory(a_m, b_m, c_m, order, pairs, x, vel, out, dx)
    t2 = time.perf_counter()
    print(f"radiation memory: convolution {len(rm.pairs)} pairs x {rm.kernel.shape[1]} samples "
          f"(Tc {rm.retardation.truncation_time:.2f} s at {rm.dt} s) "
          f"{1e6 * (t1 - t0) / repeats:.2f} us; state space {ss.n_states} states "
          f"{1e6 * (t2 - t1) / repeats:.2f} us (fit error max {100 * ss.fit_error.max():.2f} %)")


def main():
    ship = load(ShipConfig, "ships/ropax.yaml")
    for label, scale in (("default", 1.0), ("fine", 2.0)):
        mesh = ropax_hull(ship.hull, ship.mesh.scaled(scale))
        k, t = bench(mesh, ship.mass.cg, repeats=2000 if scale == 1.0 else 500)
        print(f"{label:8s} mesh: {mesh.n_faces:6d} panels, {k:6d} wet points | "
              f"transform {t['transform']:7.1f} us  clip {t['clip']:7.1f} us  "
              f"integrate {t['integrate']:7.1f} us  total {t['total']:7.1f} us")
    bench_radiation(ship)


if __name__ == "__main__":
    main()
