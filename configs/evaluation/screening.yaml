# The screening matrix a policy is chosen by, before any held-out evaluation: 16 operating
# points off the weather matrix's grid (Hs 3 and 6 m x Tz 9 and 11.5 s x 160 and 110 deg x 18
# and 22 kn), seeds 70000 on (disjoint from training, validation and the held-out seeds of
# evaluate and the matrix), 900 s episodes. Add the candidate policy folders to `policies`.
# Run: shipsim evaluate --matrix evaluation/screening.yaml --out results/screening
base_scenario: scenarios/head_hs6.5.yaml
hs: [3.0, 6.0]                      # m
tz: [9.0, 11.5]                     # s
headings_deg: [160.0, 110.0]
speeds_kn: [18.0, 22.0]
policies: [pi, peak_shaving, ppo_pto_pti_voyage]
n_seeds: 2
first_seed: 70000
duration: 900.0                     # s
warmup: 60.0                        # s
