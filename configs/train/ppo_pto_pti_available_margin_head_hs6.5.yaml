# Experiment: as ppo_pto_pti_available_head_hs6.5 with the command range taken as the
# narrowest over +-3 % of the machine speed at the interval start (available_speed_margin), so
# that a saturated action is not curtailed when the engine speeds up within the interval, and
# the learning rate annealed linearly to a tenth (that experiment's best and final checkpoints
# differed by up to 90 points in the generalisation cases).
# Measured (2026-12-17; seeds 0 and 1 side by side, 1,201,152 steps each in 1,886 / 1,879 s;
# held-out seeds 10000-10019, 600 s; seed 0, best checkpoint, which was the last but one):
# Hs 6.5 m brake-power std -45.8 % [-48.1, -43.5] against the PI (final -45.7 %), -33.5 %
# against peak shaving, fuel 707.4 vs 708.6 kg, fuel equivalent 665.4 kg (SOC 0.60 -> 0.75),
# curtailed in 0.75 of 1,200 intervals per seed; 10 seeds: parametric-roll case -10.3 %
# (SOC -> 0.40), Hs 3.25 m +4.7 % (SOC -> 0.42: the policy motors there, fuel equivalent
# 715.4 vs 713.3 kg), so it does not generalise to Hs 3.25 m. Seed 1's evaluation reward stayed
# far below seed 0's (-284 against -236); not evaluated. Not shipped.
name: ppo_pto_pti_available_margin_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  machine_action: available
  available_speed_margin: 0.03   # range narrowest over +-3 % of the start speed
extra_scenarios: [scenarios/head_hs6.5.yaml, scenarios/parametric_roll.yaml]
episode_steps: 600            # 300 s episodes
n_envs: 12                    # 4 ships per scenario
total_timesteps: 1200000
seed: 0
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
