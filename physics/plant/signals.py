"""The plant's signal schema: every output and control once, with its unit and meaning.

The coupled step (:func:`physics.plant.kernels.plant_step`) writes one flat output vector per
ship and reads one flat control vector. This module is the one definition of both layouts:

- :data:`SHIP`, :data:`SIDE` and :data:`BATTERY` list the outputs of the ship, of each shaft
  line (port then starboard) and of the battery, in column order; the status code follows
  them (:data:`STATUS`). A signal's column comes from its position here, nothing else.
- :data:`CONTROLS` lists the control vector's entries, per side.

Everything that names outputs by column is derived from this schema: the index constants of
:mod:`physics.plant.layout` (the kernels' names), the variables of the Simulator's dataset
(:func:`dataset_variables`), the environments' observation and info tables (which refer to
signals by name and take their units from here). ``tests/test_signals.py`` checks
every derived table against it.

Units are SI: the outputs are stored in the unit stated. A signal with a ``record_unit`` is a
variable of the Simulator's dataset, converted to that unit (:func:`convert`); the others are
plant internals (energies summed over a step, solver flags) that the dataset leaves out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

from physics._jit import njit
from physics.constants import KNOT, KWH, RPM

__all__ = [
    "Signal", "SHIP", "SIDE", "BATTERY", "STATUS", "CONTROLS", "SIDES", "SIDE_LABELS",
    "column", "side_column", "control_column", "signal", "convert", "dataset_variables",
    "N_SHIP", "N_SIDE", "N_BATTERY", "O_SIDE", "O_BATTERY", "O_STATUS", "N_OUTPUTS",
    "N_CONTROLS",
]

SIDES = ("port", "starboard")
"""The shaft lines, in the order of their output blocks and controls (0 port, 1 starboard)."""
SIDE_LABELS = ("port", "stbd")
"""Short side labels of the per-side names of the environments' observations and infos."""


class Signal(NamedTuple):
    """One plant output (or control).

    ``name`` is its name everywhere (dataset variable, schema look-up); ``unit`` the SI unit
    of the value in the output vector; ``record_unit`` the unit of the Simulator's dataset
    variable (None: not in the dataset).
    """

    name: str
    unit: str
    description: str
    record_unit: str | None = None


SHIP: tuple[Signal, ...] = (
    Signal("x", "m", "earth x of the CG", "m"),
    Signal("heave", "m", "earth z of the CG (the dataset: relative to its calm-water "
           "equilibrium)", "m"),
    Signal("roll", "rad", "roll angle (positive: starboard down)", "deg"),
    Signal("pitch", "rad", "pitch angle (positive: bow down)", "deg"),
    Signal("yaw", "rad", "yaw angle", "deg"),
    Signal("speed", "m/s", "ship speed (surge)", "kn"),
    Signal("heave_velocity", "m/s", "earth-frame vertical velocity of the CG", "m/s"),
    Signal("roll_rate", "rad/s", "roll rate", "deg/s"),
    Signal("pitch_rate", "rad/s", "pitch rate", "deg/s"),
    Signal("wave_bow", "m", "incident-wave elevation at the forward perpendicular", "m"),
    Signal("wave_cg", "m", "incident-wave elevation above the CG", "m"),
    Signal("wetted_panels", "-", "hull panels under the incident-wave surface"),
    Signal("seakeeping_status", "-", "status code of the seakeeping step"),
)
SIDE: tuple[Signal, ...] = (
    Signal("thrust", "N", "propeller thrust", "kN"),
    Signal("hull_thrust", "N", "thrust on the hull, (1 - t) T"),
    Signal("propeller_torque", "N m", "propeller torque", "kN m"),
    Signal("propeller_rpm", "rev/s", "propeller revolutions", "rpm"),
    Signal("advance_ratio", "-", "advance ratio J", "-"),
    Signal("h_over_r", "-", "relative submergence h/R of the shaft", "-"),
    Signal("thrust_loss", "-", "ventilation thrust-loss factor beta_T", "-"),
    Signal("wave_propeller", "m", "incident-wave elevation above the hub", "m"),
    Signal("engine_rpm", "rad/s", "engine speed", "rpm"),
    Signal("engine_torque", "N m", "engine brake torque", "kN m"),
    Signal("engine_power", "W", "engine brake power", "kW"),
    Signal("fuel_rate", "kg/s", "fuel mass flow", "kg/s"),
    Signal("sfoc", "g/kWh", "specific fuel oil consumption", "g/kWh"),
    Signal("charge_air_pressure", "Pa", "charge-air pressure (absolute)", "bar"),
    Signal("exhaust_temperature", "K", "exhaust temperature at cylinder outlet", "degC"),
    Signal("turbocharger_rpm", "rad/s", "turbocharger speed", "rpm"),
    Signal("compressor_corrected_flow", "kg/s", "compressor corrected mass flow", "kg/s"),
    Signal("compressor_pressure_ratio", "-", "compressor pressure ratio", "-"),
    Signal("surge_margin", "-", "compressor surge margin", "-"),
    Signal("air_fuel_ratio", "-", "air-fuel ratio", "-"),
    Signal("fuel_rack", "-", "governor fuel rack", "-"),
    Signal("setpoint_rpm", "rad/s", "rate-limited governor setpoint", "rpm"),
    Signal("smoke_limited", "-", "1 when the smoke limiter sets the rack", "-"),
    Signal("torque_limited", "-", "1 when the torque limiter sets the rack", "-"),
    Signal("machine_torque_command", "N m",
           "PTO/PTI torque commanded (before the hotel share)", "kN m"),
    Signal("machine_torque", "N m", "PTO/PTI torque delivered (PTI > 0)", "kN m"),
    Signal("machine_curtailment", "N m",
           "requested (command with the hotel share) minus delivered torque", "kN m"),
    Signal("machine_limit_flags", "-", "curtailment flags (bit mask)", "-"),
    Signal("machine_power", "W", "PTO/PTI electric power (motor > 0)", "kW"),
    Signal("fuel_used", "kg", "fuel burnt during the step (the dataset: since the previous "
           "record)", "kg"),
    Signal("propeller_energy", "J", "propeller shaft energy Q 2 pi n during the step"),
)
BATTERY: tuple[Signal, ...] = (
    Signal("soc", "-", "battery state of charge", "-"),
    Signal("battery_power", "W", "battery terminal power (discharge > 0)", "kW"),
    Signal("hotel_unserved", "W", "hotel load the bus could not supply", "kW"),
    Signal("discharge_limit", "W", "battery discharge power limit"),
    Signal("charge_limit", "W", "battery charge power limit"),
    Signal("battery_energy", "J", "energy stored in the battery", "kWh"),
    Signal("battery_terminal_energy", "J",
           "battery terminal energy during the step (discharge > 0)"),
)
STATUS = Signal("status", "-", "plant status code, 0 ok (physics.plant.layout.STATUS_NAMES)",
                "-")
CONTROLS: tuple[Signal, ...] = (
    Signal("machine_torque", "N m", "PTO/PTI machine torque command (PTI > 0, PTO < 0); a "
           "fraction [-] in [-1, 1] of the available range with the command mode "
           "COMMAND_FRACTION"),
    Signal("setpoint_offset", "rad/s", "offset added to the governor's base speed setpoint"),
)
"""The controls, each per side: ``control_column(name, side)``."""

N_SHIP = len(SHIP)
N_SIDE = len(SIDE)
N_BATTERY = len(BATTERY)
O_SIDE = N_SHIP
O_BATTERY = O_SIDE + 2 * N_SIDE
O_STATUS = O_BATTERY + N_BATTERY
N_OUTPUTS = O_STATUS + 1
N_CONTROLS = 2 * len(CONTROLS)

_SHIP = {s.name: i for i, s in enumerate(SHIP)}
_SIDE = {s.name: i for i, s in enumerate(SIDE)}
_BATTERY = {s.name: i for i, s in enumerate(BATTERY)}
_CONTROLS = {s.name: i for i, s in enumerate(CONTROLS)}
_ALL = {s.name: s for s in (*SHIP, *SIDE, *BATTERY, STATUS)}


def signal(name: str) -> Signal:
    """The output signal ``name``.

    Raises
    ------
    KeyError
        For a name that is not a plant output (the message lists them).
    """
    try:
        return _ALL[name]
    except KeyError:
        raise KeyError(f"{name!r} is not a plant output; outputs: {', '.join(_ALL)}") from None


def is_per_side(name: str) -> bool:
    """Whether output ``name`` has one value per shaft line."""
    signal(name)
    return name in _SIDE


def offset(name: str) -> int:
    """Column of output ``name`` within its block (ship, side or battery; 0 for the status)."""
    signal(name)
    for block in (_SHIP, _SIDE, _BATTERY):
        if name in block:
            return block[name]
    return 0


def column(name: str, side: int | None = None) -> int:
    """Column of output ``name`` in the output vector.

    ``side`` (0 port, 1 starboard) for a per-side output, None otherwise.

    Raises
    ------
    KeyError
        For an unknown name.
    ValueError
        For a per-side output without a side, a side out of {0, 1}, or a side given for an
        output that has none.
    """
    signal(name)
    if name in _SIDE:
        if side not in (0, 1):
            raise ValueError(f"output {name!r} is per side: side = {side!r}; allowed: 0 "
                             "(port) or 1 (starboard)")
        return O_SIDE + side * N_SIDE + _SIDE[name]
    if side is not None:
        raise ValueError(f"output {name!r} is not per side; side = {side!r}; allowed: None")
    if name in _SHIP:
        return _SHIP[name]
    if name in _BATTERY:
        return O_BATTERY + _BATTERY[name]
    return O_STATUS


def control_column(name: str, side: int) -> int:
    """Column of control ``name`` (:data:`CONTROLS`) of ``side`` (0 port, 1 starboard)."""
    if name not in _CONTROLS:
        raise KeyError(f"{name!r} is not a plant control; controls: {', '.join(_CONTROLS)}")
    if side not in (0, 1):
        raise ValueError(f"side = {side!r}; allowed: 0 (port) or 1 (starboard)")
    return 2 * _CONTROLS[name] + side


@njit
def side_column(offset_in_block: int, side: int) -> int:
    """Column of the per-side output at ``offset_in_block`` (``layout.S_*``) of ``side``.

    The one place the per-side block arithmetic is written; numba inlines it.
    """
    return O_SIDE + side * N_SIDE + offset_in_block


# --- units of the Simulator's dataset -------------------------------------------------------------
_CONVERSIONS = {
    ("rad", "deg"): (math.degrees(1.0), 0.0),
    ("rad/s", "deg/s"): (math.degrees(1.0), 0.0),
    ("m/s", "kn"): (1.0 / KNOT, 0.0),
    ("N", "kN"): (1e-3, 0.0),
    ("N m", "kN m"): (1e-3, 0.0),
    ("W", "kW"): (1e-3, 0.0),
    ("rad/s", "rpm"): (1.0 / RPM, 0.0),
    ("rev/s", "rpm"): (60.0, 0.0),
    ("Pa", "bar"): (1e-5, 0.0),
    ("J", "kWh"): (1.0 / KWH, 0.0),
    ("Pa", "kPa"): (1e-3, 0.0),
    ("K", "degC"): (1.0, -273.15),
}


def convert(values, unit: str, to: str):
    """``values`` in ``unit`` expressed in ``to`` (an affine conversion; the same unit: as is).

    Raises
    ------
    ValueError
        For a pair of units with no conversion here.
    """
    if unit == to:
        return values
    try:
        scale, shift = _CONVERSIONS[(unit, to)]
    except KeyError:
        raise ValueError(f"no conversion from {unit!r} to {to!r}; known: "
                         + ", ".join(f"{a} -> {b}" for a, b in _CONVERSIONS)) from None
    return values * scale + shift


def dataset_variables() -> Sequence[tuple[Signal, tuple[int, ...]]]:
    """The Simulator's dataset variables: (signal, output columns), in schema order.

    A per-side signal has two columns (port, starboard), the others one.
    """
    out = []
    for s in (*SHIP, STATUS, *SIDE, *BATTERY):
        if s.record_unit is None:
            continue
        cols = (column(s.name, 0), column(s.name, 1)) if s.name in _SIDE else (column(s.name),)
        out.append((s, cols))
    return out
