"""Feasibility and the non-dominated (Pareto) set of a study's designs.

Design :math:`j` dominates design :math:`i` when it is at least as good in every objective and
better in one (each objective taken in its sense, :data:`wearlife.study.spec.METRICS`); the
non-dominated set is the feasible designs that no feasible design dominates (Deb,
"Multi-Objective Optimization using Evolutionary Algorithms", ch. 2).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from wearlife.study.spec import METRICS, Constraint


def feasible(metrics: dict[str, np.ndarray], constraints: Sequence[Constraint]) -> np.ndarray:
    """Whether each design meets every constraint (a missing value meets none)."""
    n = len(next(iter(metrics.values())))
    ok = np.ones(n, dtype=bool)
    for c in constraints:
        values = metrics[c.metric]
        ok &= np.array([np.isfinite(v) and c.holds(float(v)) for v in values], dtype=bool)
    return ok


def non_dominated(
    metrics: dict[str, np.ndarray], objectives: Sequence[str], allowed: np.ndarray
) -> np.ndarray:
    """The designs among ``allowed`` that no other allowed design dominates."""
    sign = np.array([1.0 if METRICS[o].sense == "max" else -1.0 for o in objectives])
    scores = np.column_stack([np.asarray(metrics[o], float) for o in objectives]) * sign
    candidates = allowed & np.all(np.isfinite(scores), axis=1)
    front = np.zeros(len(scores), dtype=bool)
    for i in np.flatnonzero(candidates):
        others = scores[candidates]
        dominated = np.any(np.all(others >= scores[i], axis=1) & np.any(others > scores[i], axis=1))
        front[i] = not dominated
    return front
