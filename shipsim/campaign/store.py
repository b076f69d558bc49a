"""The campaign's results store: one Zarr group, one dimension per axis plus ``seed``.

``<out>/results.zarr`` (Zarr format 2, read with :func:`open_results` or
``xarray.open_zarr(path, consolidated=False)``) holds

- one coordinate per axis (its values) and ``seed``;
- one variable per recorded statistic over (axes..., seed), with its ``units``;
- per stored time history ``history_<variable>`` over (axes..., seed, ``time``[, ``side``]);
- ``status`` (0 not run, 1 done, 2 failed, 3 left out), ``error`` (a failed run's error text,
  a left-out run's reason),
  ``stop_reason``, ``wall_s`` (the run's wall time in its worker [s]) and ``worker``
  (host:pid that ran it);
- attributes: the format, the campaign's digest (:meth:`Campaign.digest`), name and kind and
  the campaign file as JSON.

Every run's values live in chunks of their own (chunk size 1 along each run dimension), and a
Zarr local store writes each chunk file atomically, so the driver writing a finished run
changes nothing else, a reader opening the store at any moment sees every finished run whole,
and a run's ``status`` (written last) says that its values are complete. A stopped campaign
resumes from ``status``; a store of another campaign (another digest) is refused.
``<out>/runs.jsonl`` is the log of runs as they were recorded (one JSON line each: id,
status, worker, wall time).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["FORMAT", "STORE", "LOG", "PENDING", "DONE", "FAILED", "LEFT_OUT", "ResultsStore",
           "open_results", "read_log"]

FORMAT = "shipsim-campaign/1"
STORE = "results.zarr"
LOG = "runs.jsonl"
PENDING, DONE, FAILED, LEFT_OUT = 0, 1, 2, 3
HISTORY_PREFIX = "history_"


def _coordinate(values: tuple) -> np.ndarray:
    """An axis' values as an array of one dtype (int, float or str); mixed kinds refused."""
    if all(isinstance(v, str) for v in values):
        return np.array(values, dtype=object)
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.int64)
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.float64)
    raise ValueError(f"axis values {list(values)}: all numbers or all strings")


class ResultsStore:
    """The store of one campaign in ``out`` (created on first use)."""

    def __init__(self, out: str | Path, campaign, *, histories: dict[str, tuple] | None = None):
        import zarr

        from shipsim.campaign.statistics import statistic_units

        self.out = Path(out)
        self.path = self.out / STORE
        self.campaign = campaign
        self.digest = campaign.digest()
        self.units = statistic_units(campaign)
        self.histories = histories or {}
        if self.out.exists() and not self.out.is_dir():
            raise ValueError(f"--out {self.out}: a file, not a folder")
        if self.path.exists():
            group = zarr.open_group(str(self.path), mode="r+", zarr_format=2)
            have = group.attrs.get("digest")
            if group.attrs.get("format") != FORMAT or have != self.digest:
                raise ValueError(
                    f"{self.path} holds another campaign (format {group.attrs.get('format')!r}"
                    f", hash {have!r}; this one {self.digest}): use another --out or remove "
                    f"{self.path}")
            self.group = group
        else:
            self.out.mkdir(parents=True, exist_ok=True)
            self.group = self._create()
        # the arrays opened once (each lookup reads their metadata from the store)
        self._arrays = {name: arr for name, arr in self.group.arrays()}

    # -- creation -------------------------------------------------------------------------

    def _array(self, group, name, dims, shape, dtype, fill, chunks=None, attrs=None):
        arr = group.create_array(name, shape=shape, chunks=chunks or shape, dtype=dtype,
                                 fill_value=fill)
        arr.attrs.update({"_ARRAY_DIMENSIONS": list(dims), **(attrs or {})})
        return arr

    def _create(self):
        import zarr

        from shipsim.campaign.runs import history_times

        camp = self.campaign
        tmp = self.path.with_name(self.path.name + ".creating")
        if tmp.exists():
            import shutil

            shutil.rmtree(tmp)
        g = zarr.open_group(str(tmp), mode="w", zarr_format=2)
        for axis in camp.axes:
            values = _coordinate(axis.values)
            dtype = str if values.dtype == object else values.dtype
            arr = self._array(g, axis.name, (axis.name,), values.shape, dtype, None,
                              attrs={"config_key": axis.key})
            arr[:] = values
        seeds = np.array(camp.settings.seed_values, dtype=np.int64)
        self._array(g, "seed", ("seed",), seeds.shape, np.int64, None)[:] = seeds
        dims, shape = camp.dims, camp.shape
        one = (1,) * len(shape)
        for name, (unit, doc) in self.units.items():
            self._array(g, name, dims, shape, np.float64, math.nan, one,
                        {"units": unit, "long_name": doc})
        self._array(g, "status", dims, shape, np.int8, PENDING, one,
                    {"flag_values": [PENDING, DONE, FAILED, LEFT_OUT],
                     "flag_meanings": "not_run done failed left_out"})
        for name, doc in (("error", "error of a failed run"),
                          ("stop_reason", "why the run stopped"),
                          ("worker", "host:pid of the process that ran it")):
            self._array(g, name, dims, shape, str, "", one, {"long_name": doc})
        self._array(g, "wall_s", dims, shape, np.float64, math.nan, one,
                    {"units": "s", "long_name": "wall time of the run in its worker"})
        if self.histories:
            t = history_times(camp.settings.duration, camp.settings.record.history_interval)
            self._array(g, "time", ("time",), t.shape, np.float64, None,
                        attrs={"units": "s"})[:] = t
            if any(len(s) > 1 for s in self.histories.values()):
                from physics.plant.signals import SIDES

                self._array(g, "side", ("side",), (2,), str, None)[:] = np.array(
                    SIDES, dtype=object)
            for name, (unit, doc, has_side) in self.histories.items():
                hd = dims + (("time", "side") if has_side else ("time",))
                hs = shape + ((t.shape[0], 2) if has_side else (t.shape[0],))
                self._array(g, HISTORY_PREFIX + name, hd, hs, np.float64, math.nan,
                            one + hs[len(shape):], {"units": unit, "long_name": doc})
        g.attrs.update({"format": FORMAT, "digest": self.digest, "name": camp.settings.name,
                        "kind": camp.settings.kind,
                        "campaign_file": camp.file or "",
                        "criteria": json.dumps([[c.statistic, c.limit, c.description]
                                                for c in camp.criteria])})
        tmp.rename(self.path)
        return zarr.open_group(str(self.path), mode="r+", zarr_format=2)

    # -- reading and writing -------------------------------------------------------------

    def status(self) -> np.ndarray:
        """The status of every run (axes..., seed)."""
        return np.asarray(self._arrays["status"][...])

    def leave_out(self, run, reason: str) -> None:
        """Mark ``run`` left out (never run) with its reason."""
        idx = tuple(run.index)
        self._arrays["error"][idx] = reason
        self._arrays["status"][idx] = LEFT_OUT

    def record(self, run, result: dict[str, Any]) -> int:
        """Write a finished run's result (status last); returns its status."""
        idx = tuple(run.index)
        g = self._arrays
        failed = "error" in result
        if not failed:
            for name in self.units:
                g[name][idx] = float(result["statistics"][name])
            for name, values in result.get("histories", {}).items():
                if name in self.histories:
                    g[HISTORY_PREFIX + name][idx] = np.asarray(values, float)
            g["stop_reason"][idx] = str(result.get("stop_reason", ""))
        g["error"][idx] = str(result.get("error", ""))
        g["worker"][idx] = str(result.get("worker", ""))
        g["wall_s"][idx] = float(result.get("wall_s", math.nan))
        status = FAILED if failed else DONE
        g["status"][idx] = status
        line = {"id": run.id, "status": "failed" if failed else "done",
                "worker": result.get("worker", ""), "wall_s": result.get("wall_s"),
                "first_in_process": result.get("first_in_process")}
        with open(self.out / LOG, "a") as f:
            f.write(json.dumps(line) + "\n")
            f.flush()
        return status


def open_results(out: str | Path):
    """The store of the campaign in ``out`` (or the ``.zarr`` itself) as an xarray Dataset.

    Loaded into memory; readable while the campaign runs (unfinished runs: ``status`` 0 and
    NaN values).
    """
    import xarray as xr

    path = Path(out)
    if path.suffix != ".zarr":
        path = path / STORE
    if not path.exists():
        raise FileNotFoundError(f"no campaign store at {path}")
    ds = xr.open_zarr(str(path), consolidated=False, mask_and_scale=True).load()
    if "status" in ds:
        ds["status"] = ds["status"].fillna(PENDING).astype(np.int8)
    for name in ("error", "stop_reason", "worker"):
        if name in ds:
            ds[name] = ds[name].fillna("").astype(str)
    if ds.attrs.get("format") != FORMAT:
        raise ValueError(f"{path}: not a campaign store (format {ds.attrs.get('format')!r})")
    return ds


def read_log(out: str | Path) -> list[dict[str, Any]]:
    """The recorded runs of ``<out>/runs.jsonl`` (a line cut short by a crash is skipped)."""
    path = Path(out) / LOG
    if not path.exists():
        return []
    lines = []
    for text in path.read_text().splitlines():
        try:
            lines.append(json.loads(text))
        except ValueError:
            continue
    return lines
