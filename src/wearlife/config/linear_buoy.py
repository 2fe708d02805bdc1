"""Schema of the ``linear_buoy`` case: a stand-in per-sea-state model for long-term sweeps.

A 1-DOF heaving buoy in the frequency domain (constant coefficients, or the hemisphere of
Yang, Hals & Moan
with frequency-dependent ones), the
PTO piston rigidly tied to it, a seal whose contact pressure is a preload plus a share of the
sealed (PTO) pressure. A cheap stand-in for the ``wec`` time-domain case in sweeps, and with the
hemisphere coefficients a frequency-domain cross-check of the ``wec_linear`` time-domain case;
it shares ``[wear]``, ``[long_term]`` and ``[reliability]`` with ``wec``.
"""

from __future__ import annotations

from typing import Literal, Self

from pydantic import Field, model_validator

from wearlife.config.base import CaseMeta, Model, NonNegativeFloat, PositiveFloat
from wearlife.config.long_term import LongTermSection, ReliabilitySection

KIND: Literal["linear_buoy"] = "linear_buoy"


class BuoySection(Model):
    """``[buoy]``: linear heave coefficients, constant in frequency or the paper's hemisphere.

    Either ``radius`` (the frequency-dependent A(omega), B(omega), F(omega) of the shipped
    hemisphere table, the same as the ``wec_linear`` and ``wec`` cases use) or the constants
    ``added_mass``, ``radiation_damping``, ``stiffness`` (with ``excitation_depth``).
    """

    radius: PositiveFloat | None = Field(
        None, description="hemisphere radius r: coefficients from the shipped table [m]"
    )
    mass: PositiveFloat | None = Field(
        None, description="buoy mass M [kg]; with radius, default rho 2/3 pi r^3"
    )
    added_mass: NonNegativeFloat | None = Field(None, description="heave added mass m_a [kg]")
    radiation_damping: NonNegativeFloat | None = Field(
        None, description="heave radiation damping B [N s/m]"
    )
    stiffness: PositiveFloat | None = Field(
        None, description="hydrostatic stiffness C = rho g A_wp [N/m]"
    )
    pto_damping: NonNegativeFloat = Field(description="linear PTO damping B_pto [N s/m]")
    excitation_depth: NonNegativeFloat | None = Field(
        None,
        description="Froude-Krylov depth d of the excitation F/a = C exp(-omega^2 d / g), "
        "default 0 [m]",
    )

    @model_validator(mode="after")
    def _one_source(self) -> Self:
        constants = ("added_mass", "radiation_damping", "stiffness", "excitation_depth")
        if self.radius is not None:
            given = [k for k in constants if getattr(self, k) is not None]
            if given:
                raise ValueError(f"give radius [m] or {', '.join(given)}, not both")
        else:
            missing = [k for k in ("mass", *constants[:3]) if getattr(self, k) is None]
            if missing:
                raise ValueError(f"without radius [m], give {', '.join(missing)}")
        return self


class SpectrumSection(Model):
    """``[spectrum]``: frequency grid and how the mean sliding speed is estimated."""

    omega_min: PositiveFloat = Field(0.25, description="lowest angular frequency [rad/s]")
    omega_max: PositiveFloat = Field(2.25, description="highest angular frequency [rad/s]")
    n_omega: int = Field(200, ge=10, description="number of frequencies (harmonics) [-]")
    method: Literal["spectral", "realisation"] = Field(
        "spectral",
        description="spectral: mean|v| = sigma_v sqrt(2/pi); realisation: turning points of a "
        "seeded random-phase record [-]",
    )
    duration: PositiveFloat = Field(1500.0, description="length of a realisation [s]")
    time_step: PositiveFloat = Field(0.1, description="sample interval of a realisation [s]")
    window: tuple[float, float] = Field(
        (200.0, 1400.0), description="statistics window of a realisation [s]"
    )

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if not self.omega_max > self.omega_min:
            raise ValueError("omega_max must be > omega_min [rad/s]")
        if not 0.0 <= self.window[0] < self.window[1] <= self.duration:
            raise ValueError("window must satisfy 0 <= start < stop <= duration [s]")
        return self


class SealSection(Model):
    """``[seal]``: contact pressure p = p_pre + c * P_sealed, P_sealed = |F_pto| / A_piston."""

    preload_pressure: PositiveFloat = Field(description="contact pressure from squeeze p_pre [Pa]")
    pressure_coefficient: NonNegativeFloat = Field(
        description="contact pressure per sealed pressure c [-]"
    )
    piston_area: PositiveFloat = Field(description="PTO piston area A_piston [m^2]")


class WearSection(Model):
    """``[wear]``: Archard coefficient and the wear limit."""

    wear_coefficient: PositiveFloat = Field(description="Archard wear coefficient K [m^2/N]")
    allowed_wear: PositiveFloat = Field(description="allowed wear depth Delta h [m]")
    running_in_hours: NonNegativeFloat = Field(0.0, description="end of running-in t0 [h]")
    amplitude_threshold: NonNegativeFloat = Field(
        1e-4, description="turning-point hysteresis of a realisation [m]"
    )


class SeaStateSection(Model):
    """``[sea_state]``: the single sea state ``wearlife run`` computes."""

    hs: PositiveFloat = Field(description="significant wave height [m]")
    period: PositiveFloat = Field(description="characteristic period [s]")
    period_kind: Literal["Tp", "Tz", "T1", "Te"] = Field("Tz", description="kind of period [-]")


class LinearBuoyCase(Model):
    """A ``linear_buoy`` case file."""

    case: CaseMeta
    buoy: BuoySection
    seal: SealSection
    wear: WearSection
    sea_state: SeaStateSection
    spectrum: SpectrumSection = Field(default_factory=SpectrumSection)
    long_term: LongTermSection = Field(default_factory=LongTermSection)
    reliability: ReliabilitySection | None = None

    @model_validator(mode="after")
    def _kind(self) -> Self:
        if self.case.kind != KIND:
            raise ValueError(f"case.kind must be {KIND!r} for this schema")
        return self
