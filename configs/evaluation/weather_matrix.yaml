# The weather matrix of `shipsim evaluate --matrix evaluation/weather_matrix.yaml`
# (agents/matrix.py): every policy over 4 x 3 x 3 x 3 = 108 operating points of the reference
# ro-pax, long-crested JONSWAP seas of the base scenario's spectral shape, 3 held-out seeds a
# cell, 1,800 s episodes. The first policy is the reference of the changes.
base_scenario: scenarios/head_hs6.5.yaml
hs: [2.5, 4.0, 5.5, 7.0]            # m
tz: [8.0, 10.0, 12.5]               # s
headings_deg: [180.0, 135.0, 90.0]  # 180: head seas
speeds_kn: [16.0, 20.0, 24.0]
policies: [pi, peak_shaving, ppo_pto_pti_head_hs6.5, ppo_pto_pti_voyage]
n_seeds: 3
first_seed: 50000                   # disjoint from training, validation and evaluate seeds
duration: 1800.0                    # s
warmup: 60.0                        # s
