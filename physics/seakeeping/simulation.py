"""Python driver of the 6-DoF seakeeping model: build from configs, run, return a Dataset.

:class:`ShipMotions` holds the arrays of one ship (model, sea, scratch, state, memory) and
advances them with :func:`physics.seakeeping.dynamics_kernels.step`. It is the stand-alone use
of the seakeeping model (thrust prescribed); the coupled simulator calls the same kernels.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import xarray as xr

from physics.seakeeping import layout as L
from physics.seakeeping.dynamics_kernels import init_memory, run_steps, step
from physics.seakeeping.model import (
    HydroCoefficients,
    SeakeepingModel,
    build_scratch,
    build_sea,
    memory_size,
    n_states,
)
from physics.waves.realisation import WaveComponents

__all__ = ["ShipMotions", "SimulationStopped"]


class SimulationStopped(RuntimeError):
    """The motion became non-physical (capsize, non-finite state); ``reason`` says which."""

    def __init__(self, reason: str, time: float):
        self.reason = reason
        self.time = time
        super().__init__(f"simulation stopped at t = {time:.2f} s: {reason}")


_STATE_NAMES = [
    ("x", "m", "earth x of the CG"), ("y", "m", "earth y of the CG"),
    ("z", "m", "earth z of the CG"), ("roll", "rad", "roll angle"),
    ("pitch", "rad", "pitch angle (positive bow down)"), ("yaw", "rad", "yaw angle"),
    ("u", "m/s", "surge velocity"), ("v", "m/s", "sway velocity"),
    ("w", "m/s", "heave velocity (body)"), ("p", "rad/s", "roll rate"),
    ("q", "rad/s", "pitch rate"), ("r", "rad/s", "yaw rate"),
    ("rudder", "rad", "rudder angle"),
]


class ShipMotions:
    """One ship's seakeeping model with its state.

    Parameters
    ----------
    model : SeakeepingModel
        Model arrays (:func:`physics.seakeeping.model.build_model`).
    hydro : HydroCoefficients
        The coefficients the model was built with (diffraction tables for new seas).
    equilibrium : ndarray (6,)
        Calm-water equilibrium pose (x, y, z [m], roll, pitch, yaw [rad]).
    """

    def __init__(self, model: SeakeepingModel, hydro: HydroCoefficients, equilibrium):
        self.model = model
        self.hydro = hydro
        self.equilibrium = np.asarray(equilibrium, dtype=np.float64).copy()
        self.state = np.zeros(n_states(model))
        self.memory = np.zeros(memory_size(model))
        self.out = np.zeros(L.N_OUTPUTS)
        self.sea = None
        self.scratch = None
        self.time = 0.0

    @property
    def dt(self) -> float:
        """Integrator step [s]."""
        return float(self.model.params[L.P_DT])

    def reset(self, components: WaveComponents, *, speed: float | None = None,
              offset=None) -> None:
        """Start at the calm-water equilibrium, moving at ``speed`` [m/s], in the sea given.

        ``offset`` (6,) is added to the equilibrium pose (e.g. an initial heel for a decay).
        """
        self.sea = build_sea(components, self.hydro)
        self.scratch = build_scratch(self.model, components.n)
        s = self.state
        s[:] = 0.0
        s[:6] = self.equilibrium
        if offset is not None:
            s[:6] += np.asarray(offset, dtype=np.float64)
        s[L.S_U] = self.model.params[L.P_U_REF] if speed is None else float(speed)
        init_memory(self.memory, s, self.model.params[L.P_U_REF])
        self.time = 0.0

    def advance(self, thrust) -> np.ndarray:
        """One step with the effective thrust (port, starboard) [N]; returns the outputs."""
        step(self.model, self.sea, self.scratch, self.memory, self.time, self.state,
             np.asarray(thrust, dtype=np.float64), self.out)
        self.time += self.dt
        status = int(self.out[L.O_STATUS])
        if status != L.STATUS_OK:
            raise SimulationStopped(L.STATUS_NAMES[status], self.time)
        return self.out

    def run(self, duration: float, thrust: float | Callable[[float, np.ndarray], np.ndarray],
            *, record_every: int = 1, progress: bool = False) -> xr.Dataset:
        """Advance ``duration`` [s] and return the recorded time histories.

        ``thrust`` is the total effective thrust [N] shared equally by the two propellers, or a
        function ``(t, state) -> (T_port, T_starboard)``. A non-physical state ends the run:
        the dataset then covers the time until it stopped, with ``attrs['stop_reason']``.
        """
        n = int(round(duration / self.dt))
        rec = max(1, int(record_every))
        if not callable(thrust) and not progress:
            return self._run_compiled(n, rec, float(thrust))
        times, states, forces = [], [], []
        reason = "completed"
        const = None if callable(thrust) else np.array([0.5 * thrust, 0.5 * thrust])
        it = range(n)
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc="seakeeping", unit="step")
        try:
            for i in it:
                th = const if const is not None else thrust(self.time, self.state)
                self.advance(th)
                if (i + 1) % rec == 0:
                    times.append(self.time)
                    states.append(self.state[:L.N_BASE_STATES].copy())
                    forces.append(self.out[:L.O_WET + 1].copy())
        except SimulationStopped as stop:
            reason = stop.reason
        return self._dataset(np.array(times), np.array(states).reshape(-1, L.N_BASE_STATES),
                             np.array(forces).reshape(-1, L.O_WET + 1), reason)

    def _run_compiled(self, n: int, every: int, thrust: float) -> xr.Dataset:
        """Constant-thrust run in one compiled loop (no Python call per step)."""
        n_rec = n // every + 1
        rec_s = np.zeros((n_rec, L.N_BASE_STATES))
        rec_o = np.zeros((n_rec, L.O_WET + 1))
        th = np.array([0.5 * thrust, 0.5 * thrust])
        done, rows = run_steps(self.model, self.sea, self.scratch, self.memory, self.time,
                               self.state, th, n, every, rec_s, rec_o, self.out)
        t_start = self.time
        self.time += done * self.dt
        status = int(self.out[L.O_STATUS])
        reason = "completed" if status == L.STATUS_OK else L.STATUS_NAMES[status]
        t = t_start + self.dt * every * (1 + np.arange(rows))
        if status != L.STATUS_OK and rows:
            t[-1] = self.time
        return self._dataset(t, rec_s[:rows], rec_o[:rows], reason)

    def _dataset(self, t, states, forces, reason) -> xr.Dataset:
        data = {}
        for i, (name, unit, long) in enumerate(_STATE_NAMES):
            data[name] = ("time", states[:, i], {"units": unit, "long_name": long})
        dof = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        for name, off, long in (("force_fk", L.O_FK, "Froude-Krylov, hydrostatic and gravity"),
                                ("force_diffraction", L.O_DIFF, "diffraction"),
                                ("force_radiation", L.O_RAD, "radiation memory"),
                                ("force_viscous", L.O_VISC, "viscous, damping, resistance"),
                                ("force_thrust", L.O_PROP, "propeller thrust"),
                                ("force_rudder", L.O_RUDDER, "rudder")):
            data[name] = (("time", "dof"), forces[:, off:off + 6],
                          {"units": "N | N m", "long_name": f"{long} force, body axes"})
        data["wet_points"] = ("time", forces[:, L.O_WET], {"units": "-"})
        return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"}), "dof": dof},
                          attrs={"stop_reason": reason, "dt_s": self.dt})
