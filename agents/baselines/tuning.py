"""Tuning the peak-shaving baseline on training seeds (``shipsim tune peak-shaving``).

A coordinate search over the four parameters of :class:`agents.baselines.PeakShavingPolicy`
(high-pass time constant ``tau`` [s], ``share`` of the brake-power fluctuation, ``speed_gain``,
``soc_gain``): starting from the current values, each parameter in turn takes every value of
its candidate list with the others held, and the best is kept; the sweep repeats until a sweep
changes nothing (at most ``sweeps``). A candidate's score is the mean over the operating points
and training seeds of the paired brake-power-std change against the PI governor [%], and a
candidate that does not sustain the charge on every episode (:data:`agents.evaluate
.CHARGE_TOLERANCE`) is infeasible: the baseline is tuned under the same rules as the learned
policy is judged by. The seeds are training seeds, disjoint from every evaluation's.

The result is written as a YAML (``configs/baselines/peak_shaving.yaml`` holds the shipped
one) that :func:`agents.evaluate.policy_spec` reads for ``peak_shaving``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from physics.config.base import param

__all__ = ["PeakShavingConfig", "TuningPoint", "TUNING_POINTS", "CANDIDATES", "tune",
           "score"]


@dataclass(frozen=True)
class PeakShavingConfig:
    """Parameters of :class:`agents.baselines.PeakShavingPolicy`."""

    tau: float = param(5.0, unit="s", gt=0.0, le=600.0, doc="high-pass time constant")
    share: float = param(0.5, unit="-", ge=0.0, le=10.0,
                         doc="fraction of the high-passed brake-power fluctuation taken")
    speed_gain: float = param(1.5, unit="-", ge=0.0, le=100.0,
                              doc="action per observation unit of high-passed engine speed")
    soc_gain: float = param(0.5, unit="-", ge=0.0, le=100.0,
                            doc="action per observation unit of SOC deviation")
    soc_window: float = param(0.04, unit="-", ge=0.0, le=0.5,
                              doc="half-width of the SOC window about the target: no discharge "
                                  "below it, no charge above it (0: no window)")
    soc_taper: float = param(0.01, unit="-", gt=0.0, le=0.5,
                             doc="SOC range inside each edge of the window over which that "
                                 "side of the action is scaled down to zero")


@dataclass(frozen=True)
class TuningPoint:
    """An operating point of the search: a scenario and its sea and speed."""

    scenario: str
    hs: float | None = None          # m (None: the scenario's)
    tz: float | None = None          # s
    heading_deg: float | None = None
    speed_kn: float | None = None


TUNING_POINTS = (
    TuningPoint("scenarios/head_hs6.5.yaml"),
    TuningPoint("scenarios/head_hs6.5.yaml", hs=4.0, tz=10.0, heading_deg=135.0, speed_kn=20.0),
)
"""The training operating points: the seed's head seas (Hs 6.5 m, Tz 12.5 s, 24 kn) and a
bow-quartering sea (Hs 4 m, Tz 10 s, 135 deg, 20 kn)."""

CANDIDATES = {"tau": (2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 30.0),
              "share": (0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0),
              "speed_gain": (0.0, 0.75, 1.5, 3.0, 5.0, 8.0),
              "soc_gain": (0.25, 0.5, 1.0, 2.0, 4.0)}
"""The values each parameter may take in the search."""


def _scenario(point: TuningPoint):
    from physics.config.loader import load
    from physics.config.scenario import ScenarioConfig

    sc = load(ScenarioConfig, point.scenario)
    sea = sc.sea_state
    if point.hs is not None or point.tz is not None or point.heading_deg is not None:
        sea = dataclasses.replace(
            sea, hs=sea.hs if point.hs is None else point.hs,
            tz=sea.tz if point.tz is None else point.tz,
            tp=None if point.tz is not None else sea.tp,
            heading_deg=sea.heading_deg if point.heading_deg is None else point.heading_deg)
    return dataclasses.replace(sc, sea_state=sea,
                               speed_kn=sc.speed_kn if point.speed_kn is None
                               else point.speed_kn)


def _std(m: dict[str, np.ndarray]) -> np.ndarray:
    return 0.5 * (m["power_std_port"] + m["power_std_stbd"])


def score(params: PeakShavingConfig, references: list[dict[str, np.ndarray]],
          points: Sequence[TuningPoint], seeds: Sequence[int], duration: float,
          warmup: float, fidelity=None) -> tuple[float, bool]:
    """(mean brake-power-std change vs the PI [%], charge sustained on every episode)."""
    from agents.baselines import PeakShavingPolicy
    from agents.evaluate import PolicySpec, episode_metrics, run_episodes

    kw = dataclasses.asdict(params)
    spec = PolicySpec("peak shaving", lambda v: PeakShavingPolicy.from_env(v, **kw),
                      {"action_mode": "pto_pti"})
    changes, ok = [], True
    for point, ref in zip(points, references, strict=True):
        m = episode_metrics(run_episodes(spec, _scenario(point), seeds, duration,
                                         fidelity=fidelity), warmup)
        changes.append(100.0 * (_std(m) / _std(ref) - 1.0))
        ok = ok and bool(np.all(m["charge_sustained"] == 1.0))
    return float(np.mean(changes)), ok


def tune(start: PeakShavingConfig = PeakShavingConfig(), *,
         points: Sequence[TuningPoint] = TUNING_POINTS, seeds: Sequence[int] = (0, 1, 2, 3),
         duration: float = 900.0, warmup: float = 60.0, sweeps: int = 2, fidelity=None,
         candidates: dict[str, Sequence[float]] | None = None,
         log: Callable[[str], None] | None = print) -> dict[str, Any]:
    """Coordinate search (module docstring); returns the best parameters and the search log.

    ``candidates`` replaces :data:`CANDIDATES` (parameter name -> values).
    """
    from agents.baselines import PIGovernorPolicy
    from agents.evaluate import PolicySpec, episode_metrics, run_episodes

    pi = PolicySpec("PI governor", lambda v: PIGovernorPolicy(v.single_action_space),
                    {"action_mode": "pto_pti"})
    refs = [episode_metrics(run_episodes(pi, _scenario(p), seeds, duration,
                                         fidelity=fidelity), warmup) for p in points]
    seen: dict[PeakShavingConfig, tuple[float, bool]] = {}

    def evaluate(c: PeakShavingConfig) -> float:
        if c not in seen:
            seen[c] = score(c, refs, points, seeds, duration, warmup, fidelity)
            if log is not None:
                s, ok = seen[c]
                log(f"  {dataclasses.asdict(c)}: {s:+.1f} %"
                    + ("" if ok else " (charge not sustained: infeasible)"))
        s, ok = seen[c]
        return s if ok else math.inf

    best = start
    best_score = evaluate(best)
    for sweep in range(sweeps):
        changed = False
        for name, values in (CANDIDATES if candidates is None else candidates).items():
            for v in values:
                c = dataclasses.replace(best, **{name: v})
                s = evaluate(c)
                if s < best_score - 1e-9:
                    best, best_score, changed = c, s, True
        if log is not None:
            log(f"sweep {sweep + 1}: best {dataclasses.asdict(best)} at {best_score:+.1f} %")
        if not changed:
            break
    return {"best": best, "score": best_score, "start": start, "start_score": seen[start][0],
            "evaluated": [(dataclasses.asdict(c), s, ok) for c, (s, ok) in seen.items()],
            "seeds": list(seeds), "duration": duration, "warmup": warmup,
            "points": [dataclasses.asdict(p) for p in points]}
