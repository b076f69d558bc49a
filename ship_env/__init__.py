"""Gymnasium environments over the :mod:`physics` kernels (single and native vector form).

``import ship_env`` registers (single env via ``gymnasium.make``, native vector env via
``gymnasium.make_vec``, which uses it by default):

======================  ===============================================  ===================
id                      scenario                                          episode (TimeLimit)
======================  ===============================================  ===================
ShipPropulsion-v0       head seas Hs 6.5 m, Tz 12.5 s at 24 kn           1,200 steps (600 s)
ShipPropulsionHeadHs6.5-v0  the same scenario, named                      1,200 steps
ShipPropulsionParamRoll-v0  head seas Hs 4.5 m, Tz 9.0 s at the 18 kn       1,200 steps
                        setting (about 16 kn in the waves), 0.5 deg initial
                        roll: ``configs/scenarios/parametric_roll.yaml``
======================  ===============================================  ===================

At the environments' training fidelity (``TRAINING_FIDELITY``: half mesh, 40 wave
components) the roll does not build up in the parametric-roll sea: measured at zero action
over 1,200 s (seeds 0 and 1), the 0.5 deg initial roll decays (largest roll 0.6 / 0.5 deg);
with the full mesh and 100 components (``fidelity={"mesh_scale": 1.0, "n_components": 100}``,
the multi-rate step kept) it grows to 17.8 / 17.9 deg, and the simulator's default fidelity
gives roll of the order of 20 deg (``tests/physics/test_plant_findings.py``). Either change
alone is not enough (half mesh with 100 components: 1.3 / 1.5 deg; full mesh with 40: 0.6 /
0.5 deg). At the training fidelity the env id is the second, lighter operating point (18 kn
setting, Hs 4.5 m, Tz 9.0 s) for training and evaluation, not a parametric-roll case.
"""

from __future__ import annotations

import gymnasium

from ship_env.config import TRAINING_FIDELITY, EnvConfig, RewardConfig
from ship_env.env import ShipPropulsionEnv
from ship_env.vector import ShipPropulsionVectorEnv

__all__ = ["ShipPropulsionEnv", "ShipPropulsionVectorEnv", "EnvConfig", "RewardConfig",
           "TRAINING_FIDELITY", "ENV_IDS"]

MAX_EPISODE_STEPS = 1200
"""Registered episode length: 600 s at the default 0.5 s control interval."""

ENV_IDS = {
    "ShipPropulsion-v0": "scenarios/head_hs6.5.yaml",
    "ShipPropulsionHeadHs6.5-v0": "scenarios/head_hs6.5.yaml",
    "ShipPropulsionParamRoll-v0": "scenarios/parametric_roll.yaml",
}
"""Registered ids and their scenario files (relative to the configs folder)."""

for _id, _scenario in ENV_IDS.items():
    if _id not in gymnasium.registry:
        gymnasium.register(
            id=_id,
            entry_point="ship_env.env:ShipPropulsionEnv",
            vector_entry_point="ship_env.vector:ShipPropulsionVectorEnv",
            max_episode_steps=MAX_EPISODE_STEPS,
            kwargs={"scenario": _scenario},
        )
