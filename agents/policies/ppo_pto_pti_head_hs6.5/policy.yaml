algorithm: ppo
env_id: ShipPropulsion-v0
name: ppo_pto_pti_head_hs6.5
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  episode_length: null
  fidelity:
    mesh_scale: 0.5
    mesh: null
    n_components: 40
    engine_model: mean_value
    motion_dt: 0.5
    pressure_quadrature: null
    engine_substep: null
    propulsion_substeps: 5
  reward:
    load: 1.0
    fuel: 10.0
    soc: 1.0
    limits: 1.0
    termination: 100.0
    load_scale: 0.05
    load_time_constant: 300.0
    soc_price: 0.0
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
  - ship_speed
  - heave
  - roll
  - pitch
  - heave_velocity
  - roll_rate
  - pitch_rate
  wave_preview: []
  hs_range:
  - 3.0
  - 7.5
  max_setpoint_offset: 0.03
  max_machine_torque: 1.0
  machine_action: tracking
  available_speed_margin: 0.0
  domain: null
  terminate_on_soc: false
  soc_limits: null
  settle: 120.0
  obs_clip: 10.0
  history: 300.0
seed: 10
network:
  policy: MlpPolicy
  net_arch:
  - 64
  - 64
  log_std_init: -1.0
  activation: Tanh
  n_observations: 28
  action_low:
  - -1.0
  - -1.0
  action_high:
  - 1.0
  - 1.0
