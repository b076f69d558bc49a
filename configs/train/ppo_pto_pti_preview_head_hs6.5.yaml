# PPO on the PTO/PTI torque with a wave-radar preview: the incident-wave elevation 0, 60 and 120
# m ahead of the bow joins the observations. Trained on the same mix of operating points as the
# shipped ppo_pto_pti_head_hs6.5.yaml of its time (24 kn head seas with Hs from [3, 7.5] m and
# Hs 6.5 m, and the 18 kn parametric-roll case); trained at the head-sea point alone on the
# current physics it reached only -21.6 % brake-power std against the PI (peak shaving -18.3 %).
# Measured (1,201,152 steps in 1,105 s, 20 held-out seeds of Hs 6.5 m): -34.2 % against the PI
# for the best checkpoint (-29.8 % final), fuel 713.0 against 708.6 kg. Not shipped.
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
