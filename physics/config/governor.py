"""Config section of the engine governor: PI gains, limiters and the setpoint rate limiter."""

from __future__ import annotations

from dataclasses import dataclass

from physics.config.base import param

__all__ = ["GovernorConfig"]


@dataclass(frozen=True)
class GovernorConfig:
    """PI speed governor with anti-windup, smoke limiter, torque limiter and setpoint ramp.

    The output is the fuel rack [-], the share of ``fuel.full_rack_fuel`` injected per cylinder
    and cycle. The speed error is normalised by the rated speed, so ``kp`` is rack per unit
    relative speed error and ``ki`` the same per second. The gains of the packaged engine come
    from ``shipsim engine tune`` (Ziegler-Nichols from a fuel-rack step, then refined).

    Speeds are in rpm (at most 4,000) and charge-air pressures in bar absolute (at most 12);
    inside an engine config the setpoints and torque-limiter speeds are also checked against
    the engine's rated speed (:class:`physics.config.engine.EngineConfig`).
    """

    kp: float = param(unit="-", gt=0.0, le=1000.0,
                      doc="proportional gain, rack per unit relative speed error (> 0)")
    ki: float = param(unit="1/s", gt=0.0, le=1000.0,
                      doc="integral gain, rack per unit relative speed error per second (> 0)")
    setpoint_rate_rpm_per_s: float = param(0.75, unit="rpm/s", gt=0.0, le=100.0,
                                           doc="setpoint rate limiter")
    setpoint_min_rpm: float = param(150.0, unit="rpm", gt=0.0, le=4000.0,
                                    doc="lowest speed setpoint")
    setpoint_max_rpm: float = param(540.0, unit="rpm", gt=0.0, le=4000.0,
                                    doc="highest speed setpoint")
    rack_min: float = param(0.0, unit="-", ge=0.0, le=1.0, doc="lowest rack")
    rack_max: float = param(1.0, unit="-", gt=0.0, le=1.5, doc="mechanical rack stop")
    smoke_charge_air_bar: tuple[float, ...] = param(
        (1.0, 1.5, 2.0, 2.5, 3.5, 4.5), unit="bar", gt=0.0, le=12.0,
        doc="smoke limiter breakpoints: absolute charge-air pressure (bar, not Pa)")
    smoke_max_rack: tuple[float, ...] = param(
        (0.5, 0.63, 0.76, 0.88, 1.01, 1.1), unit="-", gt=0.0, le=2.0,
        doc="smoke limiter: highest rack at each breakpoint")
    torque_speed_rpm: tuple[float, ...] = param(
        (150.0, 300.0, 400.0, 450.0, 514.0, 560.0), unit="rpm", gt=0.0, le=4000.0,
        doc="torque limiter breakpoints: crankshaft speed (rpm, not rad/s)")
    torque_max_rack: tuple[float, ...] = param(
        (0.45, 0.75, 0.95, 1.0, 1.0, 1.0), unit="-", gt=0.0, le=2.0,
        doc="torque limiter: highest rack at each breakpoint")

    def _validate(self) -> None:
        for xs, ys, name in ((self.smoke_charge_air_bar, self.smoke_max_rack, "smoke"),
                             (self.torque_speed_rpm, self.torque_max_rack, "torque")):
            if len(xs) != len(ys) or not 2 <= len(xs) <= 8:
                raise ValueError(f"{name} limiter: breakpoints and values must be lists of the "
                                 f"same length, 2 to 8; got {len(xs)} and {len(ys)}")
            if any(b <= a for a, b in zip(xs, xs[1:], strict=False)):
                raise ValueError(f"{name} limiter breakpoints must increase; got {list(xs)}")
        if self.setpoint_max_rpm <= self.setpoint_min_rpm:
            raise ValueError(f"setpoint_max_rpm = {self.setpoint_max_rpm} [rpm] must exceed "
                             f"setpoint_min_rpm = {self.setpoint_min_rpm} [rpm]")
        if self.rack_max <= self.rack_min:
            raise ValueError(f"rack_max = {self.rack_max} [-] must exceed rack_min = "
                             f"{self.rack_min} [-]")
