# PPO on the torque of both PTO/PTI shaft machines with a wave-radar preview: the
# incident-wave elevation 0, 60 and 120 m ahead of the bow joins the observations
# (env wave_preview). Trained on the mix of operating points of ppo_pto_pti_head_hs6.5.yaml,
# 4 ships each: 24 kn head seas Tz 12.5 s with Hs drawn from [3, 7.5] m, Hs 6.5 m, and the
# 18 kn parametric-roll case (Hs 4.5 m, Tz 9.0 s). Otherwise the env defaults: an action of 1
# is the machine's rated torque (machine_action "rated"), the load part of the reward is about
# a 30 s moving mean, and the learning rate is constant. No shipped policy is trained with it.
# Evaluation during training: 6 ships on fixed seeds (900000 + i), 2 per scenario.
#
# Run: shipsim train train/ppo_pto_pti_preview_head_hs6.5.yaml
#   (writes runs/ppo_pto_pti_preview_head_hs6.5/)
# Evaluate: shipsim evaluate --policies pi peak_shaving runs/ppo_pto_pti_preview_head_hs6.5/best
# Earlier results of this variant: docs/experiments.md.
name: ppo_pto_pti_preview_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  wave_preview: [0.0, 60.0, 120.0]   # wave radar: elevation 0, 60, 120 m ahead of the bow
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
