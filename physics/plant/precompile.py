"""A cold start's kernel compilation in two processes: the plant step's callees split in two.

numba compiles in one thread, holding a lock, and a kernel's callees before the kernel. The
plant step (:func:`physics.plant.kernels.plant_step`) has two large, independent groups of
callees: the motion stage's right-hand side (:func:`physics.seakeeping.dynamics_kernels.rhs`,
with the pressure integration, the diffraction and the radiation memory under it) and the
propulsion chain (propellers, governors, engines, shafts and battery, the wave points and the
outputs). On a cold cache (no compiled plant step on disk), :func:`precompile` starts a second
Python process that compiles the right-hand side into numba's on-disk cache while this one
compiles the propulsion callees; when both are done, the plant step's own compilation loads
them from the cache instead of compiling them, and only the plant step and its callers remain
(the cold start's time: ``benchmarks/startup.py --cold``, ``docs/performance.md``).

The callees are compiled for the argument types the plant step passes (``numba.typeof`` of the
builder's own arrays and the types of the slices and rows the kernel takes), so the cache
entries are the ones the plant step looks up; ``tests/physics/test_precompile.py`` checks that
the plant step, compiled after them, compiles none of them again. The split changes no kernel
and no result: it only decides which process compiles what first. It is skipped where the plant
step is already cached, where the JIT is disabled, on a single core, or with the environment
variable ``SHIPSIM_PARALLEL_COMPILE=0``; if the helper process fails or outlasts
``HELPER_TIMEOUT``, this process compiles what it left (with a warning), as it would have
without it.

The helper is ``python -m physics.plant.precompile SCENARIO.json``: it rebuilds the plant from
the scenario's plain data (:func:`physics.config.base.to_mapping`, read back with
:func:`physics.config.base.from_mapping`: JSON, no code) and compiles the right-hand side.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import warnings

from numba import typeof, types

from physics._jit import _DISABLED, is_cached

__all__ = ["precompile", "rhs_signature", "propulsion_jobs"]

ENV_SWITCH = "SHIPSIM_PARALLEL_COMPILE"
"""Environment variable: ``0`` compiles everything in this process (no helper)."""

HELPER_TIMEOUT = 900.0
"""Longest wait for the helper process after this one's share [s]; then it is stopped and this
process compiles what it left."""


_ROW = types.Array(types.float64, 1, "C")
"""A flat float64 array; also the type numba gives, inside a kernel, a basic slice ``a[i:j]`` of
one and a row ``a[i]`` of a 2-D C array."""


def rhs_signature(builder, ship) -> tuple:
    """Argument types of the plant step's call of the motion stage's right-hand side.

    ``ship`` is the builder's (SeaArrays, Scratch, PlantWork) triple
    (:meth:`~physics.plant.model.PlantBuilder.ship_arrays`).
    """
    sea, scr, pw = ship
    return (typeof(builder.model.sk), typeof(sea), typeof(scr), types.float64, _ROW,
            typeof(pw.thrust), typeof(scr.mu_hist), typeof(pw.sk_out), typeof(scr.k1),
            types.int64)


def propulsion_jobs(builder, ship) -> list:
    """(dispatcher, argument types) of the plant step's callees outside the right-hand side."""
    from physics.engine.step_kernels import engine_advance
    from physics.governor import kernels as GK
    from physics.plant import kernels as PK

    sea, scr, pw = ship
    model = builder.model
    f8 = types.float64
    row = _ROW          # the flat state, its slices, rows of the work arrays, the controls...
    t = typeof
    return [
        (PK._phasor_rotations, (t(sea), t(pw), f8, f8)),
        (PK._wave_points, (t(model), t(sea), t(pw), t(pw.pose_sub))),
        (PK._propeller_loads, (t(model), t(pw), f8)),
        (PK._pose_rates, (row, t(pw.rot), t(pw.rate0))),
        (GK.governor_step, (t(model.governor), row, f8, f8, f8, f8, row)),
        (engine_advance, (t(model.engine), t(model.engine_cycle), row, f8, f8, f8, row)),
        (PK._shaft_rates, (t(model), t(pw.omega), row, t(pw), row, t(pw.q_engine),
                           t(pw.q_prop), t(pw.d_omega), t(pw.d_batt))),
        (PK._propellers_at, (t(model), t(pw.omega_pred), f8, t(pw))),
        (PK.write_outputs, (t(model), row, t(pw), row, row, f8, row)),
    ]


def _compile(jobs) -> None:
    for disp, sig in jobs:
        disp.compile(sig)


def precompile(builder, ship=None) -> bool:
    """Compile the plant step's callees in two processes if the plant step is not cached.

    ``ship``: one (SeaArrays, Scratch, PlantWork) triple of ``builder`` whose types the plant
    step will see (default: built here). Returns whether the split ran (False: nothing to do,
    or not possible here; the first plant step then compiles everything itself, as always).
    """
    from physics.plant.kernels import plant_step
    from physics.seakeeping.dynamics_kernels import rhs

    if (_DISABLED or os.environ.get(ENV_SWITCH, "1") == "0" or (os.cpu_count() or 1) < 2
            or is_cached(plant_step) or is_cached(rhs)):
        return False
    from physics.config.base import to_mapping

    if ship is None:
        ship = builder.ship_arrays(builder.sea(0))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scenario.json")
        try:
            text = json.dumps(to_mapping(builder.scenario))
        except (TypeError, ValueError) as exc:
            warnings.warn(f"the scenario could not be handed to a helper process as JSON "
                          f"({exc}); compiling every kernel in this process", RuntimeWarning,
                          stacklevel=2)
            return False
        with open(path, "w") as f:
            f.write(text)
        with open(os.path.join(tmp, "stderr.txt"), "w+b") as err:
            helper = subprocess.Popen(_helper_command(path), stdout=subprocess.DEVNULL,
                                      stderr=err)
            try:
                _compile(propulsion_jobs(builder, ship))
                code = helper.wait(timeout=HELPER_TIMEOUT)
            except BaseException as exc:    # also a timeout or an interrupt: no orphan
                helper.kill()
                helper.wait()
                if not isinstance(exc, subprocess.TimeoutExpired):
                    raise
                code = "timed out"
            err.seek(0)
            text = err.read().decode(errors="replace").strip()
    if code != 0:
        warnings.warn(f"the helper process that compiles the motion kernels failed (exit "
                      f"{code}: {text[-400:]}); compiling them in this process",
                      RuntimeWarning, stacklevel=2)
    return True


def _helper_command(path: str) -> list[str]:
    """The helper process's command line for the scenario file ``path``."""
    return [sys.executable, "-m", "physics.plant.precompile", path]


def _helper(path: str) -> None:
    """The helper process: rebuild the scenario's plant and compile the right-hand side."""
    from physics.config.base import from_mapping
    from physics.config.scenario import ScenarioConfig
    from physics.plant.model import PlantBuilder
    from physics.seakeeping.dynamics_kernels import rhs

    with open(path) as f:
        scenario = from_mapping(ScenarioConfig, json.load(f))
    builder = PlantBuilder(scenario)
    rhs.compile(rhs_signature(builder, builder.ship_arrays(builder.sea(0))))


if __name__ == "__main__":
    _helper(sys.argv[1])
