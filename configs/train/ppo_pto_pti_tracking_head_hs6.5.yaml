# Experiment: the shipped configuration (ppo_pto_pti_head_hs6.5) with machine_action
# "tracking": action +-1 is the command range of the machine and the battery at every plant
# evaluation within the interval (the plant's COMMAND_FRACTION mode), not at the interval start
# with a speed margin, so that a full action follows the range as the shaft speeds up and is
# never curtailed, and gets the whole range rather than the narrowest over +-3 % of the speed.
name: ppo_pto_pti_tracking_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  machine_action: tracking      # action +-1 follows the range at every plant evaluation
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
