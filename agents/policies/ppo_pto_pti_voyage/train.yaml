name: ppo_pto_pti_voyage
algorithm: ppo
env_id: ShipPropulsion-v0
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
episode_steps: 1200
n_envs: 12
extra_scenarios:
- scenarios/head_hs6.5_20kn.yaml
- scenarios/head_hs6.5_16kn.yaml
parallel: false
residual:
  base: peak_shaving
  scale: 0.5
  relative_authority: 1.2
  authority_time_constant: 60.0
total_timesteps: 1200000
seed: 0
torch_threads: 1
normalize_observations: true
normalize_reward: true
clip_observations: 10.0
ppo:
  learning_rate: 0.0001
  learning_rate_final: 1.0e-05
  n_steps: 1024
  batch_size: 1024
  n_epochs: 5
  gamma: 0.95
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  log_std_init: -1.5
  net_arch:
  - 64
  - 64
sac:
  learning_rate: 0.0003
  learning_rate_final: null
  buffer_size: 200000
  learning_starts: 2000
  batch_size: 256
  tau: 0.005
  gamma: 0.9
  train_freq: 1
  gradient_steps: 1
  ent_coef: null
  log_std_init: -3.0
  net_arch:
  - 64
  - 64
eval:
  freq: 98304
  n_episodes: 6
  seed: 900000
checkpoint_freq: 98304
init_policy: null
