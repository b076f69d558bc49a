# The seed's parametric-roll case: head seas Hs 4.5 m, Tz 9.0 s at reduced speed (about 16 kn),
# where the mean encounter period is near half the natural roll period.
name: parametric_roll
ship: ships/ropax.yaml
seakeeping: seakeeping/ropax.yaml
propulsion: propulsion/ropax_twin_screw.yaml
engine: engines/medium_speed_12v51.yaml
sea_state: seastates/head_hs4.5_tz9.0.yaml
speed_kn: 18.0          # governor setting of 18 kn in calm water: about 16 kn in these waves
duration: 3600.0
seed: 1
initial_roll_deg: 0.5   # a small initial heel that parametric roll can grow from
