# Trained on the fast model, proven on the full one: the head-sea case and four other cells of
# the weather matrix at the full-fidelity plant (the default hull mesh, 100 wave components,
# the multi-rate step with the mean-value engine), 3 held-out seeds, 1,800 s.
# Run: shipsim evaluate --matrix evaluation/full_fidelity_subset.yaml --out results/full_fidelity
base_scenario: scenarios/head_hs6.5.yaml
hs: [2.5, 4.0, 5.5, 7.0]
tz: [8.0, 10.0, 12.5]
headings_deg: [180.0, 135.0, 90.0]
speeds_kn: [16.0, 20.0, 24.0]
cells:                          # [hs, tz, heading_deg, speed_kn]
  - [7.0, 12.5, 180.0, 24.0]    # the head-sea case of the matrix (Hs 6.5 m is not on its grid)
  - [5.5, 10.0, 180.0, 20.0]
  - [4.0, 10.0, 135.0, 20.0]
  - [4.0, 8.0, 90.0, 16.0]
  - [2.5, 12.5, 180.0, 24.0]
policies: [pi, peak_shaving, ppo_pto_pti_voyage]
n_seeds: 3
first_seed: 50000
duration: 1800.0
warmup: 60.0
fidelity:                       # ship_env.FULL_FIDELITY, every field named (a mapping
  mesh_scale: 1.0               # changes only the fields it names on top of the default)
  mesh: null                    # the ship config's mesh
  n_components: 100
  engine_model: mean_value
  motion_dt: 0.5
  pressure_quadrature: edge_midpoint
  pressure_integrations: 2      # RK4: two integrations per step, two stages moved
  engine_substep: null          # the engine model's 0.02 s
  propulsion_substeps: 5
