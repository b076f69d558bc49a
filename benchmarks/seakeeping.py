"""Benchmark: real-time factor of the 6-DoF seakeeping model, and the share of each force.

Run:  python benchmarks/seakeeping.py
The reference ro-pax at 24 kn in Hs 6.5 m, Tz 12.5 s head seas with 100 wave components, on
the default mesh and the fine mesh (twice the panels in each direction), one core. The real-
time factor is simulated seconds per wall second of ShipMotions.run; the shares are the time
of one call of each force kernel times its calls per simulated second (RK4: 4 per step).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from physics.config import SeaStateConfig, from_mapping, load
from physics.config.hull import ShipConfig
from physics.config.seakeeping import SeakeepingConfig
from physics.constants import KNOT, RHO_SEAWATER, G
from physics.hull.ropax import ropax_hull
from physics.seakeeping import layout as L
from physics.seakeeping.dynamics_kernels import diffraction_force, resistance, rhs
from physics.seakeeping.froude_krylov_kernels import froude_krylov_force
from physics.seakeeping.radiation_kernels import convolution_history
from physics.seakeeping.ship import build_ship_motions
from physics.waves import realise


def per_call(fn, n=200):
    """Mean wall time of fn() [s]."""
    fn()
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def bench_mesh(label, mesh, ship, sk, sea, u, duration):
    """Time one mesh and print its real-time factor and force shares."""
    sm, _ = build_ship_motions(ship, sk, speed=u, mesh=mesh)
    thrust = float(resistance(sm.model.res_u, sm.model.res_r, u))
    sm.reset(sea, speed=u)
    sm.run(2.0, thrust)  # compile
    wall = float("inf")
    for _ in range(3):  # the best of three runs (the run continues): other tenants only slow it
        t0 = time.perf_counter()
        sm.run(duration, thrust)
        wall = min(wall, time.perf_counter() - t0)
    m, s_, scr = sm.model, sm.sea, sm.scratch
    pose = sm.state[:6].copy()
    t_fk = per_call(lambda: froude_krylov_force(
        m.verts, m.faces, m.edges, m.edge_faces, m.edge_mid, m.face_w, pose, 10.0, s_.amp,
        s_.omega, s_.k, s_.phase, s_.j0, s_.dk, s_.cmu, s_.smu, RHO_SEAWATER, G, scr.fk, scr.f3,
        scr.m3))
    out6 = np.zeros(6)
    wph = scr.wave_ph
    t_dif = per_call(lambda: diffraction_force(s_.dif_re, s_.dif_im, wph[4], wph[5], out6))
    n_hist = (sm.memory.shape[0] - 2) // 6
    hist = sm.memory[:n_hist * 6].reshape(n_hist, 6)
    t_rad = per_call(lambda: convolution_history(m.ret_kernel, m.ret_pairs, hist, 0, n_hist,
                                                 sk.integrator.dt, out6))
    ds = np.zeros_like(sm.state)
    forces = np.zeros(L.N_OUTPUTS)
    t_rhs = per_call(lambda: rhs(m, s_, scr, 10.0, sm.state, np.zeros(2), out6, forces, ds))
    evals = (4 if sk.integrator.method == "rk4" else 2) / sk.integrator.dt
    steps = 1.0 / sk.integrator.dt
    total = wall / duration
    shares = {"Froude-Krylov + hydrostatics": t_fk * evals,
              "diffraction": t_dif * evals,
              "radiation memory (history, twice per step)": 2.0 * t_rad * steps,
              "rest of the equations of motion": max(t_rhs - t_fk - t_dif, 0.0) * evals}
    print(f"\n{label} mesh: {mesh.n_faces} panels; real-time factor "
          f"{duration / wall:7.1f} x  ({1e3 * total:.1f} ms per simulated second)")
    for name, v in shares.items():
        print(f"  {name:44s} {1e3 * v:7.2f} ms/s  {100 * v / total:5.1f} %")


def main():
    """Run and print."""
    ship = load(ShipConfig, "ships/ropax.yaml")
    sk = load(SeakeepingConfig, "seakeeping/ropax.yaml")
    u = 24.0 * KNOT
    sea = realise(from_mapping(SeaStateConfig, {
        "hs": 6.5, "tz": 12.5, "discretisation": {"n_components": 100,
                                                  "method": "wavenumber_grid"}}),
        np.random.default_rng(1))
    print("seakeeping model, 24 kn, Hs 6.5 m Tz 12.5 s head seas, 100 wave components, "
          f"{sk.integrator.method.upper()} dt = {sk.integrator.dt} s, one core")
    for label, scale in (("default", 1.0), ("fine", 2.0)):
        mesh = ropax_hull(ship.hull, ship.mesh.scaled(scale))
        bench_mesh(label, mesh, ship, sk, sea, u, 60.0 if scale == 1.0 else 20.0)
    # the motions alone converge at longer steps (pitch std within 0.2 % at 0.25 s of the
    # 0.05 s value, 0.8 % at 0.5 s: the multi-rate plant step uses that); for information
    for dt in (0.25, 0.5):
        sk_dt = dataclasses.replace(sk, integrator=dataclasses.replace(sk.integrator, dt=dt))
        bench_mesh(f"default (dt {dt} s)", ropax_hull(ship.hull, ship.mesh), ship, sk_dt, sea,
                   u, 60.0)
    print("\ntarget: >= 100 x real time on the default mesh at the default step")


if __name__ == "__main__":
    main()
