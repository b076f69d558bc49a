name: ppo_pto_pti_head_hs6.5_tuned
algorithm: ppo
env_id: ShipPropulsion-v0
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
  observations: null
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
episode_steps: 600
n_envs: 12
extra_scenarios:
- scenarios/head_hs6.5.yaml
parallel: false
residual: null
total_timesteps: 400000
seed: 10
torch_threads: 1
normalize_observations: true
normalize_reward: true
clip_observations: 10.0
ppo:
  learning_rate: 0.0001
  learning_rate_final: 1.0e-05
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.9
  gae_lambda: 0.9
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  log_std_init: -1.0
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
  freq: 40000
  n_episodes: 6
  seed: 900000
checkpoint_freq: 50000
init_policy: runs/ppo_pto_pti_head_hs6.5/best
