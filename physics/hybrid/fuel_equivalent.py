"""The fuel equivalent of battery energy: one definition, for the reward and the evaluation.

A battery lets a controller move fuel in time: energy it draws now must be put back later by
the engines through the PTO, energy it stores now saves engine fuel later through the PTI. Both
are counted at the battery's terminals, step by step, at the calm-water specific fuel of the
engines (``sfoc`` [kg/J] of brake energy, the plant's settled operating point):

- energy drawn (terminal energy E > 0, discharge) costs ``E x sfoc / eta_generator``: the fuel
  that puts it back through the PTO machines;
- energy stored (E < 0, charge) is worth ``|E| x sfoc x eta_motor``: the fuel it saves when
  the PTI machines give it back to the shafts.

A charge-discharge cycle therefore costs its losses (the machines' both ways, the battery's
own through the smaller energy it returns), and emptying the battery is no saving. The
battery's terminal energy per plant step is the output ``battery_terminal_energy``
(:mod:`physics.plant.signals`).
"""

from __future__ import annotations

from typing import NamedTuple

from physics._jit import njit

__all__ = ["FuelEquivalent", "fuel_equivalent_factors", "battery_fuel"]


class FuelEquivalent(NamedTuple):
    """Fuel per joule of battery terminal energy drawn and stored [kg/J]."""

    draw: float
    store: float


def fuel_equivalent_factors(sfoc: float, eta_generator: float,
                            eta_motor: float) -> FuelEquivalent:
    """The factors of :func:`battery_fuel` for a specific fuel ``sfoc`` [kg/J].

    Raises
    ------
    ValueError
        If ``sfoc`` is not positive or an efficiency is outside (0, 1].
    """
    if not sfoc > 0.0:
        raise ValueError(f"sfoc = {sfoc!r} kg/J; allowed: > 0 (the settled plant's specific "
                         "fuel per brake energy)")
    for name, eta in (("eta_generator", eta_generator), ("eta_motor", eta_motor)):
        if not 0.0 < eta <= 1.0:
            raise ValueError(f"{name} = {eta!r}; allowed: 0 < value <= 1 [-]")
    return FuelEquivalent(draw=sfoc / eta_generator, store=sfoc * eta_motor)


@njit
def battery_fuel(energy: float, k_draw: float, k_store: float) -> float:
    """Fuel equivalent [kg] of the battery terminal energy ``energy`` [J] (discharge > 0).

    ``k_draw``, ``k_store`` [kg/J]: :func:`fuel_equivalent_factors`. Positive for energy drawn
    (fuel owed), negative for energy stored (fuel saved).
    """
    return energy * (k_draw if energy > 0.0 else k_store)
