# PPO on the governor speed-setpoint offsets (no PTO/PTI torque), head seas Tz 12.5 s.
#
# Action 1 moves a governor's setpoint by 3 % of the rated speed (ship_env max_setpoint_offset);
# the setpoint-rate limiter of the governor applies. The same seas, reward and evaluation as
# ppo_pto_pti_head_hs6.5.yaml. Setpoint changes act through the governor and the shaft inertia
# and cannot store energy, so this agent is not expected to smooth the load as well as the
# shaft machines do; it is evaluated the same way (see the README).
name: ppo_setpoint_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: setpoint
  control_interval: 0.5
  hs_range: [3.0, 7.5]
episode_steps: 600
n_envs: 8
total_timesteps: 200000
seed: 0
ppo:
  learning_rate: 3.0e-4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.9
  gae_lambda: 0.9
  log_std_init: -1.0
  net_arch: [64, 64]
eval:
  freq: 40000
  n_episodes: 4
  seed: 900000
checkpoint_freq: 50000
