algorithm: ppo
env_id: ShipPropulsion-v0
name: ppo_pto_pti_voyage
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  episode_length: null
  fidelity:
    mesh_scale: 1.0
    mesh:
      n_stations: 18
      n_below: 6
      n_above: 3
      n_deck: 1
    n_components: 100
    engine_model: mean_value
    motion_dt: 0.5
    pressure_quadrature: vertex
    engine_substep: 0.01
    propulsion_substeps: 5
  reward:
    load: 1.0
    fuel: 10.0
    soc: 20.0
    limits: 1.0
    termination: 100.0
    load_scale: 0.05
    load_time_constant: 300.0
    load_relative: false
    wave_load_time_constant: 120.0
    load_floor: 0.001
    soc_price: 30000.0
    soc_target: null
  observations:
  - engine_speed_port
  - fuel_rack_port
  - brake_power_port
  - charge_air_port
  - tc_speed_port
  - machine_torque_port
  - shaft_torque_port
  - brake_power_fluctuation_port
  - engine_speed_fluctuation_port
  - shaft_torque_fluctuation_port
  - engine_speed_stbd
  - fuel_rack_stbd
  - brake_power_stbd
  - charge_air_stbd
  - tc_speed_stbd
  - machine_torque_stbd
  - shaft_torque_stbd
  - brake_power_fluctuation_stbd
  - engine_speed_fluctuation_stbd
  - shaft_torque_fluctuation_stbd
  - soc
  - soc_deviation
  - ship_speed
  - heave
  - roll
  - pitch
  - heave_velocity
  - roll_rate
  - pitch_rate
  wave_preview: []
  hs_range: null
  max_setpoint_offset: 0.03
  max_machine_torque: 1.0
  machine_action: rated
  available_speed_margin: 0.0
  domain:
    hs:
    - 2.0
    - 7.5
    tz:
    - 7.5
    - 13.0
    heading_deg:
    - 80.0
    - 180.0
    soc:
    - 0.45
    - 0.75
  terminate_on_soc: false
  soc_limits: null
  settle: 120.0
  obs_clip: 10.0
  history: 300.0
seed: 0
residual:
  base: peak_shaving
  scale: 0.5
  params:
    tau: 8.0
    share: 2.0
    speed_gain: 1.5
    soc_gain: 4.0
  relative_authority: 1.2
  authority_time_constant: 60.0
network:
  policy: MlpPolicy
  net_arch:
  - 64
  - 64
  log_std_init: -1.5
  activation: Tanh
  n_observations: 29
  action_low:
  - -1.0
  - -1.0
  action_high:
  - 1.0
  - 1.0
