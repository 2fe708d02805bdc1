"""Shared pieces of the case-file schemas.

The strict base model, typed fields with units, and one-line messages for validation errors.

Every schema forbids unknown keys and is frozen. A field's ``description`` carries its unit in
brackets; error messages quote it so the user sees what is allowed. A check across fields
raises :func:`cross_field_error` from a validator of the table that holds them, so that its
message names the offending field and the fields it is compared with by their full TOML
paths (``pto.high_pressure.initial_pressure``), wherever the table sits in the case.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator
from pydantic_core import PydanticCustomError

from wearlife.config.guards import strict_integer
from wearlife.errors import InputError


class Model(BaseModel):
    """Base of every case-file table: unknown keys are errors, instances are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)

    @field_validator("*", mode="before")
    @classmethod
    def _integers_are_integers(cls, value: Any, info: ValidationInfo) -> Any:
        return strict_integer(cls, value, info)


PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
Probability = Annotated[float, Field(gt=0, lt=1, allow_inf_nan=False)]


class CaseMeta(Model):
    """The ``[case]`` table every case file starts with."""

    kind: str = Field(description="case kind, selects the model that runs it")
    name: str = Field("", description="free-text name of the case")
    description: str = Field("", description="free-text description")


#: pydantic error type of :func:`cross_field_error`
CROSS_FIELD = "cross_field"
_SIBLING = re.compile(r"@([A-Za-z_][\w.]*)")


def cross_field_error(field: str, value: Any, allowed: str) -> PydanticCustomError:
    """The error a validator raises when ``field`` of its table fails a check across fields.

    ``field`` is the dotted path of the offending field inside the validated table
    (``"initial_pressure"``, ``"high_pressure.initial_pressure"``); in ``allowed``,
    ``@name`` stands for the field ``name`` of the same table, and :func:`to_input_error`
    writes both with the table's own path in front: ``pto.high_pressure.initial_pressure =
    1e6: must be >= pto.high_pressure.precharge_pressure = 2e6 Pa``.
    """
    context = {"field": field, "value": value, "allowed": allowed}
    return PydanticCustomError(CROSS_FIELD, "{field} = {value}: {allowed}", context)


def _describe(model: type[BaseModel], loc: tuple[Any, ...]) -> tuple[str, list[str]]:
    """Description of the field at ``loc`` and the allowed keys of its parent table."""
    current: Any = model
    description = ""
    allowed: list[str] = []
    for part in loc:
        if not (isinstance(current, type) and issubclass(current, BaseModel)):
            break
        allowed = sorted(current.model_fields)
        field = current.model_fields.get(str(part))
        if field is None:
            break
        description = field.description or ""
        current = field.annotation
        args = getattr(current, "__args__", ())
        nested = [a for a in args if isinstance(a, type) and issubclass(a, BaseModel)]
        if nested:
            current = nested[0]
    return description, allowed


#: tags of discriminated unions in lists (``[[components]]`` types): pydantic puts the tag
#: after the list index in an error's location; the message leaves it out
UNION_TAGS: set[str] = set()


def to_input_error(exc: ValidationError, model: type[BaseModel]) -> InputError:
    """Turn the first error of a pydantic ``ValidationError`` into a one-line InputError."""
    err = exc.errors(include_url=False)[0]
    loc = tuple(
        p
        for k, p in enumerate(err["loc"])
        if not (isinstance(p, str) and p.startswith("function-"))
        and not (p in UNION_TAGS and k and isinstance(err["loc"][k - 1], int))
    )
    path = ".".join(str(p) for p in loc) or "case"
    kind = err["type"]
    if kind == CROSS_FIELD:
        ctx = err["ctx"]
        table = "".join(f"{p}." for p in loc)
        allowed = _SIBLING.sub(lambda m: table + m.group(1), ctx["allowed"])
        return InputError(table + ctx["field"], ctx["value"], allowed)
    description, allowed_keys = _describe(model, loc)
    if kind == "extra_forbidden":
        return InputError(
            path, err.get("input"), f"unknown key; allowed: {', '.join(allowed_keys)}"
        )
    message = err["msg"].rstrip(".")
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    hint = f" ({description})" if description else ""
    if kind == "missing":
        return InputError(path, "<missing>", f"required field is missing{hint}")
    return InputError(path, err.get("input"), f"{message}{hint}")
