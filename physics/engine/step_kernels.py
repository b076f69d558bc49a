"""The engine's entry point for the coupled, batched ``step`` kernel.

:func:`engine_advance` advances either model variant, so the coupled step calls one function
whatever the config says. The variant is chosen by the *type* of its ``cycle`` argument (None:
the mean-value model, an array: the cycle model; :func:`variant_tag`), not by a value: numba
prunes the other variant's branch, so a process that runs the mean-value engine never compiles
the cycle model, and the reverse. The crankshaft speed is an input (a state of the shaft line);
the brake torque it returns is the mean over the step.
"""

from __future__ import annotations

import numpy as np

from physics._jit import njit
from physics.engine.cycle_kernels import engine_cycle_advance
from physics.engine.layout import P_MODEL
from physics.engine.meanvalue_kernels import engine_mv_advance

__all__ = ["engine_advance", "variant_tag"]


def variant_tag(params: np.ndarray):
    """The ``cycle`` argument of :func:`engine_advance` for engine ``params``.

    None where ``params[P_MODEL]`` is the mean-value model (1), else an empty float array.
    """
    return None if params[P_MODEL] == 1.0 else np.zeros(0)


@njit
def engine_advance(params, cycle, state, dt, omega, fuel, out):
    """Advance the engine over ``dt`` [s] at crankshaft speed ``omega`` [rad/s].

    Parameters
    ----------
    params : float64 array (N_PARAMS,)
        From :func:`physics.engine.params.build_engine_params`.
    cycle : None or array
        None: the mean-value model; any array: the cycle model (:func:`variant_tag` of
        ``params``, which follows ``params[P_MODEL]``). A compile-time choice, see above.
    state : float64 array
        The engine's state slice: ``n_states_cycle(n_cylinders)`` values for the cycle model,
        ``N_STATES_MV`` for the mean-value model (the same leading layout).
    dt : float
        Outer step [s].
    omega : float
        Crankshaft speed [rad/s], held over the step.
    fuel : float
        Fuel per cylinder and cycle [kg] (governor rack times ``params[P_MF_FULL]``).
    out : float64 array (N_OUTPUTS,)
        Outputs (``O_*`` of :mod:`physics.engine.layout`); ``out[O_TORQUE]`` is the brake torque
        [N m] for the shaft line, ``out[O_P_IM]`` the charge-air pressure [Pa] for the governor.
    """
    if cycle is None:
        engine_mv_advance(params, state, dt, omega, fuel, out)
    else:
        engine_cycle_advance(params, state, dt, omega, fuel, out)
