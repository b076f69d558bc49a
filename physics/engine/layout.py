"""Index layout of the engine's flat parameter, state and output arrays.

Every index is a module-level ``int`` so numba folds it into the kernels as a constant.

Parameters (``P_*``, ``T_*`` table offsets) are built by
:func:`physics.engine.params.build_engine_params`. The state (``S_*``) is one slice of the
ship's state vector: the common part (manifolds, turbocharger, filters), the energy and mass
accumulators (``A_*``, relative to ``S_ACC``), then, for the cycle model only, ``N_CYL_STATES``
values per cylinder (``C_*``, relative to ``S_CYL + k * N_CYL_STATES``). The mean-value model
uses the first ``N_STATES_MV`` entries with the same meaning.

Units: SI. Masses kg, internal energies J (sensible, referred to ``T_REF_U``), pressures Pa,
temperatures K, angular speeds rad/s, crank angles deg.
"""

from __future__ import annotations

# ---------------------------------------------------------------- scalar parameters
P_NCYL = 0            # number of cylinders [-]
P_VD = 1              # swept volume of one cylinder [m^3]
P_BORE = 2            # bore [m]
P_STROKE = 3          # stroke [m]
P_LHV = 4             # fuel lower heating value [J/kg]
P_AFR_ST = 5          # stoichiometric air-fuel ratio [-]
P_MF_FULL = 6         # fuel per cylinder and cycle at full rack [kg]
P_P_AMB = 7           # ambient pressure [Pa]
P_T_AMB = 8           # ambient temperature [K]
P_P_BACK = 9          # exhaust back pressure over ambient [Pa]
P_V_IM = 10           # intake receiver volume [m^3]
P_V_EM = 11           # exhaust receiver volume [m^3]
P_IC_EFF = 12         # charge-air cooler effectiveness [-]
P_T_COOL = 13         # cooler coolant temperature [K]
P_J_TC = 14           # turbocharger inertia [kg m^2]
P_ETA_TC_MECH = 15    # turbocharger mechanical efficiency [-]
P_C_FLOW_D = 16       # compressor design corrected flow [kg/s]
P_C_HEAD_D = 17       # compressor design isentropic head PR_d^k - 1 [-]
P_C_SPEED_D = 18      # compressor design corrected speed [rad/s]
P_C_ETA_MAX = 19      # compressor peak efficiency [-]
P_C_SURGE_K = 20      # surge line head_n = K flow_n^SURGE_EXP (normalised map) [-]; no kernel
                      # reads it: the surge flow per speed line is tabulated in T_C_SURGE
P_T_FLOW_D = 21       # turbine design corrected flow [kg/s]
P_T_SPEED_D = 22      # turbine design corrected speed [rad/s]
P_T_ETA_MAX = 23      # turbine peak efficiency [-]
P_FMEP_A = 24         # friction mep constant [Pa]
P_FMEP_B = 25         # friction mep linear in mean piston speed [Pa s/m]
P_FMEP_C = 26         # friction mep quadratic [Pa s^2/m^2]
P_WOSCHNI = 27        # Woschni multiplier [-]
P_T_WALL = 28         # wall temperature [K]
P_SOC = 29            # start of combustion at zero fuel [deg]
P_SOC_RETARD = 30     # start retard per unit relative fuel [deg] (start at rated fuel:
                      # P_SOC + P_SOC_RETARD)
P_BETA_P = 31         # premixed fraction, constant over load [-]
P_DUR_P = 32          # premixed duration [deg]
P_DUR_D = 33          # diffusion duration at rated fuel [deg]
P_DUR_EXP = 34        # diffusion duration fuel exponent [-]
P_LAMBDA_REF = 35     # lambda below which burning slows [-]
P_LAMBDA_GAIN = 36    # duration gain for rich charges [-]
P_MF_RATED = 37       # fuel per cylinder and cycle at rated power (SFOC 185 g/kWh) [kg]
P_OMEGA_RATED = 38    # rated crankshaft speed [rad/s]
P_FIXED = 39          # 1: manifolds and turbocharger held fixed (map generation) [-]
P_IVC = 40            # inlet valve closing (fuel latch) crank index [deg]
P_CM_FACTOR = 41      # mean piston speed per crank speed, stroke / pi [m/rad]
P_V_IVC = 42          # cylinder volume at inlet valve closing [m^3]
P_EVO = 43            # exhaust valve opening crank index [deg]
P_MV_OK = 44          # 1: mean-value maps are present [-]
P_MV_N0 = 45          # mean-value grid: first relative speed [-]
P_MV_DN = 46          # ... relative speed step [-]
P_MV_F0 = 47          # ... first relative fuel [-]
P_MV_DF = 48          # ... relative fuel step [-]
P_MV_P0 = 49          # ... first intake pressure [Pa]
P_MV_DP = 50          # ... intake pressure step [Pa]
P_MV_R0 = 51          # ... first exhaust/intake pressure ratio [-]
P_MV_DR = 52          # ... pressure ratio step [-]
P_T_RADIUS = 53       # turbine wheel radius implied by the design blade speed ratio [m]
P_T_BSR_OPT = 54      # blade speed ratio of peak efficiency [-]
# (P_T_RADIUS and P_T_BSR_OPT are stored for reference only: no kernel reads them, the
# turbine map uses the blade speed ratio relative to its optimum, see turbomaps)
P_MV_SUBSTEP = 55     # mean-value sub-step [s]
P_EXH_FILTER_TAU = 56  # time constant of the exhaust thermocouple filter [s]
P_MV_FUEL_DELAY = 57  # mean-value model: fuel delay, inlet closing to mid-combustion [deg]
P_MODEL = 58          # model variant advanced by engine_advance: 0 cycle, 1 mean value [-]
N_SCALARS = 64

# ---------------------------------------------------------------- table sizes
N_CA = 720            # crank-angle tables, one entry per degree
N_WIEBE = 201         # Wiebe cumulative burn tables over y = 0..1
N_PSI = 801           # orifice flow function over pressure ratio 0..1
N_CN = 12             # compressor map speed lines (normalised speed 0.2 .. 1.3, step 0.1)
N_CH = 45             # compressor map head coefficients y = head_n / N_n^2 per line (0 .. 1.6)
CN_0, CN_1 = 0.2, 1.3
CH_0, CH_1 = 0.0, 1.6
N_TN = 15             # turbine map corrected-speed lines (normalised 0.1 .. 1.5)
N_TP = 51             # turbine map pressure ratios 1.0 .. 6.0
TN_0, TN_1 = 0.1, 1.5
TP_0, TP_1 = 1.0, 6.0
N_MV_N, N_MV_F, N_MV_P, N_MV_R = 8, 10, 10, 5  # mean-value map grid sizes
N_MV = N_MV_N * N_MV_F * N_MV_P * N_MV_R

# ---------------------------------------------------------------- table offsets
T_VOL = N_SCALARS                  # cylinder volume V(theta) [m^3], N_CA + 1 entries
T_AWALL = T_VOL + N_CA + 1         # wall area [m^2]
T_AIN = T_AWALL + N_CA             # inlet effective flow area Cd A [m^2]
T_AEX = T_AIN + N_CA               # exhaust effective flow area [m^2]
T_VPOW = T_AEX + N_CA              # (V_ivc / V)^1.35 for the motored pressure [-]
T_WIEBE_P = T_VPOW + N_CA          # premixed cumulative burnt fraction [-]
T_WIEBE_D = T_WIEBE_P + N_WIEBE    # diffusion cumulative burnt fraction [-]
T_PSI = T_WIEBE_D + N_WIEBE        # flow function psi(p_down / p_up) [-]
T_C_FLOW = T_PSI + N_PSI           # compressor normalised corrected flow [N_CN x N_CH]
T_C_ETA = T_C_FLOW + N_CN * N_CH   # compressor efficiency / peak [-]
T_C_SURGE = T_C_ETA + N_CN * N_CH  # compressor normalised surge flow per speed line [N_CN]
T_T_FLOW = T_C_SURGE + N_CN        # turbine normalised corrected flow [N_TN x N_TP]
T_T_ETA = T_T_FLOW + N_TN * N_TP   # turbine efficiency / peak [-]
T_MV_ETAV = T_T_ETA + N_TN * N_TP  # mean-value volumetric efficiency [-]
T_MV_IMEP = T_MV_ETAV + N_MV       # mean-value net indicated mean effective pressure [Pa]
T_MV_TEXH = T_MV_IMEP + N_MV       # mean-value cylinder-outlet temperature [K]
N_PARAMS = T_MV_TEXH + N_MV

# ---------------------------------------------------------------- state
S_IM_M = 0            # intake receiver gas mass [kg]
S_IM_U = 1            # intake receiver internal energy [J]
S_IM_F = 2            # intake receiver burnt-fuel mass (composition) [kg]
S_EM_M = 3            # exhaust receiver gas mass [kg]
S_EM_U = 4            # exhaust receiver internal energy [J]
S_EM_F = 5            # exhaust receiver burnt-fuel mass [kg]
S_TC_OMEGA = 6        # turbocharger speed [rad/s]
S_TEXH_FILT = 7       # filtered cylinder-outlet temperature (thermocouple) [K]
S_CRANK = 8           # crank angle of cylinder 0, integer degrees 0..719 [deg]
S_CRANK_FRAC = 9      # crank angle not yet stepped (fraction of a degree) [deg]
S_TORQUE_LAST = 10    # brake torque of the last non-empty advance [N m]
S_PMAX = 11           # highest cylinder pressure of the last complete cycle [Pa]
S_PMAX_RUN = 12       # highest cylinder pressure so far in the current cycle [Pa]
S_LAMBDA = 13         # excess air ratio of the last latched charge [-]
S_MV_FUEL = 14        # mean-value model: fuel per cycle now burning (delayed command) [kg]
S_ACC = 15
A_FUEL_MASS = 0       # fuel injected [kg]
A_FUEL_ENERGY = 1     # fuel injected times LHV [J]
A_UNBURNT = 2         # chemical energy of fuel that found no oxygen [J]
A_IND_WORK = 3        # indicated work, integral of p dV [J]
A_FRICTION = 4        # friction work [J]
A_WALL_HEAT = 5       # heat to the cylinder walls [J]
A_IC_HEAT = 6         # heat removed in the charge-air cooler [J]
A_TC_LOSS = 7         # turbocharger bearing loss [J]
A_AIR_MASS = 8        # air drawn in by the compressor [kg]
A_AIR_ENTH = 9        # enthalpy of that air at ambient temperature [J]
A_EXH_MASS = 10       # gas leaving the turbine [kg]
A_EXH_ENTH = 11       # enthalpy of that gas [J]
A_CYL_IN = 12         # mass from the intake receiver into the cylinders [kg]
A_CYL_OUT = 13        # mass from the cylinders into the exhaust receiver [kg]
A_CYL_OUT_ENTH = 14   # enthalpy from the cylinders into the exhaust receiver [J]
A_TIME = 15           # time [s]
A_COMP_WORK = 16      # compressor work [J]
A_TURB_WORK = 17      # turbine work [J]
N_ACC = 18
S_CYL = S_ACC + N_ACC
N_STATES_MV = S_CYL
C_M = 0               # cylinder gas mass [kg]
C_U = 1               # cylinder internal energy [J]
C_F = 2               # cylinder burnt-fuel mass [kg]
C_MF = 3              # fuel to burn in this cycle (latched at inlet closing) [kg]
C_SOC = 4             # start of combustion of this cycle [deg]
C_DUR = 5             # diffusion duration of this cycle [deg]
C_PREF = 6            # pressure at inlet closing (Woschni reference) [Pa]
C_TREF = 7            # temperature at inlet closing [K]
C_ETA_C = 8           # share of this cycle's fuel that finds oxygen to burn [-]
N_CYL_STATES = 9


def n_states_cycle(n_cylinders: int) -> int:
    """Length of the cycle model's state slice for ``n_cylinders`` cylinders [-]."""
    return S_CYL + N_CYL_STATES * n_cylinders


# ---------------------------------------------------------------- outputs
O_TORQUE = 0          # brake torque, mean over the step [N m]
O_POWER = 1           # brake power [W]
O_FUEL_RATE = 2       # fuel mass flow [kg/s]
O_SFOC = 3            # specific fuel oil consumption [g/kWh]
O_P_IM = 4            # charge-air (intake receiver) pressure [Pa]
O_T_IM = 5            # charge-air temperature [K]
O_P_EM = 6            # exhaust receiver pressure [Pa]
O_T_EM = 7            # exhaust receiver temperature [K]
O_T_EXH = 8           # cylinder-outlet gas temperature, enthalpy mean over the step [K]
O_T_EXH_FILT = 9      # the same through a thermocouple filter [K]
O_TC_SPEED = 10       # turbocharger speed [rad/s]
O_C_FLOW = 11         # compressor mass flow [kg/s]
O_C_FLOW_CORR = 12    # compressor corrected mass flow [kg/s]
O_C_PR = 13           # compressor pressure ratio [-]
O_C_ETA = 14          # compressor isentropic efficiency [-]
O_SURGE_MARGIN = 15   # surge margin along the speed line, 1 - m_surge(N) / m [-]
O_AFR = 16            # air-fuel ratio, air delivered / fuel [-]
O_LAMBDA = 17         # excess air ratio [-] of the last charge; the two variants differ:
                      # cycle model: air trapped at inlet closing (fresh air and the unburnt
                      # air of the residual gas, scavenging air not counted); mean-value
                      # model: air delivered through the inlet valves per cycle, scavenging
                      # air included (eta_v). On the default engine they agree to about 1 %
                      # (cycle 2.65, mean value 2.62 at MCR; 2.24 and 2.23 at half load)
O_T_FLOW = 18         # turbine mass flow [kg/s]
O_T_ETA = 19          # turbine isentropic efficiency [-]
O_IND_TORQUE = 20     # indicated torque [N m]
O_FRICTION_TORQUE = 21  # friction torque [N m]
O_T_TURB_OUT = 22     # turbine outlet temperature [K]
O_P_MAX = 23          # peak cylinder pressure of the last cycle [Pa]
O_STATUS = 24         # 0 ok, 1 non-physical state (NaN), 2 crankshaft speed <= 0
N_OUTPUTS = 25
