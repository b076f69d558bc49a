# Operability of the reference ro-pax at the 24 kn setting over Hs x Tz x heading (`shipsim
# campaign campaigns/operability.yaml`): the coupled plant at full fidelity, long-crested
# JONSWAP seas, 2 seeds a cell, 1,800 s each. A cell is operable when the seed-mean of every
# statistic below is at most its limit. Figure: operability.png; table operability.md.
name: operability
base_scenario: scenarios/head_hs6.5.yaml
kind: simulate
fidelity:            # the full model, multi-rate (ship_env.FULL_FIDELITY)
  {mesh_scale: 1.0, n_components: 100, engine_model: mean_value, motion_dt: 0.5,
   pressure_quadrature: edge_midpoint, propulsion_substeps: 5}
axes:
  sea_state.hs: [2.0, 4.0, 6.0]                 # m
  sea_state.tz: [6.0, 8.0, 10.0, 12.5]          # s
  sea_state.heading_deg: [180.0, 135.0, 90.0]   # 180: head seas
n_seeds: 2
first_seed: 71000
duration: 1800.0
warmup: 120.0
leave_out_breaking: true
record:
  statistics: [roll_rms, roll_max, pitch_rms, emergence_fraction, emergence_per_hour,
               engine_limited_fraction, engine_above_mcr_fraction, speed_loss, simulated]
criteria:
  roll_rms:
    limit: 6.0
    description: "RMS roll [deg]; NORDFORSK (1987) limit for merchant ships"
  pitch_rms:
    limit: 1.5
    description: "RMS pitch [deg]; NORDFORSK (1987) limit for naval vessels and fast craft, a
      conservative one for a ro-pax"
  emergence_fraction:
    limit: 0.10
    description: "share of time a propeller's tips are out of the water (h/R < 1); this
      project's default, no general standard: set your own"
  engine_limited_fraction:
    limit: 0.10
    description: "share of time an engine's rack is on a limit (mechanical stop, torque or
      smoke limiter); this project's default for an overloaded engine: set your own"
figure: operability
quick:
  axes:
    sea_state.hs: [2.0, 6.0]
    sea_state.tz: [8.0, 12.5]
    sea_state.heading_deg: [180.0, 90.0]
  n_seeds: 1
  duration: 200.0
  warmup: 40.0
  settle: 60.0
  fidelity: {mesh_scale: 0.5, n_components: 30, motion_dt: 0.5, propulsion_substeps: 5}
