"""Policy comparison: metrics against a direct single-env run, intervals, tables, figures."""

from __future__ import annotations

import csv
import math
import re

import numpy as np
import pytest
from scipy import stats

from agents.evaluate import (
    METRICS,
    comparison_figures,
    evaluate_policies,
    markdown_table,
    summarise,
    write_tables,
)
from physics.constants import KNOT, RPM
from ship_env import ShipPropulsionEnv
from shipsim.cli import main

FID = {"mesh_scale": 0.3, "n_components": 10, "engine_model": "mean_value"}


@pytest.fixture(scope="module")
def result():
    return evaluate_policies(["pi", "peak_shaving"], ["head_hs6.5"], [3, 4, 5], duration=30.0,
                             warmup=5.0, fidelity=FID, settle=10.0, progress=False)


def test_interval_is_the_student_t_interval():
    x = np.array([1.0, 2.0, 4.0, 3.5, 2.5])
    mean, lo, hi = summarise(x)
    ref = stats.t.interval(0.95, len(x) - 1, loc=x.mean(), scale=stats.sem(x))
    assert mean == pytest.approx(x.mean(), rel=1e-15)
    assert (lo, hi) == pytest.approx(ref, rel=1e-12)
    m1, lo1, hi1 = summarise(np.array([2.0]))
    assert m1 == 2.0 and math.isnan(lo1) and math.isnan(hi1)


def test_pi_metrics_equal_a_direct_single_env_run(result):
    """The vector-env evaluation of the PI baseline against a plain loop over one env."""
    m = result["per_seed"][("head_hs6.5", "PI governor")]
    for i, seed in enumerate(result["seeds"]):
        env = ShipPropulsionEnv(fidelity=FID, settle=10.0)
        env.reset(seed=seed)
        p, rpm, fuel, t = [], [], 0.0, []
        for _ in range(60):
            _, _, _, _, info = env.step(np.zeros(2))
            t.append(info["time"])
            p.append(info["brake_power_port"])
            rpm.append(info["engine_speed_port"] / RPM)
            if info["time"] > 5.0 - 1e-9:
                fuel += info["fuel_kg"]
        k0 = int(np.searchsorted(t, 5.0 - 1e-9))
        assert m["power_std_port"][i] == pytest.approx(np.std(p[k0:]) / 1e6, rel=1e-12)
        assert m["rpm_std_port"][i] == pytest.approx(np.std(rpm[k0:]), rel=1e-12)
        assert m["fuel"][i] == pytest.approx(fuel, rel=1e-12)
        assert m["soc_range"][i] == 0.0        # no machine torque, the battery rests
    assert np.all(m["power_std_change"] == 0.0)


def test_tables_and_figures(result, tmp_path):
    paths = write_tables(result, tmp_path)
    with open(paths[0]) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2 * len(METRICS)
    r = next(r for r in rows if r["policy"] == "peak shaving" and r["metric"] == "fuel")
    mean, lo, hi = summarise(result["per_seed"][("head_hs6.5", "peak shaving")]["fuel"])
    assert float(r["mean"]) == pytest.approx(mean, rel=1e-12)
    assert float(r["ci_low"]) == pytest.approx(lo, rel=1e-12)
    with open(paths[1]) as f:
        assert len(list(csv.DictReader(f))) == 2 * 3
    md = paths[2].read_text()
    assert md == markdown_table(result, "head_hs6.5") + "\n"
    for name in METRICS:
        assert f"| {name} |" in md
    figs = comparison_figures(result, tmp_path)
    assert len(figs) == 2 and all(p.stat().st_size > 10_000 for p in figs)


def test_peak_shaving_smooths_on_these_seeds(result):
    change = result["per_seed"][("head_hs6.5", "peak shaving")]["power_std_change"]
    assert np.all(change < 0.0)


def test_cli_evaluate_rejects_bad_input(capsys):
    assert main(["evaluate", "--seeds", "0"]) == 2
    assert "--seeds" in capsys.readouterr().err
    assert main(["evaluate", "--policies", "no_such_policy", "--seeds", "1"]) == 2
    assert "no_such_policy" in capsys.readouterr().err


def test_cli_names_are_checked_before_the_durations(capsys):
    """A misspelt policy or scenario is reported as such, with the valid names, even when the
    duration would also be refused (the warm-up check used to come first)."""
    assert main(["evaluate", "--policies", "PI", "--seeds", "1", "--duration", "10"]) == 2
    err = capsys.readouterr().err
    assert "policy 'PI'" in err and "baselines: pi, peak_shaving" in err
    assert main(["evaluate", "--policies", "pi", "--scenarios", "head_hs65", "--seeds", "1",
                 "--duration", "10"]) == 2
    err = capsys.readouterr().err
    assert "scenario 'head_hs65'" in err and "head_hs6.5, head_hs3.25, parametric_roll" in err


def test_trained_policy_keeps_its_env_settings(tmp_path):
    """A trained policy is evaluated with every setting of its training env (what its actions
    mean, what it sees, its reward) except the ones the evaluation sets alike for every policy;
    e.g. machine_action, which an earlier version dropped (an "available" policy then ran with
    "rated" actions)."""
    import dataclasses
    import shutil

    import yaml

    from agents.evaluate import EVALUATION_ENV_FIELDS, policy_spec
    from agents.policy import resolve_policy_path
    from agents.policy_format import write_manifest
    from ship_env.config import EnvConfig

    src = resolve_policy_path("ppo_pto_pti_head_hs6.5")
    dst = tmp_path / "pol"
    shutil.copytree(src, dst)
    meta = yaml.safe_load((dst / "policy.yaml").read_text())
    meta["env"].update(machine_action="available", available_speed_margin=0.03)
    (dst / "policy.yaml").write_text(yaml.safe_dump(meta, sort_keys=False))
    write_manifest(dst)
    spec = policy_spec(str(dst))
    names = {f.name for f in dataclasses.fields(EnvConfig)}
    assert set(spec.env) == names - set(EVALUATION_ENV_FIELDS)
    assert spec.env["machine_action"] == "available"
    assert spec.env["available_speed_margin"] == 0.03


def test_an_ended_episode_is_not_recorded_after_its_end():
    """A ship whose episode ends early (here: full PTI drains the SOC below 0.59 after 18 s)
    is reset by the vector env; the evaluation keeps only its own episode: the histories are
    NaN after its end and its metrics equal a single-env run stopped at the termination. An
    earlier version went on recording the new episode (its time axis restarting at 0)."""
    from agents.evaluate import PolicySpec, episode_metrics, run_episodes

    class MotorFirstShip:
        def predict(self, obs, **kw):
            a = np.zeros((obs.shape[0], 2), np.float32)
            a[0] = 1.0
            return a, None

    env = {"action_mode": "pto_pti", "terminate_on_soc": True, "soc_limits": (0.59, 0.9)}
    spec = PolicySpec("motor", lambda v: MotorFirstShip(), env)
    h = run_episodes(spec, "scenarios/head_hs6.5.yaml", [3, 4], 30.0, fidelity=FID,
                     settle=10.0)
    assert h["terminated"].tolist() == [True, False]
    n_alive = h["alive"].sum(axis=0)
    assert 10 < n_alive[0] < 60 and n_alive[1] == 60
    for key in ("time", "power", "speed", "soc", "ship_speed", "roll"):
        assert np.all(np.isnan(h[key][n_alive[0]:, 0])), key
        assert np.all(np.isfinite(h[key][:n_alive[0], 0])), key
        assert np.all(np.isfinite(h[key][:, 1])), key
    assert np.all(np.diff(h["time"][:n_alive[0], 0]) > 0.0)
    m = episode_metrics(h, 5.0)
    # the env ended it (its SOC limit), not the plant: status 0
    assert m["ended_early"].tolist() == [1.0, 0.0] and m["end_status"].tolist() == [0.0, 0.0]
    single = ShipPropulsionEnv(fidelity=FID, settle=10.0, **env)
    single.reset(seed=3)
    t, p, soc, speed, fuel = [], [], [], [], 0.0
    while True:
        _, _, term, _, info = single.step(np.ones(2))
        t.append(info["time"])
        p.append(info["brake_power_port"])
        soc.append(info["soc"])
        speed.append(info["ship_speed"])
        if info["time"] > 5.0 - 1e-9:
            fuel += info["fuel_kg"]
        if term:
            break
    assert len(t) == n_alive[0]
    k0 = int(np.searchsorted(t, 5.0 - 1e-9))
    assert m["power_std_port"][0] == pytest.approx(np.std(p[k0:]) / 1e6, rel=1e-12)
    assert m["soc_min"][0] == pytest.approx(min(soc[k0:]), rel=1e-12)
    assert m["mean_speed"][0] == pytest.approx(np.mean(speed[k0:]) / KNOT, rel=1e-12)
    assert m["fuel"][0] == pytest.approx(fuel, rel=1e-12)
    assert all(np.all(np.isfinite(v)) for v in m.values())
    # a warm-up beyond the ended episode: its statistics are NaN, its violations remain
    m = episode_metrics(h, 25.0)
    assert np.isnan(m["power_std_port"][0]) and np.isfinite(m["power_std_port"][1])
    assert m["violations"][0] > 0


def test_policies_of_the_same_name_are_told_apart_by_folder(tmp_path):
    """A run's best/ and final/ share the name of their policy.yaml; they are labelled with
    the folder (an earlier version refused them as "repeated labels"). The same policy twice
    is still refused."""
    import shutil

    from agents.evaluate import policy_spec, unique_labels
    from agents.policy import resolve_policy_path

    src = resolve_policy_path("ppo_pto_pti_head_hs6.5")
    for run in ("run_a", "run_b"):
        for folder in ("best", "final"):
            shutil.copytree(src, tmp_path / run / folder)
    name = policy_spec(str(tmp_path / "run_a" / "best")).label
    specs = [policy_spec(t) for t in ("pi", str(tmp_path / "run_a" / "best"),
                                      str(tmp_path / "run_a" / "final"))]
    assert unique_labels(specs) == ["PI governor", f"{name} (best)", f"{name} (final)"]
    specs = [policy_spec(str(tmp_path / r / "best")) for r in ("run_a", "run_b")]
    assert unique_labels(specs) == [f"{name} (run_a/best)", f"{name} (run_b/best)"]
    with pytest.raises(ValueError, match="given twice"):
        unique_labels([policy_spec("pi"), policy_spec("pi")])
    with pytest.raises(ValueError, match="given twice"):
        unique_labels([policy_spec(str(tmp_path / "run_a" / "best"))] * 2)
    r = evaluate_policies([str(tmp_path / "run_a" / f) for f in ("best", "final")],
                          ["head_hs6.5"], [1], duration=2.0, warmup=0.0, fidelity=FID,
                          settle=10.0, progress=False, keep_histories=False)
    assert r["labels"] == [f"{name} (best)", f"{name} (final)"]
    assert {p for _, p in r["per_seed"]} == set(r["labels"])


@pytest.mark.parametrize("argv, match", [
    (["--first-seed", "-1"], "--first-seed -1"),
    (["--first-seed", str(2**32 - 1), "--seeds", "2"], "first-seed \\+ seeds <= 2\\*\\*32"),
    (["--duration", "inf"], "--duration = inf s"),
    (["--duration", "nan"], "--duration = nan s"),
    (["--duration", "-5"], "--duration = -5 s"),
])
def test_cli_evaluate_rejects_bad_seeds_and_durations(argv, match, capsys):
    assert main(["evaluate", "--policies", "pi", "--seeds", "1", *argv]) == 2
    err = capsys.readouterr().err
    assert re.search(match, err), err


def test_evaluation_rejects_bad_seeds_and_durations():
    with pytest.raises(ValueError, match=r"seed = -1; allowed: an integer in \[0, 2\*\*32\)"):
        evaluate_policies(["pi"], ["head_hs6.5"], [-1], duration=10.0, warmup=0.0,
                          progress=False)
    with pytest.raises(ValueError, match="seed = 4294967296"):
        evaluate_policies(["pi"], ["head_hs6.5"], [2**32], duration=10.0, warmup=0.0,
                          progress=False)
    with pytest.raises(ValueError, match=r"duration = inf s; allowed: 0 < duration <= 1e\+06 s"):
        evaluate_policies(["pi"], ["head_hs6.5"], [1], duration=math.inf, warmup=0.0,
                          progress=False)
    with pytest.raises(ValueError, match="warmup = 20.0 s"):
        evaluate_policies(["pi"], ["head_hs6.5"], [1], duration=10.0, warmup=20.0,
                          progress=False)


def test_cli_evaluate_with_a_scenario_path_writes_its_figures(tmp_path, capsys):
    """A scenario given as a YAML path: the figures are named by its stem (the path once
    landed in the file name and the write failed after the whole run); an --out that is a
    file is refused before the run."""
    from physics.config.loader import config_root

    path = str(config_root() / "scenarios" / "head_hs6.5.yaml")
    out = tmp_path / "ev"
    assert main(["evaluate", "--policies", "pi", "--scenarios", path, "--seeds", "1",
                 "--duration", "4", "--warmup", "0", "--out", str(out)]) == 0
    assert (out / "evaluation_head_hs6.5_time.png").is_file()
    assert (out / "evaluation_head_hs6.5_distribution.png").is_file()
    f = tmp_path / "a_file"
    f.write_text("x")
    assert main(["evaluate", "--policies", "pi", "--seeds", "1", "--duration", "4",
                 "--warmup", "0", "--out", str(f)]) == 2
    assert "a file, not a folder" in capsys.readouterr().err


def test_charge_flags_on_synthetic_histories():
    """End SOC within +-0.05 of the start and no limit touched: sustained; a drift beyond the
    tolerance, a limit touched (0.005 from it) or an early end: not."""
    from agents.evaluate import _charge

    n_steps = 5
    soc = np.array([[0.60, 0.60, 0.60, 0.60],
                    [0.62, 0.64, 0.70, 0.61],
                    [0.64, 0.66, 0.897, 0.62],
                    [0.64, 0.66, 0.70, 0.62],
                    [0.649, 0.651, 0.60, 0.62]])
    h = {"soc": soc, "alive": np.ones((n_steps, 4), bool), "soc_start": np.full(4, 0.60),
         "soc_limits": np.array([0.2, 0.9]), "terminated": np.array([False, False, False, True])}
    m = _charge(h, h["alive"], np.full(4, n_steps))
    np.testing.assert_allclose(m["soc_change"], [0.049, 0.051, 0.0, 0.02])
    assert m["soc_limit_touched"].tolist() == [0.0, 0.0, 1.0, 0.0]
    assert m["charge_sustained"].tolist() == [1.0, 0.0, 0.0, 0.0]


class _ConstantTorque:
    """Every machine at a constant action (-1: full generating, charging the battery)."""

    def __init__(self, space, value):
        self.shape, self.value = space.shape, value

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return np.full((obs.shape[0], *self.shape), self.value, np.float32), state


def test_a_charging_policy_is_flagged_and_credited_at_equal_energy():
    """Constant full PTO fills the battery: flagged as not charge-sustaining, with more fuel
    burnt than the PI baseline but the stored energy credited in fuel_equivalent (the paired
    change is fuel_equivalent's, and fuel_equivalent = fuel + the battery's fuel equivalent)."""
    from agents.evaluate import PolicySpec, charge_sustained, episode_metrics, run_episodes

    spec = PolicySpec("charge", lambda v: _ConstantTorque(v.single_action_space, -1.0),
                      {"action_mode": "pto_pti", "machine_action": "rated"})
    h = run_episodes(spec, "scenarios/head_hs6.5.yaml", [3], 600.0, fidelity=FID, settle=10.0)
    m = episode_metrics(h, 0.0)
    assert m["soc_change"][0] > 0.05 and m["charge_sustained"][0] == 0.0
    assert m["fuel_equivalent"][0] < m["fuel"][0]          # stored energy credited
    stored = float(np.sum(h["fuel_eq"] - h["fuel"]))
    assert m["fuel_equivalent"][0] - m["fuel"][0] == pytest.approx(stored, rel=1e-9)
    r = evaluate_policies(["pi"], ["head_hs6.5"], [3], duration=60.0, warmup=0.0, fidelity=FID,
                          settle=10.0, progress=False, keep_histories=False)
    assert charge_sustained(r, "head_hs6.5", "PI governor")
    assert r["per_seed"][("head_hs6.5", "PI governor")]["fuel_equivalent_change"][0] == 0.0


def test_a_domain_randomised_policy_is_evaluated_in_the_evaluation_sea():
    """A policy trained with domain randomisation runs in the scenario's sea and initial SOC,
    like every other policy (an earlier version kept the policy's ``domain``: it met seas and
    SOCs drawn from its training ranges)."""
    from agents.evaluate import policy_spec

    spec = policy_spec("ppo_pto_pti_voyage")
    assert "domain" not in spec.env
    r = evaluate_policies(["pi", "ppo_pto_pti_voyage"], ["head_hs6.5"], [3, 4], duration=4.0,
                          warmup=0.0, fidelity=FID, settle=10.0, progress=False,
                          keep_histories=False)
    for lab in r["labels"]:
        np.testing.assert_array_equal(r["per_seed"][("head_hs6.5", lab)]["soc_start"], 0.6)


def test_interval_text_says_when_the_seeds_are_too_few():
    from agents.evaluate import _interval_text, summarise

    mean, lo, hi = summarise(np.array([0.0, 3.0]))           # t interval of 2 seeds
    row = {"mean": mean, "ci_low": lo, "ci_high": hi, "n_seeds": 2}
    assert lo < 0.0
    text = _interval_text("violations", row)
    assert text == "1.500 (n = 2: too few seeds for a 95 % interval)"
    # a change may be negative: its interval is shown as it is
    assert _interval_text("power_std_change", row).startswith("1.500 [")
    one = dict(zip(("mean", "ci_low", "ci_high"), summarise(np.array([2.0])), strict=True))
    assert _interval_text("fuel", {**one, "n_seeds": 1}) == "2.000 (n = 1: no interval)"


def test_box_plot_labels_are_wrapped():
    from agents.evaluate import tick_label

    assert tick_label("ppo_pto_pti_head_hs6.5*") == "ppo_pto_pti_\nhead_hs6.5*"
    assert tick_label("PI governor") == "PI governor"
    assert tick_label("ppo_pto_pti_voyage (run_a/best)") == "ppo_pto_pti_\nvoyage\n(run_a/best)"
    assert all(len(line) <= 14 for line in tick_label("ppo_setpoint_head_hs6.5").split("\n"))
