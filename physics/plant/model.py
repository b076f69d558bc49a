"""Building the coupled plant's arrays from a scenario config.

:class:`PlantModel` (shared by every ship of a batch) holds the seakeeping model and the
flat parameter arrays of the propellers, shaft line, hybrid system, engine and governor (and the
engine variant's tag ``engine_cycle``, :func:`physics.engine.step_kernels.variant_tag`), with
the state offsets (``idx``) and the scalar plant parameters (``ctl``). :class:`PlantWork` holds
one ship's work arrays. :class:`PlantBuilder` builds both, the calm-water operating point, the
initial state and, for a seed, the sea.
"""

from __future__ import annotations

import dataclasses
import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from physics.config.scenario import ScenarioConfig
from physics.constants import RPM
from physics.engine import layout as EL
from physics.engine.model import Engine
from physics.engine.step_kernels import variant_tag
from physics.governor import kernels as GK
from physics.governor.params import build_governor_params
from physics.hull.forms import hull_mesh, resolution_applies
from physics.hybrid import hybrid_kernels as HK
from physics.hybrid.battery_kernels import N_STATES as N_BATTERY_STATES
from physics.hybrid.params import build_hybrid_params, initial_battery_state
from physics.plant import layout as L
from physics.propeller import propeller_kernels as PK
from physics.propeller.params import build_propeller_params
from physics.seakeeping import layout as SL
from physics.seakeeping.dynamics_kernels import init_memory, resistance
from physics.seakeeping.model import build_scratch, build_sea, memory_size, n_states
from physics.seakeeping.ship import build_ship_motions
from physics.shaft import shaft_kernels as SK
from physics.shaft.params import build_shaft_params
from physics.waves.realisation import WaveComponents, realise

__all__ = ["PlantModel", "PlantWork", "PlantBuilder", "OperatingPoint"]

PlantModel = namedtuple("PlantModel", [
    "sk", "prop", "shaft", "hybrid", "engine", "engine_cycle", "governor", "idx", "ctl", "bow_x"])

PlantWork = namedtuple("PlantWork", [
    "hub", "px", "py", "eta", "c_re", "c_im", "work", "prop_out", "prop_out0", "thrust", "omega",
    "sk_out", "gov_out", "eng_out", "q_engine", "q_prop", "q_prop2", "d_omega", "d_omega2",
    "omega_pred", "machine_speed", "machine_cmd", "machine_q", "m_torque0", "hyb_out",
    "hyb_out0", "d_batt", "d_batt2", "batt_pred", "shaft_state", "shaft_d", "shaft_out",
    "pose0", "rate0", "rate1", "pose_sub", "fuel_acc", "energy_acc", "rot", "ph", "ph_key"])


def build_work(n_components: int) -> PlantWork:
    """Work arrays of one ship's plant."""
    z = np.zeros
    return PlantWork(
        hub=z((2, 3)), px=z(4), py=z(4), eta=z(4), c_re=z(n_components), c_im=z(n_components),
        work=z((10, 4)), prop_out=z((2, PK.N_OUTPUTS)), prop_out0=z((2, PK.N_OUTPUTS)),
        thrust=z(2), omega=z(2), sk_out=z(SL.N_OUTPUTS), gov_out=z((2, GK.G_N_OUT)),
        eng_out=z((2, EL.N_OUTPUTS)), q_engine=z(2), q_prop=z(2), q_prop2=z(2), d_omega=z(2),
        d_omega2=z(2), omega_pred=z(2), machine_speed=z(2), machine_cmd=z(2), machine_q=z(2),
        m_torque0=z(2), hyb_out=z(HK.N_OUTPUTS), hyb_out0=z(HK.N_OUTPUTS),
        d_batt=z(N_BATTERY_STATES), d_batt2=z(N_BATTERY_STATES), batt_pred=z(N_BATTERY_STATES),
        shaft_state=z(SK.N_STATES), shaft_d=z(SK.N_STATES), shaft_out=z((2, SK.N_OUTPUTS)),
        pose0=z(6), rate0=z(6), rate1=z(6), pose_sub=z(6), fuel_acc=z(2),
        energy_acc=z(3), rot=z((3, 3)), ph=z((6, n_components)), ph_key=np.full(2, np.nan))


@dataclass(frozen=True)
class OperatingPoint:
    """Calm-water self-propulsion point at the scenario speed."""

    speed: float             # ship speed [m/s]
    resistance: float        # calm-water resistance [N]
    shaft_speed: float       # propeller shaft speed [rad/s]
    engine_speed: float      # engine speed, the governor setpoint [rad/s]
    thrust: float            # thrust per propeller [N]
    propeller_torque: float  # [N m]
    engine_load: float       # brake power / MCR [-]: propeller power over the gear efficiency
    #                          (an estimate for the range check: the shaft friction, about
    #                          0.8 % MCR, and the PTO hotel share are not counted)


class PlantBuilder:
    """Everything a coupled simulation needs, built once from a scenario config.

    Parameters
    ----------
    scenario : ScenarioConfig
        The scenario (ship, plant, sea, speed).
    n_components : int, optional
        Wave components (overrides the scenario's fidelity and sea state).
    """

    def __init__(self, scenario: ScenarioConfig, *, n_components: int | None = None):
        if n_components is not None and not (isinstance(n_components, int | np.integer)
                                             and 1 <= n_components <= 5000):
            raise ValueError(f"n_components = {n_components!r} [-]; allowed: an integer "
                             "from 1 to 5000, or None for the scenario's fidelity")
        self.scenario = scenario
        fid = scenario.fidelity
        ship = scenario.ship
        mesh = fidelity_mesh(ship, fid)
        prop_cfg = scenario.propulsion
        sk_cfg = scenario.seakeeping
        # the fidelity's settings of the motion integrator and the pressure rule
        integ = {k: v for k, v in (("dt", fid.motion_dt),
                                   ("pressure_integrations", fid.pressure_integrations))
                 if v is not None}
        if integ:
            sk_cfg = dataclasses.replace(
                sk_cfg, integrator=dataclasses.replace(sk_cfg.integrator, **integ))
        if fid.pressure_quadrature is not None:
            sk_cfg = dataclasses.replace(sk_cfg, pressure_quadrature=fid.pressure_quadrature)
        self.motions, self.particulars = build_ship_motions(
            ship, sk_cfg, speed=scenario.speed, mesh=mesh,
            prop_position=prop_cfg.propeller.position)
        hub_depth = -(self.motions.equilibrium[2] + prop_cfg.propeller.position[2])
        radius = 0.5 * prop_cfg.propeller.diameter
        if not hub_depth > radius:
            raise ValueError(
                f"propeller.position z = {prop_cfg.propeller.position[2]} m (from the CG) puts "
                f"the hub {hub_depth:.2f} m below the calm waterline; it must be deeper than the "
                f"propeller radius {radius:.2f} m")
        self.engine = Engine.from_config(scenario.engine, model=fid.engine_model)
        if scenario.engine.governor is None:
            raise ValueError(f"engine '{scenario.engine.name}' has no governor section; the "
                             "coupled plant needs one")
        sk = self.motions.model
        n_sk = n_states(sk)
        n_e = self.engine.n_states
        idx = np.zeros(L.N_IDX, np.int64)
        off = 0
        idx[L.I_SK], idx[L.I_N_SK] = off, n_sk
        off += n_sk
        for side in range(2):
            idx[L.I_SHAFT + side] = off
            off += 1
        idx[L.I_BATTERY] = off
        off += N_BATTERY_STATES
        for side in range(2):
            idx[L.I_GOVERNOR + side] = off
            off += GK.G_N_STATES
        for side in range(2):
            idx[L.I_ENGINE + side] = off
            off += n_e
        idx[L.I_N_ENGINE] = n_e
        idx[L.I_TIME] = off
        off += 1
        for side in range(2):
            idx[L.I_P_CHARGE + side] = off
            off += 1
        idx[L.I_N_STATE] = off
        self.idx = idx
        prop = np.stack([build_propeller_params(prop_cfg.propeller, prop_cfg.shaft_line, side)
                         for side in ("port", "starboard")])
        shaft = build_shaft_params(prop_cfg.shaft_line, prop_cfg.propeller, prop_cfg.machine)
        hybrid = build_hybrid_params(prop_cfg.machine, prop_cfg.battery, prop_cfg.hotel)
        gov = build_governor_params(scenario.engine.governor, self.engine.rated_speed)
        self.op = self._operating_point(prop, shaft)
        ctl = np.zeros(L.N_CTL)
        ctl[L.K_SETPOINT] = self.op.engine_speed
        ramp = scenario.setpoint_ramp
        ctl[L.K_RAMP_START] = math.inf if ramp is None else ramp.start_time
        ctl[L.K_RAMP_RATIO] = 1.0 if ramp is None else ramp.ratio
        rated = self.engine.rated_speed
        ctl[L.K_STALL_SPEED] = 0.2 * rated
        ctl[L.K_TRIP_SPEED] = 1.15 * rated
        ctl[L.K_TC_TRIP] = (L.TC_TRIP_RATIO * RPM
                            * scenario.engine.turbocharger.compressor.design_speed_rpm)
        ctl[L.K_DT] = float(sk.params[SL.P_DT])
        ctl[L.K_SUBSTEPS] = float(fid.propulsion_substeps)
        engine = self.engine.params
        if fid.engine_substep is not None:
            engine = engine.copy()
            engine[EL.P_MV_SUBSTEP] = fid.engine_substep
        self.model = PlantModel(sk=sk, prop=prop, shaft=shaft, hybrid=hybrid,
                                engine=engine, engine_cycle=variant_tag(engine), governor=gov,
                                idx=idx, ctl=ctl,
                                bow_x=float(0.5 * ship.hull.lpp - ship.mass.lcg))
        self.n_components = n_components or fid.n_components

    # ------------------------------------------------------------------------------------------
    def _operating_point(self, prop: np.ndarray, shaft: np.ndarray) -> OperatingPoint:
        """Shaft speed at which two propellers' (1 - t) T balance R(U) in calm water."""
        from scipy.optimize import brentq

        u = self.scenario.speed
        sk = self.motions.model
        r = float(resistance(sk.res_u, sk.res_r, u))
        out = np.zeros(PK.N_OUTPUTS)
        z_hub = self.motions.equilibrium[2] + prop[0, PK.P_Z]

        def surplus(omega):
            PK.propeller_forces(prop[0], u, omega / (2 * math.pi), 0.0, z_hub, out)
            return 2.0 * out[PK.O_HULL_THRUST] - r

        omega = brentq(surplus, 0.5, 60.0, xtol=1e-12)
        PK.propeller_forces(prop[0], u, omega / (2 * math.pi), 0.0, z_hub, out)
        gear = shaft[SK.P_GEAR_RATIO]
        p_eng = out[PK.O_POWER] / shaft[SK.P_GEAR_EFFICIENCY]
        load = p_eng / self.engine.cfg.geometry.rated_power
        if not 0.05 < load < 1.1:
            raise ValueError(
                f"speed_kn = {self.scenario.speed_kn} kn needs {100 * load:.0f} % of the engine "
                "MCR per shaft in calm water; allowed: 5 to 110 % (check the resistance curve, "
                "the propeller and the engine rating)")
        return OperatingPoint(speed=u, resistance=r, shaft_speed=omega,
                              engine_speed=gear * omega, thrust=float(out[PK.O_THRUST]),
                              propeller_torque=float(out[PK.O_TORQUE]), engine_load=load)

    def sea(self, seed: int | None = None, *, sea_state=None) -> WaveComponents:
        """The scenario's wave realisation for ``seed`` (default: the scenario's), scaled.

        ``sea_state``: another :class:`~physics.config.SeaStateConfig` realised instead of the
        scenario's (domain randomisation), with the scenario's number of components and scale.
        """
        sc = self.scenario
        sea_cfg = sc.sea_state if sea_state is None else sea_state
        disc = sea_cfg.discretisation
        if disc.method != "wavenumber_grid":
            # a loaded scenario is refused earlier (ScenarioConfig); this catches one built
            # in code: the plant's wave sums need the equal wavenumber grid
            raise ValueError(f"sea_state.discretisation.method = {disc.method!r}; allowed for "
                             "the coupled plant: 'wavenumber_grid'")
        if self.n_components is not None:
            disc = dataclasses.replace(disc, n_components=self.n_components)
        sea_cfg = dataclasses.replace(sea_cfg, discretisation=disc)
        comps = realise(sea_cfg, np.random.default_rng(sc.seed if seed is None else seed))
        return comps.scaled(sc.wave_scale) if sc.wave_scale != 1.0 else comps

    def initial_state(self) -> np.ndarray:
        """State at the calm-water operating point (the engines near their load)."""
        idx = self.idx
        s = np.zeros(idx[L.I_N_STATE])
        sk = s[idx[L.I_SK]:idx[L.I_SK] + idx[L.I_N_SK]]
        sk[:6] = self.motions.equilibrium
        sk[SL.S_U] = self.op.speed
        for side in range(2):
            s[idx[L.I_SHAFT + side]] = self.op.shaft_speed
            e0 = idx[L.I_ENGINE + side]
            s[e0:e0 + idx[L.I_N_ENGINE]] = self.engine.initial_state(
                load=min(max(self.op.engine_load, 0.1), 1.0))
            g0 = idx[L.I_GOVERNOR + side]
            rack = min(1.0, 0.1 + 0.9 * self.op.engine_load)
            GK.governor_init(self.model.governor, s[g0:g0 + GK.G_N_STATES], self.op.engine_speed,
                             rack)
            s[idx[L.I_P_CHARGE + side]] = self.engine.cfg.ambient.pressure
        b0 = idx[L.I_BATTERY]
        s[b0:b0 + N_BATTERY_STATES] = initial_battery_state(self.scenario.propulsion.battery)
        return s

    def new_memory(self, state: np.ndarray) -> np.ndarray:
        """Convolution memory for ``state`` (the ship in steady motion before t = 0)."""
        mem = np.zeros(memory_size(self.model.sk))
        idx = self.idx
        init_memory(mem, state[idx[L.I_SK]:idx[L.I_SK] + idx[L.I_N_SK]],
                    self.model.sk.params[SL.P_U_REF])
        return mem

    def ship_arrays(self, components: WaveComponents):
        """(SeaArrays, Scratch, PlantWork) of one ship in the sea ``components``."""
        sea = build_sea(components, self.motions.hydro)
        return sea, build_scratch(self.model.sk, components.n), build_work(components.n)


def fidelity_mesh(ship, fid):
    """The hull mesh of ``fid`` (a :class:`~physics.config.scenario.FidelityConfig`) or None.

    None: the ship's own mesh (its ``mesh`` resolution, or a mesh-file hull's panels). A
    mesh-file hull has no other resolution: its ``fid.mesh`` is not used (the file's panels
    are), and a ``fid.mesh_scale`` other than 1 is refused.
    """
    if not resolution_applies(ship.hull):
        if fid.mesh_scale != 1.0:
            raise ValueError(f"fidelity.mesh_scale = {fid.mesh_scale}: ship '{ship.name}' has a "
                             "mesh-file hull (hull.form 'mesh_file'), whose panels are the "
                             "file's; allowed: 1.0 (a coarser or finer mesh is a different file)")
        return None
    if fid.mesh_scale == 1.0 and fid.mesh is None:
        return None
    res = ship.mesh if fid.mesh is None else fid.mesh
    return hull_mesh(ship.hull, res if fid.mesh_scale == 1.0 else res.scaled(fid.mesh_scale),
                     name=ship.name)
