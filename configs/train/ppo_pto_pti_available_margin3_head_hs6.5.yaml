# Shipped until 2026-12-17 (replaced by ppo_pto_pti_head_hs6.5.yaml, machine_action
# "tracking"): PPO on the PTO/PTI torque of both shaft machines (rated at 15 % of the
# engine MCR, configs/propulsion), machine_action "available": action +-1 is the torque the
# machine and the battery give at the machine's speed and the SOC at the interval start, the
# narrowest over +-3 % of that speed (available_speed_margin), so that a saturated action is
# not curtailed when the shaft speeds up within the 0.5 s interval; the learning rate annealed
# linearly to a tenth. Trained on a mix of operating points: a third of the ships in head seas
# Tz 12.5 s at the 24 kn setting with Hs drawn from [3, 7.5] m, a third in Hs 6.5 m, a third in
# the seed's parametric-roll case (Hs 4.5 m, Tz 9.0 s at the 18 kn setting); trained at the
# 24 kn point alone, a policy made the power fluctuate more than the PI at 18 kn. The seas of
# every training episode are new realisations; the evaluation seeds (10000-10019) are held out.
# Evaluation during training: 6 ships on fixed seeds (900000 + i), 2 per scenario.
# Seeds on the current physics (2026-12-17, after the cycle engine's burn correction and the
# governor's re-tuning; held-out seeds 10000-10019, 600 s; Hs 3.25 m and parametric roll on
# 10 seeds; brake-power std change against the PI, mean of the per-seed changes):
#   seed 0 (shipped, best checkpoint at 1,159,884 steps; 1,201,152 steps in 1,486 s with another
#     training and evaluations on the second core): Hs 6.5 m -44.9 %, curtailed in 0.3 of
#     1,200 intervals per seed; Hs 3.25 m -19.7 %; parametric roll -15.4 %; final -44.8 %;
#   seed 2: Hs 6.5 m -38.9 % (final -39.4 %), fuel +0.3 kg against the PI; Hs 3.25 m -51.2 %;
#     parametric roll -8.3 %;
#   seed 3: Hs 6.5 m -39.4 %, Hs 3.25 m -65.8 %, parametric roll +53.1 % (best checkpoint);
#     final -30.9 %, -68.5 %, -23.5 %;
#   the previous shipped policy (seed 2 on the physics before the correction, where it made
#     -43.3 %) on the current physics: -39.5 %.
# On the earlier physics: seed 0 -45.8 % but +4.7 % at Hs 3.25 m; seed 1 evaluation reward
# -284 against seed 2's -229; seed 2 resumed to 2.4 M steps: best (1.24 M) -45.1 %, final
# +30.3 % in the parametric-roll case; seed 2 with available_speed_margin 0.06: -43.0 %, no
# curtailment, parametric roll +38.9 %.
# The residual curtailment (a few intervals of the 20 seeds) is at the battery's charge-power
# limit where the shaft speeds up by more than the 3 % margin within the interval.
name: ppo_pto_pti_available_margin3_head_hs6.5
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
total_timesteps: 1200000      # 1,201,152 steps from scratch in 1,486 s (25 min, with
                              # another training on the second core)
seed: 0                       # the policy shipped until 2026-12-17: seed 0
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
