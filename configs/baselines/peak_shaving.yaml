# Peak-shaving parameters tuned by `shipsim tune peak-shaving` (coordinate search,
# agents/baselines/tuning.py) on training seeds [0, 1, 2, 3], 900 s episodes,
# at the operating points of agents.baselines.tuning.TUNING_POINTS: mean brake-power-std
# change against the PI governor -46.2 % (start -44.9 %), charge sustained.
tau: 3.0
share: 4.0
speed_gain: 3.0
soc_gain: 4.0
