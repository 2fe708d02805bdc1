"""Schema of the ``wec`` case: Yang, Hals & Moan's hemisphere buoy with the full hydraulic PTO.

Sea state -> excitation (shipped hemisphere table) -> Cummins buoy with state-space radiation
coupled to the hydraulic PTO (cylinder, check valves, accumulators, motor, shaft, generator,
seal friction, latching) -> motion statistics, energy budget, seal normal force -> sliding,
wear and life. Every PTO value's source is documented in ``examples/wec_sphere.toml``.
Optional ``[control]`` sets PTO settings per sea state (:mod:`wearlife.config.control`);
optional ``[long_term]`` (operating window, per-state record length, scatter diagram) and
``[reliability]`` tables serve ``wearlife sweep`` / ``wearlife reliability``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Literal, Self

import numpy as np
from pydantic import Field, ValidationInfo, field_validator, model_validator

from wearlife.config.base import (
    CaseMeta,
    Model,
    NonNegativeFloat,
    PositiveFloat,
    cross_field_error,
)
from wearlife.config.control import TABLE_SETTINGS, ControlSection, ControlTableSection
from wearlife.config.long_term import LongTermSection, ReliabilitySection
from wearlife.config.record import WearSection
from wearlife.config.wec_linear import (
    BuoySection,
    EndStopsSection,
    SeaStateSection,
    WecAnalysisSection,
    check_output_dt,
    default,
)
from wearlife.errors import InputError
from wearlife.hydraulics.accumulator import Accumulator
from wearlife.hydraulics.chamber import Cylinder
from wearlife.hydraulics.check_valve import CheckValve
from wearlife.hydraulics.latching import Latching
from wearlife.hydraulics.motor import Generator, Motor, Shaft
from wearlife.hydraulics.oil import Oil
from wearlife.hydraulics.pto import PTO
from wearlife.tribology.seal_friction import SealFriction
from wearlife.waves.scatter import SeaState
from wearlife.wec.solver import NEWTON_TOLERANCE

KIND: Literal["wec"] = "wec"


class WecBuoySection(BuoySection):
    """``[buoy]`` of the ``wec`` case: the hemisphere plus optional viscous (Morison) drag."""

    drag_coefficient: NonNegativeFloat = Field(
        0.0,
        description="heave drag coefficient C_d of F = 1/2 rho C_d S |V| V; 0 = potential "
        "flow only [-]",
    )
    drag_area: PositiveFloat | None = Field(
        None,
        description="drag reference area S of a body from a hydrodynamics file [m^2] "
        "(required there with drag); the hemisphere's is pi r^2",
    )

    @model_validator(mode="after")
    def _drag_area(self) -> Self:
        if self.hydrodynamics is None and self.drag_area is not None:
            raise cross_field_error(
                "drag_area",
                self.drag_area,
                "is for a body from a @hydrodynamics file; the hemisphere's is pi r^2",
            )
        if self.hydrodynamics is not None and self.drag_coefficient > 0 and not self.drag_area:
            raise cross_field_error(
                "drag_area",
                "<missing>",
                f"is required [m^2] with @drag_coefficient = {self.drag_coefficient:g} > 0 and "
                "a @hydrodynamics file (the hemisphere's pi r^2 does not apply)",
            )
        return self

    def drag_factor(self, rho: float) -> float:
        """1/2 rho C_d S of the drag law F = -1/2 rho C_d S |V| V [kg/m].

        S is ``drag_area`` for a body from a hydrodynamics file, pi r^2 for the hemisphere.
        """
        if self.hydrodynamics is not None:
            return 0.5 * rho * self.drag_coefficient * (self.drag_area or 0.0)
        return 0.5 * rho * self.drag_coefficient * math.pi * self.radius**2


class OilSection(Model):
    """``[pto.oil]``: hydraulic oil."""

    density: PositiveFloat = Field(
        default(Oil, "density"), description="reference density [kg/m^3]"
    )
    kinematic_viscosity: PositiveFloat = Field(
        default(Oil, "kinematic_viscosity"), description="kinematic viscosity [m^2/s]"
    )
    bulk_modulus: PositiveFloat = Field(
        default(Oil, "bulk_modulus"), description="effective bulk modulus [Pa]"
    )


class CylinderSection(Model):
    """``[pto.cylinder]``: double-acting single-rod cylinder."""

    piston_diameter: PositiveFloat = Field(description="piston diameter [m]")
    rod_diameter: NonNegativeFloat = Field(0.0, description="rod diameter, 0 = through rod [m]")
    stroke: PositiveFloat = Field(description="full stroke [m]")
    dead_volume: PositiveFloat = Field(description="oil volume of a chamber at end of stroke [m^3]")

    @model_validator(mode="after")
    def _rod_inside_piston(self) -> Self:
        if not self.rod_diameter < self.piston_diameter:
            raise cross_field_error(
                "rod_diameter",
                self.rod_diameter,
                f"must be < @piston_diameter = {self.piston_diameter:g} m (the annulus area "
                "must be > 0)",
            )
        return self


class ValveSection(Model):
    """``[pto.valve]``: the four check valves of the rectifying bridge."""

    model: Literal["borutzky", "orifice"] = Field(
        default(CheckValve, "model"), description="flow law [-]"
    )
    discharge_coefficient: PositiveFloat = Field(
        default(CheckValve, "discharge_coefficient"), description="c_d [-]"
    )
    diameter: PositiveFloat = Field(description="valve diameter D_val [m]")
    transition_reynolds: PositiveFloat = Field(
        default(CheckValve, "transition_reynolds"), description="R_t of eq. 12 [-]"
    )
    cracking_pressure: NonNegativeFloat = Field(
        default(CheckValve, "cracking_pressure"), description="cracking pressure [Pa]"
    )
    opening_range: PositiveFloat = Field(
        default(CheckValve, "opening_range"), description="drop from crack to full open [Pa]"
    )
    opening_width: PositiveFloat = Field(
        default(CheckValve, "opening_width"), description="corner rounding of opening [Pa]"
    )
    orifice_transition: PositiveFloat = Field(
        default(CheckValve, "orifice_transition"),
        description="linear range of the regularised orifice law [Pa]",
    )


class AccumulatorSection(Model):
    """``[pto.high_pressure]`` / ``[pto.low_pressure]``: gas accumulator."""

    precharge_pressure: PositiveFloat = Field(description="absolute precharge pressure [Pa]")
    gas_volume: PositiveFloat = Field(description="gas volume at precharge [m^3]")
    initial_pressure: PositiveFloat = Field(description="pressure at t = 0 [Pa]")
    gamma: PositiveFloat = Field(
        default(Accumulator, "gamma"), description="isentropic exponent [-]"
    )

    @model_validator(mode="after")
    def _charged(self) -> Self:
        if self.initial_pressure < self.precharge_pressure:
            raise cross_field_error(
                "initial_pressure",
                self.initial_pressure,
                f"below its precharge @precharge_pressure = {self.precharge_pressure:g} Pa "
                "(the accumulator must hold oil at t = 0)",
            )
        return self


class MotorSection(Model):
    """``[pto.motor]``: hydraulic motor with Wilson/McCandlish-Dorey losses."""

    displacement: PositiveFloat = Field(description="displacement [m^3/rad]")
    slip_coefficient: NonNegativeFloat = Field(
        default(Motor, "slip_coefficient"), description="laminar slip C_s [-]"
    )
    viscous_coefficient: NonNegativeFloat = Field(
        default(Motor, "viscous_coefficient"), description="viscous torque C_v [-]"
    )
    friction_coefficient: NonNegativeFloat = Field(
        default(Motor, "friction_coefficient"), description="Coulomb torque C_f [-]"
    )
    speed_regularisation: PositiveFloat = Field(
        default(Motor, "speed_regularisation"), description="omega_eps of tanh [rad/s]"
    )
    inertia: PositiveFloat = Field(default(Motor, "inertia"), description="rotor inertia [kg m^2]")


class ShaftSection(Model):
    """``[pto.shaft]``: torsional compliance between motor and generator."""

    stiffness: PositiveFloat = Field(description="torsional stiffness [N m/rad]")
    damping: NonNegativeFloat = Field(
        default(Shaft, "damping"), description="torsional damping [N m s/rad]"
    )


class GeneratorSection(Model):
    """``[pto.generator]``: linear rotational resistor."""

    damping: PositiveFloat = Field(description="torque per speed c_g [N m s/rad]")
    inertia: PositiveFloat = Field(description="rotor inertia [kg m^2]")


class SealSection(Model):
    """``[pto.seal]``: piston-seal friction (Yang, Hals & Moan eq. 10) and normal force."""

    preload: PositiveFloat = Field(description="normal force from the seal squeeze [N]")
    pressure_coefficient: NonNegativeFloat = Field(
        description="normal force per sealed pressure difference [m^2]"
    )
    coulomb: NonNegativeFloat = Field(default(SealFriction, "coulomb"), description="mu_c [-]")
    static: NonNegativeFloat = Field(default(SealFriction, "static"), description="mu_s [-]")
    viscous: NonNegativeFloat = Field(default(SealFriction, "viscous"), description="mu_v [s/m]")
    stribeck_velocity: PositiveFloat = Field(
        default(SealFriction, "stribeck_velocity"), description="v_st [m/s]"
    )
    static_sharpness: PositiveFloat = Field(
        default(SealFriction, "static_sharpness"), description="k of tanh(k v) [s/m]"
    )
    velocity_regularisation: PositiveFloat = Field(
        default(SealFriction, "velocity_regularisation"), description="v_eps of sign [m/s]"
    )
    pressure_regularisation: PositiveFloat = Field(
        default(SealFriction, "pressure_regularisation"), description="delta_p of |dP| [Pa]"
    )


class PtoSection(Model):
    """``[pto]``: the hydraulic power take-off."""

    oil: OilSection = Field(default_factory=OilSection)
    cylinder: CylinderSection
    valve: ValveSection
    high_pressure: AccumulatorSection
    low_pressure: AccumulatorSection
    motor: MotorSection
    shaft: ShaftSection
    generator: GeneratorSection
    seal: SealSection

    @model_validator(mode="after")
    def _pressures(self) -> Self:
        check_hydraulic_tables(self.high_pressure, self.low_pressure)
        return self


def check_hydraulic_tables(high: AccumulatorSection, low: AccumulatorSection) -> None:
    """Cross-check the accumulators of a hydraulic ``[pto]`` (its validator's error).

    The high-pressure side starts at or above the low-pressure side, and both gases have one
    isentropic exponent (the PTO's oil-volume balance is written for one gamma).
    """
    if high.initial_pressure < low.initial_pressure:
        raise cross_field_error(
            "high_pressure.initial_pressure",
            high.initial_pressure,
            f"must be >= @low_pressure.initial_pressure = {low.initial_pressure:g} Pa",
        )
    if low.gamma != high.gamma:
        raise cross_field_error(
            "low_pressure.gamma", low.gamma, f"must equal @high_pressure.gamma = {high.gamma:g}"
        )


def pto_from_config(cfg: PtoSection) -> PTO:
    r"""The :class:`~wearlife.hydraulics.pto.PTO` of a validated ``[pto]`` table.

    Piston and rod areas are :math:`\pi D^2/4` of the given diameters.
    """
    cyl = cfg.cylinder
    return PTO(
        oil=Oil(**cfg.oil.model_dump()),
        cylinder=Cylinder(
            piston_area=math.pi * cyl.piston_diameter**2 / 4.0,
            rod_area=math.pi * cyl.rod_diameter**2 / 4.0,
            stroke=cyl.stroke,
            dead_volume=cyl.dead_volume,
        ),
        valve=CheckValve(**cfg.valve.model_dump()),
        high_pressure=Accumulator(**cfg.high_pressure.model_dump()),
        low_pressure=Accumulator(**cfg.low_pressure.model_dump()),
        motor=Motor(**cfg.motor.model_dump()),
        shaft=Shaft(**cfg.shaft.model_dump()),
        generator=Generator(**cfg.generator.model_dump()),
        seal=SealFriction(**cfg.seal.model_dump()),
    )


class LatchingSection(Model):
    """``[latching]``: latching control."""

    enabled: bool = Field(default(Latching, "enabled"), description="latching on/off [-]")
    rule: Literal["duration", "excitation", "force"] = Field(
        default(Latching, "rule"), description="release rule [-]"
    )
    duration: PositiveFloat = Field(
        default(Latching, "duration"), description="latch time for rule 'duration' [s]"
    )
    max_duration: PositiveFloat = Field(
        default(Latching, "max_duration"),
        description="longest latch, rules 'excitation'/'force' [s]",
    )
    release_force: NonNegativeFloat = Field(
        default(Latching, "release_force"),
        description="rule 'excitation': excitation against the previous motion that "
        "releases; rule 'force': holding force of the latch [N]",
    )
    position_limit: PositiveFloat = Field(
        default(Latching, "position_limit"),
        description="latch only at reversals with |X| below this [m]",
    )


class WecSolverSection(Model):
    """``[solver]``: BDF2 step, output interval, excitation grid, radiation order."""

    dt: PositiveFloat = Field(0.01, description="BDF2 step [s]")
    newton_tolerance: PositiveFloat = Field(
        NEWTON_TOLERANCE, description="Newton convergence threshold per state scale [-]"
    )
    output_dt: PositiveFloat = Field(0.05, description="output interval, multiple of dt [s]")
    excitation_dt: PositiveFloat = Field(
        0.05, description="grid of the interpolated excitation force [s]"
    )
    radiation_order: int = Field(5, ge=2, le=10, description="state-space radiation states [-]")

    @model_validator(mode="after")
    def _output_steps(self) -> Self:
        check_output_dt(self.dt, self.output_dt)
        return self


class WecLongTermSection(LongTermSection):
    """``[long_term]`` of a ``wec`` case: the shared table plus the per-state record length.

    Each sea state of a sweep is simulated like ``[sea_state]`` (spectrum, harmonics, solver)
    with its own Hs, period and seed; ``duration`` and ``stats_window`` override the record
    length and statistics window of ``[sea_state]`` for the sweep only.
    """

    duration: PositiveFloat | None = Field(
        None, description="simulated time per sea state; default [sea_state] duration [s]"
    )
    stats_window: tuple[float, float] | None = Field(
        None, description="(start, stop) statistics window per sea state; default [sea_state]'s [s]"
    )


def check_long_term(sea_state: SeaStateSection, lt: WecLongTermSection) -> None:
    """Cross-check ``[long_term]`` duration and window against ``[sea_state]``.

    Raised from the case's validator: its paths are from the top of the case.
    """
    duration = lt.duration if lt.duration is not None else sea_state.duration
    window = lt.stats_window if lt.stats_window is not None else sea_state.stats_window
    if sea_state.kind != "irregular" and (lt.duration is not None or lt.stats_window is not None):
        key = "duration" if lt.duration is not None else "stats_window"
        raise cross_field_error(
            f"long_term.{key}",
            getattr(lt, key),
            f"is for sweeps over an irregular sea; sea_state.kind = {sea_state.kind!r}",
        )
    if window is not None and not 0.0 <= window[0] < window[1] <= duration:
        key = "long_term" if lt.stats_window is not None else "sea_state"
        raise cross_field_error(
            f"{key}.stats_window",
            window,
            f"must satisfy 0 <= start < stop <= the per-state duration {duration:g} s "
            "(long_term.duration, or sea_state.duration)",
        )


def swept_sea_state(
    base: SeaStateSection, lt: WecLongTermSection, sea_state: SeaState, seed: int
) -> SeaStateSection:
    """``[sea_state]`` ``base`` for one sea state of a sweep.

    Hs and the phase seed are replaced; the period is converted with the Pierson-Moskowitz
    ratios (:mod:`wearlife.waves.periods`) to the one the case's spectrum takes: ``T2`` read
    as T01 = T1 (``period_definition = "T01"``, Yang, Hals & Moan's reading, see
    :mod:`wearlife.waves.spectra`) or T02 = Tz, or ``Tp`` for JONSWAP (exact only for a
    diagram in Tp, as the PM ratios do not hold for gamma > 1). ``[long_term]`` duration and
    statistics window, when given, replace those of ``[sea_state]``.
    """
    update: dict = {"Hs": sea_state.hs, "seed": int(seed)}
    if base.spectrum == "jonswap":
        update["Tp"] = sea_state.period_as("Tp")
    else:
        update["T2"] = sea_state.period_as("T1" if base.period_definition == "T01" else "Tz")
    if lt.duration is not None:
        update["duration"] = lt.duration
    if lt.stats_window is not None:
        update["stats_window"] = lt.stats_window
    return SeaStateSection.model_validate({**base.model_dump(), **update})


class WecCase(Model):
    """A ``wec`` case file."""

    case: CaseMeta
    sea_state: SeaStateSection
    buoy: WecBuoySection = Field(default_factory=WecBuoySection)
    pto: PtoSection
    latching: LatchingSection = Field(default_factory=LatchingSection)
    solver: WecSolverSection = Field(default_factory=WecSolverSection)
    analysis: WecAnalysisSection = Field(default_factory=WecAnalysisSection)
    wear: WearSection
    end_stops: EndStopsSection | None = None
    control: ControlSection | None = None
    long_term: WecLongTermSection = Field(default_factory=WecLongTermSection)
    reliability: ReliabilitySection | None = None

    @model_validator(mode="after")
    def _kind(self) -> Self:
        if self.case.kind != KIND:
            raise ValueError(f"case.kind must be {KIND!r} for this schema")
        check_long_term(self.sea_state, self.long_term)
        if self.end_stops is not None:
            self.end_stops.check_order(0.5 * self.pto.cylinder.stroke, "pto.cylinder.stroke / 2")
        table = None if self.control is None else self.control.table
        if table is not None and table.file is None:
            problem = table_pressure_problem(self.pto, table)
            if problem is not None:
                raise cross_field_error(*problem)
        return self

    @field_validator("control")
    @classmethod
    def _control(cls, control: ControlSection | None, info: ValidationInfo):
        sea, latching = info.data.get("sea_state"), info.data.get("latching")
        if control is None or sea is None or latching is None:
            return control
        if control.latching_hold != "fixed" and latching.enabled and latching.rule != "duration":
            raise cross_field_error(
                "latching_hold",
                control.latching_hold,
                "sets the hold of latching.rule = 'duration', not of latching.rule = "
                f"{latching.rule!r}",
            )
        return control

    def resolve_paths(self, folder: Path) -> Self:
        """The case with its file paths made absolute against the case's folder.

        A ``[control.table]`` file is read into the case.
        """
        update = {"buoy": self.buoy.resolve_paths(folder)}
        if self.control is not None:
            update["control"] = control = self.control.resolve_paths(folder)
            if self.control.table is not None and self.control.table.file is not None:
                problem = table_pressure_problem(self.pto, control.table)
                if problem is not None:
                    raise InputError(*problem)
        return self.model_copy(update=update)


#: accumulator pressures of a ``[control.table]`` that must not fall below another:
#: (lower, higher, what the higher one is to the lower)
_ORDERED_PRESSURES = (
    ("high_pressure_precharge", "high_pressure_initial", "its precharge"),
    ("low_pressure_precharge", "low_pressure_initial", "its precharge"),
    ("low_pressure_initial", "high_pressure_initial", "the low-pressure initial pressure"),
)


def table_pressure_problem(
    pto: PtoSection, table: ControlTableSection
) -> tuple[str, object, str] | None:
    """(field, value, what is allowed) of the first accumulator pressure out of order, or None.

    Where ``table`` tabulates an accumulator pressure, each initial pressure must be at or
    above its precharge and the high-pressure side at or above the low-pressure side at every
    node (a setting not tabulated is the ``[pto]`` value). Checking the nodes suffices: the
    table is interpolated bilinearly inside its grid and refuses a state outside it, and the
    bilinear interpolant of differences >= 0 at the nodes is >= 0 everywhere.
    """
    shape = (len(table.hs or ()), len(table.tp or ()))

    def values(setting: str) -> tuple[str, np.ndarray, bool]:
        grid = getattr(table, setting)
        if grid is not None:
            return f"control.table.{setting}", np.asarray(grid, dtype=float), True
        (_, side, key), _ = TABLE_SETTINGS[setting]
        return f"pto.{side}.{key}", np.full(shape, getattr(getattr(pto, side), key)), False

    for lower, higher, what in _ORDERED_PRESSURES:
        lo_path, lo, lo_tab = values(lower)
        hi_path, hi, hi_tab = values(higher)
        bad = np.argwhere(hi < lo)
        if not (lo_tab or hi_tab) or bad.size == 0:
            continue
        i, j = bad[0]
        node = f"at the node hs = {table.hs[i]:g} m, tp = {table.tp[j]:g} s"
        if hi_tab:
            return (
                hi_path,
                float(hi[i, j]),
                f"{node}: below {what} {lo_path} = {lo[i, j]:g} Pa there",
            )
        return lo_path, float(lo[i, j]), f"{node}: above {hi_path} = {hi[i, j]:g} Pa"
    return None
