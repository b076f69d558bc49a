"""The engine's validation scenarios, with their metrics (used by the CLI and the tests).

- :func:`ramp_test`: the seed's governor test; from reduced load (75 % speed on the propeller
  law, 42 % MCR) the setpoint is raised by 1/3 of the revolutions (to rated speed), through
  the setpoint rate limiter.
- :func:`load_step_test`: a load torque of 20 % MCR (at the starting speed) added in one step
  to the propeller law at 50 % MCR.
- :func:`mean_value_error_steady` / :func:`mean_value_error_load_step`: the mean-value
  variant against the cycle model.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from physics.constants import RPM
from physics.engine import layout as L
from physics.engine.model import Engine
from physics.engine.testbed import propeller_law, simulate, steady_states

__all__ = ["RampMetrics", "LoadStepMetrics", "ramp_test", "load_step_test",
           "mean_value_error_steady", "mean_value_error_load_step", "governor_params_of"]


def governor_params_of(engine: Engine, kp: float | None = None, ki: float | None = None):
    """Governor parameters from the engine's config (optionally with other gains)."""
    from physics.governor.params import build_governor_params, with_gains

    if engine.cfg.governor is None:
        raise ValueError(f"engine {engine.cfg.name!r} has no governor section")
    gp = build_governor_params(engine.cfg.governor, engine.rated_speed)
    if kp is not None or ki is not None:
        gp = with_gains(gp, kp if kp is not None else engine.cfg.governor.kp,
                        ki if ki is not None else engine.cfg.governor.ki)
    return gp


@dataclasses.dataclass
class RampMetrics:
    """Ramp test: final speed [rpm], overshoot [%], settling time after the ramp start [s]."""

    start_rpm: float
    final_rpm: float
    overshoot_pct: float
    settling_time_s: float
    smoke_limited_share: float


@dataclasses.dataclass
class LoadStepMetrics:
    """Load step: speed dip [%], times back into the 2 % and 1 % bands [s], smoke share."""

    start_rpm: float
    dip_pct: float
    recovery_2pct_s: float
    recovery_1pct_s: float
    smoke_limited_share: float
    final_rack: float


def _band_time(t, n, target, band, t0):
    outside = np.nonzero(np.abs(n - target) > band * target)[0]
    return float(t[outside[-1]] - t0) if outside.size else 0.0


def ramp_test(engine: Engine, governor_params, *, t_ramp: float = 10.0,
              t_end: float = 280.0):
    """The seed's ramp test. Returns ``(history, RampMetrics)``; settling is into +-1 %."""
    w0 = 0.75 * engine.rated_speed
    w1 = w0 * 4.0 / 3.0
    r = simulate(engine, governor_params, t_end=t_end, omega0=w0,
                 setpoint=lambda t: w0 if t < t_ramp else w1)
    n = r["omega"]
    m = RampMetrics(start_rpm=w0 / RPM, final_rpm=w1 / RPM,
                    overshoot_pct=float(max(n.max() - w1, 0.0) / w1 * 100.0),
                    settling_time_s=_band_time(r["t"], n, w1, 0.01, t_ramp),
                    smoke_limited_share=float(r["smoke_limited"].mean()))
    return r, m


def load_step_test(engine: Engine, governor_params, *, load: float = 0.5, step: float = 0.2,
                   t_step: float = 5.0, t_end: float = 40.0):
    """Load step of ``step`` MCR at ``load`` MCR. Returns ``(history, LoadStepMetrics)``."""
    w0, _ = propeller_law(engine, load)
    dq = step * engine.cfg.geometry.rated_power / w0
    r = simulate(engine, governor_params, t_end=t_end, omega0=w0, setpoint=lambda t: w0,
                 extra_torque=lambda t: dq if t >= t_step else 0.0, record_every=1)
    n = r["omega"]
    after = (r["t"] >= t_step) & (r["t"] <= t_step + 15.0)
    m = LoadStepMetrics(start_rpm=w0 / RPM,
                        dip_pct=float((w0 - n.min()) / w0 * 100.0),
                        recovery_2pct_s=_band_time(r["t"], n, w0, 0.02, t_step),
                        recovery_1pct_s=_band_time(r["t"], n, w0, 0.01, t_step),
                        smoke_limited_share=float(r["smoke_limited"][after].mean()),
                        final_rack=float(r["rack"][-50:].mean()))
    return r, m


def mean_value_error_steady(cycle: Engine, mean_value: Engine,
                            loads=(0.25, 0.5, 0.75, 0.85, 1.0), t_end: float = 30.0):
    """Mean-value against cycle model at the cycle model's steady points.

    The mean-value model is run at the same speed and the same fuel per cycle as each steady
    point of the cycle model; relative errors of brake torque, SFOC and charge-air pressure.
    Returns ``(cycle points, list of dicts)``.
    """
    pts = steady_states(cycle, loads, t_end=t_end)
    rows = []
    for p in pts:
        omega = p.outputs["omega"]
        state = mean_value.initial_state(p.load)
        out = mean_value.new_outputs()
        dt = 4.0 * math.pi / omega / 24.0
        n = int(t_end / dt)
        acc = np.zeros(L.N_OUTPUTS)
        for i in range(n):
            mean_value.advance(state, dt, omega, p.fuel, out)
            if i >= n - 8 * 24:
                acc += out
        acc /= 8 * 24
        rows.append({
            "load": p.load,
            "torque": acc[L.O_TORQUE] / p.outputs["torque"] - 1.0,
            "sfoc": acc[L.O_SFOC] / p.outputs["sfoc"] - 1.0,
            "p_im": acc[L.O_P_IM] / p.outputs["p_im"] - 1.0,
        })
    return pts, rows


def mean_value_error_load_step(cycle: Engine, mean_value: Engine, governor_params, **kwargs):
    """Load-step transient of both models; the measures of the difference.

    Returns ``(histories, metrics, errors)`` with errors: ``speed`` = max over time of
    ``|n_mv - n_cycle| / n_cycle`` [-]; ``dip`` = relative difference of the peak speed dips
    [-]; ``p_im`` = max of ``|p_mv - p_cycle| / p_cycle`` [-].
    """
    rc, mc = load_step_test(cycle, governor_params, **kwargs)
    rm, mm = load_step_test(mean_value, governor_params, **kwargs)
    err = {
        "speed": float(np.max(np.abs(rm["omega"] - rc["omega"]) / rc["omega"])),
        "dip": float(mm.dip_pct / mc.dip_pct - 1.0),
        "p_im": float(np.max(np.abs(rm["p_im"] - rc["p_im"]) / rc["p_im"])),
    }
    return {"cycle": rc, "mean_value": rm}, {"cycle": mc, "mean_value": mm}, err
