# Experiment: as ppo_pto_pti_head_hs6.5 (1.2 M steps) with ten times the weight of the limits
# part of the reward (machine torque curtailment, engine overload, SOC out of range), and
# five times the SOC weight.
#
# The shipped policy's commands are curtailed by the battery's charge-power limit in about 113
# of 1,080 intervals in Hs 6.5 m (it charges the battery steadily); the issue asks for no limit
# violations. This run asks how much smoothing remains when curtailment costs more.
# Measured (1,200,128 steps, 1,090 s with the second core mostly idle; 20 held-out seeds,
# Hs 6.5 m, 600 s): brake-power std -39.8 % [-42.4, -37.1] against the PI (shipped: -39.4 %),
# curtailed in 47.9 intervals (shipped: 113.4), but the SOC rises further (0.60 -> 0.73) and
# the speed falls to 20.1 kn (PI 20.5): the curtailment halves, the steady charging grows;
# fuel 691.8 kg (PI 704.6). Not shipped. (Measured with the physics before the 2026-12-14
# body-fixed radiation and diffraction forces, when ppo_pto_pti_head_hs6.5 trained at the 24 kn
# head-sea point only, as this config does.)
name: ppo_pto_pti_limits10_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  reward:
    limits: 10.0              # ten times the default limits weight
    soc: 5.0                  # five times the default SOC weight (less steady charging)
episode_steps: 600            # 300 s episodes
n_envs: 8
total_timesteps: 1200000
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
