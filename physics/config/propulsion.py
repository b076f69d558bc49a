"""Config sections of the propulsion plant: propellers, shaft lines, shaft machines, battery.

The reference plant (``configs/propulsion/ropax_twin_screw.yaml``) is a twin-screw ro-pax ferry
with two 12 MW medium-speed engines driving fixed-pitch Wageningen B4-70 screws through reduction
gears, a PTO/PTI machine on each gearbox and one battery on the common DC bus. Both sides share
one section of each kind; the starboard propeller is the port one mirrored (y -> -y).
"""

from __future__ import annotations

from dataclasses import dataclass

from physics.config.base import param
from physics.constants import KNOT, KWH, RHO_SEAWATER, RPM

__all__ = [
    "VentilationConfig", "PropellerConfig", "ShaftLineConfig", "ShaftMachineConfig",
    "BatteryConfig", "HotelLoadConfig", "PropulsionConfig",
]

@dataclass(frozen=True, kw_only=True)
class VentilationConfig:
    """Ventilation and emergence losses (see :mod:`physics.propeller.ventilation`)."""

    onset_h_over_r: float = param(1.5, unit="-", ge=0.0, le=3.0,
                                  doc="relative submergence h/R below which ventilation starts")
    width_h_over_r: float = param(1.0, unit="-", gt=0.0, le=3.0,
                                  doc="h/R interval over which ventilation becomes full")
    torque_exponent: float = param(0.85, unit="-", gt=0.0, le=1.0,
                                   doc="m in beta_qv = beta_tv^m (0.85 for open propellers)")


@dataclass(frozen=True, kw_only=True)
class PropellerConfig:
    """A fixed-pitch Wageningen B-series screw behind the hull (port one; starboard mirrored)."""

    diameter: float = param(unit="m", gt=0.0, le=15.0, doc="propeller diameter D")
    blades: int = param(unit="-", ge=2, le=7, doc="number of blades Z")
    area_ratio: float = param(unit="-", ge=0.30, le=1.05,
                              doc="expanded blade area ratio AE/A0 (B-series envelope; also "
                                  "within the tested span of the blade number, see _validate)")
    pitch_ratio: float = param(unit="-", ge=0.5, le=1.4, doc="pitch ratio P/D (B-series range)")
    wake_fraction: float = param(unit="-", ge=0.0, lt=0.6, doc="Taylor wake fraction w")
    thrust_deduction: float = param(unit="-", ge=0.0, lt=0.6, doc="thrust deduction fraction t")
    # tuple[float, ...] (length checked in _validate): the base framework's fixed-length tuple
    # conversion swaps value and type (reported to the integrator)
    position: tuple[float, ...] = param(
        unit="m", doc="port propeller hub relative to the CG, body frame (x fwd, y port, z up)")
    design_speed_kn: float = param(unit="kn", gt=0.0, le=60.0,
                                   doc="ship speed of the design point (Reynolds number)")
    reynolds_correction: bool = param(True, doc="apply the Oosterveld & van Oossanen Reynolds "
                                                "correction at the design point's Re (which "
                                                "must lie in 2e6..2e9: set false for a small "
                                                "or slow screw)")
    water_density: float = param(RHO_SEAWATER, unit="kg/m^3", ge=990.0, le=1050.0, doc="sea water")
    kinematic_viscosity: float = param(1.19e-6, unit="m^2/s", gt=0.0, le=2.0e-6,
                                       doc="sea water at 15 degC (ITTC 7.5-02-01-03)")
    inertia: float = param(unit="kg m^2", gt=0.0, doc="polar moment of inertia of the dry screw")
    entrained_water_fraction: float = param(
        0.25, unit="-", ge=0.0, le=1.0,
        doc="entrained-water polar inertia as a fraction of the dry screw's (typ. 0.1-0.3)")
    ventilation: VentilationConfig = param(VentilationConfig())

    def _validate(self) -> None:
        if len(self.position) != 3:
            raise ValueError(f"position = {list(self.position)!r} [m] must hold 3 values "
                             "(x, y, z relative to the CG)")
        # the B-series was tested on a blade-number x area-ratio matrix, not the full rectangle
        # (imported here: physics.propeller imports this module)
        from physics.propeller.wageningen_data import SERIES_AREA_RATIO_BY_BLADES

        lo, hi = SERIES_AREA_RATIO_BY_BLADES[self.blades]
        if not lo <= self.area_ratio <= hi:
            raise ValueError(
                f"area_ratio = {self.area_ratio!r} [-] is outside the tested Wageningen "
                f"B{self.blades}-series for blades = {self.blades}: allowed {lo:g} <= "
                f"area_ratio <= {hi:g} [-]")

    @property
    def design_speed(self) -> float:
        """Ship speed of the design point [m/s]."""
        return self.design_speed_kn * KNOT

    @property
    def radius(self) -> float:
        """Propeller radius R [m]."""
        return 0.5 * self.diameter

    @property
    def position_starboard(self) -> tuple[float, float, float]:
        """Starboard hub relative to the CG (port mirrored) [m]."""
        x, y, z = self.position
        return (x, -y, z)


@dataclass(frozen=True, kw_only=True)
class ShaftLineConfig:
    """One shaft line: engine, reduction gear, shaft and propeller (inertias, losses, ratio)."""

    engine_rated_power: float = param(unit="W", gt=0.0, doc="engine MCR power")
    engine_rated_rpm: float = param(unit="rpm", gt=0.0, le=3000.0, doc="engine speed at MCR")
    gear_ratio: float = param(unit="-", ge=1.0, le=20.0, doc="engine speed / propeller speed")
    gear_efficiency: float = param(0.985, unit="-", gt=0.8, le=1.0,
                                   doc="reduction gear efficiency (torque ratio, ahead power)")
    engine_inertia: float = param(unit="kg m^2", gt=0.0,
                                  doc="engine crank train and flywheel, at engine speed")
    gear_input_inertia: float = param(unit="kg m^2", ge=0.0,
                                      doc="gearbox input side incl. couplings, at engine speed")
    gear_output_inertia: float = param(unit="kg m^2", ge=0.0,
                                       doc="gearbox output wheel, at propeller speed")
    shaft_inertia: float = param(unit="kg m^2", ge=0.0,
                                 doc="intermediate and propeller shafts, at propeller speed")
    friction_coulomb: float = param(unit="N m", ge=0.0,
                                    doc="bearing and stern-tube friction torque (Coulomb)")
    friction_viscous: float = param(unit="N m s/rad", ge=0.0,
                                    doc="viscous friction coefficient on the propeller shaft")
    friction_smoothing_speed: float = param(0.5, unit="rad/s", gt=0.0,
                                            doc="speed over which the Coulomb term reaches "
                                                "tanh(1) of its value (smooth through 0)")

    @property
    def engine_rated_speed(self) -> float:
        """Engine speed at MCR [rad/s]."""
        return self.engine_rated_rpm * RPM

    @property
    def propeller_rated_rpm(self) -> float:
        """Propeller speed at engine MCR [rpm]."""
        return self.engine_rated_rpm / self.gear_ratio


@dataclass(frozen=True, kw_only=True)
class ShaftMachineConfig:
    """PTO/PTI machine on the gearbox of one shaft line (motor = PTI, generator = PTO)."""

    rated_power: float = param(unit="W", gt=0.0, doc="continuous power limit, both directions")
    rated_torque: float = param(unit="N m", gt=0.0, doc="torque limit at the machine shaft")
    rotor_inertia: float = param(unit="kg m^2", ge=0.0, doc="rotor inertia at machine speed")
    speed_ratio: float = param(unit="-", gt=0.0, le=20.0,
                               doc="machine speed / engine speed (PTO/PTI gear step-up)")
    min_speed_rpm: float = param(unit="rpm", ge=0.0, doc="machine speed below which it gives "
                                                          "no torque (converter limit)")
    full_torque_speed_rpm: float = param(unit="rpm", gt=0.0,
                                         doc="machine speed from which full torque is available; "
                                             "linear ramp above min_speed_rpm")
    efficiency_motor: float = param(0.95, unit="-", gt=0.5, le=1.0,
                                    doc="electric-to-shaft efficiency in PTI mode (incl. drive)")
    efficiency_generator: float = param(0.95, unit="-", gt=0.5, le=1.0,
                                        doc="shaft-to-electric efficiency, PTO mode (incl. drive)")

    def _validate(self) -> None:
        if not self.full_torque_speed_rpm > self.min_speed_rpm:
            raise ValueError(
                f"full_torque_speed_rpm = {self.full_torque_speed_rpm!r} [rpm] must be greater "
                f"than min_speed_rpm = {self.min_speed_rpm!r} [rpm]")


@dataclass(frozen=True, kw_only=True)
class BatteryConfig:
    """Battery on the DC bus: capacity, open-circuit voltage, internal resistance, limits."""

    capacity_kwh: float = param(unit="kWh", gt=0.0, le=1.0e5,
                                doc="stored energy between SOC 0 and 1 (open-circuit)")
    voltage_empty: float = param(unit="V", gt=0.0, doc="open-circuit voltage at SOC = 0")
    voltage_full: float = param(unit="V", gt=0.0, doc="open-circuit voltage at SOC = 1")
    internal_resistance: float = param(unit="ohm", gt=0.0, doc="pack internal resistance")
    max_charge_power: float = param(unit="W", gt=0.0, doc="terminal power limit, charging")
    max_discharge_power: float = param(unit="W", gt=0.0, doc="terminal power limit, discharging")
    soc_min: float = param(0.2, unit="-", ge=0.0, lt=1.0, doc="lowest allowed state of charge")
    soc_max: float = param(0.9, unit="-", gt=0.0, le=1.0, doc="highest allowed state of charge")
    soc_band: float = param(0.02, unit="-", gt=0.0, le=0.2,
                            doc="SOC band inside each limit over which the power limit ramps "
                                "to zero (smooth curtailment)")
    initial_soc: float = param(0.6, unit="-", ge=0.0, le=1.0, doc="state of charge at start")

    def _validate(self) -> None:
        if not self.soc_min < self.soc_max:
            raise ValueError(
                f"soc_min = {self.soc_min!r} [-] must be below soc_max = {self.soc_max!r} [-] "
                "(allowed: 0 <= soc_min < soc_max <= 1)")
        if not 2.0 * self.soc_band < self.soc_max - self.soc_min:
            raise ValueError(
                f"soc_band = {self.soc_band!r} [-] must be below half of soc_max - soc_min = "
                f"{self.soc_max - self.soc_min:g} [-]")
        if not self.soc_min <= self.initial_soc <= self.soc_max:
            raise ValueError(
                f"initial_soc = {self.initial_soc!r} [-] is outside soc_min <= initial_soc <= "
                f"soc_max = {self.soc_min:g} .. {self.soc_max:g} [-]")
        if not self.voltage_full >= self.voltage_empty:
            raise ValueError(
                f"voltage_full = {self.voltage_full!r} [V] must not be below voltage_empty = "
                f"{self.voltage_empty!r} [V]")

    @property
    def capacity(self) -> float:
        """Stored energy between SOC 0 and 1 [J]."""
        return self.capacity_kwh * KWH

    @property
    def charge_capacity(self) -> float:
        """Charge between SOC 0 and 1 [C]: capacity / mean open-circuit voltage."""
        return self.capacity / (0.5 * (self.voltage_empty + self.voltage_full))


@dataclass(frozen=True, kw_only=True)
class HotelLoadConfig:
    """The ship's hotel (service) load on the DC bus."""

    power: float = param(0.0, unit="W", ge=0.0, doc="electric hotel load")
    through_pto: bool = param(False, doc="the shaft machines add generator torque to supply it "
                                         "(split equally); otherwise the battery supplies it")


@dataclass(frozen=True, kw_only=True)
class PropulsionConfig:
    """Twin-screw propulsion plant: two identical shaft lines, one battery, a hotel load."""

    propeller: PropellerConfig = param(doc="port propeller (starboard mirrored)")
    shaft_line: ShaftLineConfig = param(doc="each shaft line")
    machine: ShaftMachineConfig = param(doc="each PTO/PTI machine")
    battery: BatteryConfig = param(doc="the battery on the common bus")
    hotel: HotelLoadConfig = param(HotelLoadConfig())
