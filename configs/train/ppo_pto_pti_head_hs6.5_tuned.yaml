# The shipped PTO/PTI policy, second stage (agents/policies/ppo_pto_pti_head_hs6.5): the first
# stage's policy (ppo_pto_pti_head_hs6.5.yaml, its best/ checkpoint) fine-tuned on the 24 kn
# head-sea point alone (half the ships with Hs drawn from [3, 7.5] m, half in Hs 6.5 m; no
# parametric-roll ships), learning rate 1e-4 -> 1e-5 over 400,000 steps, starting from the
# first stage's weights and normalisation statistics (init_policy). The actions, observations
# and reward are the first stage's (init_policy requires them to be the same). The shipped
# policy is this run's best/ checkpoint.
#
# Run, from the folder holding runs/, after the first stage:
#   shipsim train train/ppo_pto_pti_head_hs6.5.yaml
#   shipsim train train/ppo_pto_pti_head_hs6.5_tuned.yaml   (writes runs/ppo_pto_pti_head_hs6.5_tuned/)
# Results: agents/policies/README.md; variants tried: docs/experiments.md.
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
total_timesteps: 400000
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
