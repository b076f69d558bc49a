"""The shipped campaigns' figures and summaries, drawn from a campaign's results store.

- ``speed_loss_polar``: mean speed loss over the seeds [kn] against the wave heading, one
  curve per Hs, on a polar diagram with head seas at the top (mirrored to both sides: the
  hull is symmetric), plus ``speed_loss_polar.md``.
- ``operability``: per heading a panel of Hs x Tz cells, each coloured by how many of the
  campaign's ``criteria`` the seed-mean statistic exceeds and labelled with them, plus
  ``operability.md`` (every cell's statistics against the limits).
- ``weather_matrix``: an ``evaluate`` campaign over Hs x Tz x heading x speed setting x
  policy, summarised by :mod:`agents.matrix` (``matrix.csv``, ``matrix.nc``, ``matrix.md``
  and its heat maps of the change against the first policy).

Each reads only the finished runs (``status`` 1); a cell with no finished run is left blank.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np

from physics.atomic import atomic_write_text, save_figure

__all__ = ["draw", "speed_loss_polar", "operability", "weather_matrix"]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _done_mean(ds, name: str):
    """Seed mean of ``name`` over the finished runs (NaN where none finished)."""
    v = ds[name].where(ds["status"] == 1)
    return v.mean("seed", skipna=True)


def _require(ds, dims: tuple[str, ...], figure: str, extra_ok: tuple[str, ...] = ()) -> None:
    missing = [d for d in dims if d not in ds.dims]
    others = [d for d in ds.dims if d not in (*dims, *extra_ok, "seed", "time", "side")
              and ds.sizes[d] > 1]
    if missing or others:
        raise ValueError(f"the {figure} figure needs the axes {', '.join(dims)} (missing: "
                         f"{', '.join(missing) or '-'}; axes it cannot lay out: "
                         f"{', '.join(others) or '-'})")


def _squeeze_others(ds, keep: tuple[str, ...]):
    """``ds`` with its single-valued dimensions other than ``keep`` (and seed) taken out."""
    drop = {d: 0 for d in ds.dims
            if d not in (*keep, "seed", "time", "side") and ds.sizes[d] == 1}
    return ds.isel(drop) if drop else ds


def speed_loss_polar(ds, out: Path) -> list[Path]:
    """The speed-loss polar diagram (module docstring)."""
    _require(ds, ("hs", "heading_deg"), "speed_loss_polar")
    ds = _squeeze_others(ds, ("hs", "heading_deg"))
    loss = _done_mean(ds, "speed_loss")
    plt = _plt()
    fig = plt.figure(figsize=(6.4, 6.0))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("S")           # following seas (0 deg) at the bottom
    headings = np.asarray(ds["heading_deg"].values, float)
    order = np.argsort(headings)
    lines = ["# Speed loss in waves [kn] (mean over the seeds)", "",
             "| Hs [m] | " + " | ".join(f"{h:g} deg" for h in headings[order]) + " |",
             "|---|" + "---|" * len(headings)]
    for hs in ds["hs"].values:
        v = np.asarray(loss.sel(hs=hs).values, float)[order]
        h = headings[order]
        theta = np.deg2rad(np.concatenate([h, 360.0 - h[::-1]]))
        r = np.concatenate([v, v[::-1]])
        ax.plot(theta, r, marker="o", ms=3, label=f"Hs {hs:g} m")
        lines.append(f"| {hs:g} | " + " | ".join(f"{x:.2f}" for x in v) + " |")
    ax.set_thetagrids(range(0, 360, 30), [f"{(a if a <= 180 else 360 - a):d}"
                                          for a in range(0, 360, 30)])
    ax.set_title("speed loss [kn] against wave heading [deg]\n(180: head seas, top)",
                 fontsize=10)
    ax.legend(loc="lower left", bbox_to_anchor=(0.9, 0.9), fontsize=8)
    fig.tight_layout()
    paths = [save_figure(fig, out / "speed_loss_polar.png", dpi=120)]
    plt.close(fig)
    paths.append(atomic_write_text(out / "speed_loss_polar.md", "\n".join(lines) + "\n"))
    return paths


def _criteria(ds) -> list[tuple[str, float, str]]:
    import json

    return [tuple(c) for c in json.loads(ds.attrs.get("criteria", "[]"))]


def operability(ds, out: Path) -> list[Path]:
    """The operability diagram (module docstring)."""
    _require(ds, ("hs", "tz", "heading_deg"), "operability")
    ds = _squeeze_others(ds, ("hs", "tz", "heading_deg"))
    crit = _criteria(ds)
    if not crit:
        raise ValueError("the operability figure needs the campaign's criteria")
    means = {name: _done_mean(ds, name) for name, _, _ in crit}
    plt = _plt()
    headings = list(ds["heading_deg"].values)
    hs, tz = list(ds["hs"].values), list(ds["tz"].values)
    fig, axes = plt.subplots(1, len(headings), figsize=(3.3 * len(headings) + 1.0, 3.4),
                             squeeze=False, constrained_layout=True)
    short = {name: chr(ord("A") + i) for i, (name, _, _) in enumerate(crit)}
    lines = ["# Operability: seed-mean statistics against the criteria", "",
             "Criteria (a cell is operable when every statistic is at most its limit):", ""]
    lines += [f"- {short[n]}: {n} <= {lim:g} ({doc})" for n, lim, doc in crit]
    lines += ["", "| heading [deg] | Hs [m] | Tz [s] | " + " | ".join(n for n, _, _ in crit)
              + " | operable |", "|---|---|---|" + "---|" * (len(crit) + 1)]
    cmap = plt.get_cmap("RdYlGn_r", len(crit) + 1)
    image = None
    for j, heading in enumerate(headings):
        ax = axes[0, j]
        grid = np.full((len(hs), len(tz)), np.nan)
        for a, b in itertools.product(range(len(hs)), range(len(tz))):
            sel = {"heading_deg": heading, "hs": hs[a], "tz": tz[b]}
            vals = {n: float(means[n].sel(sel).values) for n, _, _ in crit}
            if all(np.isnan(v) for v in vals.values()):
                ax.text(b, a, "-", ha="center", va="center", fontsize=7)
                continue
            failed = [n for n, lim, _ in crit if not vals[n] <= lim]
            grid[a, b] = len(failed)
            ax.text(b, a, "".join(short[n] for n in failed) or "ok", ha="center",
                    va="center", fontsize=8)
            lines.append(f"| {heading:g} | {hs[a]:g} | {tz[b]:g} | "
                         + " | ".join(f"{vals[n]:.3g}{' !' if n in failed else ''}"
                                      for n, _, _ in crit)
                         + f" | {'yes' if not failed else 'no'} |")
        image = ax.imshow(grid, origin="lower", cmap=cmap, vmin=-0.5, vmax=len(crit) + 0.5,
                          aspect="auto")
        ax.set_xticks(range(len(tz)), [f"{t:g}" for t in tz])
        ax.set_yticks(range(len(hs)), [f"{h:g}" for h in hs])
        ax.set_xlabel("Tz [s]")
        if j == 0:
            ax.set_ylabel("Hs [m]")
        ax.set_title(f"heading {heading:g} deg", fontsize=9)
    cb = fig.colorbar(image, ax=axes, shrink=0.9, ticks=range(len(crit) + 1))
    cb.set_label("criteria exceeded")
    legend = "; ".join(f"{short[n]}: {n} <= {lim:g}" for n, lim, _ in crit)
    fig.suptitle(f"operability ({legend})", fontsize=8)
    paths = [save_figure(fig, out / "operability.png", dpi=120)]
    plt.close(fig)
    paths.append(atomic_write_text(out / "operability.md", "\n".join(lines) + "\n"))
    return paths


def weather_matrix(ds, out: Path, camp) -> list[Path]:
    """The weather-matrix tables and heat maps of :mod:`agents.matrix` (module docstring)."""
    from agents.evaluate import policy_spec, unique_labels
    from agents.matrix import Cell, MatrixConfig, summary, write_outputs

    dims = ("hs", "tz", "heading_deg", "speed_kn", "policy")
    _require(ds, dims, "weather_matrix")
    s = camp.settings
    tokens = [str(p) for p in ds["policy"].values]
    cfg = MatrixConfig(base_scenario=s.base_scenario,
                       hs=tuple(float(v) for v in ds["hs"].values),
                       tz=tuple(float(v) for v in ds["tz"].values),
                       headings_deg=tuple(float(v) for v in ds["heading_deg"].values),
                       speeds_kn=tuple(float(v) for v in ds["speed_kn"].values),
                       policies=tuple(tokens), n_seeds=len(s.seed_values),
                       first_seed=s.seed_values[0], duration=s.duration, warmup=s.warmup,
                       fidelity=s.fidelity, settle=s.settle)
    labels = unique_labels([policy_spec(t) for t in tokens])
    metrics = [str(v) for v in ds.data_vars if ds[v].dims == ds["status"].dims
               and ds[v].dtype.kind == "f" and v not in ("wall_s", "power_std")]
    records, left_out = [], []
    for combo in itertools.product(*(ds[d].values for d in dims[:-1])):
        sel = dict(zip(dims[:-1], combo, strict=True))
        cell = Cell(*(float(v) for v in combo))
        st = ds["status"].sel(sel).values            # (policy, seed)
        if np.all(st == 3):
            left_out.append((cell, str(ds["error"].sel(sel).values.flat[0])))
            continue
        if not np.all(st == 1):
            continue                                  # not finished: not summarised
        m = {lab: {k: [float(x) for x in ds[k].sel({**sel, "policy": tok}).values]
                   for k in metrics} for lab, tok in zip(labels, tokens, strict=True)}
        records.append({"cell": {"hs": cell.hs, "tz": cell.tz,
                                 "heading_deg": cell.heading_deg, "speed_kn": cell.speed_kn},
                        "labels": labels, "metrics": m})
    if not records:
        raise ValueError("no cell of the weather matrix has finished")
    return write_outputs(summary(cfg, records, left_out), out)


def draw(camp, out: str | Path) -> list[Path]:
    """The campaign's figure (its ``figure`` setting) from the store in ``out``."""
    from shipsim.campaign.store import open_results

    out = Path(out)
    fig = camp.settings.figure
    if fig == "none":
        return []
    ds = open_results(out)
    if fig == "speed_loss_polar":
        return speed_loss_polar(ds, out)
    if fig == "operability":
        return operability(ds, out)
    return weather_matrix(ds, out, camp)
