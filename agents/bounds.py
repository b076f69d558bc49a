"""What a rated shaft machine can take off the engine-load fluctuation: a static estimate.

A PTO/PTI machine can hold its engine's brake power at the mean only while the fluctuation
about that mean is within what the machine can add or take: at most ``pto`` [W] more generator
load (filling a dip of the engine's load, e.g. when the propeller emerges and unloads) and
``pti`` [W] more motor power (shaving a peak). A clairvoyant controller with no lag that used
exactly that on the baseline's own record leaves the residual

    r(t) = d(t) - clip(d(t), -pto, +pti),   d(t) = P(t) - mean(P).

The estimate is static and not a strict bound: it takes the baseline's brake-power record as
what the machine has to fight, while the machine's torque also changes the shaft speed and with
it the governor's fuel response, which the estimate does not see, and it ignores the battery's
charge-power limit. Trained policies can beat it on the reference plant (the shipped
policy's result and the estimate's are in ``agents/policies/README.md``; the slow tests
``tests/agents/test_agent_acceptance.py`` assert the estimate and the policy's target).

For the reference plant (``configs/propulsion/ropax_twin_screw.yaml``) the shaft generators
carry the 1 MW hotel load (0.5 MW each) at zero command, so a 1.8 MW machine has
``pto = 1.3 MW`` of generator capacity left to fill a dip and ``pti = 2.3 MW`` of swing
towards motoring (without the hotel load on the shafts: 1.8 MW either way);
:func:`machine_capacities` computes these from the configs. The estimate ignores the battery's
power ratings (2.25 MW of charge in the reference plant, less than the 2 x 1.3 MW x 0.95 the
two machines could put into it together).
"""

from __future__ import annotations

import numpy as np

__all__ = ["machine_capacities", "clairvoyant_residual_std"]


def machine_capacities(machine, hotel) -> tuple[float, float]:
    """(pto, pti) [W]: the generator load a machine can add and the motor swing it can give.

    ``machine`` and ``hotel`` are the ``propulsion.machine`` and ``propulsion.hotel`` config
    sections; with ``hotel.through_pto`` each of the two machines carries half the hotel load
    at zero command.
    """
    share = 0.5 * hotel.power if hotel.through_pto else 0.0
    rated = machine.rated_power
    if not rated > share:
        raise ValueError(f"machine.rated_power = {rated} W does not exceed its hotel share "
                         f"{share} W")
    return rated - share, rated + share


def clairvoyant_residual_std(power, pto: float, pti: float) -> np.ndarray:
    """Standard deviation [W] of the fluctuation a static clairvoyant machine leaves.

    ``power`` (n_samples, ...) [W] are baseline brake-power records along axis 0 (one per
    remaining index: seed, engine); ``pto``, ``pti`` [W] >= 0 (see the module docstring).
    Returns the residual's standard deviation per record, shape ``power.shape[1:]``.
    """
    p = np.asarray(power, float)
    if p.ndim < 1 or p.shape[0] < 2:
        raise ValueError("power needs at least two samples along axis 0")
    if not (pto >= 0.0 and pti >= 0.0):
        raise ValueError(f"pto = {pto} W, pti = {pti} W: both must be >= 0")
    d = p - p.mean(axis=0)
    r = d - np.clip(d, -pto, pti)
    return r.std(axis=0)
