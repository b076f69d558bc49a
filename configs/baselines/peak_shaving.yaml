# Peak-shaving parameters tuned by `shipsim tune peak-shaving` (coordinate search,
# agents/baselines/tuning.py) on training seeds [0, 1, 2, 3], 900 s episodes,
# at the operating points of agents.baselines.tuning.TUNING_POINTS: mean brake-power-std
# change against the PI governor -40.4 % (start -30.4 %), charge sustained.
tau: 5.0
share: 1.5
speed_gain: 3.0
soc_gain: 2.0
