"""Time from a new Python process to its first env step, warm (numba cache filled) and cold.

    .venv/bin/python benchmarks/startup.py [--cold] [--repeats 3]

Warm: a fresh interpreter imports ``ship_env``, makes ``ShipPropulsion-v0``, resets and steps
it once, with the kernels in numba's on-disk cache (this script fills it first); the time is
the wall time of the whole child process, interpreter start included, the best of
``--repeats``. Cold (``--cold``): the same with an empty numba cache in a temporary folder
(``NUMBA_CACHE_DIR``), i.e. every kernel compiled, once; the child's stderr shows the notice
it prints before compiling. The machine's load average is printed beside.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

CHILD = ("import numpy as np, gymnasium as gym, ship_env; "
         "env = gym.make('ShipPropulsion-v0'); env.reset(seed=0); "
         "env.step(np.zeros(env.action_space.shape, np.float32))")


def _run(env: dict[str, str]) -> tuple[float, str]:
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True,
                       check=True)
    return time.perf_counter() - t0, p.stderr.strip()


def main() -> None:
    """Print the start-up times."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cold", action="store_true", help="also time a cold start (minutes)")
    ap.add_argument("--repeats", type=int, default=3, help="warm starts timed; the best shown")
    args = ap.parse_args()
    print(f"load average: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    env = dict(os.environ)
    _run(env)                                  # fill the cache
    warm = min(_run(env)[0] for _ in range(args.repeats))
    print(f"warm start to the first env step: {warm:.2f} s (target <= 4 s)")
    if args.cold:
        with tempfile.TemporaryDirectory() as cache:
            cold, err = _run({**env, "NUMBA_CACHE_DIR": cache})
        print(f"cold start (every kernel compiled): {cold:.0f} s (target <= 60 s)")
        if err:
            print(f"its notice: {err.splitlines()[0]}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
