"""Config of a coupled-simulation scenario: which ship, plant and sea, and how it is run.

A scenario composes the other configs by file name (or inline):

.. code-block:: yaml

    name: head_hs6.5
    ship: ships/ropax.yaml
    seakeeping: seakeeping/ropax.yaml
    propulsion: propulsion/ropax_twin_screw.yaml
    engine: engines/medium_speed_12v51.yaml
    sea_state: seastates/head_hs6.5_tz12.5.yaml
    wave_scale: 1.0          # the seed scales one realisation 1:2 in height
    speed_kn: 24.0           # calm-water speed the governor setpoint is chosen for
    duration: 3600.0         # s
    seed: 1
"""

from __future__ import annotations

from dataclasses import dataclass

from physics.config.base import ConfigError, param
from physics.config.engine import EngineConfig
from physics.config.hull import MeshResolutionConfig, ShipConfig
from physics.config.propulsion import PropulsionConfig
from physics.config.sea import SeaStateConfig, check_steepness
from physics.config.seakeeping import SeakeepingConfig
from physics.constants import KNOT
from physics.limits import MAX_DURATION, SEED_LIMIT

__all__ = ["SetpointRampConfig", "FidelityConfig", "ScenarioConfig", "SIMULATOR_DISCRETISATIONS",
           "MAX_EFFECTIVE_HS", "MAX_DURATION"]

MAX_EFFECTIVE_HS = 20.0
"""Largest significant wave height a scenario may realise, Hs x wave_scale [m] (about the
highest measured in the open ocean, 19 m)."""

SIMULATOR_DISCRETISATIONS = ("wavenumber_grid",)
"""The ``sea_state.discretisation.method`` values a coupled simulation accepts (others are
refused on load: the seakeeping kernels need the sea on an equal wavenumber grid)."""


@dataclass(frozen=True)
class SetpointRampConfig:
    """A governor setpoint ramp (the seed's governor test): from the start speed by a ratio."""

    start_time: float = param(60.0, unit="s", ge=0.0, le=1e5, doc="time the ramp starts")
    ratio: float = param(4.0 / 3.0, unit="-", gt=0.2, le=2.0,
                         doc="final setpoint over the initial one (4/3: +1/3 of the revolutions)")


@dataclass(frozen=True)
class FidelityConfig:
    """Model fidelity: hull mesh resolution, wave components, engine variant, time steps.

    The coupled plant advances the ship's motions by ``motion_dt`` (RK4 or Heun, radiation
    memory sampled at that step) and the propulsion chain in ``propulsion_substeps`` equal
    sub-steps within it (multi-rate; see :mod:`physics.plant.kernels`).
    """

    mesh_scale: float = param(1.0, unit="-", gt=0.1, le=4.0,
                              doc="hull panel resolution relative to the ship config's mesh "
                                  "(or to ``mesh`` where given)")
    mesh: MeshResolutionConfig | None = param(
        None, doc="panel counts of the hull mesh the pressure is integrated on (null: the ship "
                  "config's ``mesh``)")
    n_components: int | None = param(None, unit="-", ge=1, le=2000,
                                     doc="wave components (null: the sea state's own number)")
    engine_model: str | None = param(None, choices=("cycle", "mean_value"),
                                     doc="engine variant (null: the engine config's own)")
    motion_dt: float | None = param(None, unit="s", ge=0.01, le=0.5,
                                    doc="time step of the 6-DoF motions, the coupled plant's "
                                        "outer step (null: the seakeeping config's dt)")
    pressure_quadrature: str | None = param(
        None, choices=("edge_midpoint", "vertex"),
        doc="pressure integration on the hull panels (null: the seakeeping config's "
            "``pressure_quadrature``)")
    pressure_integrations: int | None = param(
        None, choices=(2, 3, 4),
        doc="RK4's pressure integrations per motion step; the stages between take a kept load "
            "moved by the hydrostatic stiffness (null: the seakeeping config's "
            "``integrator.pressure_integrations``)")
    engine_substep: float | None = param(
        None, unit="s", ge=0.001, le=0.05,
        doc="longest sub-step of the mean-value engine's receivers and turbocharger "
            "(Heun's method; null: the engine model's 0.02 s; the cycle engine steps by crank "
            "angle)")
    propulsion_substeps: int = param(1, unit="-", ge=1, le=50,
                                     doc="sub-steps of the propulsion chain (propellers, "
                                         "governors, engines, shafts, battery) per motion step")


@dataclass(frozen=True)
class ScenarioConfig:
    """One coupled simulation: ship, plant, sea, operating point, duration and seed.

    The sea state must use ``discretisation.method: wavenumber_grid`` (see
    :data:`SIMULATOR_DISCRETISATIONS`); any other method is refused on load with a
    :class:`~physics.config.ConfigError` naming ``sea_state.discretisation.method``.
    """

    name: str = param(doc="label of the scenario")
    ship: ShipConfig = param(doc="hull, mass and hydrodynamic database settings")
    seakeeping: SeakeepingConfig = param(doc="6-DoF model settings")
    propulsion: PropulsionConfig = param(doc="propellers, shaft lines, PTO/PTI, battery")
    engine: EngineConfig = param(doc="the two (identical) engines and their governors")
    sea_state: SeaStateConfig = param(doc="irregular sea")
    speed_kn: float = param(unit="kn", gt=0.0, le=30.0,
                            doc="calm-water speed the governor setpoint is chosen for")
    wave_scale: float = param(1.0, unit="-", ge=0.0, le=4.0,
                              doc="factor on the realised amplitudes (same phases, frequencies)")
    duration: float = param(3600.0, unit="s", gt=0.0, le=MAX_DURATION, doc="simulated time")
    seed: int = param(1, unit="-", ge=0, lt=SEED_LIMIT, doc="seed of the wave realisation")
    setpoint_ramp: SetpointRampConfig | None = param(None, doc="governor ramp test (or null)")
    fidelity: FidelityConfig = param(FidelityConfig())
    output_interval: float = param(0.5, unit="s", gt=0.0, le=60.0,
                                   doc="interval of the recorded time histories")
    initial_roll_deg: float = param(0.0, unit="deg", ge=-30.0, le=30.0,
                                    doc="roll angle given to the ship when the waves start (a "
                                        "seed for parametric roll in exact head seas)")

    def _validate(self) -> None:
        # the coupled model's Froude-Krylov and diffraction kernels sum the sea by recurrence
        # over an equal wavenumber grid: the only discretisation the simulator can run
        method = self.sea_state.discretisation.method
        if method not in SIMULATOR_DISCRETISATIONS:
            raise ConfigError(
                f"not an allowed choice for a coupled simulation: got {method!r} [-]; allowed: "
                + ", ".join(repr(m) for m in SIMULATOR_DISCRETISATIONS) + " [-] (the "
                "simulator's wave kernels need the equal wavenumber grid; write "
                "'method: wavenumber_grid' in the sea state's discretisation section)",
                key="sea_state.discretisation.method")
        self._check_sea()
        self._check_propeller_position()
        # the shaft line's engine rating (the propeller's design Reynolds number, the machine
        # sizes) must be the engine's own
        sl, geo = self.propulsion.shaft_line, self.engine.geometry
        for field, value, unit, want in (
                ("propulsion.shaft_line.engine_rated_power", sl.engine_rated_power, "W",
                 geo.rated_power),
                ("propulsion.shaft_line.engine_rated_rpm", sl.engine_rated_rpm, "rpm",
                 geo.rated_speed_rpm)):
            if abs(value / want - 1.0) > 0.005:
                raise ValueError(f"{field} = {value:g} [{unit}] differs from the engine config's "
                                 f"{want:g} [{unit}]; allowed: within 0.5 % of it")

    def _check_sea(self) -> None:
        """The sea as realised (Hs x wave_scale): bounded, and not beyond breaking."""
        hs = self.sea_state.hs * self.wave_scale
        if hs > MAX_EFFECTIVE_HS:
            raise ConfigError(f"sea_state.hs x wave_scale = {self.sea_state.hs:g} x "
                             f"{self.wave_scale:g} = {hs:g} m; allowed: <= {MAX_EFFECTIVE_HS:g} m "
                              "(the highest seas measured)", key="wave_scale")
        if self.wave_scale != 1.0:
            try:
                check_steepness(hs, self.sea_state.peak_period, "sea_state.hs x wave_scale")
            except ValueError as exc:
                raise ConfigError(str(exc), key="wave_scale") from None

    def _check_propeller_position(self) -> None:
        """The port hub inside the hull's box: aft body, within the beam, below the waterline."""
        hull, m = self.ship.hull, self.ship.mass
        p = self.propulsion.propeller
        x, y, z = p.position
        hx, hy, hz = x + m.lcg, y + m.tcg, z + m.vcg          # hull frame
        box = ((-0.55 * hull.lpp, 0.0, "x + lcg"), (0.0, 0.5 * hull.beam, "y + tcg"),
               (-0.5 * p.diameter, hull.draft, "z + vcg"))
        for value, (lo, hi, what) in zip((hx, hy, hz), box, strict=True):
            if not lo <= value <= hi:
                raise ConfigError(
                    f"{list(p.position)} m puts the port hub at "
                    f"{what} = {value:.2f} m in the hull frame (x from midships, y to port, z "
                    f"above the keel); allowed: {lo:.2f} <= {what} <= {hi:.2f} m (the aft half "
                    "of the hull, inside the beam, below the design waterline and at most half "
                    "a diameter below the keel)", key="propulsion.propeller.position")

    @property
    def speed(self) -> float:
        """Calm-water speed of the setpoint [m/s]."""
        return self.speed_kn * KNOT
