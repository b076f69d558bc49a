# PPO on the PTO/PTI torque with a wave-radar preview (shipped: ppo_pto_pti_preview_head_hs6.5; otherwise as ppo_pto_pti_head_hs6.5, 800k steps).
#
# The seas of every training episode are new realisations (the env's generator), with Hs drawn
# from [3, 7.5] m so that the policy also meets milder and rougher seas than the Hs 6.5 m it is
# judged on. The machines are rated at 15 % of the engine MCR (configs/propulsion); action 1 is
# the full rating. Evaluation during training: 4 ships on fixed seeds (900000 + i).
name: ppo_pto_pti_preview_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  wave_preview: [0.0, 60.0, 120.0]   # wave radar: elevation 0, 60, 120 m ahead of the bow
episode_steps: 600            # 300 s episodes
n_envs: 8
total_timesteps: 800000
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
