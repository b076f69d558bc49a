"""Index layout of the seakeeping parameter vector, state vector and output vector.

Module-level integers, so that numba treats them as compile-time constants.

State of one ship (a slice of the ship's flat state vector, ``S_*`` relative to its start):

====================  ============================================================  ========
index                 quantity                                                      unit
====================  ============================================================  ========
S_X, S_Y, S_Z         earth-frame position of the centre of gravity                 m
S_ROLL .. S_YAW       Euler angles roll, pitch, yaw (z-y-x)                         rad
S_U, S_V, S_W         body-frame velocity of the CG (surge, sway, heave)            m/s
S_P, S_Q, S_R         body-frame angular velocity (roll, pitch, yaw rates)          rad/s
S_RUDDER              rudder angle (positive gives a positive yaw moment)           rad
S_RAD ..              state-space radiation states (``state_space`` option only)    m, m/s
====================  ============================================================  ========

The convolution option keeps its velocity history (a ring buffer) in a separate array of the
ship's memory, with the ring's head and fill count in ``M_HEAD``/``M_FILL`` slots.
"""

from __future__ import annotations

# --- state (integrated) ---------------------------------------------------------------------
S_X = 0
S_Y = 1
S_Z = 2
S_ROLL = 3
S_PITCH = 4
S_YAW = 5
S_U = 6
S_V = 7
S_W = 8
S_P = 9
S_Q = 10
S_R = 11
S_RUDDER = 12
S_RAD = 13
N_BASE_STATES = 13

# --- parameters ------------------------------------------------------------------------------
P_MASS = 0          # kg
P_RHO = 1           # kg/m^3
P_G = 2             # m/s^2
P_U_REF = 3         # reference forward speed of the radiation perturbation [m/s]
P_B44_1 = 4         # linear viscous roll damping [N m s]
P_B44_2 = 5         # quadratic viscous roll damping [N m s^2]
P_YV = 6            # sway damping per unit forward speed Y_v / U [N s/m per m/s]
P_NR = 7            # yaw damping per unit forward speed N_r / U [N m s per m/s]
P_RUD_K = 8         # rudder yaw-moment coefficient: N = P_RUD_K u^2 delta [N m s^2/m^2]
P_RUD_X = 9         # rudder x relative to the CG [m]
P_AP_KP = 10        # autopilot proportional gain [rad/rad]
P_AP_KD = 11        # autopilot derivative gain [rad s/rad]
P_AP_PSI = 12       # heading to hold [rad]
P_RUD_MAX = 13      # rudder angle limit [rad]
P_RUD_RATE = 14     # rudder rate limit [rad/s]
P_RUD_T = 15        # steering-gear time constant [s]
P_CAPSIZE = 16      # capsize roll limit [rad]
P_DT = 17           # integrator step [s]
P_METHOD = 18       # 0 = rk4, 1 = heun
P_RADIATION = 19    # 0 = convolution, 1 = state space
P_PROP_X = 20       # propeller x, y, z relative to the CG (port: y > 0; starboard y = -y) [m]
P_PROP_Y = 21
P_PROP_Z = 22
P_QUADRATURE = 23   # pressure quadrature: 0 = edge midpoints, 1 = vertices
P_PRESSURE_INTEGRATIONS = 24  # RK4: pressure integrations per step (4, 3, 2)
N_PARAMS = 25

EDGE_MIDPOINT = 0
VERTEX = 1

RK4 = 0
HEUN = 1
CONVOLUTION = 0
STATE_SPACE = 1

# --- outputs of one step ---------------------------------------------------------------------
O_FK = 0            # 6: Froude-Krylov + hydrostatic + gravity, body axes [N, N m]
O_DIFF = 6          # 6: diffraction
O_RAD = 12          # 6: radiation memory (-mu)
O_VISC = 18         # 6: viscous roll, manoeuvring damping, resistance
O_PROP = 24         # 6: thrust
O_RUDDER = 30       # 6: rudder
O_WET = 36          # wet integration points of the last evaluation [-]
O_STATUS = 37       # 0 = ok, 1 = capsized, 2 = non-finite state
N_OUTPUTS = 38

STATUS_OK = 0
STATUS_CAPSIZE = 1
STATUS_NONFINITE = 2
STATUS_NAMES = ("ok", "capsize", "non-finite state")
