"""Case-file tables of a multi-body device: ``[[bodies]]`` and a PTO ``between`` two of them.

Read by the ``wec_bodies`` case (:mod:`wearlife.config.wec_bodies`). A case
lists its floating bodies and names the two ends of its PTO::

    [[bodies]]
    name = "float"                                # the case's name for the body
    hydrodynamics = "data/rm3_wamit.out"          # capytaine .nc or WAMIT .out, relative
    body = "float"                                # the body's name in that file (default name)
    # mass = 7.2583e5                             # kg; default the displaced mass rho V

A body hinged to a fixed base (a bottom-hinged flap) moves in one coordinate, its hinge angle
[rad] (:class:`wearlife.hydro.hinge.HingedBody`; the base is left out)::

    [[bodies]]
    name = "flap"
    hydrodynamics = "wearlife:oswec_flap_capytaine.nc"   # the flap's six DOFs about r
    body = "oswec_flap"
    reference_point = [0.0, 0.0, -3.9]            # r, the file's rotation centre [m]
    hinge = [0.0, 0.0, -8.9]                      # H, on the vertical through r; axis y [m]
    mass = 127000.0                               # kg
    centre_of_mass = [0.0, 0.0, -3.9]             # G [m]
    inertia = 1.85e6                              # about the axis through G along y [kg m^2]

    [[bodies]]
    name = "spar"
    hydrodynamics = "data/rm3_wamit.out"
    body = "spar"

    [water]
    density = 1000.0               # kg/m^3 (optional: WAMIT 1025, capytaine the file's)

    [pto]
    between = ["float", "spar"]    # +F on "spar", -F on "float"; "fixed" = the sea bed
    damping = 1.2e6                # N s/m, on the relative velocity x_float - x_spar
    stiffness = 0.0                # N/m

or ``[pto] kind = "hydraulic"`` with ``between`` and the ``[pto.cylinder]``, ``[pto.valve]``,
... sub-tables of the bundled WEC (``examples/rm3_hydraulic.toml``).

:func:`bodies_dataset` loads the files (bodies of one file keep their hydrodynamic
coupling), renames the DOFs to the case's body names and returns the masses;
:func:`linear_response` solves the device in the frequency domain
(:mod:`wearlife.hydro.frequency_response`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, Self

import numpy as np
import xarray as xr
from pydantic import Field, ValidationError, field_validator, model_validator

from wearlife.config.base import (
    FiniteFloat,
    Model,
    NonNegativeFloat,
    PositiveFloat,
    cross_field_error,
    to_input_error,
)
from wearlife.config.paths import case_file_path
from wearlife.config.wec import (
    AccumulatorSection,
    CylinderSection,
    GeneratorSection,
    MotorSection,
    OilSection,
    PtoSection,
    SealSection,
    ShaftSection,
    ValveSection,
    check_hydraulic_tables,
)
from wearlife.errors import InputError
from wearlife.hydro.dataset import SEPARATOR, bodies, dof_name, select_dofs, split_dof
from wearlife.hydro.frequency_response import FrequencyResponse, LinearPTO, frequency_response
from wearlife.hydro.hinge import HingedBody
from wearlife.hydro.load import load_hydrodynamics

FIXED = "fixed"  # the name of the fixed reference (sea bed) in ``pto.between``
Mode = Literal["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
Point = list[FiniteFloat]
#: the fields of a hinged body (``hinge`` given) that a free body does not take
HINGE_FIELDS = ("reference_point", "centre_of_mass", "inertia")


class BodySection(Model):
    """One ``[[bodies]]`` table: a rigid body whose hydrodynamics come from a BEM file."""

    name: str = Field(description="the case's name for the body (used by pto.between)")
    hydrodynamics: str = Field(
        description="capytaine .nc or WAMIT .out file, relative to the case file"
    )
    body: str | None = Field(None, description="the body's name in that file; default name")
    mass: PositiveFloat | None = Field(
        None, description="body mass [kg]; default the displaced mass rho V of the file"
    )
    moments_of_inertia: list[PositiveFloat] | None = Field(
        None,
        description="I_xx, I_yy, I_zz about the file's reference point [kg m^2]; default the "
        "file's",
        min_length=3,
        max_length=3,
    )
    dofs: list[Mode] = Field(["Heave"], description="modes the body moves in", min_length=1)
    hinge: Point | None = Field(
        None,
        description="hinge point H (x, y, z) of a body hinged to a fixed base, axis along y; "
        "its one DOF is then the hinge angle (Pitch) [m]",
        min_length=3,
        max_length=3,
    )
    axis: Literal["Pitch"] = Field(
        "Pitch", description="hinge axis: 'Pitch' (along y, the flap turning in x-z) only"
    )
    reference_point: Point | None = Field(
        None,
        description="the point the file's six modes are about (its rotation centre), hinged "
        "body [m]",
        min_length=3,
        max_length=3,
    )
    centre_of_mass: Point | None = Field(
        None, description="centre of mass G (x, y, z), hinged body [m]", min_length=3, max_length=3
    )
    inertia: PositiveFloat | None = Field(
        None, description="moment of inertia about the axis through G along y, hinged body [kg m^2]"
    )

    displaced_volume: PositiveFloat | None = Field(
        None,
        description="displaced volume V, hinged body; default the file's body mass over rho [m^3]",
    )

    @model_validator(mode="before")
    @classmethod
    def _hinge_angle(cls, data: object) -> object:
        """A hinged body's DOF is its hinge angle (``dofs`` defaults to ['Pitch'])."""
        if isinstance(data, dict) and data.get("hinge") is not None and "dofs" not in data:
            return {**data, "dofs": ["Pitch"]}
        return data

    @field_validator("axis", mode="before")
    @classmethod
    def _pitch_only(cls, value: object) -> object:
        if value != "Pitch":
            raise ValueError(
                "must be 'Pitch': a hinge along y (the flap turning in the x-z plane, waves "
                "along x); other hinge axes are not supported"
            )
        return value

    @model_validator(mode="after")
    def _hinged(self) -> Self:
        given = [k for k in (*HINGE_FIELDS, "displaced_volume") if getattr(self, k) is not None]
        if self.hinge is None:
            if given:
                raise cross_field_error(
                    given[0],
                    getattr(self, given[0]),
                    "is for a hinged body; give @hinge or remove it",
                )
            return self
        for key in (*HINGE_FIELDS, "mass"):
            if getattr(self, key) is None:
                raise cross_field_error(key, "<missing>", "is required for a hinged body (@hinge)")
        if self.moments_of_inertia is not None:
            raise cross_field_error(
                "moments_of_inertia",
                self.moments_of_inertia,
                "is for a free body; a hinged body takes @inertia about its centre of mass",
            )
        if self.dofs != ["Pitch"]:
            raise cross_field_error(
                "dofs", self.dofs, "a hinged body moves in its hinge angle only: ['Pitch']"
            )
        return self

    def hinged(self) -> HingedBody | None:
        """The :class:`HingedBody` of a hinged body (None for a free one).

        Raises :class:`InputError` naming ``bodies.<k>.hinge`` and its fields through
        :func:`check_bodies`.
        """
        if self.hinge is None:
            return None
        return HingedBody(
            body=self.file_body,
            hinge=tuple(self.hinge),
            reference_point=tuple(self.reference_point),
            mass=float(self.mass),
            center_of_mass=tuple(self.centre_of_mass),
            inertia=float(self.inertia),
            axis=self.axis,
            displaced_volume=self.displaced_volume,
        )

    @field_validator("name")
    @classmethod
    def _plain_name(cls, value: str) -> str:
        if not value or SEPARATOR in value or value == FIXED:
            raise ValueError(f"must be a non-empty name without '{SEPARATOR}', not '{FIXED}'")
        return value

    @property
    def file_body(self) -> str:
        """The body's name inside its hydrodynamics file."""
        return self.body or self.name


#: The ``[pto.*]`` sub-tables of a hydraulic PTO (those of the bundled WEC's ``[pto]``).
HYDRAULIC_TABLES = (
    "oil",
    "cylinder",
    "valve",
    "high_pressure",
    "low_pressure",
    "motor",
    "shaft",
    "generator",
    "seal",
)


class BodyPTOSection(Model):
    """``[pto]`` of a multi-body case: a PTO on the relative motion of two bodies.

    ``kind = "linear"`` (default): the spring-damper of ``damping`` and ``stiffness``;
    ``kind = "hydraulic"``: the hydraulic PTO of Yang, Hals & Moan with the sub-tables of the
    bundled WEC's ``[pto]`` (:class:`wearlife.config.wec.PtoSection`; ``[pto.oil]`` optional).
    """

    kind: Literal["linear", "hydraulic"] = Field(
        "linear", description="linear spring-damper or hydraulic PTO [-]"
    )
    between: list[str] = Field(
        description=f"the two bodies it connects, [a, b]: -F on a, +F on b; '{FIXED}' is the "
        "sea bed",
        min_length=2,
        max_length=2,
    )
    damping: NonNegativeFloat | None = Field(
        None, description="PTO damping B_pto, kind = 'linear' [N s/m]"
    )
    stiffness: NonNegativeFloat | None = Field(
        None, description="PTO stiffness K_pto, kind = 'linear'; default 0 [N/m]"
    )
    mode: Mode = Field("Heave", description="mode of the relative motion it acts on")
    oil: OilSection | None = Field(None, description="hydraulic oil (kind = 'hydraulic')")
    cylinder: CylinderSection | None = Field(
        None, description="cylinder between the bodies (kind = 'hydraulic')"
    )
    valve: ValveSection | None = Field(None, description="check valves (kind = 'hydraulic')")
    high_pressure: AccumulatorSection | None = Field(
        None, description="high-pressure accumulator (kind = 'hydraulic')"
    )
    low_pressure: AccumulatorSection | None = Field(
        None, description="low-pressure accumulator (kind = 'hydraulic')"
    )
    motor: MotorSection | None = Field(None, description="hydraulic motor (kind = 'hydraulic')")
    shaft: ShaftSection | None = Field(
        None, description="motor-generator shaft (kind = 'hydraulic')"
    )
    generator: GeneratorSection | None = Field(None, description="generator (kind = 'hydraulic')")
    seal: SealSection | None = Field(None, description="piston seal (kind = 'hydraulic')")

    @model_validator(mode="after")
    def _tables_of_kind(self) -> Self:
        given = [k for k in HYDRAULIC_TABLES if getattr(self, k) is not None]
        if self.kind == "linear":
            if self.damping is None:
                raise cross_field_error(
                    "damping", "<missing>", "is required [N s/m] for @kind = 'linear'"
                )
            if given:
                raise cross_field_error(
                    given[0],
                    getattr(self, given[0]).model_dump(),
                    "is a table of kind = 'hydraulic'; set @kind = 'hydraulic' or remove it",
                )
            return self
        for key in ("damping", "stiffness"):
            if getattr(self, key) is not None:
                raise cross_field_error(
                    key,
                    getattr(self, key),
                    "is for @kind = 'linear'; the hydraulic PTO's force comes from its pressures",
                )
        missing = [k for k in HYDRAULIC_TABLES if k != "oil" and getattr(self, k) is None]
        if missing:
            raise cross_field_error(
                missing[0],
                "<missing>",
                "@kind = 'hydraulic' needs the tables " + ", ".join(f"[pto.{k}]" for k in missing),
            )
        check_hydraulic_tables(self.high_pressure, self.low_pressure)
        return self

    def linear_pto(self) -> LinearPTO:
        """The :class:`LinearPTO` of a linear table (body names as in the case)."""
        if self.kind != "linear":
            raise InputError("pto.kind", self.kind, "has no linear PTO; need kind = 'linear'")
        a, b = self.between
        return LinearPTO(
            a,
            None if b == FIXED else b,
            damping=float(self.damping),
            stiffness=self.stiffness or 0.0,
            mode=self.mode,
        )

    def hydraulic(self) -> PtoSection:
        """The hydraulic sub-tables as the bundled WEC's ``[pto]`` table (kind = 'hydraulic')."""
        if self.kind != "hydraulic":
            raise InputError("pto.kind", self.kind, "has no hydraulic tables")
        tables = {k: getattr(self, k) for k in HYDRAULIC_TABLES if getattr(self, k) is not None}
        return PtoSection(**tables)


class WaterSection(Model):
    """``[water]``: the density the BEM coefficients and displaced masses are taken at."""

    density: PositiveFloat | None = Field(
        None, description="water density rho [kg/m^3]; default WAMIT 1025, capytaine the file's"
    )


class HydroBodiesSection(Model):
    """``[[bodies]]`` and ``[water]``: all the hydrodynamics of the bodies depend on."""

    bodies: list[BodySection] = Field(description="the floating bodies", min_length=1)
    water: WaterSection = Field(WaterSection(), description="water properties")


class MultiBodySection(HydroBodiesSection):
    """``[[bodies]]``, ``[pto]`` and ``[water]`` together; :func:`parse_bodies` cross-checks."""

    pto: BodyPTOSection | None = Field(
        None, description="the PTO between two bodies (or [[components]])"
    )

    @property
    def hydro_bodies(self) -> HydroBodiesSection:
        """The ``[[bodies]]`` and ``[water]`` tables alone (no PTO)."""
        return HydroBodiesSection(bodies=self.bodies, water=self.water)


def check_bodies(section: MultiBodySection) -> MultiBodySection:
    """Cross-check the tables: body names unique, PTO ends (if a ``[pto]``) known and moving.

    Raises :class:`InputError` naming the field (``bodies.<k>.name``, ``pto.between``,
    ``pto.mode``); a case schema that embeds the two tables calls this after validation.
    """
    names = [b.name for b in section.bodies]
    for k, name in enumerate(names):
        if name in names[:k]:
            raise InputError(f"bodies.{k}.name", name, "is given twice; body names must differ")
    for k, body in enumerate(section.bodies):
        _check_hinge(body, k, len(section.bodies))
    if section.pto is None:
        return section
    a, b = section.pto.between
    if a == b:
        raise InputError("pto.between", [a, b], "must name two different bodies")
    if a == FIXED:
        raise InputError("pto.between", [a, b], f"put '{FIXED}' second: [body, '{FIXED}']")
    for end in section.pto.between:
        if end != FIXED and end not in names:
            raise InputError(
                "pto.between", end, f"is not a body: one of {', '.join(names)} or '{FIXED}'"
            )
    for end in section.pto.between:
        if end != FIXED:
            body = section.bodies[names.index(end)]
            if section.pto.mode not in body.dofs:
                raise InputError(
                    "pto.mode",
                    section.pto.mode,
                    f"body '{end}' does not move in it (its dofs: {', '.join(body.dofs)})",
                )
    return section


#: HingedBody's field names -> the case file's keys
_HINGE_KEYS = {
    "hinge.point": "hinge",
    "hinge.reference_point": "reference_point",
    "hinge.center_of_mass": "centre_of_mass",
    "hinge.mass": "mass",
    "hinge.inertia": "inertia",
    "hinge.axis": "axis",
    "hinge.displaced_volume": "displaced_volume",
}


def _check_hinge(body: BodySection, k: int, count: int) -> None:
    """A hinged body's geometry (hinge on the vertical through r), and alone in its case."""
    if body.hinge is None:
        return
    if count > 1:
        raise InputError(
            f"bodies.{k}.hinge",
            body.hinge,
            "a hinged body must be the case's only [[bodies]] table (its base is fixed and "
            "left out; other moving bodies are not supported beside it)",
        )
    try:
        body.hinged()
    except InputError as exc:
        key = _HINGE_KEYS.get(exc.field, "hinge")
        raise InputError(f"bodies.{k}.{key}", getattr(body, key), exc.allowed) from None


def parse_bodies(data: dict) -> MultiBodySection:
    """Validate and cross-check the ``bodies`` and ``pto`` tables of a parsed case.

    Any problem is one :class:`InputError` naming the field.
    """
    try:
        tables = {"bodies": data.get("bodies"), "pto": data.get("pto")}
        if "water" in data:
            tables["water"] = data["water"]
        section = MultiBodySection.model_validate(tables)
    except ValidationError as exc:
        raise to_input_error(exc, MultiBodySection) from None
    return check_bodies(section)


def bodies_dataset(section: HydroBodiesSection, base: Path) -> tuple[xr.Dataset, dict[str, float]]:
    """The device's hydrodynamics dataset, DOFs renamed to the case's body names, and masses.

    Parameters
    ----------
    section : HydroBodiesSection
        The validated tables (``water.density`` is passed to
        :func:`wearlife.hydro.load.load_hydrodynamics`).
    base : pathlib.Path
        Folder the ``hydrodynamics`` paths are relative to (the case file's).

    All bodies must come from one file: the interaction between bodies solved separately is
    not in either file. Masses are ``mass`` where given, else the file's displaced mass.
    """
    files = {b.hydrodynamics for b in section.bodies}
    if len(files) > 1:
        raise InputError(
            "bodies.hydrodynamics",
            sorted(files),
            "must be one file for all bodies (their hydrodynamic coupling is in one BEM solve)",
        )
    path = case_file_path(section.bodies[0].hydrodynamics, base, "bodies.hydrodynamics")
    if not path.is_file():
        raise InputError("bodies.hydrodynamics", str(path), "file not found")
    ds = load_hydrodynamics(path, rho=section.water.density)
    rename = {}
    for k, b in enumerate(section.bodies):
        if b.file_body not in bodies(ds):
            raise InputError(
                f"bodies.{k}.body",
                b.file_body,
                f"is not in {path.name}: one of {', '.join(bodies(ds))}",
            )
        rename[b.file_body] = b.name
    if len(set(rename)) != len(section.bodies):
        raise InputError(
            "bodies.body", [b.file_body for b in section.bodies], "names one body twice"
        )
    hinged = section.bodies[0].hinged()
    if hinged is not None:
        try:
            ds = hinged.dataset(ds)
        except InputError as exc:
            raise InputError("bodies.0.body", hinged.body, f"{exc.allowed} ({path.name})") from None
        restoring = float(ds["hydrostatic_stiffness"].values[0, 0])
        if not restoring > 0.0:
            raise InputError(
                "bodies.0.mass",
                hinged.mass,
                f"leaves the body unstable about its hinge: restoring {restoring:.4g} N m/rad "
                "<= 0 (the weight's moment exceeds the buoyancy's)",
            )
    else:
        ds = select_dofs(ds, [dof_name(b.file_body, m) for b in section.bodies for m in b.dofs])
    masses = {
        b.name: float(b.mass) if b.mass is not None else float(ds["mass"].sel(body=b.file_body))
        for b in section.bodies
    }
    return _rename_bodies(ds, rename), masses


def _rename_bodies(ds: xr.Dataset, rename: dict[str, str]) -> xr.Dataset:
    def dof(name: str) -> str:
        body, mode = split_dof(name)
        return dof_name(rename[body], mode)

    dofs = [dof(str(d)) for d in ds["radiating_dof"].values]
    owner = [split_dof(d)[0] for d in dofs]
    return ds.assign_coords(
        radiating_dof=dofs,
        influenced_dof=dofs,
        body=[rename[str(b)] for b in ds["body"].values],
        radiating_body=("radiating_dof", owner),
        influenced_body=("influenced_dof", owner),
    )


def linear_response(
    section: MultiBodySection,
    base: Path,
    omega: np.ndarray,
    *,
    coupling: bool = True,
) -> FrequencyResponse:
    """Frequency-domain response of the device of ``section`` per unit wave amplitude."""
    ds, masses = bodies_dataset(section, base)
    moments = {b.name: b.moments_of_inertia for b in section.bodies if b.moments_of_inertia}
    return frequency_response(
        ds,
        omega,
        dofs=[str(d) for d in ds["radiating_dof"].values],
        ptos=[section.pto.linear_pto()],
        masses=masses,
        moments_of_inertia=moments,
        coupling=coupling,
    )
