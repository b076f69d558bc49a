"""The coupled simulator: a scenario in, time histories (an xarray Dataset) out.

>>> from physics import Simulator                                   # doctest: +SKIP
>>> ds = Simulator("scenarios/head_hs6.5.yaml").run(600.0)          # doctest: +SKIP
>>> ds["engine_power"].sel(side="port").plot()                      # doctest: +SKIP

The run starts at the calm-water operating point of the scenario speed: the plant first
settles in calm water (``settle`` seconds, not recorded: the engines, turbochargers and
governors reach their steady state), then the waves start at t = 0. A non-physical state
(capsize, non-finite state, engine stall or overspeed trip) ends the run early; the reason is
in ``ds.attrs["stop_reason"]``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from physics.config.base import to_mapping
from physics.config.loader import load
from physics.config.scenario import ScenarioConfig
from physics.plant import layout as L
from physics.plant.kernels import run_plant
from physics.plant.model import PlantBuilder

__all__ = ["Simulator", "SHIP_VARIABLES", "SIDE_VARIABLES", "BATTERY_VARIABLES"]

SHIP_VARIABLES = {
    "x": (L.O_X, "m", "earth x of the CG"),
    "heave": (L.O_Z, "m", "earth z of the CG (relative to its calm-water equilibrium)"),
    "roll": (L.O_ROLL, "deg", "roll angle (positive: starboard down)"),
    "pitch": (L.O_PITCH, "deg", "pitch angle (positive: bow down)"),
    "yaw": (L.O_YAW, "deg", "yaw angle"),
    "speed": (L.O_U, "kn", "ship speed (surge)"),
    "heave_velocity": (L.O_W_HEAVE, "m/s", "vertical velocity of the CG"),
    "roll_rate": (L.O_P, "deg/s", "roll rate"),
    "pitch_rate": (L.O_Q, "deg/s", "pitch rate"),
    "wave_bow": (L.O_ETA_BOW, "m", "incident-wave elevation at the forward perpendicular"),
    "wave_cg": (L.O_ETA_CG, "m", "incident-wave elevation above the CG"),
    "status": (L.O_STATUS, "-", "0 ok; see attrs['status_names']"),
}
SIDE_VARIABLES = {
    "thrust": (L.S_THRUST, "kN", "propeller thrust"),
    "propeller_torque": (L.S_PROP_TORQUE, "kN m", "propeller torque"),
    "propeller_rpm": (L.S_PROP_REV, "rpm", "propeller revolutions"),
    "advance_ratio": (L.S_J, "-", "advance ratio J"),
    "h_over_r": (L.S_H_OVER_R, "-", "relative submergence h/R of the shaft"),
    "thrust_loss": (L.S_BETA_T, "-", "ventilation thrust-loss factor beta_T"),
    "wave_propeller": (L.S_ETA_PROP, "m", "incident-wave elevation above the hub"),
    "engine_rpm": (L.S_ENGINE_SPEED, "rpm", "engine speed"),
    "engine_torque": (L.S_ENGINE_TORQUE, "kN m", "engine brake torque"),
    "engine_power": (L.S_ENGINE_POWER, "kW", "engine brake power"),
    "fuel_rate": (L.S_FUEL_RATE, "kg/s", "fuel mass flow"),
    "sfoc": (L.S_SFOC, "g/kWh", "specific fuel oil consumption"),
    "charge_air_pressure": (L.S_P_CHARGE, "bar", "charge-air pressure (absolute)"),
    "exhaust_temperature": (L.S_T_EXH, "degC", "exhaust temperature at cylinder outlet"),
    "turbocharger_rpm": (L.S_TC_SPEED, "rpm", "turbocharger speed"),
    "compressor_corrected_flow": (L.S_C_FLOW_CORR, "kg/s", "compressor corrected mass flow"),
    "compressor_pressure_ratio": (L.S_C_PR, "-", "compressor pressure ratio"),
    "surge_margin": (L.S_SURGE_MARGIN, "-", "compressor surge margin"),
    "air_fuel_ratio": (L.S_AFR, "-", "air-fuel ratio"),
    "fuel_rack": (L.S_RACK, "-", "governor fuel rack"),
    "setpoint_rpm": (L.S_SETPOINT, "rpm", "rate-limited governor setpoint"),
    "smoke_limited": (L.S_SMOKE, "-", "1 when the smoke limiter sets the rack"),
    "torque_limited": (L.S_TORQUE_LIM, "-", "1 when the torque limiter sets the rack"),
    "machine_torque_command": (L.S_MACHINE_CMD, "kN m",
                               "PTO/PTI torque commanded (before the hotel share)"),
    "machine_torque": (L.S_MACHINE_TORQUE, "kN m", "PTO/PTI torque delivered (PTI > 0)"),
    "machine_curtailment": (L.S_MACHINE_CURTAIL, "kN m",
                            "requested (command with the hotel share) minus delivered torque"),
    "machine_limit_flags": (L.S_MACHINE_FLAGS, "-", "curtailment flags (bit mask)"),
    "machine_power": (L.S_MACHINE_POWER, "kW", "PTO/PTI electric power (motor > 0)"),
    "fuel_used": (L.S_FUEL_USED, "kg", "fuel burnt since the previous record"),
}
BATTERY_VARIABLES = {
    "soc": (L.B_SOC, "-", "battery state of charge"),
    "battery_power": (L.B_POWER, "kW", "battery terminal power (discharge > 0)"),
    "hotel_unserved": (L.B_HOTEL_UNSERVED, "kW", "hotel load the bus could not supply"),
    "battery_energy": (L.B_STORED, "kWh", "energy stored in the battery"),
}
_SCALE = {"deg": math.degrees(1.0), "deg/s": math.degrees(1.0), "kn": 3600.0 / 1852.0,
          "kN": 1e-3, "kN m": 1e-3, "kW": 1e-3, "rpm": 60.0 / (2 * math.pi),
          "bar": 1e-5, "kWh": 1.0 / 3.6e6}


def _scaled(values: np.ndarray, unit: str, name: str) -> np.ndarray:
    if name == "propeller_rpm":
        return values * 60.0
    if unit == "degC":
        return values - 273.15
    return values * _SCALE.get(unit, 1.0)


class Simulator:
    """The coupled hull-propeller-engine simulation of one scenario.

    Parameters
    ----------
    scenario : ScenarioConfig or str or Path
        The scenario, or its YAML file (a path, or relative to the configs folder).
    seed : int, optional
        Seed of the wave realisation (default: the scenario's).
    n_components : int, optional
        Number of wave components (default: the scenario's fidelity or sea state).
    """

    def __init__(self, scenario: ScenarioConfig | str | Path, *, seed: int | None = None,
                 n_components: int | None = None):
        if not isinstance(scenario, ScenarioConfig):
            scenario = load(ScenarioConfig, scenario)
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else int(seed)
        self.builder = PlantBuilder(scenario, n_components=n_components)

    @property
    def dt(self) -> float:
        """Outer time step [s]."""
        return float(self.builder.model.ctl[L.K_DT])

    def run(self, duration: float | None = None, *, settle: float = 120.0,
            progress: bool = False, control=None) -> xr.Dataset:
        """Simulate ``duration`` [s] (default: the scenario's) and return the time histories.

        ``control`` (4,) holds constant PTO/PTI torque commands [N m] and setpoint offsets
        [rad/s] (default zeros: the plain PI-governed plant of the seed).
        """
        b = self.builder
        sc = self.scenario
        duration = sc.duration if duration is None else float(duration)
        if not duration > 0:
            raise ValueError(f"duration = {duration!r} s is outside the allowed range > 0 s")
        if not settle >= 0:
            raise ValueError(f"settle = {settle!r} s is outside the allowed range >= 0 s")
        comps = b.sea(self.seed)
        if control is None:
            ctrl = np.zeros(L.N_CONTROLS)
        else:
            ctrl = np.asarray(control, dtype=np.float64)
            if ctrl.shape != (L.N_CONTROLS,) or not np.all(np.isfinite(ctrl)):
                raise ValueError(f"control = {control!r}; allowed: {L.N_CONTROLS} finite values "
                                 "(PTO/PTI machine commands port, starboard, see "
                                 "physics.plant.layout; governor "
                                 "setpoint offsets port, starboard [rad/s])")
        state = b.initial_state()
        memory = b.new_memory(state)
        out = np.zeros(L.N_OUTPUTS)
        dt = self.dt
        idx = b.idx
        if settle > 0:
            calm, scr, pw = b.ship_arrays(comps.scaled(0.0))
            n = int(round(settle / dt))
            tmp = np.zeros((1, L.N_OUTPUTS))
            ramp_start = b.model.ctl[L.K_RAMP_START]
            b.model.ctl[L.K_RAMP_START] = math.inf  # no setpoint ramp while settling
            try:
                done, _ = run_plant(b.model, calm, scr, pw, state, memory, ctrl, n, n, tmp, 0,
                                    out)
            finally:
                b.model.ctl[L.K_RAMP_START] = ramp_start
            if out[L.O_STATUS] != L.ST_OK:
                raise RuntimeError("the plant did not settle in calm water: "
                                   f"{L.STATUS_NAMES[int(out[L.O_STATUS])]}")
            state[idx[L.I_TIME]] = 0.0
        if sc.initial_roll_deg:
            sk0 = idx[L.I_SK]
            state[sk0 + 3] += math.radians(sc.initial_roll_deg)
            memory[:] = b.new_memory(state)
        sea, scr, pw = b.ship_arrays(comps)
        every = max(1, int(round(sc.output_interval / dt)))
        n_steps = int(round(duration / dt))
        n_rec = n_steps // every + 1
        rec = np.zeros((n_rec, L.N_OUTPUTS))
        chunk = max(every, int(round(60.0 / dt)) // every * every)
        row, steps = 0, 0
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=round(duration), unit="s", desc=sc.name)
        reason = "completed"
        while steps < n_steps:
            n = min(chunk, n_steps - steps)
            done, row = run_plant(b.model, sea, scr, pw, state, memory, ctrl, n, every, rec,
                                  row, out)
            steps += done
            if bar is not None:
                bar.update(round(done * dt))
            if out[L.O_STATUS] != L.ST_OK:
                reason = L.STATUS_NAMES[int(out[L.O_STATUS])]
                break
        if bar is not None:
            bar.close()
        rec = rec[:row]
        t = dt * every * (1 + np.arange(row))
        if reason != "completed" and row:
            t[-1] = steps * dt
        return self._dataset(t, rec, comps, reason)

    def _dataset(self, t, rec, comps, reason) -> xr.Dataset:
        b = self.builder
        data = {}
        for name, (col, unit, long) in SHIP_VARIABLES.items():
            v = rec[:, col].copy()
            if name == "heave":
                v -= b.motions.equilibrium[2]
            data[name] = ("time", _scaled(v, unit, name), {"units": unit, "long_name": long})
        for name, (col, unit, long) in SIDE_VARIABLES.items():
            cols = [L.O_SIDE + col, L.O_SIDE + L.N_SIDE + col]
            data[name] = (("time", "side"), _scaled(rec[:, cols], unit, name),
                          {"units": unit, "long_name": long})
        for name, (col, unit, long) in BATTERY_VARIABLES.items():
            data[name] = ("time", _scaled(rec[:, L.O_BATTERY + col], unit, name),
                          {"units": unit, "long_name": long})
        op = b.op
        attrs = {
            "title": f"shipsim coupled simulation: {self.scenario.name}",
            "scenario": json.dumps(to_mapping(self.scenario)),
            "seed": self.seed,
            "stop_reason": reason,
            "status_names": json.dumps(list(L.STATUS_NAMES)),
            "dt_s": self.dt,
            "wave_components": comps.n,
            "hs_m": 4.0 * math.sqrt(comps.variance),
            "setpoint_rpm": op.engine_speed * 60 / (2 * math.pi),
            "calm_water_speed_kn": op.speed * 3600 / 1852,
            "calm_water_engine_load": op.engine_load,
            "roll_period_s": b.particulars.roll_period,
            "engine_model": b.engine.model,
        }
        return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"}),
                                        "side": ["port", "starboard"]}, attrs=attrs)
