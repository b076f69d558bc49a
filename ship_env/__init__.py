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

At the environments' default fidelity (``TRAINING_FIDELITY``: a hull mesh of its own that
keeps the reference mesh's rows between the waterline and the deck, the pressure at the
vertices, the full model's 100 wave components) the roll builds up in the parametric-roll sea
as in the full model: from the 0.5 deg initial heel to 16-18 deg within 1,200 s at zero action
(``tests/ship_env/test_parametric_roll.py``), while the same sea with Tz 6.0 s leaves it
decaying. ``docs/fidelity.md`` has the table of the fidelities (speed, parametric roll, power
fluctuation, speed loss) and the measurements behind the choice.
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
