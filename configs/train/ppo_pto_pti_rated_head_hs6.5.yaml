# The policy shipped until 2026-12-17 (in git history): PPO on the PTO/PTI torque of both shaft machines (rated at 15 % of the
# engine MCR, configs/propulsion; action 1 is the full rating), trained on a mix of operating
# points: a third of the ships in head seas Tz 12.5 s at the 24 kn setting with Hs drawn from
# [3, 7.5] m, a third in Hs 6.5 m, and a third in the seed's parametric-roll case (Hs 4.5 m,
# Tz 9.0 s at the 18 kn setting). Trained at the 24 kn head-sea point alone, the policy met at
# 18 kn power levels it had never seen and made the power fluctuate more than the PI governor
# there (+42 % to +167 % on the current physics, also with observations of the fluctuations
# only: ppo_pto_pti_fluct_head_hs6.5.yaml). The seas of every training episode are new
# realisations from the env's generator; the evaluation seeds (10000-10019) are held out.
# Evaluation during training: 6 ships on fixed seeds (900000 + i), 2 per scenario.
# Measured (held-out seeds 10000-10019, 600 s): Hs 6.5 m brake-power std -39.7 % [-43.4, -35.9]
# against the PI, -25.9 % against peak shaving, fuel 709.6 vs 708.6 kg, curtailed in 219 of
# 1,200 intervals (the battery's charge-power limit); Hs 3.25 m -56.7 %, parametric-roll case
# -47.9 %. Replaced by ppo_pto_pti_head_hs6.5 (machine_action "available").
name: ppo_pto_pti_rated_head_hs6.5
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
total_timesteps: 1200000      # shipped: 1,201,152 steps from scratch in 1,465 s (24 min,
                              # with another training on the second core)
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
