# Experiment (not shipped): the configuration shipped until 2026-12-17
# (ppo_pto_pti_available_margin3_head_hs6.5.yaml) with action_mode "both": the PTO/PTI torque of
# both machines (machine_action "available", 3 % speed margin) and the two governor setpoint
# offsets (3 % of rated speed per unit action, through the governor's 0.75 rpm/s setpoint-rate
# limiter).
# Result (2026-12-17, seed 2, 1,201,152 steps in 1,402 s; held-out seeds 10000-10019, 600 s;
# lighter points on 10 seeds): Hs 6.5 m -25.2 % against the PI (best checkpoint; final
# -25.4 %), no curtailment. It lets the battery carry load more than it smooths: fuel 651.3
# against the PI's 708.4 kg with SOC 0.60 -> 0.47 (fuel equivalent 688.7 kg), speed 22.1
# against 22.2 kn; Hs 3.25 m -46.0 %, parametric roll +9.1 %. Within this training budget the
# setpoint offsets made the load smoothing worse, not better (the pto_pti policy of that
# configuration: -44.9 %).
name: ppo_both_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: both
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  machine_action: available
  available_speed_margin: 0.03   # range narrowest over +-3 % of the start speed
extra_scenarios: [scenarios/head_hs6.5.yaml, scenarios/parametric_roll.yaml]
episode_steps: 600            # 300 s episodes
n_envs: 12                    # 4 ships per scenario
total_timesteps: 1200000
seed: 2
ppo:
  learning_rate: 3.0e-4
  learning_rate_final: 3.0e-5  # linear anneal: a stable final policy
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
