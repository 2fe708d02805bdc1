r"""The machine as a series system of its seals: it fails when its first seal reaches its limit.

Seal :math:`k` of a machine of several has the life :math:`T_k(X)` of
:mod:`wearlife.reliability.probabilistic` with its own sums :math:`V_{1,k}, V_{2,k}` (its own
stroke and chamber pressure) and the same random inputs
:math:`X = (K, \Delta h, p_{pre}, c, \phi, \psi)`. With :math:`P_k(t) = P(T_k < t)` the
machine's failure probability :math:`P_m(t) = P(\min_k T_k < t)` lies between the two classical
bounds of a series system (Cornell's simple bounds; Ditlevsen & Madsen, *Structural
Reliability Methods*, on series systems):

.. math:: \max_k P_k(t) \;\le\; P_m(t) \;\le\; 1 - \prod_k \bigl(1 - P_k(t)\bigr) ,

the lower one for fully correlated seals, the upper one for independent ones. The Monte Carlo
samples every input once for the whole machine and takes :math:`\min_k T_k(X)` of the same
sample: the seals share the material and its wear coefficient, the wear model, the design's
limit and preload, and the sea (the phase-seed factor), so this joint estimate is the headline;
the bounds are reported beside it (the independent one is the limit of seals whose inputs
scatter on their own, e.g. seals from different batches).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from wearlife.errors import InputError


def failure_probability(lives: np.ndarray, t_hours: float) -> float:
    """Empirical :math:`P(T < t)` of the sampled lives [h]."""
    return float(np.mean(np.asarray(lives) < t_hours))


def _first_time(curve: np.ndarray, times: np.ndarray, probability: float) -> float:
    """The least of ``times`` (ascending) at which ``curve`` reaches ``probability``."""
    i = int(np.searchsorted(curve, probability, side="left"))
    return float(times[min(i, times.size - 1)])


def series_system(
    lives: Mapping[str, np.ndarray],
    times_hours: Sequence[float],
    target_reliability: float,
) -> dict:
    r"""Each seal's and the machine's failure probabilities and life at the target reliability.

    Parameters
    ----------
    lives : mapping of str to numpy.ndarray
        Each seal's lives [h] at the same input samples (row :math:`j` of every array from the
        same :math:`X_j`); at least two seals.
    times_hours : sequence of float
        Times :math:`t` [h] of the failure probabilities.
    target_reliability : float
        :math:`R`: the life at the target is the time at which :math:`P_f = 1 - R`.

    Returns
    -------
    dict
        ``by_component`` (each seal's median life, life at the target and
        :math:`P_k(t)`), ``machine`` (joint :math:`P(\min_k T_k < t)`, the independent bound
        :math:`1 - \prod_k (1 - P_k)` and the correlated bound :math:`\max_k P_k`, each with
        its life at the target) and ``limiting_component`` (least life at the target).
    """
    if len(lives) < 2:
        raise InputError("seals", len(lives), "a series system needs at least two seals")
    arrays = {k: np.asarray(v, dtype=float) for k, v in lives.items()}
    sizes = {a.size for a in arrays.values()}
    if len(sizes) != 1:
        raise InputError("seals", sorted(sizes), "every seal needs the same samples")
    q = 1.0 - target_reliability
    joint = np.min(np.vstack(list(arrays.values())), axis=0)
    grid = np.sort(np.concatenate([*arrays.values()]))
    cdf = {k: np.searchsorted(np.sort(a), grid, side="right") / a.size for k, a in arrays.items()}
    independent = 1.0 - np.prod([1.0 - c for c in cdf.values()], axis=0)
    by = {
        k: {
            "life_hours_median": float(np.median(a)),
            "life_at_target_hours": float(np.quantile(a, q)),
            "failure_probability": [
                {"t_hours": float(t), "probability": failure_probability(a, t)} for t in times_hours
            ],
        }
        for k, a in arrays.items()
    }
    rows = []
    for t in times_hours:
        p = [failure_probability(a, t) for a in arrays.values()]
        rows.append(
            {
                "t_hours": float(t),
                "joint": failure_probability(joint, t),
                "independent": float(1.0 - np.prod(1.0 - np.array(p))),
                "correlated": float(max(p)),
            }
        )
    return {
        "by_component": by,
        "limiting_component": min(by, key=lambda k: by[k]["life_at_target_hours"]),
        "machine": {
            "headline": "joint",
            "life_hours_median": float(np.median(joint)),
            "life_at_target_hours": float(np.quantile(joint, q)),
            "life_at_target_hours_independent": _first_time(independent, grid, q),
            # max_k P_k(t) = 1 - R where the first seal reaches its own 1 - R quantile
            "life_at_target_hours_correlated": min(b["life_at_target_hours"] for b in by.values()),
            "failure_probability": rows,
        },
    }
