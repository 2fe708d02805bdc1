"""Schema of the ``diesel`` case: the fire ring of a Diesel over one cycle at several speeds.

All values SI (temperatures in K, angles in rad, pressures absolute in Pa). The MSU thesis Table 1
gives several quantities in mm, mm^2, mm^3 and degC; the bundled ``examples/diesel_12l.toml``
carries them converted, with the source of each.
"""

from __future__ import annotations

import math
from typing import Literal, Self

from pydantic import Field, model_validator

from wearlife.config.base import CaseMeta, Model, NonNegativeFloat, PositiveFloat, Probability
from wearlife.config.running_in import RunningInWearSection
from wearlife.constants import P_ATM

#: Plausible mean piston speed 2 s N / 60 [m/s]: 8-15 m/s at rated speed for engines of all
#: sizes (Heywood 1988, Sec. 2.2), idle and cranking above 2; the bundled case runs 6.4-11.2.
MEAN_PISTON_SPEED_RANGE = (2.0, 20.0)
#: Coarsest crank-angle step [rad] (2 deg, 360 samples per cycle): at least 30 steps across
#: the 60 deg Wiebe combustion; the bundled case's peak pressure and IMEP then stay within
#: 0.5 % of the fit targets, while at the old bound (90 deg) the peak was missed by -25 %.
MAX_CRANK_ANGLE_STEP = math.radians(2.0)


class EngineSection(Model):
    """``[engine]``: crank geometry and operating speeds."""

    bore: PositiveFloat = Field(description="cylinder bore B [m]")
    stroke: PositiveFloat = Field(description="piston stroke K [m]")
    conrod_length: PositiveFloat = Field(description="connecting-rod length L [m]")
    compression_ratio: float = Field(gt=1.0, lt=40.0, description="compression ratio r_c [-]")
    cylinders: int = Field(6, ge=1, description="number of cylinders [-]")
    deck_to_tdc: NonNegativeFloat = Field(description="deck to piston crown at TDC [m]")
    mechanical_efficiency: Probability = Field(0.9, description="eta_m, BMEP/IMEP [-]")
    speeds_rpm: list[PositiveFloat] = Field(min_length=1, description="crank speeds [rev/min]")


class PressureSection(Model):
    """``[pressure]``: cylinder pressure, fitted to targets or read from measured traces."""

    peak_pressure: list[PositiveFloat] | None = Field(
        None, description="target peak cylinder pressure per speed [Pa]"
    )
    imep: list[PositiveFloat] | None = Field(None, description="target IMEP per speed [Pa]")
    traces: list[str] | None = Field(
        None,
        description="CSV trace per speed, header crank_angle_deg|rad, pressure_Pa|kPa|bar",
    )
    polytropic_exponent: float = Field(1.35, gt=1.0, lt=1.7, description="exponent n [-]")
    combustion_duration: PositiveFloat = Field(
        math.radians(60.0), description="Wiebe combustion duration [rad]"
    )
    intake_pressure: PositiveFloat = Field(P_ATM, description="intake manifold pressure [Pa]")
    exhaust_pressure: PositiveFloat = Field(P_ATM, description="exhaust manifold pressure [Pa]")

    @model_validator(mode="after")
    def _one_source(self) -> Self:
        fitted = self.peak_pressure is not None or self.imep is not None
        if fitted == (self.traces is not None):
            raise ValueError("give either peak_pressure and imep [Pa] or traces, not both")
        if fitted and (self.peak_pressure is None or self.imep is None):
            raise ValueError("peak_pressure and imep [Pa] go together")
        return self


class TemperatureSection(Model):
    """``[temperatures]``: liner and gas temperatures [K]."""

    liner_depths: list[NonNegativeFloat] = Field(
        min_length=1, description="depths below the deck of the liner readings [m]"
    )
    liner: list[PositiveFloat] = Field(min_length=1, description="liner temperatures [K]")
    cylinder_gas: PositiveFloat = Field(description="gas entering the top-ring gap T1 [K]")
    second_land: PositiveFloat = Field(description="gas between rings 1 and 2, T2 [K]")
    third_land: PositiveFloat = Field(description="gas between rings 2 and 3, T3 [K]")
    crankcase: PositiveFloat = Field(description="crankcase gas T4 [K]")

    @model_validator(mode="after")
    def _pairs(self) -> Self:
        if len(self.liner) != len(self.liner_depths):
            raise ValueError("one liner temperature [K] per depth [m]")
        return self


class RingPackSection(Model):
    """``[ring_pack]``: orifice-volume model of the gaps and inter-ring volumes."""

    gap_areas: tuple[PositiveFloat, PositiveFloat, PositiveFloat] = Field(
        description="gap areas of rings 1, 2, 3 [m^2]"
    )
    volumes: tuple[PositiveFloat, PositiveFloat] = Field(
        description="volumes between rings 1-2 and 2-3 [m^3]"
    )
    discharge_coefficient: float = Field(0.65, gt=0.0, le=1.0, description="C_d [-]")
    gamma: float = Field(1.3, gt=1.0, lt=1.7, description="ratio of specific heats [-]")
    crankcase_pressure: PositiveFloat = Field(P_ATM, description="crankcase pressure P4 [Pa]")


class FireRingSection(Model):
    """``[fire_ring]``: the top compression ring."""

    height: PositiveFloat = Field(description="axial height (Table 1 'thickness') T_r [m]")
    radial_width: PositiveFloat = Field(description="radial width W_r [m]")
    mass: PositiveFloat = Field(description="ring mass [kg]")
    diametral_tension: PositiveFloat = Field(description="diametral tension F_t [N]")
    location_below_crown: NonNegativeFloat = Field(description="top of ring below crown [m]")
    side_clearance: PositiveFloat = Field(description="groove side clearance [m]")
    crown_height: NonNegativeFloat = Field(description="parabolic crown height [m]")
    crown_offset: float = Field(0.0, description="crown offset from mid-face, down + [m]")
    roughness: PositiveFloat = Field(description="ring face RMS roughness [m]")


class LubricationSection(Model):
    """``[lubrication]``: oil, liner roughness and the mixed-friction law."""

    oil: str = Field("SAE30", description="SAE grade of the MSU thesis Table 2 (Vogel constants)")
    bore_roughness: PositiveFloat = Field(description="liner RMS roughness [m]")
    boundary_friction_coefficient: PositiveFloat = Field(0.1, description="f_b [-]")
    lambda_boundary: PositiveFloat = Field(1.0, description="boundary below this h/sigma [-]")
    lambda_hydrodynamic: PositiveFloat = Field(5.0, description="hydrodynamic above [-]")
    cavitation_pressure: NonNegativeFloat = Field(P_ATM, description="film rupture [Pa]")
    asperity_modulus: PositiveFloat | None = Field(
        None, description="composite modulus E' of the Greenwood-Tripp contact [Pa]"
    )
    # -- friction law of the ring (tribology.mixed_friction) --
    friction_model: Literal["thesis", "load_sharing"] = Field(
        "thesis",
        description="thesis: f_b on the whole radial load, blended in lambda (thesis eq. 4.26); "
        "load_sharing: f_b on the Greenwood-Tripp asperity load plus the film's shear",
    )

    @model_validator(mode="after")
    def _order(self) -> Self:
        if not self.lambda_hydrodynamic > self.lambda_boundary:
            raise ValueError("lambda_hydrodynamic must exceed lambda_boundary [-]")
        return self


class FilmSection(Model):
    """``[film]``: the fire-ring oil film's cavitation model, oil supply and temperature.

    Defaults reproduce the MSU thesis: half-Sommerfeld rupture, fully flooded inlet, viscosity at
    the
    liner temperature (``[temperatures]`` liner profile along the stroke).
    """

    cavitation: Literal["half_sommerfeld", "mass_conserving"] = Field(
        "half_sommerfeld",
        description="film rupture: half_sommerfeld (p = max(p, p_cav)) or mass_conserving "
        "(Elrod-Adams / JFO)",
    )
    oil_supply: PositiveFloat | None = Field(
        None,
        description="oil layer on the liner reaching the ring's inlet edge [m] "
        "(mass_conserving only); omit for a fully flooded inlet",
    )
    ring_temperature: PositiveFloat | None = Field(
        None, description="ring / top-groove temperature for the film viscosity [K]"
    )
    ring_temperature_weight: float = Field(
        0.5, ge=0.0, le=1.0, description="w in T_film = (1 - w) T_liner + w T_ring [-]"
    )

    @model_validator(mode="after")
    def _supply_needs_mass_conservation(self) -> Self:
        if self.oil_supply is not None and self.cavitation != "mass_conserving":
            raise ValueError("film.oil_supply needs film.cavitation = 'mass_conserving'")
        return self


class SimulationSection(Model):
    """``[simulation]``: crank-angle resolution."""

    crank_angle_step: PositiveFloat = Field(
        math.radians(0.5),
        le=MAX_CRANK_ANGLE_STEP,
        description="crank-angle step, 4 pi / step an integer, at most 2 deg [rad]",
    )


class ReferenceSection(Model):
    """``[reference]``: published numbers the summary is compared with (optional)."""

    power: list[PositiveFloat] | None = Field(
        None, description="published power per speed (MSU thesis Table 3) [W]"
    )


class DieselCase(Model):
    """A ``diesel`` case file."""

    case: CaseMeta
    engine: EngineSection
    pressure: PressureSection
    temperatures: TemperatureSection
    ring_pack: RingPackSection
    fire_ring: FireRingSection
    lubrication: LubricationSection
    film: FilmSection = Field(default_factory=FilmSection)
    simulation: SimulationSection = Field(default_factory=SimulationSection)
    reference: ReferenceSection = Field(default_factory=ReferenceSection)
    wear: RunningInWearSection = Field(default_factory=RunningInWearSection)

    @model_validator(mode="after")
    def _consistent(self) -> Self:
        if self.case.kind != KIND:
            raise ValueError(f"case.kind must be {KIND!r} for this schema")
        n = len(self.engine.speeds_rpm)
        for name in ("peak_pressure", "imep", "traces"):
            values = getattr(self.pressure, name)
            if values is not None and len(values) != n:
                raise ValueError(f"pressure.{name} needs one entry per speed ({n})")
        if self.reference.power is not None and len(self.reference.power) != n:
            raise ValueError(f"reference.power needs one entry per speed ({n}) [W]")
        for name, length in self.wear.per_speed_lengths().items():
            if length != n:
                raise ValueError(f"wear.{name} needs one entry per speed ({n})")
        steps = 4.0 * math.pi / self.simulation.crank_angle_step
        if abs(steps - round(steps)) > 1e-6:
            raise ValueError("simulation.crank_angle_step: 4 pi / step must be an integer")
        lo, hi = MEAN_PISTON_SPEED_RANGE
        for rpm in self.engine.speeds_rpm:
            up = 2.0 * self.engine.stroke * rpm / 60.0
            if not lo <= up <= hi:
                raise ValueError(
                    f"engine.speeds_rpm = {rpm:g}: mean piston speed 2 stroke N/60 = {up:.3g} "
                    f"m/s must lie in [{lo:g}, {hi:g}] m/s, i.e. "
                    f"{lo * 30 / self.engine.stroke:.0f}-{hi * 30 / self.engine.stroke:.0f} rpm "
                    "for this stroke"
                )
        return self


KIND: Literal["diesel"] = "diesel"
