"""Operating states the machine cannot work in within its limits, declared with a policy.

A swept state :math:`i` is *infeasible* when

* ``control``: its per-state control could not meet the stroke target within the pressure cap
  (the state's ``control.feasible`` extra is 0: even at ``max_pressure`` the estimated most
  probable largest stroke :math:`k_p \\sigma_x` exceeds ``margin`` x half-stroke;
  :mod:`wearlife.control.hydraulic_linearisation`), or
* ``seal_rating``: the mean sealed pressure :math:`P_i` of its record exceeds the seal's
  pressure rating :math:`P_{rated}` (an input: :math:`P_i > P_{rated}`).

Such a state is not ordinary operation. The declared policy says what the life does with it:

* ``operate``: it is counted as simulated (the control at its pressure cap), listed, and a
  warning names it;
* ``survival``: it is moved to the survival mode (the machine is locked, or slides at the
  declared survival motion), so that its simulated wear leaves the life.

Either way the summary lists the states, their probability :math:`\\sum_{i \\in inf} q_i` (the
share of the time) and their share of the long-term wear rate when operated,
:math:`\\sum_{i \\in inf} q_i \\dot h_i / \\sum_j q_j \\dot h_j` (Yang, Hals & Moan, eq. 21 in
each state).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from wearlife.errors import InputError
from wearlife.reliability.long_term import NOT_OPERATING, StateResult
from wearlife.waves.scatter import ScatterDiagram

#: The declared policies for an infeasible operating state.
POLICIES: tuple[str, ...] = ("operate", "survival")

#: ``StateResult.extras`` key of the control's feasibility (1 feasible, 0 not).
CONTROL_FEASIBLE = "control.feasible"


def infeasibility(result: StateResult, seal_pressure_rating: float | None) -> tuple[str, ...]:
    """Why an operating state is infeasible (empty when it is not; module docstring)."""
    if not result.operating:
        return ()
    reasons = []
    feasible = result.extras.get(CONTROL_FEASIBLE)
    if feasible is not None and feasible < 1.0:
        reasons.append("control")
    if seal_pressure_rating is not None and result.mean_sealed_pressure > seal_pressure_rating:
        reasons.append("seal_rating")
    return tuple(reasons)


@dataclass(frozen=True, kw_only=True)
class InfeasibleStates:
    """The infeasible operating states of a sweep and the results the life takes.

    Attributes
    ----------
    policy : str
        One of :data:`POLICIES`.
    seal_pressure_rating : float or None
        :math:`P_{rated}` [Pa].
    reasons : tuple of tuple of str
        Per state, :func:`infeasibility`.
    results : tuple of StateResult
        The results the life sums: the sweep's, with every infeasible state replaced by the
        survival result under ``survival``.
    """

    policy: str
    seal_pressure_rating: float | None
    reasons: tuple[tuple[str, ...], ...]
    results: tuple[StateResult, ...]

    @property
    def indices(self) -> list[int]:
        """Indices of the infeasible states."""
        return [i for i, r in enumerate(self.reasons) if r]

    def summary(self, diagram: ScatterDiagram, operated: Sequence[StateResult]) -> dict:
        """``long_term.infeasible_states`` of ``summary.json``.

        ``operated`` are the sweep's results before the policy, whose wear rates give each
        state's share of the wear when it is operated.
        """
        q = diagram.probability
        rates = q * np.array([r.wear_rate for r in operated])
        total = float(np.sum(rates))
        idx = self.indices
        return {
            "policy": self.policy,
            "seal_pressure_rating": self.seal_pressure_rating,
            "count": len(idx),
            "probability": float(np.sum(q[idx])),
            "wear_share_operated": float(np.sum(rates[idx]) / total) if total > 0 else 0.0,
            "states": [
                {
                    "index": i,
                    "hs": float(diagram.hs[i]),
                    "period": float(diagram.period[i]),
                    "probability": float(q[i]),
                    "reasons": list(self.reasons[i]),
                    "mean_sealed_pressure": operated[i].mean_sealed_pressure,
                    "wear_share_operated": float(rates[i] / total) if total > 0 else 0.0,
                }
                for i in idx
            ],
        }


def declare_infeasible(
    results: Sequence[StateResult],
    *,
    policy: str,
    seal_pressure_rating: float | None = None,
    survival: StateResult | None = None,
) -> InfeasibleStates:
    """Find the infeasible operating states and apply the declared policy (module docstring).

    Parameters
    ----------
    results : sequence of StateResult
        The sweep's results, one per state.
    policy : str
        ``operate`` or ``survival``.
    seal_pressure_rating : float, optional
        :math:`P_{rated}` [Pa]; without it only the control is checked.
    survival : StateResult, optional
        What the seal sees in survival (:func:`wearlife.reliability.operating_window.
        survival_result`); None: locked, no sliding.
    """
    if policy not in POLICIES:
        raise InputError("long_term.infeasible_policy", policy, f"one of {', '.join(POLICIES)}")
    reasons = tuple(infeasibility(r, seal_pressure_rating) for r in results)
    moved = NOT_OPERATING if survival is None else survival
    move = policy == "survival"
    kept = tuple(moved if why and move else r for r, why in zip(results, reasons, strict=True))
    return InfeasibleStates(
        policy=policy, seal_pressure_rating=seal_pressure_rating, reasons=reasons, results=kept
    )


__all__ = [
    "CONTROL_FEASIBLE",
    "POLICIES",
    "InfeasibleStates",
    "declare_infeasible",
    "infeasibility",
]
