"""The weather matrix: cells, left-out seas, outputs, and resuming without redoing cells."""

from __future__ import annotations

import csv
import dataclasses
import json

import pytest

from agents.matrix import MatrixConfig, matrix_cells, run_matrix
from physics.config import ConfigError
from physics.config.base import from_mapping

FID = {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value", "motion_dt": 0.5,
       "propulsion_substeps": 5}


def _cfg(**changes):
    data = dict(hs=[2.5, 12.0], tz=[4.0, 10.0], headings_deg=[180.0], speeds_kn=[20.0],
                policies=["pi", "peak_shaving"], n_seeds=2, duration=20.0, warmup=5.0,
                fidelity=FID, settle=10.0)
    data.update(changes)
    return from_mapping(MatrixConfig, data)


def test_shipped_matrix_and_its_cells():
    from agents.matrix import load_matrix_config

    cfg = load_matrix_config("evaluation/weather_matrix.yaml")
    cells, left_out = matrix_cells(cfg)
    assert len(cells) + len(left_out) == 4 * 3 * 3 * 3
    assert cfg.first_seed >= 50_000            # disjoint from training and evaluate seeds
    cells, left_out = matrix_cells(_cfg())
    # Hs 12 m at Tz 4 s (Tp 5.2 s) is beyond breaking (Hs/Lp 0.29): left out, and listed
    assert [c.name for c, _ in left_out] == ["hs12_tz4_h180_v20"]
    assert "breaking" in left_out[0][1] and len(cells) == 3


def test_screening_matrix_is_off_the_held_out_seeds_and_grid():
    """The screening a policy is chosen by shares neither seeds nor operating points with the
    held-out weather matrix (seeds 50000 on), nor seeds with evaluate's (10000 on, 20)."""
    from agents.matrix import load_matrix_config

    scr = load_matrix_config("evaluation/screening.yaml")
    held = load_matrix_config("evaluation/weather_matrix.yaml")
    s_seeds, h_seeds = set(scr.seeds), set(held.seeds)
    assert not s_seeds & h_seeds and not s_seeds & set(range(10_000, 10_020))
    s_cells = {c.name for c in matrix_cells(scr)[0]}
    assert len(s_cells) == 16 and not s_cells & {c.name for c in matrix_cells(held)[0]}


def test_bad_matrix_configs_name_the_key():
    with pytest.raises(ConfigError, match="policies"):
        _cfg(policies=["pi", "pi"])
    with pytest.raises(ConfigError, match="warmup"):
        _cfg(warmup=30.0)
    with pytest.raises(ConfigError, match="hs"):
        _cfg(hs=[])


def test_matrix_runs_writes_and_resumes_without_redoing_cells(tmp_path):
    cfg = _cfg()
    out = tmp_path / "m"
    r = run_matrix(cfg, out, workers=2, progress=False)      # two processes
    assert r["n_cells"] == 3 and r["labels"] == ["PI governor", "peak shaving"]
    for f in ("matrix.csv", "matrix.nc", "matrix.md", "matrix_peak_shaving.png"):
        assert (out / f).is_file(), f
    with open(out / "matrix.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 * 2 * 2                              # cells x policies x seeds
    assert {float(r["power_std_change"]) for r in rows if r["policy"] == "PI governor"} == {0.0}
    md = (out / "matrix.md").read_text()
    assert "hs12_tz4_h180_v20" in md and "breaking" in md
    import xarray as xr

    with xr.open_dataset(out / "matrix.nc", engine="h5netcdf") as ds:
        assert ds["power_std_change"].dims == ("hs", "tz", "heading_deg", "speed_kn", "policy",
                                               "seed")
    # resume: a finished matrix runs no cell; a lost cell file is the only one run again
    ran = []

    def log(cell, tokens):
        ran.append((cell.name, tokens))

    run_matrix(cfg, out, workers=1, progress=False, on_cell=log)
    assert ran == []
    (out / "cells" / "hs2p5_tz10_h180_v20.json").unlink()
    run_matrix(cfg, out, workers=1, progress=False, on_cell=log)
    assert ran == [("hs2p5_tz10_h180_v20", ["pi", "peak_shaving"])]
    with open(out / "matrix.csv") as f:
        assert list(csv.DictReader(f)) == rows                 # same seeds, same numbers
    # a result held without a metric (a file written before it was recorded) is run again
    ran.clear()
    path = out / "cells" / "hs2p5_tz4_h180_v20.json"
    rec = json.loads(path.read_text())
    del rec["policies"]["pi"]["metrics"]["ended_early"]
    path.write_text(json.dumps(rec))
    run_matrix(cfg, out, workers=1, progress=False, on_cell=log)
    assert ran == [("hs2p5_tz4_h180_v20", ["pi"])]
    with open(out / "matrix.csv") as f:
        assert list(csv.DictReader(f)) == rows
    # a policy added later runs alone, in every cell; the others are kept
    ran.clear()
    r = run_matrix(_cfg(policies=["pi", "peak_shaving", "ppo_pto_pti_head_hs6.5"]), out,
                   workers=1, progress=False, on_cell=log)
    assert ran == [(c, ["ppo_pto_pti_head_hs6.5"]) for c in
                   ("hs2p5_tz4_h180_v20", "hs2p5_tz10_h180_v20", "hs12_tz10_h180_v20")]
    assert r["labels"][-1] == "ppo_pto_pti_head_hs6.5"
    # a cell file of another matrix is refused, not mixed in
    with pytest.raises(ValueError, match="belongs to another matrix"):
        run_matrix(_cfg(duration=25.0), out, workers=1, progress=False)


def test_full_fidelity_subset_is_the_full_fidelity():
    """The shipped proof runs at ship_env.FULL_FIDELITY, not at the training default."""
    from agents.matrix import load_matrix_config
    from ship_env.config import FULL_FIDELITY

    cfg = load_matrix_config("evaluation/full_fidelity_subset.yaml")
    assert cfg.fidelity == FULL_FIDELITY


def _metrics(std, sus, early, status, soc_change=0.0, touched=0.0):
    return {"power_std_port": list(std), "power_std_stbd": list(std),
            "charge_sustained": list(sus), "soc_change": [soc_change] * len(std),
            "soc_limit_touched": [touched] * len(std), "fuel_equivalent": [1.0] * len(std),
            "ended_early": list(early), "end_status": list(status)}


def test_early_ends_are_counted_and_listed_apart_from_the_charge():
    """An episode that ends early (a capsize) is not charge-sustaining, and the summary says
    which seed ended and why."""
    from agents.matrix import Cell, markdown, summary

    cfg = _cfg(hs=[2.5], tz=[10.0], policies=["pi", "peak_shaving", "ppo_pto_pti_voyage"])
    cell = Cell(2.5, 10.0, 180.0, 20.0)
    metrics = {"pi": _metrics([1.0, 1.0], [1.0, 0.0], [0.0, 1.0], [0.0, 1.0]),
               "peak shaving": _metrics([0.5, 0.6], [1.0, 1.0], [0.0, 0.0], [0.0, 0.0]),
               "ended": _metrics([0.5, 0.6], [0.0, 0.0], [1.0, 1.0], [0.0, 1.0])}
    rec = [{"cell": dataclasses.asdict(cell), "labels": list(metrics), "metrics": metrics}]
    res = summary(cfg, rec, [])
    e = res["per_cell"][0]
    assert e["early"] == {"pi": [(cfg.seeds[1], 1)], "peak shaving": [],
                          "ended": [(cfg.seeds[0], 0), (cfg.seeds[1], 1)]}
    assert res["overall"]["ended"]["cells_ended_early"] == 1
    assert res["overall"]["peak shaving"]["cells_ended_early"] == 0
    text = markdown(res)
    assert f"- {cell.name}, pi, seed {cfg.seeds[1]}: capsize" in text
    assert f"- {cell.name}, ended, seed {cfg.seeds[0]}: ended by the env" in text
    assert "-45.0 * +" in text and "| 1/1 (1) |" in text and "| 0/1 (0) |" in text
