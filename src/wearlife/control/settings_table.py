r"""PTO settings tabulated over (Hs, Tp), bilinearly interpolated.

Each named setting (PTO damping, latching hold, motor displacement, accumulator precharge...)
is a table on a rectangular grid of significant wave height Hs [m] and peak period Tp [s];
between the nodes it is interpolated bilinearly (exact at the nodes, and exact for settings
linear in Hs and in Tp), and a state outside the grid is an error, never an extrapolation.

:func:`read_settings_table` reads one from a file: TOML with keys ``hs``, ``tp`` and each
setting as a 2-D list (row i for hs[i]), or CSV with a header ``hs,tp,<setting>,...`` and one
row per grid node, in any order.
"""

from __future__ import annotations

import csv
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wearlife.errors import InputError


def _numbers(values) -> np.ndarray | None:
    """``values`` as a float array, or None when they are not numbers (a table, a string)."""
    try:
        return np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        return None


def _axis(name: str, values) -> np.ndarray:
    a = _numbers(values)
    if (
        a is None
        or a.ndim != 1
        or a.size < 2
        or not np.all(np.isfinite(a))
        or np.any(np.diff(a) <= 0)
    ):
        raise InputError(name, values, "must be at least 2 finite, strictly increasing values")
    return a


@dataclass(frozen=True, kw_only=True)
class SettingsTable:
    """PTO settings on an (Hs, Tp) grid.

    Attributes
    ----------
    hs : numpy.ndarray
        Hs nodes [m], increasing.
    tp : numpy.ndarray
        Tp nodes [s], increasing.
    settings : dict[str, numpy.ndarray]
        Setting name -> values (len(hs), len(tp)) in the setting's unit.
    """

    hs: np.ndarray
    tp: np.ndarray
    settings: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        hs = _axis("control.table.hs", self.hs)
        tp = _axis("control.table.tp", self.tp)
        checked = {}
        for name, values in self.settings.items():
            v = _numbers(values)
            if v is None or v.shape != (hs.size, tp.size) or not np.all(np.isfinite(v)):
                raise InputError(
                    f"control.table.{name}",
                    values if v is None else v.shape,
                    f"must be finite with shape (len(hs), len(tp)) = ({hs.size}, {tp.size})",
                )
            checked[name] = v
        if not checked:
            raise InputError("control.table", "{}", "must hold at least one setting")
        object.__setattr__(self, "hs", hs)
        object.__setattr__(self, "tp", tp)
        object.__setattr__(self, "settings", checked)

    def lookup(self, hs: float, tp: float) -> dict[str, float]:
        """All settings at the state (hs [m], tp [s]) by bilinear interpolation."""
        i, wi = self._locate("Hs", float(hs), self.hs, "m")
        j, wj = self._locate("Tp", float(tp), self.tp, "s")
        return {
            name: float(
                (1 - wi) * (1 - wj) * v[i, j]
                + wi * (1 - wj) * v[i + 1, j]
                + (1 - wi) * wj * v[i, j + 1]
                + wi * wj * v[i + 1, j + 1]
            )
            for name, v in self.settings.items()
        }

    @staticmethod
    def _locate(name: str, x: float, nodes: np.ndarray, unit: str) -> tuple[int, float]:
        if not nodes[0] <= x <= nodes[-1]:
            raise InputError(
                name, x, f"must lie inside the control table [{nodes[0]:g}, {nodes[-1]:g}] {unit}"
            )
        i = min(int(np.searchsorted(nodes, x, side="right")) - 1, nodes.size - 2)
        return i, (x - nodes[i]) / (nodes[i + 1] - nodes[i])


def read_settings_table(path: str | Path, *, where: str = "table") -> SettingsTable:
    """The :class:`SettingsTable` of a TOML or CSV file (module docstring).

    ``where`` names the input in errors.
    """
    path = Path(path)
    if path.is_dir():
        raise InputError(where, str(path), "is a folder, not a file")
    if not path.is_file():
        raise InputError(where, str(path), "file not found")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(where, str(path), f"cannot be read ({exc.__class__.__name__})") from None
    if path.suffix.lower() == ".toml":
        return _from_toml(text, path, where)
    if path.suffix.lower() == ".csv":
        return _from_csv(text, path, where)
    raise InputError(where, str(path), "must be a .toml or .csv file")


def _from_toml(text: str, path: Path, where: str) -> SettingsTable:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(where, str(path), f"is not valid TOML ({exc})") from None
    except RecursionError:
        raise InputError(where, str(path), "is nested too deeply to be a control table") from None
    if "hs" not in data or "tp" not in data:
        raise InputError(where, str(path), "needs keys hs [m] and tp [s]")
    settings = {k: v for k, v in data.items() if k not in ("hs", "tp")}
    try:
        return SettingsTable(hs=data["hs"], tp=data["tp"], settings=settings)
    except ValueError as exc:
        raise InputError(where, str(path), str(exc)) from None


def _from_csv(text: str, path: Path, where: str) -> SettingsTable:
    try:
        rows = [r for r in csv.reader(text.splitlines()) if r and any(c.strip() for c in r)]
    except csv.Error as exc:
        raise InputError(where, str(path), f"is not a readable CSV file ({exc})") from None
    header = [c.strip() for c in rows[0]] if rows else []
    if header[:2] != ["hs", "tp"] or len(header) < 3:
        raise InputError(where, str(path), "header must be hs,tp,<setting>,...")
    try:
        values = np.array([[float(c) for c in r] for r in rows[1:]], dtype=float)
    except ValueError:
        raise InputError(where, str(path), "every row must hold len(header) numbers") from None
    if values.ndim != 2 or values.shape[1] != len(header):
        raise InputError(where, str(path), "every row must hold len(header) numbers")
    hs, tp = np.unique(values[:, 0]), np.unique(values[:, 1])
    i, j = np.searchsorted(hs, values[:, 0]), np.searchsorted(tp, values[:, 1])
    filled = np.zeros((hs.size, tp.size), dtype=int)
    np.add.at(filled, (i, j), 1)
    if not np.all(filled == 1):
        raise InputError(
            where, str(path), "rows must cover every (hs, tp) node of the grid exactly once"
        )
    settings = {}
    for k, name in enumerate(header[2:], start=2):
        grid = np.empty((hs.size, tp.size))
        grid[i, j] = values[:, k]
        settings[name] = grid
    try:
        return SettingsTable(hs=hs, tp=tp, settings=settings)
    except ValueError as exc:
        raise InputError(where, str(path), str(exc)) from None
