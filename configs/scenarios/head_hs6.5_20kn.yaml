# The seed's heavy-weather sea (head seas Hs 6.5 m, Tz 12.5 s) at the 20 kn governor setting:
# a speed group of the domain-randomised training (configs/train/ppo_pto_pti_voyage.yaml, whose
# domain draws the sea of every episode) and a cell of the weather matrix.
name: head_hs6.5_20kn
ship: ships/ropax.yaml
seakeeping: seakeeping/ropax.yaml
propulsion: propulsion/ropax_twin_screw.yaml
engine: engines/medium_speed_12v51.yaml
sea_state: seastates/head_hs6.5_tz12.5.yaml
speed_kn: 20.0
duration: 3600.0
seed: 1
