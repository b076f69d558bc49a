"""Memory a run will need, checked against what the machine has before the run starts.

A long run at a fine output interval, or a batch of many long episodes, records its time
histories in arrays allocated up front; :func:`check_memory` refuses one that would not fit
(with the estimate and what is available) instead of failing, or swapping, part-way.
"""

from __future__ import annotations

import os

__all__ = ["available_memory", "check_memory", "MEMORY_SHARE"]

MEMORY_SHARE = 0.8
"""Share of the available memory a run may plan to use [-]."""


def available_memory() -> int:
    """Memory available to a new allocation [bytes]: ``MemAvailable`` (Linux), else the total."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - exotic platforms
        return 2**63


def check_memory(n_bytes: float, what: str) -> None:
    """Refuse a run whose estimate ``n_bytes`` exceeds :data:`MEMORY_SHARE` of the available.

    Raises
    ------
    MemoryError
        Naming ``what``, the estimate and the available memory [GiB].
    """
    have = available_memory()
    if n_bytes > MEMORY_SHARE * have:
        raise MemoryError(f"{what} would need about {n_bytes / 2**30:.3g} GiB; this machine has "
                          f"{have / 2**30:.3g} GiB available (a run may plan "
                          f"{MEMORY_SHARE:.0%} of it): shorten it, record less often or run "
                          "fewer at once")
