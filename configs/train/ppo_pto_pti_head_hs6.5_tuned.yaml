# The shipped policy, second stage: ppo_pto_pti_head_hs6.5.yaml's policy (its best checkpoint,
# trained from scratch first: `shipsim train train/ppo_pto_pti_head_hs6.5.yaml`, 1,273 s)
# fine-tuned on the 24 kn head-sea point alone (half the ships with Hs drawn from [3, 7.5] m,
# half in Hs 6.5 m; no parametric-roll ships), learning rate 1e-4 -> 1e-5 over 400,000 steps,
# starting from the first stage's weights and normalisation statistics (init_policy). Shipped:
# this run's best/ checkpoint. `shipsim train train/ppo_pto_pti_head_hs6.5_tuned.yaml` after
# the first stage, from the folder holding runs/ (400,000 steps in 365 s; both stages 1,625 s
# from scratch, 2026-12-18).
# Measured 2026-12-18 (trained again after the mean-value engine's brake torque became the
# step mean): the first stage validation -51.3 %; this run's best/ at 199,980 steps (its fifth
# evaluation; shipped) validation -51.9 %, held out -50.8 %, fuel -2.0 +- 0.6 kg, Hs 3.25 m
# -71.2 %, parametric roll -23.7 % (the first stage: -70.6 / -36.2 %); final/ validation
# -51.6 %.
# Measured before (2026-12-17, the earlier brake-torque output; the best/ then shipped was the
# first evaluation, 39,996 steps; Hs 6.5 m brake-power std change against the PI as the
# ratio of the mean stds on the held-out seeds 10000-10019, 600 s, validation seeds
# 20000-20019 in brackets):
#   shipped then (this config, best/): -50.5 % (validation -51.4 %), fuel -1.9 +- 0.6 kg; Hs 3.25 m
#     -71.4 %, parametric roll -30.3 % (20 seeds; the first stage: -73.7 % / -35.7 %);
#   this config, final/: validation -48.5 %;
#   the first stage's policy: -49.7 % (validation -50.6 %);
#   fine-tuned on the first stage's mix of operating points (300,000 steps; learning rate
#     1e-4 -> 1e-5 / 5e-5 -> 1e-5): validation -50.3 / -49.7 % best, -48.9 / -49.3 % final;
#   with half the ships in Hs 6.5 m and a quarter each in the Hs range and the parametric-roll
#     case (400,000 steps): validation -49.7 % best, -49.2 % final.
name: ppo_pto_pti_head_hs6.5_tuned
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
extra_scenarios: [scenarios/head_hs6.5.yaml]   # 6 ships in the Hs range, 6 in Hs 6.5 m
episode_steps: 600            # 300 s episodes
n_envs: 12
total_timesteps: 400000       # 365 s; shipped: the best checkpoint, at 199,980 steps
seed: 10                      # not the first stage's 0: new training seas
ppo:
  learning_rate: 1.0e-4
  learning_rate_final: 1.0e-5  # a third of the first stage's rates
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
init_policy: runs/ppo_pto_pti_head_hs6.5/best   # the first stage (relative to the working directory)
