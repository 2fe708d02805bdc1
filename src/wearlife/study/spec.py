"""The ``[study]`` table of a case file: design variables, the design, objectives, constraints.

A design study varies settings of one case over a set of designs and evaluates each design over
the case's wave climate exactly as ``wearlife sweep`` and ``wearlife reliability`` do
(:mod:`wearlife.study.evaluate`). The table::

    [study]
    design = "grid"                      # "grid" (full factorial), "lhs" or "sobol"
    samples = 16                         # designs of "lhs" / "sobol" (a power of 2 for sobol)
    seed = 1                             # seed of the space-filling design
    objectives = ["annual_energy", "life_r90_hours"]
    constraints = ["life_r90_hours >= 43800", "max_pressure <= 35e6"]

    [study.variables]                    # dotted case-file keys
    "pto.generator.damping" = { values = [0.5, 0.73, 1.0] }
    "latching.duration" = { low = 0.8, high = 1.4, count = 3 }

A variable with a list of values may carry ``linked`` keys, set together with it (value
:math:`k` of each linked list with value :math:`k` of the variable): a case input that another
table repeats, e.g. the seal's preload force ``pto.seal.preload`` and the preload pressure
``reliability.preload_pressure.mean`` = preload / contact area of the probabilistic life.

A variable is a list of ``values`` or a range ``low``..``high``: ``count`` equally spaced
values in a grid, uniform in [low, high] in a space-filling design (where a list of values is
sampled by index, each value with equal probability). Every metric of :data:`METRICS` can be
an objective or be constrained; each has its sense (maximised or minimised).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

from pydantic import (
    Field,
    StrictBool,
    StrictInt,
    ValidationError,
    field_validator,
    model_validator,
)

from wearlife.config.base import FiniteFloat, Model, to_input_error
from wearlife.errors import InputError


@dataclass(frozen=True)
class Metric:
    """One number per design: its unit, its sense and what it is."""

    unit: str
    sense: Literal["max", "min"]
    description: str


#: The metrics of a design (names of ``study.csv`` columns and ``study.nc`` variables).
METRICS: dict[str, Metric] = {
    "absorbed_power": Metric("W", "max", "climate-mean power absorbed from the waves"),
    "generator_power": Metric("W", "max", "climate-mean electrical (generator) power"),
    "annual_energy": Metric("J", "max", "generator energy per year of the climate"),
    "life_hours": Metric("h", "max", "long-term seal life with the nominal inputs"),
    "life_r90_hours": Metric("h", "max", "seal life at reliability R = 0.9"),
    "failure_probability_service": Metric(
        "-", "min", "P(seal failure before reliability.service_interval_hours), Monte Carlo"
    ),
    "max_pressure": Metric("Pa", "min", "largest mean sealed pressure of an operating state"),
    "end_stop_contacts_per_year": Metric("1/year", "min", "expected end-stop contacts per year"),
}

#: Time-domain metric -> the screening estimate that ranks it (:mod:`wearlife.study.screening`).
SCREENING_OF = {
    "annual_energy": "screening_absorbed_power",
    "absorbed_power": "screening_absorbed_power",
    "generator_power": "screening_absorbed_power",
    "life_hours": "screening_life_hours",
    "life_r90_hours": "screening_life_hours",
}

_CONSTRAINT = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=)\s*(\S+)\s*$")


@dataclass(frozen=True)
class Constraint:
    """``metric <= bound`` or ``metric >= bound``."""

    metric: str
    operator: Literal["<=", ">="]
    bound: float

    def holds(self, value: float) -> bool:
        """Whether a design's value of the metric meets the constraint."""
        return value <= self.bound if self.operator == "<=" else value >= self.bound

    def __str__(self) -> str:
        return f"{self.metric} {self.operator} {self.bound:g}"


def parse_constraint(text: str) -> Constraint:
    """``"life_r90_hours >= 43800"`` -> :class:`Constraint` (ValueError with the reason)."""
    match = _CONSTRAINT.match(text)
    if match is None:
        raise ValueError("must read 'metric >= number' or 'metric <= number'")
    name, operator, number = match.groups()
    if name not in METRICS:
        raise ValueError(f"unknown metric {name!r}; metrics: {', '.join(METRICS)}")
    try:
        bound = float(number)
    except ValueError:
        raise ValueError(f"the bound {number!r} is not a number") from None
    if bound != bound or bound in (float("inf"), float("-inf")):
        raise ValueError("the bound must be finite")
    return Constraint(name, operator, bound)  # type: ignore[arg-type]


class Variable(Model):
    """One design variable: a list of ``values`` or a range ``low``..``high`` (``count``)."""

    values: list[StrictBool | StrictInt | FiniteFloat | str] | None = Field(
        None, min_length=1, description="the values the variable takes"
    )
    low: FiniteFloat | None = Field(None, description="lower end of the range")
    high: FiniteFloat | None = Field(None, description="upper end of the range")
    count: int | None = Field(None, ge=2, description="values of the range in a grid, >= 2")
    linked: dict[str, list[StrictBool | StrictInt | FiniteFloat | str]] = Field(
        {},
        description="further dotted keys set with the variable, one value per value of it",
    )

    @model_validator(mode="after")
    def _one_form(self) -> Variable:
        ranged = (self.low, self.high) != (None, None)
        if self.values is not None and (ranged or self.count is not None):
            raise ValueError("give either values or low/high (and count), not both")
        if self.values is None:
            if self.low is None or self.high is None:
                raise ValueError("give values = [...] or both low and high")
            if not self.low < self.high:
                raise ValueError(f"needs low < high (low = {self.low:g}, high = {self.high:g})")
        if self.values is not None and len(set(map(repr, self.values))) != len(self.values):
            raise ValueError("values must be distinct")
        if self.linked and self.values is None:
            raise ValueError("linked keys need a list of values (one linked value per value)")
        for key, linked in self.linked.items():
            if len(linked) != len(self.values or ()):
                raise ValueError(f"linked {key!r} needs one value per value of the variable")
        return self


class StudySection(Model):
    """The ``[study]`` table (see the module docstring)."""

    design: Literal["grid", "lhs", "sobol"] = Field(
        "grid", description="full-factorial grid, Latin hypercube or scrambled Sobol' points"
    )
    samples: int | None = Field(
        None, ge=2, le=4096, description="designs of lhs / sobol (a power of 2 for sobol)"
    )
    seed: int = Field(0, ge=0, description="seed of the lhs / sobol design")
    variables: dict[str, Variable] = Field(
        ..., min_length=1, description="dotted case-file key -> values or range"
    )
    objectives: list[str] = Field(
        ["annual_energy", "life_r90_hours"],
        min_length=2,
        max_length=4,
        description="metrics of the non-dominated set, the first two plotted",
    )
    constraints: list[str] = Field([], description="'metric >= number' or 'metric <= number'")
    max_designs: int = Field(400, ge=1, description="largest number of designs the study accepts")
    best: int = Field(10, ge=1, le=100, description="rows of the terminal table of best designs")
    screening: bool = Field(
        False,
        description="estimate every design in the frequency domain first (wec cases), "
        "and report the estimate's error against the time domain",
    )
    screen_top: int | None = Field(
        None,
        ge=1,
        description="run the time domain only for the current design and the screen_top "
        "designs the screening ranks best in the first objective",
    )

    @field_validator("objectives")
    @classmethod
    def _known(cls, names: list[str]) -> list[str]:
        for name in names:
            if name not in METRICS:
                raise ValueError(f"unknown metric {name!r}; metrics: {', '.join(METRICS)}")
        if len(set(names)) != len(names):
            raise ValueError("objectives must be distinct")
        return names

    @field_validator("constraints")
    @classmethod
    def _parsable(cls, texts: list[str]) -> list[str]:
        for text in texts:
            parse_constraint(text)
        return texts

    @field_validator("variables")
    @classmethod
    def _keys(cls, variables: dict[str, Variable]) -> dict[str, Variable]:
        keys = [*variables, *(k for v in variables.values() for k in v.linked)]
        if len(set(keys)) != len(keys):
            raise ValueError("a key is both a variable and linked, or linked twice")
        for key in keys:
            parts = key.split(".")
            if len(parts) < 2 or not all(parts):
                raise ValueError(f"{key!r} is not a dotted case-file key (table.key)")
            if parts[0] in {"case", "study"}:
                raise ValueError(f"{key!r}: the [{parts[0]}] table cannot be a design variable")
        return variables

    @model_validator(mode="after")
    def _design(self) -> StudySection:
        if self.design == "grid":
            if self.samples is not None:
                raise ValueError('samples is for design = "lhs" or "sobol"; a grid has them all')
            for key, var in self.variables.items():
                if var.values is None and var.count is None:
                    raise ValueError(f"variable {key!r}: a grid needs count for a range")
        else:
            if self.samples is None:
                raise ValueError(f'design = "{self.design}" needs samples (designs)')
            if self.design == "sobol" and self.samples & (self.samples - 1):
                raise ValueError(f"sobol needs a power of 2 samples, not {self.samples}")
        return self

    @model_validator(mode="after")
    def _screen(self) -> StudySection:
        if self.screen_top is not None:
            if not self.screening:
                raise ValueError("screen_top needs screening = true")
            if self.objectives[0] not in SCREENING_OF:
                raise ValueError(
                    f"screen_top ranks by the first objective, which the screening estimates "
                    f"for {', '.join(SCREENING_OF)} only, not {self.objectives[0]!r}"
                )
        return self

    def parsed_constraints(self) -> list[Constraint]:
        """The constraints as :class:`Constraint`."""
        return [parse_constraint(text) for text in self.constraints]


def study_section(data: object) -> StudySection:
    """Validate a ``[study]`` table; one-line InputError named ``study.<field>``."""
    if not isinstance(data, dict):
        raise InputError("study", data, "the case needs a [study] table with [study.variables]")
    try:
        return StudySection.model_validate(data)
    except ValidationError as exc:
        err = to_input_error(exc, StudySection)
        field = "study" if err.field == "case" else f"study.{err.field}"
        raise InputError(field, err.value, err.allowed) from None
