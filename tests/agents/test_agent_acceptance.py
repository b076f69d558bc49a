"""Acceptance of the shipped PTO/PTI policies on held-out seas (slow): targets vs the baselines.

20 held-out seeds (10000-10019) of Hs 6.5 m, Tz 12.5 s head seas, the machines at their 1.8 MW
(15 % MCR) rating for every policy; the voyage policy at the environments' default fidelity,
the head-sea sprint policy at the fidelity it was trained and recorded at (the one its
``policy.yaml`` names: hull mesh x 0.5, 40 wave components, where parametric roll does not
develop; its figures at the current default are in the model card).

- ``ppo_pto_pti_voyage`` over a voyage hour (3,600 s, the evaluation's default): the charge
  sustained on every seed, the load smoother than with the PI and the tuned peak shaving
  (``shipsim evaluate --seeds 20`` writes the same table);
- ``ppo_pto_pti_head_hs6.5`` over 600 s (a sprint, kept as the record of what it was trained
  and first judged on: over an hour it fills the battery and is flagged, see the model card).

Propeller emergence drops the torque by more than a 15 % machine can supply: a static,
clairvoyant estimate for a machine of that rating is -41.2 % (test_static_clairvoyant_estimate).
"""

from __future__ import annotations

import numpy as np
import pytest

from agents.evaluate import evaluate_policies

pytestmark = pytest.mark.slow

POLICY = "ppo_pto_pti_head_hs6.5"
SEEDS = list(range(10_000, 10_020))


def _std(m):
    return 0.5 * (m["power_std_port"] + m["power_std_stbd"])


def _recorded_fidelity(name: str) -> dict:
    """The fidelity a shipped policy was trained at, from its policy.yaml."""
    from agents.policy import SHIPPED_DIR
    from agents.policy_format import read_policy

    return dict(read_policy(SHIPPED_DIR / name).meta["env"]["fidelity"])


@pytest.fixture(scope="module")
def hs65():
    res = evaluate_policies(["pi", "peak_shaving", POLICY], ["head_hs6.5"], SEEDS,
                            duration=600.0, warmup=60.0, progress=False, keep_histories=False,
                            fidelity=_recorded_fidelity(POLICY))
    ps = res["per_seed"]
    return {k[1]: v for k, v in ps.items()}


def test_shipped_policy_smooths_the_load_without_more_fuel(hs65, policy=POLICY):
    """Measured on the shipped policy: -42.2 % against the PI (ratio of the mean stds, 0.610 vs
    1.056 MW), lower on every seed (ratios 0.52-0.66). Fuel: the engines burn 708.6 against
    708.6 kg, a paired difference per seed of -0.05 +- 0.59 kg (95 %); with the energy the
    battery has gained (SOC up to 0.73 on average) valued at the fuel it saves through the PTI,
    670.6 kg. SOC 0.59-0.75 over the seeds (limits 0.2-0.9); no engine above 110 % MCR."""
    pi, ppo = hs65["PI governor"], hs65[policy]
    change = 100 * (_std(ppo).mean() / _std(pi).mean() - 1)
    print(f"\n{policy}: brake-power std change vs PI: {change:.1f} %")
    assert np.all(_std(ppo) < _std(pi))                    # on every held-out seed
    assert change < -40.0
    d = ppo["fuel"] - pi["fuel"]                           # paired: the same seas
    half = 2.093 * d.std(ddof=1) / np.sqrt(d.size)         # t(0.975, 19)
    print(f"fuel {ppo['fuel'].mean():.1f} vs {pi['fuel'].mean():.1f} kg: difference "
          f"{d.mean():+.2f} +- {half:.2f} kg; equivalent {ppo['fuel_equivalent'].mean():.1f} kg")
    assert d.mean() - half <= 0.0                          # not higher within the 95 % interval
    assert ppo["fuel_equivalent"].mean() <= pi["fuel"].mean()
    assert ppo["soc_min"].min() > 0.2 and ppo["soc_max"].max() < 0.9
    assert ppo["over_limit"].sum() == 0 and ppo["soc_out"].sum() == 0


def test_shipped_policy_beats_peak_shaving_by_15_percent(hs65, policy=POLICY):
    """Measured: -27.8 % (0.610 vs 0.845 MW)."""
    assert _std(hs65[policy]).mean() <= 0.85 * _std(hs65["peak shaving"]).mean()


@pytest.mark.xfail(strict=True, reason="not met by the shipped policy: -42.2 % (0.610 vs "
                   "1.056 MW) over the 600 s sprint")
def test_shipped_policy_halves_the_fluctuation(hs65, policy=POLICY):
    """The sprint policy's target, >= 50 % below the PI as the ratio of the mean stds over 600 s
    (a target of the filled-battery sprint, superseded by the voyage protocol). Strict xfail:
    the test fails when the target is met again, so that the marker goes."""
    pi, ppo = hs65["PI governor"], hs65[policy]
    assert _std(ppo).mean() <= 0.5 * _std(pi).mean()


def test_static_clairvoyant_estimate():
    """The -50 % target against the static estimate of :mod:`agents.bounds`: on the PI
    governor's own records of the 20 held-out seeds, a lag-free, clairvoyant 1.8 MW machine
    (1.3 MW of generator capacity left beside its hotel share to fill a dip, 2.3 MW of swing to
    shave a peak) leaves 61.8 % of the brake-power standard deviation (-38.2 %). It is not a
    strict bound (the machine also changes the shaft speed and the governor's response): the
    shipped policy leaves 57.8 % (-42.2 %). The PI's fluctuation is 1.056 MW: the engines
    follow the propeller load, whose dips at emergence are several MW."""
    from agents.bounds import clairvoyant_residual_std, machine_capacities
    from agents.evaluate import policy_spec, run_episodes
    from physics.config import load
    from physics.config.propulsion import PropulsionConfig

    prop = load(PropulsionConfig, "propulsion/ropax_twin_screw.yaml")
    pto, pti = machine_capacities(prop.machine, prop.hotel)
    h = run_episodes(policy_spec("pi"), "scenarios/head_hs6.5.yaml", SEEDS, 600.0,
                     fidelity=_recorded_fidelity(POLICY))
    p = h["power"][120:]                       # after 60 s, 0.5 s samples
    residual = clairvoyant_residual_std(p, pto, pti).mean()
    ratio = residual / p.std(axis=0).mean()
    print(f"\nclairvoyant-machine residual: {100 * ratio:.1f} % of the PI brake-power std")
    assert ratio > 0.5


def test_shipped_policy_has_no_limit_violation(hs65):
    """No interval of the 20 seeds with an engine above 110 % MCR, the SOC out of its limits,
    a plant failure or a machine torque curtailed by more than 1 % of its rating: with
    machine_action "tracking" an action in [-1, 1] follows the range the machines and the
    battery give at every plant evaluation (an earlier shipped policy, "available" with a 3 %
    speed margin, was curtailed in 6 of the 24,000 intervals). Peak shaving, which commands
    torques, is curtailed in 157 intervals per seed (a metric, not asserted here)."""
    m = hs65[POLICY]
    assert m["violations"].sum() == 0 and m["curtailed"].sum() == 0


@pytest.mark.parametrize("scenario", ["head_hs3.25", "parametric_roll"])
def test_shipped_policy_generalises(scenario):
    """Held-out Hs 3.25 m and the parametric-roll sea (10 seeds): not worse than the PI.
    Measured on 10 seeds: -68.8 % and -12.3 % (trained at the 24 kn head-sea point alone, a
    policy had been +167 % worse than the PI in the parametric-roll case)."""
    res = evaluate_policies(["pi", POLICY], [scenario], SEEDS[:10], duration=600.0,
                            warmup=60.0, progress=False, keep_histories=False,
                            fidelity=_recorded_fidelity(POLICY))
    pi, ppo = res["per_seed"][(scenario, "PI governor")], res["per_seed"][(scenario, POLICY)]
    print(f"\n{scenario}: std PI {_std(pi).mean():.4f} MW, policy {_std(ppo).mean():.4f} MW")
    assert _std(ppo).mean() <= _std(pi).mean()


VOYAGE = "ppo_pto_pti_voyage"


@pytest.fixture(scope="module")
def voyage():
    res = evaluate_policies(["pi", "peak_shaving", VOYAGE], ["head_hs6.5"], SEEDS,
                            duration=3600.0, warmup=60.0, progress=False, keep_histories=False)
    return {k[1]: v for k, v in res["per_seed"].items()}


def test_voyage_policy_sustains_the_charge_and_smooths_the_load(voyage):
    """The shipped policy (trained at the environments' default fidelity, its correction's
    authority relative to the peak shaving's action) is below the tuned peak shaving on at
    least 18 of the 20 seeds and sustains the charge (measured figures: the model card); at
    this fidelity it is on a par with the peak shaving in this sea, not clearly better."""
    pi, ps, rl = voyage["PI governor"], voyage["peak shaving"], voyage[VOYAGE]
    assert np.all(rl["charge_sustained"] == 1.0) and np.all(rl["soc_limit_touched"] == 0.0)
    assert np.all(_std(rl) < 0.85 * _std(pi))
    assert _std(rl).mean() < _std(ps).mean()
    assert np.sum(_std(rl) < _std(ps)) >= 18
    assert rl["fuel_equivalent"].mean() <= ps["fuel_equivalent"].mean()
