# The MPC's control model, identified by `shipsim tune mpc`
# (agents/baselines/mpc_model.py) from env runs with the PI governor and a random
# machine torque (+-0.3 of its rating) on training seeds [11, 12],
# 900 s at (0 m, 10 s, 180 deg, 24 kn), (6.5 m, 12.5 s, 180 deg, 24 kn), (4 m, 8 s, 180 deg, 24 kn), (5.5 m, 10 s, 135 deg, 24 kn), (3 m, 10 s, 180 deg, 20 kn), (4.5 m, 9 s, 180 deg, 18 kn), (7 m, 12.5 s, 180 deg, 16 kn), (4 m, 10 s, 135 deg, 20 kn).
# Lag model: one-step residual 0.495 of the engine-torque change; fitted
# machine torque ratio 3.348 (the machine's speed ratio: 2.918).
# Predictor skill (1 - residual / variance, held-out half) at 1, 2, 4, 8, 12 and
# 20 steps ahead: history only 0.61 0.20 -0.03 -0.05 -0.06 0.00; with the wave radar 0.65 0.35 0.27 0.26 0.26 0.25.
# The weights are the defaults of identify(), chosen by a search on training seeds
# (docs/experiments.md).
horizon: 20             # steps of 0.5 s
lag: 0.443535
load_gain: 0.304422
torque_limit: 244780     # N m, engine torque at the rack stop
weight_rate: 0.002
weight_limit: 0.2
weight_soc: 4e+06
soc_margin: 0.03
mean_time_constant: 120   # s
blend_time_constant: 60   # s
preview: [0, 25, 50, 75, 100, 150, 200, 300]   # m ahead of the bow
