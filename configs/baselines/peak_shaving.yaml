# Peak-shaving parameters tuned by `shipsim tune peak-shaving` (coordinate search,
# agents/baselines/tuning.py) on training seeds [0, 1, 2, 3], 900 s episodes,
# at the operating points of agents.baselines.tuning.TUNING_POINTS: mean brake-power-std
# change against the PI governor -38.6 % (start -38.6 %), charge sustained.
tau: 8.0
share: 2.0
speed_gain: 1.5
soc_gain: 4.0
# The SOC window (not searched): no discharge below the target - 0.04, no charge above the
# target + 0.04, each side tapered over the last 0.01 (agents/baselines/peak_shaving.py).
soc_window: 0.04
soc_taper: 0.01
