"""Schema of the ``wec_linear`` case: the hemisphere of Yang, Hals & Moan, linear PTO.

Sea state (modified Pierson-Moskowitz in Hs, T2 or JONSWAP in Hs, Tp, gamma) -> random-phase
harmonics -> excitation force -> Cummins equation with state-space radiation -> motion
statistics, spectra and (optionally) piston-seal wear and life.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Annotated, Any, Literal, Self

from pydantic import Field, ValidationInfo, field_validator, model_validator

from wearlife.config.base import (
    CaseMeta,
    Model,
    NonNegativeFloat,
    PositiveFloat,
    cross_field_error,
)
from wearlife.config.paths import case_file_path
from wearlife.config.record import WearSection
from wearlife.dynamics.end_stops import EndStops
from wearlife.errors import InputError
from wearlife.wec.end_stops import CUSHION_LENGTH, DEFAULT_DAMPING
from wearlife.wec.forces import LinearPTO

KIND: Literal["wec_linear"] = "wec_linear"

#: half stroke of Yang, Hals & Moan's cylinder (6 m), where a ``wec_linear`` case's default
#: end stops sit (its linear PTO has no cylinder)
PAPER_HALF_STROKE = 3.0

PositiveInt = Annotated[int, Field(ge=1)]


def default(cls: type, name: str) -> Any:
    """The default of field ``name`` of the component dataclass ``cls`` (the one source)."""
    field = {f.name: f for f in dataclasses.fields(cls)}[name]
    if field.default is dataclasses.MISSING:
        raise TypeError(f"{cls.__name__}.{name} has no default")
    return field.default


class SeaStateSection(Model):
    """``[sea_state]``: the sea (irregular, regular or still water) and the simulated time.

    ``kind = "irregular"`` (default): a spectrum and its random-phase discretisation;
    ``"regular"``: one wave of ``height`` and ``period`` with a cosine ramp over ``ramp``
    (as WEC-Sim's regular waves); ``"still_water"``: no waves (free decay).
    """

    kind: Literal["irregular", "regular", "still_water"] = Field(
        "irregular", description="sea: irregular spectrum, regular wave or still water"
    )
    height: PositiveFloat | None = Field(None, description="regular wave height H [m]")
    period: PositiveFloat | None = Field(None, description="regular wave period T [s]")
    ramp: NonNegativeFloat = Field(
        0.0, description="regular wave: cosine ramp-up time of the excitation [s]"
    )
    spectrum: Literal["modified_pierson_moskowitz", "jonswap"] = Field(
        "modified_pierson_moskowitz", description="wave spectrum"
    )
    Hs: PositiveFloat | None = Field(None, description="significant wave height [m]")
    T2: PositiveFloat | None = Field(
        None, description="mean wave period of the modified PM spectrum [s]"
    )
    period_definition: Literal["T01", "T02"] = Field(
        "T01", description="which moment period T2 is: T01 = 2 pi m0/m1 or T02 = Tz [-]"
    )
    Tp: PositiveFloat | None = Field(None, description="peak period of the JONSWAP spectrum [s]")
    gamma: float = Field(3.3, ge=1.0, le=7.0, description="JONSWAP peak enhancement [-]")
    n_harmonics: PositiveInt = Field(200, description="number of harmonics N [-]")
    omega_min: NonNegativeFloat = Field(0.25, description="lowest frequency [rad/s]")
    omega_max: PositiveFloat = Field(2.25, description="highest frequency [rad/s]")
    d_omega: PositiveFloat | None = Field(
        None, description="bin width, must equal (omega_max - omega_min)/N [rad/s]"
    )
    random_spacing: bool = Field(
        False, description="draw each frequency inside its bin (no repeat period) [-]"
    )
    seed: int = Field(2026, ge=0, description="seed of the random phases [-]")
    duration: PositiveFloat = Field(1500.0, description="simulated time [s]")
    stats_window: tuple[float, float] | None = Field(
        None, description="(start, stop) of the statistics window [s]; whole run if absent"
    )

    @field_validator("omega_max")
    @classmethod
    def _range(cls, value: float, info: ValidationInfo) -> float:
        low = info.data.get("omega_min")
        if low is not None and not value > low:
            raise ValueError(f"must be > omega_min = {low:g} rad/s (empty frequency range)")
        return value

    @model_validator(mode="after")
    def _periods(self) -> Self:
        if self.stats_window is not None and not (
            0 <= self.stats_window[0] < self.stats_window[1] <= self.duration
        ):
            raise cross_field_error(
                "stats_window",
                self.stats_window,
                f"must satisfy 0 <= start < stop <= @duration = {self.duration:g} s",
            )
        if self.kind == "regular":
            for key, unit in (("height", "m"), ("period", "s")):
                if getattr(self, key) is None:
                    raise cross_field_error(
                        key, "<missing>", f"is required [{unit}] for @kind = 'regular'"
                    )
            return self
        if self.kind == "still_water":
            return self
        for key in ("height", "period"):
            if getattr(self, key) is not None:
                raise cross_field_error(
                    key, getattr(self, key), "is for @kind = 'regular'; give Hs and T2/Tp"
                )
        if self.Hs is None:
            raise cross_field_error("Hs", "<missing>", f"is required [m] for @kind = {self.kind!r}")
        for key, spectrum, other in (
            ("T2", "modified_pierson_moskowitz", "Tp"),
            ("Tp", "jonswap", "T2"),
        ):
            if self.spectrum == spectrum and getattr(self, key) is None:
                raise cross_field_error(
                    key, "<missing>", f"is required [s] for @spectrum = {spectrum!r}"
                )
            if self.spectrum == spectrum and getattr(self, other) is not None:
                raise cross_field_error(
                    other,
                    getattr(self, other),
                    f"is not a period of @spectrum = {spectrum!r}: give {key} [s]",
                )
        return self


class BuoySection(Model):
    """``[buoy]``: the floating body, in heave.

    The shipped hemisphere table of ``radius``, or a BEM file ``hydrodynamics`` (capytaine
    ``.nc`` or WAMIT ``.out``, relative to the case file) with ``body`` where it holds
    several; ``initial_position`` / ``initial_velocity`` start a free decay.
    """

    radius: PositiveFloat = Field(5.0, description="hemisphere radius r [m]")
    hydrodynamics: str | None = Field(
        None, description="BEM file (capytaine .nc or WAMIT .out), relative to the case file"
    )
    body: str | None = Field(None, description="body of the BEM file (when it holds several)")
    mass: PositiveFloat | None = Field(
        None,
        description="body mass M [kg]; default rho 2/3 pi r^3 (floating at its equator), or "
        "the file's mass (its displaced mass rho V for WAMIT)",
    )
    initial_position: float | None = Field(
        None, description="heave at t = 0 [m]; default the static equilibrium"
    )
    initial_velocity: float = Field(0.0, description="heave velocity at t = 0 [m/s]")
    hydrostatics: Literal["linear", "nonlinear"] = Field(
        "linear",
        description="restoring force: linear -C x, or the exact sphere hydrostatics about the "
        "local wave elevation (shipped hemisphere table only) [-]",
    )

    @model_validator(mode="after")
    def _body(self) -> Self:
        if "radius" in self.model_fields_set and self.hydrodynamics is not None:
            raise cross_field_error(
                "radius",
                self.radius,
                "is the shipped hemisphere's; a body from a hydrodynamics file (@hydrodynamics) "
                "takes its geometry from the file (remove radius)",
            )
        if self.body is not None and self.hydrodynamics is None:
            raise cross_field_error(
                "body", self.body, "names a body of a hydrodynamics file; give @hydrodynamics"
            )
        if self.hydrostatics == "nonlinear" and self.hydrodynamics is not None:
            raise cross_field_error(
                "hydrostatics",
                self.hydrostatics,
                "'nonlinear' is the closed-form sphere: only for the shipped hemisphere table "
                "(no @hydrodynamics file)",
            )
        return self

    def resolve_paths(self, folder: Path) -> Self:
        """The section with ``hydrodynamics`` made absolute against the case's folder."""
        if self.hydrodynamics is None:
            return self
        path = case_file_path(self.hydrodynamics, folder, "buoy.hydrodynamics")
        return self.model_copy(update={"hydrodynamics": str(path)})


class PtoSection(Model):
    """``[pto]``: linear damper/spring between buoy and the fixed reference."""

    damping: NonNegativeFloat = Field(
        default(LinearPTO, "damping"), description="PTO damping c [N s/m]"
    )
    stiffness: NonNegativeFloat = Field(
        default(LinearPTO, "stiffness"), description="PTO stiffness k [N/m]"
    )


class EndStopsSection(Model):
    """``[end_stops]``: cushioned stroke limits (:mod:`wearlife.wec.end_stops`).

    Positions are heave relative to the mean position; by default the stops engage
    ``CUSHION_LENGTH`` before the ends of the stroke (the cylinder's in ``wec``, the paper's 6 m
    in ``wec_linear``). ``damping`` defaults per law (``DEFAULT_DAMPING``).
    """

    lower: float | None = Field(None, description="heave where the lower stop engages [m]")
    upper: float | None = Field(None, description="heave where the upper stop engages [m]")
    stiffness: PositiveFloat = Field(
        default(EndStops, "stiffness"), description="cushion stiffness k [N/m^n]"
    )
    damping: NonNegativeFloat | None = Field(
        None,
        description="cushion damping: N s/m (linear), s/m (hunt_crossley), kg/m (hydraulic)",
    )
    law: Literal["hunt_crossley", "linear", "hydraulic"] = Field(
        "hunt_crossley", description="contact force law [-]"
    )
    exponent: float = Field(1.0, ge=1.0, le=3.0, description="Hunt-Crossley exponent n [-]")

    @model_validator(mode="after")
    def _order(self) -> Self:
        if self.lower is not None and self.upper is not None and not self.lower < self.upper:
            raise cross_field_error("lower", self.lower, f"must be < @upper = {self.upper:g} m")
        if self.law != "hunt_crossley" and self.exponent != 1.0:
            raise cross_field_error("exponent", self.exponent, f"must be 1 for law {self.law!r}")
        return self

    def check_order(self, half_stroke: float, stroke: str) -> None:
        """Cross-check the stops, defaults included, on a stroke of +/- ``half_stroke`` [m].

        ``stroke`` names where the half stroke comes from. Raised from the case's
        validator: its paths (``end_stops.lower``) are from the top of the case.
        """
        reach = half_stroke - CUSHION_LENGTH
        lower = -reach if self.lower is None else self.lower
        upper = reach if self.upper is None else self.upper
        if lower < upper:
            return
        default = f"the default {stroke} - {CUSHION_LENGTH:g} m cushion"
        if self.upper is None and self.lower is not None:
            raise cross_field_error(
                "end_stops.lower",
                lower,
                f"must be < end_stops.upper = {upper:g} m ({default}); give end_stops.upper",
            )
        if self.lower is None and self.upper is not None:
            raise cross_field_error(
                "end_stops.upper",
                upper,
                f"must be > end_stops.lower = {lower:g} m (minus {default}); give end_stops.lower",
            )
        raise cross_field_error(
            "end_stops.upper",
            upper,
            f"({default}) is not above end_stops.lower = {lower:g} m: the stroke is shorter "
            "than two cushions; give end_stops.lower and end_stops.upper",
        )

    def stops(self, half_stroke: float) -> EndStops:
        """The :class:`EndStops` for a stroke of +/- ``half_stroke`` [m] about the mean."""
        reach = half_stroke - CUSHION_LENGTH
        return EndStops(
            lower=-reach if self.lower is None else self.lower,
            upper=reach if self.upper is None else self.upper,
            stiffness=self.stiffness,
            damping=DEFAULT_DAMPING[self.law] if self.damping is None else self.damping,
            law=self.law,
            exponent=self.exponent,
        )


RadiationOrder = Annotated[int, Field(ge=2, le=10)] | Literal["auto"]


class SolverSection(Model):
    """``[solver]``: fixed BDF2 step, output interval, excitation grid, radiation order.

    ``radiation_order``: states of the radiation fit (per DOF pair of a BEM file), 2 to 10, or
    ``"auto"`` (the lowest order whose fit errors are within 3 % in frequency and 5 % in time,
    :func:`wearlife.hydro.state_space.fit_kernel`); default 5 for the shipped hemisphere table,
    ``"auto"`` for a BEM file.
    """

    dt: PositiveFloat = Field(0.01, description="BDF2 step [s]")
    output_dt: PositiveFloat = Field(0.1, description="output interval, multiple of dt [s]")
    excitation_dt: PositiveFloat | None = Field(
        None, description="grid of the interpolated excitation force; default dt [s]"
    )
    radiation_order: RadiationOrder | None = Field(
        None,
        description="state-space radiation states [-], or 'auto'; default 5 (hemisphere "
        "table), 'auto' (BEM file)",
    )

    @model_validator(mode="after")
    def _output_steps(self) -> Self:
        check_output_dt(self.dt, self.output_dt)
        return self


def check_output_dt(dt: float, output_dt: float) -> None:
    """``output_dt`` must be a whole multiple of ``dt`` (a ``[solver]`` validator's error)."""
    steps = round(output_dt / dt)
    if steps < 1 or abs(steps * dt - output_dt) > 1e-9 * output_dt:
        raise cross_field_error(
            "output_dt", output_dt, f"must be a whole multiple of @dt = {dt:g} s"
        )


class HydrodynamicsSection(Model):
    """``[hydrodynamics]``: the radiation fit of a BEM file and the inter-body coupling.

    The fit of a BEM file's memory kernels is checked (:mod:`wearlife.hydro.fit_quality`):
    above 3 % frequency or 5 % time error a warning, above 10 % or 20 % an error unless
    ``accept_poor_fit``.
    """

    fit_omega_max: PositiveFloat | None = Field(
        None,
        description="highest table frequency of the radiation fit [rad/s]; default where "
        "B(omega) falls below 1 % of its peak",
    )
    added_mass_inf: Literal["file", "ogilvie"] = Field(
        "file",
        description="A(inf) of the radiation model: the file's, or Ogilvie's estimate from the "
        "file's A(omega) and B(omega) (consistent with them; for files whose A(inf) is not)",
    )
    accept_poor_fit: bool = Field(
        False, description="run even when a radiation fit's error exceeds the refusal bound"
    )
    coupling: bool = Field(
        True, description="keep the hydrodynamic coupling between bodies (wec_bodies only)"
    )


class WecAnalysisSection(Model):
    """``[analysis]``: sliding-distance fit of the optional wear step."""

    fit_interval: PositiveFloat = Field(
        200.0, description="interval of the sliding-distance points fitted linearly [s]"
    )


class WecLinearCase(Model):
    """A ``wec_linear`` case file."""

    case: CaseMeta
    sea_state: SeaStateSection
    buoy: BuoySection = Field(default_factory=BuoySection)
    pto: PtoSection = Field(default_factory=PtoSection)
    solver: SolverSection = Field(default_factory=SolverSection)
    hydrodynamics: HydrodynamicsSection = Field(default_factory=HydrodynamicsSection)
    analysis: WecAnalysisSection = Field(default_factory=WecAnalysisSection)
    end_stops: EndStopsSection | None = None
    wear: WearSection | None = None
    components: list[dict[str, Any]] = Field(
        default_factory=list,
        description="further components on the buoy ([[components]] tables, on = 'buoy')",
    )

    @model_validator(mode="after")
    def _kind(self) -> Self:
        if self.case.kind != KIND:
            raise ValueError(f"case.kind must be {KIND!r} for this schema")
        if self.end_stops is not None:
            self.end_stops.check_order(PAPER_HALF_STROKE, "half stroke 3 m")
        return self

    def check_hydrodynamics(self) -> None:
        """Cross-check ``[hydrodynamics]`` against ``[buoy]`` (one :class:`InputError`)."""
        hydro = self.hydrodynamics
        if "coupling" in hydro.model_fields_set:
            raise InputError(
                "hydrodynamics.coupling",
                hydro.coupling,
                "a wec_linear case has one body: there is no coupling between bodies "
                "(use a wec_bodies case)",
            )
        if self.buoy.hydrodynamics is None:
            for key in ("fit_omega_max", "added_mass_inf", "accept_poor_fit"):
                if key in hydro.model_fields_set:
                    raise InputError(
                        f"hydrodynamics.{key}",
                        getattr(hydro, key),
                        "applies to a BEM file (buoy.hydrodynamics) only: the shipped "
                        "hemisphere table is fitted over the whole table",
                    )

    def resolve_paths(self, folder: Path) -> Self:
        """The case with its file paths made absolute against the case's folder.

        Also cross-checks ``[hydrodynamics]`` (:meth:`check_hydrodynamics`) and builds the
        ``[[components]]`` (:meth:`extra_components`), so that bad input fails here.
        """
        self.check_hydrodynamics()
        self.extra_components()
        return self.model_copy(update={"buoy": self.buoy.resolve_paths(folder)})

    def extra_components(self) -> tuple:
        """The ``[[components]]`` on the buoy (a mooring, ...), mounted ``on = "buoy"``."""
        from wearlife.config.components import build_components, parse_components

        return build_components(
            parse_components(self.components), {"buoy": ["Heave"]}, alias={"buoy": "body"}
        )
