# The weather-matrix evaluation of the controllers as a campaign (`shipsim campaign
# campaigns/weather_matrix.yaml`, one Ray task per cell, policy and seed): the same grid,
# seeds and episodes as `shipsim evaluate --matrix evaluation/weather_matrix.yaml`, summarised
# by the same code (matrix.csv, matrix.nc, matrix.md, heat maps of the change against the
# first policy). Cells beyond the breaking limit are left out and listed.
name: weather_matrix
base_scenario: scenarios/head_hs6.5.yaml
kind: evaluate
axes:
  sea_state.hs: [2.5, 4.0, 5.5, 7.0]            # m
  sea_state.tz: [8.0, 10.0, 12.5]               # s
  sea_state.heading_deg: [180.0, 135.0, 90.0]   # 180: head seas
  speed_kn: [16.0, 20.0, 24.0]
  policy: [pi, peak_shaving, ppo_pto_pti_head_hs6.5, ppo_pto_pti_voyage]
n_seeds: 3
first_seed: 50000     # disjoint from training, validation and evaluate seeds
duration: 1800.0
warmup: 60.0
leave_out_breaking: true
figure: weather_matrix
quick:
  axes:
    sea_state.hs: [4.0]
    sea_state.tz: [10.0]
    sea_state.heading_deg: [180.0, 135.0]
    speed_kn: [20.0]
    policy: [pi, peak_shaving, ppo_pto_pti_voyage]
  n_seeds: 1
  duration: 240.0
