"""Solver residuals a run reports, and the limits above which the run is an error, not a result.

A case's summary carries the residuals of its solver (the relative energy-balance residual of
the coupled WEC-PTO simulation, the relative drift of the oil volume). A residual above its
limit means the numbers were not solved for: the step is too coarse for the dynamics or the
Newton iteration failed to close. :func:`check_residuals` runs after the case and before
anything is written, so such a run ends with a one-line error (exit 2) naming the residual,
its value, the limit and what to change.

Limits (relative, dimensionless), checked wherever a summary reports the residual, whatever
the case's kind or machine:

* the energy-balance residual: |r| <= 0.05, r = (E_in - E_gen - sum E_loss - Delta E_stored)
  / E_in (Yang, Hals & Moan, energy bookkeeping of the bond graph), under whichever key the
  case's summary layout gives it: ``energy.balance_residual`` (``wec``, the statistics
  window), ``energy_balance.window_relative_residual`` and ``energy_balance.relative_residual``
  (``wec_bodies``: the window and the whole run), ``energy_balance_residual`` (``wec_linear``,
  the whole run). Converged runs of the hydraulic sphere give |r| < 0.01
  (tests/test_wec_case.py).
* ``oil_conservation.relative_change`` (a machine with a hydraulic circuit): <= 0.01,
  max |V_oil(t) / V_oil(0) - 1|; converged runs give < 1e-3.

A non-finite residual (no absorbed energy to scale by) is not checked.

A sweep checks the same residuals in every record of every sea state: a state model reports
them in its result's extras (:data:`STATE_RESIDUAL_LIMITS`: ``energy_residual``,
``oil_relative_change``), :func:`state_residual_failures` names those above their limits, and
the sweep lists them in its summary (``sweep.residual_failures``) instead of stopping.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from wearlife.errors import SimulationError

#: |relative energy-balance residual| above which a run is not a result
ENERGY_RESIDUAL_LIMIT = 0.05
#: max |V_oil(t) / V_oil(0) - 1| above which a run is not a result
OIL_RESIDUAL_LIMIT = 0.01

#: (summary path, limit of the absolute value, what to change) of each residual a run reports
RESIDUAL_LIMITS: tuple[tuple[tuple[str, ...], float, str], ...] = (
    *(
        (path, ENERGY_RESIDUAL_LIMIT, "reduce solver.dt or solver.newton_tolerance")
        for path in (
            ("energy", "balance_residual"),
            ("energy_balance", "window_relative_residual"),
            ("energy_balance", "relative_residual"),
            ("energy_balance_residual",),
        )
    ),
    (("oil_conservation", "relative_change"), OIL_RESIDUAL_LIMIT, "reduce solver.dt"),
)

#: state-result extra -> limit of its absolute value (the residuals a state model reports)
STATE_RESIDUAL_LIMITS: dict[str, float] = {
    "energy_residual": ENERGY_RESIDUAL_LIMIT,
    "oil_relative_change": OIL_RESIDUAL_LIMIT,
}


def check_residuals(summary: Mapping[str, Any]) -> None:
    """Raise :class:`SimulationError` when a residual of ``summary`` exceeds its limit.

    Parameters
    ----------
    summary : mapping
        The case's summary as produced by the case (before it is written); the residuals of
        :data:`RESIDUAL_LIMITS` it does not report (a machine without oil, a closed-form
        case) are not checked.
    """
    for path, limit, remedy in RESIDUAL_LIMITS:
        value = _lookup(summary, path)
        if value is None or not math.isfinite(value):
            continue
        if abs(value) > limit:
            raise SimulationError(
                f"{'.'.join(path)} = {value:.3g}: the solver residual exceeds {limit:g}, so the "
                f"run is not a result; {remedy}"
            )


def _lookup(summary: Mapping[str, Any], path: tuple[str, ...]) -> float | None:
    node: Any = summary
    for key in path:
        if not isinstance(node, Mapping) or key not in node:
            return None
        node = node[key]
    try:
        return float(node)
    except (TypeError, ValueError):
        return None


def state_residual_failures(extras: Mapping[str, float]) -> list[tuple[str, float, float]]:
    """The residuals of one sea state's record above their limits, as (name, value, limit).

    Parameters
    ----------
    extras : mapping
        The extras of a state model's result; residuals it does not report (a closed-form
        model has none) and non-finite ones are not checked.
    """
    failures = []
    for name, limit in STATE_RESIDUAL_LIMITS.items():
        value = extras.get(name)
        if value is None or not math.isfinite(value):
            continue
        if abs(value) > limit:
            failures.append((name, float(value), limit))
    return failures
