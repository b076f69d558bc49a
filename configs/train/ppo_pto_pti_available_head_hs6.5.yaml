# Experiment: as ppo_pto_pti_head_hs6.5 (the shipped configuration) with
# machine_action: available: action +-1 is the torque the machine can add at its speed and the
# SOC at the interval start, both machines alike, its hotel share included, so that neither the
# machine's own limits nor the battery's power ratings curtail a full action (the shipped
# policy's commands are curtailed in 219 of 1,200 intervals in Hs 6.5 m, at the battery's
# charge-power limit). Does the policy keep its smoothing without the curtailment?
# Measured (1,201,152 steps in 1,504 s with the slow tests on the second core; held-out seeds
# 10000-10019, 600 s), re-evaluated 2026-12-17 after the evaluation was fixed to run a trained
# policy with its own machine_action (it had run this policy with "rated" actions; the numbers
# first recorded here, -48.2 % and 683 curtailed intervals, were of that mismatch): Hs 6.5 m
# brake-power std -42.5 % against the PI (best checkpoint; final -40.8 %), fuel 710.1 vs
# 708.6 kg, fuel equivalent 672.9 kg (it charges the battery, SOC up to 0.73), curtailed in
# 14.8 of 1,200 intervals (final 22.4: the engine speeds up within the interval and the
# machine's power limit binds on a saturated action; see available_speed_margin). 10 seeds:
# Hs 3.25 m -64.0 % (final +7.9 %), parametric-roll case +24.5 % (final -7.9 %). Not shipped.
name: ppo_pto_pti_available_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  machine_action: available
extra_scenarios: [scenarios/head_hs6.5.yaml, scenarios/parametric_roll.yaml]
episode_steps: 600            # 300 s episodes
n_envs: 12                    # 4 ships per scenario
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
  n_episodes: 6
  seed: 900000
checkpoint_freq: 50000
