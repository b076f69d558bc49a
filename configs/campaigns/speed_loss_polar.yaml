# Speed loss in waves over heading x Hs at the 24 kn governor setting (`shipsim campaign
# campaigns/speed_loss_polar.yaml`): the coupled plant at full fidelity with its PI governors,
# long-crested JONSWAP seas of the base scenario's Tz (12.5 s) and spectral shape, 2 seeds a
# point, 1,800 s each. Figure: speed_loss_polar.png (speed loss against heading, one curve per
# Hs), table speed_loss_polar.md.
name: speed_loss_polar
base_scenario: scenarios/head_hs6.5.yaml
kind: simulate
fidelity:            # the full model, multi-rate (ship_env.FULL_FIDELITY)
  {mesh_scale: 1.0, n_components: 100, engine_model: mean_value, motion_dt: 0.5,
   pressure_quadrature: edge_midpoint, propulsion_substeps: 5}
axes:
  sea_state.hs: [2.0, 4.0, 6.0]                                       # m
  sea_state.heading_deg: [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0]  # 180: head seas
n_seeds: 2
first_seed: 70000
duration: 1800.0     # s
warmup: 120.0        # s left out of the statistics
record:
  statistics: [speed_mean, speed_loss, speed_loss_pct, roll_rms, pitch_rms,
               engine_power_mean, engine_power_std, engine_limited_fraction,
               emergence_fraction, simulated]
figure: speed_loss_polar
quick:               # the tests' variant: 2 x 3 points, 1 seed, 200 s at a coarse fidelity
  axes:
    sea_state.hs: [2.0, 6.0]
    sea_state.heading_deg: [0.0, 90.0, 180.0]
  n_seeds: 1
  duration: 200.0
  warmup: 40.0
  settle: 60.0
  fidelity: {mesh_scale: 0.5, n_components: 30, motion_dt: 0.5, propulsion_substeps: 5}
