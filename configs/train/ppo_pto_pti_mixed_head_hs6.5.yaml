# PPO on the PTO/PTI torque of both shaft machines, trained on a mix of operating points: a
# third of the ships in head seas Tz 12.5 s at the 24 kn setting with Hs drawn from
# [3, 7.5] m (as ppo_pto_pti_head_hs6.5.yaml), a third in Hs 6.5 m, and a third in the seed's
# parametric-roll case (Hs 4.5 m, Tz 9.0 s at the 18 kn setting, large roll). A policy trained
# at the 24 kn head-sea point alone meets, at 18 kn and in parametric roll, power levels and
# roll angles it has never seen, and made the power fluctuate more than the PI governor there.
# The evaluation seeds (10000-10019) are not among the training seeds (seed + ship index, from
# the env's generator), so every evaluated sea is held out.
name: ppo_pto_pti_mixed_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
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
