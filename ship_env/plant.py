"""The plant behind an environment: built and settled once per scenario, shared by the envs.

:func:`settled_plant` builds :class:`physics.plant.model.PlantBuilder` for a scenario and
settles the plant in calm water at zero control (:func:`physics.plant.settling.settle`, the
Simulator's start too). Every episode starts from a copy of that state (time 0, the scenario's
initial heel, which the start outputs show). The result depends only on the
(frozen, hashable) scenario config and the settling time, so it is cached: a
``SyncVectorEnv`` of N single envs builds the plant once. The cached arrays are never written.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from physics.config.scenario import ScenarioConfig
from physics.plant import layout as L
from physics.plant import settling
from physics.plant.model import PlantBuilder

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

    The start is :func:`physics.plant.settling.settle`'s, the Simulator's too.

    Raises
    ------
    RuntimeError
        If the plant fails (stall, trip ...) while settling in calm water.
    """
    b = PlantBuilder(scenario)
    start = settling.settle(b, settle, min_steps=1)
    for a in start:
        a.flags.writeable = False
    return SettledPlant(builder=b, state=start.state, memory=start.memory, out=start.out)
