# The hindsight bound against every causal controller on 12 cells of the weather matrix
# (`shipsim evaluate --matrix evaluation/hindsight_24kn.yaml`, agents/matrix.py): Hs 2.5 and
# 5.5 m x Tz 8 and 12.5 s x headings 180/135/90 deg at 24 kn, 3 held-out seeds a cell, 1,800 s.
base_scenario: scenarios/head_hs6.5.yaml
hs: [2.5, 5.5]
tz: [8.0, 12.5]
headings_deg: [180.0, 135.0, 90.0]
speeds_kn: [24.0]
policies: [pi, peak_shaving, ppo_pto_pti_voyage, mpc, mpc_preview, hindsight]
n_seeds: 3
first_seed: 50000
duration: 1800.0
warmup: 60.0
