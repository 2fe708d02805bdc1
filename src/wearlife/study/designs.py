"""The designs of a study: points of the variables' space and the case of each point.

* ``grid``: the full factorial of the variables' values (a range gives ``count`` equally
  spaced values, ends included);
* ``lhs``: a Latin hypercube (McKay, Beckman & Conover, "A comparison of three methods for
  selecting values of input variables in the analysis of output from a computer code",
  Technometrics 21, 1979), ``scipy.stats.qmc.LatinHypercube``;
* ``sobol``: scrambled Sobol' points (Owen scrambling), ``scipy.stats.qmc.Sobol``.

A space-filling point :math:`u \\in [0, 1)^d` maps to :math:`low + u\\,(high - low)` for a
range and to value :math:`\\lfloor u\\,n \\rfloor` of a list of :math:`n` values.

The case's own settings are design 0, the current design, unless a point of the design equals
it. Each design's case is the case file with its variables set, validated again as a case
(:func:`wearlife.config.parse_case`), so an out-of-range value is refused before any work.
"""

from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import qmc

from wearlife.config import LoadedCase, parse_case
from wearlife.errors import InputError
from wearlife.study.spec import StudySection, Variable

Value = bool | int | float | str


@dataclass(frozen=True)
class Design:
    """One design: its values of the variables and its validated case."""

    index: int
    values: dict[str, Value]
    case: LoadedCase
    current: bool

    @property
    def key(self) -> str:
        """Name of the design in files (``design_003``)."""
        return f"design_{self.index:03d}"


def _grid_values(var: Variable) -> list[Value]:
    if var.values is not None:
        return list(var.values)
    return [float(v) for v in np.linspace(float(var.low), float(var.high), int(var.count))]


def _from_unit(var: Variable, u: float) -> Value:
    if var.values is not None:
        return var.values[min(int(u * len(var.values)), len(var.values) - 1)]
    low, high = float(var.low), float(var.high)
    return low + u * (high - low)


def _index(var: Variable, value: Value) -> int:
    return next(i for i, v in enumerate(var.values or ()) if _same(v, value))


def design_points(spec: StudySection) -> list[dict[str, Value]]:
    """The variables' values of every design of ``spec`` (the case's own not included)."""
    keys = list(spec.variables)
    if spec.design == "grid":
        axes = [_grid_values(spec.variables[k]) for k in keys]
        points = [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*axes)]
    else:
        d, n = len(keys), int(spec.samples or 0)
        if spec.design == "lhs":
            unit = qmc.LatinHypercube(d=d, seed=spec.seed).random(n)
        else:
            unit = qmc.Sobol(d=d, scramble=True, seed=spec.seed).random_base2(n.bit_length() - 1)
        points = [
            {k: _from_unit(spec.variables[k], float(u[j])) for j, k in enumerate(keys)}
            for u in unit
        ]
    for key, var in spec.variables.items():
        for linked, values in var.linked.items():
            for point in points:
                point[linked] = values[_index(var, point[key])]
    if len(points) > spec.max_designs:
        raise InputError(
            "study.max_designs",
            spec.max_designs,
            f"the {spec.design} gives {len(points)} designs, more than max_designs; "
            "use fewer values or raise max_designs",
        )
    return points


def _dumped(loaded: LoadedCase) -> dict:
    return loaded.config.model_dump(mode="json", by_alias=True)


def current_value(loaded: LoadedCase, key: str) -> Value:
    """The case's own value of the dotted ``key`` (InputError when the case has no such key)."""
    node: Any = _dumped(loaded)
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise InputError(
                f"study.variables.{key}",
                key,
                f"the {loaded.kind!r} case has no key {part!r} there (name a key of its schema)",
            )
        node = node[part]
    if isinstance(node, dict | list) or node is None:
        raise InputError(
            f"study.variables.{key}", key, "must name a single number, string or switch"
        )
    return node


def _set(data: dict, key: str, value: Value) -> None:
    node = data
    parts = key.split(".")
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = value


def design_case(data: dict, path: Path, values: dict[str, Value], index: int) -> LoadedCase:
    """The case ``data`` (TOML tables, without ``[study]``) with ``values`` set, validated."""
    edited = copy.deepcopy(data)
    for key, value in values.items():
        _set(edited, key, value)
    try:
        return parse_case(edited, path)
    except InputError as exc:
        raise InputError(
            exc.field, exc.value, f"{exc.allowed} (design {index}: {_describe(values)})"
        ) from None


def _describe(values: dict[str, Value]) -> str:
    return ", ".join(f"{k} = {v!r}" for k, v in values.items())


def _same(a: Value, b: Value) -> bool:
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        return a == b
    return bool(np.isclose(float(a), float(b), rtol=1e-12, atol=0.0))


def study_designs(data: dict, base: LoadedCase, spec: StudySection) -> list[Design]:
    """Design 0 (the case's own settings, unless a point equals them) and the design points."""
    own = {key: current_value(base, key) for key in spec.variables}
    for var in spec.variables.values():
        own |= {key: current_value(base, key) for key in var.linked}
    points = design_points(spec)
    has_own = any(all(_same(p[k], own[k]) for k in own) for p in points)  # linked keys too
    ordered = points if has_own else [own, *points]
    designs = []
    for i, values in enumerate(ordered):
        case = design_case(data, base.path, values, i)
        current = all(_same(values[k], own[k]) for k in own)
        designs.append(Design(index=i, values=values, case=case, current=current))
    return designs
