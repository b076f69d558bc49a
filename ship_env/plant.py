"""The plant behind an environment: built and settled once per scenario, shared by the envs.

:func:`settled_plant` builds :class:`physics.plant.model.PlantBuilder` for a scenario and
settles the plant in calm water at zero control (engines, turbochargers, governors and shafts
reach their steady state), as :class:`physics.plant.simulator.Simulator` does. Every episode
starts from a copy of that state with the time set to 0 (and the scenario's initial heel, which
the start outputs show). The result depends only on the
(frozen, hashable) scenario config and the settling time, so it is cached: a
``SyncVectorEnv`` of N single envs builds the plant once. The cached arrays are never written.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from physics.config.scenario import ScenarioConfig
from physics.plant import layout as L
from physics.plant.kernels import run_plant, write_outputs
from physics.plant.model import PlantBuilder
from physics.seakeeping import layout as SL

__all__ = ["SettledPlant", "settled_plant"]


@dataclass(frozen=True)
class SettledPlant:
    """A built plant and its calm-water steady state."""

    builder: PlantBuilder
    state: np.ndarray    # settled flat state, time 0 (read-only)
    memory: np.ndarray   # settled radiation memory (read-only)
    out: np.ndarray      # plant outputs of the last settling step (read-only)

    @property
    def dt(self) -> float:
        """Plant step [s]."""
        return float(self.builder.model.ctl[L.K_DT])


@functools.lru_cache(maxsize=4)
def settled_plant(scenario: ScenarioConfig, settle: float) -> SettledPlant:
    """Build the plant of ``scenario`` and settle it ``settle`` seconds in calm water.

    Raises
    ------
    RuntimeError
        If the plant fails (stall, trip ...) while settling in calm water.
    """
    b = PlantBuilder(scenario)
    state = b.initial_state()
    memory = b.new_memory(state)
    out = np.zeros(L.N_OUTPUTS)
    calm, scr, pw = b.ship_arrays(b.sea(0).scaled(0.0))
    n = int(round(settle / float(b.model.ctl[L.K_DT])))
    control = np.zeros(L.N_CONTROLS)
    # one step at least, so that ``out`` holds the outputs of the start state
    run_plant(b.model, calm, scr, pw, state, memory, control, max(n, 1), max(n, 1),
              np.zeros((1, L.N_OUTPUTS)), 0, out)
    if out[L.O_STATUS] != L.ST_OK:
        raise RuntimeError("the plant did not settle in calm water: "
                           f"{L.STATUS_NAMES[int(out[L.O_STATUS])]}")
    state[b.idx[L.I_TIME]] = 0.0
    if scenario.initial_roll_deg:
        # the scenario's initial heel (a seed for parametric roll), as in the Simulator; the
        # outputs are written again from the heeled state by the step's own output kernel
        # (the other outputs, from the last settling step's work arrays, are unchanged), so
        # that the reset observation and info["roll"] show the heel the episode starts with
        i0 = b.idx[L.I_SK]
        state[i0 + SL.S_ROLL] += math.radians(scenario.initial_roll_deg)
        memory = b.new_memory(state)
        sk = state[i0:i0 + b.idx[L.I_N_SK]]
        write_outputs(b.model, sk, pw, state, control, float(b.model.ctl[L.K_DT]), out)
    for a in (state, memory, out):
        a.flags.writeable = False
    return SettledPlant(builder=b, state=state, memory=memory, out=out)
