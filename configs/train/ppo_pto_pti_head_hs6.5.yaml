# The shipped policy's first stage (the second, ppo_pto_pti_head_hs6.5_tuned.yaml, fine-tunes
# this run's best/ checkpoint at the 24 kn point): PPO on the PTO/PTI torque of both shaft
# machines (rated at 15 % of the engine MCR, configs/propulsion), machine_action "tracking": action +-1 is the torque the
# machine and the battery give at the machine's speed and the SOC at every plant evaluation
# within the 0.5 s interval (the plant's COMMAND_FRACTION mode, physics.hybrid.hybrid_kernels),
# both machines alike, hotel share included, and an action in between the same fraction of it,
# so that a full action follows the range as the shaft speeds up or slows down and no action
# in [-1, 1] is ever curtailed. The load part of the reward penalises the brake power's
# deviation from its 300 s moving mean (the default 30 s leaves the slower swings of the wave
# groups unpenalised, which the evaluation's standard deviation over 540 s counts; the
# fluctuation observations use the same mean). The learning rate annealed linearly to a tenth.
# Trained on a mix of operating points: a third of the ships in head seas Tz 12.5 s at the
# 24 kn setting with Hs drawn from [3, 7.5] m, a third in Hs 6.5 m, a third in the seed's
# parametric-roll case (Hs 4.5 m, Tz 9.0 s at the 18 kn setting); trained at the 24 kn point
# alone, a policy made the power fluctuate more than the PI at 18 kn. The seas of every
# training episode are new realisations; the evaluation seeds (10000-10019) are held out.
# Evaluation during training: 6 ships on fixed seeds (900000 + i), 2 per scenario.
# Trained again 2026-12-18 after the mean-value engine's brake torque became the step mean
# (seed 0, best/, 1,201,152 steps in 1,260 s): validation -51.3 %, Hs 3.25 m -70.6 %,
# parametric roll -36.2 % (20 seeds); the shipped policy fine-tunes it (_tuned.yaml).
# Measured before (2026-12-17; Hs 6.5 m brake-power std change against the PI as the ratio of
# the mean stds on the held-out seeds 10000-10019, 600 s, and on the validation seeds
# 20000-20019 that chose among the runs; fuel as the paired difference against the PI on 10000-10019; two
# trainings side by side on the two cores, 1,201,152 steps each unless said), all with
# machine_action "tracking":
#   this config (300 s, seed 0, best checkpoint at 1,199,880 steps; 1,273 s; shipped until the
#     fine-tuning): held out -49.7 % (validation -50.6 %), fuel -2.1 kg, no interval curtailed;
#     Hs 3.25 m -74.0 %, parametric roll -35.0 % (10 seeds); final checkpoint -49.6 %
#     (validation -50.5 %); checkpoints at 0.95 / 1.0 / 1.05 / 1.1 / 1.15 M steps: validation
#     -45.7 / -46.8 / -48.4 / -49.1 / -49.7 %;
#   300 s, seeds 1, 2, 3: best evaluation rewards -305, -296 and (stopped at 760,000 steps)
#     -308 against seed 0's -229: not evaluated further; seeds 4 and 5, stopped at 400,000
#     steps: -343 and -353 there (seed 0: -288, seeds 1-3: -374 to -321);
#   300 s, seed 0, 2,002,944 steps (2,148 s): -48.3 % best, -48.6 % final (validation -49.0 /
#     -48.9 %); 300 s with the load weight 2: -47.8 % (validation -48.4 %);
#   600 s, seed 0: -49.5 % best, -49.3 % final (validation -50.5 / -50.4 %), fuel -2.2 kg;
#   450 s, seed 0 (1,306 s; run after the choice): -49.6 % best (validation -50.8 %), fuel
#     -2.1 kg: not shipped, the same within the scatter;
#   120 s, seed 0 (shipped before, best at 1,199,880 steps; 1,644 s): -47.9 % (validation
#     -48.5 %), fuel -1.6 kg; Hs 3.25 m -61.8 %, parametric roll -23.7 % (10 seeds);
#   the default 30 s (best at 1,159,884 steps; 1,232 s): -46.3 %, fuel -1.6 kg; Hs 3.25 m
#     -20.6 %, parametric roll -32.8 %; seed 2: -44.1 %, Hs 3.25 m -43.6 %, parametric roll
#     -2.5 %;
#   30 s with net_arch [128, 128]: -44.3 % best, -47.2 % final (fuel -2.0 kg); 120 s with
#     [128, 128] (1,343 s): -45.7 % best, -46.0 % final (fuel -0.1 / -0.2 kg);
#   30 s with gamma 0.95: -35.9 % best, -39.7 % final, fuel +3.5 / +2.8 kg; gamma 0.97 with
#     gae_lambda 0.95: -43.4 %, fuel +1.4 kg.
# With machine_action "available" (the range at the interval start, narrowest over +-3 % of the
# speed: ppo_pto_pti_available_margin3_head_hs6.5.yaml, shipped before) seed 0 made -44.7 %
# with 6 of the 24,000 intervals curtailed where the shaft sped up beyond the margin.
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
total_timesteps: 1200000      # 1,201,152 steps from scratch in 1,273 s (21 min,
                              # with another training on the second core)
seed: 0                       # seed 0 (the other seeds in the header)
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
