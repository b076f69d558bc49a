"""Config sections of the turbocharged four-stroke diesel engine and its turbocharger.

The default data (``configs/engines/medium_speed_12v51.yaml``) describe a 12-cylinder,
1,000 kW/cylinder, 514 rpm medium-speed engine of the 51/60 bore/stroke class. Crank angles are
in degrees from firing top dead centre (0 = firing TDC, 360 = gas-exchange TDC, 720 = one
four-stroke cycle).

Besides the range of each key, loading checks derived quantities against bounds wide enough for
any real four-stroke medium- or high-speed engine, to catch unit slips (kW for W, rad/s for rpm,
bar for Pa): the brake mean effective pressure at rated power, the full-rack fuel against the
rated fuel, the friction mean effective pressure, the compressor's implied flow coefficient,
the valve events and the governor's speed tables against the rated speed. Like every
``_validate`` check they apply to configs loaded from a file or mapping, not to objects changed
in code with :func:`dataclasses.replace`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from physics.config.base import param
from physics.config.governor import GovernorConfig
from physics.constants import BAR, KWH, RPM

__all__ = [
    "GeometryConfig", "FuelConfig", "ValveConfig", "CombustionConfig", "HeatTransferConfig",
    "FrictionConfig", "ManifoldConfig", "CompressorConfig", "TurbineConfig",
    "TurbochargerConfig", "AmbientConfig", "EngineConfig",
]

CYCLE_DEG = 720.0
"""Crank angle of one four-stroke cycle [deg]."""

FIRING_CYLINDER_COUNTS = tuple(n for n in range(1, 25) if 720 % n == 0)
"""Cylinder counts whose firing interval 720/n is a whole number of degrees [-]."""

BMEP_RANGE_BAR = (3.0, 35.0)
"""Plausible brake mean effective pressure at rated power of a four-stroke diesel [bar]."""

FULL_RACK_RANGE = (0.8, 2.5)
"""Plausible full-rack fuel over the rated fuel per cylinder and cycle [-]."""

FMEP_RANGE_BAR = (0.1, 10.0)
"""Plausible friction mean effective pressure at rated mean piston speed [bar]."""

VALVE_OPEN_RANGE_DEG = (60.0, 360.0)
"""Plausible open duration of a four-stroke valve (exclusive, inclusive) [deg]."""

COMPRESSOR_FLOW_COEFF_RANGE = (0.005, 0.5)
"""Plausible design flow coefficient m / (rho_0 U_2 D_2^2) of a centrifugal compressor [-]
(real stages about 0.02-0.16)."""

_SFOC_REF_KG_PER_J = 185.0e-3 / KWH
"""Reference SFOC that defines the rated fuel per cycle, 185 g/kWh [kg/J] (the same as
``physics.engine.params._SFOC_REF``)."""


@dataclass(frozen=True)
class GeometryConfig:
    """Cylinder and crank geometry and the rating.

    The rating must give a brake mean effective pressure of 3-35 bar (four-stroke; 19.0 bar for
    the defaults), which refuses a ``rated_power`` in kW or a speed in rad/s.
    """

    n_cylinders: int = param(12, unit="-", ge=1, le=24, doc="number of cylinders")
    bore: float = param(0.51, unit="m", gt=0.05, le=1.2, doc="cylinder bore")
    stroke: float = param(0.60, unit="m", gt=0.05, le=3.5, doc="piston stroke")
    conrod_length: float = param(1.2, unit="m", gt=0.1, le=8.0, doc="connecting-rod length")
    compression_ratio: float = param(15.0, unit="-", gt=6.0, le=25.0,
                                     doc="geometric compression ratio")
    rated_power: float = param(12.0e6, unit="W", gt=0.0,
                               doc="rated (MCR) brake power, of all cylinders (W, not kW)")
    rated_speed_rpm: float = param(514.0, unit="rpm", gt=0.0, le=3000.0,
                                   doc="rated (MCR) crankshaft speed")

    def _validate(self) -> None:
        if self.conrod_length <= 0.5 * self.stroke:
            raise ValueError(f"conrod_length = {self.conrod_length} [m] must exceed half the "
                             f"stroke {0.5 * self.stroke} [m]")
        if self.n_cylinders not in FIRING_CYLINDER_COUNTS:
            raise ValueError(
                f"n_cylinders = {self.n_cylinders} [-]: the firing interval 720/n must be a whole "
                "number of degrees; allowed: "
                + ", ".join(str(n) for n in FIRING_CYLINDER_COUNTS) + " [-]")
        lo, hi = BMEP_RANGE_BAR
        bmep = self.rated_bmep / BAR
        if not lo <= bmep <= hi:
            raise ValueError(
                f"rated_power = {self.rated_power:g} [W] gives a brake mean effective pressure of "
                f"{bmep:.3g} [bar] ({self.n_cylinders} cylinders of {self.displacement:.4g} [m^3], "
                f"four-stroke, at rated_speed_rpm = {self.rated_speed_rpm:g} [rpm]); allowed: "
                f"{lo:g} <= bmep <= {hi:g} [bar], i.e. {self._power_at(lo):.4g} <= rated_power "
                f"<= {self._power_at(hi):.4g} [W] (is rated_power in W, the speed in rpm?)")

    def _power_at(self, bmep_bar: float) -> float:
        return bmep_bar * BAR * self.n_cylinders * self.displacement * self.rated_speed_rpm / 120.0

    @property
    def rated_bmep(self) -> float:
        """Brake mean effective pressure at rated power, four-stroke [Pa]."""
        cycles_per_s = self.rated_speed_rpm / 120.0
        return self.rated_power / (self.n_cylinders * self.displacement * cycles_per_s)

    @property
    def rated_fuel_per_cycle(self) -> float:
        """Fuel per cylinder and cycle at rated power and 185 g/kWh [kg] (as the engine's)."""
        return (_SFOC_REF_KG_PER_J * self.rated_power
                / (self.n_cylinders * self.rated_speed_rpm / 120.0))

    @property
    def rated_piston_speed(self) -> float:
        """Mean piston speed at rated speed, 2 stroke n [m/s]."""
        return 2.0 * self.stroke * self.rated_speed_rpm / 60.0

    @property
    def rated_speed(self) -> float:
        """Rated speed [rad/s]."""
        return self.rated_speed_rpm * RPM

    @property
    def displacement(self) -> float:
        """Swept volume of one cylinder [m^3]."""
        return math.pi / 4.0 * self.bore**2 * self.stroke


@dataclass(frozen=True)
class FuelConfig:
    """Fuel properties (marine diesel oil by default)."""

    lhv: float = param(42.7e6, unit="J/kg", gt=1.0e6, lt=1.5e8,
                       doc="lower heating value (ISO 3046-1 reference 42,700 kJ/kg)")
    afr_stoich: float = param(14.5, unit="-", gt=5.0, le=20.0,
                              doc="stoichiometric air-fuel mass ratio")
    full_rack_fuel: float = param(0.0135, unit="kg", gt=0.0, le=1.0,
                                  doc="fuel injected per cylinder and cycle at full rack (1.0); "
                                      "0.8-2.5 x the rated fuel (rated power at 185 g/kWh)")


@dataclass(frozen=True)
class ValveConfig:
    """One valve group (all inlet or all exhaust valves of a cylinder)."""

    opens_deg: float = param(unit="deg", ge=0.0, le=720.0,
                             doc="opening crank angle (0 = firing TDC)")
    closes_deg: float = param(unit="deg", ge=0.0, le=900.0,
                              doc="closing crank angle, later than opens_deg")
    n_valves: int = param(2, unit="-", ge=1, le=4, doc="valves per cylinder")
    diameter: float = param(0.16, unit="m", gt=0.0, le=0.6, doc="valve inner seat diameter")
    max_lift: float = param(0.045, unit="m", gt=0.0, le=0.2, doc="maximum valve lift")
    discharge_coefficient: float = param(0.7, unit="-", gt=0.0, le=1.0,
                                         doc="discharge coefficient referred to the curtain area")

    def _validate(self) -> None:
        lo, hi = VALVE_OPEN_RANGE_DEG
        if not lo < self.closes_deg - self.opens_deg <= hi:
            raise ValueError(
                f"closes_deg = {self.closes_deg} [deg] is {self.closes_deg - self.opens_deg:g} "
                f"[deg] after opens_deg = {self.opens_deg} [deg]; a valve of a four-stroke is "
                f"open for {lo:g} < closes_deg - opens_deg <= {hi:g} [deg] of crank angle")


@dataclass(frozen=True)
class CombustionConfig:
    """Double-Wiebe heat release (premixed + diffusion).

    The start of combustion of a cycle is ``start_deg + start_retard_per_load * f`` with ``f``
    the fuel latched at inlet closing over the rated fuel per cycle: ``start_deg`` is the start
    at zero fuel, and at rated fuel the start is ``start_deg + start_retard_per_load`` (+2 deg
    after TDC for the defaults). The premixed share is one constant for every load.
    """

    start_deg: float = param(-6.0, unit="deg", ge=-40.0, le=20.0,
                             doc="start of combustion at zero fuel (negative = before TDC); at "
                                 "rated fuel it is start_deg + start_retard_per_load")
    start_retard_per_load: float = param(8.0, unit="deg", ge=-10.0, le=20.0,
                                         doc="start later by this much per unit relative fuel "
                                             "(fuel / rated fuel per cycle)")
    premixed_fraction: float = param(0.08, unit="-", ge=0.0, le=0.9,
                                     doc="premixed share of the fuel (constant, the same at "
                                         "every load)")
    premixed_duration_deg: float = param(10.0, unit="deg", gt=1.0, le=60.0,
                                         doc="premixed burn duration")
    diffusion_duration_deg: float = param(62.0, unit="deg", gt=5.0, le=150.0,
                                          doc="diffusion burn duration at rated fuel and air")
    duration_fuel_exponent: float = param(0.5, unit="-", ge=0.0, le=1.5,
                                          doc="diffusion duration ~ (fuel/rated fuel)^exponent")
    lambda_ref: float = param(1.7, unit="-", gt=1.0, le=5.0,
                              doc="air excess ratio above which the duration is not lengthened")
    lambda_duration_gain: float = param(1.2, unit="-", ge=0.0, le=10.0,
                                        doc="duration *= 1 + gain (lambda_ref/lambda - 1) below "
                                            "lambda_ref (slow burning in a rich charge)")
    wiebe_a: float = param(6.908, unit="-", gt=1.0, le=20.0,
                           doc="Wiebe efficiency parameter (6.908 = 99.9 % burnt)")
    premixed_shape: float = param(2.0, unit="-", ge=0.0, le=6.0, doc="premixed Wiebe exponent m")
    diffusion_shape: float = param(0.9, unit="-", ge=0.0, le=6.0,
                                   doc="diffusion Wiebe exponent m")


@dataclass(frozen=True)
class HeatTransferConfig:
    """Woschni wall heat transfer."""

    woschni_scale: float = param(1.0, unit="-", gt=0.0, le=5.0,
                                 doc="multiplier on the Woschni coefficient (calibration)")
    wall_temperature: float = param(480.0, unit="K", gt=300.0, le=900.0,
                                    doc="mean combustion-chamber wall temperature")


@dataclass(frozen=True)
class FrictionConfig:
    """Friction mean effective pressure FMEP = a + b c_m + c c_m^2 (c_m mean piston speed).

    Coefficients in Pa (not bar); the FMEP at rated mean piston speed must lie within 0.1-10
    bar (2.0 bar for the defaults at 10.3 m/s).
    """

    a: float = param(0.75e5, unit="Pa", ge=0.0, doc="constant part")
    b: float = param(0.04e5, unit="Pa s/m", ge=0.0, doc="linear part")
    c: float = param(0.008e5, unit="Pa s^2/m^2", ge=0.0, doc="quadratic part")


@dataclass(frozen=True)
class ManifoldConfig:
    """Receivers and the charge-air cooler."""

    intake_volume: float = param(2.5, unit="m^3", gt=0.01, le=100.0,
                                 doc="charge-air receiver volume (cooler included)")
    exhaust_volume: float = param(1.8, unit="m^3", gt=0.01, le=100.0,
                                  doc="exhaust receiver volume")
    intercooler_effectiveness: float = param(0.92, unit="-", ge=0.0, le=1.0,
                                             doc="charge-air cooler effectiveness")
    coolant_temperature: float = param(305.0, unit="K", gt=250.0, le=400.0,
                                       doc="cooling-water inlet temperature of the cooler")


@dataclass(frozen=True)
class CompressorConfig:
    """Compressor map scaling point (the keys' "design point"): the generic map is scaled to it.

    The generic non-dimensional map is scaled so that its normalised point (speed 1, head 1,
    flow 1) falls on these values. It is *not* a consistent match point of the engine: the
    default engine at MCR settles at pressure ratio 4.05, corrected flow 24.6 kg/s and 15,090
    rpm, not at 4.6, 23 kg/s and 15,000 rpm. The values also give the implied flow coefficient
    ``m_corr / (rho_0 U_2 D_2^2)`` (tip speed ``U_2`` from the work ``cp T_0 (PR^k - 1) / eta``
    at a work coefficient 0.7, tip diameter ``D_2 = 2 U_2 / omega``), which must lie within
    0.005-0.5 (0.08 for the defaults): a speed in rad/s instead of rpm gives about 1/90 of it.
    """

    design_pressure_ratio: float = param(4.6, unit="-", gt=1.05, le=8.0,
                                         doc="total pressure ratio of the map scaling point")
    design_corrected_flow: float = param(23.0, unit="kg/s", gt=0.0,
                                         doc="corrected mass flow of the map scaling point")
    design_speed_rpm: float = param(15000.0, unit="rpm", ge=1000.0, le=300000.0,
                                    doc="corrected speed of the map's normalised speed line 1.0 "
                                        "(rpm, not rad/s)")
    peak_efficiency: float = param(0.82, unit="-", gt=0.3, le=0.95,
                                   doc="peak isentropic efficiency of the map")
    map_file: str | None = param(None, doc="optional .npz map (keys speed, head, flow, "
                                           "efficiency, normalised); null = generic map")

    def _validate(self) -> None:
        phi = self.design_flow_coefficient
        lo, hi = COMPRESSOR_FLOW_COEFF_RANGE
        if not lo <= phi <= hi:
            raise ValueError(
                f"design_speed_rpm = {self.design_speed_rpm:g} [rpm] with design_pressure_ratio = "
                f"{self.design_pressure_ratio:g} [-] and design_corrected_flow = "
                f"{self.design_corrected_flow:g} [kg/s] implies a tip diameter of "
                f"{self.design_tip_diameter:.3g} [m] and a flow coefficient of {phi:.3g} [-]; "
                f"allowed: {lo:g} <= flow coefficient <= {hi:g} [-] (is design_speed_rpm in rpm, "
                "not rad/s?)")

    @property
    def _design_tip_speed(self) -> float:
        # work coefficient (slip and backsweep) 0.7; corrected state 288.15 K, cp of air 1005
        work = 1005.0 * 288.15 * (self.design_pressure_ratio ** (0.4 / 1.4) - 1.0)
        return math.sqrt(work / self.peak_efficiency / 0.7)

    @property
    def design_tip_diameter(self) -> float:
        """Impeller tip diameter implied by the scaling point (an estimate) [m]."""
        return 2.0 * self._design_tip_speed / (self.design_speed_rpm * RPM)

    @property
    def design_flow_coefficient(self) -> float:
        """Implied flow coefficient m_corr / (rho_0 U_2 D_2^2) at the scaling point [-]."""
        rho0 = 101325.0 / (287.05 * 288.15)
        return self.design_corrected_flow / (rho0 * self._design_tip_speed
                                             * self.design_tip_diameter**2)


@dataclass(frozen=True)
class TurbineConfig:
    """Turbine map scaling point (the keys' "design point"): the generic map is scaled to it.

    As for the compressor, this is where the generic map's normalised point falls, not a
    consistent match point: the default engine at MCR runs the turbine at expansion ratio 3.54,
    about 24.4 kg/s and 759 K, not at 3.8, 26 kg/s and 790 K. The turbine speed scale is the
    compressor's ``design_speed_rpm`` corrected to ``design_inlet_temperature``.
    """

    design_pressure_ratio: float = param(3.8, unit="-", gt=1.05, le=8.0,
                                         doc="total-to-static expansion ratio of the map scaling "
                                             "point")
    design_mass_flow: float = param(26.0, unit="kg/s", gt=0.0,
                                    doc="exhaust mass flow of the map scaling point")
    peak_efficiency: float = param(0.82, unit="-", gt=0.3, le=0.95,
                                   doc="peak isentropic efficiency")
    design_blade_speed_ratio: float = param(
        0.68, unit="-", gt=0.2, le=1.2,
        doc="blade speed ratio u/c_s of peak efficiency; NOT USED by the current efficiency "
            "model, which needs only the blade speed ratio relative to its optimum (see "
            "physics.engine.turbomaps); stored for reference (P_T_BSR_OPT, P_T_RADIUS), kept so "
            "existing files load")
    design_inlet_temperature: float = param(790.0, unit="K", gt=400.0, le=1200.0,
                                            doc="turbine inlet temperature of the map scaling "
                                                "point")


@dataclass(frozen=True)
class TurbochargerConfig:
    """Turbocharger shaft (one equivalent turbocharger for the whole engine)."""

    inertia: float = param(4.0, unit="kg m^2", ge=0.1, le=100.0,
                           doc="rotor polar moment of inertia (a MW-class engine's rotors: "
                               "1 to 10; lighter rotors are stiffer than the engine's time "
                               "step resolves)")
    mechanical_efficiency: float = param(0.98, unit="-", gt=0.5, le=1.0,
                                         doc="bearing efficiency (share of turbine power kept)")
    compressor: CompressorConfig = param(CompressorConfig())
    turbine: TurbineConfig = param(TurbineConfig())


@dataclass(frozen=True)
class AmbientConfig:
    """Engine-room air and exhaust back pressure (ISO 3046 reference by default)."""

    pressure: float = param(1.0e5, unit="Pa", gt=5.0e4, le=1.2e5, doc="ambient pressure")
    temperature: float = param(298.0, unit="K", gt=230.0, le=330.0, doc="ambient temperature")
    back_pressure: float = param(3.0e3, unit="Pa", ge=0.0, le=5.0e4,
                                 doc="exhaust back pressure after the turbine (over ambient)")


@dataclass(frozen=True)
class EngineConfig:
    """The whole engine: geometry, fuel, valves, combustion, losses, manifolds, turbocharger.

    ``model`` picks the crank-angle cycle model or its mean-value variant (cylinders replaced by
    maps generated from the cycle model by ``shipsim engine maps``).
    """

    name: str = param("engine", doc="engine name")
    model: str = param("cycle", choices=("cycle", "mean_value"), doc="engine model variant")
    mean_value_maps: str | None = param(None, doc="mean-value map file (.npz); null = the "
                                                  "packaged maps of this engine")
    inlet_valve_shift_deg: float = param(0.0, unit="deg", ge=-40.0, le=40.0,
                                         doc="shift of the inlet valve timing (Miller: < 0)")
    geometry: GeometryConfig = param(GeometryConfig())
    fuel: FuelConfig = param(FuelConfig())
    inlet_valves: ValveConfig = param(ValveConfig(opens_deg=310.0, closes_deg=540.0))
    exhaust_valves: ValveConfig = param(ValveConfig(diameter=0.15, max_lift=0.045,
                                                    opens_deg=128.0, closes_deg=400.0))
    combustion: CombustionConfig = param(CombustionConfig())
    heat_transfer: HeatTransferConfig = param(HeatTransferConfig())
    friction: FrictionConfig = param(FrictionConfig())
    manifolds: ManifoldConfig = param(ManifoldConfig())
    turbocharger: TurbochargerConfig = param(TurbochargerConfig())
    ambient: AmbientConfig = param(AmbientConfig())
    governor: GovernorConfig | None = param(None, doc="the engine's speed governor")

    def _validate(self) -> None:
        self._check_valve_events()
        self._check_fuel_and_friction()
        if self.governor is not None:
            self._check_governor_speeds()

    def _check_valve_events(self) -> None:
        """Inlet closed through combustion and expansion; exhaust opens first, closes first."""
        shift = self.inlet_valve_shift_deg
        ivo = self.inlet_valves.opens_deg + shift
        ivc = self.inlet_valves.closes_deg + shift
        evo = self.exhaust_valves.opens_deg
        evc = self.exhaust_valves.closes_deg
        with_shift = f" (with inlet_valve_shift_deg = {shift:g} [deg])" if shift else ""
        if not 180.0 <= ivo:
            raise ValueError(
                f"inlet_valves.opens_deg = {self.inlet_valves.opens_deg:g} [deg]{with_shift}: "
                f"the inlet valve would be open during the expansion stroke (0-180 deg after "
                f"firing TDC); allowed: 180 <= inlet opening [deg]")
        latest = min(CYCLE_DEG, CYCLE_DEG + self.combustion.start_deg)
        if not ivc <= latest:
            raise ValueError(
                f"inlet_valves.closes_deg = {self.inlet_valves.closes_deg:g} [deg]{with_shift}: "
                f"the inlet valve would still be open at firing TDC (720 deg) or at the start "
                f"of combustion at zero fuel (720 + combustion.start_deg); allowed: inlet "
                f"closing <= {latest:g} [deg] (the fuel is latched at inlet closing)")
        if not evo < ivo:
            raise ValueError(
                f"exhaust_valves.opens_deg = {evo:g} [deg] must come before the inlet opening "
                f"{ivo:g} [deg]{with_shift} (the exhaust valve opens in the expansion stroke, "
                f"the inlet valve around gas-exchange TDC); allowed: exhaust opening < {ivo:g} "
                "[deg]")
        if not evc < ivc:
            raise ValueError(
                f"exhaust_valves.closes_deg = {evc:g} [deg] must come before the inlet closing "
                f"{ivc:g} [deg]{with_shift} (the exhaust valve closes around gas-exchange TDC, "
                f"before compression); allowed: exhaust closing < {ivc:g} [deg]")

    def _check_fuel_and_friction(self) -> None:
        """Full-rack fuel against the rated fuel; friction mep at rated mean piston speed."""
        g = self.geometry
        rated_fuel = g.rated_fuel_per_cycle
        lo, hi = FULL_RACK_RANGE
        ratio = self.fuel.full_rack_fuel / rated_fuel
        if not lo <= ratio <= hi:
            raise ValueError(
                f"fuel.full_rack_fuel = {self.fuel.full_rack_fuel:g} [kg] is {ratio:.3g} x the "
                f"rated fuel per cylinder and cycle {rated_fuel:.4g} [kg] (geometry.rated_power "
                f"at 185 g/kWh); allowed: {lo:g} <= full_rack_fuel / rated fuel <= {hi:g} [-], "
                f"i.e. {lo * rated_fuel:.4g} <= full_rack_fuel <= {hi * rated_fuel:.4g} [kg]")
        f = self.friction
        cm = g.rated_piston_speed
        fmep = (f.a + f.b * cm + f.c * cm * cm) / BAR
        lo, hi = FMEP_RANGE_BAR
        if not lo <= fmep <= hi:
            raise ValueError(
                f"friction: a = {f.a:g} [Pa], b = {f.b:g} [Pa s/m], c = {f.c:g} [Pa s^2/m^2] give "
                f"a friction mean effective pressure of {fmep:.3g} [bar] at the rated mean piston "
                f"speed {cm:.3g} [m/s]; allowed: {lo:g} <= FMEP <= {hi:g} [bar] (are the "
                "coefficients in Pa, not bar?)")

    def _check_governor_speeds(self) -> None:
        """The governor's speeds (rpm) against the rated speed: catches rad/s and x10 slips."""
        gv = self.governor
        rated = self.geometry.rated_speed_rpm
        checks = (
            ("setpoint_min_rpm", gv.setpoint_min_rpm, 0.05, 1.0),
            ("setpoint_max_rpm", gv.setpoint_max_rpm, 0.5, 1.25),
            ("torque_speed_rpm (first breakpoint)", gv.torque_speed_rpm[0], 0.05, 1.5),
            ("torque_speed_rpm (last breakpoint)", gv.torque_speed_rpm[-1], 0.5, 1.5),
        )
        for name, value, lo, hi in checks:
            if not lo * rated <= value <= hi * rated:
                raise ValueError(
                    f"governor.{name} = {value:g} [rpm] is {value / rated:.3g} x the rated speed "
                    f"geometry.rated_speed_rpm = {rated:g} [rpm]; allowed: {lo:g} .. {hi:g} x "
                    f"rated, i.e. {lo * rated:.4g} <= value <= {hi * rated:.4g} [rpm] (is it in "
                    "rpm, not rad/s?)")

