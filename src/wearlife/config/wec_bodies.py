"""Schema of the ``wec_bodies`` case: several floating bodies with a PTO between two.

``[[bodies]]``, ``[water]`` and ``[pto] between`` (:mod:`wearlife.config.bodies`; ``kind =
"linear"`` or ``"hydraulic"``) or, instead of ``[pto]``, the machine's ``[[components]]``
(:mod:`wearlife.config.components`: each by type with its mount), the ``[sea_state]`` and
``[solver]`` tables of the ``wec_linear`` case, an optional ``[wear]`` table for the piston
seal on the PTO's relative motion, an optional ``[end_stops]`` table (the ``wec`` case's
keys) on the PTO stroke, and the ``[long_term]`` / ``[reliability]`` tables of the bundled
WEC for ``wearlife sweep`` / ``wearlife reliability`` (docs/two_body.md).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, Self

import numpy as np
from pydantic import Field, model_validator

from wearlife.config.base import CaseMeta, Model
from wearlife.config.bodies import (
    BodyPTOSection,
    BodySection,
    MultiBodySection,
    WaterSection,
    check_bodies,
)
from wearlife.config.components import ComponentSection, build_components
from wearlife.config.long_term import ReliabilitySection
from wearlife.config.paths import case_file_path
from wearlife.config.record import WearSection
from wearlife.config.wec import WecLongTermSection, check_long_term
from wearlife.config.wec_linear import (
    EndStopsSection,
    HydrodynamicsSection,
    SeaStateSection,
    SolverSection,
    WecAnalysisSection,
)
from wearlife.dynamics.end_stops import EndStops
from wearlife.errors import InputError

KIND: Literal["wec_bodies"] = "wec_bodies"


class WecBodiesCase(Model):
    """A ``wec_bodies`` case file."""

    case: CaseMeta
    bodies: list[BodySection] = Field(description="the floating bodies", min_length=1)
    water: WaterSection = Field(default_factory=WaterSection)
    pto: BodyPTOSection | None = Field(
        None, description="one PTO between two bodies (or [[components]])"
    )
    components: list[ComponentSection] | None = Field(
        None, description="the machine's components by type, each with its mount", min_length=1
    )
    sea_state: SeaStateSection
    solver: SolverSection = Field(default_factory=SolverSection)
    hydrodynamics: HydrodynamicsSection = Field(default_factory=HydrodynamicsSection)
    analysis: WecAnalysisSection = Field(default_factory=WecAnalysisSection)
    wear: WearSection | None = None
    end_stops: EndStopsSection | None = None
    long_term: WecLongTermSection = Field(default_factory=WecLongTermSection)
    reliability: ReliabilitySection | None = None

    @model_validator(mode="after")
    def _kind(self) -> Self:
        if self.case.kind != KIND:
            raise ValueError(f"case.kind must be {KIND!r} for this schema")
        check_long_term(self.sea_state, self.long_term)
        if (self.pto is None) == (self.components is None):
            raise ValueError("give either one [pto] table or [[components]]")
        if self.components is not None and self.end_stops is not None:
            raise ValueError(
                "[end_stops] goes with [pto]; with [[components]] add a type = 'end_stops' one"
            )
        return self

    @property
    def multibody(self) -> MultiBodySection:
        """The ``bodies``, ``pto`` and ``water`` tables as one section."""
        return MultiBodySection(bodies=self.bodies, pto=self.pto, water=self.water)

    def resolve_paths(self, folder: Path) -> Self:
        """The case with each body's hydrodynamics file made absolute against its folder.

        Also cross-checks the tables (:func:`wearlife.config.bodies.check_bodies`), outside
        pydantic so that its :class:`InputError` names the field itself.
        """
        check_bodies(self.multibody)
        self.stops()
        if self.components is not None:
            build_components(self.components, self.body_modes)
            self._check_linkages()
        if "coupling" in self.hydrodynamics.model_fields_set and len(self.bodies) < 2:
            raise InputError(
                "hydrodynamics.coupling",
                self.hydrodynamics.coupling,
                "needs two or more [[bodies]]: a one-body case has no coupling between bodies",
            )
        bodies = [
            b.model_copy(
                update={
                    "hydrodynamics": str(
                        case_file_path(b.hydrodynamics, folder, "bodies.hydrodynamics")
                    )
                }
            )
            for b in self.bodies
        ]
        return self.model_copy(update={"bodies": bodies})

    def _check_linkages(self) -> None:
        """Each cylinder on a linkage is on a hinged body, its ``hinge`` the body's (x, z)."""
        bodies = {b.name: b for b in self.bodies}
        for k, c in enumerate(self.components):
            if not hasattr(c, "rod_end"):
                continue
            body = bodies[c.ends[0]]
            if body.hinge is None:
                raise InputError(
                    f"components.{k}.on", c.on, "must name a hinged body (a [[bodies]] hinge)"
                )
            own = [body.hinge[0], body.hinge[2]]
            if not np.allclose(c.hinge, own, rtol=0.0, atol=1e-9):
                raise InputError(
                    f"components.{k}.hinge",
                    c.hinge,
                    f"must be the hinge (x, z) of body '{body.name}': {own} m",
                )

    @property
    def body_modes(self) -> dict[str, list[str]]:
        """Each body's name and modes (what a component's mount may name)."""
        return {b.name: list(b.dofs) for b in self.bodies}

    def stops(self) -> EndStops | None:
        """The end stops on the PTO stroke x_a - x_b (None without ``[end_stops]``).

        Hydraulic PTO: by default the stops engage ``CUSHION_LENGTH`` inside the half stroke
        ``pto.cylinder.stroke / 2``; a linear PTO has no stroke, so ``lower`` and ``upper``
        are required.
        """
        section = self.end_stops
        if section is None:
            return None
        if self.pto.kind == "hydraulic":
            half = 0.5 * self.pto.cylinder.stroke
            stops = section.stops(half)
            for key, value in (("lower", -stops.lower), ("upper", stops.upper)):
                if not 0.0 < value < half:
                    raise InputError(
                        f"end_stops.{key}",
                        getattr(stops, key),
                        f"must engage inside the half stroke +/- {half:g} m "
                        "(pto.cylinder.stroke / 2) on its side of the mean position [m]",
                    )
            return stops
        for key in ("lower", "upper"):
            if getattr(section, key) is None:
                raise InputError(
                    f"end_stops.{key}",
                    None,
                    "is required with pto.kind = 'linear' (no cylinder stroke): the relative "
                    "position where the stop engages [m]",
                )
        return section.stops(0.0)
