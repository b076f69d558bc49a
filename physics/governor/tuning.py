"""Governor tuning: identify the engine from a fuel-rack step, Ziegler-Nichols, refine.

1. :func:`rack_step_response`: from a steady state on the propeller law, the rack is stepped
   with the governor open; the crankshaft speed (test-bed shaft, :mod:`physics.engine.testbed`)
   is recorded.
2. :func:`identify_fopdt`: a first-order-plus-dead-time model
   ``G(s) = K exp(-theta s) / (tau s + 1)`` (relative speed per unit rack) by the two-point
   method (28.3 % and 63.2 % of the final change: ``tau = 1.5 (t63 - t28)``,
   ``theta = t63 - tau``).
3. :func:`ziegler_nichols_pi`: the reaction-curve rule ``kp = 0.9 tau / (K theta)``,
   ``Ti = theta / 0.3``.
4. :func:`refine_pi`: with python-control, the loop with a Pade approximation of the delay is
   closed for ``kp`` scaled down and ``Ti`` scaled up from the ZN values; of the stable loops
   with a step overshoot of at most 2 % and a bounded noise gain, the fastest is kept.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from physics.engine import layout as L
from physics.engine.model import Engine
from physics.engine.testbed import SHAFT_INERTIA, STEPS_PER_CYCLE, check_load, dynamometer_run

__all__ = ["FOPDT", "rack_step_response", "identify_fopdt", "ziegler_nichols_pi", "refine_pi",
           "fopdt_transfer_function", "tune"]


@dataclasses.dataclass(frozen=True)
class FOPDT:
    """First order plus dead time: gain [-/-], time constant [s], dead time [s]."""

    gain: float
    tau: float
    theta: float


def rack_step_response(engine: Engine, *, load: float = 0.5, step: float = 0.05,
                       t_end: float = 30.0, inertia: float = SHAFT_INERTIA):
    """Open-loop response of the crankshaft speed to a rack step.

    Parameters
    ----------
    engine : Engine
        Either model variant.
    load : float
        Starting load on the propeller law (share of MCR) [-].
    step : float
        Rack step [-] (share of full-rack fuel).
    t_end : float
        Recorded time after the step [s].
    inertia : float
        Test-bed shaft inertia [kg m^2].

    Returns
    -------
    t [s], relative speed change omega/omega_rated - initial [-], the rack step [-]
    """
    load = check_load(load)
    if not -1.0 < step < 1.0:
        raise ValueError(f"step = {step!r} [-] (rack, share of full-rack fuel); allowed: -1 < "
                         "step < 1")
    omega0 = engine.rated_speed * load ** (1.0 / 3.0)
    c = engine.rated_torque / engine.rated_speed**2
    state, fuel, _, _ = dynamometer_run(engine, omega0, c * omega0**2, t_end=30.0)
    rack = fuel / engine.params[L.P_MF_FULL] + step
    dt = 4.0 * math.pi / engine.rated_speed / STEPS_PER_CYCLE
    out = engine.new_outputs()
    omega = omega0
    n = int(t_end / dt)
    t = np.arange(1, n + 1) * dt
    y = np.empty(n)
    for i in range(n):
        engine.advance(state, dt, omega, rack * engine.params[L.P_MF_FULL], out)
        omega += (out[L.O_TORQUE] - c * omega * omega) / inertia * dt
        y[i] = (omega - omega0) / engine.rated_speed
    return t, y, step


def identify_fopdt(t, y, step) -> FOPDT:
    """Two-point FOPDT fit of a step response ``y(t)`` to a step of size ``step``.

    Raises
    ------
    ValueError
        If the response does not settle in the record (no final value to fit).
    """
    t = np.asarray(t)
    y = np.asarray(y)
    tail = y[int(0.8 * y.size):]
    y_end = float(tail.mean())
    if abs(tail.max() - tail.min()) > 0.05 * abs(y_end) + 1e-12:
        raise ValueError("the rack-step response has not settled within the record; "
                         "lengthen t_end")
    k = STEPS_PER_CYCLE
    sm = np.convolve(y, np.ones(k) / k, mode="valid") * np.sign(y_end)
    ts = t[k - 1:]
    t28 = float(ts[np.argmax(sm >= 0.283 * abs(y_end))])
    t63 = float(ts[np.argmax(sm >= 0.632 * abs(y_end))])
    tau = 1.5 * (t63 - t28)
    theta = max(t63 - tau, 0.02)
    return FOPDT(gain=y_end / step, tau=tau, theta=theta)


def ziegler_nichols_pi(model: FOPDT):
    """Ziegler-Nichols (reaction curve) PI gains: ``kp`` [-], ``ki`` [1/s]."""
    if not model.gain > 0.0:
        raise ValueError(f"identified process gain {model.gain!r} [-] must be > 0 (more fuel, "
                         "more speed); check the rack step")
    kp = 0.9 * model.tau / (model.gain * model.theta)
    ti = model.theta / 0.3
    return kp, kp / ti


def fopdt_transfer_function(model: FOPDT, pade_order: int = 3):
    """python-control transfer function of the FOPDT model with a Pade delay."""
    import control

    num, den = control.pade(model.theta, pade_order)
    return control.tf([model.gain], [model.tau, 1.0]) * control.tf(num, den)


def refine_pi(model: FOPDT, kp0: float, ki0: float, *, max_overshoot: float = 2.0,
              max_noise_gain: float = 15.0):
    """Detune the ZN gains on the identified model (python-control).

    Candidates scale ``kp`` down (x1 .. x0.01) and ``Ti`` up (x1 .. x200). A candidate is kept
    if the closed loop is stable, its unit-step overshoot is at most ``max_overshoot`` [%] and
    its noise gain ``max |K S|`` (rack per unit relative speed noise, over frequency) is at most
    ``max_noise_gain`` [-]: the speed signal carries the firing-frequency torque ripple, which
    the identified first-order model does not, so the bound keeps the rack from chattering
    (with ZN's gains the closed nonlinear loop rings). Of those, the one that settles (2 %
    band) fastest is returned as ``(kp, ki, step_info)``.
    """
    import control

    plant = fopdt_transfer_function(model)
    ti0 = kp0 / ki0
    best = None
    t = np.linspace(0.0, 20.0 * (model.tau + model.theta), 2000)
    omega = np.geomspace(1e-3, 1e3, 400) / (model.tau + model.theta)
    for a in np.geomspace(1.0, 0.01, 21):
        for b in np.geomspace(1.0, 200.0, 12):
            kp = kp0 * a
            ti = ti0 * b
            pi = control.tf([kp * ti, kp], [ti, 0.0])
            loop = control.feedback(pi * plant, 1)
            if not np.all(np.real(control.poles(loop)) < 0.0):
                continue
            ks = control.feedback(pi, plant)
            mag = np.abs(ks(1j * omega))
            if mag.max() > max_noise_gain:
                continue
            try:
                info = control.step_info(loop, T=t)
            except IndexError:  # the response never rises through its band: not a candidate
                continue
            if info["Overshoot"] <= max_overshoot and np.isfinite(info["SettlingTime"]):
                if best is None or info["SettlingTime"] < best[2]["SettlingTime"] * 0.98:
                    best = (float(kp), float(kp / ti), info)
    if best is None:
        raise ValueError("no detuning of the Ziegler-Nichols gains met the overshoot and "
                         "noise-gain targets")
    return best


def tune(engine: Engine, *, load: float = 0.5, step: float = 0.05):
    """Whole procedure; returns a dict with the model, ZN gains and refined gains."""
    t, y, s = rack_step_response(engine, load=load, step=step)
    model = identify_fopdt(t, y, s)
    kp_zn, ki_zn = ziegler_nichols_pi(model)
    kp, ki, info = refine_pi(model, kp_zn, ki_zn)
    return {"model": model, "zn": (kp_zn, ki_zn), "refined": (kp, ki), "step_info": info,
            "response": (t, y), "transfer_function": fopdt_transfer_function(model)}
