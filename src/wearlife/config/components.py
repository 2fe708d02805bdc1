"""``[[components]]``: the machine's components by type, each with its parameters and mount.

A multi-body case may list its components instead of one ``[pto]`` table::

    [[components]]
    type = "linear_generator"          # a type of wearlife.wec.registry.COMPONENTS
    name = "generator"                 # its label (energy budget, outputs); default per type
    between = ["float", "spar"]        # mount: x_float - x_spar; or on = "float" (to the
    force_constant = 1.2e3             # sea bed), or between = ["float", "fixed"]
    load_resistance = 1.2

The table of each type is generated from its component class's dataclass fields (each
parameter, default and description declared once, on the class): a float field is a finite
float, a field of one of the nested types of :data:`SECTIONS` takes that type's existing
case-file keys at the component's level (the hydraulic PTO's ``[components.cylinder]``,
``[components.valve]``..., the end stops' ``lower``, ``upper``, ``law``...). The tables form a
pydantic union discriminated by ``type`` (:data:`ComponentSection`).

A hydraulic cylinder on the linkage of a hinged flap (``type = "linkage_cylinder"``) takes
its pins in the plane the flap turns in, (x, z) [m], beside the hydraulic PTO's sub-tables::

    [[components]]
    type = "linkage_cylinder"
    name = "cylinder_fore"
    on = "flap"                        # a hinged body; mode = "Pitch"
    mode = "Pitch"
    hinge = [0.0, -8.9]                # the flap's hinge (x, z), as its [[bodies]] hinge
    rod_end = [0.0, -5.9]              # rod-end pin on the flap, flap upright
    barrel = [4.0, -8.9]               # barrel pin on the base
    [components.cylinder]              # ... and [components.valve], ... as hydraulic_pto
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Callable, Sequence
from typing import Annotated, Any, Literal, Self, Union

from pydantic import (
    Discriminator,
    Field,
    Tag,
    ValidationError,
    create_model,
    model_validator,
)

from wearlife.config.base import UNION_TAGS, FiniteFloat, Model, to_input_error
from wearlife.config.wec import PtoSection, pto_from_config
from wearlife.config.wec_linear import EndStopsSection
from wearlife.dynamics.end_stops import EndStops
from wearlife.errors import InputError
from wearlife.hydraulics.pto import PTO
from wearlife.hydro.dataset import dof_name
from wearlife.wec.linkage_cylinder import Linkage
from wearlife.wec.registry import COMPONENTS

FIXED = "fixed"  # the sea bed, as the second end of ``between``
Mode = Literal["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
#: the fields of a component class that the mount and the table's ``name`` set
MOUNT_FIELDS = ("dof", "other", "name")


def _end_stops(section: EndStopsSection, path: str) -> EndStops:
    for key in ("lower", "upper"):
        if getattr(section, key) is None:
            raise InputError(
                f"{path}.{key}", None, "is required: the stroke x_r where the stop engages [m]"
            )
    return section.stops(0.0)


class LinkageSection(Model):
    """The pins of a cylinder on a hinged flap, in the plane the flap turns in (x, z) [m]."""

    hinge: list[FiniteFloat] = Field(
        description="hinge H (x, z), the flap's [[bodies]] hinge [m]", min_length=2, max_length=2
    )
    rod_end: list[FiniteFloat] = Field(
        description="rod-end pin on the flap (x, z), flap upright [m]", min_length=2, max_length=2
    )
    barrel: list[FiniteFloat] = Field(
        description="barrel pin on the fixed base (x, z) [m]", min_length=2, max_length=2
    )
    mid_length: FiniteFloat | None = Field(
        None, description="pin-to-pin length at mid-stroke; default the length, flap upright [m]"
    )


def _linkage(section: LinkageSection, path: str) -> Linkage:
    try:
        return Linkage(
            hinge=tuple(section.hinge),
            rod_end=tuple(section.rod_end),
            barrel=tuple(section.barrel),
            mid_length=section.mid_length,
        )
    except InputError as exc:
        key = exc.field.removeprefix("linkage.")
        raise InputError(f"{path}.{key}", exc.value, exc.allowed) from None


#: nested parameter types -> (their case-file section, its converter (section, path) -> value)
SECTIONS: dict[type, tuple[type[Model], Callable[[Any, str], Any]]] = {
    PTO: (PtoSection, lambda s, path: pto_from_config(s)),
    EndStops: (EndStopsSection, _end_stops),
    Linkage: (LinkageSection, _linkage),
}


class MountSection(Model):
    """The mount of a component: ``on`` one body, or ``between`` two (or a body and the sea bed)."""

    on: str | None = Field(None, description="the body it acts on, against the sea bed")
    between: list[str] | None = Field(
        None,
        description=f"[a, b]: it acts on x_a - x_b, +f on a, -f on b; b = '{FIXED}' is the sea bed",
        min_length=2,
        max_length=2,
    )
    mode: Mode = Field("Heave", description="the mode of the bodies' motion it acts on")

    @model_validator(mode="after")
    def _one_mount(self) -> Self:
        if (self.on is None) == (self.between is None):
            raise ValueError("give exactly one of on = 'body' or between = ['a', 'b']")
        return self

    @property
    def ends(self) -> tuple[str, str | None]:
        """The two bodies of the mount (None: the sea bed)."""
        a, b = (self.on, FIXED) if self.between is None else self.between
        return a, None if b == FIXED else b


def _field_spec(f: dataclasses.Field, hint: Any) -> tuple[Any, Any]:
    doc = f.metadata.get("doc", "")
    required = f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    default = ... if required else f.default
    if hint is float:
        return FiniteFloat, Field(default, description=doc)
    if hint is int:
        return int, Field(default, description=doc)
    if hint is str:
        return str, Field(default, description=doc)
    raise TypeError(f"component field {f.name}: no case-file type for {hint!r}")


def _section(kind: str, cls: type) -> type[MountSection]:
    """The ``[[components]]`` table of ``kind``, generated from ``cls``'s dataclass fields."""
    hints = typing.get_type_hints(cls)
    name_default = next(f.default for f in dataclasses.fields(cls) if f.name == "name")
    specs: dict[str, Any] = {
        "type": (Literal[kind], Field(description="component type")),
        "name": (str, Field(name_default, description="its label in outputs and energies")),
    }
    nested: dict[str, type] = {}
    for f in dataclasses.fields(cls):
        if f.name in MOUNT_FIELDS or not f.init:
            continue
        hint = hints[f.name]
        if hint in SECTIONS:
            section = SECTIONS[hint][0]
            nested[f.name] = hint
            for key, info in section.model_fields.items():
                specs[key] = (info.annotation, info)
        else:
            specs[f.name] = _field_spec(f, hint)

    def _nested_valid(self) -> Any:
        for hint in nested.values():
            section = SECTIONS[hint][0]
            section.model_validate({k: getattr(self, k) for k in section.model_fields})
        return self

    model = create_model(
        "".join(p.title() for p in kind.split("_")) + "Section",
        __base__=MountSection,
        __doc__=f"``[[components]] type = {kind!r}``: {(cls.__doc__ or '').splitlines()[0]}",
        __validators__={"_nested_valid": model_validator(mode="after")(_nested_valid)},
        **specs,
    )
    model._component = cls  # type: ignore[attr-defined]
    model._nested = nested  # type: ignore[attr-defined]
    return model


#: one generated table per registered type
SECTIONS_BY_TYPE: dict[str, type[MountSection]] = {
    kind: _section(kind, cls) for kind, cls in COMPONENTS.items()
}
UNION_TAGS.update(SECTIONS_BY_TYPE)


def _type_of(value: Any) -> Any:
    return value.get("type") if isinstance(value, dict) else getattr(value, "type", None)


#: a ``[[components]]`` table: the generated table of its ``type``
ComponentSection = Annotated[
    Union[tuple(Annotated[m, Tag(k)] for k, m in SECTIONS_BY_TYPE.items())],  # noqa: UP007
    Discriminator(
        _type_of,
        custom_error_type="component_type",
        custom_error_message=("type must be one of " + ", ".join(repr(k) for k in COMPONENTS)),
    ),
]


class ComponentsSection(Model):
    """A list of ``[[components]]`` tables (for a case whose schema holds them as plain tables)."""

    components: list[ComponentSection] = Field(description="components by type, with mounts")


def parse_components(tables: Sequence[dict]) -> list[MountSection]:
    """Validate plain ``[[components]]`` tables; one :class:`InputError` naming the field."""
    try:
        return ComponentsSection.model_validate({"components": list(tables)}).components
    except ValidationError as exc:
        raise to_input_error(exc, ComponentsSection) from None


def check_mounts(
    sections: Sequence[MountSection],
    bodies: dict[str, Sequence[str]],
    alias: dict[str, str] | None = None,
) -> list[tuple[str, str | None]]:
    """The (dof, other) DOF names of each component's mount, checked against ``bodies``.

    ``bodies`` maps each body name to its modes; ``alias`` maps a body name to the one its
    DOFs are named after (the one-body cases call theirs ``buoy``, its DOF ``body__Heave``).
    Raises :class:`InputError` naming ``components.<k>.on`` / ``between`` / ``mode`` /
    ``name``.
    """
    alias = alias or {}
    out = []
    names = [s.name for s in sections]
    for k, s in enumerate(sections):
        if s.name in names[:k]:
            raise InputError(f"components.{k}.name", s.name, "is given twice; names must differ")
        key = "on" if s.between is None else "between"
        a, b = s.ends
        if a == FIXED:
            raise InputError(f"components.{k}.{key}", getattr(s, key), f"put '{FIXED}' second")
        if a == b:
            raise InputError(f"components.{k}.between", s.between, "must name two bodies")
        for end in (a, b):
            if end is None:
                continue
            if end not in bodies:
                raise InputError(
                    f"components.{k}.{key}",
                    getattr(s, key),
                    f"'{end}' is not a body: one of {', '.join(bodies)}"
                    + ("" if key == "on" else f" or '{FIXED}'"),
                )
            if s.mode not in bodies[end]:
                raise InputError(
                    f"components.{k}.mode",
                    s.mode,
                    f"body '{end}' does not move in it (its dofs: {', '.join(bodies[end])})",
                )
        out.append(
            (
                dof_name(alias.get(a, a), s.mode),
                None if b is None else dof_name(alias.get(b, b), s.mode),
            )
        )
    return out


def build_components(
    sections: Sequence[MountSection],
    bodies: dict[str, Sequence[str]],
    alias: dict[str, str] | None = None,
) -> tuple[Any, ...]:
    """The component objects of validated ``[[components]]`` tables, mounted on ``bodies``.

    ``bodies`` and ``alias`` as for :func:`check_mounts`.
    """
    mounts = check_mounts(sections, bodies, alias)
    built = []
    for k, (s, (dof, other)) in enumerate(zip(sections, mounts, strict=True)):
        cls = type(s)._component  # type: ignore[attr-defined]
        nested = type(s)._nested  # type: ignore[attr-defined]
        kwargs: dict[str, Any] = {"dof": dof, "name": s.name}
        if any(f.name == "other" for f in dataclasses.fields(cls)):
            kwargs["other"] = other
        elif other is not None:
            raise InputError(
                f"components.{k}.between",
                s.between,
                f"a {s.type} acts between one body and the fixed base: use on = 'body'",
            )
        for f in dataclasses.fields(cls):
            if f.name in MOUNT_FIELDS or not f.init:
                continue
            if f.name in nested:
                section, convert = SECTIONS[nested[f.name]]
                value = section(**{key: getattr(s, key) for key in section.model_fields})
                kwargs[f.name] = convert(value, f"components.{k}")
            else:
                kwargs[f.name] = getattr(s, f.name)
        built.append(cls(**kwargs))
    return tuple(built)
