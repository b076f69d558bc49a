"""Config sections of the sea: the wave spectrum, its directional spreading and discretisation."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

from physics.config.base import param
from physics.constants import G

__all__ = ["SpreadingConfig", "WaveDiscretisationConfig", "SeaStateConfig", "wave_steepness",
           "observed_steepness_limit", "check_steepness", "BREAKING_STEEPNESS"]

BREAKING_STEEPNESS = 1.0 / 7.0
"""Hs / Lp above which a sea state is refused: the breaking limit H / L of a regular wave
(Michell); a real sea's significant steepness stays far below it."""


def wave_steepness(hs: float, tp: float) -> float:
    """Significant steepness Hs / Lp [-], Lp = g Tp^2 / (2 pi) the deep-water peak wavelength."""
    return hs * 2.0 * math.pi / (G * tp * tp)


def observed_steepness_limit(tp: float) -> float:
    """The highest Hs / Lp observed in the open ocean at peak period ``tp`` [s] [-].

    DNV-RP-C205 (3.5.5.4): 1/15 for Tp <= 8 s, 1/25 for Tp >= 15 s, linear in Tp between.
    """
    if tp <= 8.0:
        return 1.0 / 15.0
    if tp >= 15.0:
        return 1.0 / 25.0
    return 1.0 / 15.0 + (tp - 8.0) / 7.0 * (1.0 / 25.0 - 1.0 / 15.0)


def check_steepness(hs: float, tp: float, what: str = "sea_state") -> None:
    """Refuse a sea steeper than :data:`BREAKING_STEEPNESS`; warn above the observed limit.

    Raises
    ------
    ValueError
        Naming ``what``, Hs [m], Tp [s], the steepness and the limit.
    """
    if hs <= 0.0:
        return
    s = wave_steepness(hs, tp)
    if s > BREAKING_STEEPNESS:
        raise ValueError(f"{what}: Hs = {hs:g} m at Tp = {tp:.3g} s is a steepness Hs/Lp = "
                         f"{s:.3f}, beyond the breaking limit {BREAKING_STEEPNESS:.3f} (1/7): no "
                         "such sea exists; allowed: Hs/Lp <= 1/7 (open-ocean seas stay below "
                         f"{observed_steepness_limit(tp):.3f} at this Tp)")
    limit = observed_steepness_limit(tp)
    if s > limit:
        warnings.warn(f"{what}: Hs = {hs:g} m at Tp = {tp:.3g} s has Hs/Lp = {s:.3f}, steeper "
                      f"than open-ocean seas get at this Tp ({limit:.3f}, DNV-RP-C205); linear "
                      "wave kinematics are doubtful there", UserWarning, stacklevel=3)


@dataclass(frozen=True)
class SpreadingConfig:
    """Short-crested sea: cos-2s directional spreading about the mean heading."""

    s: float = param(10.0, unit="-", gt=0.0, le=200.0,
                     doc="spreading exponent s of D(theta) ~ cos^(2s)((theta - theta0) / 2)")


@dataclass(frozen=True)
class WaveDiscretisationConfig:
    """How the continuous spectrum is turned into a finite sum of regular components.

    ``method`` (both are honoured by :func:`physics.waves.realise`; details in
    :mod:`physics.waves.realisation`):

    ``random_in_bins``
        N bins of equal width in log(omega) over the range holding ``energy_fraction`` of m0
        (its upper end raised to hold ``m2_fraction`` of m2), one frequency drawn uniformly
        inside each bin, each amplitude from the bin's mean spectral density: the
        discretisation for wave statistics (``shipsim waves``, :mod:`physics.waves` used
        directly). The coupled simulator refuses it.
    ``wavenumber_grid``
        Wavenumbers on an equal grid k_j = j dk over the m0 range (``m2_fraction`` is not
        applied), omega_j from the dispersion relation: the grid the seakeeping model's
        Froude-Krylov and diffraction kernels sum by recurrence, and so the only method a
        coupled simulation (:class:`physics.config.scenario.ScenarioConfig`, the simulator and the
        environments) accepts; the shipped long-crested sea states use it.
    """

    n_components: int = param(100, unit="-", ge=1, le=5000, doc="number of wave components")
    method: str = param(
        "random_in_bins", choices=("random_in_bins", "wavenumber_grid"),
        doc="frequencies drawn at random inside equal log-frequency bins (statistics), or "
            "wavenumbers on an equal grid k_j = j dk (the coupled simulator's only method: "
            "fast recurrence in the force kernels)",
    )
    energy_fraction: float = param(0.995, unit="-", ge=0.9, lt=1.0,
                                   doc="share of the spectral energy m0 the frequency range holds")
    m2_fraction: float | None = param(
        0.98, unit="-", ge=0.5, lt=1.0,
        doc="share of the second moment m2 the range also holds (raises the upper bound so "
            "that Tz is reproduced; random_in_bins only, not applied by wavenumber_grid; "
            "null = m0 criterion alone)",
    )


@dataclass(frozen=True)
class SeaStateConfig:
    """An irregular sea state: JONSWAP spectrum, heading, spreading and discretisation.

    Exactly one of ``tz`` (mean zero-upcrossing period) and ``tp`` (peak period) is given; the
    other follows from the spectral moments of the actual spectral shape
    (:func:`physics.waves.spectrum.period_ratios`). ``hs = 0`` is still water.
    """

    hs: float = param(unit="m", ge=0.0, le=30.0, doc="significant wave height Hs = 4 sqrt(m0)")
    tz: float | None = param(None, unit="s", gt=0.0, le=40.0,
                             doc="mean zero-upcrossing period Tz = 2 pi sqrt(m0 / m2)")
    tp: float | None = param(None, unit="s", gt=0.0, le=40.0, doc="peak period")
    gamma: float = param(3.3, unit="-", ge=1.0, le=20.0,
                         doc="JONSWAP peak enhancement factor (1 = Pierson-Moskowitz)")
    sigma_a: float = param(0.07, unit="-", gt=0.0, le=0.5, doc="peak width below the peak")
    sigma_b: float = param(0.09, unit="-", gt=0.0, le=0.5, doc="peak width above the peak")
    heading_deg: float = param(180.0, unit="deg", ge=-360.0, le=360.0,
                               doc="mean wave heading relative to the course (180 = head seas)")
    depth: float | None = param(None, unit="m", gt=0.0,
                                doc="water depth (null = deep water); finite depths are for "
                                    "physics.waves alone: the seakeeping model (and so the "
                                    "coupled simulator) is deep-water only and refuses them")
    spreading: SpreadingConfig | None = param(None, doc="short-crested spreading (null = long-"
                                                          "crested)")
    discretisation: WaveDiscretisationConfig = param(WaveDiscretisationConfig())

    def _validate(self) -> None:
        if (self.tz is None) == (self.tp is None):
            raise ValueError(
                "give exactly one of 'tz' and 'tp' [s]; got "
                f"tz={self.tz!r}, tp={self.tp!r}"
            )
        check_steepness(self.hs, self.peak_period)

    @property
    def peak_period(self) -> float:
        """Peak period Tp [s] (given, or from ``tz`` and the spectral shape)."""
        if self.tp is not None:
            return self.tp
        from physics.waves.spectrum import period_ratios

        return self.tz * period_ratios(self.gamma, self.sigma_a, self.sigma_b)["tp_over_tz"]

    @property
    def heading(self) -> float:
        """Mean wave heading [rad] (pi = head seas)."""
        return math.radians(self.heading_deg)
