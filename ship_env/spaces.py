"""Observation table and action scaling of the ship environments.

Observations are measured quantities of the plant outputs (the signals of
:mod:`physics.plant.signals`, named there), each scaled as ``(value - reference) / scale`` to
order one, then clipped to ``[-clip, clip]``. :data:`OBSERVATIONS` is the one table of them:
the env's docstring shows it (:func:`observation_table`), and adding an observation is one
entry there. An optional wave-radar preview adds the incident-wave elevation at
given distances ahead of the bow, divided by :data:`WAVE_SCALE`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from physics.plant.signals import SIDE_LABELS, column, control_column, is_per_side
from physics.plant.signals import signal as plant_signal
from ship_env import kernels as K

__all__ = ["Observation", "OBSERVATIONS", "WAVE_SCALE", "observation_arrays", "action_scale",
           "action_names", "observation_table"]

WAVE_SCALE = 3.0
"""Scale of the wave-preview observations [m]."""

_REFERENCES = ("settled", "zero", "mean", "target")
_SCALES = ("settled", "mcr", "machine", "abs")
_SCALE_TEXT = {"settled": "{f:g} x settled", "mcr": "{f:g} x MCR", "machine": "{f:g} x rated "
               "torque", "abs": "{f:g} {unit}"}


class Observation(NamedTuple):
    """One observation: a plant output (:mod:`physics.plant.signals`), referenced and scaled.

    The observation is ``(output - reference) / scale``. ``reference``: "settled" (the
    calm-water settled output), "zero", "mean" (the moving mean the env keeps of that
    output, time constant of the reward's load part; its column of the env's aux state is
    ``mean_column``) or "target" (the episode's target the env keeps in that column).
    ``scale``: "settled" (``factor`` x |settled value|), "mcr" (``factor``
    x engine rated power), "machine" (``factor`` x machine rated torque) or "abs" (``factor``
    itself, in the output's unit). ``description`` defaults to the output's.
    """

    signal: str
    side: int | None
    reference: str
    scale: str
    factor: float
    description: str = ""
    mean_column: int = -1
    note: str = ""

    @property
    def column(self) -> int:
        """Column of the plant output vector."""
        return column(self.signal, self.side)

    @property
    def unit(self) -> str:
        """SI unit of the output (the observation itself is dimensionless)."""
        return plant_signal(self.signal).unit

    @property
    def text(self) -> str:
        """What the observation measures."""
        return self.description or plant_signal(self.signal).description


def _side_observations(side: int) -> dict[str, Observation]:
    n = SIDE_LABELS[side]
    o = Observation
    return {
        f"engine_speed_{n}": o("engine_rpm", side, "settled", "settled", 0.05),
        f"fuel_rack_{n}": o("fuel_rack", side, "settled", "abs", 0.2),
        f"brake_power_{n}": o("engine_power", side, "settled", "mcr", 0.2),
        f"charge_air_{n}": o("charge_air_pressure", side, "settled", "settled", 0.2),
        f"tc_speed_{n}": o("turbocharger_rpm", side, "settled", "settled", 0.1),
        f"machine_torque_{n}": o("machine_torque", side, "zero", "machine", 1.0),
        f"shaft_torque_{n}": o("propeller_torque", side, "settled", "settled", 0.1,
                               "propeller shaft torque (shaft torque meter)"),
        f"brake_power_fluctuation_{n}": o(
            "engine_power", side, "mean", "mcr", 0.05,
            "brake power minus its moving mean (the load part's fluctuation)", K.X_P_MEAN + side),
        f"engine_speed_fluctuation_{n}": o(
            "engine_rpm", side, "mean", "settled", 0.01, "engine speed minus its moving mean",
            K.X_W_MEAN + side),
        f"shaft_torque_fluctuation_{n}": o(
            "propeller_torque", side, "mean", "settled", 0.05,
            "propeller shaft torque minus its moving mean", K.X_Q_MEAN + side),
    }


OBSERVATIONS: dict[str, Observation] = {**_side_observations(0), **_side_observations(1)}
"""Every observation the env offers, in the default order (``observations`` selects)."""
OBSERVATIONS.update({
    "soc": Observation("soc", None, "settled", "abs", 0.35),
    "ship_speed": Observation("speed", None, "settled", "settled", 0.1),
    "heave": Observation("heave", None, "settled", "abs", 2.0,
                         "heave of the CG from its calm-water level"),
    "roll": Observation("roll", None, "zero", "abs", 0.2),
    "pitch": Observation("pitch", None, "zero", "abs", 0.05),
    "heave_velocity": Observation("heave_velocity", None, "zero", "abs", 2.0),
    "roll_rate": Observation("roll_rate", None, "zero", "abs", 0.1),
    "pitch_rate": Observation("pitch_rate", None, "zero", "abs", 0.05),
    "soc_deviation": Observation("soc", None, "target", "abs", 0.05,
                                 "SOC minus the episode's SOC target (the reward's SOC part: "
                                 "the initial SOC unless reward.soc_target is set)",
                                 K.X_SOC_TARGET),
})


OPT_IN_OBSERVATIONS = ("soc_deviation",)
"""Observations given only when named (added after policies and configs relied on the default
set: the default set stays what it was)."""
DEFAULT_OBSERVATIONS = tuple(n for n in OBSERVATIONS if n not in OPT_IN_OBSERVATIONS)
"""The observations of ``observations: null``."""


def _check_table() -> None:
    """Refuse an inconsistent table at import (a programming error, not user input)."""
    for name, ob in OBSERVATIONS.items():
        per_side = is_per_side(ob.signal)
        if per_side != (ob.side is not None) or ob.reference not in _REFERENCES \
                or ob.scale not in _SCALES \
                or (ob.reference in ("mean", "target")) != (ob.mean_column >= 0) \
                or not ob.factor > 0:
            raise RuntimeError(f"observation {name!r}: inconsistent entry {ob}")


_check_table()


def observation_table() -> str:
    """The observation table as reStructuredText (the env's docstring shows it)."""
    rows = [("idx", "name", "unit", "reference", "scale", "measures")]
    for name, ob in OBSERVATIONS.items():
        i = str(DEFAULT_OBSERVATIONS.index(name)) if name in DEFAULT_OBSERVATIONS else "opt-in"
        rows.append((i, name, ob.unit, ob.reference,
                     _SCALE_TEXT[ob.scale].format(f=ob.factor, unit=ob.unit).rstrip(" -"), ob.text))
    rows.append((f"{len(DEFAULT_OBSERVATIONS)}+", "wave_preview_<d>m", "m", "zero",
                 f"{WAVE_SCALE:g} m",
                 "incident-wave elevation d m ahead of the bow (``wave_preview``)"))
    widths = [max(len(r[k]) for r in rows) for k in range(len(rows[0]))]
    rule = "  ".join("=" * w for w in widths)
    lines = [rule, "  ".join(c.ljust(w) for c, w in zip(rows[0], widths, strict=True)), rule]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip()
              for r in rows[1:]]
    lines.append(rule)
    return "\n".join(lines)


def observation_arrays(names, settled_out: np.ndarray, rated_power: float,
                       machine_torque: float):
    """(names, src, ref, mref, scale) of the observations ``names`` (None: the defaults).

    The defaults are :data:`DEFAULT_OBSERVATIONS` in table order.

    ``mref`` (int) is -1 for a fixed reference ``ref``, else the aux column of the moving mean
    the observation is taken from (``ref`` then holds the settled value, unused).

    Parameters
    ----------
    names : sequence of str or None
        Observation names, keys of :data:`OBSERVATIONS`.
    settled_out : ndarray (N_OUTPUTS,)
        Plant outputs at the calm-water settled state.
    rated_power : float
        Engine rated brake power [W].
    machine_torque : float
        PTO/PTI machine rated torque [N m].
    """
    names = DEFAULT_OBSERVATIONS if names is None else tuple(names)
    if len(names) == 0:
        raise ValueError("observations = () selects nothing; allowed: a non-empty subset of "
                         + ", ".join(OBSERVATIONS))
    src, ref, mref, scale = [], [], [], []
    for name in names:
        if name not in OBSERVATIONS:
            raise ValueError(f"observations: unknown name {name!r}; allowed: "
                             + ", ".join(OBSERVATIONS))
        ob = OBSERVATIONS[name]
        col = ob.column
        src.append(col)
        ref.append(0.0 if ob.reference == "zero" else settled_out[col])
        mref.append(ob.mean_column)
        if ob.scale == "settled":
            s = ob.factor * abs(settled_out[col])
        elif ob.scale == "mcr":
            s = ob.factor * rated_power
        elif ob.scale == "machine":
            s = ob.factor * machine_torque
        else:
            s = ob.factor
        if not s > 0:
            raise ValueError(f"observation {name!r}: scale {s!r} is not positive")
        scale.append(s)
    return (names, np.array(src, np.int64), np.array(ref, float), np.array(mref, np.int64),
            np.array(scale, float))


def action_names(mode: str) -> tuple[str, ...]:
    """Names of the action components of ``mode``."""
    pto = ("machine_torque_port", "machine_torque_stbd")
    sp = ("setpoint_offset_port", "setpoint_offset_stbd")
    return {"pto_pti": pto, "setpoint": sp, "both": pto + sp}[mode]


def action_scale(mode: str, machine_torque: float, setpoint_offset: float):
    """(control columns, physical value of action +1) of the actions of ``mode``.

    ``machine_torque`` [N m] and ``setpoint_offset`` [rad/s] are the values of action 1.
    """
    cols, scale = [], []
    if mode in ("pto_pti", "both"):
        cols += [control_column("machine_torque", 0), control_column("machine_torque", 1)]
        scale += [machine_torque, machine_torque]
    if mode in ("setpoint", "both"):
        cols += [control_column("setpoint_offset", 0), control_column("setpoint_offset", 1)]
        scale += [setpoint_offset, setpoint_offset]
    return np.array(cols, np.int64), np.array(scale, float)
