# Experiment: as ppo_pto_pti_head_hs6.5 (400k steps) with ten times the SOC weight of the reward.
#
# The shipped PTO/PTI policies charge the battery steadily in Hs 6.5 m (SOC 0.60 -> 0.69 in
# 600 s): on 300 s episodes the default SOC part (weight 1) costs little. This run asks whether
# a stronger SOC part keeps the charge level without losing the smoothing.
# Measured (401,408 steps, 1,255 s; 20 held-out seeds, Hs 6.5 m, 600 s): brake-power std
# -33.5 % [-36.1, -30.9] against the PI, SOC still rising to 0.68, curtailed in 88 intervals
# (the shipped policy: 177), speed 20.3 kn, fuel 700.5 kg: the drift is smaller but remains;
# not shipped. (Measured with the physics before the 2026-12-13 radiation-memory fix and the
# multi-rate training fidelity, when ppo_pto_pti_head_hs6.5 trained at the 24 kn head-sea point
# only, as this config does.)
name: ppo_pto_pti_soc10_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  reward:
    soc: 10.0                 # ten times the default SOC weight
episode_steps: 600            # 300 s episodes
n_envs: 8
total_timesteps: 400000
seed: 0
ppo:
  learning_rate: 3.0e-4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.9                  # the load part is immediate: a short horizon learns faster
  gae_lambda: 0.9
  log_std_init: -1.0
  net_arch: [64, 64]
eval:
  freq: 40000
  n_episodes: 4
  seed: 900000
checkpoint_freq: 50000
