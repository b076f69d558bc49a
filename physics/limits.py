"""Limits every run shares: seeds and durations, checked with one message each.

Seeds are integers in [0, :data:`SEED_LIMIT`) everywhere (the env's reset seeds, the
scenarios' wave seeds, the evaluation's, the CLI's), so one seed means the same in each and
none fails after a run; durations are finite, positive and at most :data:`MAX_DURATION`.
"""

from __future__ import annotations

import math
import numbers

__all__ = ["SEED_LIMIT", "MAX_DURATION", "check_seed", "check_duration"]

SEED_LIMIT = 2**32
"""Seeds are integers in [0, SEED_LIMIT) (NumPy's legacy seeding in SB3 takes no more)."""
MAX_DURATION = 1.0e6
"""Longest simulated time of one run [s] (about 11.6 days)."""


def check_seed(seed, name: str = "seed") -> int:
    """``seed`` as an int; raises ValueError naming ``name`` unless it is in [0, 2**32)."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) \
            or not 0 <= int(seed) < SEED_LIMIT:
        raise ValueError(f"{name} = {str(seed)[:40]}; allowed: an integer in [0, 2**32)")
    return int(seed)


def check_duration(duration, name: str = "duration") -> float:
    """``duration`` [s] as a float; raises ValueError unless 0 < duration <= MAX_DURATION."""
    if isinstance(duration, bool) or not isinstance(duration, numbers.Real) \
            or not (math.isfinite(duration) and 0.0 < duration <= MAX_DURATION):
        shown = f"{duration:g}" if isinstance(duration, numbers.Real) else str(duration)[:40]
        raise ValueError(f"{name} = {shown} s; allowed: 0 < {name} <= "
                         f"{MAX_DURATION:g} s")
    return float(duration)
