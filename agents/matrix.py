"""The weather matrix: every policy over a grid of operating points (``shipsim evaluate --matrix``).

A :class:`MatrixConfig` (shipped: ``configs/evaluation/weather_matrix.yaml``) names a base
scenario, the grid (significant wave height Hs, zero-upcrossing period Tz, wave heading, speed
setting), the policies (the first is the reference the changes are taken against, the PI
governor), the seeds and the episode. Each grid point is a *cell*: the base scenario with that
sea (long-crested JONSWAP, the base's spectral shape) and that speed setting. Cells whose sea
is steeper than the breaking limit (:func:`physics.config.sea.check_steepness`) are left out
and listed. Every policy runs every cell on the same reset seeds (:func:`agents.evaluate
.run_episodes`, one vector env of all seeds), with the metrics of :mod:`agents.evaluate`.

:func:`run_matrix` runs the cells in worker processes (``workers``, default one per core) and
writes each finished cell to ``<out>/cells/<cell>.json`` atomically, stamped with the
matrix's hash and holding each policy's results under a key of what the policy is
(:func:`policy_key`): a stopped matrix resumes where it stopped, redoing no finished cell, and
a policy added later runs alone (a cell file of another matrix is refused). When all cells
are done it writes

- ``matrix.csv``: the tidy table, one row per cell, policy and seed (every metric);
- ``matrix.nc``: the same as an :class:`xarray.Dataset` over (hs, tz, heading, speed, policy,
  seed);
- ``matrix.md``: per cell the mean brake-power-std change of each policy against the
  reference and the charge flags, then the summary (median change over the cells, cells worse
  than the reference, cells better than each other policy) and the left-out cells;
- ``matrix_<policy>.png``: heat maps of the median change against the reference, one panel per
  heading and speed, Hs x Tz inside; cells where the policy did not sustain the charge marked.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agents.evaluate import EPISODE_METRICS, PAIRED_METRICS
from physics.atomic import atomic_write_text, save_figure
from physics.config.base import param, to_mapping
from physics.config.scenario import FidelityConfig
from physics.limits import MAX_DURATION, SEED_LIMIT

__all__ = ["MatrixConfig", "Cell", "matrix_cells", "run_matrix", "load_matrix_config",
           "summary", "policy_key"]

_CELLS = "cells"


@dataclass(frozen=True)
class MatrixConfig:
    """A weather matrix (see the module docstring)."""

    base_scenario: str = param("scenarios/head_hs6.5.yaml",
                               doc="scenario whose ship, plant and spectral shape every cell "
                                   "uses")
    hs: tuple[float, ...] = param((2.5, 4.0, 5.5, 7.0), unit="m", gt=0.0, le=20.0,
                                  doc="significant wave heights")
    tz: tuple[float, ...] = param((8.0, 10.0, 12.5), unit="s", gt=0.0, le=40.0,
                                  doc="zero-upcrossing periods")
    headings_deg: tuple[float, ...] = param((180.0, 135.0, 90.0), unit="deg", ge=0.0, le=180.0,
                                            doc="wave headings (180: head seas)")
    speeds_kn: tuple[float, ...] = param((16.0, 20.0, 24.0), unit="kn", gt=0.0, le=30.0,
                                         doc="speed settings (calm-water speed of the governor "
                                             "setpoint)")
    cells: tuple[tuple[float, float, float, float], ...] | None = param(
        None, unit="m, s, deg, kn",
        doc="explicit cells [hs, tz, heading_deg, speed_kn] instead of the whole grid (each "
            "value must be one of the grid's, which the heat maps lay out)")
    policies: tuple[str, ...] = param(
        ("pi", "peak_shaving", "ppo_pto_pti_head_hs6.5"),
        doc="policies (pi, peak_shaving, a policy folder or shipped name); the first is the "
            "reference of the changes")
    n_seeds: int = param(3, unit="-", ge=1, le=1000, doc="seeds per cell")
    first_seed: int = param(50_000, unit="-", ge=0, lt=SEED_LIMIT,
                            doc="first reset seed (seed i: first_seed + i); disjoint from the "
                                "training (0-1000), evaluation-during-training (900000...) and "
                                "shipsim evaluate (10000...) seeds")
    duration: float = param(1800.0, unit="s", gt=0.0, le=MAX_DURATION, doc="episode length")
    warmup: float = param(60.0, unit="s", ge=0.0, le=MAX_DURATION,
                          doc="time left out of the statistics")
    fidelity: FidelityConfig | None = param(None, doc="plant fidelity (null: the env default)")
    settle: float | None = param(None, unit="s", ge=0.0, le=3600.0,
                                 doc="calm-water settling (null: the env default)")

    def _validate(self) -> None:
        if not self.warmup < self.duration:
            raise ValueError(f"warmup = {self.warmup} s must be shorter than duration = "
                             f"{self.duration} s")
        if self.first_seed + self.n_seeds > SEED_LIMIT:
            raise ValueError(f"first_seed + n_seeds = {self.first_seed + self.n_seeds}; "
                             "allowed: <= 2**32")
        if len(set(self.policies)) != len(self.policies) or not self.policies:
            raise ValueError(f"policies = {list(self.policies)}: give each policy once")
        grid = (("hs", self.hs), ("tz", self.tz), ("headings_deg", self.headings_deg),
                ("speeds_kn", self.speeds_kn))
        for name, values in grid:
            if not values or len(set(values)) != len(values):
                raise ValueError(f"{name} = {list(values)}: give at least one value, each once")
        for cell in self.cells or ():
            for (name, values), v in zip(grid, cell, strict=True):
                if v not in values:
                    raise ValueError(f"cells: {list(cell)} has {name} {v:g}, not one of "
                                     f"{name} = {list(values)}")

    @property
    def seeds(self) -> list[int]:
        """The reset seeds of every cell."""
        return [self.first_seed + i for i in range(self.n_seeds)]

    def digest(self) -> str:
        """Hash of what changes every policy's result in a cell (stamped on the cell files).

        The policies are not part of it: each policy's results are kept under its own key
        (:func:`policy_key`), so a policy can be added to a finished matrix.
        """
        data = to_mapping(self)
        data.pop("policies")
        data = json.dumps(data, sort_keys=True, default=str)
        return hashlib.sha256(data.encode()).hexdigest()[:16]


def load_matrix_config(path: str | Path) -> MatrixConfig:
    """Load a matrix YAML (path, or relative to the configs folder)."""
    from physics.config.loader import load

    return load(MatrixConfig, path)


@dataclass(frozen=True)
class Cell:
    """One operating point of the matrix."""

    hs: float
    tz: float
    heading_deg: float
    speed_kn: float

    @property
    def name(self) -> str:
        """File-name id, e.g. ``hs4_tz10_h135_v20``."""
        return (f"hs{self.hs:g}_tz{self.tz:g}_h{self.heading_deg:g}_v{self.speed_kn:g}"
                .replace(".", "p"))

    def scenario(self, base):
        """The base :class:`~physics.config.ScenarioConfig` at this sea and speed setting."""
        sea = dataclasses.replace(base.sea_state, hs=self.hs, tz=self.tz, tp=None,
                                  heading_deg=self.heading_deg, spreading=None)
        return dataclasses.replace(base, name=self.name, sea_state=sea, speed_kn=self.speed_kn)


def matrix_cells(cfg: MatrixConfig) -> tuple[list[Cell], list[tuple[Cell, str]]]:
    """(cells to run, [(left-out cell, why)]): every grid point, those beyond breaking left out."""
    import warnings

    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig
    from physics.config.sea import check_steepness
    from physics.waves.spectrum import period_ratios

    sea = load(ScenarioConfig, cfg.base_scenario).sea_state
    tp_over_tz = period_ratios(sea.gamma, sea.sigma_a, sea.sigma_b)["tp_over_tz"]
    cells, left_out = [], []
    grid = [Cell(hs, tz, heading, speed) for speed in cfg.speeds_kn
            for heading in cfg.headings_deg for tz in cfg.tz for hs in cfg.hs]
    if cfg.cells is not None:
        grid = [Cell(*c) for c in cfg.cells]
    for cell in grid:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                check_steepness(cell.hs, cell.tz * tp_over_tz, cell.name)
        except ValueError as exc:
            left_out.append((cell, str(exc)))
            continue
        cells.append(cell)
    return cells, left_out


def policy_key(token: str) -> str:
    """What identifies a policy's results in a cell file: its token and a hash of what it is.

    ``pi``; ``peak_shaving`` with its parameters; a trained policy with the SHA-256 of its
    manifest (the checksums of its files): a retrained policy of the same name is run again;
    a residual policy also with its base's parameters, defaults included.
    """
    from agents.evaluate import peak_shaving_parameters
    from agents.policy import resolve_policy_path
    from agents.policy_format import MANIFEST, META_FILE
    from physics.config.loader import read_yaml

    if token == "pi":
        return "pi"
    if token in ("peak_shaving", "peak-shaving"):
        params = json.dumps(dataclasses.asdict(peak_shaving_parameters()), sort_keys=True)
        return "peak_shaving:" + hashlib.sha256(params.encode()).hexdigest()[:16]
    if token in ("mpc", "mpc_preview", "hindsight"):
        from physics.config.loader import resolve_config_path

        folder = resolve_config_path("baselines/mpc.yaml").parent
        h = hashlib.sha256()
        for name in ("mpc.yaml", "mpc_predictor.npz", "mpc_preview_predictor.npz"):
            h.update((folder / name).read_bytes())
        if token == "hindsight":
            from agents import bounds

            h.update(repr((bounds.HINDSIGHT_ITERATIONS, bounds.HINDSIGHT_TRUST,
                           bounds.HINDSIGHT_BACKTRACK, bounds.HINDSIGHT_TAPS,
                           [policy_key(t) for t in bounds.HINDSIGHT_WARM_STARTS])).encode())
        return f"{token}:{h.hexdigest()[:16]}"
    folder = resolve_policy_path(token)
    h = hashlib.sha256((folder / MANIFEST).read_bytes())
    meta = read_yaml(folder / META_FILE)
    if isinstance(meta, dict) and isinstance(meta.get("residual"), dict):
        # a residual runs its base with the parameters its folder holds and the defaults of
        # the ones it does not (the SOC window): a change of those defaults changes its results
        from agents.residual import base_parameters

        base = base_parameters(meta["residual"].get("params") or {})
        h.update(json.dumps(base, sort_keys=True).encode())
    return f"{folder.name}:{h.hexdigest()[:16]}"


def _run_cell(cfg_data: dict[str, Any], cell: Cell,
              work: list[tuple[str, str, str]]) -> dict[str, Any]:
    """The policies ``work`` [(token, key, label)] on one cell (in a worker process)."""
    from agents.evaluate import episode_metrics, policy_spec, run_episodes
    from physics.config.base import from_mapping
    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig

    cfg = from_mapping(MatrixConfig, cfg_data)
    base = load(ScenarioConfig, cfg.base_scenario)
    scenario = cell.scenario(base)
    fid = None if cfg.fidelity is None else to_mapping(cfg.fidelity)
    out = {}
    for token, key, label in work:
        h = run_episodes(policy_spec(token), scenario, cfg.seeds, cfg.duration, fidelity=fid,
                         settle=cfg.settle)
        m = episode_metrics(h, cfg.warmup)
        out[key] = {"label": label, "metrics": {k: [float(x) for x in v] for k, v in m.items()}}
    return out


def _cell_file(out: Path, cell: Cell) -> Path:
    return out / _CELLS / f"{cell.name}.json"


def _read_cell(path: Path, digest: str) -> dict[str, Any] | None:
    """A cell's record (its policies' results), or None if absent or unreadable."""
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if data.get("matrix") != digest:
        raise ValueError(f"{path} belongs to another matrix (hash {data.get('matrix')!r}, this "
                         f"one {digest}); use another --out or remove {path.parent}")
    return data


def _execute(todo, data, workers: int, store, on_cell) -> None:
    """Run the cells' missing policies, in this process or in ``workers`` processes."""
    if workers == 1:
        for cell, work in todo:
            if on_cell is not None:
                on_cell(cell, [w[0] for w in work])
            store(cell, _run_cell(data, cell, work))
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        futures = {}
        for cell, work in todo:
            if on_cell is not None:
                on_cell(cell, [w[0] for w in work])
            futures[pool.submit(_run_cell, data, cell, work)] = cell
        for f in as_completed(futures):
            store(futures[f], f.result())


def run_matrix(cfg: MatrixConfig, out: str | Path, *, workers: int | None = None,
               progress: bool = True,
               on_cell: Callable[[Cell, list[str]], None] | None = None) -> dict[str, Any]:
    """Run (or resume) the matrix into ``out``; returns :func:`summary`'s result.

    A cell file keeps each policy's results under :func:`policy_key`: a resumed run, or one
    with a policy added, runs only the (cell, policy) pairs not in the files (or held there
    without every metric of :data:`agents.evaluate.EPISODE_METRICS`). ``workers``:
    processes (default: the cores, at most the cells with work left; 1 runs in this process).
    ``on_cell(cell, tokens)`` is called before a cell's missing policies are run (tests count
    them).
    """
    from agents.evaluate import policy_spec, unique_labels

    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {out}: a file, not a folder")
    (out / _CELLS).mkdir(parents=True, exist_ok=True)
    digest = cfg.digest()
    cells, left_out = matrix_cells(cfg)
    labels = unique_labels([policy_spec(p) for p in cfg.policies])
    keys = [policy_key(p) for p in cfg.policies]
    records = {}
    for c in cells:
        r = _read_cell(_cell_file(out, c), digest)
        records[c.name] = r if r is not None else {"matrix": digest,
                                                   "cell": dataclasses.asdict(c),
                                                   "policies": {}}
    todo = []
    for c in cells:
        have = records[c.name]["policies"]
        # a result missing a metric (a file written before it was recorded) is run again
        work = [(t, k, lab) for t, k, lab in zip(cfg.policies, keys, labels, strict=True)
                if k not in have or not set(EPISODE_METRICS) <= set(have[k]["metrics"])]
        if work:
            todo.append((c, work))
    data = to_mapping(cfg)
    workers = max(1, min(workers or os.cpu_count() or 1, len(todo) or 1))
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=len(cells), initial=len(cells) - len(todo), desc="matrix",
                   unit="cell")

    def store(cell: Cell, result: dict[str, Any]) -> None:
        rec = records[cell.name]
        rec["policies"].update(result)
        atomic_write_text(_cell_file(out, cell), json.dumps(rec) + "\n")
        if bar is not None:
            bar.update(1)

    _execute(todo, data, workers, store, on_cell)
    if bar is not None:
        bar.close()
    table = [{"cell": records[c.name]["cell"], "labels": labels,
              "metrics": {lab: records[c.name]["policies"][k]["metrics"]
                          for k, lab in zip(keys, labels, strict=True)}} for c in cells]
    result = summary(cfg, table, left_out)
    write_outputs(result, out)
    return result


def summary(cfg: MatrixConfig, records: list[dict[str, Any]],
            left_out: list[tuple[Cell, str]]) -> dict[str, Any]:
    """The tidy rows and the per-cell and overall statistics of the finished cells."""
    labels = records[0]["labels"]
    ref = labels[0]
    rows, per_cell = [], []
    for rec in records:
        cell = Cell(**rec["cell"])
        m = rec["metrics"]
        base = 0.5 * (np.array(m[ref]["power_std_port"]) + np.array(m[ref]["power_std_stbd"]))
        entry = {"cell": cell, "change": {}, "sustained": {}, "early": {}}
        for lab in labels:
            std = 0.5 * (np.array(m[lab]["power_std_port"]) + np.array(m[lab]["power_std_stbd"]))
            change = 100.0 * (std / base - 1.0)
            entry["change"][lab] = float(np.mean(change))
            entry["sustained"][lab] = bool(np.all(np.array(m[lab]["charge_sustained"]) == 1.0))
            entry["early"][lab] = [
                (seed, int(code)) for seed, e, code in
                zip(cfg.seeds, m[lab]["ended_early"], m[lab]["end_status"], strict=True) if e]
            for i, seed in enumerate(cfg.seeds):
                row = {"cell": cell.name, "hs": cell.hs, "tz": cell.tz,
                       "heading_deg": cell.heading_deg, "speed_kn": cell.speed_kn,
                       "policy": lab, "seed": seed, "power_std_change": float(change[i])}
                row.update({k: v[i] for k, v in m[lab].items() if k not in PAIRED_METRICS})
                row["fuel_equivalent_change"] = (m[lab]["fuel_equivalent"][i]
                                                 - m[ref]["fuel_equivalent"][i])
                rows.append(row)
        per_cell.append(entry)
    overall = {}
    bound = "hindsight" if "hindsight" in labels else None
    for lab in labels[1:]:
        ch = np.array([e["change"][lab] for e in per_cell])
        share = (float(np.median([100.0 * e["change"][lab] / e["change"][bound]
                                  for e in per_cell])) if bound is not None else None)
        overall[lab] = {
            "median_hindsight_share": share,
            "median_change": float(np.median(ch)),
            "cells_worse_than_reference": int(np.sum(ch > 0.0)),
            "cells_not_sustained": int(sum(not e["sustained"][lab] for e in per_cell)),
            "cells_ended_early": int(sum(bool(e["early"][lab]) for e in per_cell)),
            "better_than": {other: int(sum(e["change"][lab] < e["change"][other]
                                           for e in per_cell))
                            for other in labels[1:] if other != lab},
        }
    return {"config": cfg, "labels": labels, "rows": rows, "per_cell": per_cell,
            "overall": overall, "left_out": left_out, "n_cells": len(per_cell)}


def write_outputs(result: dict[str, Any], out: str | Path) -> list[Path]:
    """``matrix.csv``, ``matrix.nc``, ``matrix.md`` and the heat maps (module docstring)."""
    import csv
    import io

    out = Path(out)
    rows = result["rows"]
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    paths = [atomic_write_text(out / "matrix.csv", buf.getvalue())]
    paths.append(_write_netcdf(result, out / "matrix.nc"))
    paths.append(atomic_write_text(out / "matrix.md", markdown(result)))
    paths += heat_maps(result, out)
    return paths


def _write_netcdf(result: dict[str, Any], path: Path) -> Path:
    import pandas as pd

    from physics.atomic import atomic_path

    df = pd.DataFrame(result["rows"]).drop(columns=["cell"])
    ds = df.set_index(["hs", "tz", "heading_deg", "speed_kn", "policy", "seed"]).to_xarray()
    ds.attrs["reference"] = result["labels"][0]
    ds.attrs["left_out"] = json.dumps([c.name for c, _ in result["left_out"]])
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    return path


def markdown(result: dict[str, Any]) -> str:
    """The per-cell table, the summary and the left-out cells (see the module docstring)."""
    cfg, labels = result["config"], result["labels"]
    ref = labels[0]
    others = labels[1:]
    lines = [f"# Weather matrix: {result['n_cells']} cells x {cfg.n_seeds} seeds, "
             f"{cfg.duration:g} s (statistics after {cfg.warmup:g} s)", "",
             f"Brake-power standard deviation, mean over seeds of the paired change against "
             f"{ref} [%]; * charge not sustained on some seed (end SOC beyond +-0.05 of the "
             "start, a SOC limit touched, or an early end); + an episode ended early (listed "
             "under the summary).", "",
             "| Hs [m] | Tz [s] | heading [deg] | speed [kn] | " + " | ".join(others) + " |",
             "|---|---|---|---|" + "---|" * len(others)]
    for e in result["per_cell"]:
        c = e["cell"]
        cells = [f"{e['change'][lab]:+.1f}{'' if e['sustained'][lab] else ' *'}"
                 f"{' +' if e['early'][lab] else ''}" for lab in others]
        lines.append(f"| {c.hs:g} | {c.tz:g} | {c.heading_deg:g} | {c.speed_kn:g} | "
                     + " | ".join(cells) + " |")
    lines += ["", "## Summary", "", "| policy | median change [%] | median share of the "
              f"hindsight reduction [%] | cells worse than {ref} | cells charge not sustained "
              "(of which an episode ended early) | cells better than |",
              "|---|---|---|---|---|---|"]
    n = result["n_cells"]
    for lab, o in result["overall"].items():
        better = ", ".join(f"{k}: {v}/{n}" for k, v in o["better_than"].items()) or "-"
        share = o.get("median_hindsight_share")
        share = "-" if share is None else f"{share:.0f}"
        lines.append(f"| {lab} | {o['median_change']:+.1f} | {share} | "
                     f"{o['cells_worse_than_reference']}/{n} | {o['cells_not_sustained']}/{n} "
                     f"({o['cells_ended_early']}) | {better} |")
    from physics.plant.layout import STATUS_NAMES

    ends = [f"- {e['cell'].name}, {lab}, seed {seed}: "
            + (STATUS_NAMES[code] if 0 < code < len(STATUS_NAMES) else "ended by the env")
            for e in result["per_cell"] for lab in labels for seed, code in e["early"][lab]]
    lines += ["", "## Episodes that ended early", ""] + (ends or ["- none"])
    lines += ["", "## Left out", ""]
    lines += [f"- {c.name}: {why}" for c, why in result["left_out"]] or ["- none"]
    return "\n".join(lines) + "\n"


HEAT_MAP_RANGE = 100.0
"""The heat maps' colour scale runs from -100 % to +100 % (larger changes saturate; every cell
is labelled with its value)."""


def heat_maps(result: dict[str, Any], out: Path) -> list[Path]:
    """``matrix_<policy>.png`` per policy but the reference (see the module docstring)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cfg = result["config"]
    by_cell = {(e["cell"].hs, e["cell"].tz, e["cell"].heading_deg, e["cell"].speed_kn): e
               for e in result["per_cell"]}
    paths = []
    vmax = HEAT_MAP_RANGE
    for lab in result["labels"][1:]:
        nr, nc = len(cfg.headings_deg), len(cfg.speeds_kn)
        fig, axes = plt.subplots(nr, nc, figsize=(3.2 * nc + 1.2, 2.6 * nr + 0.8),
                                 squeeze=False, constrained_layout=True)
        image = None
        for i, heading in enumerate(cfg.headings_deg):
            for j, speed in enumerate(cfg.speeds_kn):
                ax = axes[i, j]
                grid = np.full((len(cfg.hs), len(cfg.tz)), np.nan)
                for a, hs in enumerate(cfg.hs):
                    for b, tz in enumerate(cfg.tz):
                        e = by_cell.get((hs, tz, heading, speed))
                        if e is None:
                            ax.text(b, a, "left\nout", ha="center", va="center", fontsize=7)
                            continue
                        grid[a, b] = e["change"][lab]
                        mark = "" if e["sustained"][lab] else "*"
                        dark = abs(grid[a, b]) > 0.6 * vmax
                        ax.text(b, a, f"{grid[a, b]:+.0f}{mark}", ha="center", va="center",
                                fontsize=8, color="white" if dark else "black")
                image = ax.imshow(grid, origin="lower", cmap="RdBu_r", vmin=-vmax, vmax=vmax,
                                  aspect="auto")
                ax.set_xticks(range(len(cfg.tz)), [f"{t:g}" for t in cfg.tz])
                ax.set_yticks(range(len(cfg.hs)), [f"{h:g}" for h in cfg.hs])
                ax.set_title(f"heading {heading:g} deg, {speed:g} kn", fontsize=9)
                if i == nr - 1:
                    ax.set_xlabel("Tz [s]")
                if j == 0:
                    ax.set_ylabel("Hs [m]")
        fig.colorbar(image, ax=axes, shrink=0.8, extend="both",
                     label=f"brake-power std change vs {result['labels'][0]} [%]")
        fig.suptitle(f"{lab} against {result['labels'][0]}\n(* charge not sustained)",
                     fontsize=10)
        p = out / f"matrix_{re.sub(r'[^A-Za-z0-9._-]', '_', lab)}.png"
        save_figure(fig, p, dpi=110)
        plt.close(fig)
        paths.append(p)
    return paths
