"""The peak-shaving search: feasible, no worse than its start, and what the evaluation uses."""

from __future__ import annotations

import math

from agents.baselines.tuning import PeakShavingConfig, TuningPoint, tune
from agents.evaluate import peak_shaving_parameters

FID = {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"}


def test_search_keeps_the_best_feasible_candidate():
    start = PeakShavingConfig()
    r = tune(start, points=[TuningPoint("scenarios/head_hs6.5.yaml")], seeds=[0], duration=40.0,
             warmup=5.0, sweeps=1, fidelity=FID, candidates={"share": (0.5, 1.0)}, log=None)
    scores = {tuple(sorted(c.items())): (s, ok) for c, s, ok in r["evaluated"]}
    assert len(scores) == 2                       # the start (share 0.5) and share 1.0
    feasible = [s for s, ok in scores.values() if ok]
    assert math.isfinite(r["score"]) and r["score"] == min(feasible)
    assert r["score"] <= r["start_score"] + 1e-12


def test_the_evaluation_runs_the_tuned_parameters():
    p = peak_shaving_parameters()
    assert isinstance(p, PeakShavingConfig) and p != PeakShavingConfig()   # tuned, not defaults
