"""Reading motion records (CSV or NetCDF) supplied by the user.

Units: a NetCDF variable's ``units`` attribute, or a CSV column header ``name [unit]``
(``position [mm]``), is read and the values converted to SI; a column without a unit is SI
(s, m, N). Known units (:data:`UNITS`): time s, ms, min, h; length m, mm, cm, um (µm), km,
in, ft; force N, mN, kN, MN, lbf. Any other unit, or a unit of the wrong dimension, is
refused with the variable and the unit named.
"""

from __future__ import annotations

import csv
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from wearlife.errors import InputError

#: dimension -> unit -> factor to SI.
UNITS: dict[str, dict[str, float]] = {
    "time": {"s": 1.0, "ms": 1e-3, "min": 60.0, "h": 3600.0},
    "length": {
        "m": 1.0,
        "mm": 1e-3,
        "cm": 1e-2,
        "um": 1e-6,
        "µm": 1e-6,
        "km": 1e3,
        "in": 0.0254,
        "ft": 0.3048,
    },
    "force": {"N": 1.0, "mN": 1e-3, "kN": 1e3, "MN": 1e6, "lbf": 4.4482216152605},
}

_HEADER_UNIT = re.compile(r"^(?P<name>.*?)\s*\[(?P<unit>[^\]]*)\]\s*$")


def to_si(variable: str, values: np.ndarray, unit: str | None, dimension: str) -> np.ndarray:
    """``values`` in SI units, given their ``unit`` (None or empty: already SI).

    Raises
    ------
    InputError
        When ``unit`` is not one of :data:`UNITS` for ``dimension``.
    """
    if unit is None or not unit.strip():
        return values
    table = UNITS[dimension]
    factor = table.get(unit.strip())
    if factor is None:
        raise InputError(
            f"record.{variable} units",
            unit,
            f"unknown {dimension} unit; use one of {', '.join(table)}",
        )
    return values * factor


@dataclass(frozen=True)
class MotionRecord:
    """A ring motion record in SI units.

    Attributes
    ----------
    time : numpy.ndarray
        Sample times [s], strictly increasing.
    position : numpy.ndarray
        Ring position relative to the bore [m].
    normal_force : numpy.ndarray or None
        Seal normal force [N] per sample, when the record has it.
    """

    time: np.ndarray
    position: np.ndarray
    normal_force: np.ndarray | None = None


def read_motion_record(
    path: str | Path,
    *,
    time_column: str = "time",
    position_column: str = "position",
    normal_force_column: str | None = None,
) -> MotionRecord:
    """Read a record from a CSV (header row with column names) or a NetCDF file.

    Raises
    ------
    InputError
        If the file is missing or unreadable, a column is absent, or values are not finite
        numbers or time does not increase strictly.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("record.path", str(path), "file not found")
    suffix = path.suffix.lower()
    wanted = [time_column, position_column] + ([normal_force_column] if normal_force_column else [])
    if suffix == ".csv":
        columns = _read_csv(path, wanted)
    elif suffix in {".nc", ".nc4", ".netcdf"}:
        columns = _read_netcdf(path, wanted)
    else:
        raise InputError("record.path", str(path), "must end in .csv or .nc")
    columns, units = columns
    dimensions = {time_column: "time", position_column: "length"}
    if normal_force_column:
        dimensions[normal_force_column] = "force"
    columns = {
        name: to_si(name, values, units.get(name), dimensions[name])
        for name, values in columns.items()
    }
    time = columns[time_column]
    if time.size < 3:
        raise InputError("record.path", str(path), "must hold at least 3 samples")
    for name, values in columns.items():
        if not np.all(np.isfinite(values)):
            row = int(np.flatnonzero(~np.isfinite(values))[0])
            raise InputError(f"record.{name}[{row}]", float(values[row]), "must be a finite number")
    if np.any(np.diff(time) <= 0):
        row = int(np.flatnonzero(np.diff(time) <= 0)[0]) + 1
        raise InputError(
            f"record.{time_column}[{row}]", float(time[row]), "must increase strictly [s]"
        )
    return MotionRecord(
        time=time,
        position=columns[position_column],
        normal_force=columns[normal_force_column] if normal_force_column else None,
    )


def _read_csv(path: Path, wanted: list[str]) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            header = next(csv.reader(fh), None)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # numpy warns on a file with no data rows
            table = np.genfromtxt(
                path, delimiter=",", skip_header=1, dtype=float, encoding="utf-8-sig", ndmin=2
            )
    except (ValueError, OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError("record.path", str(path), f"is not a readable CSV ({exc})") from None
    if not header or not any(c.strip() for c in header):
        raise InputError("record.path", str(path), "is empty: needs a header row of column names")
    names, units = [], {}
    for cell in header:
        match = _HEADER_UNIT.match(cell.strip())
        name = match["name"] if match else cell.strip()
        names.append(name)
        if match:
            units[name] = match["unit"]
    for name in wanted:
        if name not in names:
            raise InputError("record.columns", names, f"must include a column {name!r}")
    if table.size == 0:
        raise InputError("record.path", str(path), "has no data rows below its header")
    if table.shape[1] != len(names):
        raise InputError(
            "record.path",
            str(path),
            f"rows have {table.shape[1]} values but the header names {len(names)} columns",
        )
    return {name: np.asarray(table[:, names.index(name)], dtype=float) for name in wanted}, units


def _read_netcdf(path: Path, wanted: list[str]) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    try:
        with xr.open_dataset(
            path, engine="h5netcdf", decode_times=False, decode_timedelta=False
        ) as ds:
            names = list(ds.variables)
            for name in wanted:
                if name not in names:
                    raise InputError("record.variables", names, f"must include {name!r}")
            units = {
                name: str(ds[name].attrs["units"]) for name in wanted if "units" in ds[name].attrs
            }
            values = {name: np.asarray(ds[name].values, dtype=float).ravel() for name in wanted}
            return values, units
    except InputError:
        raise
    except Exception as exc:
        raise InputError("record.path", str(path), f"is not a readable NetCDF ({exc})") from None
