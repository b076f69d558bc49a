"""Index layout of the coupled plant: controls, outputs, status codes, scalar parameters.

The per-ship state vector is the concatenation of the sub-models' states; its offsets depend on
the configuration (engine variant, radiation option) and are kept in the model's ``idx``
array (``I_*`` entries below). Controls and outputs have fixed layouts.

Controls (``C_*``, physical units; the environments scale their actions to these):

======================  ===========================================================  ======
C_MACHINE_PORT / _STBD  torque command of each PTO/PTI machine (PTI > 0, PTO < 0)     N m
C_SETPOINT_PORT / _STBD governor speed setpoint offset added to the base setpoint    rad/s
======================  ===========================================================  ======

A model whose hybrid parameters have the command mode ``COMMAND_FRACTION``
(:mod:`physics.hybrid.hybrid_kernels`) reads ``C_MACHINE_*`` as fractions [-] in [-1, 1] of the
range the machine and the battery give at each evaluation; ``S_MACHINE_CMD`` is then the torque
that fraction is at the step start.
"""

from __future__ import annotations

# --- controls ---------------------------------------------------------------------------------
C_MACHINE = 0      # + side (0 port, 1 starboard)
C_SETPOINT = 2     # + side
N_CONTROLS = 4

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
K_WAVE_ON = 6          # 1: the sea acts on the propellers (always 1 in use; 0 for tests)
K_SUBSTEPS = 7         # propulsion sub-steps per outer step [-] (an integer >= 1)
N_CTL = 8

# --- outputs (per step) --------------------------------------------------------------------------
# ship
O_X = 0
O_Z = 1
O_ROLL = 2
O_PITCH = 3
O_YAW = 4
O_U = 5
O_W_HEAVE = 6      # earth-frame heave velocity [m/s]
O_P = 7
O_Q = 8
O_ETA_BOW = 9      # wave elevation at the bow (FP, earth) [m]
O_ETA_CG = 10      # wave elevation above the CG [m]
O_WET = 11
O_SK_STATUS = 12
N_SHIP = 13
# per side blocks: port at O_SIDE, starboard at O_SIDE + N_SIDE
O_SIDE = N_SHIP
S_THRUST = 0       # propeller thrust [N]
S_HULL_THRUST = 1  # (1 - t) T [N]
S_PROP_TORQUE = 2  # [N m]
S_PROP_REV = 3     # [rev/s]
S_J = 4
S_H_OVER_R = 5
S_BETA_T = 6
S_ETA_PROP = 7     # wave elevation above the hub [m]
S_ENGINE_SPEED = 8   # [rad/s]
S_ENGINE_TORQUE = 9  # [N m]
S_ENGINE_POWER = 10  # [W]
S_FUEL_RATE = 11     # [kg/s]
S_SFOC = 12          # [g/kWh]
S_P_CHARGE = 13      # charge-air pressure [Pa]
S_T_EXH = 14         # cylinder-outlet exhaust temperature [K]
S_TC_SPEED = 15      # [rad/s]
S_C_FLOW_CORR = 16   # compressor corrected flow [kg/s]
S_C_PR = 17          # compressor pressure ratio [-]
S_SURGE_MARGIN = 18  # [-]
S_AFR = 19           # air-fuel ratio [-]
S_RACK = 20          # governor rack [-]
S_SETPOINT = 21      # rate-limited setpoint [rad/s]
S_SMOKE = 22         # smoke limiter active [0/1]
S_TORQUE_LIM = 23    # torque limiter active [0/1]
S_MACHINE_CMD = 24   # machine torque commanded, before the hotel share [N m]
S_MACHINE_TORQUE = 25  # delivered [N m]
S_MACHINE_CURTAIL = 26  # requested - delivered [N m]
S_MACHINE_FLAGS = 27    # curtailment flags (bit mask)
S_MACHINE_POWER = 28    # electric power, motor positive [W]
S_FUEL_USED = 29        # fuel burnt during the step [kg]
S_PROP_ENERGY = 30      # propeller shaft energy Q 2 pi n during the step [J]
N_SIDE = 31
O_BATTERY = O_SIDE + 2 * N_SIDE
B_SOC = 0
B_POWER = 1            # battery terminal power, discharge positive [W]
B_HOTEL_UNSERVED = 2   # [W]
B_DISCHARGE_LIMIT = 3  # [W]
B_CHARGE_LIMIT = 4     # [W]
B_STORED = 5           # stored energy [J]
B_ENERGY = 6           # terminal energy during the step, discharge positive [J]
N_BATTERY = 7
O_STATUS = O_BATTERY + N_BATTERY
N_OUTPUTS = O_STATUS + 1

# --- status codes ---------------------------------------------------------------------------------
ST_OK = 0
ST_CAPSIZE = 1
ST_NONFINITE = 2
ST_STALL = 3
ST_OVERSPEED = 4
ST_ENGINE = 5
STATUS_NAMES = ("ok", "capsize", "non-finite state", "engine stall", "engine overspeed trip",
                "engine model failure")
