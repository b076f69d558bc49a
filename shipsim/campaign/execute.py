"""Running a campaign: the runs not yet in the store, on Ray or serially, written as they finish.

``backend="ray"`` (the default of ``shipsim campaign``) submits one Ray task per run
(:func:`shipsim.campaign.runs.guarded_run`, one CPU each) to a local Ray instance started for
the campaign (``workers`` CPUs, default the machine's) or, with ``address`` (or the
``RAY_ADDRESS`` environment variable), to a running cluster. Ray keeps its worker processes
between tasks, so each worker compiles (or loads) the numba kernels once. At most
``4 x`` the cluster's CPUs tasks are in flight, so a stopped driver loses little work. A task
whose worker process or node dies is retried by Ray (``MAX_RETRIES`` times) on another one;
a run that raises is recorded as failed with its error, and the campaign goes on.

``backend="serial"`` runs the same function in this process, one run after another: the
reference the Ray results are compared with (bit-identical), and the way to run a campaign
without Ray installed.

Only the driver writes the store (:class:`shipsim.campaign.store.ResultsStore`), as each run
returns. Every worker must run the same shipsim version as the driver (checked on each result).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["run_campaign", "MAX_RETRIES", "WORKER_ENV"]

MAX_RETRIES = 3
"""Times Ray re-runs a task whose worker process or node died."""
WORKER_ENV = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
              "MKL_NUM_THREADS": "1"}
"""Environment of the Ray workers: one thread each (one task per CPU)."""
IN_FLIGHT_PER_CPU = 4


def _histories(camp) -> dict[str, tuple[str, str, bool]]:
    from physics.plant.signals import dataset_variables

    wanted = camp.settings.record.time_histories
    return {sig.name: (sig.record_unit, sig.description, len(cols) > 1)
            for sig, cols in dataset_variables() if sig.name in wanted}


def _serial(todo, record, stop) -> None:
    from shipsim.campaign.runs import guarded_run

    for run, spec in todo:
        if stop():
            return
        record(run, guarded_run(spec))


def _ray_error(exc: BaseException) -> dict[str, Any]:
    return {"error": f"{type(exc).__name__}: {exc}"[:2000], "worker": ""}


def _ray(todo, record, stop, address: str | None, workers: int | None) -> dict[str, float]:
    """Run ``todo`` as Ray tasks; returns the Ray start-up time [s]."""
    try:
        import ray
    except ImportError:
        raise RuntimeError("the Ray backend needs Ray: pip install -e \".[cluster]\" (or use "
                           "--backend serial)") from None
    from shipsim.campaign.runs import guarded_run

    t0 = time.perf_counter()
    started = not ray.is_initialized()
    if started:
        # "local": a new local instance even where a cluster runs on this machine
        address = address or os.environ.get("RAY_ADDRESS") or "local"
        kw: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                              "logging_level": "ERROR",
                              "runtime_env": {"env_vars": dict(WORKER_ENV)}}
        if address == "local":
            kw["num_cpus"] = workers or os.cpu_count() or 1
        ray.init(address=address, **kw)
    startup = time.perf_counter() - t0
    try:
        cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))
        task = ray.remote(num_cpus=1, max_retries=MAX_RETRIES)(guarded_run)
        queue = list(todo)
        queue.reverse()
        pending: dict[Any, Any] = {}
        while queue or pending:
            while queue and len(pending) < IN_FLIGHT_PER_CPU * cpus and not stop():
                run, spec = queue.pop()
                pending[task.remote(spec)] = run
            if not pending:
                break
            done, _ = ray.wait(list(pending), num_returns=1, timeout=1.0)
            for ref in done:
                run = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except ray.exceptions.RayError as exc:
                    result = _ray_error(exc)
                record(run, result)
    finally:
        if started:
            ray.shutdown()
    return {"ray_startup_s": startup}


def _mark_left_out(camp, store, runs, base):
    """Mark the pending runs the campaign leaves out; returns the status array."""
    from shipsim.campaign.store import PENDING

    status = store.status()
    for r in runs:
        if int(status[r.index]) == PENDING:
            why = camp.left_out(r, base)
            if why is not None:
                store.leave_out(r, why)
    return store.status()


def run_campaign(camp, out: str | Path, *, backend: str = "ray", address: str | None = None,
                 workers: int | None = None, progress: bool = True,
                 retry_failed: bool = False,
                 stop: Callable[[], bool] | None = None) -> dict[str, Any]:
    """Run (or resume) the campaign ``camp`` into ``out``; returns a summary.

    Parameters
    ----------
    camp : Campaign
        The campaign (:func:`shipsim.campaign.load_campaign`).
    out : str or Path
        Its folder (the store ``results.zarr`` and the log ``runs.jsonl``; created).
    backend : {"ray", "serial"}
        Where the runs execute (module docstring).
    address : str, optional
        Ray cluster address (``ray``; default ``RAY_ADDRESS``, else a local instance).
    workers : int, optional
        CPUs of the local Ray instance (default: the machine's).
    progress : bool
        Show a progress bar (runs done, failures, ETA).
    retry_failed : bool
        Run the runs that failed before again (default: they count as finished).
    stop : callable, optional
        Called between runs; True stops the campaign cleanly (its finished runs are kept).

    Returns
    -------
    dict
        ``runs``, ``done``, ``failed``, ``left_out``, ``ran`` (this call), ``skipped``
        (already in the store), ``wall_s``, ``failures`` [(run id, first line of the error)], plus
        ``ray_startup_s`` for the Ray backend.
    """
    from shipsim import __version__
    from shipsim.campaign.store import DONE, FAILED, LEFT_OUT, ResultsStore

    if backend not in ("ray", "serial"):
        raise ValueError(f"backend = {backend!r}; allowed: 'ray', 'serial'")
    if workers is not None and not 1 <= workers <= 4096:
        raise ValueError(f"workers = {workers!r}; allowed: 1 <= workers <= 4096")
    t0 = time.perf_counter()
    store = ResultsStore(out, camp, histories=_histories(camp))
    runs = camp.runs()
    base = camp.base()
    status = _mark_left_out(camp, store, runs, base)
    finished = {DONE, FAILED, LEFT_OUT} if not retry_failed else {DONE, LEFT_OUT}
    todo_runs = [r for r in runs if int(status[r.index]) not in finished]
    todo = [(r, camp.spec(r, base)) for r in todo_runs]
    stop = stop or (lambda: False)
    counts = {"done": int((status == DONE).sum()),
              "failed": 0 if retry_failed else int((status == FAILED).sum())}
    failures: list[tuple[str, str]] = []
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=len(runs), initial=len(runs) - len(todo), desc=camp.settings.name,
                   unit="run", dynamic_ncols=True)
        bar.set_postfix(failed=counts["failed"])

    def record(run, result: dict[str, Any]) -> None:
        if "error" not in result and result.get("version") != __version__:
            result = {"error": f"worker {result.get('worker')} runs shipsim "
                               f"{result.get('version')}, the driver {__version__}",
                      "worker": result.get("worker", "")}
        s = store.record(run, result)
        if s == DONE:
            counts["done"] += 1
        else:
            counts["failed"] += 1
            failures.append((run.id, result["error"].splitlines()[0]))
        if bar is not None:
            bar.update(1)
            bar.set_postfix(failed=counts["failed"])

    extra: dict[str, float] = {}
    try:
        if todo:
            if backend == "serial":
                _serial(todo, record, stop)
            else:
                extra = _ray(todo, record, stop, address, workers)
    finally:
        if bar is not None:
            bar.close()
    status = store.status()
    return {"runs": len(runs), "done": int((status == DONE).sum()),
            "failed": int((status == FAILED).sum()),
            "left_out": int((status == LEFT_OUT).sum()), "ran": len(todo),
            "skipped": len(runs) - len(todo), "wall_s": time.perf_counter() - t0,
            "failures": failures, **extra}
