"""The environments' info entries: one table, every entry with its source, unit and meaning.

``info`` of :class:`ship_env.ShipPropulsionEnv` (and, as arrays with ``_<name>`` masks, of
the vector env) holds the entries of :data:`INFOS`, in this order (a reset info has no
``reward_*`` entries). An entry reads one of

- ``"output"``: a plant output (:mod:`physics.plant.signals`, named by ``key``; its unit and
  description come from there), of the last plant step of the interval;
- ``"interval"``: an interval result of :func:`ship_env.kernels.ship_interval` (``key``: the
  column ``A_*`` of the kernel's interval results);
- ``"ship"``: a per-ship value of the batch (``key``: ``time``, ``sea_seed``, ``hs`` or
  ``action_clipped``).
"""

from __future__ import annotations

from typing import NamedTuple

from physics.plant.signals import SIDE_LABELS
from physics.plant.signals import signal as plant_signal
from ship_env import kernels as K

__all__ = ["Info", "INFOS", "REWARD_PARTS"]

REWARD_PARTS = ("load", "fuel", "soc", "limits")
"""Names of the reward parts, in the order they are added (``info["reward_<name>"]``)."""
_PART_COLS = (K.A_LOAD, K.A_FUEL, K.A_SOC, K.A_LIMITS)


class Info(NamedTuple):
    """One info entry (see the module docstring)."""

    name: str
    source: str              # "output", "interval" or "ship"
    key: str | int           # signal name, A_* column or per-ship value
    side: int | None = None  # for a per-side output
    kind: type = float       # float, int or bool (bool: "non-zero")
    unit: str = ""           # for "interval" and "ship" entries (outputs: the signal's)
    description: str = ""    # likewise

    @property
    def units(self) -> str:
        """Unit of the entry."""
        return plant_signal(self.key).unit if self.source == "output" else self.unit

    @property
    def text(self) -> str:
        """What the entry is."""
        if self.source == "output" and not self.description:
            side = "" if self.side is None else f" ({SIDE_LABELS[self.side]})"
            return plant_signal(self.key).description + side
        return self.description


def _both(name: str, signal: str) -> list[Info]:
    return [Info(f"{name}_{SIDE_LABELS[s]}", "output", signal, s) for s in (0, 1)]


INFOS: tuple[Info, ...] = (
    *(Info(f"reward_{p}", "interval", c, unit="-", description=f"reward part {p!r}")
      for p, c in zip(REWARD_PARTS, _PART_COLS, strict=True)),
    Info("time", "ship", "time", unit="s", description="simulated time since the episode start"),
    Info("sea_seed", "ship", "sea_seed", kind=int, unit="-",
         description="seed of the episode's wave realisation"),
    Info("hs", "ship", "hs", unit="m", description="significant wave height of the episode's "
         "sea (4 sqrt(m0) of its components)"),
    Info("status", "output", "status", kind=int),
    Info("fuel_kg", "interval", K.A_FUEL_KG, unit="kg",
         description="fuel burnt by both engines over the interval"),
    Info("battery_fuel_kg", "interval", K.A_BATTERY_FUEL, unit="kg",
         description="fuel equivalent of the battery's terminal energy over the interval "
         "(physics.hybrid.fuel_equivalent; > 0 drawn, < 0 stored)"),
    *_both("brake_power", "engine_power"),
    Info("mean_brake_power_port", "interval", K.A_POWER, unit="W",
         description="mean brake power over the interval (port)"),
    Info("mean_brake_power_stbd", "interval", K.A_POWER + 1, unit="W",
         description="mean brake power over the interval (stbd)"),
    *_both("engine_speed", "engine_rpm"),
    Info("ship_speed", "output", "speed"),
    Info("roll", "output", "roll"),
    Info("soc", "output", "soc"),
    *_both("h_over_r", "h_over_r"),
    Info("overload", "interval", K.A_OVERLOAD, unit="-",
         description="mean over plant steps of the engines' sum of max(0, P / MCR - 1)"),
    Info("curtailment", "interval", K.A_CURTAIL, unit="-",
         description="mean over plant steps of the machines' sum of |curtailed torque| / "
         "rated torque"),
    Info("soc_out_of_range", "interval", K.A_SOC_OUT, kind=bool, unit="-",
         description="the SOC is outside its limits at the end of the interval"),
    Info("action_clipped", "ship", "action_clipped", kind=bool, unit="-",
         description="an action entry was outside [-1, 1] and was clipped"),
)
"""The info entries, in info order."""

