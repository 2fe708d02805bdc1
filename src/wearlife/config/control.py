"""Schema of ``[control]`` of the ``wec`` case: PTO control settings per sea state.

``latching_hold`` picks the latching hold of each sea state: ``"fixed"`` (the ``[latching]``
duration everywhere, the default), ``"period_rule"`` (Budal & Falnes' rule calibrated at the
case's own ``[sea_state]``, :mod:`wearlife.control.latching_hold`) or ``"table"`` (the
``latching_duration`` of ``[control.table]``). ``[control.table]`` tabulates PTO settings over
(Hs, Tp) (:mod:`wearlife.control.settings_table`); ``[control.stroke_limit]`` raises the
generator damping of a state until a frequency-domain estimate of the heave stroke stays within
``margin`` of the half-stroke (:mod:`wearlife.control.hydraulic_linearisation`). The rules are
applied by :mod:`wearlife.config.wec_settings`; docs/control.md describes them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, Self

from pydantic import Field, model_validator

from wearlife.config.base import Model, PositiveFloat
from wearlife.config.paths import case_file_path
from wearlife.control.settings_table import SettingsTable, read_settings_table
from wearlife.errors import InputError

#: Setting of ``[control.table]`` -> the field of the ``wec`` case it replaces, with its unit.
TABLE_SETTINGS: dict[str, tuple[tuple[str, ...], str]] = {
    "latching_duration": (("latching", "duration"), "s"),
    "generator_damping": (("pto", "generator", "damping"), "N m s/rad"),
    "motor_displacement": (("pto", "motor", "displacement"), "m^3/rad"),
    "high_pressure_precharge": (("pto", "high_pressure", "precharge_pressure"), "Pa"),
    "high_pressure_initial": (("pto", "high_pressure", "initial_pressure"), "Pa"),
    "low_pressure_precharge": (("pto", "low_pressure", "precharge_pressure"), "Pa"),
    "low_pressure_initial": (("pto", "low_pressure", "initial_pressure"), "Pa"),
}

Grid = list[list[float]] | None


class ControlTableSection(Model):
    """``[control.table]``: PTO settings on an (Hs, Tp) grid, inline or from ``file``.

    Inline: ``hs`` and ``tp`` (increasing nodes) and one or more settings of
    :data:`TABLE_SETTINGS` as 2-D lists of shape (len(hs), len(tp)), row i for hs[i]. Or
    ``file``: a TOML file with the same keys, or a CSV file with a header ``hs,tp,<settings>``
    and one row per grid node (relative to the case file); the loader replaces the file by its
    values (``source`` names it), so a sweep's resume fingerprint sees them.
    """

    file: str | None = Field(
        None, description="CSV or TOML file of the table, relative to the case file"
    )
    source: str = Field("", description="where the values came from (set when file is read)")
    hs: list[float] | None = Field(None, description="Hs nodes, increasing [m]")
    tp: list[float] | None = Field(None, description="Tp nodes, increasing [s]")
    latching_duration: Grid = Field(None, description="latching hold [s]")
    generator_damping: Grid = Field(None, description="generator damping c_g [N m s/rad]")
    motor_displacement: Grid = Field(None, description="motor displacement [m^3/rad]")
    high_pressure_precharge: Grid = Field(None, description="HP precharge pressure [Pa]")
    high_pressure_initial: Grid = Field(None, description="HP pressure at t = 0 [Pa]")
    low_pressure_precharge: Grid = Field(None, description="LP precharge pressure [Pa]")
    low_pressure_initial: Grid = Field(None, description="LP pressure at t = 0 [Pa]")

    @model_validator(mode="after")
    def _table(self) -> Self:
        given = {n: getattr(self, n) for n in TABLE_SETTINGS if getattr(self, n) is not None}
        if self.file is not None:
            if given or self.hs is not None or self.tp is not None:
                raise ValueError("give either file or the inline hs, tp and settings, not both")
            return self
        if self.hs is None or self.tp is None or not given:
            raise ValueError(
                "needs hs [m], tp [s] and at least one of " + ", ".join(TABLE_SETTINGS)
            )
        for name, rows in given.items():
            if len(rows) != len(self.hs) or any(len(row) != len(self.tp) for row in rows):
                raise ValueError(
                    f"control.table.{name} must be {len(self.hs)} rows (one per hs) of "
                    f"{len(self.tp)} values (one per tp)"
                )
        try:
            table = self.settings_table()
        except InputError as exc:
            raise ValueError(str(exc)) from None
        for name, values in table.settings.items():
            if not (values > 0.0).all():
                raise ValueError(f"control.table.{name}: every value must be > 0")
        return self

    def settings_table(self) -> SettingsTable:
        """The :class:`~wearlife.control.settings_table.SettingsTable` of the inline values."""
        settings = {n: getattr(self, n) for n in TABLE_SETTINGS if getattr(self, n) is not None}
        return SettingsTable(hs=self.hs, tp=self.tp, settings=settings)

    def loaded(self, folder: Path) -> dict:
        """The table of ``file`` (relative to ``folder``) as inline values."""
        path = case_file_path(self.file, folder, "control.table.file")
        table = read_settings_table(path, where="control.table.file")
        unknown = sorted(set(table.settings) - set(TABLE_SETTINGS))
        if unknown:
            raise InputError(
                "control.table.file",
                str(path),
                f"unknown settings {unknown}; allowed: {', '.join(TABLE_SETTINGS)}",
            )
        return {
            "source": str(path),
            "hs": table.hs.tolist(),
            "tp": table.tp.tolist(),
            **{name: v.tolist() for name, v in table.settings.items()},
        }


class StrokeLimitSection(Model):
    """``[control.stroke_limit]``: raise the generator damping until the stroke estimate fits."""

    margin: float = Field(
        0.8, gt=0.0, le=1.0, description="target stroke / half-stroke, in (0, 1] [-]"
    )
    peak_factor: PositiveFloat = Field(
        3.7,
        description="stroke estimate k_p sigma_x: 3.7 ~ most probable largest of ~1000 "
        "Rayleigh amplitudes (a 3 h state), 2 = significant amplitude [-]",
    )
    max_pressure: PositiveFloat = Field(
        30.0e6, description="cap on the estimated mean HP - LP pressure difference [Pa]"
    )
    latching: Literal["disable", "keep"] = Field(
        "disable",
        description="latching in a state whose stroke estimate exceeds the target at its "
        "own settings: switched off (latching amplifies the motion) or kept [-]",
    )


class ControlSection(Model):
    """``[control]``: PTO control settings per sea state (docs/control.md)."""

    latching_hold: Literal["fixed", "period_rule", "table"] = Field(
        "fixed",
        description="latching hold per state: [latching] duration, Budal-Falnes rule on the "
        "state's Tp calibrated at [sea_state], or control.table latching_duration [-]",
    )
    max_hold: PositiveFloat | None = Field(
        None, description="upper bound of the period_rule hold [s]; none by default"
    )
    table: ControlTableSection | None = None
    stroke_limit: StrokeLimitSection | None = None

    @model_validator(mode="after")
    def _rules(self) -> Self:
        table = self.table
        if self.latching_hold == "table":
            if table is None:
                raise ValueError("latching_hold = 'table' needs a [control.table]")
            if table.file is None and table.latching_duration is None:
                raise ValueError("latching_hold = 'table' needs control.table.latching_duration")
        elif table is not None and table.latching_duration is not None and table.file is None:
            raise ValueError(
                "control.table.latching_duration is used only with latching_hold = 'table'"
            )
        if self.max_hold is not None and self.latching_hold != "period_rule":
            raise ValueError("max_hold bounds the period_rule hold; set latching_hold")
        return self

    def resolve_paths(self, folder: Path) -> Self:
        """The section with its table file read into inline values.

        A sweep's resume fingerprint then covers the values, not only the file name.
        """
        if self.table is None or self.table.file is None:
            return self
        data = {**self.model_dump(), "table": self.table.loaded(folder)}
        try:
            return type(self).model_validate(data)
        except ValueError as exc:
            raise InputError("control.table.file", self.table.file, _first_message(exc)) from None


def _first_message(exc: ValueError) -> str:
    """The first error of a pydantic ValidationError, as one line."""
    errors = getattr(exc, "errors", None)
    if errors is None:
        return str(exc)
    err = errors(include_url=False)[0]
    where = ".".join(str(p) for p in err["loc"])
    message = err["msg"].removeprefix("Value error, ")
    return f"{where}: {message}" if where else message
