"""Parameters and initial state of the hybrid-system kernels from the configs."""

from __future__ import annotations

import numpy as np

from physics.config.propulsion import BatteryConfig, HotelLoadConfig, ShaftMachineConfig
from physics.constants import RPM
from physics.hybrid import battery_kernels as bk
from physics.hybrid import hybrid_kernels as hk
from physics.hybrid import machine_kernels as mk

__all__ = ["build_machine_params", "build_battery_params", "build_hybrid_params",
           "initial_battery_state"]

def build_machine_params(machine: ShaftMachineConfig) -> np.ndarray:
    """Flat parameters of :mod:`physics.hybrid.machine_kernels` (``P_*``)."""
    p = np.zeros(mk.N_PARAMS)
    p[mk.P_RATED_TORQUE] = machine.rated_torque
    p[mk.P_RATED_POWER] = machine.rated_power
    p[mk.P_MIN_SPEED] = machine.min_speed_rpm * RPM
    p[mk.P_FULL_SPEED] = machine.full_torque_speed_rpm * RPM
    p[mk.P_EFF_MOTOR] = machine.efficiency_motor
    p[mk.P_EFF_GENERATOR] = machine.efficiency_generator
    return p


def build_battery_params(battery: BatteryConfig) -> np.ndarray:
    """Flat parameters of :mod:`physics.hybrid.battery_kernels` (``P_*``)."""
    p = np.zeros(bk.N_PARAMS)
    p[bk.P_CHARGE_CAPACITY] = battery.charge_capacity
    p[bk.P_VOLTAGE_EMPTY] = battery.voltage_empty
    p[bk.P_VOLTAGE_FULL] = battery.voltage_full
    p[bk.P_RESISTANCE] = battery.internal_resistance
    p[bk.P_MAX_CHARGE] = battery.max_charge_power
    p[bk.P_MAX_DISCHARGE] = battery.max_discharge_power
    p[bk.P_SOC_MIN] = battery.soc_min
    p[bk.P_SOC_MAX] = battery.soc_max
    p[bk.P_SOC_BAND] = battery.soc_band
    return p


def build_hybrid_params(machine: ShaftMachineConfig, battery: BatteryConfig,
                        hotel: HotelLoadConfig | None = None, command: str = "torque"
                        ) -> np.ndarray:
    """Flat parameters of :func:`physics.hybrid.hybrid_kernels.hybrid_derivatives` (``H_*``).

    Parameters
    ----------
    machine : ShaftMachineConfig
        The PTO/PTI machine (both sides identical).
    battery : BatteryConfig
        The battery on the bus.
    hotel : HotelLoadConfig, optional
        Hotel load (None: no hotel load).
    command : {"torque", "fraction"}
        What a machine command is: a torque [N m] (``COMMAND_TORQUE``), or a fraction [-] in
        [-1, 1] of the range the machine and the battery give at each evaluation
        (``COMMAND_FRACTION``, see :mod:`physics.hybrid.hybrid_kernels`).
    """
    modes = {"torque": hk.COMMAND_TORQUE, "fraction": hk.COMMAND_FRACTION}
    if command not in modes:
        raise ValueError(f"command = {command!r}; allowed: {', '.join(map(repr, modes))}")
    hotel = hotel if hotel is not None else HotelLoadConfig()
    p = np.zeros(hk.N_PARAMS)
    p[hk.H_MACHINE:hk.H_MACHINE + mk.N_PARAMS] = build_machine_params(machine)
    p[hk.H_BATTERY:hk.H_BATTERY + bk.N_PARAMS] = build_battery_params(battery)
    p[hk.H_HOTEL_POWER] = hotel.power
    p[hk.H_HOTEL_THROUGH_PTO] = 1.0 if hotel.through_pto else 0.0
    p[hk.H_COMMAND_MODE] = modes[command]
    return p


def initial_battery_state(battery: BatteryConfig) -> np.ndarray:
    """Battery state at start (``battery_kernels.S_*``): initial SOC, zero energy counters."""
    s = np.zeros(bk.N_STATES)
    s[bk.S_SOC] = battery.initial_soc
    return s
