"""Benchmark: dynamic pressure at 1,000 points x 100 wave components, kernel vs NumPy reference.

Run:  python benchmarks/waves.py
Prints evaluations per second (one evaluation = the pressure at all 1,000 points at one time)
for the numba kernel and for a vectorised NumPy implementation of the same formula, measured in
the same process, and their ratio.
"""

from __future__ import annotations

import time

import numpy as np

from physics.config import SeaStateConfig, from_mapping
from physics.constants import RHO_SEAWATER, G
from physics.waves import dynamic_pressure, realise
from physics.waves.grid_kernels import (
    component_phasors,
    grid_elevation_pressure,
)


def numpy_pressure(c, pts, t, rho=RHO_SEAWATER):
    """Vectorised NumPy deep-water dynamic pressure at points (P, 3) and one time t."""
    th = (c.wavenumber * (pts[:, 0, None] * np.cos(c.direction) + pts[:, 1, None]
                          * np.sin(c.direction)) - c.omega * t + c.phase)
    return rho * G * np.sum(c.amplitude * np.exp(c.wavenumber * pts[:, 2, None]) * np.cos(th),
                            axis=1)


def rate(fn, min_time=1.0):
    """Calls per second of fn() over at least min_time seconds."""
    fn()
    n, t0 = 0, time.perf_counter()
    while True:
        fn()
        n += 1
        el = time.perf_counter() - t0
        if el >= min_time:
            return n / el


def main():
    """Run the benchmark and print the figures."""
    sea = from_mapping(SeaStateConfig, {"hs": 6.5, "tz": 12.5,
                                        "discretisation": {"n_components": 100}})
    comps = realise(sea, np.random.default_rng(1))
    rng = np.random.default_rng(2)
    pts = np.column_stack([rng.uniform(-90, 90, 1000), rng.uniform(-14, 14, 1000),
                           rng.uniform(-7, 0, 1000)])
    t = np.array([12.3])
    ref = numpy_pressure(comps, pts, 12.3)
    got = dynamic_pressure(comps, pts, t)[0]
    assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))
    r_kernel = rate(lambda: dynamic_pressure(comps, pts, t))
    r_numpy = rate(lambda: numpy_pressure(comps, pts, 12.3))
    pairs = 1000 * 100
    grid = realise(from_mapping(SeaStateConfig, {
        "hs": 6.5, "tz": 12.5, "discretisation": {"n_components": 100,
                                                  "method": "wavenumber_grid"}}),
        np.random.default_rng(1))
    j0, dk = grid.wavenumber_grid()
    c_re, c_im, eta, p = np.empty(100), np.empty(100), np.empty(1000), np.empty(1000)
    x, y, z = (np.ascontiguousarray(pts[:, i]) for i in range(3))

    work = np.empty((10, 1000))

    def grid_block_eval():
        component_phasors(grid.amplitude, grid.omega, grid.wavenumber, grid.phase, -1.0, 12.3,
                          0.0, c_re, c_im)
        grid_elevation_pressure(x, y, z, j0, dk, -1.0, 0.0, c_re, c_im, RHO_SEAWATER * G, 0, eta,
                                p, work)

    r_block = rate(grid_block_eval)
    print("dynamic pressure, 1,000 points x 100 components, one time per evaluation")
    print(f"  numba kernel    : {r_kernel:10.1f} evaluations/s  "
          f"({1e9 / (r_kernel * pairs):.1f} ns per point-component pair)")
    print(f"  NumPy reference : {r_numpy:10.1f} evaluations/s  "
          f"({1e9 / (r_numpy * pairs):.1f} ns per pair)")
    print(f"  kernel / NumPy  : {r_kernel / r_numpy:10.2f} x")
    print(f"  grid recurrence : {r_block:10.1f} evaluations/s  "
          f"({1e9 / (r_block * pairs):.1f} ns per pair; elevation and pressure together; "
          f"{r_block / r_numpy:.1f} x NumPy)")


if __name__ == "__main__":
    main()
