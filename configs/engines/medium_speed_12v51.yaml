# Twelve-cylinder four-stroke turbocharged medium-speed diesel engine of the 51/60 class:
# 1,000 kW/cylinder, 12 MW at 514 rpm (the seed's engine, Acanfora et al. 2022, ref. [60]).
# Units are SI unless the key says otherwise (see physics/config/engine.py).
name: medium_speed_12v51
model: cycle                 # cycle | mean_value
mean_value_maps: null        # null = physics/data/engine/medium_speed_12v51_mv_maps.npz
inlet_valve_shift_deg: 0.0
geometry:
  n_cylinders: 12
  bore: 0.51
  stroke: 0.60
  conrod_length: 1.2
  compression_ratio: 15.0
  rated_power: 12.0e+6
  rated_speed_rpm: 514.0
fuel:
  lhv: 42.7e+6                # J/kg, marine diesel oil (ISO 3046-1 reference)
  afr_stoich: 14.5
  full_rack_fuel: 0.0135     # kg per cylinder and cycle at rack 1.0
inlet_valves: {n_valves: 2, diameter: 0.16, max_lift: 0.045, opens_deg: 310.0,
               closes_deg: 540.0, discharge_coefficient: 0.7}
exhaust_valves: {n_valves: 2, diameter: 0.15, max_lift: 0.045, opens_deg: 128.0,
                 closes_deg: 400.0, discharge_coefficient: 0.7}
combustion:
  start_deg: -6.0              # deg, start of combustion at zero fuel ...
  start_retard_per_load: 8.0   # ... later by 8 deg per unit relative fuel: +2 deg at rated fuel
  premixed_fraction: 0.08      # constant over load
  premixed_duration_deg: 10.0
  diffusion_duration_deg: 62.0
  duration_fuel_exponent: 0.5
  lambda_ref: 1.7
  lambda_duration_gain: 1.2
heat_transfer: {woschni_scale: 1.0, wall_temperature: 480.0}
friction: {a: 0.75e+5, b: 0.04e+5, c: 0.008e+5}   # Pa, Pa s/m, Pa s^2/m^2 (2.0 bar at MCR)
manifolds:
  intake_volume: 2.5
  exhaust_volume: 1.8
  intercooler_effectiveness: 0.92
  coolant_temperature: 305.0
turbocharger:
  inertia: 4.0                 # kg m^2
  mechanical_efficiency: 0.98
  # "design" values are the map scaling points (where the generic maps' normalised point 1
  # falls), not the engine's match point: at MCR the engine runs the compressor at pressure
  # ratio 4.05 and the turbine at expansion ratio 3.54.
  # design_blade_speed_ratio is not used by the current turbine efficiency model.
  compressor: {design_pressure_ratio: 4.6, design_corrected_flow: 23.0,
               design_speed_rpm: 15000.0, peak_efficiency: 0.82}
  turbine: {design_pressure_ratio: 3.8, design_mass_flow: 26.0, peak_efficiency: 0.82,
            design_blade_speed_ratio: 0.68, design_inlet_temperature: 790.0}
ambient: {pressure: 1.0e+5, temperature: 298.0, back_pressure: 3.0e+3}
governor:
  # PI gains from `shipsim engine tune` (Ziegler-Nichols reaction curve, then refined)
  kp: 10.127
  ki: 4.548
  setpoint_rate_rpm_per_s: 0.75
  setpoint_min_rpm: 150.0
  setpoint_max_rpm: 540.0
  rack_min: 0.0
  rack_max: 1.0
  smoke_charge_air_bar: [1.0, 1.5, 2.0, 2.5, 3.5, 4.5]
  smoke_max_rack: [0.5, 0.63, 0.76, 0.88, 1.01, 1.1]
  torque_speed_rpm: [150.0, 300.0, 400.0, 450.0, 514.0, 560.0]
  torque_max_rack: [0.45, 0.75, 0.95, 1.0, 1.0, 1.0]
