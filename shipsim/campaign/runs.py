"""One campaign run, as a worker executes it: plain data in, plain data out.

:func:`execute_run` takes the spec of :meth:`shipsim.campaign.config.Campaign.spec` (the run's
whole scenario as a mapping, its seed and what to record) and returns its statistics, the
optional time histories, why it stopped and where and how long it ran. It is the only code a
Ray worker runs; the serial backend calls it in the driver process, so a campaign's results
do not depend on where its runs were executed.

The numba kernels are compiled (or loaded from the on-disk cache) by the first run in a
process and reused by every later run in that process: a Ray worker process executes many
tasks, so each worker pays the start-up once. ``first_in_process`` in the result says which
run paid it.
"""

from __future__ import annotations

import os
import socket
import time
import traceback
from typing import Any

import numpy as np

__all__ = ["execute_run", "guarded_run", "history_times"]

_PROCESS = {"runs": 0}
MAX_ERROR = 2000
"""Longest error text kept per failed run [characters]."""


def history_times(duration: float, interval: float) -> np.ndarray:
    """The instants [s] of the stored time histories.

    ``interval``, 2 ``interval``, ... up to ``duration``.
    """
    n = int(np.floor(duration / interval + 1e-9))
    return interval * np.arange(1, n + 1)


def _histories(ds, names, duration: float, interval: float) -> dict[str, np.ndarray]:
    """The variables ``names`` sampled at :func:`history_times` (NaN after an early stop)."""
    t_out = history_times(duration, interval)
    t = np.asarray(ds["time"].values, float)
    out = {}
    for name in names:
        v = np.asarray(ds[name].values, float)
        shape = (t_out.shape[0],) + v.shape[1:]
        res = np.full(shape, np.nan)
        if t.size:
            # the nearest recorded instant at or before each output instant
            k = np.searchsorted(t, t_out + 1e-9, side="right") - 1
            ok = (k >= 0) & (t_out <= t[-1] + 1e-9)
            res[ok] = v[k[ok]]
        out[name] = res
    return out


def _simulate(spec: dict[str, Any]) -> dict[str, Any]:
    from physics.config.base import from_mapping
    from physics.config.scenario import ScenarioConfig
    from physics.plant.simulator import Simulator
    from shipsim.campaign.statistics import simulate_statistics
    from shipsim.commands.simulate import default_settle

    sc = from_mapping(ScenarioConfig, spec["scenario"], key="scenario")
    settle = spec["settle"] if spec["settle"] is not None else default_settle(sc)
    ds = Simulator(sc).run(sc.duration, settle=settle, progress=False)
    out = {"statistics": simulate_statistics(ds, spec["statistics"], spec["warmup"]),
           "stop_reason": str(ds.attrs["stop_reason"])}
    if spec["histories"]:
        out["histories"] = _histories(ds, spec["histories"], sc.duration,
                                      spec["history_interval"])
    return out


def _evaluate(spec: dict[str, Any]) -> dict[str, Any]:
    from agents.evaluate import episode_metrics, policy_spec, run_episodes
    from physics.config.base import from_mapping
    from physics.config.scenario import ScenarioConfig

    sc = from_mapping(ScenarioConfig, spec["scenario"], key="scenario")
    h = run_episodes(policy_spec(spec["policy"]), sc, [spec["seed"]], spec["duration"],
                     fidelity=spec["fidelity"], settle=spec["settle"])
    m = {k: float(v[0]) for k, v in episode_metrics(h, spec["warmup"]).items()}
    m["power_std"] = 0.5 * (m["power_std_port"] + m["power_std_stbd"])
    terminated = bool(h["terminated"][0])
    return {"statistics": {n: m[n] for n in spec["statistics"]},
            "stop_reason": "terminated" if terminated else "completed"}


def execute_run(spec: dict[str, Any]) -> dict[str, Any]:
    """Run one campaign run (exceptions propagate); see the module docstring."""
    t0 = time.perf_counter()
    first = _PROCESS["runs"] == 0
    out = _simulate(spec) if spec["kind"] == "simulate" else _evaluate(spec)
    _PROCESS["runs"] += 1
    from shipsim import __version__

    out.update({"wall_s": time.perf_counter() - t0, "first_in_process": first,
                "worker": f"{socket.gethostname()}:{os.getpid()}", "version": __version__})
    return out


def guarded_run(spec: dict[str, Any]) -> dict[str, Any]:
    """:func:`execute_run`, with a failure returned as ``{"error": text}`` instead of raised.

    A run that fails (a config the plant refuses, a policy that cannot be loaded, a numerical
    failure) is recorded with its error and does not stop the campaign. Only ``Exception``
    is caught: an interrupt or a dying process is not a run's failure.
    """
    t0 = time.perf_counter()
    try:
        return execute_run(spec)
    except Exception as exc:  # noqa: BLE001 - recorded with its traceback's last frames
        tb = "".join(traceback.format_exception(exc, limit=-3))
        text = f"{type(exc).__name__}: {exc}\n{tb}"
        return {"error": text[:MAX_ERROR], "wall_s": time.perf_counter() - t0,
                "worker": f"{socket.gethostname()}:{os.getpid()}"}
