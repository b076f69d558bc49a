# PPO on the PTO/PTI torque of both shaft machines, for the whole operating envelope and a
# voyage's charge balance: a residual on the tuned peak shaving (agents/residual.py: the action
# is the peak shaving's, configs/baselines/peak_shaving.yaml, plus 0.5 x the network's, so the
# untrained policy is the best simple controller and the network learns what it misses; the
# machine actions are then torques, machine_action "rated"). The correction's authority is
# relative: at most 1.2 x the peak shaving's own recent action rms (about 0.4 in Hs 6.5 m head
# seas, below 0.01 in a calm beam sea), capped at 0.5, so that where the peak shaving barely
# acts the network cannot add a fluctuation of its own.
#
# Domain randomisation: every episode draws its sea (Hs 2-7.5 m, Tz 7.5-13 s, heading
# 80-180 deg to either side, long-crested JONSWAP) and its initial SOC (0.45-0.75); the ships
# are split over three speed settings (24, 20 and 16 kn: env.scenario and extra_scenarios).
# The reward's SOC target is each episode's initial SOC; besides the squared deviation, the
# SOC price (reward.soc_price) charges the change of the squared deviation in every interval,
# so that charging away from the target costs within the 0.5 s step (a short discount horizon
# would not see the slow drift); the policy observes the deviation (soc_deviation).
#
# The base's SOC window (configs/baselines/peak_shaving.yaml: no discharge below the target -
# 0.04, no charge above + 0.04) also bounds the combined action; the shipped policy was trained
# before it existed (it acts only where the SOC leaves +-0.03 of the target).
#
# Run: shipsim train train/ppo_pto_pti_voyage.yaml   (writes runs/ppo_pto_pti_voyage/)
name: ppo_pto_pti_voyage
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  machine_action: rated
  domain:
    hs: [2.0, 7.5]
    tz: [7.5, 13.0]
    heading_deg: [80.0, 180.0]
    soc: [0.45, 0.75]
  reward:
    load_time_constant: 300.0
    soc: 20.0
    soc_price: 30000.0
  observations: [engine_speed_port, fuel_rack_port, brake_power_port, charge_air_port,
                 tc_speed_port, machine_torque_port, shaft_torque_port,
                 brake_power_fluctuation_port, engine_speed_fluctuation_port,
                 shaft_torque_fluctuation_port,
                 engine_speed_stbd, fuel_rack_stbd, brake_power_stbd, charge_air_stbd,
                 tc_speed_stbd, machine_torque_stbd, shaft_torque_stbd,
                 brake_power_fluctuation_stbd, engine_speed_fluctuation_stbd,
                 shaft_torque_fluctuation_stbd,
                 soc, soc_deviation, ship_speed, heave, roll, pitch, heave_velocity, roll_rate,
                 pitch_rate]
extra_scenarios: [scenarios/head_hs6.5_20kn.yaml, scenarios/head_hs6.5_16kn.yaml]
residual:
  scale: 0.5
  relative_authority: 1.2     # the correction at most 1.2 x the base action's rms (60 s)
episode_steps: 1200           # 600 s episodes
n_envs: 12                    # 4 ships per speed setting
total_timesteps: 1200000
seed: 0
ppo:                          # conservative updates: the base is good, keep near it
  learning_rate: 1.0e-4
  learning_rate_final: 1.0e-5
  n_steps: 1024               # 12,288 steps per update over the randomised seas
  batch_size: 1024
  n_epochs: 5
  gamma: 0.95
  gae_lambda: 0.95
  log_std_init: -1.5
  net_arch: [64, 64]
eval:
  freq: 98304
  n_episodes: 6
  seed: 900000
checkpoint_freq: 98304
