# Experiment: as ppo_pto_pti_head_hs6.5 (the mixed operating points) with ten times the weight
# of the limits part of the reward (machine torque curtailment, engine overload, SOC out of
# range) and five times the SOC weight: how much smoothing remains when the curtailment at the
# battery's charge-power limit, and the steady charging behind it, cost more.
# Measured (1,201,152 steps in 1,426 s, the second core mostly idle; 20 held-out seeds of Hs
# 6.5 m, 600 s, final policy): brake-power std 0.651 MW, -30.3 % against the PI (shipped:
# -39.7 %) and -14.8 % against peak shaving; curtailed in 29.8 of 1,080 intervals (shipped:
# 219); no steady charging (SOC 0.58-0.61); fuel 700.8 kg (PI 708.6). The curtailment falls
# sevenfold at the cost of a quarter of the smoothing. Not shipped.
name: ppo_pto_pti_mixed_limits10_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  reward:
    limits: 10.0              # ten times the default limits weight
    soc: 5.0                  # five times the default SOC weight
extra_scenarios: [scenarios/head_hs6.5.yaml, scenarios/parametric_roll.yaml]
episode_steps: 600            # 300 s episodes
n_envs: 12                    # 4 ships per scenario
total_timesteps: 1200000      # shipped: 1,201,152 steps from scratch in 1,465 s (24 min,
                              # with another training on the second core)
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
  n_episodes: 6
  seed: 900000
checkpoint_freq: 50000
