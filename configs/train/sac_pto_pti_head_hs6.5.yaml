# SAC on the torque of both PTO/PTI shaft machines: the off-policy alternative to the PPO
# configs (no shipped policy is trained with it). The machines are rated at 15 % of the engine
# MCR (configs/propulsion); an action of 1 is the full rating (machine_action "rated", the
# default: the machine's and the battery's limits may curtail it). The env's default reward
# (load part about a 30 s moving mean).
#
# Trained at one operating point: 8 ships in head seas Tz 12.5 s at the 24 kn setting with Hs
# drawn from [3, 7.5] m, so that the policy also meets milder and rougher seas than the
# Hs 6.5 m it is judged on; new sea realisations every episode; evaluation during training:
# 4 ships on fixed seeds (900000 + i).
#
# Run: shipsim train train/sac_pto_pti_head_hs6.5.yaml   (writes runs/sac_pto_pti_head_hs6.5/)
# Evaluate: shipsim evaluate --policies pi peak_shaving runs/sac_pto_pti_head_hs6.5/best
name: sac_pto_pti_head_hs6.5
algorithm: sac
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
episode_steps: 600            # 300 s episodes
n_envs: 8
total_timesteps: 200000
seed: 0
eval:
  freq: 40000
  n_episodes: 4
  seed: 900000
checkpoint_freq: 50000
sac:
  learning_rate: 3.0e-4
  buffer_size: 200000
  learning_starts: 4000
  batch_size: 256
  gamma: 0.9
  train_freq: 1               # one update per vector step (8 env steps) ...
  gradient_steps: 2           # ... of two gradient steps
  log_std_init: -3.0
  net_arch: [64, 64]
