"""The coupled simulator: a scenario in, time histories (an xarray Dataset) out.

>>> from physics import Simulator                                   # doctest: +SKIP
>>> ds = Simulator("scenarios/head_hs6.5.yaml").run(600.0)          # doctest: +SKIP
>>> ds["engine_power"].sel(side="port").plot()                      # doctest: +SKIP

The run starts at the calm-water operating point of the scenario speed: the plant first
settles in calm water (``settle`` seconds, not recorded: the engines,
turbochargers and governors reach their steady state; :func:`physics.plant.settling.settle`,
the same start as the environments'), then the waves start at t = 0. The dataset's variables
are the recorded signals of :mod:`physics.plant.signals`, in their record units. A
non-physical state (capsize, non-finite state, engine stall or overspeed trip) ends the run
early; the reason is in ``ds.attrs["stop_reason"]``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from physics._jit import announce_compile
from physics.config.base import to_mapping
from physics.config.loader import load
from physics.config.scenario import ScenarioConfig
from physics.constants import KNOT, RPM
from physics.limits import check_duration
from physics.memory import check_memory
from physics.plant import layout as L
from physics.plant import settling
from physics.plant.kernels import run_plant
from physics.plant.model import PlantBuilder
from physics.plant.signals import SIDES, convert, dataset_variables

__all__ = ["Simulator"]

COMPILE_SECONDS = 60.0
"""About how long the first process on a machine compiles the plant kernels [s] (2 cores, the
other idle); said on stderr before it starts."""


class Simulator:
    """The coupled hull-propeller-engine simulation of one scenario.

    Parameters
    ----------
    scenario : ScenarioConfig or str or Path
        The scenario, or its YAML file (a path, or relative to the configs folder).
    seed : int, optional
        Seed of the wave realisation (default: the scenario's).
    n_components : int, optional
        Number of wave components (default: the scenario's fidelity or sea state).
    """

    def __init__(self, scenario: ScenarioConfig | str | Path, *, seed: int | None = None,
                 n_components: int | None = None):
        if not isinstance(scenario, ScenarioConfig):
            scenario = load(ScenarioConfig, scenario)
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else int(seed)
        self.builder = PlantBuilder(scenario, n_components=n_components)

    @property
    def dt(self) -> float:
        """Outer time step [s]."""
        return float(self.builder.model.ctl[L.K_DT])

    def run(self, duration: float | None = None, *, settle: float = 120.0,
            progress: bool = False, control=None) -> xr.Dataset:
        """Simulate ``duration`` [s] (default: the scenario's) and return the time histories.

        ``control`` (4,) holds constant PTO/PTI torque commands [N m] and setpoint offsets
        [rad/s] (default zeros: the plain PI-governed plant of the seed).
        """
        b = self.builder
        sc = self.scenario
        duration = sc.duration if duration is None else check_duration(duration)
        n_rec = int(round(duration / self.dt)) // max(
            1, int(round(sc.output_interval / self.dt))) + 1
        # the record, and about two more copies while the dataset is built from it
        check_memory(3.0 * n_rec * L.N_OUTPUTS * 8, f"simulating {duration:g} s with output "
                                                    f"every {sc.output_interval:g} s")
        comps = b.sea(self.seed)
        if control is None:
            ctrl = np.zeros(L.N_CONTROLS)
        else:
            ctrl = np.asarray(control, dtype=np.float64)
            if ctrl.shape != (L.N_CONTROLS,) or not np.all(np.isfinite(ctrl)):
                raise ValueError(f"control = {control!r}; allowed: {L.N_CONTROLS} finite values "
                                 "(PTO/PTI machine commands port, starboard, see "
                                 "physics.plant.layout; governor "
                                 "setpoint offsets port, starboard [rad/s])")
        announce_compile((run_plant,), "plant kernels", COMPILE_SECONDS)
        state, memory, out = settling.settle(b, settle, control=ctrl)
        dt = self.dt
        sea, scr, pw = b.ship_arrays(comps)
        every = max(1, int(round(sc.output_interval / dt)))
        n_steps = int(round(duration / dt))
        n_rec = n_steps // every + 1
        rec = np.zeros((n_rec, L.N_OUTPUTS))
        chunk = max(every, int(round(60.0 / dt)) // every * every)
        row, steps = 0, 0
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=round(duration), unit="s", desc=sc.name)
        reason = "completed"
        while steps < n_steps:
            n = min(chunk, n_steps - steps)
            done, row = run_plant(b.model, sea, scr, pw, state, memory, ctrl, n, every, rec,
                                  row, out)
            steps += done
            if bar is not None:
                bar.update(round(done * dt))
            if out[L.O_STATUS] != L.ST_OK:
                reason = L.STATUS_NAMES[int(out[L.O_STATUS])]
                break
        if bar is not None:
            bar.close()
        rec = rec[:row]
        t = dt * every * (1 + np.arange(row))
        if reason != "completed" and row:
            t[-1] = steps * dt
        return self._dataset(t, rec, comps, reason)

    def _dataset(self, t, rec, comps, reason) -> xr.Dataset:
        b = self.builder
        data = {}
        for sig, cols in dataset_variables():
            v = rec[:, cols[0]].copy() if len(cols) == 1 else rec[:, list(cols)]
            if sig.name == "heave":
                v -= b.motions.equilibrium[2]
            dims = "time" if len(cols) == 1 else ("time", "side")
            data[sig.name] = (dims, convert(v, sig.unit, sig.record_unit),
                              {"units": sig.record_unit, "long_name": sig.description})
        op = b.op
        attrs = {
            "title": f"shipsim coupled simulation: {self.scenario.name}",
            "scenario": json.dumps(to_mapping(self.scenario)),
            "seed": self.seed,
            "stop_reason": reason,
            "status_names": json.dumps(list(L.STATUS_NAMES)),
            "dt_s": self.dt,
            "wave_components": comps.n,
            "hs_m": 4.0 * math.sqrt(comps.variance),
            "setpoint_rpm": op.engine_speed / RPM,
            "calm_water_speed_kn": op.speed / KNOT,
            "calm_water_engine_load": op.engine_load,
            "engine_mcr_kw": float(b.engine.cfg.geometry.rated_power) / 1e3,
            "rack_max": float(self.scenario.engine.governor.rack_max),
            "roll_period_s": b.particulars.roll_period,
            "engine_model": b.engine.model,
        }
        return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"}),
                                        "side": list(SIDES)}, attrs=attrs)
