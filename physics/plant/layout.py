"""Index layout of the coupled plant: controls, outputs, status codes, scalar parameters.

The per-ship state vector is the concatenation of the sub-models' states; its offsets depend on
the configuration (engine variant, radiation option) and are kept in the model's ``idx``
array (``I_*`` entries below). Controls and outputs have fixed layouts, defined (with units and
meaning) by the signal schema :mod:`physics.plant.signals`; the ``C_*``, ``O_*``, ``S_*`` and
``B_*`` constants here are its column numbers under the kernels' names:

- ``O_*``, ``B_*``: columns of the ship's and the battery's outputs;
- ``S_*``: offsets within a shaft line's block; the column of side ``s`` (0 port, 1 starboard)
  is ``signals.side_column(S_*, s)``;
- ``C_MACHINE + s``, ``C_SETPOINT + s``: the PTO/PTI torque command [N m] and the governor
  setpoint offset [rad/s] of side ``s``.

A model whose hybrid parameters have the command mode ``COMMAND_FRACTION``
(:mod:`physics.hybrid.hybrid_kernels`) reads ``C_MACHINE_*`` as fractions [-] in [-1, 1] of the
range the machine and the battery give at each evaluation; ``S_MACHINE_CMD`` is then the torque
that fraction is at the step start.
"""

from __future__ import annotations

from physics.plant import signals as _sig

# --- controls (physics.plant.signals.CONTROLS) ----------------------------------------------------
C_MACHINE = _sig.control_column("machine_torque", 0)     # + side (0 port, 1 starboard)
C_SETPOINT = _sig.control_column("setpoint_offset", 0)   # + side
N_CONTROLS = _sig.N_CONTROLS

# --- state offsets (entries of the model's idx array) -------------------------------------------
I_SK = 0           # seakeeping state
I_N_SK = 1         # its length
I_SHAFT = 2        # + side: shaft speed (1 state each)
I_BATTERY = 4      # battery state (3)
I_GOVERNOR = 5     # + side: governor state (2 each)
I_ENGINE = 7       # + side: engine state
I_N_ENGINE = 9     # engine state length
I_TIME = 10        # simulated time [s]
I_N_STATE = 11     # total state length
I_P_CHARGE = 12    # + side: charge-air pressure of the last step, read by the governor [Pa]
N_IDX = 14

# --- scalar plant parameters (the model's ``ctl`` array) -----------------------------------------
K_SETPOINT = 0         # base governor setpoint, engine speed [rad/s]
K_RAMP_START = 1       # setpoint ramp start [s] (inf: no ramp)
K_RAMP_RATIO = 2       # final / initial setpoint [-]
K_STALL_SPEED = 3      # engine speed below which the engine stalls [rad/s]
K_TRIP_SPEED = 4       # overspeed trip [rad/s]
K_DT = 5               # outer step: the motion step [s]
K_SUBSTEPS = 6         # propulsion sub-steps per outer step [-] (an integer >= 1)
K_TC_TRIP = 7          # turbocharger overspeed limit [rad/s]
N_CTL = 8

# --- outputs (per step): the column numbers of the schema (physics.plant.signals) ---------------
# ship
O_X = _sig.column("x")
O_Z = _sig.column("heave")
O_ROLL = _sig.column("roll")
O_PITCH = _sig.column("pitch")
O_YAW = _sig.column("yaw")
O_U = _sig.column("speed")
O_W_HEAVE = _sig.column("heave_velocity")
O_P = _sig.column("roll_rate")
O_Q = _sig.column("pitch_rate")
O_ETA_BOW = _sig.column("wave_bow")
O_ETA_CG = _sig.column("wave_cg")
O_WET = _sig.column("wetted_panels")
O_SK_STATUS = _sig.column("seakeeping_status")
N_SHIP = _sig.N_SHIP
# per side: offsets within a side's block (absolute column: signals.side_column(S_*, side))
S_THRUST = _sig.offset("thrust")
S_HULL_THRUST = _sig.offset("hull_thrust")
S_PROP_TORQUE = _sig.offset("propeller_torque")
S_PROP_REV = _sig.offset("propeller_rpm")
S_J = _sig.offset("advance_ratio")
S_H_OVER_R = _sig.offset("h_over_r")
S_BETA_T = _sig.offset("thrust_loss")
S_ETA_PROP = _sig.offset("wave_propeller")
S_ENGINE_SPEED = _sig.offset("engine_rpm")
S_ENGINE_TORQUE = _sig.offset("engine_torque")
S_ENGINE_POWER = _sig.offset("engine_power")
S_FUEL_RATE = _sig.offset("fuel_rate")
S_SFOC = _sig.offset("sfoc")
S_P_CHARGE = _sig.offset("charge_air_pressure")
S_T_EXH = _sig.offset("exhaust_temperature")
S_TC_SPEED = _sig.offset("turbocharger_rpm")
S_C_FLOW_CORR = _sig.offset("compressor_corrected_flow")
S_C_PR = _sig.offset("compressor_pressure_ratio")
S_SURGE_MARGIN = _sig.offset("surge_margin")
S_AFR = _sig.offset("air_fuel_ratio")
S_RACK = _sig.offset("fuel_rack")
S_SETPOINT = _sig.offset("setpoint_rpm")
S_SMOKE = _sig.offset("smoke_limited")
S_TORQUE_LIM = _sig.offset("torque_limited")
S_MACHINE_CMD = _sig.offset("machine_torque_command")
S_MACHINE_TORQUE = _sig.offset("machine_torque")
S_MACHINE_CURTAIL = _sig.offset("machine_curtailment")
S_MACHINE_FLAGS = _sig.offset("machine_limit_flags")
S_MACHINE_POWER = _sig.offset("machine_power")
S_FUEL_USED = _sig.offset("fuel_used")
S_PROP_ENERGY = _sig.offset("propeller_energy")
N_SIDE = _sig.N_SIDE
# battery: absolute columns
B_SOC = _sig.column("soc")
B_POWER = _sig.column("battery_power")
B_HOTEL_UNSERVED = _sig.column("hotel_unserved")
B_DISCHARGE_LIMIT = _sig.column("discharge_limit")
B_CHARGE_LIMIT = _sig.column("charge_limit")
B_STORED = _sig.column("battery_energy")
B_ENERGY = _sig.column("battery_terminal_energy")
O_STATUS = _sig.O_STATUS
N_OUTPUTS = _sig.N_OUTPUTS

# --- status codes ---------------------------------------------------------------------------------
ST_OK = 0
ST_CAPSIZE = 1
ST_NONFINITE = 2
ST_STALL = 3
ST_OVERSPEED = 4
ST_ENGINE = 5
ST_TC_OVERSPEED = 6
ST_WINDMILLING = 7
STATUS_NAMES = ("ok", "capsize", "non-finite state", "engine stall", "engine overspeed trip",
                "engine model failure", "turbocharger overspeed", "propeller windmilling")
"""Why a plant run stops. Outside the physical envelope: the engine below 20 % or above 115 %
of its rated speed, the turbocharger above 125 % of the compressor's design speed, a propeller
that takes power from the water (negative torque: windmilling)."""
TC_TRIP_RATIO = 1.25
"""Turbocharger overspeed limit over the compressor's design speed [-]."""
