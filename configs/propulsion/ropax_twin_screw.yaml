# Propulsion plant of the reference twin-screw ro-pax ferry (README.md): two 12 MW four-stroke
# medium-speed engines (12 cylinders x 1,000 kW, 514 rpm) through reduction gears to two
# fixed-pitch Wageningen B4-70 screws; a 1.8 MW PTO/PTI machine on each gearbox; one battery.
#
# Design point (tests/physics/test_propeller_forces.py::test_design_point_absorbs_mcr): 24 kn,
# w = 0.12, Va = 10.87 m/s; at MCR 514 / 3.5 = 146.9 rpm, J = 0.837; with P/D = 1.10 (Reynolds-
# corrected at Re_0.75R = 5.2e7) the screw absorbs 11.81 MW, the 12 MW MCR less the 1.5 % gear
# loss; eta0 = 0.73. The shaft friction adds 99 kW (0.83 % of MCR), so holding the rated rpm at
# 24 kn takes ~12.09 MW at the engine (100.8 % MCR). Thrust 2 x 794 kN; with t = 0.18 it balances
# 2 T (1 - t) = 1.30 MN, in line with 2 x 12 MW x 0.65 (propulsive eff.) / 12.35 m/s = 1.26 MN.
#
# Geometry: shaft axis 4.0 m below the calm waterline at T = 6.6 m (h/R = 1.51 in calm water;
# the blade tips reach the baseline), 84.5 m aft of the CG, 5.4 m either side of the centreline.
# The hub position is given relative to the CG of configs/ships/ropax.yaml (KG = 13.078 m at
# T = 6.6 m: the CG 6.478 m above the waterline): z = -(4.0 + 6.48) m. Change z here if the
# hull config uses another KG (the coupled simulator checks that the hub is submerged).
propeller:
  diameter: 5.3               # m
  blades: 4
  area_ratio: 0.70            # AE/A0
  pitch_ratio: 1.10           # P/D
  wake_fraction: 0.12         # twin-screw open-shaft stern, Holtrop-type estimate 0.10-0.15
  thrust_deduction: 0.18
  position: [-84.5, 5.4, -10.48]  # port hub, m from the CG (x fwd, y port, z up)
  design_speed_kn: 24.0
  reynolds_correction: true
  water_density: 1025.0       # kg/m^3
  kinematic_viscosity: 1.19e-6  # m^2/s, 15 degC sea water
  inertia: 33000.0            # kg m^2, ~19 t screw, radius of gyration ~0.25 D
  entrained_water_fraction: 0.25
  ventilation:
    onset_h_over_r: 1.5
    width_h_over_r: 1.0
    torque_exponent: 0.85     # open propeller (Smogeli 2006)

shaft_line:
  engine_rated_power: 12.0e+6  # W
  engine_rated_rpm: 514.0
  gear_ratio: 3.5             # 514 -> 146.9 rpm
  gear_efficiency: 0.985
  engine_inertia: 10000.0     # kg m^2 at engine speed, crank train + flywheel
  gear_input_inertia: 1500.0  # kg m^2 at engine speed, couplings + pinion
  gear_output_inertia: 25000.0  # kg m^2 at propeller speed, wheel
  shaft_inertia: 3000.0       # kg m^2, ~40 m of 0.55 m steel shafting
  friction_coulomb: 4000.0    # N m, ~0.5 % of the rated propeller torque
  friction_viscous: 160.0     # N m s/rad, ~0.3 % of the rated torque at rated speed
  friction_smoothing_speed: 0.5

machine:
  rated_power: 1.8e+6          # W, 15 % of the engine MCR
  rated_torque: 11500.0       # N m at 1,500 rpm machine speed (1.8 MW at 1,495 rpm)
  rotor_inertia: 300.0        # kg m^2 at machine speed
  speed_ratio: 2.918          # 1,500 rpm machine at 514 rpm engine
  min_speed_rpm: 450.0        # no torque below 30 % of the rated machine speed
  full_torque_speed_rpm: 900.0
  efficiency_motor: 0.95
  efficiency_generator: 0.95

battery:
  capacity_kwh: 1500.0
  voltage_empty: 900.0        # V open-circuit at SOC 0
  voltage_full: 1100.0        # V open-circuit at SOC 1
  internal_resistance: 0.015  # ohm: 4.5 % loss at 3 MW discharge
  max_charge_power: 2.25e+6    # W (1.5 C)
  max_discharge_power: 3.0e+6  # W (2 C)
  soc_min: 0.20
  soc_max: 0.90
  soc_band: 0.02
  initial_soc: 0.60

hotel:
  power: 1.0e+6                # W
  through_pto: true           # the shaft generators carry it (split equally)
