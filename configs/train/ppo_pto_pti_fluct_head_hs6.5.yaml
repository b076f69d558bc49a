# PPO on the PTO/PTI torque of both shaft machines, head seas Tz 12.5 s, observing only
# quantities whose distribution carries over to other operating points: the fluctuations of
# brake power, engine speed and shaft torque about their running means, the machine torques,
# the SOC and the heave and pitch motions. The absolute levels (brake power, fuel rack, charge
# air, turbocharger and ship speed) and the roll are left out: in training they stay near the
# 24 kn head-sea values (roll ~0), so at another speed setting or in parametric roll they are
# far outside what the network has seen (the shipped policy of the previous physics made the
# power fluctuate 2.8 x more than the PI governor in the parametric-roll case).
# Otherwise as ppo_pto_pti_head_hs6.5.yaml but at the 24 kn head-sea point only (8 ships, Hs
# from [3, 7.5] m). Measured (1,200,128 steps, 20 held-out seeds): Hs 6.5 m -17.1 % brake-power
# std against the PI (peak shaving -18.3 %), parametric-roll case +42.4 %: leaving out the
# absolute levels does not make the policy transfer; training on both points does
# (ppo_pto_pti_head_hs6.5.yaml). Not shipped.
name: ppo_pto_pti_fluct_head_hs6.5
algorithm: ppo
env_id: ShipPropulsion-v0
env:
  scenario: scenarios/head_hs6.5.yaml
  action_mode: pto_pti
  control_interval: 0.5
  hs_range: [3.0, 7.5]
  observations: [brake_power_fluctuation_port, engine_speed_fluctuation_port,
                 shaft_torque_fluctuation_port, machine_torque_port,
                 brake_power_fluctuation_stbd, engine_speed_fluctuation_stbd,
                 shaft_torque_fluctuation_stbd, machine_torque_stbd,
                 soc, heave, pitch, heave_velocity, pitch_rate]
episode_steps: 600            # 300 s episodes
n_envs: 8
total_timesteps: 1200000
seed: 0
ppo:
  learning_rate: 3.0e-4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.9
  gae_lambda: 0.9
  log_std_init: -1.0
  net_arch: [64, 64]
eval:
  freq: 40000
  n_episodes: 4
  seed: 900000
checkpoint_freq: 50000
