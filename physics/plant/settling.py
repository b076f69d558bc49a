"""The calm-water start of every run: the plant settled in calm water, then the heel.

One definition for the Simulator and the environments: :func:`settle` runs the plant of a
:class:`~physics.plant.model.PlantBuilder` in calm water at constant control (zero for the
environments) for ``seconds``
(engines, turbochargers, governors and shafts reach their steady state), with the scenario's
setpoint ramp held off (a ramp test starts from the settled base setpoint at its own start
time, not in the middle of its ramp), sets the time to 0 and applies the scenario's initial
heel (a seed for parametric roll). The outputs are then written again from the heeled state, so
that the start outputs show the heel the run begins with.
"""

from __future__ import annotations

import math
import numbers
from typing import NamedTuple

import numpy as np

from physics.plant import layout as L
from physics.plant.kernels import plant_step, write_outputs
from physics.plant.model import PlantBuilder
from physics.plant.precompile import precompile
from physics.seakeeping import layout as SL

__all__ = ["Settled", "settle", "MAX_SETTLE"]

MAX_SETTLE = 3600.0
"""Longest settling time accepted [s]: the plant reaches its calm-water steady state within a
few minutes; more is a mistake that would only cost time."""


class Settled(NamedTuple):
    """The settled start: flat state (time 0), radiation memory and the start outputs."""

    state: np.ndarray
    memory: np.ndarray
    out: np.ndarray


def settle(builder: PlantBuilder, seconds: float, *, min_steps: int = 0,
           control: np.ndarray | None = None) -> Settled:
    """The plant of ``builder`` settled ``seconds`` [s] in calm water.

    ``control`` (N_CONTROLS,): the constant controls to settle with (default zeros; the
    Simulator settles with its run's constant controls, so that the run starts from their
    steady state).

    ``round(seconds / dt)`` plant steps, at least ``min_steps`` (the environments ask for one,
    so that the start outputs, which scale their observations, are those of a plant step).
    With no step the outputs are zero.

    Raises
    ------
    ValueError
        If ``seconds`` is not a finite number in [0, MAX_SETTLE] s.
    RuntimeError
        If the plant fails (stall, trip ...) while settling in calm water.
    """
    if isinstance(seconds, bool) or not isinstance(seconds, numbers.Real) \
            or not 0.0 <= seconds <= MAX_SETTLE:
        raise ValueError(f"settle = {seconds!r} s is outside the allowed range "
                         f"0 <= settle <= {MAX_SETTLE:g} s")
    b = builder
    model = b.model
    dt = float(model.ctl[L.K_DT])
    state = b.initial_state()
    memory = b.new_memory(state)
    out = np.zeros(L.N_OUTPUTS)
    calm, scr, pw = b.ship_arrays(b.sea(0).scaled(0.0))
    n = max(min_steps, int(round(seconds / dt)))
    control = np.zeros(L.N_CONTROLS) if control is None else control
    ramp_start = model.ctl[L.K_RAMP_START]
    model.ctl[L.K_RAMP_START] = math.inf     # no setpoint ramp while settling
    if n > 0:
        precompile(b, (calm, scr, pw))
    try:
        # one plant step per call (not run_plant): an environment compiles only the kernels
        # it steps with
        for _ in range(n):
            plant_step(model, calm, scr, pw, state, memory, control, out)
            if out[L.O_STATUS] != L.ST_OK:
                break
    finally:
        model.ctl[L.K_RAMP_START] = ramp_start
    if out[L.O_STATUS] != L.ST_OK:
        raise RuntimeError("the plant did not settle in calm water: "
                           f"{L.STATUS_NAMES[int(out[L.O_STATUS])]}")
    state[b.idx[L.I_TIME]] = 0.0
    heel = b.scenario.initial_roll_deg
    if heel:
        i0 = b.idx[L.I_SK]
        state[i0 + SL.S_ROLL] += math.radians(heel)
        memory = b.new_memory(state)
        if n > 0:       # with no step there are no outputs to show it in
            write_outputs(model, state[i0:i0 + b.idx[L.I_N_SK]], pw, state, control, dt, out)
    return Settled(state=state, memory=memory, out=out)
