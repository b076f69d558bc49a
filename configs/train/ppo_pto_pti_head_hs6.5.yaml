# The shipped PTO/PTI policy, first stage (agents/policies/ppo_pto_pti_head_hs6.5; the second
# stage, ppo_pto_pti_head_hs6.5_tuned.yaml, fine-tunes this run's best/ checkpoint).
#
# PPO on the torque of both PTO/PTI shaft machines (rated at 15 % of the engine MCR,
# configs/propulsion). machine_action "tracking": an action of +-1 is the torque the machine
# and the battery give at the machine's speed and the SOC at every plant evaluation within the
# 0.5 s interval (the plant's COMMAND_FRACTION mode, physics.hybrid.hybrid_kernels), both
# machines alike, hotel share included, and an action in between the same fraction of it, so a
# full action follows the range as the shaft speeds up or slows down and no action in [-1, 1]
# is curtailed. The load part of the reward penalises the brake power's deviation from its
# 300 s moving mean (the default 30 s leaves the wave groups' slower swings unpenalised; the
# fluctuation observations use the same mean). The learning rate is annealed linearly to a
# tenth.
#
# Trained on a mix of operating points, 4 ships each: head seas Tz 12.5 s at the 24 kn setting
# with Hs drawn from [3, 7.5] m, Hs 6.5 m, and the seed's parametric-roll case (Hs 4.5 m,
# Tz 9.0 s at the 18 kn setting). The seas of every training episode are new realisations;
# evaluation during training: 6 ships on fixed seeds (900000 + i), 2 per scenario; the seeds
# of `shipsim evaluate` (10000-10019) are held out.
#
# Run: shipsim train train/ppo_pto_pti_head_hs6.5.yaml   (writes runs/ppo_pto_pti_head_hs6.5/)
# Results: agents/policies/README.md; variants tried: docs/experiments.md.
name: ppo_pto_pti_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  machine_action: tracking      # action +-1 follows the range at every plant evaluation
  reward:
    load_time_constant: 300.0   # s: the load part's moving mean (default 30 s)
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
