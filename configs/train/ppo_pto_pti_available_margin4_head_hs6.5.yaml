# Experiment: as ppo_pto_pti_head_hs6.5 (the shipped configuration, seed 0) with a fourth group of 4 ships in
# the Hs 3.25 m head sea (other seeds than the evaluation's), where that policy made the load
# fluctuate more than the PI.
# Measured (2026-12-17; seed 0, 1,200,128 steps in 1,615 s beside another training; held-out
# seeds): Hs 6.5 m -31.4 % against the PI (best checkpoint, at 640,000 steps; final -27.4 %),
# fuel 714.4 kg against 708.6 kg (final 709.7); 10 seeds: Hs 3.25 m -57.8 % (final -69.2 %),
# parametric-roll case +31.0 % (final -44.9 %). The fourth group took the smoothing in Hs 6.5 m
# down by a third. Not shipped.
name: ppo_pto_pti_available_margin4_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  machine_action: available
  available_speed_margin: 0.03   # range narrowest over +-3 % of the start speed
extra_scenarios: [scenarios/head_hs6.5.yaml, scenarios/parametric_roll.yaml,
                  scenarios/head_hs3.25.yaml]
episode_steps: 600            # 300 s episodes
n_envs: 16                    # 4 ships per scenario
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
  n_episodes: 8
  seed: 900000
checkpoint_freq: 50000
