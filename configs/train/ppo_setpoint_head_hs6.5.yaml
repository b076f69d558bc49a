# The shipped setpoint policy (agents/policies/ppo_setpoint_head_hs6.5; its final/ checkpoint):
# PPO on the two governor speed-setpoint offsets, no PTO/PTI torque. An action of 1 moves a
# governor's setpoint by 3 % of the rated speed (ship_env max_setpoint_offset); the governor's
# setpoint-rate limiter applies. Setpoint changes act through the governor and the shaft
# inertia and cannot store energy, so this agent is not expected to smooth the load as well as
# the shaft machines do; it is evaluated the same way.
#
# Trained at one operating point: 8 ships in head seas Tz 12.5 s at the 24 kn setting with Hs
# drawn from [3, 7.5] m, new sea realisations every episode, the env's default reward (load
# part about a 30 s moving mean); evaluation during training: 4 ships on fixed seeds
# (900000 + i).
#
# Run: shipsim train train/ppo_setpoint_head_hs6.5.yaml   (writes runs/ppo_setpoint_head_hs6.5/)
# Results: agents/policies/README.md.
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
